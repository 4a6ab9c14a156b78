# bench_robot: physics steps per second and seconds per capture routine (physics only, and
# with OSMesa rendering when sim_render is built). Prints a markdown table; not in ctest.
add_executable(bench_robot bench_robot.cpp)
target_link_libraries(bench_robot PRIVATE sim_robot_create)
if(TARGET sim_render AND TARGET sim_world)
  target_compile_definitions(bench_robot PRIVATE BENCH_ROBOT_WITH_RENDER=1)
  target_link_libraries(bench_robot PRIVATE sim_render sim_world)
endif()
