# Paint colour only (thesis §4.2, Fig. 4.2): two elevator lobbies on different floors, alike
# in everything but their paint. The robot walks the fifth-floor lobby, is carried to the
# sixth (a kidnap), walks it, and is carried back to the fifth. The sixth-floor lobby must
# not be taken for the fifth (the colour ridge and the "keypoints agree, colour disagrees"
# warning); back on the fifth floor, the kidnap search should relocalize the robot.
name: elevator_lobbies
seed: 1
world: elevator_lobbies
route: ../assets/routes/elevator_lobbies_tour.yaml
views: [left, right]
baselines: [keypoint_only, colour_only, bow]
expect:
  max_false_loop_closures: 0     # the sixth-floor lobby is never taken for the fifth
  relocalize_within_steps: 3     # back on the fifth floor (the kidnap onto mapped ground)
goals:
  - profile: verified            # issue 13: no false loop closure
    max_false_loop_closures: 0
splintr:
  slam: {kidnap_search: true}
