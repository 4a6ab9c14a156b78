# The light level changed between visits: the default loop and on past the start, with the
# hallway's lights dimmed to 60% while the robot is in the inner hallway (step 20), so the
# second visit of the south leg sees the same places darker. The colour ridge's HSV
# histograms and the keypoint ridge should be robust to it (thesis §3.5).
name: lighting
seed: 1
world: boyd_floor1
route: ../assets/routes/boyd_floor1_loop_revisit.yaml
views: [left, right]
baselines: [keypoint_only, colour_only, bow]
light_level: 1.0
events:
  - {step: 20, light: 0.6}
expect: {}
goals:
  min_recall_at_100p: 0.9
  max_false_loop_closures: 0
