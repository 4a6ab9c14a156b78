# Unit tests of common/, one file per source unit.
splintr_add_test(common_tests unit
  SOURCES options_test.cpp yaml_hostile_test.cpp format_test.cpp rng_test.cpp json_test.cpp log_test.cpp file_test.cpp lock_test.cpp stderr_capture_test.cpp process_test.cpp tum_test.cpp
  LIBS splintr_common yaml-cpp)
