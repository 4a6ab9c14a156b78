# Benchmarks print tables; their measurements are never part of ctest (their command-line
# errors are: bench_cli below).
# bench_args: the benchmarks' shared command line and error policy (bench/common/bench_args.h).
add_library(bench_args INTERFACE)
target_include_directories(bench_args INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(bench_args INTERFACE splintr_common)
add_executable(bench_fingerprint bench_fingerprint.cpp)
target_link_libraries(bench_fingerprint PRIVATE splintr_core splintr_synthetic bench_args)
add_subdirectory(sim_render)
add_subdirectory(sim_robot)
add_subdirectory(text)
add_subdirectory(slam)
add_subdirectory(step)
# The benchmarks' command-line errors (not their measurements): one line, exit 2.
add_test(NAME bench_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE_DIR:bench_slam>)
set_tests_properties(bench_cli PROPERTIES LABELS integration TIMEOUT 300)
