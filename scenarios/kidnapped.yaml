# Kidnapped robot (thesis §5.2.3): after mapping 8 stops of the outer hallway the robot is
# teleported back to a mapped place; the whole-map search (slam.kidnap_search, on by
# default) should relocalize it. The scorer reports steps to relocalization and whether a
# wrong node came first. Issue 6's goal: relocalized within 3 steps.
name: kidnapped
seed: 3
world: boyd_floor1
route: ../assets/routes/boyd_floor1_kidnap_revisit.yaml
views: [left, right]
baselines: [keypoint_only, bow]
expect:
  relocalize_within_steps: 3
# The verified profile's (issue 13): relocalized within 3 steps; at the image level DBoW2
# reaches 1.00 on these frames, which can only be equalled.
goals:
  - profile: verified
    relocalize_within_steps: 3
    min_image_recall_at_100p: 1.0
splintr:
  slam: {kidnap_search: true}
