# sim/camera: one camera configuration (intrinsics, clip planes, mount X_RC, colour or Kinect
# depth sensor model) shared by sim/render (which draws through it) and sim/robot_create
# (which mounts it). Depends on common and GLM only.
add_library(sim_camera STATIC src/camera.cpp src/sensor_model.cpp)
target_include_directories(sim_camera PUBLIC include)
target_link_libraries(sim_camera PUBLIC splintr_common glm::glm)
