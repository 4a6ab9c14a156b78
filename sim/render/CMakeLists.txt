# sim/render: OSMesa (GL 4.5 core, llvmpipe) webcam + Kinect-like depth + label renderer,
# drawing through the cameras of sim/camera.
add_library(sim_render STATIC
  src/renderer.cpp
  src/options.cpp
  src/props_in_view.cpp
  src/webcam_model.cpp
)
target_include_directories(sim_render PUBLIC include PRIVATE src)
target_link_libraries(sim_render PUBLIC splintr_common sim_camera sim_world ${OpenCV_LIBS} PRIVATE PkgConfig::OSMESA)
