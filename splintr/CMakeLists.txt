# The SPLINTR core: ridges, fingerprint, comparison. Depends on common/, never on sim/.
add_library(splintr_core
  src/scene.cpp
  src/bytes.cpp
  src/kdtree.cpp
  src/page_cache.cpp
  src/ridge.cpp
  src/view_layout.cpp
  src/compare_context.cpp
  src/describe.cpp
  src/keypoint_ridge.cpp
  src/object_ridge.cpp
  src/text_ridge.cpp
  src/color_ridge.cpp
  src/line_ridge.cpp
  src/registry.cpp
  src/fingerprint.cpp
  src/compare.cpp
  src/learned_weights.cpp
  src/config.cpp
)
target_include_directories(splintr_core PUBLIC include PRIVATE src)
target_link_libraries(splintr_core
  PUBLIC splintr_common ${OpenCV_LIBS} yaml-cpp nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::FLANN Threads::Threads Eigen3::Eigen ZLIB::ZLIB)
add_subdirectory(synthetic)

# The text recognition pipeline (thesis 3.4) adds its sources and Tesseract here.
include(${CMAKE_CURRENT_SOURCE_DIR}/src/text/sources.cmake)
add_subdirectory(slam)
add_subdirectory(cascade)
