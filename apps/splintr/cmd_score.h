// `splintr score`: a `splintr slam` run scored against ground truth (issue 19): a truth.json
// (exact) or a TUM trajectory, with the scorer `splintr-sim run` uses (testbed/replay.h).
#pragma once

#include <memory>

namespace CLI { class App; }

namespace splintr::cli {

// Registers the subcommand on `app` (not owned; it must outlive this); Run() executes it and
// returns the exit code. Throws common::InputError on bad input (missing run files, a bad
// truth file, a bad --set or --config, a map made with another configuration).
class ScoreCommand {
 public:
  explicit ScoreCommand(CLI::App* app);
  ~ScoreCommand();
  bool Parsed() const;
  int Run();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace splintr::cli
