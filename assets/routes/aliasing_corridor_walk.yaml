# Route on assets/hallways/aliasing_corridor (corridor "hall" from (0, 0) to (30, 0), 2 m
# wide): start 1 m in, walk 4 m east with a capture stop every metre (thesis §5.2.6), then
# turn back and return 2 m. Metres / radians in the world frame W (REP-103).
start: {x: 1.0, y: 0.0, yaw: 0.0}
step_m: 1.0
waypoints:
  - {x: 5.0, y: 0.0}
  - {x: 3.0, y: 0.0}
