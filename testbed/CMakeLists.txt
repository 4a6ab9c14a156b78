# The testbed: scenarios, the runner (sim -> SPLINTR -> map) and ground-truth scoring.
# The only module that depends on both sim/ and splintr/.
add_library(splintr_testbed src/scenario.cpp src/runner.cpp src/scorer.cpp src/report.cpp)
target_include_directories(splintr_testbed PUBLIC include)
target_link_libraries(splintr_testbed PUBLIC splintr_slam sim_render sim_robot_create sim_world
                      PRIVATE nlohmann_json::nlohmann_json yaml-cpp)
