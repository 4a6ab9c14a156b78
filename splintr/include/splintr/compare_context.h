// What the caller of a comparison knows beyond the two fingerprints: running statistics of
// the inputs seen so far and of the map compared against (the SLAM engine keeps both).
#pragma once

#include <map>
#include <optional>
#include <string>

namespace splintr {

// Document frequencies of terms over a collection of documents. The SLAM engine's documents
// are its map nodes and their terms the words read in a node's fingerprints (the text ridge's
// RidgeData::Terms), so a word on every door sign is common and a room number is rare.
struct DocumentFrequencies {
  int documents = 0;                  // N: documents counted
  std::map<std::string, int> counts;  // term -> documents containing it (df), > 0

  // Smoothed inverse document frequency, idf(t) = ln((1 + N) / (1 + df(t))) + 1 (Sparck Jones
  // 1972; the smoothing of scikit-learn's TfidfTransformer, smooth_idf): >= 1, the largest for
  // a term no document has; 1 for every term of an empty collection.
  double Idf(const std::string& term) const;
  void Add(const std::string& term) { ++counts[term]; }
  void Remove(const std::string& term);
};

struct CompareContext {
  std::optional<double> average_keypoint_count;  // mean keypoints per scene seen so far (§4.1.1),
                                                 // > 0, finite
  // Word frequencies over the map's nodes, for the text ridge's `idf` option; null: none
  // (every word weighs 1, as eq. 4.3). Not owned; must outlive the comparison.
  const DocumentFrequencies* word_frequencies = nullptr;
  // "" or "average_keypoint_count = v: ..." (a caller's value, e.g. `compare --average-keypoints`).
  std::string Validate() const;
};

}  // namespace splintr
