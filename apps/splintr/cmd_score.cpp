#include "cmd_score.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <yaml-cpp/yaml.h>

#include "common/errors.h"
#include "common/lock.h"
#include "common/options.h"
#include "testbed/replay.h"

namespace splintr::cli {

struct ScoreCommand::Impl {
  CLI::App* cmd = nullptr;
  std::string run, truth, out, config;
  std::vector<std::string> sets;
  std::optional<double> tolerance_m, place_spacing_m, max_gap_s;
  std::optional<int> exclude_recent_steps;
};

namespace {

// --set KEY=VALUE entries (KEY dotted: score.tolerance_m, trajectory.place_spacing_m) put into
// `root` (values parsed as YAML).
void ApplySets(const std::vector<std::string>& sets, YAML::Node root) {
  for (const std::string& s : sets) {
    const size_t eq = s.find('=');
    const size_t dot = s.find('.');
    if (eq == std::string::npos || dot == std::string::npos || dot == 0 || dot + 1 >= eq || eq + 1 > s.size()) {
      throw common::InputError("--set", "", s, "expected SECTION.KEY=VALUE, e.g. score.tolerance_m=2");
    }
    const std::string section = s.substr(0, dot), key = s.substr(dot + 1, eq - dot - 1), text = s.substr(eq + 1);
    try {
      if (!root[section] || !root[section].IsMap()) root[section] = YAML::Node(YAML::NodeType::Map);
      root[section][key] = YAML::Load(text);
    } catch (const YAML::Exception& e) {
      throw common::InputError("--set", section + "." + key, text, "malformed YAML value: " + e.msg);
    }
  }
}

}  // namespace

ScoreCommand::ScoreCommand(CLI::App* app) : impl_(std::make_unique<Impl>()) {
  Impl& I = *impl_;
  I.cmd = app->add_subcommand("score",
                              "score a `splintr slam` run against ground truth (truth.json or a TUM trajectory)");
  I.cmd->add_option("--run", I.run, "the `splintr slam` output folder (map.db, config.yaml, steps.jsonl)")->required();
  I.cmd->add_option("--truth", I.truth,
                    "truth.json (exact, from `splintr-sim export`) or a TUM trajectory "
                    "(timestamp tx ty tz qx qy qz qw)")
      ->required();
  I.cmd->add_option("--out", I.out, "where score.json, score_nodes.json and report.html go (default: --run)");
  I.cmd->add_option("--tolerance-m", I.tolerance_m, "score.tolerance_m: a match within this distance is correct, m "
                                                    "(default 1.5, or truth.json's)");
  I.cmd->add_option("--exclude-recent-steps", I.exclude_recent_steps, "score.exclude_recent_steps (default 5)");
  I.cmd->add_option("--place-spacing-m", I.place_spacing_m, "trajectory.place_spacing_m: places this far apart, m "
                                                            "(default 1.0)");
  I.cmd->add_option("--max-gap-s", I.max_gap_s, "trajectory.max_gap_s: interpolate across at most this gap, s "
                                                "(default 0.5)");
  I.cmd->add_option("--config", I.config, "YAML with score: and trajectory: sections (testbed/replay.h "
                                          "RunScoreOptions)");
  I.cmd->add_option("--set", I.sets, "an option, e.g. --set score.image_level=false (after --config)");
}

ScoreCommand::~ScoreCommand() = default;

bool ScoreCommand::Parsed() const { return impl_->cmd->parsed(); }

int ScoreCommand::Run() {
  const Impl& I = *impl_;
  // The options: defaults, truth.json's score, --config, --set, then the named flags.
  YAML::Node root = I.config.empty() ? YAML::Node(YAML::NodeType::Map) : common::ReadYamlMapping(I.config);
  ApplySets(I.sets, root);
  auto put = [&](const char* section, const char* key, const auto& value) {
    if (!value) return;
    if (!root[section] || !root[section].IsMap()) root[section] = YAML::Node(YAML::NodeType::Map);
    root[section][key] = *value;
  };
  put("score", "tolerance_m", I.tolerance_m);
  put("score", "exclude_recent_steps", I.exclude_recent_steps);
  put("trajectory", "place_spacing_m", I.place_spacing_m);
  put("trajectory", "max_gap_s", I.max_gap_s);
  const std::string source = I.config.empty() ? "<arguments>" : I.config;
  const testbed::RunScoreOptions options = testbed::LoadRunScoreOptions(I.truth, root, source);

  // Score, with the output folder locked while it is written.
  const std::string out = I.out.empty() ? I.run : I.out;
  const common::OutputDirLock lock(out, I.out.empty() ? "--run" : "--out");
  testbed::ScoringTruth truth;
  const testbed::ScoredReplay r = testbed::ScoreStoredRun(I.run, I.truth, I.out, options, &truth);
  if (!truth.unmatched.empty()) {
    std::string list;
    for (size_t k = 0; k < truth.unmatched.size() && k < 20; ++k) list += (k ? ", " : "") + std::to_string(truth.unmatched[k]);
    if (truth.unmatched.size() > 20) list += ", ...";
    std::fprintf(stderr, "splintr: warning: %zu of %zu steps have no ground truth (outside the trajectory or "
                         "across a gap over max_gap_s = %g s), not scored: steps %s\n",
                 truth.unmatched.size(), r.event_lines.size(), options.trajectory.max_gap_s, list.c_str());
  }
  std::cout << r.score.Summary();
  const std::filesystem::path dir(out);
  std::cout << "wrote: " << (dir / "score.json").string() << ", score_nodes.json, report.html\n";
  return 0;
}

}  // namespace splintr::cli
