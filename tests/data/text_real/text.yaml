# Real-photo evaluation set of the text ridge (issue 17); see README.md.
file: text.png
source_package: "python3-skimage 0.19.3-8"
source_path: "/usr/lib/python3/dist-packages/skimage/data/text.png"
licence: "BSD-3-Clause (scikit-image; debian/copyright 'Files: *'); skimage: from Wikipedia File:Corner.png, public domain"
description: "photograph of handwritten formulas on paper"
class: handwriting
split: report
modified: "none"
words: "(s) = 1 t (t - x) e (s) = -1 t n s"
