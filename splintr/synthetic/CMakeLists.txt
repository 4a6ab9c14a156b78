# Synthetic images for tests, benchmarks and the demo; never linked into the core.
add_library(splintr_synthetic src/synthetic.cpp)
target_include_directories(splintr_synthetic PUBLIC include)
target_link_libraries(splintr_synthetic PUBLIC ${OpenCV_LIBS})
