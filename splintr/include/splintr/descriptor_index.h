// A FLANN k-d tree over SIFT descriptors for two-nearest-neighbour queries, the
// matching step of the keypoint ridge (§4.1.1) and of object recognition (§3.3.1).
// FLANN's single k-d tree is used because its build is deterministic (the randomized
// forest seeds itself from std::random_device), so a run is reproducible byte for byte.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "common/options.h"

namespace splintr {

struct KdTreeOptions {
  int leaf_max_size = 10;    // points per leaf, [1, 1000]; FLANN's default
  double eps = 0.0;          // search approximation (1+eps pruning), [0, 10]; 0 = exact 2-NN
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

// Two nearest neighbours of one query descriptor, squared L2 distances.
struct Neighbours2 {
  int first = -1, second = -1;  // row indices into the indexed descriptors; -1 = none
  float dist1_sq = 0.f, dist2_sq = 0.f;
};

class DescriptorIndex {
 public:
  // `descriptors`: CV_32F, one descriptor per row; shared (not copied), kept alive here.
  DescriptorIndex(const cv::Mat& descriptors, const KdTreeOptions& options);
  ~DescriptorIndex();
  DescriptorIndex(const DescriptorIndex&) = delete;
  DescriptorIndex& operator=(const DescriptorIndex&) = delete;

  // One entry per query row. Thread-safe (const search).
  std::vector<Neighbours2> Knn2(const cv::Mat& queries) const;
  int size() const { return descriptors_.rows; }

 private:
  struct Impl;
  cv::Mat descriptors_;
  KdTreeOptions options_;
  std::unique_ptr<Impl> impl_;
};

// True when every value is a whole number in [0, 255] (SIFT's descriptors: OpenCV rounds them).
bool WholeByteValues(const cv::Mat& descriptors);

// Exact two nearest neighbours by brute force, for CV_32F descriptors of whole byte values on
// both sides (at most 256 columns): every squared distance is then an integer below 2^24, exact
// in float whatever the order of summation, so the distances equal the exact k-d tree's
// (eps = 0) bit for bit. Computed in integers with AVX2 where the CPU has it and the column
// count is a multiple of 16 (16-bit differences, 32-bit sums: the same integers), else by
// cv::batchDistance in float. Values that are not whole bytes are outside the contract. Ties
// on the nearest keep the lowest row (the tree may keep another; such a query never passes a
// ratio test below 1, so no similarity differs).
std::vector<Neighbours2> ExactKnn2(const cv::Mat& queries, const cv::Mat& train);

// Whether ExactKnn2 gives the distances of a k-d tree built with search approximation `eps`:
// exact search, whole bytes on both sides, at most 256 columns (below 2^24, see above).
inline bool ExactKnn2MatchesTree(double eps, bool queries_whole_bytes, bool train_whole_bytes, int cols) {
  return eps == 0 && queries_whole_bytes && train_whole_bytes && cols <= 256;
}

// Nearest/second-nearest ratio test on squared distances (Lowe 2004; Hess's SIFT library
// [26] uses NN_SQ_DIST_RATIO_THR = 0.49, i.e. a distance ratio of 0.7).
inline bool PassesRatioTest(const Neighbours2& n, double ratio) {
  return n.first >= 0 && n.second >= 0 && n.dist1_sq < ratio * ratio * n.dist2_sq;
}

}  // namespace splintr
