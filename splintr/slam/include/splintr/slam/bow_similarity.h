// The similarity of plain bag-of-words place recognition (issue 15's `bow` baseline, like
// DBoW2: Gálvez-López & Tardós 2012): a node's score is the L1 score (bow_index.h) of the
// tf-idf vectors of its creating fingerprint's and the input's keypoint words, a match above
// a threshold; no other ridge, no geometry.
#pragma once

#include <memory>
#include <mutex>
#include <vector>

#include "splintr/slam/bow_index.h"
#include "splintr/slam/engine.h"
#include "splintr/slam/vocabulary.h"

namespace splintr::slam {

class BowSimilarity : public NodeSimilarity {
 public:
  // `vocabulary` shared; `threshold` in [0, 1] (CandidateIndexOptions::bow_threshold).
  BowSimilarity(std::shared_ptr<const Vocabulary> vocabulary, double threshold);
  // One score per node: ridges = {"bow": score}. Thread-safe; nodes' vectors are computed once
  // (a node's creating fingerprint never changes).
  std::vector<NodeScore> Score(const SlamMap& map, const std::vector<int>& nodes, const Fingerprint& input, int step,
                               const CompareContext& context) const override;
  // The L1 score of two fingerprints' vectors (the image-level protocol's).
  double Between(const Fingerprint& a, const Fingerprint& b) const;
  BowVector VectorOf(const Fingerprint& fp) const;

 private:
  std::shared_ptr<const Vocabulary> vocabulary_;
  BowIndex weights_;  // the idf, for Vectorise (holds no nodes)
  double threshold_;
  mutable std::mutex mutex_;
  mutable std::vector<std::unique_ptr<BowVector>> node_vectors_;  // by node id, null = not yet
};

}  // namespace splintr::slam
