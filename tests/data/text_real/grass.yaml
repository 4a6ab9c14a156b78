# Real-photo evaluation set of the text ridge (issue 17); see README.md.
file: grass.jpg
source_package: "python3-skimage 0.19.3-8"
source_path: "/usr/lib/python3/dist-packages/skimage/data/grass.png"
licence: "CC0 (DeviantArt linolafett); skimage docstring"
description: "grass close up"
class: no_text
split: report
modified: "re-encoded from PNG as JPEG quality 90 (OpenCV imwrite) to keep the set small; same pixel size"
words: ""
