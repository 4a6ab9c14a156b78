# Route on assets/hallways/boyd_floor1: 4 m east along the outer hallway, then a kidnap
# (teleport; odometry is not told) to the inner hallway's west leg facing north, and 3 m on.
# For relocalization tests. Metres / radians in W (REP-103).
start: {x: 2.0, y: 0.0, yaw: 0.0}
step_m: 1.0
waypoints:
  - {x: 6.0, y: 0.0}
  - kidnap: {x: 0.0, y: 4.0, yaw: 1.5707963}
  - {x: 0.0, y: 7.0}
