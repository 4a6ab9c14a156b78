// Keypoint ridge (thesis §3.2, similarity §4.1.1): SIFT keypoints of the fused scene in a
// FLANN k-d tree. Similarity = good matches / total matches (4.1), where a match passes
// the nearest/second-nearest ratio test and is good when the two keypoints' orientations
// agree within a tolerance. Options swap in the raw match count (thesis Fig. 4.8) or
// geometrically verified matches (ours, issue 13): ratio-tested mutual matches, a RANSAC
// homography per view pair, and a count-aware similarity from the inliers.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include <opencv2/core.hpp>

#include "splintr/descriptor_index.h"
#include "splintr/ridge.h"

namespace splintr {

// The SIFT detector (§3.2.2; Lowe 2004 and Hess's library [26] defaults).
struct SiftOptions {
  int max_features = 0;             // keep the N strongest, 0 = all; [0, 100000]
  int octave_layers = 3;            // scales per octave, [1, 10] (Lowe: 3)
  double contrast_threshold = 0.04; // DoG contrast threshold, (0, 1] (Lowe: 0.04)
  double edge_threshold = 10.0;     // principal-curvature ratio r, > 0 (Lowe: 10)
  double sigma = 1.6;               // base blur in px, > 0 (Lowe: 1.6)
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

// What Compare returns.
enum class KeypointSimilarity {
  kGoodRatio,   // eq. 4.1: good matches / ratio-test matches (the thesis's ridge)
  kMatchCount,  // min(1, ratio-test matches / match_count_scale): the raw number of matches
                // the thesis compares against in Fig. 4.8 (the keypoint_count baseline)
  kVerified,    // ours: min(1, I / min(n_input, n_map, inlier_saturation)), I = RANSAC
                // homography inliers among the ratio-tested mutual matches, over the view pairs
};

// Geometric verification (similarity: verified). Each view looks at a mostly planar wall
// (cameras tilted 45° up at the corridor's sides), so a view of a place and a view of the
// same place on another visit are related by a homography, whatever the robot's offset
// between the visits: the exact two-view relation of a plane. A fundamental matrix would be
// the wrong model twice over: it is degenerate for a planar scene (points on one plane do
// not determine F, so RANSAC finds some F with many inliers from wrong matches too), and it
// only constrains a match to a line (a wrong match anywhere along the epipolar line
// passes), where a homography predicts the point. Nor is there one F across the fused
// image: the fused image is two cameras side by side, not one pinhole image. So: one
// homography per pair of views (input view at position p with map view p).
struct KeypointVerificationOptions {
  int min_matches = 8;              // mutual matches a view pair needs before RANSAC runs,
                                    // [4, 10000]; ours: 4 always fit exactly, 2x that is the
                                    // least that says anything (and fewer pairs cost nothing)
  double ransac_threshold_px = 5.0; // inlier reprojection error, px, > 0 (as the object
                                    // ridge's RANSAC, §3.3.1)
  int max_iterations = 2000;        // RANSAC iterations, [1, 100000] (cv::findHomography's default)
  double confidence = 0.995;        // RANSAC confidence, (0, 1) (cv::findHomography's default)
  int seed = 0;                     // USAC's random generator state, set for every comparison, so
                                    // a result depends on nothing global (threads, call order)
  double inlier_saturation = 40.0;  // inliers that score 1 when both sides have more keypoints,
                                    // [1, 100000]: ORB-SLAM2 accepts a loop with 40 matches
                                    // consistent with its similarity transform (Mur-Artal &
                                    // Tardós 2017, LoopClosing::ComputeSim3)
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

struct KeypointRidgeOptions {
  SiftOptions sift{};
  // Matching (§4.1.1).
  double ratio = 0.7;               // NN / 2nd-NN distance ratio, (0, 1]; Hess [26]: 0.49 squared
  double orientation_tolerance_deg = 20.0;  // "good" when orientations differ by at most this,
                                            // [0, 180]; the thesis gives no number: our choice
  KeypointSimilarity similarity = KeypointSimilarity::kGoodRatio;  // eq. 4.1 by default
  double match_count_scale = 100.0; // match_count: this many matches score 1, (0, 100000];
                                    // ours: 70 matches reach the 0.7 threshold
  KeypointVerificationOptions verification{};  // similarity: verified
  KdTreeOptions kdtree{};
  // The 2-NN queries of a comparison by brute force (ExactKnn2: SIMD squared distances) where
  // that is exact and equal to the k-d tree's answer: kdtree.eps = 0 and both sides' descriptors
  // whole byte values (SIFT's). Ours: 4-8x faster than FLANN's exact k-d tree search in 128
  // dimensions (280-570 keypoints a side, issue 15); no similarity changes. The verified
  // similarity's backward (mutual) queries too, where the tree still answers a tied query, so
  // that they match it exactly. false = the k-d tree always.
  bool brute_force = true;
  // A memo of the 2-nearest-neighbour queries between two fingerprints' keypoints, MB,
  // [0, 65536]; 0 = off. The same pair is compared many times in a run (retrieval, the SLAM
  // step, the baselines, the other profiles, the image-level protocol); a query's answer
  // depends only on the two descriptor sets, so the memo changes no result, only the time.
  // Process-wide, least recently used first out. Ours, from the pairs a run compares (about
  // n^2 / 2 for n steps, through the image-level protocol): a 68-step run holds about 30 MB, a
  // 300-step generated building 500-700 MB. A memo smaller than the run's pairs is worse than
  // a small loss: the image-level protocol's scan (each step against every older one) evicts
  // each pair before it comes round again, and the benchmark's 274- and 310-step buildings ran
  // their comparison stages 10-30x slower under the former 256 MB (2500 s a task, against
  // 400-600 s); 2048 MB covers a building of about 500 steps, filled only as used.
  int match_cache_mb = 2048;
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

// The keypoints and descriptors of one fingerprint, with their k-d tree built on first use.
// Immutable once made; shared by the data and the page cache.
struct KeypointPayload {
  KeypointPayload(std::vector<cv::KeyPoint> keypoints, cv::Mat descriptors, KdTreeOptions kdtree);
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;  // CV_32F, N x 128
  KdTreeOptions kdtree;
  bool whole_bytes = false;  // every descriptor value a whole number in [0, 255] (SIFT's)
  // The k-d tree over the descriptors, built on first use (thread-safe).
  const DescriptorIndex& Index() const;
  // Bytes it holds with its k-d tree built (the page cache's measure).
  size_t Bytes() const;

