# A 3 m walk down assets/hallways/aliasing_corridor (corridor "hall" along +x), a capture stop
# every metre: the shortest route a sweep test can run in seconds. Metres / radians in W.
start: {x: 1.0, y: 0.0, yaw: 0.0}
step_m: 1.0
waypoints:
  - {x: 4.0, y: 0.0}
