# The simulator's fuzzers (issue 14), included by fuzz/CMakeLists.txt: the floor-plan loader
# and builder, the scenario loader, and the glTF/OBJ world loader. Seed corpora in
# fuzz/corpus/<name>/.
splintr_fuzzer(NAME plan SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/plan_fuzz.cpp LIBS sim_world)
splintr_fuzzer(NAME scenario SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/scenario_fuzz.cpp LIBS splintr_testbed)
splintr_fuzzer(NAME world SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/world_fuzz.cpp LIBS sim_world ${OpenCV_LIBS})
