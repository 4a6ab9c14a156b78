# Real-photo evaluation set of the text ridge (issue 17); see README.md.
file: rocket.jpg
source_package: "python3-skimage 0.19.3-8"
source_path: "/usr/lib/python3/dist-packages/skimage/data/rocket.jpg"
licence: "public domain (SpaceX); skimage docstring"
description: "Falcon 9 on the launch pad at dusk"
class: no_text
split: report
modified: "none"
words: ""
