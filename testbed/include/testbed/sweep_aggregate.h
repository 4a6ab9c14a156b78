// Aggregation of a sweep (issue 16): the finished tasks' scores grouped by configuration
// (everything but the seed), each measure's mean, standard deviation and worst value per
// configuration and method. The scores are read through the scorer's own types (from_json of
// testbed::Score): no measure is computed here, only summarised.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "testbed/scorer.h"
#include "testbed/sweep.h"

namespace testbed {

// One measure over the tasks of a configuration.
struct MeasureStats {
  std::string name;             // score.json's key, e.g. "recall_at_100p", "image.pr_auc"
  bool higher_is_better = true; // which way "worst" points
  int n = 0;                    // tasks that gave a value (a run without kidnaps gives no
                                // relocalization value)
  double mean = 0;
  double stddev = 0;            // sample standard deviation (n - 1 in the denominator), 0 for n < 2
  double worst = 0;             // the minimum when higher is better, else the maximum
  std::vector<double> values;   // the tasks' values, in tasks.jsonl order
};

// Mean, sample standard deviation and worst of `values` (n = 0: all zero).
MeasureStats Summarize(const std::string& name, const std::vector<double>& values, bool higher_is_better);

// The measures a sweep summarises: name, direction and how to read them from a Score
// (false: the score has no value for it, e.g. no kidnap).
struct MeasureDef {
  const char* name;
  bool higher_is_better;
  bool (*get)(const Score&, double*);
};
const std::vector<MeasureDef>& SweepMeasures();

// One method of a configuration: "thesis" (the run's score.json), each further profile
// (profiles/NAME/score.json) and each baseline (baselines/NAME/score.json).
struct MethodAggregate {
  std::string method;
  std::vector<MeasureStats> measures;  // SweepMeasures() order, then
                                       // "kidnaps_relocalized_in_time" (per task: the share of
                                       // its kidnaps onto mapped ground relocalized within
                                       // AggregateOptions::relocalize_within_steps)
  std::vector<std::vector<PrPoint>> pr_curves;  // each finished task's PR sweep (score.json)
  // Pooled over the finished tasks: kidnaps onto mapped ground, and those relocalized within
  // AggregateOptions::relocalize_within_steps (the benchmark's "share relocalized within 3
  // steps" is relocalized_in_time / kidnaps_onto_mapped). Mapped ground is the route's: a
  // kidnap whose landing pose lies within the run's score.tolerance_m of an earlier step's true
  // pose (truth.jsonl), the same kidnaps for every method; a method whose map has no node there
  // has not relocalized. (Without truth.jsonl: the score's own onto_mapped, which counts only
  // kidnaps near one of that method's nodes, as "kidnaps_relocalized" does.)
  int kidnaps_onto_mapped = 0;
  int relocalized_in_time = 0;
};

struct ConfigAggregate {
  std::string config;           // SweepTask::config
  std::string scenario;         // as the sweep file wrote it
  std::vector<std::string> overrides;
  int tasks = 0, finished = 0;
  std::vector<int> seeds;       // of the finished tasks
  std::vector<std::string> unfinished;  // task ids without a score
  std::vector<MeasureStats> run;  // per task, from timing.json: wall_seconds, seconds_per_step
  std::vector<MethodAggregate> methods;
};

struct SweepAggregate {
  AggregateOptions options;
  int tasks = 0, finished = 0;
  std::vector<ConfigAggregate> configs;  // in the order of tasks.jsonl
};

// Reads DIR/tasks.jsonl and every finished task's scores (score.json and those of its
// profiles and baselines) and timing.json. Throws common::InputError on a malformed file.
SweepAggregate AggregateSweep(const std::string& dir, const AggregateOptions& options = {});

// The `aggregate:` section of DIR/sweep.yaml (the sweep file's copy), or the defaults when
// the copy has none; a malformed or out-of-range value throws common::InputError.
AggregateOptions AggregateOptionsOf(const std::string& dir);

// A Markdown table: one row per configuration and method, mean ± std (worst) of the main
// measures and the number of tasks.
std::string AggregateTable(const SweepAggregate& a);

// The sweep's page (DIR/sweep.html), self-contained (inline SVG, no script from elsewhere):
// the table; each main measure's per-task values, one row of dots per configuration and
// method with its mean marked (the distribution); every task's PR curve overlaid, one plot per
// configuration, a colour per method; and, when the grid varies a key ending in "threshold",
// each method's mean R@100P, PR AUC and edge precision against it.
std::string SweepHtml(const SweepAggregate& a);

void to_json(nlohmann::json& j, const MeasureStats& m);
void to_json(nlohmann::json& j, const MethodAggregate& m);
void to_json(nlohmann::json& j, const ConfigAggregate& c);
void to_json(nlohmann::json& j, const SweepAggregate& a);

}  // namespace testbed
