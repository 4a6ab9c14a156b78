# Route on assets/hallways/cascade_eval (a training world for the learned weights, issue 13;
# also the cascades' held-out world): the main hall east, back to the T-junction, up the wing,
# along the annex and back, down the wing and west along the main hall. Metres / radians in W.
start: {x: 1.0, y: 0.0, yaw: 0.0}
step_m: 1.0
waypoints:
  - {x: 17.0, y: 0.0}
  - {x: 9.0, y: 0.0}
  - {x: 9.0, y: 11.0}
  - {x: 2.0, y: 11.0}
  - {x: 9.0, y: 11.0}
  - {x: 9.0, y: 0.0}
  - {x: 1.0, y: 0.0}
