# Options for SPLINTR on real photographs (issue 17): `splintr fingerprint --config
# assets/configs/real_photos.yaml ...`, or the same keys under a scenario's `splintr` section.
# Only what differs from the thesis profile; `splintr config --dump` documents every key.
ridges:
  text:
    # Tesseract's own layout analysis as a second proposal source beside the thesis's
    # edge-based detector (splintr/text/layout.h): blocks of lines (a page, a notice board, a
    # sign filling the view) are read whole; the detector's blobs inside them are not read
    # again. The layout's other options keep their defaults, chosen on the training split of
    # tests/data/text_real and the training renders (docs/text_ridge.md).
    layout:
      enabled: true
