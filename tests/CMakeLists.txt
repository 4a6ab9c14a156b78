# Catch2 v2 main, compiled once for every test executable.
add_library(splintr_catch_main STATIC catch_main.cpp)
target_link_libraries(splintr_catch_main PUBLIC Catch2::Catch2 splintr_common)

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

# One test folder per module, mirroring the source tree.
foreach(module ${SPLINTR_MODULES})
  add_subdirectory(${module})
endforeach()

# The module layering (README "Layout"): no module includes one above it.
find_program(SPLINTR_PYTHON3 python3 REQUIRED)
add_test(NAME layering COMMAND ${SPLINTR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/layering_test.py ${CMAKE_SOURCE_DIR})
set_tests_properties(layering PROPERTIES LABELS unit TIMEOUT 60)

# The scripts that build before they run check their arguments first: one line, exit 2, no build.
add_test(NAME scripts_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts_cli_test.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(scripts_cli PROPERTIES LABELS unit TIMEOUT 120)
