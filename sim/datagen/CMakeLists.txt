# sim/datagen: synthetic cascade training and evaluation data (issue 7) rendered with
# sim/render; writes OpenCV's formats (info.dat, bg.txt, the createsamples .vec via
# splintr_cascade). Joins sim and the core's cascade data formats, like testbed/.
add_library(sim_datagen STATIC src/cascade_data.cpp)
target_include_directories(sim_datagen PUBLIC include)
target_link_libraries(sim_datagen
  PUBLIC sim_world
  PRIVATE sim_render splintr_cascade nlohmann_json::nlohmann_json yaml-cpp)
