# The SLAM engine (scripted similarity), the map store and the Graphviz output.
splintr_add_test(splintr_slam_tests unit
  SOURCES engine_test.cpp store_test.cpp store_hostile_test.cpp graphviz_test.cpp profile_test.cpp
  LIBS splintr_slam splintr_synthetic SQLite::SQLite3 nlohmann_json::nlohmann_json)
# End to end on real fingerprints of generated image sequences.
splintr_add_test(splintr_slam_e2e_tests integration
  SOURCES slam_e2e_test.cpp
  LIBS splintr_slam splintr_synthetic)
# The visual vocabulary, the bag-of-words index and the candidate index (issue 15), on
# synthetic descriptors.
splintr_add_test(splintr_bow_tests unit
  SOURCES vocabulary_test.cpp bow_index_test.cpp candidate_index_test.cpp
  LIBS splintr_slam nlohmann_json::nlohmann_json)
