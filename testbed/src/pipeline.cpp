#include "pipeline.h"

#include <system_error>
#include <utility>

#include <opencv2/core.hpp>
#include <yaml-cpp/yaml.h>

#include "common/errors.h"
#include "common/file.h"
#include "common/json.h"
#include "splintr/compare.h"
#include "splintr/slam/bow_similarity.h"
#include "splintr/slam/graphviz.h"

namespace testbed::internal {
namespace {

// A similarity shared with the image-level protocol's closure.
class SharedSimilarity : public splintr::slam::NodeSimilarity {
 public:
  explicit SharedSimilarity(std::shared_ptr<const splintr::slam::NodeSimilarity> s) : s_(std::move(s)) {}
  std::vector<splintr::slam::NodeScore> Score(const splintr::slam::SlamMap& map, const std::vector<int>& nodes,
                                              const splintr::Fingerprint& input, int step,
                                              const splintr::CompareContext& context) const override {
    return s_->Score(map, nodes, input, step, context);
  }

 private:
  std::shared_ptr<const splintr::slam::NodeSimilarity> s_;
};

}  // namespace

Pipeline MakeSplintrPipeline(const splintr::Config& config) {
  Pipeline p;
  p.name = "splintr";
  p.config = &config;
  p.similarity = std::make_unique<splintr::slam::FingerprintSimilarity>(config);
  return p;
}

Pipeline MakeProfilePipeline(const std::string& name, splintr::slam::SlamConfig config) {
  Pipeline p;
  p.name = name;
  p.own_config = std::make_unique<splintr::Config>(std::move(config.core));
  p.own_slam = std::make_unique<splintr::slam::SlamOptions>(config.slam);
  p.config = p.own_config.get();
  p.similarity = std::make_unique<splintr::slam::FingerprintSimilarity>(*p.config);
  AttachIndex(&p, *p.own_slam);
  return p;
}

Pipeline MakeBaselinePipeline(const splintr::Config& core, const std::string& name,
                              const splintr::slam::SlamOptions& slam) {
  const std::string keep = name == "colour_only" ? "color" : "keypoint";
  YAML::Node root = YAML::Load(core.ToYaml());
  for (const splintr::RidgeSlot& slot : core.ridges) root["ridges"][slot.name]["enabled"] = slot.name == keep;
  if (keep == "keypoint") {
    root["ridges"]["keypoint"]["similarity"] = name == "keypoint_count" ? "match_count" : "good_ratio";
  }
  Pipeline p;
  p.name = name;
  p.own_config = std::make_unique<splintr::Config>(splintr::Config::FromYaml(root, "baseline " + name));
  p.config = p.own_config.get();
  if (name == "bow") {
    // The keypoint ridge's descriptors only, through the vocabulary (loaded here when the
    // candidate index did not load it).
    std::shared_ptr<const splintr::slam::Vocabulary> vocabulary = slam.index.loaded;
    if (!vocabulary) {
      const std::string path =
          slam.index.vocabulary.empty() ? splintr::slam::DefaultVocabularyPath() : slam.index.vocabulary;
      try {
        vocabulary = std::make_shared<const splintr::slam::Vocabulary>(splintr::slam::Vocabulary::Load(path));
      } catch (const common::InputError& e) {
        throw common::InputError(e.file(), "slam.index.vocabulary (baseline bow)", path, e.problem());
      }
    }
    auto bow = std::make_shared<splintr::slam::BowSimilarity>(vocabulary, slam.index.bow_threshold);
    p.bow = bow;
    p.similarity = std::make_unique<SharedSimilarity>(bow);
    return p;
  }
  p.similarity = std::make_unique<splintr::slam::FingerprintSimilarity>(*p.config);
  return p;
}

void AttachIndex(Pipeline* p, const splintr::slam::SlamOptions& slam) {
  if (slam.candidates == splintr::slam::Candidates::kIndex) {
    p->index = std::make_unique<splintr::slam::CandidateIndex>(slam.index);
  }
}

splintr::Fingerprint Restrict(const splintr::Fingerprint& fp, const splintr::Config& config) {
  splintr::Fingerprint out;
  for (const auto& [name, data] : fp.ridges) {
    if (config.FindRidge(name)) out.ridges.emplace_back(name, data);
  }
  return out;
}

Retrieval Retrieve(const Pipeline& p, const splintr::Fingerprint& input, int step, int exclude_recent) {
  Retrieval r;
  r.step = step;
  std::vector<int> eligible;
  for (const splintr::slam::MapNode& n : p.state.map.nodes()) {
    if (n.created_step <= step - 1 - exclude_recent) eligible.push_back(n.id);
  }
  if (eligible.empty()) return r;
  splintr::CompareContext cc;
  const splintr::slam::Belief& b = p.state.belief;
  if (b.inputs > 0) cc.average_keypoint_count = b.keypoint_sum / b.inputs;
  for (const splintr::slam::NodeScore& s : p.similarity->Score(p.state.map, eligible, input, step, cc)) {
    if (s.total > r.score) {  // ties: the older node (eligible is in id order)
      r.score = s.total;
      r.node = s.node;
    }
  }
  return r;
}

void StepPipeline(Pipeline* p, const splintr::slam::SlamOptions& slam, const splintr::Fingerprint& input, int step,
                  int exclude_recent, const std::string& thumbnail) {
  p->retrievals.push_back(Retrieve(*p, input, step, exclude_recent));
  p->events.push_back(splintr::slam::Step(slam, *p->similarity, &p->state, input, thumbnail, p->index.get()));
}

std::vector<ImageRetrieval> RetrieveImages(const splintr::Config& config, const std::vector<splintr::Fingerprint>& inputs,
                                           int exclude_recent) {
  std::vector<ImageRetrieval> out(inputs.size());
  std::vector<double> mean_keypoints(inputs.size(), 0.0);  // before step k, as SLAM keeps it
  double sum = 0;
  for (size_t k = 0; k < inputs.size(); ++k) {
    mean_keypoints[k] = k > 0 ? sum / static_cast<double>(k) : 0.0;
    const splintr::RidgeData* kp = inputs[k].Find("keypoint");
    sum += kp ? kp->FeatureCount() : 0;
  }
  cv::parallel_for_(cv::Range(0, static_cast<int>(inputs.size())), [&](const cv::Range& range) {
    for (int k = range.start; k < range.end; ++k) {
      ImageRetrieval& r = out[k];
      r.step = k;
      splintr::CompareContext cc;
      if (k > 0) cc.average_keypoint_count = mean_keypoints[k];
      for (int j = 0; j <= k - 1 - exclude_recent; ++j) {
        const double score = splintr::Compare(config, inputs[k], inputs[j], cc).total;
        if (score > r.score) {
          r.score = score;
          r.match_step = j;
        }
      }
    }
  });
  return out;
}

std::vector<ImageRetrieval> RetrieveImages(const Pipeline& p, const std::vector<splintr::Fingerprint>& inputs,
                                           int exclude_recent) {
  if (!p.bow) return RetrieveImages(*p.config, inputs, exclude_recent);
  std::vector<splintr::slam::BowVector> vectors(inputs.size());
  cv::parallel_for_(cv::Range(0, static_cast<int>(inputs.size())), [&](const cv::Range& range) {
    for (int k = range.start; k < range.end; ++k) vectors[k] = p.bow->VectorOf(inputs[k]);
  });
  std::vector<ImageRetrieval> out(inputs.size());
  cv::parallel_for_(cv::Range(0, static_cast<int>(inputs.size())), [&](const cv::Range& range) {
    for (int k = range.start; k < range.end; ++k) {
      ImageRetrieval& r = out[k];
      r.step = k;
      for (int j = 0; j <= k - 1 - exclude_recent; ++j) {
        const double score = splintr::slam::L1Score(vectors[k], vectors[j]);
        if (score > r.score) {
          r.score = score;
          r.match_step = j;
        }
      }
    }
  });
  return out;
}

Score ScorePipeline(const Pipeline& p, const std::vector<StepTruth>& truth, const ScoreOptions& options,
                    const std::vector<std::pair<int, int>>& place_edges, const std::vector<ImageRetrieval>& images,
                    std::vector<ScoredNode>* nodes) {
  return ScoreRun(p.state, truth, options, p.events, place_edges, p.retrievals, nodes, images);
}

MapRenderQueue::~MapRenderQueue() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
    queue_.clear();
  }
  changed_.notify_all();
  if (worker_.joinable()) worker_.join();
}

