# Route on assets/hallways/dressing_demo (a training world, issue 13): along the block leg
# and up the drywall leg, then back the way it came, so every stop of the way back revisits
# a place seen from the other direction. Metres / radians in W.
start: {x: 1.0, y: 0.0, yaw: 0.0}
step_m: 1.0
waypoints:
  - {x: 16.0, y: 0.0}
  - {x: 16.0, y: 11.0}
  - {x: 16.0, y: 0.0}
  - {x: 6.0, y: 0.0}
