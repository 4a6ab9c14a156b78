// Candidate retrieval for large maps (issue 15): instead of comparing the input with every
// node (thesis §5.2.2), loop detection and the kidnapped-robot search compare it in full
// (FingerprintSimilarity) with the top K nodes of a fused candidate list only. The list fuses
// one ranked list per source, each source keyed by what a ridge's data says it is retrieved
// by (RidgeData::Keys, so the index never knows a ridge):
//   - local descriptors (keypoint ridge): visual words of a vocabulary (vocabulary.h) in a
//     tf-idf inverted index scored by DBoW2's L1 score (bow_index.h);
//   - terms (text ridge's words, object ridge's names): one inverted index per ridge, a node
//     scored by the sum over the terms it shares with the input of idf = ln(1 + N / n_t)
//     (N nodes, n_t of them with term t);
//   - dense histograms (colour ridge): brute-force nearest neighbours by the correlation of
//     eq. 4.4 (each histogram centred and L2-normalised, so correlation is a dot product). The
//     index keeps each as a retrieval key of one byte per bin: x_i ~ s * q_i, q_i = round(x_i / s)
//     in [-127, 127], s = max |x_i| / 127 (per histogram), the query quantised alike, and the
//     score s_a s_b sum q_a,i q_b,i summed exactly in integers (so in any order, on any CPU). Each
//     bin is off by at most s / 2, so a score by at most (s_a + s_b) sqrt(bins) / 2 to first
//     order (Cauchy-Schwarz) and typically by about sqrt(s_a^2 + s_b^2) / sqrt(12) (rounding
//     errors independent of the values); README "Large maps" gives the retrieval recall
//     measured with it. The full comparison of the candidates uses the ridge's own histograms. A quarter of the floats'
//     memory and of the bytes a query streams (960 bins: 0.96 KB a node instead of 3.84 KB).
// Fusion rule, reciprocal-rank fusion (Cormack, Clarke & Büttcher, SIGIR 2009): each source
// ranks the nodes with a score > 0 (score descending, ties by node id ascending) and keeps
// its first `source_depth`; a node's fused score is the sum over the sources that ranked it of
// 1 / (rrf_k + rank), rank from 1; the candidates are the `top_k` nodes by fused score (ties
// by node id ascending). RRF needs no calibration between sources whose scores are on
// different scales, and a node ranked high by any one source gets in.
//
// The index is derived data: it is updated as nodes are added (Add), each node by its
// creating fingerprint; the BoW vectors, the costly part (a vocabulary descent per
// descriptor), are kept in the map store (store.h) and the index rebuilt from them on open.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/options.h"
#include "splintr/fingerprint.h"
#include "splintr/slam/bow_index.h"
#include "splintr/slam/vocabulary.h"

namespace splintr::slam {

struct CandidateIndexOptions {
  // The vocabulary file (splintr train-vocabulary); relative to the YAML naming it. "" = the
  // shipped one, assets/vocabulary/sift_b10_d4.voc (10^4 words, assets/vocabulary/README.md).
  std::string vocabulary;
  // K, the candidates compared in full per whole-map search, [1, 100000]. Ours: 30. The
  // smallest K with retrieval recall 1.0 on every scenario of the suite, both profiles, is
  // 24 (aliasing_corridor under the verified profile, whose aliased places match up to 13
  // nodes at once; 23 with float histogram keys; the thesis profile needs 11, on boyd_floor1
  // and door_state); 30 leaves a margin (README "Large maps").
  int top_k = 30;
  // Ranks each source contributes to the fusion, [1, 100000]. Ours: 50 (beyond K: a node
  // ranked this low by one source still gets in if others rank it too).
  int source_depth = 50;
  // RRF's constant k, (0, 10000]: 60 (Cormack et al. 2009).
  double rrf_k = 60;
  // Also score every node in full at each whole-map search, to measure the retrieval recall
  // (the share of searches whose exhaustive matches are all among the candidates); the
  // decisions still use the candidates only. Doubles the work: for measurements.
  bool measure_recall = false;
  // The testbed's bow baseline (BowSimilarity): a node matches when the DBoW2 L1 score of its
  // and the input's keypoint words is above this, [0, 1]. Ours: 0.5: on the image-level
  // protocol of elevator_lobbies and kidnapped, every correct best match scored >= 0.52 and
  // 6 of the 10 wrong ones below 0.5 (README "Large maps").
  double bow_threshold = 0.5;
  // Loaded from `vocabulary` by SlamConfig::FromYaml when slam.candidates is index (not an
  // option itself); null = not loaded.
  std::shared_ptr<const Vocabulary> loaded;
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

// The shipped vocabulary (CandidateIndexOptions::vocabulary "").
std::string DefaultVocabularyPath();

// What the index keeps of a node (or asks with): per source, from one fingerprint.
struct NodeKeys {
  BowVector bow;                                          // the keypoint descriptors' words
  std::map<std::string, std::vector<std::string>> terms;  // ridge -> sorted unique terms
  std::map<std::string, std::vector<float>> histograms;   // ridge -> centred, L2-normalised
  bool operator==(const NodeKeys& o) const = default;
};

namespace internal {
// The histograms' one-byte keys (header comment), exposed for tests.
// sum a_i b_i, exact in 32 bits up to kMaxKeyBins bins (127^2 * kMaxKeyBins < 2^31), so the
// SIMD path (AVX2 where the CPU has it) and the scalar one give the same integer.
constexpr size_t kMaxKeyBins = 133143;
int32_t KeyDot(const int8_t* a, const int8_t* b, size_t n);
int32_t KeyDotScalar(const int8_t* a, const int8_t* b, size_t n);
// q_i = round(x_i / s) in [-127, 127] into `out` (x.size() bytes), s = max |x_i| / 127 returned;
// non-finite bins count as 0; a zero (or non-finite) histogram gives the zero key and s = 0.
float QuantiseKey(const std::vector<float>& x, int8_t* out);
}  // namespace internal

// One source's ranked list, for tests and reports.
struct RankedSource {
  std::string name;        // "bow", "terms:text", "histogram:color", ...
  std::vector<int> nodes;  // best first, at most source_depth
};

// The fusion rule (header comment): `sources` ranked lists -> the top_k nodes by RRF score.
std::vector<int> FuseRanks(const std::vector<RankedSource>& sources, int top_k, double rrf_k);

// The words of a fingerprint's local descriptors (every ridge whose RetrievalKeys has
// descriptors of the vocabulary's length) as a tf-idf vector (BowIndex::Vectorise).
BowVector BowVectorOf(const Vocabulary& vocabulary, const BowIndex& weights, const Fingerprint& fp);

class CandidateIndex {
 public:
  // `options.loaded` must be set (the vocabulary; shared, not copied).
  explicit CandidateIndex(const CandidateIndexOptions& options);

