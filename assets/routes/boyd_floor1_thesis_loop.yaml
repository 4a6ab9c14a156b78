# Route on assets/hallways/boyd_floor1 after the thesis's Boyd run (§5.2.6, Fig. 5.4): start in
# the inner (IAI) hallway's west leg, along it and its north leg (the thesis's "quite textured"
# locations 2-17), down the outer hallway's east leg and back west along its south leg (the
# cinder-block locations 25-53), then north into the inner hallway again, past the start
# (locations 60-67; the thesis's loop closed there, node 60 -> node 3). 68 stops a metre apart.
# Metres / radians in W (REP-103).
start: {x: 0.0, y: 1.0, yaw: 1.5707963267948966}
step_m: 1.0
waypoints:
  - {x: 0.0, y: 9.0}
  - {x: 22.0, y: 9.0}
  - {x: 22.0, y: 0.0}
  - {x: 0.0, y: 0.0}
  - {x: 0.0, y: 6.0}
