# The recognized-text pipeline (thesis 3.4): detection, focus of attention, Tesseract, validation.
target_sources(splintr_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/detector.cpp
  ${CMAKE_CURRENT_LIST_DIR}/focus.cpp
  ${CMAKE_CURRENT_LIST_DIR}/layout.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ocr.cpp
  ${CMAKE_CURRENT_LIST_DIR}/pipeline.cpp
  ${CMAKE_CURRENT_LIST_DIR}/validation.cpp)
target_link_libraries(splintr_core PRIVATE PkgConfig::TESSERACT)
