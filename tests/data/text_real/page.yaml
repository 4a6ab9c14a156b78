# Real-photo evaluation set of the text ridge (issue 17); see README.md.
file: page.png
source_package: "python3-skimage 0.19.3-8"
source_path: "/usr/lib/python3/dist-packages/skimage/data/page.png"
licence: "BSD-3-Clause (scikit-image; debian/copyright 'Files: *'); skimage: 'Scanned page'"
description: "photograph of a printed page (uneven light, slanted)"
class: dense_paragraph
split: train
modified: "none"
words: "Region-based segmentation Let us first determine markers of the coins and the background. These markers are pixels that we can label unambiguously as either object or background. Here, the markers are found at the two extreme parts of the histogram of grey values: >>> markers = np.zeros_like(coins)"
