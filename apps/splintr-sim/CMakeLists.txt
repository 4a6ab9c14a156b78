# `splintr-sim`: the simulator's CLI (build-world, render, drive, run, export, cascade-data, config).
# Links everything: the simulator, the testbed and the core.
add_executable(splintr-sim main.cpp cmd_build_world.cpp cmd_generate.cpp cmd_render.cpp cmd_drive.cpp cmd_run.cpp cmd_export.cpp
                           cmd_cascade_data.cpp cmd_fidelity.cpp cmd_pairs.cpp cmd_config.cpp cmd_sweep.cpp)
target_include_directories(splintr-sim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(splintr-sim PRIVATE splintr_app sim_world sim_render sim_robot_create sim_config testbed_datagen splintr_testbed
                      splintr_core splintr_common CLI11::CLI11 yaml-cpp)
