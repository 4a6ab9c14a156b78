# sim/robot_create tests: pure functions are `unit`, Bullet runs are `integration`.
splintr_add_test(robot_create_unit_tests unit
  SOURCES explore_test.cpp route_test.cpp options_test.cpp
  LIBS sim_robot_create)
splintr_add_test(robot_create_physics_tests integration
  SOURCES create_test.cpp behaviours_test.cpp
  LIBS sim_robot_create)
# The Create in the shipped worlds' own static collision (needs sim_world; no renderer).
splintr_add_test(robot_create_world_tests integration
    SOURCES create_world_test.cpp furniture_collision_test.cpp route_generate_test.cpp
    LIBS sim_robot_create sim_world)
# `splintr-sim drive` end to end (renders through OSMesa): outputs, determinism, bad input.
splintr_add_test(robot_create_drive_cli_tests integration
    SOURCES drive_cli_test.cpp
    LIBS sim_robot_create)
  target_compile_definitions(robot_create_drive_cli_tests PRIVATE
    SPLINTR_SIM_EXE="$<TARGET_FILE:splintr-sim>")
  add_dependencies(robot_create_drive_cli_tests splintr-sim)
