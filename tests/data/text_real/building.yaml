# Real-photo evaluation set of the text ridge (issue 17); see README.md.
file: building.jpg
source_package: "opencv-doc 4.6.0+dfsg-12"
source_path: "/usr/share/doc/opencv-doc/examples/data/building.jpg"
licence: "Apache-2.0 AND BSD-3-Clause (OpenCV; debian/copyright)"
description: "a building facade; a round traffic sign without text"
class: no_text
split: train
modified: "none"
words: ""
