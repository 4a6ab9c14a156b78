splintr_add_test(sim_world_tests unit SOURCES world_test.cpp LIBS sim_world)
splintr_add_test(sim_plan_tests unit SOURCES plan_test.cpp LIBS sim_world)
splintr_add_test(sim_world_io_tests integration SOURCES world_io_test.cpp LIBS sim_world)
splintr_add_test(sim_build_world_cli_tests integration SOURCES build_world_cli_test.cpp LIBS sim_world)
target_compile_definitions(sim_build_world_cli_tests PRIVATE SPLINTR_SIM_BIN="${CMAKE_BINARY_DIR}/bin/splintr-sim")
add_dependencies(sim_build_world_cli_tests splintr-sim)
# Furniture models, photo posters and flyer boards: they read Debian's catalogs, photographs,
# fonts and corpora, so integration; flyers_test checks the layouts of sim/world/src/flyers.h.
splintr_add_test(sim_furniture_tests integration SOURCES furniture_test.cpp flyers_test.cpp LIBS sim_world)
target_include_directories(sim_furniture_tests PRIVATE ${CMAKE_SOURCE_DIR}/sim/world/src)
splintr_add_test(sim_dressing_plan_tests unit SOURCES dressing_plan_test.cpp LIBS sim_world)
splintr_add_test(sim_dressing_tests integration SOURCES dressing_test.cpp fire_door_test.cpp LIBS sim_world)
splintr_add_test(sim_generate_tests integration SOURCES generate_test.cpp LIBS sim_world)
