# Route on assets/hallways/furniture_demo (a training world, issue 13): the hallway east and
# back west. Metres / radians in W.
start: {x: 1.0, y: 0.0, yaw: 0.0}
step_m: 1.0
waypoints:
  - {x: 13.0, y: 0.0}
  - {x: 1.0, y: 0.0}
