# The "verified" SPLINTR profile (issue 13): an overlay of the splintr configuration (the same
# keys as a scenario's `splintr` section; only what differs from the thesis profile). It maps
# the same fingerprints as the thesis profile; every match it accepts has been verified — by
# geometry (keypoints), by the exact room numbers (text), from both travel directions (views),
# and over time (loop closures) — hence the name. Each option is documented where it is
# defined (splintr config --dump prints them all with their units and sources); each is off
# in the thesis profile.
compare:
  # Walked back the other way, the left camera sees what the right one saw (issue 13): compare
  # with the fused pair's views swapped too, the better arrangement counts (view_layout.h).
  view_arrangements: swapped_too
  # Two different room numbers read at the two places are evidence against the match: veto it
  # (compare.h; the text ridge reports the conflict).
  conflicts: veto
  # The weighted sum's weights and threshold learned by logistic regression (learned_weights.h)
  # on the same/different-place pairs of the TRAINING worlds dressing_demo, furniture_demo and
  # cascade_eval (scripts/fit_weights) — none of them is scored by the suite.
  weights_file: verified_weights.yaml
ridges:
  keypoint:
    # Ratio-tested mutual matches, a RANSAC homography per pair of views, the inliers over
    # min(keypoints, 40) (keypoint_ridge.h) instead of eq. 4.1's good / total.
    similarity: verified
  text:
    # Room numbers are names, not words: compared exactly (text_ridge.h).
    identifiers_exact: true
    # Rare words (a room number) count more than words on every sign (idf over the map's nodes).
    idf: true
slam:
  # A single-candidate loop closure needs 3 consecutive agreeing steps along neighbouring nodes
  # (ORB-SLAM's loop closing, Mur-Artal et al. 2015); rejections are counted in the belief.
  closure_consistency_steps: 3
