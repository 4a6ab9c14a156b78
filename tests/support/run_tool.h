// Runs a command line as a child process (popen) and captures its exit code, stdout and
// stderr (stderr through a file in `dir`), for tests of the CLIs.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

#include "temp_dir.h"

namespace splintr::testing {

struct ToolResult {
  int code = -1;    // exit code, -1 when killed by a signal or not started
  std::string out;  // stdout
  std::string err;  // stderr
};

// `command` is the program and its arguments, as a shell would read them.
inline ToolResult RunTool(const std::string& command, const TempDir& dir) {
  const std::string err_path = dir / "stderr.txt";
  const std::string cmd = command + " 2>" + err_path;
  ToolResult r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = ::pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = Slurp(err_path);
  return r;
}

}  // namespace splintr::testing
