# splintr_common: the floor every module stands on (options visitor and validation, errors,
# atomic file writes, seeded RNG, number formatting, JSON helpers, logging). Depends on no
# module of ours.
add_library(splintr_common
  src/errors.cpp
  src/file.cpp
  src/format.cpp
  src/json.cpp
  src/lock.cpp
  src/log.cpp
  src/options.cpp
  src/process.cpp
  src/stderr_capture.cpp
  src/threads.cpp
  src/tum.cpp
)
target_include_directories(splintr_common PUBLIC include)
target_link_libraries(splintr_common PUBLIC yaml-cpp nlohmann_json::nlohmann_json PRIVATE ${CMAKE_DL_LIBS})
