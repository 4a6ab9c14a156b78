# The scenario every building of sweeps/benchmark.yaml runs (issue 16): the thesis defaults
# and the verified profile, every baseline, the left and right views (thesis §4.2.1). Its
# `world` and `route` are replaced per building by `splintr-sim sweep`; the ones here only let
# the file load by itself.
name: benchmark
seed: 1
world: aliasing_corridor
route: ../tests/data/sweep/tiny_route.yaml
views: [left, right]
frames: false
profiles: [thesis, verified]
baselines: [keypoint_only, keypoint_count, colour_only, bow]
