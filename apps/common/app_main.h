// The shared main of the apps (`splintr`, `splintr-sim`): process-wide set-up done once, the
// command line parsed, and one error policy.
//   - Set-up: OpenCV's own log lines off (our one-line errors replace them); library
//     messages (common::Log) at warning and above to stderr as "<program>: warning: ...";
//     Tesseract's OpenMP on one thread and Leptonica's messages into the log
//     (splintr::text::ConfigureTesseractProcess).
//   - Bad input — a common::InputError, a command-line error, or a library's own exception
//     about its input (OpenCV, yaml-cpp, std::filesystem) — is one line
//     "<program>: error: <message>" and exit 2.
//   - Anything else is a broken invariant: "<program>: internal error: <message>", exit 3
//     (kInternalErrorStatus; not 1, which a run gives only when its expectations fail with
//     every output written).
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace apps {

constexpr int kInternalErrorStatus = 3;

// Parses `argv` into `app` (whose subcommand callbacks may run), then calls `run` (may be
// empty) and returns its status, or the error policy's.
int RunApp(const char* program, CLI::App& app, int argc, char** argv, const std::function<int()>& run = {});

}  // namespace apps
