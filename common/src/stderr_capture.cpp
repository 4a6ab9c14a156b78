#include "common/stderr_capture.h"

#include <unistd.h>

#include <iostream>

namespace common {

namespace {
std::mutex& CaptureMutex() {
  static std::mutex m;
  return m;
}
}  // namespace

StderrCapture::StderrCapture() : lock_(CaptureMutex()) {
  std::fflush(stderr);
  std::cerr.flush();
  file_ = std::tmpfile();
  if (file_) saved_ = ::dup(2);
  if (saved_ >= 0 && ::dup2(::fileno(file_), 2) < 0) {
    ::close(saved_);
    saved_ = -1;
  }
}

StderrCapture::~StderrCapture() { Finish(); }

std::string StderrCapture::Finish() {
  std::string text;
  if (saved_ >= 0) {
    std::fflush(stderr);
    std::cerr.flush();
    ::dup2(saved_, 2);
    ::close(saved_);
    saved_ = -1;
    std::rewind(file_);
    char buf[512];
    for (size_t n; (n = std::fread(buf, 1, sizeof(buf), file_)) > 0 && text.size() < 4096;) text.append(buf, n);
  }
  if (file_) {
    std::fclose(file_);
    file_ = nullptr;
  }
  std::string out;
  for (char c : text) {
    if (c == '\n' || c == '\r') {
      if (!out.empty() && out.back() != ' ') out += "; ";
    } else {
      out += c;
    }
  }
  while (!out.empty() && (out.back() == ' ' || out.back() == ';')) out.pop_back();
  return out;
}

}  // namespace common
