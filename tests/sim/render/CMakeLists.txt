splintr_add_test(test_sim_render_options unit SOURCES test_options.cpp LIBS sim_render yaml-cpp)
splintr_add_test(test_sim_renderer integration SOURCES test_renderer.cpp LIBS sim_render)
