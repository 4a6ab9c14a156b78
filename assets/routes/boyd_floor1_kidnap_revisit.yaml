# Route on assets/hallways/boyd_floor1 for the kidnapped-robot scenario: 7 m east along the
# outer hallway's south leg (mapping it), then a kidnap (teleport; odometry is not told) back
# to x = 2 facing east — a place already mapped — and 4 m on over the mapped stretch, so the
# whole-map search (thesis §5.2.3) can relocalize. Metres / radians in W (REP-103).
start: {x: 1.0, y: 0.0, yaw: 0.0}
step_m: 1.0
waypoints:
  - {x: 8.0, y: 0.0}
  - kidnap: {x: 2.0, y: 0.0, yaw: 0.0}
  - {x: 6.0, y: 0.0}
