# Route on assets/hallways/boyd_floor1: the outer hallway's south leg from (1, 0) east to the
# elevator connector at x = 11, north through the connector to the inner hallway (y = 9),
# west along it, south down the inner west leg and back to the start — a loop closure, with a
# capture stop every metre (thesis §5.2.6). Metres / radians in W (REP-103).
start: {x: 1.0, y: 0.0, yaw: 0.0}
step_m: 1.0
waypoints:
  - {x: 11.0, y: 0.0}
  - {x: 11.0, y: 9.0}
  - {x: 0.0, y: 9.0}
  - {x: 0.0, y: 0.0}
  - {x: 1.0, y: 0.0}
