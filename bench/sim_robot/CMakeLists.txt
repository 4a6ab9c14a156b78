# bench_robot: physics steps per second and seconds per capture routine (physics only, and
# with OSMesa rendering). Prints a markdown table; not in ctest.
add_executable(bench_robot bench_robot.cpp)
target_link_libraries(bench_robot PRIVATE sim_robot_create sim_render sim_world bench_args)