  // The keys of a fingerprint: the BoW vector of its descriptors (a vocabulary descent per
  // descriptor: ~1 ms per 1000 descriptors), its terms and histograms.
  // `with_words` false: the BoW vector left empty (no descent).
  NodeKeys KeysOf(const Fingerprint& fp, bool with_words = true) const;
  // Adds node `id` (ids are added in order: id == size()).
  void Add(int id, NodeKeys keys);
  // The candidates for a query: the fusion of every source's ranks (FuseRanks).
  std::vector<int> Candidates(const NodeKeys& query) const;
  // Every source's ranked list for a query (what Candidates fuses).
  std::vector<RankedSource> Rank(const NodeKeys& query) const;

  int size() const { return size_; }
  // A node's keys as kept: the BoW vector and terms as added, the histograms as their
  // one-byte keys give them back (s * q_i, header comment). O(the index's postings): for tests.
  NodeKeys keys(int id) const;
  // The node's BoW vector as a store record (EncodeBowVector) and back. The index keeps the
  // vectors of the nodes added since a ForgetVectorsBelow() that covers them; of other nodes the
  // record is read back from the postings (BowIndex::VectorOf, O(postings)).
  std::string BowRecord(int id) const;
  // Drops the kept vectors of nodes below `id`: the postings hold what queries need, 1.5-2 KB
  // a node. MapStore::Commit calls it once it has stored their records (UnsavedBelow's too).
  void ForgetVectorsBelow(int id);
  // The nodes below `id` whose vectors are kept (added, or rebuilt from a fingerprint for want
  // of a record), ascending: what a store must still write.
  std::vector<int> UnsavedBelow(int id) const;
  BowVector DecodeBowRecord(const std::string& bytes, const std::string& source) const;
  // Rebuilds from a map: each node's BoW vector from `bow_records` (node id -> record, e.g. the
  // store's) when there is one, else from its creating fingerprint.
  void Rebuild(const std::vector<const Fingerprint*>& creating, const std::map<int, std::string>& bow_records,
               const std::string& source);
  const CandidateIndexOptions& options() const { return options_; }
  // Bytes held (the BoW index, the term postings, the histogram keys, the kept BoW vectors).
  size_t MemoryBytes() const;

 private:
  struct TermIndex {
    std::map<std::string, std::vector<int>> postings;  // term -> node ids ascending
  };
  // One ridge's histogram keys: rows of `dims` bytes in blocks of kRowsPerBlock rows (allocated
  // whole, so adding a node never moves the others: no reallocation of the whole matrix, no
  // spare capacity beyond the last block).
  struct DenseKeys {
    static constexpr size_t kRowsPerBlock = 1024;
    size_t dims = 0;
    std::vector<std::vector<int8_t>> blocks;  // kRowsPerBlock * dims bytes each (reserved)
    std::vector<float> scales;                // per row: s
    std::vector<int> ids;                     // per row: the node id (ascending)
    const int8_t* Row(size_t r) const { return blocks[r / kRowsPerBlock].data() + (r % kRowsPerBlock) * dims; }
  };
  // Add, keeping the BoW vector until stored (`keep_vector`) or not (a stored record's).
  void Insert(int id, NodeKeys keys, bool keep_vector);
  CandidateIndexOptions options_;
  BowIndex bow_;
  int size_ = 0;
  std::map<std::string, TermIndex> terms_;  // per ridge
  std::map<std::string, DenseKeys> dense_;  // per ridge
  std::map<int, BowVector> unsaved_bow_;    // node id -> vector, until ForgetVectorsBelow() covers it
};

}  // namespace splintr::slam
