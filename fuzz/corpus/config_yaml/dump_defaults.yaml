compare:  # fingerprint comparison (thesis 4.1.6, 4.1.7, 4.2)
  threshold: 0.7  # match when the total similarity exceeds this, (0, 1) (thesis 4.2: 0.7)
  dynamic_keypoint_weight: true  # keypoint weight x input / running-average keypoint count (thesis 4.1.1)
  max_keypoint_weight_factor: 2.0  # cap on that factor, [1, 10] (thesis 4.1.1 gives no number)
  warnings: true  # apply the warning rules of thesis 4.2
  warnings_veto: false  # ours, off in the thesis: a match with a 4.2 warning (e.g. similar texture, dissimilar text) is no match
images:  # limits on image files and fused scenes (beyond them: exit 2)
  max_pixels: 16777216  # pixels of one image, read from its header before decoding, [1, 268435456] (4096 x 4096: 3.2x the Logitech C910's 5 MP still)
  max_side: 16384  # width or height of one image in px, [1, 32767] (HoughLinesP's 16.16 fixed point)
  max_fused_width: 16384  # width of a fused scene in px, [1, 32767] (16384 = 25 views of 640 px; the thesis fuses 2)
ridges:
  keypoint:  # keypoint ridge: SIFT in a k-d tree (thesis 3.2, 4.1.1)
    enabled: true  # extract and compare this ridge
    sift:  # SIFT detector (thesis 3.2.2)
      max_features: 0  # keep the N strongest SIFT keypoints, 0 = all; [0, 100000]
      octave_layers: 3  # SIFT scales per octave, [1, 10] (Lowe 2004: 3)
      contrast_threshold: 0.04  # SIFT DoG contrast threshold, (0, 1] (Lowe: 0.04)
      edge_threshold: 10.0  # SIFT principal-curvature ratio, > 0 (Lowe: 10)
      sigma: 1.6  # SIFT base Gaussian blur in pixels, > 0 (Lowe: 1.6)
    ratio: 0.7  # nearest/second-nearest distance ratio, (0, 1] (thesis 4.1.1 via Hess: 0.7)
    orientation_tolerance_deg: 20.0  # a match is good when keypoint orientations differ by at most this, degrees [0, 180]
    similarity: good_ratio  # good_ratio: good / ratio-test matches (thesis eq. 4.1); match_count: min(1, ratio-test matches / match_count_scale) (thesis Fig. 4.8) (good_ratio | match_count)
    match_count_scale: 100.0  # match_count: matches that score 1, (0, 100000]
    kdtree:  # FLANN k-d tree of the descriptors
      leaf_max_size: 10  # k-d tree points per leaf, [1, 1000] (FLANN default 10)
      eps: 0.0  # search approximation, [0, 10]; 0 = exact nearest neighbours
  object:  # object ridge: recognition + cascades, acronym (thesis 3.3, 4.1.2)
    enabled: true  # extract and compare this ridge
    objects: {}  # object database, name: image file (thesis 3.3.1, Fig. 4.4)
    cascades: {}  # Haar cascade detectors, name: cascade XML (thesis 3.3.1, Fig. 4.5)
    sift:  # SIFT on object images and scenes
      max_features: 0  # keep the N strongest SIFT keypoints, 0 = all; [0, 100000]
      octave_layers: 3  # SIFT scales per octave, [1, 10] (Lowe 2004: 3)
      contrast_threshold: 0.04  # SIFT DoG contrast threshold, (0, 1] (Lowe: 0.04)
      edge_threshold: 10.0  # SIFT principal-curvature ratio, > 0 (Lowe: 10)
      sigma: 1.6  # SIFT base Gaussian blur in pixels, > 0 (Lowe: 1.6)
    ratio: 0.7  # nearest/second-nearest distance ratio, (0, 1]
    orientation_bins: 24  # orientation-difference histogram bins (thesis 3.3.1: 24)
    grid_cols: 8  # position cells across the image, plus one border cell each side (thesis: 8)
    grid_rows: 6  # position cells down the image, plus one border cell each side (thesis: 6)
    position_tolerance_cells: 1  # a match agrees with the position peak within this many cells, [0, 9]
    min_matches: 4  # consensus matches needed to fit a homography (thesis 3.3.1: 4)
    min_inliers: 4  # RANSAC inliers needed, [4, 1000]
    ransac_reprojection_px: 5.0  # RANSAC inlier threshold in scene px, > 0
    min_abs_det: 1e-04  # reject a normalised homography with |det| below this
    max_abs_det: 4.0  # reject a normalised homography with |det| above this
    max_condition: 10000.0  # reject a normalised homography with SVD condition number above this
    cascade_scale_factor: 1.1  # detectMultiScale scale step, > 1
    cascade_min_neighbors: 3  # detectMultiScale neighbours, >= 0
    cascade_min_size_px: 24  # smallest detection window side in px, >= 1
  lines:  # straight line ridge (thesis 3.6, 4.1.5)
    enabled: true  # extract and compare this ridge
    equalize: true  # histogram equalisation before smoothing (thesis 3.6)
    blur_kernel: 5  # Gaussian kernel size in px, odd, [1, 31]
    blur_sigma: 0.0  # Gaussian sigma in px, [0, 20]; 0 = from the kernel size
    canny_low: 50.0  # Canny low threshold, [0, 1000]
    canny_high: 150.0  # Canny high threshold, [canny_low, 1000]
    hough_rho: 1.0  # Hough distance resolution in px, > 0
    hough_theta_deg: 1.0  # Hough angle resolution in degrees, (0, 90]
    hough_threshold: 50  # Hough accumulator votes, >= 1
    min_line_length: 30.0  # shortest line kept in px, >= 0
    max_line_gap: 10.0  # largest gap joined within one line in px, >= 0
    orientation_bins: 30  # orientation bins over [0, 180) deg (thesis 3.6: 30)
    length_bins: 115  # length bins over [0, length_cap] (thesis 3.6: 115)
    length_cap: 255.0  # lengths above this count as this, px (thesis 3.6: 255)
    hue_bins: 30  # line colour hue bins (thesis 3.6: 30)
    saturation_bins: 32  # line colour saturation bins (thesis 3.6: 32)
    use_orientation: true  # average the orientation histogram's correlation
    use_length: false  # average the length histogram's correlation (thesis: off)
    use_color: true  # average the line colour histogram's correlation
  color:  # colour histogram ridge (thesis 3.5, 4.1.4)
    enabled: true  # extract and compare this ridge
    hue_bins: 30  # hue bins over [0, 180), [2, 180] (thesis 3.5: 30)
    saturation_bins: 32  # saturation bins over [0, 256), [2, 256] (thesis 3.5: 32)
  text:  # recognized text ridge (thesis 3.4, 4.1.3)
    enabled: true  # extract and compare this ridge
    equalize: true  # histogram equalisation before detection (thesis 3.4.1: on)
    gaussian_kernel: 3  # Gaussian smoothing before detection, odd px kernel, 0 = none, [0, 15]
    use_high_resolution: true  # focus of attention on the high-resolution companion when present (thesis 3.4.2)
    rotate: true  # also recognise the orientation-corrected sub-image (thesis 3.4.2)
    detector:  # edge-based text detection, Samarabandu & Liu 2007 (thesis 3.4.1)
      pyramid_levels: 3  # Gaussian pyramid levels incl. the image, [1, 6] (Samarabandu & Liu)
      vertical_weight: 2.0  # weight of the 90 degree edge map (others 1), [0, 10]
      variety_window: 7  # odd window in px counting edge directions present, [3, 31]
      edge_floor: 24.0  # a direction counts as present above this response, grey levels, >= 0
      min_feature: 28.0  # feature-map threshold never below this, grey levels, >= 0
      median_factor: 2.0  # feature-map threshold never below this x the median, >= 0
      min_edge_px: 12  # drop thresholded specks under this many px before clustering, [0, 10000]
      dilation: 7  # feature clustering dilation, square px, [1, 31] (Samarabandu & Liu: 7)
      closing: 3  # closing after the dilation, square px, 0 = none, [0, 31] (thesis 3.4.1: 3)
      min_blob_area: 60  # drop blobs under this many low-res px, [0, 1000000]
      min_blob_height: 8  # drop blobs lower than this, low-res px, [1, 1000]
      max_height_to_width: 2.5  # drop blobs taller than this x their width, > 0
      max_blob_fraction: 0.3333333333333333  # drop blobs larger than this fraction of one view (wall texture), (0, 1] (thesis 3.4.1: 1/3)
    focus:  # multi-resolution focus of attention (thesis 3.4.2)
      min_component_px: 15  # drop binary blobs under this area, px, [0, 1000000] (thesis 3.4.2: 15)
      max_hang_blobs: 2  # remove overhang/underhang blobs when 1..N of them, [0, 100] (thesis: 2)
      max_rotation_deg: 70.0  # rotate when |blob orientation| <= this, degrees [0, 90] (thesis: 70)
      min_rotation_deg: 1.0  # no rotated copy below this |orientation|, degrees [0, 90]
      pad_low_res_px: 2  # grow the blob box by this many low-res px, [0, 50]
      drop_border_blobs: true  # drop binary blobs touching the mask boundary (wall, plate edge; our addition)
      min_char_height: 28  # rescale so the median character is at least this tall, px [4, 400]
      max_char_height: 72  # ... and at most this tall, px [min_char_height, 1000]
      margin_px: 12  # white margin added around the sub-image, px [0, 200]
    ocr:  # Tesseract 5 LSTM recognition (thesis 3.4.3)
      tessdata: "/usr/share/tesseract-ocr/5/tessdata"  # directory with <language>.traineddata (tesseract-ocr-eng)
      language: "eng"  # Tesseract language / traineddata name
      whitelist: "0123456789abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ ;:.,\\/'!#"  # characters Tesseract may return (thesis 3.4.3)
      page_seg_mode: -1  # Tesseract page segmentation mode, -1 = per sub-image (7 one line, 6 block), else [3, 13]
    validation:  # garbage detector, dictionary and word rules (thesis 3.4.3)
      dictionary: "/usr/share/pocketsphinx/model/en-us/cmudict-en-us.dict"  # CMU Pronouncing Dictionary file (pocketsphinx-en-us), thesis 3.4.3
      user_words: []  # extra valid words, case as written (thesis: UGA, uga)
      garbage_chars: ";:.,\\/'!#"  # characters counted by the garbage indicator strength (our choice)
      garbage_fraction: 0.3333333333333333  # garbage when indicator strength > this x non-space length, (0, 1] (thesis: 1/3)
      short_sentence_chars: 3  # drop sentences of at most this many characters unless all digits, [0, 100] (thesis: 3)
slam:  # topological SLAM engine (thesis ch. 5)
  kidnap_search: true  # search the whole map when the look-ahead set fails (thesis 5.2.3)
  fingerprint_sets: false  # matched nodes keep each visit's fingerprint (thesis 6.2.1)
  max_set_size: 8  # fingerprints kept per node with sets on, [1, 1000]
  max_sll_steps: 20  # SLL steps before a forced false alarm, 0 = unlimited (thesis: none)
  top_k: 10  # similarities recorded per event besides the matches, [1, 100000]
  localize_only: false  # never add nodes or edges: localize in a fixed map
