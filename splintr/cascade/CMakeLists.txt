# splintr_cascade: cascade training data formats and the in-project Haar cascade trainer
# (issue 7). Depends on splintr_core only.
add_library(splintr_cascade
  src/vec.cpp
  src/haar.cpp
  src/cascade.cpp
  src/boost.cpp
  src/train.cpp
  src/eval.cpp)
target_include_directories(splintr_cascade PUBLIC include)
target_link_libraries(splintr_cascade PUBLIC splintr_core ${OpenCV_LIBS} PRIVATE Threads::Threads)
