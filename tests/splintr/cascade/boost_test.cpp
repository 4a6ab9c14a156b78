// Gentle AdaBoost stages on toy feature matrices.
#include "splintr/cascade/boost.h"

#include <catch2/catch.hpp>

namespace sc = splintr::cascade;

namespace {

// Features are the columns of a samples x features matrix.
class MatrixSource : public sc::FeatureSource {
 public:
  explicit MatrixSource(cv::Mat values) : v_(std::move(values)) {}
  int num_features() const override { return v_.cols; }
  int num_samples() const override { return v_.rows; }
  void Values(int f, float* out) const override {
    for (int n = 0; n < v_.rows; ++n) out[n] = v_.at<float>(n, f);
  }

 private:
  cv::Mat v_;
};

// The stage's decision on row n of `m`, walking the trees as the detector does.
bool Passes(const sc::Stage& s, const cv::Mat& m, int n) {
  double sum = 0;
  for (const sc::WeakTree& t : s.trees) {
    int idx = 0;
    do {
      const sc::TreeNode& node = t.nodes[idx];
      idx = m.at<float>(n, node.feature) < node.threshold ? node.left : node.right;
    } while (idx > 0);
    sum += t.leaves[-idx];
  }
  return !(sum < sc::CascadeEvaluator::LoadedThreshold(s.threshold));
}

}  // namespace

TEST_CASE("a separable toy problem is solved by one stump on the separating feature", "[cascade][boost]") {
  // Feature 2 separates: positives > 0.6, negatives < 0.4; features 0, 1, 3 are noise.
  cv::RNG rng(11);
  const int n = 300;
  cv::Mat m(n, 4, CV_32F);
  std::vector<int> labels(n);
  for (int i = 0; i < n; ++i) {
    labels[i] = i % 3 == 0 ? -1 : 1;
    for (int f = 0; f < 4; ++f) m.at<float>(i, f) = static_cast<float>(rng.uniform(0.0, 1.0));
    m.at<float>(i, 2) = static_cast<float>(labels[i] > 0 ? rng.uniform(0.6, 1.0) : rng.uniform(0.0, 0.4));
  }
  const MatrixSource src(m);
  const sc::BoostedStage s = sc::TrainBoostedStage(src, labels, {});
  REQUIRE(s.stage.trees.size() == 1);
  const sc::WeakTree& t = s.stage.trees[0];
  REQUIRE(t.nodes.size() == 1);
  CHECK(t.nodes[0].feature == 2);
  CHECK(t.nodes[0].threshold > 0.4f);
  CHECK(t.nodes[0].threshold < 0.6f);
  // Gentle AdaBoost leaves: the weighted mean label on each side, here exactly -1 and +1.
  CHECK(t.leaves[0] == Approx(-1.0f));
  CHECK(t.leaves[1] == Approx(1.0f));
  CHECK(s.hit_rate == 1.0);
  CHECK(s.false_alarm == 0.0);
  for (int i = 0; i < n; ++i) CHECK(Passes(s.stage, m, i) == (labels[i] > 0));
}

TEST_CASE("overlapping classes take several stumps and keep the minimum hit rate", "[cascade][boost]") {
  // Two informative features with overlapping class distributions.
  cv::RNG rng(12);
  const int n = 1000;
  cv::Mat m(n, 3, CV_32F);
  std::vector<int> labels(n);
  for (int i = 0; i < n; ++i) {
    labels[i] = i % 2 ? 1 : -1;
    const double shift = labels[i] > 0 ? 2.0 : 0.0;
    m.at<float>(i, 0) = static_cast<float>(rng.gaussian(1.0) + shift);
    m.at<float>(i, 1) = static_cast<float>(rng.gaussian(1.0) + shift);
    m.at<float>(i, 2) = static_cast<float>(rng.gaussian(1.0));
  }
  const MatrixSource src(m);
  const sc::BoostOptions o{.min_hit_rate = 0.99, .max_false_alarm = 0.5};
  const sc::BoostedStage s = sc::TrainBoostedStage(src, labels, o);
  CHECK(s.stage.trees.size() > 1);
  CHECK(s.hit_rate >= 0.99);
  CHECK(s.false_alarm <= 0.5);
  // The reported rates are the stage's decisions on the samples.
  int hits = 0, fas = 0;
  for (int i = 0; i < n; ++i) (labels[i] > 0 ? hits : fas) += Passes(s.stage, m, i);
  CHECK(hits == Approx(s.hit_rate * n / 2));
  CHECK(fas == Approx(s.false_alarm * n / 2));
}

TEST_CASE("a depth-2 tree solves a conjunction in one tree where a stump cannot", "[cascade][boost]") {
  // Positive when both features exceed 0.5.
  cv::RNG rng(13);
  const int n = 400;
  cv::Mat m(n, 2, CV_32F);
  std::vector<int> labels(n);
  for (int i = 0; i < n; ++i) {
    const float a = static_cast<float>(rng.uniform(0.0, 1.0)), b = static_cast<float>(rng.uniform(0.0, 1.0));
    m.at<float>(i, 0) = a;
    m.at<float>(i, 1) = b;
    labels[i] = a > 0.5f && b > 0.5f ? 1 : -1;
  }
  const MatrixSource src(m);
  const sc::BoostedStage tree = sc::TrainBoostedStage(src, labels, {.max_false_alarm = 0.05, .max_depth = 2});
  REQUIRE(tree.stage.trees.size() == 1);
  const sc::WeakTree& t = tree.stage.trees[0];
  // Breadth first: the root's pure side is leaf 0, its other side node 1 with leaves 1 and 2.
  REQUIRE(t.nodes.size() == 2);
  CHECK(t.leaves.size() == 3);
  CHECK(t.nodes[0].left == 0);
  CHECK(t.nodes[0].right == 1);
  CHECK(t.nodes[1].left == -1);
  CHECK(t.nodes[1].right == -2);
  CHECK(t.nodes[0].feature != t.nodes[1].feature);
  CHECK(tree.false_alarm == 0.0);
  CHECK(tree.hit_rate == 1.0);
  for (int i = 0; i < n; ++i) CHECK(Passes(tree.stage, m, i) == (labels[i] > 0));
  const sc::BoostedStage stump = sc::TrainBoostedStage(src, labels, {.max_false_alarm = 0.05, .max_weak_count = 1});
  CHECK(stump.false_alarm > 0.05);
}

TEST_CASE("the stage does not depend on the thread count", "[cascade][boost]") {
  cv::RNG rng(14);
  const int n = 500, f = 301;
  cv::Mat m(n, f, CV_32F);
  rng.fill(m, cv::RNG::NORMAL, 0, 1);
  std::vector<int> labels(n);
  for (int i = 0; i < n; ++i) {
    labels[i] = i % 2 ? 1 : -1;
    if (labels[i] > 0) m.row(i).colRange(100, 110) += 0.7;
  }
  const MatrixSource src(m);
  const sc::BoostedStage a = sc::TrainBoostedStage(src, labels, {.max_depth = 2, .threads = 1});
  const sc::BoostedStage b = sc::TrainBoostedStage(src, labels, {.max_depth = 2, .threads = 2});
  const sc::BoostedStage c = sc::TrainBoostedStage(src, labels, {.max_depth = 2, .threads = 7});
  sc::Cascade ca, cb, cc;
  ca.stages = {a.stage};
  cb.stages = {b.stage};
  cc.stages = {c.stage};
  CHECK(sc::CascadeXml(ca) == sc::CascadeXml(cb));
  CHECK(sc::CascadeXml(ca) == sc::CascadeXml(cc));
  CHECK(a.sums == b.sums);
}
