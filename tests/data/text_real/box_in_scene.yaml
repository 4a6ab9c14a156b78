# Real-photo evaluation set of the text ridge (issue 17); see README.md.
file: box_in_scene.png
source_package: "opencv-doc 4.6.0+dfsg-12"
source_path: "/usr/share/doc/opencv-doc/examples/data/box_in_scene.png"
licence: "Apache-2.0 AND BSD-3-Clause (OpenCV; debian/copyright)"
description: "photograph of a book and food boxes in a bag (grey)"
class: large_sign
split: train
modified: "none"
words: "OLIVIER FAUGERAS COMPUTER VISION BASTONCINI PAN DUCALE Casbah PREMIUM QUALITY BASMATI IMPORTED FROM INDIA"
