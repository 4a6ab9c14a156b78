#include "splintr/slam/bow_similarity.h"

#include "splintr/slam/candidate_index.h"

namespace splintr::slam {

BowSimilarity::BowSimilarity(std::shared_ptr<const Vocabulary> vocabulary, double threshold)
    : vocabulary_(std::move(vocabulary)), weights_(*vocabulary_), threshold_(threshold) {}

BowVector BowSimilarity::VectorOf(const Fingerprint& fp) const { return BowVectorOf(*vocabulary_, weights_, fp); }

double BowSimilarity::Between(const Fingerprint& a, const Fingerprint& b) const {
  return L1Score(VectorOf(a), VectorOf(b));
}

std::vector<NodeScore> BowSimilarity::Score(const SlamMap& map, const std::vector<int>& nodes, const Fingerprint& input,
                                            int, const CompareContext&) const {
  const BowVector q = VectorOf(input);
  std::vector<NodeScore> out;
  out.reserve(nodes.size());
  for (int n : nodes) {
    // The node's vector, computed on first use (under the lock: maps are small next to the cost).
    const BowVector* v = nullptr;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (node_vectors_.size() <= static_cast<size_t>(n)) node_vectors_.resize(static_cast<size_t>(n) + 1);
      if (!node_vectors_[n]) node_vectors_[n] = std::make_unique<BowVector>(VectorOf(map.node(n).fingerprints.front()));
      v = node_vectors_[n].get();
    }
    const double s = L1Score(q, *v);
    NodeScore score;
    score.node = n;
    score.total = s;
    score.match = s > threshold_;
    score.ridges = {{"bow", s}};
    out.push_back(std::move(score));
  }
  return out;
}

}  // namespace splintr::slam
