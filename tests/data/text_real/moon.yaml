# Real-photo evaluation set of the text ridge (issue 17); see README.md.
file: moon.png
source_package: "python3-skimage 0.19.3-8"
source_path: "/usr/lib/python3/dist-packages/skimage/data/moon.png"
licence: "BSD-3-Clause (scikit-image; debian/copyright 'Files: *')"
description: "lunar surface"
class: no_text
split: report
modified: "none"
words: ""
