# Real-photo evaluation set of the text ridge (issue 17); see README.md.
file: board.jpg
source_package: "opencv-doc 4.6.0+dfsg-12"
source_path: "/usr/share/doc/opencv-doc/examples/data/board.jpg"
licence: "Apache-2.0 AND BSD-3-Clause (OpenCV; debian/copyright)"
description: "photograph of a circuit board; silkscreen labels and chip markings (component designators such as C42, R40 not listed)"
class: small_plate
split: train
modified: "none"
words: "Tested To Comply With FCC Standards FOR HOME OR OFFICE USE TDA1517P CREATIVE"
