# The default scenario: the thesis's Boyd first-floor run (§5.2.6, Figs. 5.4 and 5.5) in the
# simulated boyd_floor1 world. Like the thesis's robot (locations 1-67), it starts in the
# inner (IAI) hallway, drives it, comes back along the outer cinder-block hallway and
# re-enters the inner hallway past its start (the thesis's loop closed there, node 60 ->
# node 3), 68 stops a metre apart, capturing four views at each; SPLINTR gets the left and
# right views fused (§4.2.1), threshold 0.7. The thesis found the inner hallway separable and
# the outer one a coil of nodes; the goals below are that pattern, per corridor. The object ridge has an
# object database (SIFT recognition of reference images taken from the world's textures,
# assets/objects/) and the shipped Haar cascades (assets/cascades/, issue 7,
# docs/cascades.md); `--set splintr.ridges.object.enabled=false` runs without it.
name: boyd_floor1
seed: 1
world: boyd_floor1
route: ../assets/routes/boyd_floor1_thesis_loop.yaml
views: [left, right]
sim: {webcam: {color: {high_res: true}}}  # 1600x1200 companions for the text ridge
score: {tolerance_m: 1.5}
# The three baselines of issue 6 and plain bag of words (bow, issue 15: +1-2% wall time), on
# the same steps.
baselines: [keypoint_only, keypoint_count, colour_only, bow]
# What the run must meet (exit 1 otherwise).
expect:
  min_edge_recall: 0.5           # the map joins at least half the adjacencies it drove
# Targets, reported against in the summary and the report: issue 6's, and the thesis's
# pattern per corridor (issue 12): the loop closes in the inner hallway with no false
# closure there, the inner hallway separable, the outer one coiled.
# The verified profile's are issue 13's: R@100P >= 0.9, edge precision >= 0.95, the loop
# closed with no false closure, and at the image level above DBoW2's 0.71 on these frames.
goals:
  - profile: thesis
    min_correct_loop_closures: 1   # the loop back to the start closes (thesis: 60 -> 3)
    min_recall_at_100p: 0.9
    min_edge_precision: 0.95
    corridors:
      - {corridor: inner, max_places_per_node: 1.3, max_false_loop_closures: 0}
      - {corridor: outer, min_places_per_node: 2.0}
  - profile: verified
    min_recall_at_100p: 0.9
    min_edge_precision: 0.95
    min_correct_loop_closures: 1
    max_false_loop_closures: 0
    min_image_recall_at_100p: 0.711  # strictly above DBoW2's 0.71 (issue 13)
splintr:
  compare: {threshold: 0.7}
  ridges:
    object:
      objects:
        "IAI logo": ../assets/objects/iai_logo.png
        "UGA CS logo": ../assets/objects/uga_cs_logo.png
        "exit sign": ../assets/objects/exit_sign.png
        "IAI sign": ../assets/objects/iai_sign.png
        "elevator sign": ../assets/objects/elevator_sign.png
      cascades:
        "IAI logo": ../assets/cascades/iai_logo.xml
        "UGA CS logo": ../assets/cascades/uga_cs_logo.xml
        "exit sign": ../assets/cascades/exit_sign.xml
        "emergency light": ../assets/cascades/emergency_light.xml
      # The emergency light's window is 32x12: a 24 px square minimum would skip most of them.
      cascade_min_size_px: 12
