# Scenario loading, scoring and the runner end to end (real Bullet, OSMesa, SPLINTR, SQLite).
splintr_add_test(testbed_tests scenario
  SOURCES scenario_test.cpp runner_test.cpp
  LIBS splintr_testbed nlohmann_json::nlohmann_json)
target_compile_definitions(testbed_tests PRIVATE SPLINTR_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
add_dependencies(testbed_tests splintr-sim)
