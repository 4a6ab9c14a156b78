# Route on assets/hallways/boyd_floor1: the default loop (outer hallway's south leg, the
# elevator connector, the inner hallway back to the start), then on along the south leg to
# x = 5 m, so the stops at x = 2..5 m — doors 1101 and 1103 on the left — are visited twice.
# For the door_state and lighting scenarios. Metres / radians in W (REP-103).
start: {x: 1.0, y: 0.0, yaw: 0.0}
step_m: 1.0
waypoints:
  - {x: 11.0, y: 0.0}
  - {x: 11.0, y: 9.0}
  - {x: 0.0, y: 9.0}
  - {x: 0.0, y: 0.0}
  - {x: 5.0, y: 0.0}
