// What third-party libraries (libpng, libjpeg, OpenCV's codecs, assimp's loaders) print on
// stderr while one call runs, captured so it can be folded into our one line or logged,
// instead of preceding it (issue 14: stderr carries one line).
#pragma once

#include <cstdio>
#include <mutex>
#include <string>

namespace common {

// Redirects file descriptor 2 into a temporary file from construction until Finish() (or
// destruction). One capture at a time in the process (a static mutex is held); not
// re-entrant. Anything other threads print meanwhile is captured too, so keep the captured
// call short (one image decode).
class StderrCapture {
 public:
  StderrCapture();
  ~StderrCapture();
  StderrCapture(const StderrCapture&) = delete;
  StderrCapture& operator=(const StderrCapture&) = delete;

  // Restores stderr and returns what was printed (at most 4096 bytes), newlines folded into
  // "; " and trailing separators trimmed. Later calls return "".
  std::string Finish();

 private:
  std::lock_guard<std::mutex> lock_;
  std::FILE* file_ = nullptr;
  int saved_ = -1;
};

}  // namespace common
