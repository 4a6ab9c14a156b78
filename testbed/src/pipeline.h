// One SLAM pipeline over a run's steps — SPLINTR itself or a baseline similarity on the same
// fingerprints — and what it writes. Internal to the runner.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "sim/world/world.h"
#include "splintr/config.h"
#include "splintr/slam/engine.h"
#include "testbed/scenario.h"
#include "testbed/scorer.h"

namespace testbed::internal {

struct Pipeline {
  std::string name;                                   // "splintr" or a baseline's name
  std::unique_ptr<splintr::Config> own_config;        // a baseline's configuration (owned)
  const splintr::Config* config = nullptr;            // the configuration it maps with
  std::unique_ptr<splintr::slam::NodeSimilarity> similarity;
  splintr::slam::SlamState state;
  std::vector<splintr::slam::Event> events;
  std::vector<Retrieval> retrievals;
  std::unique_ptr<splintr::slam::SlamOptions> own_slam;  // a profile's SLAM options (owned), or
                                                         // null: the scenario's
};

// SPLINTR with the scenario's configuration (`config` not owned; must outlive the pipeline).
Pipeline MakeSplintrPipeline(const splintr::Config& config);
// Profile `name` with its own configuration (core and SLAM options, owned).
Pipeline MakeProfilePipeline(const std::string& name, splintr::slam::SlamConfig config);
// Baseline `name` (BaselineNames()): the scenario's configuration with only the keypoint
// ridge scoring eq. 4.1 (keypoint_only), only the keypoint ridge scoring its raw match count
// (keypoint_count, thesis Fig. 4.8), or only the colour ridge (colour_only).
Pipeline MakeBaselinePipeline(const splintr::Config& core, const std::string& name);

// The fingerprint restricted to the ridges `config` has on.
splintr::Fingerprint Restrict(const splintr::Fingerprint& fp, const splintr::Config& config);

// Place recognition of `input` as a retrieval query against every node of the pipeline's map
// created more than `exclude_recent` steps before `step` (before the step changes the map).
Retrieval Retrieve(const Pipeline& p, const splintr::Fingerprint& input, int step, int exclude_recent);

// One step of the pipeline: the retrieval query, then the SLAM step (recorded in `events`).
void StepPipeline(Pipeline* p, const splintr::slam::SlamOptions& slam, const splintr::Fingerprint& input, int step,
                  int exclude_recent, const std::string& thumbnail = "");

// The image-level protocol (ImageRetrieval): each input against every older input outside
// the exclusion window, compared in full with the pipeline's configuration (the running mean
// keypoint count as SLAM keeps it). Ties go to the older step.
std::vector<ImageRetrieval> RetrieveImages(const splintr::Config& config, const std::vector<splintr::Fingerprint>& inputs,
                                           int exclude_recent);

// Writes the pipeline's events.jsonl (`event_lines` when given: the store's, which a resumed
// run holds whole), retrieval.jsonl, map.dot, map.svg, score.json and score_nodes.json into
// `dir`, and returns the score.
// With `images` (RetrieveImages) the score holds the image-level protocol too, and
// image_retrieval.jsonl is written.
Score WritePipelineResults(const Pipeline& p, const std::filesystem::path& dir, const std::vector<StepTruth>& truth,
                           const ScoreOptions& options, const sim::World& world,
                           const std::vector<std::string>& event_lines = {},
                           const std::vector<ImageRetrieval>& images = {});

}  // namespace testbed::internal
