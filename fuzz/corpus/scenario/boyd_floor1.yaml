# The default scenario: the thesis's Boyd first-floor run (§5.2.6) in the simulated
# boyd_floor1 world. The robot drives the outer hallway's south leg, the elevator connector
# and the inner (IAI) hallway back to the start and on 4 m past it (the thesis's run, too,
# went on after its loop closed: 60 -> 3 of 67 locations), capturing four views every metre;
# SPLINTR gets the left and right views fused (§4.2.1), threshold 0.7. The inner loop should
# close; the repetitive outer hallway is where aliasing shows. The object ridge has an
# object database (SIFT recognition of reference images taken from the world's textures,
# assets/objects/) and the shipped Haar cascades (assets/cascades/, issue 7,
# docs/cascades.md); `--set splintr.ridges.object.enabled=false` runs without it.
name: boyd_floor1
seed: 1
world: boyd_floor1
route: ../assets/routes/boyd_floor1_loop_revisit.yaml
views: [left, right]
sim: {webcam: {color: {high_res: true}}}  # 1600x1200 companions for the text ridge
score: {tolerance_m: 1.5}
# The three baselines of issue 6, on the same steps.
baselines: [keypoint_only, keypoint_count, colour_only]
# What the run must meet (exit 1 otherwise).
expect:
  min_edge_recall: 0.5           # the map joins at least half the adjacencies it drove
# Issue 6's targets, reported against in the summary and the report.
goals:
  min_correct_loop_closures: 1   # the loop back to the start closes (thesis: 60 -> 3)
  min_recall_at_100p: 0.9
  min_edge_precision: 0.95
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
