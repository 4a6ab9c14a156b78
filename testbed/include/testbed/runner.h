// The scenario runner: simulator -> renderer -> SPLINTR -> map -> score. It sits above sim/
// and splintr/ and joins them; SPLINTR sees images only, the ground truth goes to the scorer
// through the recorded StepTruth. A run's stages (runner.cpp):
//   set up:   world, robot and cameras; the output folder and map store; the pipelines
//             (SPLINTR and the baselines); on --resume, what the earlier run committed;
//   per step: events -> drive to the stop -> capture the views -> fingerprint (in the
//             background, while the robot drives on) -> retrieval query and SLAM step ->
//             commit and record;
//   finish:   score, baselines, expectations, timing, report.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "splintr/scene.h"
#include "testbed/scenario.h"
#include "testbed/scorer.h"

namespace testbed {

struct RunOptions {
  std::string out_dir;        // scenario.yaml, map.db, map.dot, map.svg, events.jsonl,
                              // truth.jsonl, score.json, timing.json, expectations.json,
                              // report.html, frames/, baselines/NAME/
  bool frames = true;         // write each step's 640x480 views into frames/ (and the
                              // scenario's `frames` must be on too)
  bool resume = false;        // continue the run in out_dir (its map.db) where it stopped
  // Called after every committed step (the library prints nothing itself; the app shows a
  // bar or lines). May be empty.
  std::function<void(const struct RunProgress&)> on_progress;
  // Called after every committed step with that step's own costs and the scene SPLINTR saw
  // (bench_step). May be empty; when set, the runner keeps each step's scene until then.
  std::function<void(const struct StepCost&)> on_step;
};

// One step's costs, ms: its render (all views), fingerprint extraction (wall, and each
// ridge's own wall time in parallel with the others), retrieval query and SLAM step.
struct StepCost {
  int step = 0;
  double render_ms = 0, extract_ms = 0, retrieval_ms = 0, slam_ms = 0;
  std::vector<std::pair<std::string, double>> extract_stages_ms;  // "fuse", then each ridge
  const splintr::Scene* scene = nullptr;  // valid during the call only
};

// Where a run stands after a committed step.
struct RunProgress {
  int committed = 0;          // steps in the map (resumed ones included)
  int total = 0;              // estimated steps of the whole run (>= committed)
  int resumed = 0;            // steps taken from an earlier run
  int nodes = 0;              // map nodes
  const char* decision = "";  // the step's SLAM decision (splintr::slam::DecisionName)
  double elapsed_s = 0;       // wall-clock seconds since the run started
  double eta_s = 0;           // estimated seconds to the end of the stepping
};

// Mean wall-clock seconds per step of each stage ("render", "fuse", each ridge, "retrieval",
// "slam"). Ridges extract in parallel and overlap the next step's simulation, so the stages
// can add up to more than the step's wall time. Kept out of score.json (timings differ from
// run to run; the score does not): timing.json.
struct StageTiming {
  std::string stage;
  double seconds_per_step = 0;
};

struct BaselineResult {
  std::string name;           // keypoint_only, keypoint_count, colour_only
  Score score;
};

struct ProfileResult {
  std::string name;           // a profile of the scenario other than thesis
  Score score;
};

struct RunResult {
  Score score;
  std::vector<StepTruth> truth;
  std::vector<StageTiming> timing;
  std::vector<ProfileResult> profiles;    // the scenario's profiles after thesis (whose score is
                                          // `score`), in the scenario's order
  std::vector<BaselineResult> baselines;
  std::vector<ExpectationResult> expectations;  // the scenario's expect section
  std::vector<ExpectationResult> goals;         // its goals section (reported only)
  int resumed_steps = 0;      // steps taken from the map of an earlier run (--resume)
  double wall_seconds = 0;
  bool Passed() const;        // every expectation met
};

// Runs the scenario. Throws common::InputError on bad input (world, route, events, options,
// a --resume of a different scenario).
RunResult RunScenario(const Scenario& scenario, const RunOptions& options);

}  // namespace testbed
