# Route on assets/hallways/elevator_lobbies: two lobbies alike in everything but paint colour
# (thesis §4.2, Fig. 4.2), on different floors (y = 0 and y = 20). Walk the fifth-floor
# lobby, be carried (kidnapped) to the sixth floor and walk it, then be carried back to the
# fifth floor and walk it again. Metres / radians in W.
start: {x: 1.0, y: 0.0, yaw: 0.0}
step_m: 1.0
waypoints:
  - {x: 7.0, y: 0.0}
  - kidnap: {x: 1.0, y: 20.0, yaw: 0.0}
  - {x: 7.0, y: 20.0}
  - kidnap: {x: 1.0, y: 0.0, yaw: 0.0}
  - {x: 5.0, y: 0.0}
