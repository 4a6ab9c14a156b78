# The default scenario: the thesis's Boyd first-floor run (§5.2.6) in the simulated
# boyd_floor1 world. The robot drives the outer hallway's south leg, the elevator connector
# and the inner (IAI) hallway back to the start, capturing four views every metre; SPLINTR
# gets the left and right views fused (§4.2.1), threshold 0.7.
name: boyd_floor1
seed: 1
world: boyd_floor1
route: ../assets/routes/boyd_floor1_loop.yaml
views: [left, right]
high_resolution: true
score: {tolerance_m: 1.5}
splintr:
  compare: {threshold: 0.7}
