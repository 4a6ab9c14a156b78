# Unit tests of the core, one file per source unit.
splintr_add_test(splintr_core_tests unit
  SOURCES scene_test.cpp keypoint_ridge_test.cpp object_ridge_test.cpp
          color_ridge_test.cpp line_ridge_test.cpp text_ridge_test.cpp compare_test.cpp
          fingerprint_test.cpp config_test.cpp learned_weights_test.cpp view_layout_test.cpp
          hostile_input_test.cpp
  LIBS splintr_core splintr_synthetic)
# Paths in config files resolve relative to the file (cascades named in a scenario).
splintr_add_test(splintr_config_paths_tests unit SOURCES config_paths_test.cpp LIBS splintr_core)
add_subdirectory(text)
add_subdirectory(slam)
add_subdirectory(cascade)
