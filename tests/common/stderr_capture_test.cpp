// common/stderr_capture.h: what a library prints on fd 2 during a call is captured, folded
// into one line, and stderr is restored afterwards.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "common/stderr_capture.h"

namespace {
ino_t Fd2Inode() {
  struct stat st {};
  REQUIRE(::fstat(2, &st) == 0);
  return st.st_ino;
}
}  // namespace

TEST_CASE("StderrCapture takes what stdio, iostreams and write(2) print, newlines folded", "[stderr]") {
  const ino_t before = Fd2Inode();
  std::string text;
  {
    common::StderrCapture capture;
    CHECK(Fd2Inode() != before);
    std::fprintf(stderr, "libpng warning: iCCP: known incorrect sRGB profile\n");
    std::cerr << "second line\n";
    const char raw[] = "third\n\n";
    CHECK(::write(2, raw, sizeof(raw) - 1) == static_cast<ssize_t>(sizeof(raw) - 1));
    text = capture.Finish();
    CHECK(Fd2Inode() == before);  // restored at Finish
    CHECK(capture.Finish().empty());
  }
  CHECK(text == "libpng warning: iCCP: known incorrect sRGB profile; second line; third");
  CHECK(Fd2Inode() == before);
}

TEST_CASE("StderrCapture: nothing printed gives an empty string; the destructor restores stderr", "[stderr]") {
  const ino_t before = Fd2Inode();
  {
    common::StderrCapture capture;
    CHECK(Fd2Inode() != before);
  }
  CHECK(Fd2Inode() == before);
  common::StderrCapture again;  // a second capture after the first one ended
  CHECK(again.Finish().empty());
}
