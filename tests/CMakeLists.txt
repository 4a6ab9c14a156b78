# Catch2 v2 main, compiled once for every test executable.
add_library(splintr_catch_main STATIC catch_main.cpp)
target_link_libraries(splintr_catch_main PUBLIC Catch2::Catch2)

# splintr_add_test(NAME LABEL SOURCES... LIBS ...): one executable, tests discovered
# into ctest with the given label (unit, integration or scenario).
function(splintr_add_test name label)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE splintr_catch_main ${T_LIBS})
  catch_discover_tests(${name}
    TEST_PREFIX "${name}:"
    PROPERTIES LABELS ${label} TIMEOUT 900
    DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(splintr)
foreach(module ${SPLINTR_MODULES} apps)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
