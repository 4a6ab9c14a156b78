// A scripted similarity table: the test double for the SLAM engine's similarity function
// (and nothing else). Unlisted (step, node) pairs score 0.1; a match is a total above 0.7.
#pragma once

#include <map>
#include <utility>

#include "splintr/slam/engine.h"

namespace splintr::slam::testing {

class Scripted : public NodeSimilarity {
 public:
  void Set(int step, int node, double total) { table_[{step, node}] = total; }
  std::vector<NodeScore> Score(const SlamMap&, const std::vector<int>& nodes, const Fingerprint&, int step,
                               const CompareContext&) const override {
    std::vector<NodeScore> out;
    for (int n : nodes) {
      const auto it = table_.find({step, n});
      const double total = it == table_.end() ? 0.1 : it->second;
      out.push_back({n, total, total > 0.7, {}, {}});
    }
    return out;
  }

 private:
  std::map<std::pair<int, int>, double> table_;
};

// Runs inputs for steps [state->belief.step + 1, last] with empty fingerprints.
inline std::vector<Event> RunTo(int last, const SlamOptions& o, const Scripted& s, SlamState* state) {
  std::vector<Event> events;
  while (state->belief.step < last) events.push_back(Step(o, s, state, Fingerprint{}));
  return events;
}

}  // namespace splintr::slam::testing
