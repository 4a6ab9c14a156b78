// `splintr-sim run SCENARIO --out DIR [--set key=value]... [--resume]`: simulate, render and
// fingerprint each step, step the SLAM engine, run the baselines on the same steps, score the
// maps against the world's ground truth, write report.html, and exit 1 when an expectation
// of the scenario fails (2 on bad input).
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <iostream>

#include "commands.h"
#include "common/errors.h"
#include "common/format.h"
#include "common/lock.h"
#include "splintr/slam/store.h"
#include "testbed/runner.h"

namespace {

// Without --resume a run starts a fresh map.db in OUT, replacing one only when an earlier
// `splintr-sim run` made it (its map carries the expanded scenario): a map from `splintr
// slam`, from elsewhere, or any other file named map.db is the user's and is not deleted.
void CheckFreshMapReplaceable(const testbed::Scenario& s, const std::string& out) {
  namespace fs = std::filesystem;
  const fs::path db = fs::path(out) / "map.db";
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(db, ec))) return;
  bool ours = false;
  if (fs::is_regular_file(fs::symlink_status(db, ec))) {
    try {
      splintr::slam::MapStore store(db.string(), splintr::slam::MapStore::Mode::kReadOnly, s.splintr.core);
      ours = store.Meta("scenario").has_value();
    } catch (const common::InputError&) {
      ours = false;  // not a SPLINTR map at all
    }
  }
  if (!ours) {
    throw common::InputError(db.string(), "--out", out,
                             "a map.db not made by splintr-sim run is here and would be replaced; continue it with "
                             "--resume or run into an empty directory");
  }
}

// Progress on stderr: a redrawn bar with ETA on a terminal, else a line every `every` steps.
void PrintProgress(const testbed::RunProgress& p, bool bar, int every) {
  if (bar) {
    const int width = 30, filled = static_cast<int>(width * static_cast<double>(p.committed) / p.total);
    std::fprintf(stderr, "\r[%s%s] step %d/%d  %s  ETA %s   ", std::string(filled, '#').c_str(),
                 std::string(width - filled, '.').c_str(), p.committed, p.total, p.decision,
                 common::FormatDuration(p.eta_s).c_str());
    std::fflush(stderr);
  } else if (p.committed % std::max(1, every) == 0 || p.committed == p.total) {
    std::fprintf(stderr, "step %d/%d, %d nodes, %.1f s elapsed, ETA %s\n", p.committed, p.total, p.nodes, p.elapsed_s,
                 common::FormatDuration(p.eta_s).c_str());
  }
}

}  // namespace

void AddRunCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "run a scenario: simulator -> SPLINTR -> map -> score -> report");
  auto scenario = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto sets = std::make_shared<std::vector<std::string>>();
  auto no_frames = std::make_shared<bool>(false);
  auto resume = std::make_shared<bool>(false);
  auto quiet = std::make_shared<bool>(false);
  auto every = std::make_shared<int>(10);
  cmd->add_option("scenario", *scenario, "scenario YAML (scenarios/*.yaml)")->required();
  cmd->add_option("--out", *out, "output directory")->required();
  cmd->add_option("--set", *sets, "override a scenario key, e.g. --set seed=4 --set splintr.compare.threshold=0.6");
  cmd->add_flag("--no-frames", *no_frames, "do not write each step's views into OUT/frames/");
  cmd->add_flag("--resume", *resume, "continue the killed or finished run in OUT where its map.db stopped");
  cmd->add_flag("--quiet", *quiet, "no progress on stderr");
  cmd->add_option("--progress-every", *every, "without a terminal: a progress line every N steps")
      ->check(CLI::Range(1, 100000));
  cmd->callback([=] {
    const testbed::Scenario s = testbed::LoadScenario(*scenario, *sets);
    // OUT is this run's for as long as it runs: a second run into it fails at once.
    const common::OutputDirLock lock(*out, "--out");
    if (!*resume) CheckFreshMapReplaceable(s, *out);
    testbed::RunOptions o;
    o.out_dir = *out;
    o.frames = !*no_frames;
    o.resume = *resume;
    const bool bar = ::isatty(2) != 0;
    if (!*quiet) o.on_progress = [bar, every](const testbed::RunProgress& p) { PrintProgress(p, bar, *every); };
    const testbed::RunResult r = testbed::RunScenario(s, o);
    if (!*quiet && bar) std::fprintf(stderr, "\n");
    std::printf("scenario %s (seed %d, world %s): %d steps in %.0f s", s.name.c_str(), s.seed, s.world.c_str(),
                r.score.steps, r.wall_seconds);
    if (r.resumed_steps > 0) std::printf(" (%d resumed)", r.resumed_steps);
    std::printf("\n%s", r.score.Summary().c_str());
    if (!r.baselines.empty() || !r.profiles.empty()) {
      std::printf("\n%-18s %7s %7s %7s %9s %9s %6s %7s %7s\n", "method", "R@100P", "PR-AUC", "prec", "edge-prec",
                  "places/n", "nodes", "img-R@P", "img-AUC");
      auto row = [](const std::string& name, const testbed::Score& sc) {
        std::printf("%-18s %7.3f %7.3f %7.3f %9.3f %9.2f %6d %7.3f %7.3f\n", name.c_str(), sc.recall_at_100p, sc.pr_auc,
                    sc.precision, sc.edge_precision, sc.places_per_node, sc.nodes, sc.image.recall_at_100p,
                    sc.image.pr_auc);
      };
      row(r.profiles.empty() ? "splintr" : "splintr thesis", r.score);
      for (const testbed::ProfileResult& p : r.profiles) row("splintr " + p.name, p.score);
      for (const testbed::BaselineResult& b : r.baselines) row(b.name, b.score);
    }
    std::printf("seconds per step:");
    for (const testbed::StageTiming& t : r.timing) std::printf(" %s %.3f", t.stage.c_str(), t.seconds_per_step);
    std::printf("\n");
    for (const testbed::ExpectationResult& e : r.expectations) std::printf("expect: %s\n", e.text.c_str());
    for (const testbed::ExpectationResult& e : r.goals) {
      std::printf("goal:   %s\n", e.text.substr(0, e.text.rfind(':')).append(e.passed ? ": met" : ": NOT MET").c_str());
    }
    std::printf("report: %s/report.html (score.json, map.svg, events.jsonl beside it)\n", out->c_str());
    if (!r.Passed()) {
      std::fprintf(stderr, "splintr-sim: %s: expectations failed:", s.name.c_str());
      for (const testbed::ExpectationResult& e : r.expectations) {
        if (!e.passed) std::fprintf(stderr, " [%s]", e.text.c_str());
      }
      std::fprintf(stderr, "\n");
      g_command_status = 1;
    }
  });
}
