// The scenario runner: simulator -> renderer -> SPLINTR -> map -> score. The only module
// that includes both sim/ and splintr/. SPLINTR sees images only; the ground truth goes
// to the scorer through the recorded StepTruth.
#pragma once

#include <string>
#include <vector>

#include "testbed/scenario.h"
#include "testbed/scorer.h"

namespace testbed {

struct RunOptions {
  std::string out_dir;        // scenario.yaml, map.db, map.dot, map.svg, events.jsonl,
                              // truth.jsonl, score.json, frames/
  bool frames = true;         // write each step's 640x480 views into frames/
  bool progress = false;      // a progress line per step on stderr
};

// Mean wall-clock seconds per step of each stage ("render", "fuse", each ridge, "slam").
// Kept out of score.json (timings differ from run to run; the score does not): timing.json.
struct StageTiming {
  std::string stage;
  double seconds_per_step = 0;
};

struct RunResult {
  Score score;
  std::vector<StepTruth> truth;
  std::vector<StageTiming> timing;
};

// Runs the scenario. Throws splintr::InputError on bad input (world, route, options).
RunResult RunScenario(const Scenario& scenario, const RunOptions& options);

}  // namespace testbed
