# `splintr`: the core's CLI (fingerprint, compare, config, ...). Links only the core and the
# sim-free scoring library (`splintr score`; never sim/, tests/layering_test.py).
add_executable(splintr main.cpp cmd_slam.cpp dataset_import.cpp cmd_score.cpp cmd_cascade.cpp cmd_vocabulary.cpp)
target_link_libraries(splintr PRIVATE splintr_app splintr_core splintr_slam splintr_cascade splintr_scoring)
target_include_directories(splintr PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# Synthetic demo scenes (deterministic images) for the CLI tests and quick manual tries.
add_executable(splintr-demo-images demo_images.cpp)
target_link_libraries(splintr-demo-images PRIVATE splintr_synthetic splintr_common)
