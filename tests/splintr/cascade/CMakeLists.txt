# The Haar cascade trainer (issue 7): features, boosting, .vec and option/input checks (unit);
# a tiny cascade trained end to end and checked against cv::CascadeClassifier, and the CLI
# (integration).
splintr_add_test(cascade_tests unit
  SOURCES haar_test.cpp boost_test.cpp vec_test.cpp train_options_test.cpp
  LIBS splintr_cascade)
splintr_add_test(cascade_e2e_tests integration
  SOURCES cascade_e2e_test.cpp synth.cpp
  LIBS splintr_cascade)
splintr_add_test(cascade_cli_tests integration
  SOURCES cli_test.cpp synth.cpp
  LIBS splintr_cascade nlohmann_json::nlohmann_json)
target_compile_definitions(cascade_cli_tests PRIVATE SPLINTR_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
add_dependencies(cascade_cli_tests splintr)
