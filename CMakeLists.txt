cmake_minimum_required(VERSION 3.22)
project(splintr VERSION 0.1.0 LANGUAGES C CXX)

# C++20 for designated initializers of Options structs.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# Every executable lands in build/bin, every library in build/lib.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

add_compile_options(-Wall -Wextra)
# No fused multiply-add contraction (GCC contracts by default wherever the target has FMA, Clang
# within an expression): the floats then follow the source, and vectorised code that spells the
# scalar operations out (the camera's exposure, the candidate index's dot products) gives the
# scalar code's results under any -march.
add_compile_options(-ffp-contract=off)

# Absolute source root, for tests and tools that read checked-in data.
add_compile_definitions(SPLINTR_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
include(SplintrDeps)

# The fuzz build (issue 14; scripts/fuzz configures it with clang 14 into build-fuzz/): every
# library instrumented for libFuzzer, AddressSanitizer and UBSan; the harnesses in fuzz/.
option(SPLINTR_FUZZ "Build the libFuzzer harnesses in fuzz/ (clang only)" OFF)
if(SPLINTR_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

enable_testing()
find_package(Catch2 REQUIRED)
include(Catch)

# One library per module, bottom to top (README "Layout"): common, the core, the simulator,
# then what joins them (testbed), the apps; tests/ mirrors the same list.
set(SPLINTR_MODULES common splintr sim/world sim/camera sim/render sim/robot_create sim/config testbed
                    testbed/datagen apps)
foreach(module ${SPLINTR_MODULES})
  add_subdirectory(${module})
endforeach()
add_subdirectory(tests)
add_subdirectory(bench)
if(SPLINTR_FUZZ)
  add_subdirectory(fuzz)
endif()
