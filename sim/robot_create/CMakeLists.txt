# sim_robot_create: a Bullet iRobot Create (physics, sensors, behaviours, routes, explore).
# Physics only: no renderer. Uses sim/world for CollisionTriangles and sim/camera for the
# cameras' mounts and the depth camera exploration reads.
add_library(sim_robot_create
  src/create.cpp
  src/behaviours.cpp
  src/explore.cpp
  src/route.cpp
  src/route_generate.cpp
)
target_include_directories(sim_robot_create
  PUBLIC include
  PRIVATE src)
target_include_directories(sim_robot_create SYSTEM PUBLIC ${BULLET_INCLUDE_DIRS})
target_link_libraries(sim_robot_create
  PUBLIC splintr_common sim_camera sim_world opencv_core glm::glm ${BULLET_LIBRARIES}
  PRIVATE yaml-cpp)
