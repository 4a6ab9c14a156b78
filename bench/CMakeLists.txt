# Benchmarks print tables; they are never part of ctest.
add_executable(bench_fingerprint bench_fingerprint.cpp)
target_link_libraries(bench_fingerprint PRIVATE splintr_core splintr_synthetic)
foreach(sub sim_render sim_robot)
  if(SPLINTR_WITH_SIM AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
