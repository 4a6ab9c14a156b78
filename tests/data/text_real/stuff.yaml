# Real-photo evaluation set of the text ridge (issue 17); see README.md.
file: stuff.jpg
source_package: "opencv-doc 4.6.0+dfsg-12"
source_path: "/usr/share/doc/opencv-doc/examples/data/stuff.jpg"
licence: "Apache-2.0 AND BSD-3-Clause (OpenCV; debian/copyright)"
description: "pencil, coin, lighter on a desk"
class: no_text
split: train
modified: "none"
words: ""
