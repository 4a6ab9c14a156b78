# Real-photo evaluation set of the text ridge (issue 17); see README.md.
file: grace_hopper.jpg
source_package: "python-matplotlib-data 3.6.3-1"
source_path: "/usr/share/matplotlib/mpl-data/sample_data/grace_hopper.jpg"
licence: "public domain (U.S. Navy photograph); the package states no licence for its sample data beyond matplotlib's"
description: "portrait photograph with a name plate"
class: small_plate
split: report
modified: "none"
words: "COMO HOPPER"
