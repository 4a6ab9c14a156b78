// Shared by the simulator's libFuzzer harnesses: what counts as a clean rejection, and a
// scratch directory per process.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <opencv2/core.hpp>
#include <yaml-cpp/exceptions.h>

#include "common/errors.h"

namespace fuzz {

// Runs `f`; the errors apps/common/app_main.cpp turns into one line and exit 2 (bad input)
// are a clean outcome and swallowed. Anything else (another exception, a crash, a sanitizer
// report) escapes and is a finding: an uncaught exception aborts, which libFuzzer records.
template <typename F>
void CleanRejectionsOnly(F&& f) {
  try {
    f();
  } catch (const common::InputError&) {
  } catch (const cv::Exception&) {
  } catch (const YAML::Exception&) {
  } catch (const std::filesystem::filesystem_error&) {
  }
}

// A fresh directory under the system temp dir, one per process (made once).
inline const std::filesystem::path& ScratchDir(const char* name) {
  static const std::filesystem::path dir = [name] {
    const auto p = std::filesystem::temp_directory_path() /
                   (std::string("splintr_fuzz_") + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(p);
    std::filesystem::create_directories(p);
    return p;
  }();
  return dir;
}

inline void WriteBytes(const std::filesystem::path& p, const uint8_t* data, size_t size) {
  std::ofstream(p, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

}  // namespace fuzz
