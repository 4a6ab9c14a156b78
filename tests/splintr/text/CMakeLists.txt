# Text ridge (thesis 3.4): unit tests of the validation rules, options and errors;
# integration tests of recognition quality on rendered signs and on the real-photo set
# (tests/data/text_real, issue 17), real Tesseract.
splintr_add_test(text_validation_tests unit
  SOURCES validation_test.cpp focus_test.cpp
  LIBS splintr_core)
splintr_add_test(text_recognition_tests integration
  SOURCES pipeline_test.cpp real_set_test.cpp sign_scenes.cpp real_set.cpp
  LIBS splintr_core splintr_synthetic)
target_compile_definitions(text_recognition_tests PRIVATE SPLINTR_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
