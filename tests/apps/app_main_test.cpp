// The apps' shared error policy (apps::RunApp): bad input is one line and exit 2, a broken
// invariant one line and exit 3 (never 1, which a run keeps for "expectations not met").
#include <stdexcept>
#include <string>

#include <catch2/catch.hpp>

#include "app_main.h"
#include "common/errors.h"
#include "common/stderr_capture.h"

namespace {

// RunApp over a one-subcommand app whose callback does `body`; its status and stderr.
std::pair<int, std::string> Run(const std::function<void()>& body) {
  CLI::App app{"t"};
  app.add_subcommand("go", "")->callback(body);
  app.require_subcommand(1);
  char prog[] = "t", go[] = "go";
  char* argv[] = {prog, go, nullptr};
  common::StderrCapture capture;
  const int status = apps::RunApp("t", app, 2, argv);
  return {status, capture.Finish()};  // newlines folded into "; ", the last trimmed
}

}  // namespace

TEST_CASE("the apps' error policy: input errors exit 2, broken invariants exit 3, each one line") {
  const auto ok = Run([] {});
  CHECK(ok.first == 0);
  CHECK(ok.second.empty());

  const auto input = Run([] { throw common::InputError("a.yaml:3", "world", "x", "not a world"); });
  CHECK(input.first == 2);
  CHECK_THAT(input.second, Catch::StartsWith("t: error: ") && Catch::Contains("a.yaml:3") && !Catch::Contains("; "));

  const auto bug = Run([] { throw std::logic_error("an invariant\nbroke"); });
  CHECK(bug.first == apps::kInternalErrorStatus);
  CHECK(bug.first == 3);
  CHECK(bug.second == "t: internal error: an invariant broke");  // one line
}
