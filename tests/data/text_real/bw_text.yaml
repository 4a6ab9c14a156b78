# Real-photo evaluation set of the text ridge (issue 17); see README.md.
file: bw_text.png
source_package: "python3-skimage 0.19.3-8"
source_path: "/usr/lib/python3/dist-packages/skimage/data/bw_text.png"
licence: "BSD-3-Clause (scikit-image; debian/copyright 'Files: *'); the text is Melville's Moby-Dick (public domain)"
description: "rendered paragraph, black on white"
class: dense_paragraph
split: report
modified: "none"
words: "Men may seem detestable as joint stock-companies and nations; knaves, fools, and murderers there may be; men may have mean and meagre faces; but, man, in the ideal, is so noble and so sparkling, such a grand and glowing creature, that over any ignominious blemish in him all his fellows should run to throw their costliest robes."
