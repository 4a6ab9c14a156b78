// Gentle AdaBoost (Friedman, Hastie & Tibshirani 2000) of regression stumps or depth-2 trees
// for one cascade stage, as opencv_traincascade's default -bt GAB trains them (thesis §3.3.1:
// "the default boosting algorithm of Gentle Adaboost"; Lienhart et al. 2003 found it best).
// Each round fits the tree minimising the weighted squared error to the labels +-1 (leaf value
// = weighted mean label), adds it to the stage, reweights w *= exp(-y f(x)), and moves the
// stage threshold so that the hit rate on the positives stays >= min_hit_rate. The stage is
// done when its false-alarm rate on the negatives is <= max_false_alarm or it has
// max_weak_count trees. Weight trimming (Friedman et al. §9) fits each tree on the heaviest
// samples holding weight_trim_rate of the total weight.
//
// Split search: each feature's values on the stage's samples are cut into at most 256 bins at
// quantiles (of up to 256 evenly spaced samples); every bin border is a candidate threshold.
// The chosen threshold is then placed midway between the nearest sample values on either side.
// Features are searched on `threads` threads in fixed contiguous blocks, ties going to the
// lowest feature index, so the result never depends on thread count or scheduling.
#pragma once

#include <vector>

#include "splintr/cascade/cascade.h"

namespace splintr::cascade {

// Feature values of the training samples. Values() is called from several threads at once.
class FeatureSource {
 public:
  virtual ~FeatureSource() = default;
  virtual int num_features() const = 0;
  virtual int num_samples() const = 0;
  // out[n] = value of `feature` on sample n, for every sample.
  virtual void Values(int feature, float* out) const = 0;
};

struct BoostOptions {
  double min_hit_rate = 0.995;     // per stage, (0, 1]
  double max_false_alarm = 0.5;    // per stage, (0, 1]
  double weight_trim_rate = 0.95;  // (0, 1]; 1 = no trimming
  int max_depth = 1;               // 1 = stumps, 2 = depth-2 trees
  int max_weak_count = 100;        // trees per stage at most
  int threads = 1;                 // >= 1
};

struct BoostedStage {
  Stage stage;               // TreeNode::feature indexes the FeatureSource's features
  double hit_rate = 0;       // positives passing the stage, with the detector's rule
  double false_alarm = 0;    // negatives passing the stage
  std::vector<double> sums;  // the stage sum of every sample
};

// labels[n] is +1 (positive) or -1 (negative); both classes must be present.
BoostedStage TrainBoostedStage(const FeatureSource& source, const std::vector<int>& labels, const BoostOptions& options);

}  // namespace splintr::cascade
