# The smallest scenario of the sweep tests (tests/testbed/sweep_*): four stops in the aliasing
# corridor, the thesis profile alone, no baselines, the 640x480 views only (no companions, so
# no text ridge input), no image-level protocol. A run takes seconds.
name: tiny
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
