# Text ridge (thesis 3.4): unit tests of the validation rules, options and errors;
# integration tests of recognition quality on rendered signs (real Tesseract).
splintr_add_test(text_validation_tests unit
  SOURCES validation_test.cpp focus_test.cpp
  LIBS splintr_core)
splintr_add_test(text_recognition_tests integration
  SOURCES pipeline_test.cpp sign_scenes.cpp
  LIBS splintr_core splintr_synthetic)