void MapRenderQueue::Add(const std::string& dot_path, const std::string& svg_path) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!worker_.joinable()) {
      try {
        worker_ = std::thread([this] { Work(); });
      } catch (const std::system_error&) {
        // No thread to be had: drawn here and now, as without a queue.
      }
    }
    if (worker_.joinable()) {
      queue_.emplace_back(dot_path, svg_path);
      changed_.notify_all();
      return;
    }
  }
  splintr::slam::RenderDot(dot_path, svg_path, "svg");
}

void MapRenderQueue::Wait() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return queue_.empty() && !busy_; });
  if (first_error_) std::rethrow_exception(std::exchange(first_error_, nullptr));
}

void MapRenderQueue::Work() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    changed_.wait(lock, [this] { return stop_ || !queue_.empty(); });
    if (stop_) return;
    const auto [dot, svg] = queue_.front();
    queue_.pop_front();
    busy_ = true;
    lock.unlock();
    std::exception_ptr error;
    try {
      splintr::slam::RenderDot(dot, svg, "svg");
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    if (error && !first_error_) first_error_ = error;
    busy_ = false;
    changed_.notify_all();
  }
}

Score WritePipelineResults(const Pipeline& p, const std::filesystem::path& dir, const std::vector<StepTruth>& truth,
                           const ScoreOptions& options, const std::vector<std::pair<int, int>>& place_edges,
                           const std::vector<std::string>& event_lines, const std::vector<ImageRetrieval>& images,
                           MapRenderQueue* renders) {
  std::string events;
  if (!event_lines.empty()) {
    for (const std::string& l : event_lines) events += l + "\n";
  } else {
    for (const splintr::slam::Event& e : p.events) {
      nlohmann::json j;
      e.ToJson(&j);
      events += j.dump() + "\n";
    }
  }
  common::WriteFileAtomic((dir / "events.jsonl").string(), events);
  common::WriteJsonLines((dir / "retrieval.jsonl").string(), {p.retrievals.begin(), p.retrievals.end()});
  splintr::slam::WriteDot(p.state, (dir / "map.dot").string());
  const std::string dot = (dir / "map.dot").string(), svg = (dir / "map.svg").string();
  if (renders) {
    renders->Add(dot, svg);
  } else {
    splintr::slam::RenderDot(dot, svg, "svg");
  }
  std::vector<ScoredNode> nodes;
  if (!images.empty()) common::WriteJsonLines((dir / "image_retrieval.jsonl").string(), {images.begin(), images.end()});
  const Score score = ScorePipeline(p, truth, options, place_edges, images, &nodes);
  common::WriteJsonFile((dir / "score.json").string(), score);
  common::WriteJsonFile((dir / "score_nodes.json").string(), nodes);  // for the report
  return score;
}

}  // namespace testbed::internal
