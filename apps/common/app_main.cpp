#include "app_main.h"

#include <cstdio>
#include <filesystem>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/core/utils/logger.hpp>
#include <yaml-cpp/exceptions.h>

#include "common/errors.h"
#include "common/log.h"
#include "splintr/text/ocr.h"

namespace apps {
namespace {

// One line: newlines in a library's message become spaces.
std::string OneLine(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

int Fail(const char* program, const char* kind, const std::string& message, int status) {
  std::fprintf(stderr, "%s: %s: %s\n", program, kind, OneLine(message).c_str());
  return status;
}

}  // namespace

int RunApp(const char* program, CLI::App& app, int argc, char** argv, const std::function<int()>& run) {
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  // OpenCV's own error printing off too (OPENCV_DUMP_ERRORS): its exceptions still arrive here
  // and become our one line.
  cv::redirectError([](int, const char*, const char*, const char*, int, void*) { return 0; });
  common::SetLogSink(common::StderrSink(program, common::LogLevel::kWarning));
  splintr::text::ConfigureTesseractProcess();
  try {
    app.parse(argc, argv);
    return run ? run() : 0;
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return Fail(program, "error", std::string(e.what()) + " (see --help)", 2);
  } catch (const common::InputError& e) {
    return Fail(program, "error", e.what(), 2);
  } catch (const cv::Exception& e) {
    return Fail(program, "error", "OpenCV: " + e.err + " (" + e.func + ")", 2);
  } catch (const YAML::Exception& e) {
    return Fail(program, "error", "YAML: " + e.msg, 2);
  } catch (const std::filesystem::filesystem_error& e) {
    return Fail(program, "error", e.what(), 2);
  } catch (const std::exception& e) {
    // Not 1: a run exits 1 only when its expectations fail with every output written, and a
    // sweep counts such a task as finished (testbed::TaskFinished).
    return Fail(program, "internal error", e.what(), kInternalErrorStatus);
  }
}

}  // namespace apps
