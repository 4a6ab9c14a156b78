# Benchmarks print tables; they are never part of ctest.
add_executable(bench_fingerprint bench_fingerprint.cpp)
target_link_libraries(bench_fingerprint PRIVATE splintr_core splintr_synthetic)
add_subdirectory(sim_render)
add_subdirectory(sim_robot)
add_subdirectory(text)
add_subdirectory(slam)
add_subdirectory(step)
