# sim_robot_create: a Bullet iRobot Create (physics, sensors, behaviours, routes, explore).
# Physics only: no renderer. Uses sim/world's headers for CollisionTriangles (and links
# sim_world when that library exists).
add_library(sim_robot_create
  src/create.cpp
  src/behaviours.cpp
  src/explore.cpp
  src/route.cpp
  src/yaml_fields.cpp
)
target_include_directories(sim_robot_create
  PUBLIC include ${CMAKE_CURRENT_SOURCE_DIR}/../world/include
  PRIVATE src)
target_include_directories(sim_robot_create SYSTEM PUBLIC ${BULLET_INCLUDE_DIRS})
target_link_libraries(sim_robot_create
  PUBLIC opencv_core yaml-cpp ${BULLET_LIBRARIES})
if(TARGET glm::glm)
  target_link_libraries(sim_robot_create PUBLIC glm::glm)
endif()
if(TARGET sim_world)
  target_link_libraries(sim_robot_create PUBLIC sim_world)
endif()
