# Route on assets/hallways/aliasing_corridor (corridor "hall" from (0, 0) to (30, 0), 2 m
# wide, identical doors every 3 m on both sides that differ only in their numbers): walk
# 19 m east with a capture stop every metre, turn and walk 12 m back. Every stop of the way
# back revisits a mapped place, seen from the other direction. Metres / radians in W.
start: {x: 1.0, y: 0.0, yaw: 0.0}
step_m: 1.0
waypoints:
  - {x: 20.0, y: 0.0}
  - {x: 8.0, y: 0.0}