 private:
  mutable std::once_flag index_once_;
  mutable std::unique_ptr<DescriptorIndex> index_;
};

// The keypoint ridge's data. Resident (its payload held in memory), or paged (issue 15): the
// payload lives on disk (a map store's fingerprint) and in the process-wide page cache while
// it is used (page_cache.h), loaded again on a miss. Either way its value never changes.
class KeypointRidgeData : public RidgeData {
 public:
  KeypointRidgeData(std::vector<cv::KeyPoint> keypoints, cv::Mat descriptors, KdTreeOptions kdtree);
  // Paged from the start: `count` keypoints, loaded from `source` when needed (their k-d tree
  // built with `kdtree`).
  KeypointRidgeData(int count, std::shared_ptr<const RidgeSource> source, KdTreeOptions kdtree);
  ~KeypointRidgeData() override;  // its page cache entry goes with it
  int FeatureCount() const override { return count_; }
  void Serialize(ByteWriter& out) const override;
  void ToJson(nlohmann::json* out) const override;
  // The keypoint count and a histogram of the keypoints' orientations (30° bins).
  void Describe(nlohmann::json* out) const override;
  // The descriptors as uint8 (SIFT's values are integers in [0, 255], so without loss).
  RetrievalKeys Keys() const override;
  bool DescriptorKeysOnly() const override { return true; }
  // The payload is on disk too: from now on it is held by the page cache only.
  void Spill(std::shared_ptr<const RidgeSource> source) const override;

  // The keypoints, descriptors and k-d tree: resident, or from the page cache (loaded on a
  // miss; throws common::InputError when the source cannot be read). Hold the pointer while
  // using them.
  std::shared_ptr<const KeypointPayload> payload() const;
  // True when the payload lives on disk (paged or spilled).
  bool paged() const;
  // Unique in the process (never reused), the key of the match memo and the page cache.
  uint64_t uid() const { return uid_; }

