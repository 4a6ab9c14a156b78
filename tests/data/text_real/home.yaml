# Real-photo evaluation set of the text ridge (issue 17); see README.md.
file: home.jpg
source_package: "opencv-doc 4.6.0+dfsg-12"
source_path: "/usr/share/doc/opencv-doc/examples/data/home.jpg"
licence: "Apache-2.0 AND BSD-3-Clause (OpenCV; debian/copyright)"
description: "a palace tower against the sky"
class: no_text
split: train
modified: "none"
words: ""
