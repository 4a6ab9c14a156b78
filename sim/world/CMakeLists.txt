# sim/world: floor-plan building (and its opt-in dressing), glTF/assimp loading, ground truth,
# static collision.
# Depends on OpenCV (textures, freetype text), tinygltf, assimp, minizip (furniture catalogs),
# yaml-cpp, GLM — never splintr/.
add_library(sim_world STATIC
  src/world.cpp
  src/textures.cpp
  src/plan.cpp
  src/gltf_io.cpp
  src/assimp_io.cpp
  src/ground_truth_io.cpp
  src/attribution_io.cpp
  src/sh3f.cpp
  src/furniture.cpp
  src/flyers.cpp
  src/dressing_plan.cpp
  src/dressing.cpp
  src/dressing_textures.cpp
  src/generate.cpp
)
target_include_directories(sim_world PUBLIC include PRIVATE src)
target_link_libraries(sim_world
  PUBLIC splintr_common glm::glm ${OpenCV_LIBS}
  PRIVATE yaml-cpp TinyGLTF::TinyGLTF assimp::assimp PkgConfig::MINIZIP)