 private:
  uint64_t uid_;
  int count_ = 0;
  KdTreeOptions kdtree_;  // what its k-d tree is built with, however it is loaded
  mutable std::mutex mutex_;
  mutable std::shared_ptr<const KeypointPayload> resident_;  // null once paged
  mutable std::shared_ptr<const RidgeSource> source_;        // set once paged
};

// Counts of a keypoint comparison, for reports and tests.
struct KeypointMatchCounts {
  int total = 0;  // matches passing the ratio test
  int good = 0;   // of those, orientation within tolerance
};

// A match of input keypoint `input` with map keypoint `map` (indices into their keypoints).
struct KeypointMatch {
  int input = -1, map = -1;
  bool operator==(const KeypointMatch& o) const = default;
};

class KeypointRidge : public Ridge {
 public:
  explicit KeypointRidge(const KeypointRidgeOptions& options = {});
  const char* Name() const override { return "keypoint"; }
  const char* ReportName() const override { return "key"; }
  bool DynamicWeight() const override { return true; }
  std::shared_ptr<const RidgeData> Extract(const FusedScene& scene) const override;
  // similarity: verified without view layouts: the fused images as one view each.
  RidgeSimilarity Compare(const RidgeData& input, const RidgeData& map) const override;
  // Keypoints move with their views (descriptors are shared, not copied).
  std::shared_ptr<const RidgeData> Rearranged(const std::shared_ptr<const RidgeData>& data, const ViewLayout& layout,
                                              const ViewOrder& order) const override;
  // Descriptors are matched once; with similarity: verified each arrangement pairs the views
  // its own way for the homographies. The other similarities do not depend on positions.
  std::vector<RidgeSimilarity> CompareArranged(const std::shared_ptr<const RidgeData>& input, const RidgeData& map,
                                               const RidgeComparison& how) const override;
  std::shared_ptr<const RidgeData> Deserialize(ByteReader& in) const override;
  bool Pageable() const override { return true; }
  std::shared_ptr<const RidgeData> Paged(int feature_count, std::shared_ptr<const RidgeSource> source) const override;
  void DescribeOptions(common::OptionsVisitor& v) const override;

  // SIFT keypoints and descriptors of the fused scene's grey image, computed once per scene
  // and options (the object ridge shares them).
  struct SiftFeatures {
    std::vector<cv::KeyPoint> keypoints;
    cv::Mat descriptors;  // CV_32F, N x 128
  };
  static std::shared_ptr<const SiftFeatures> SceneSift(const FusedScene& scene, const SiftOptions& options);
  // SIFT keypoints and descriptors of a grey image.
  static void DetectSift(const cv::Mat& gray, const SiftOptions& options,
                         std::vector<cv::KeyPoint>* keypoints, cv::Mat* descriptors);
  KeypointMatchCounts Match(const KeypointRidgeData& input, const KeypointRidgeData& map) const;
  // Each input keypoint's two nearest neighbours among the map's (its k-d tree), through the
  // match memo (options().match_cache_mb).
  std::shared_ptr<const std::vector<Neighbours2>> Forward(const KeypointRidgeData& input,
                                                          const KeypointRidgeData& map) const;
  // Ratio-tested mutual matches: the input keypoint's nearest map neighbour passes the ratio
  // test and has the input keypoint as its own nearest neighbour among the input's. In input
  // order; each map keypoint at most once.
  std::vector<KeypointMatch> MutualMatches(const KeypointRidgeData& input, const KeypointRidgeData& map) const;
  // RANSAC homography inliers among `matches`, summed over the view pairs: map view p with
  // input view order[p], in each view's own coordinates; a pair with fewer than min_matches
  // matches contributes none. Layouts of different view counts count as one view each.
  int VerifiedInliers(const KeypointRidgeData& input, const KeypointRidgeData& map, const std::vector<KeypointMatch>& matches,
                      const ViewLayout& input_views, const ViewLayout& map_views, const ViewOrder& order) const;
  // min(1, inliers / min(input keypoints, map keypoints, inlier_saturation)).
  double VerifiedSimilarity(int inliers, int input_keypoints, int map_keypoints) const;
  const KeypointRidgeOptions& options() const { return options_; }

 private:
  KeypointRidgeOptions options_;
};

// Smallest absolute difference of two angles in degrees, in [0, 180].
double AngleDifferenceDeg(double a, double b);

}  // namespace splintr
