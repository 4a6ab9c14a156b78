# End-to-end tests of the command-line tools, run as child processes.
splintr_add_test(splintr_cli_tests integration
  SOURCES splintr_cli_test.cpp
  LIBS splintr_synthetic nlohmann_json::nlohmann_json yaml-cpp)
target_compile_definitions(splintr_cli_tests PRIVATE SPLINTR_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
add_dependencies(splintr_cli_tests splintr splintr-demo-images)
# Hostile input (issue 14): bad values, files and maps, each one line and exit 2.
splintr_add_test(splintr_hostile_cli_tests integration
  SOURCES splintr_hostile_test.cpp
  LIBS splintr_synthetic nlohmann_json::nlohmann_json SQLite::SQLite3 ${OpenCV_LIBS})
target_compile_definitions(splintr_hostile_cli_tests PRIVATE SPLINTR_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
add_dependencies(splintr_hostile_cli_tests splintr)
splintr_add_test(splintr_sim_cli_tests integration
  SOURCES splintr_sim_cli_test.cpp
  LIBS sim_world nlohmann_json::nlohmann_json)
target_compile_definitions(splintr_sim_cli_tests PRIVATE SPLINTR_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
add_dependencies(splintr_sim_cli_tests splintr-sim)
# train-vocabulary (issue 15): a deterministic file, and bad input as one line, exit 2.
splintr_add_test(splintr_vocabulary_cli_tests integration
  SOURCES splintr_vocabulary_cli_test.cpp
  LIBS splintr_synthetic ${OpenCV_LIBS})
target_compile_definitions(splintr_vocabulary_cli_tests PRIVATE SPLINTR_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
add_dependencies(splintr_vocabulary_cli_tests splintr)
# Datasets in (issue 19): `splintr slam --tum / --images`, the TUM readers, bad datasets.
splintr_add_test(splintr_import_cli_tests integration
  SOURCES splintr_import_test.cpp
  LIBS splintr_common nlohmann_json::nlohmann_json)
target_compile_definitions(splintr_import_cli_tests PRIVATE SPLINTR_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
                           SPLINTR_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(splintr_import_cli_tests splintr splintr-demo-images)
# score (issue 19): a stored synthetic run scored; bad input as one line, exit 2.
splintr_add_test(splintr_score_cli_tests integration
  SOURCES splintr_score_cli_test.cpp
  LIBS splintr_slam splintr_synthetic nlohmann_json::nlohmann_json yaml-cpp ${OpenCV_LIBS})
target_compile_definitions(splintr_score_cli_tests PRIVATE SPLINTR_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
add_dependencies(splintr_score_cli_tests splintr)
# The apps' shared error policy (exit 2 for bad input, 3 for a broken invariant).
splintr_add_test(splintr_app_tests unit
  SOURCES app_main_test.cpp
  LIBS splintr_app splintr_common)
