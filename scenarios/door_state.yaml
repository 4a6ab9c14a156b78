# A door opened between visits (the thesis's node 9 vs 67: the same place with a door
# closed at the start and open at the end of the run). The robot drives the default loop
# and on along the south leg past doors 1101 and 1103, which are opened while it is in the
# inner hallway (step 20). Is the place still recognised?
name: door_state
seed: 1
world: boyd_floor1
route: ../assets/routes/boyd_floor1_loop_revisit.yaml
views: [left, right]
baselines: [keypoint_only, bow]
events:
  - {step: 20, door: "door 1101", state: open}
  - {step: 20, door: "door 1103", state: ajar}
expect: {}
goals:
  min_recall_at_100p: 0.9
  max_false_loop_closures: 0
