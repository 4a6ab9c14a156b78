// One SLAM pipeline over a run's steps — SPLINTR itself or a baseline similarity on the same
// fingerprints — and what it writes. Internal to the runner and to the replay of a stored run
// (testbed/replay.h); sim-free (part of splintr_scoring): the ground truth comes in as data.
#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "splintr/config.h"
#include "splintr/slam/bow_similarity.h"
#include "splintr/slam/engine.h"
#include "splintr/slam/slam_config.h"
#include "testbed/score_options.h"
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
  std::unique_ptr<splintr::slam::CandidateIndex> index;  // slam.candidates index: the map's; else null
  // The bow baseline's similarity (also its image-level protocol's); null: the full comparison
  // with `config`.
  std::shared_ptr<const splintr::slam::BowSimilarity> bow;
};

// Gives the pipeline an (empty) candidate index when `slam` uses one (slam.candidates: index).
void AttachIndex(Pipeline* p, const splintr::slam::SlamOptions& slam);

// SPLINTR with the scenario's configuration (`config` not owned; must outlive the pipeline).
Pipeline MakeSplintrPipeline(const splintr::Config& config);
// Profile `name` with its own configuration (core and SLAM options, owned).
Pipeline MakeProfilePipeline(const std::string& name, splintr::slam::SlamConfig config);
// Baseline `name` (BaselineNames()): the scenario's configuration with only the keypoint
// ridge scoring eq. 4.1 (keypoint_only), only the keypoint ridge scoring its raw match count
// (keypoint_count, thesis Fig. 4.8), only the colour ridge (colour_only), or the keypoint
// descriptors' bag of words scored by DBoW2's L1 score alone (bow, issue 15: the vocabulary
// of slam.index.vocabulary, the threshold slam.index.bow_threshold).
Pipeline MakeBaselinePipeline(const splintr::Config& core, const std::string& name,
                              const splintr::slam::SlamOptions& slam = {});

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
// The same protocol with the pipeline's own similarity when it has one (Pipeline::bow: each
// input's vector once, then the L1 score of every pair).
std::vector<ImageRetrieval> RetrieveImages(const Pipeline& p, const std::vector<splintr::Fingerprint>& inputs,
                                           int exclude_recent);

// The pipeline's score against the ground truth (ScoreRun on its map, events, retrievals and
// `images`); `place_edges` is the ground-truth adjacency (undirected place-id pairs). `nodes`,
// when given, receives the per-node verdicts (score_nodes.json).
Score ScorePipeline(const Pipeline& p, const std::vector<StepTruth>& truth, const ScoreOptions& options,
                    const std::vector<std::pair<int, int>>& place_edges, const std::vector<ImageRetrieval>& images = {},
                    std::vector<ScoredNode>* nodes = nullptr);

// Writes the pipeline's events.jsonl (`event_lines` when given: the store's, which a resumed
// run holds whole), retrieval.jsonl, map.dot, map.svg, score.json and score_nodes.json into
// `dir`, and returns the score (ScorePipeline; `place_edges` the world's ground-truth adjacency).
// With `images` (RetrieveImages) the score holds the image-level protocol too, and
// Maps' pictures (map.dot -> map.svg with Graphviz) drawn one at a time on a background thread
// while the caller goes on; synchronously when that thread cannot start.
class MapRenderQueue {
 public:
  MapRenderQueue() = default;
  ~MapRenderQueue();  // finishes the picture being drawn; drops the rest (an error path)
  MapRenderQueue(const MapRenderQueue&) = delete;
  MapRenderQueue& operator=(const MapRenderQueue&) = delete;
  void Add(const std::string& dot_path, const std::string& svg_path);
  // Waits until every picture added is drawn; rethrows the first failure in the order added.
  void Wait();

 private:
  void Work();
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::pair<std::string, std::string>> queue_;
  bool busy_ = false, stop_ = false;
  std::exception_ptr first_error_;
  std::thread worker_;
};

// image_retrieval.jsonl is written. With `renders`, map.svg is drawn there (in the background;
// its Wait() reports a failure); without, before returning.
Score WritePipelineResults(const Pipeline& p, const std::filesystem::path& dir, const std::vector<StepTruth>& truth,
                           const ScoreOptions& options, const std::vector<std::pair<int, int>>& place_edges,
                           const std::vector<std::string>& event_lines = {},
                           const std::vector<ImageRetrieval>& images = {}, MapRenderQueue* renders = nullptr);

}  // namespace testbed::internal
