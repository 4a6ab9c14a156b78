// A visual vocabulary (issue 15): a hierarchical k-means tree over SIFT descriptors
// (Nistér & Stewénius, "Scalable recognition with a vocabulary tree", CVPR 2006), the
// words of a bag-of-words place index (bow_index.h). Each inner node splits its training
// descriptors into `branching` clusters by k-means++-seeded Lloyd iterations, down to
// `depth` levels; the leaves are the words. A descriptor's word is found by descending from
// the root to the nearest child (L2) at every level. Each word carries the inverse document
// frequency learned at training, idf_i = log(N / n_i) (N training images, n_i of them with
// the word), as DBoW2's TF_IDF weighting (Gálvez-López & Tardós 2012).
//
// Centres are stored as uint8: OpenCV's SIFT descriptors are integers in [0, 255] even as
// CV_32F (it quantises them as Lowe's code does), so the training points are held as uint8
// without loss, and rounding a cluster mean to the nearest integer moves it by at most 0.5
// per dimension (at most 5.7 in L2 over 128 dimensions) against distances between SIFT
// descriptors of the order of 100-500: it changes the word of almost no descriptor, and the
// tree is 4x smaller (10^5 words: 14 MB, not 57 MB) with a file that has no float rounding
// to differ between builds. Words are assigned with the rounded centres at training too
// (the recursion and the idf use Transform's own assignment), so training and use agree.
//
// Determinism: every random draw comes from common::SplitMix64 seeded from `seed` and the
// node's index (std:: distributions differ between standard libraries); threads only split
// per-descriptor work whose results do not depend on the split, and every sum runs in
// descriptor order. Training twice, with any thread count, gives the same file byte for byte.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "common/options.h"
#include "splintr/keypoint_ridge.h"

namespace splintr::slam {

// Descriptor length (SIFT).
constexpr int kVocabularyDims = 128;

struct VocabularyOptions {
  // k, children per node, [2, 100]. Nistér & Stewénius 2006 and DBoW2 use 10.
  int branching = 10;
  // L, levels below the root, [1, 10]; at most branching^depth words (<= 10^7). Ours: 4, i.e.
  // 10^4 words, for the training descriptors we have: the three training worlds' rendered
  // routes give 284 frames and 5.5 x 10^4 SIFT descriptors (assets/vocabulary/README.md),
  // ~6 a word at 10^4 but < 1 at 10^5, where most leaves would hold a single descriptor (no
  // cluster centre, no idf to speak of); and the file is 1.5 MB (10^5 words: ~15 MB in git).
  // DBoW2's ORB vocabulary (ORB-SLAM) uses L = 6 (10^6 words), trained on ~10^7 descriptors.
  int depth = 4;
  // Lloyd iterations per node at most, [1, 1000]; a node stops earlier when no assignment
  // changes. DBoW2 iterates until convergence with no cap; ours: 20 (later iterations move
  // almost no descriptor).
  int kmeans_iterations = 20;
  // Seed of the k-means++ seeding and of the descriptor sample, [0, 2^31).
  int seed = 0;
  // Training descriptors given to k-means at most, a seeded uniform sample of all images'
  // descriptors; 0 = all. [0, 100000000]. Ours: 10^6 (128 MB as uint8; more than the shipped
  // vocabulary's 5.5 x 10^4 training descriptors, so it saw all of them). The idf always counts every descriptor of every image.
  int max_descriptors = 1000000;
  // Worker threads for the per-descriptor work, 0 = hardware concurrency, [0, 256]. The result
  // does not depend on it.
  int threads = 0;
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

// What a trained vocabulary was trained from (recorded in the file, reported by the CLI).
struct VocabularyProvenance {
  SiftOptions sift;                  // the SIFT settings the descriptors were extracted with
  int64_t training_images = 0;       // N of the idf
  int64_t training_descriptors = 0;  // every descriptor of every image
  int64_t sampled_descriptors = 0;   // of those, given to k-means
};

class Vocabulary {
 public:
  // One node of the tree: children are contiguous in the node table and come after their
  // parent; node 0 is the root (its centre unused).
  struct Node {
    uint32_t first_child = 0;  // index of the first child in the node table (0 for a leaf)
    uint32_t child_count = 0;  // 0 for a leaf
    int32_t word = -1;         // the leaf's word id, -1 for an inner node
    std::array<uint8_t, kVocabularyDims> centre{};
  };
  // Progress lines from training ("level 2: 100 nodes"), for the CLI; may be empty.
  using Progress = std::function<void(const std::string&)>;

  Vocabulary() = default;

  // Trains on `images`: one matrix per training image, N_i x 128, CV_32F or CV_8U (float values
  // are rounded to [0, 255]; SIFT's already are integers there). `sift` is recorded as the
  // descriptors' provenance. Throws common::InputError ("<training>") when fewer than two images
  // have descriptors (every idf would be 0) or a matrix is not N x 128 of those types.
  static Vocabulary Train(const std::vector<cv::Mat>& images, const VocabularyOptions& options,
                          const SiftOptions& sift = {}, const Progress& progress = {});

  // The word of each descriptor row (N x 128, CV_32F or CV_8U): nearest child in L2 at every
  // level, ties to the lower child index. Thread-safe.
  std::vector<int> Transform(const cv::Mat& descriptors) const;
  int Word(const float* descriptor) const;  // one descriptor, 128 floats

  // File format version 1, little-endian:
  //   "SPLVOCAB", u32 version, u64 payload bytes, payload, u32 CRC-32 of everything before it.
  //   Payload: options (u32 branching, depth, kmeans_iterations, seed, max_descriptors),
  //   provenance (i32 sift max_features, octave_layers; f64 contrast_threshold, edge_threshold,
  //   sigma; i64 images, descriptors, sampled), u32 node count, per node (u32 first_child,
  //   u32 child_count, i32 word, 128 x u8 centre), u32 word count, per word (u32 node, f32 idf).
  std::string Encode() const;
  // Decodes and validates everything: magic, version, length (truncated or trailing bytes),
  // checksum, options, and the tree's structure. Throws common::InputError naming `source`
  // and what is wrong.
  static Vocabulary Decode(const std::string& bytes, const std::string& source);
  void Save(const std::string& path) const;  // temporary name, then rename(2)
  static Vocabulary Load(const std::string& path);

  int WordCount() const { return static_cast<int>(word_nodes_.size()); }
  const std::vector<float>& idf() const { return idf_; }  // per word id
  const std::vector<Node>& nodes() const { return nodes_; }
  const VocabularyOptions& options() const { return options_; }
  const VocabularyProvenance& provenance() const { return provenance_; }
  // The file's CRC-32 (of everything before it): names the vocabulary in BoW records, so a record is never read
  // against another vocabulary's words.
  uint32_t id() const { return id_; }

 private:
  void Finish();  // computes id_ from the encoding
  VocabularyOptions options_;
  VocabularyProvenance provenance_;
  std::vector<Node> nodes_;
  std::vector<uint32_t> word_nodes_;  // word id -> node index
  std::vector<float> idf_;            // word id -> idf
  uint32_t id_ = 0;
};

constexpr uint32_t kVocabularyVersion = 1;

}  // namespace splintr::slam
