# Real-photo evaluation set of the text ridge (issue 17); see README.md.
file: motorcycle_left.jpg
source_package: "python3-skimage 0.19.3-8"
source_path: "/usr/lib/python3/dist-packages/skimage/data/motorcycle_left.png"
licence: "BSD-3-Clause (scikit-image; debian/copyright 'Files: *'); skimage: Middlebury 2014 stereo data set"
description: "photograph of a motorcycle in a garage; badge on the tank (the engine-cover badge is too small to read)"
class: small_plate
split: report
modified: "re-encoded from PNG as JPEG quality 90 (OpenCV imwrite) to keep the set small; same pixel size"
words: "YAMAHA"
