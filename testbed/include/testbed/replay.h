// Scoring a stored SLAM run against ground truth it never saw (issue 19, `splintr score`;
// formats in docs/datasets.md §2-§4): a `splintr slam` output folder (map.db whose commits
// carry each step's "fingerprint" attachment, config.yaml, steps.jsonl) and a truth file (a
// testbed truth.json, exact, or a TUM trajectory). The run is replayed from its fingerprints
// exactly as `splintr-sim run` maps (testbed/src/pipeline.h: each step's retrieval query, then
// the SLAM step; the image-level protocol), the replayed events are checked against the
// stored ones, and the same scorer writes score.json, score_nodes.json and report.html.
// Sim-free (splintr_scoring).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "splintr/slam/slam_config.h"
#include "testbed/report.h"
#include "testbed/score_options.h"
#include "testbed/scorer.h"
#include "testbed/trajectory.h"

namespace YAML { class Node; }

namespace testbed {

// Every option of `splintr score`, each settable from a YAML file (--config) or a flag
// (--set score.tolerance_m=2, --tolerance-m 2, --place-spacing-m 0.5). With a truth.json, its
// "score" section replaces the `score` defaults before the file and flags apply.
struct RunScoreOptions {
  ScoreOptions score;             // the scorer's (tolerance, exclusion window, image-level)
  TrajectoryOptions trajectory;   // a TUM trajectory's interpolation and places (unused with
                                  // a truth.json)
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

// One line of a run's steps.jsonl (docs/datasets.md §3).
struct RunStep {
  int step = 0;
  std::optional<double> timestamp;  // the step's first frame's, s; none: null
  std::vector<std::string> images;  // absolute paths as `splintr slam` writes them (a relative one: from the run folder)
};
// Reads steps.jsonl: one object per line with "step" (= its line's index), "timestamp" (a
// number or null) and "images" (strings). Throws common::InputError naming file, line and field.
std::vector<RunStep> ReadRunSteps(const std::string& path);

// A truth file is a truth.json when its first non-blank character is '{' (else a TUM
// trajectory). Throws common::InputError when it cannot be read.
bool IsTruthJson(const std::string& path);
// truth.json's "score" section (the run's ScoreOptions), validated. Throws common::InputError
// naming the file and field.
ScoreOptions ReadTruthJsonScore(const std::string& path);

// The ground truth of a run's steps, ready for the scorer and the report.
struct ScoringTruth {
  std::vector<StepTruth> steps;              // by step (the run's step numbers); steps without
                                             // truth are absent
  std::vector<std::pair<int, int>> place_edges;  // ground-truth adjacency, place ids
  std::vector<int> unmatched;                // the run's steps without truth
  FloorPlan plan;                            // for the page: places, adjacency, trajectory
};

// From a truth.json (docs/datasets.md §2, "format": "splintr-truth/1"): run step k is the entry whose
// timestamps[0] equals step k's timestamp (within 1 µs: both are written with 6 decimals), or,
// when the run's step has no timestamp, the entry with "step" k. Every run step must find its
// entry: otherwise, or on a malformed file, common::InputError naming the file and field.
ScoringTruth ReadTruthJson(const std::string& path, const std::vector<RunStep>& steps);
// From a TUM trajectory (ReadTumTrajectory): places from the trajectory (PlacesOf), each step's
// pose interpolated at its timestamp (TruthFromTrajectory). No step matched: common::InputError
// naming the file.
ScoringTruth TruthFromTum(const std::string& path, const std::vector<RunStep>& steps, const TrajectoryOptions& options);

// A stored run replayed and scored.
struct ScoredReplay {
  Score score;
  std::vector<ScoredNode> nodes;               // score_nodes.json
  std::vector<Retrieval> retrievals;           // one per step
  std::vector<ImageRetrieval> images;          // one per step with options.image_level
  splintr::slam::SlamState state;              // the replayed map and belief
  std::vector<std::string> event_lines;        // the store's events, as JSON lines
};

// Replays the map store `map_db` with `config`: every step's stored fingerprint through the
// retrieval query and the SLAM step as the runner maps them, each replayed event equal to the
// stored one (else common::InputError naming map_db and the step: the map was made with
// another configuration); the image-level protocol when options.image_level; then the scorer
// (ScoreRun, as `splintr-sim run` calls it) against `truth` and `place_edges`. Throws
// common::InputError naming map_db when it holds no steps or a step lacks its fingerprint.
ScoredReplay ReplayAndScore(const std::string& map_db, const splintr::slam::SlamConfig& config,
                            const std::vector<StepTruth>& truth, const std::vector<std::pair<int, int>>& place_edges,
                            const ScoreOptions& options);

// `splintr score` whole: reads RUN_DIR's config.yaml, steps.jsonl and map.db, the truth file,
// replays and scores, and writes score.json, score_nodes.json and report.html (each
// atomically) into `out_dir` ("" = run_dir). `options` as LoadRunScoreOptions gives them.
// Returns the replay; `truth_out`, when given, receives the truth used.
ScoredReplay ScoreStoredRun(const std::string& run_dir, const std::string& truth_file, const std::string& out_dir,
                            const RunScoreOptions& options, ScoringTruth* truth_out = nullptr);

// The options of a scoring: the defaults, then truth.json's "score" when `truth_file` is one,
// then `overrides` (a mapping {score: {...}, trajectory: {...}}, may be null; `source` names it
// in errors), validated.
RunScoreOptions LoadRunScoreOptions(const std::string& truth_file, const YAML::Node& overrides,
                                    const std::string& source);

}  // namespace testbed
