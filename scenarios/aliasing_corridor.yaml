# Perceptual aliasing: a 30 m cinder-block corridor with identical doors every 3 m on both
# sides, differing only in their room numbers. The robot walks 19 m east and 12 m back; only
# the room numbers (the text ridge) tell the places apart. Issue 6's goal: SPLINTR's R@100P
# at least twice the keypoint-only baseline's.
name: aliasing_corridor
seed: 1
world: aliasing_corridor
route: ../assets/routes/aliasing_corridor_revisit.yaml
views: [left, right]
baselines: [keypoint_only, keypoint_count, colour_only, bow]
expect: {}
# The verified profile's (issue 13): R@100P >= 0.9 with the revisits walked the other way
# recognised, and at the image level above DBoW2's 0.30 on these frames.
goals:
  - profile: thesis
    min_recall_at_100p_over_keypoint_only: 2.0
  - profile: verified
    min_recall_at_100p: 0.9
    min_image_recall_at_100p: 0.301  # strictly above DBoW2's 0.30 (issue 13)
splintr:
  compare: {threshold: 0.7}
