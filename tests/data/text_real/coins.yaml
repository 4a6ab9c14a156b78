# Real-photo evaluation set of the text ridge (issue 17); see README.md.
file: coins.png
source_package: "python3-skimage 0.19.3-8"
source_path: "/usr/lib/python3/dist-packages/skimage/data/coins.png"
licence: "public domain (Brooklyn Museum); skimage docstring"
description: "Greek coins; their inscriptions are not legible at this size"
class: no_text
split: report
modified: "none"
words: ""
