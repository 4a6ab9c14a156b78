# The scenario of tiny_generated_sweep.yaml's buildings: four stops, the thesis profile alone,
# no baselines, the 640x480 views only, no image-level protocol (a run takes seconds). Its
# `world` and `route` are replaced per building by `splintr-sim sweep`; the ones here only
# let the file load by itself.
name: tiny_generated
seed: 1
world: aliasing_corridor
route: tiny_route.yaml
max_stops: 4
views: [left, right]
frames: false
profiles: [thesis]
baselines: []
score: {image_level: false}
sim:
  webcam: {color: {high_res: false}}
