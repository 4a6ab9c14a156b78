# bench_text: recall, false sentences, baseline and timing of the text ridge (markdown tables).
add_executable(bench_text bench_text.cpp ${CMAKE_SOURCE_DIR}/tests/splintr/text/sign_scenes.cpp
  ${CMAKE_SOURCE_DIR}/tests/splintr/text/real_set.cpp)
target_compile_definitions(bench_text PRIVATE SPLINTR_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_include_directories(bench_text PRIVATE ${CMAKE_SOURCE_DIR}/tests/splintr/text)
target_link_libraries(bench_text PRIVATE splintr_core bench_args)
