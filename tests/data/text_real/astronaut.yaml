# Real-photo evaluation set of the text ridge (issue 17); see README.md.
file: astronaut.jpg
source_package: "python3-skimage 0.19.3-8"
source_path: "/usr/lib/python3/dist-packages/skimage/data/astronaut.png"
licence: "public domain (NASA); skimage docstring"
description: "portrait; the mission patch lettering is not legible at 512 px"
class: no_text
split: report
modified: "re-encoded from PNG as JPEG quality 90 (OpenCV imwrite) to keep the set small; same pixel size"
words: ""
