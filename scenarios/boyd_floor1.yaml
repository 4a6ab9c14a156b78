# The default scenario: the thesis's Boyd first-floor run (§5.2.6) in the simulated
# boyd_floor1 world. The robot drives the outer hallway's south leg, the elevator connector
# and the inner (IAI) hallway back to the start and on 4 m past it (the thesis's run, too,
# went on after its loop closed: 60 -> 3 of 67 locations), capturing four views every metre;
# SPLINTR gets the left and right views fused (§4.2.1), threshold 0.7. The inner loop should
# close; the repetitive outer hallway is where aliasing shows.
name: boyd_floor1
seed: 1
world: boyd_floor1
route: ../assets/routes/boyd_floor1_loop_revisit.yaml
views: [left, right]
high_resolution: true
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
