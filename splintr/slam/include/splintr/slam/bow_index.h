// A bag-of-words inverted index over map nodes (issue 15): each node is a tf-idf vector of
// vocabulary words (vocabulary.h), L1-normalised, and a query scores every node that shares
// a word with it by DBoW2's L1 score (Gálvez-López & Tardós 2012, after Nistér & Stewénius
// 2006):
//   s(v, w) = 1 - 1/2 |v - w|_1 = 1/2 sum over shared words i of (|v_i| + |w_i| - |v_i - w_i|)
// which for non-negative L1-normalised vectors is the sum over shared words of min(v_i, w_i):
// 1 for equal vectors, 0 for vectors without a word in common. Only the query's words'
// posting lists are read, so a query costs the postings of its words, not the map's size.
//
// Adding a node costs O(its words). The index keeps postings only (node, weight), not the
// nodes' vectors: the caller keeps each node's vector (Add returns it) as bytes beside the
// node (EncodeBowVector, e.g. in the map store's transaction) and rebuilds the index from
// them (DecodeBowVector + Insert). A record names its vocabulary (Vocabulary::id()), so it is
// never read against another vocabulary's words.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "splintr/slam/vocabulary.h"

namespace splintr::slam {

// A node's tf-idf vector: (word id, weight) with word ids strictly ascending, weights > 0
// summing to 1 (L1). Empty when no word has a weight (no descriptors, or only idf-0 words).
struct BowVector {
  std::vector<std::pair<uint32_t, float>> entries;
  bool operator==(const BowVector& o) const = default;
};

// One query result.
struct BowHit {
  int node_id = 0;
  double score = 0;  // DBoW2 L1 score, [0, 1]
  bool operator==(const BowHit& o) const = default;
};

class BowIndex {
 public:
  // `idf`: weight per word id (Vocabulary::idf()); `vocabulary_id` names the vocabulary in
  // records (Vocabulary::id()).
  BowIndex(std::vector<float> idf, uint32_t vocabulary_id);
  explicit BowIndex(const Vocabulary& vocabulary) : BowIndex(vocabulary.idf(), vocabulary.id()) {}

  // The tf-idf vector of a node's words (Vocabulary::Transform; one id per descriptor):
  // tf_i * idf_i (DBoW2's TF_IDF), L1-normalised; idf-0 words dropped (as DBoW2). Word ids
  // outside the vocabulary are a broken invariant (assert) and are skipped.
  BowVector Vectorise(const std::vector<int>& words) const;

  // Adds node `node_id` with its words; returns its vector (to keep, e.g. EncodeBowVector).
  // A node id already present is replaced. O(words in the node) (plus Remove's cost on replace).
  BowVector Add(int node_id, const std::vector<int>& words);
  // Adds a node's ready vector (DecodeBowVector's). Throws common::InputError ("<bow>") when a
  // word is outside the vocabulary.
  void Insert(int node_id, const BowVector& vector);
  // Removes a node; false when absent. O(postings of the whole index): rare (a map forgets
  // nodes seldom), so the index keeps no per-node word lists for it.
  bool Remove(int node_id);
  void Clear();
  // The vector node `node_id` was added with, read back from the postings (empty when absent).
  // O(postings of the whole index): for records of nodes whose vector the caller no longer
  // keeps, and for tests.
  BowVector VectorOf(int node_id) const;
  // Room for `more[w]` further postings of each word w (a rebuild that knows its records'
  // words: the lists then never grow by copying).
  void Reserve(const std::vector<size_t>& more);
  // Gives back the postings' spare capacity (after a rebuild: the lists grew by doubling).
  void ShrinkToFit();

  // The `top_k` nodes by score (descending), ties by node id (ascending); only nodes sharing
  // a word with the query (score > 0). `top_k` <= 0 = all of them. Thread-safe (const).
  std::vector<BowHit> Query(const std::vector<int>& words, int top_k) const;
  std::vector<BowHit> Query(const BowVector& query, int top_k) const;

  int size() const { return static_cast<int>(slots_.size() - free_slots_.size()); }
  bool Contains(int node_id) const { return slot_of_.count(node_id) > 0; }
  int WordCount() const { return static_cast<int>(idf_.size()); }
  uint32_t vocabulary_id() const { return vocabulary_id_; }
  // Bytes the index holds (capacities of its containers, hash-map nodes estimated).
  size_t MemoryBytes() const;

 private:
  struct Posting {
    uint32_t slot;  // index into slots_
    float weight;
  };
  std::vector<float> idf_;
  uint32_t vocabulary_id_;
  std::vector<std::vector<Posting>> postings_;  // per word
  std::vector<int> slots_;                      // slot -> node id (-1 = free)
  std::vector<uint32_t> free_slots_;
  std::unordered_map<int, uint32_t> slot_of_;  // node id -> slot
};

// A node's vector as bytes: u8 format version (1), u32 vocabulary id, u32 count, then per
// entry u32 word, f32 weight (little-endian).
std::string EncodeBowVector(const BowVector& vector, uint32_t vocabulary_id);
// Decodes and checks a record: version, vocabulary id (must equal `vocabulary_id`), length,
// word ids strictly ascending and below `word_count`, weights finite and > 0 summing to 1
// (within 1e-4). Throws common::InputError naming `source` and what is wrong.
BowVector DecodeBowVector(const std::string& bytes, uint32_t vocabulary_id, int word_count, const std::string& source);

// A record's vocabulary id without decoding it (0 when the record is too short to hold one).
uint32_t BowRecordVocabulary(const std::string& bytes);
// Adds one to `per_word[w]` for each word w of a well-formed record (its length matching its
// count; words at or beyond per_word.size() skipped); a malformed record adds nothing (decoding
// it refuses it). For sizing posting lists before a rebuild.
void CountBowRecordWords(const std::string& bytes, std::vector<size_t>* per_word);

// DBoW2's L1 score of two vectors by the definition, 1 - 1/2 |v - w|_1 over the union of
// their words (the reference the index is tested against), clamped to [0, 1].
double L1Score(const BowVector& a, const BowVector& b);

}  // namespace splintr::slam
