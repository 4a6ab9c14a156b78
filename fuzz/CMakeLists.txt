# libFuzzer harnesses (issue 14), built only with -DSPLINTR_FUZZ=ON by clang 14 into a build
# directory of their own (scripts/fuzz: build-fuzz/). The top-level CMakeLists.txt instruments
# every library with -fsanitize=fuzzer-no-link,address,undefined in that build; a harness
# links -fsanitize=fuzzer (libFuzzer's main). Each harness's seed corpus is fuzz/corpus/NAME/.
#
#   splintr_fuzzer(NAME fingerprint SOURCES fingerprint_fuzz.cpp LIBS splintr_core)
#
# makes the executable build-fuzz/bin/fuzz_NAME.
function(splintr_fuzzer)
  cmake_parse_arguments(F "" "NAME" "SOURCES;LIBS" ${ARGN})
  if(NOT F_NAME OR NOT F_SOURCES)
    message(FATAL_ERROR "splintr_fuzzer needs NAME and SOURCES")
  endif()
  add_executable(fuzz_${F_NAME} ${F_SOURCES})
  target_link_libraries(fuzz_${F_NAME} PRIVATE ${F_LIBS})
  target_link_options(fuzz_${F_NAME} PRIVATE -fsanitize=fuzzer,address,undefined)
endfunction()

# The core's readers: fingerprint files, the SQLite map store (open + resume checks), the
# configuration YAML (common::ApplyYaml through Config and SlamConfig).
splintr_fuzzer(NAME fingerprint SOURCES fingerprint_fuzz.cpp LIBS splintr_core)
splintr_fuzzer(NAME map_store SOURCES map_store_fuzz.cpp LIBS splintr_slam)
splintr_fuzzer(NAME config_yaml SOURCES config_yaml_fuzz.cpp LIBS splintr_slam)
# The TUM RGB-D readers of `splintr slam --tum` and `splintr score` (issue 19).
splintr_fuzzer(NAME tum SOURCES tum_fuzz.cpp LIBS splintr_common ${OpenCV_LIBS})

# The simulator's harnesses (scenario, plan, glTF/OBJ world) live in their own file.
include(${CMAKE_CURRENT_SOURCE_DIR}/sim_fuzzers.cmake OPTIONAL)
