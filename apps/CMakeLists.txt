add_subdirectory(splintr)
if(SPLINTR_WITH_SIM AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/splintr-sim/CMakeLists.txt)
  add_subdirectory(splintr-sim)
endif()
