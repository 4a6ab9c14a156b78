# bench_step (issue 18): a scenario's whole step against one SIFT pass (markdown table).
add_executable(bench_step bench_step.cpp)
target_link_libraries(bench_step PRIVATE splintr_testbed bench_args)
target_compile_definitions(bench_step PRIVATE SPLINTR_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
