#include "splintr/slam/candidate_index.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <algorithm>
#include <cassert>
#include <cmath>
#include <unordered_map>

#include <opencv2/core.hpp>

#include "common/errors.h"

namespace splintr::slam {

// ---- Options ------------------------------------------------------------------------------
void CandidateIndexOptions::Visit(common::OptionsVisitor& v) {
  v.Field("vocabulary", &vocabulary,
          "visual vocabulary file (splintr train-vocabulary), relative to this file; \"\" = the shipped "
          "assets/vocabulary/sift_b10_d4.voc");
  v.Field("top_k", &top_k, "K, candidates compared in full per whole-map search, [1, 100000] (ours: 30, README)");
  v.Field("source_depth", &source_depth, "ranks each source (bow, terms, histograms) gives the fusion, [1, 100000]");
  v.Field("rrf_k", &rrf_k, "reciprocal-rank fusion constant, (0, 10000] (Cormack et al. 2009: 60)");
  v.Field("bow_threshold", &bow_threshold,
          "the bow baseline's match threshold on the DBoW2 L1 score, [0, 1] (ours: 0.5, README)");
  v.Field("measure_recall", &measure_recall,
          "also score every node at each whole-map search to measure retrieval recall (slow; decisions unchanged)");
}

std::string CandidateIndexOptions::Validate() const {
  for (const std::string& m :
       {common::CheckRange("top_k", top_k, 1, 100000), common::CheckRange("source_depth", source_depth, 1, 100000),
        common::CheckRange("rrf_k", rrf_k, 1e-9, 10000), common::CheckRange("bow_threshold", bow_threshold, 0, 1)}) {
    if (!m.empty()) return m;
  }
  return "";
}

std::string DefaultVocabularyPath() { return std::string(SPLINTR_SOURCE_DIR) + "/assets/vocabulary/sift_b10_d4.voc"; }

// ---- Fusion -------------------------------------------------------------------------------
std::vector<int> FuseRanks(const std::vector<RankedSource>& sources, int top_k, double rrf_k) {
  // Sum of 1 / (k + rank) per node over the sources ranking it (ranks from 1).
  std::map<int, double> fused;
  for (const RankedSource& s : sources) {
    for (size_t r = 0; r < s.nodes.size(); ++r) fused[s.nodes[r]] += 1.0 / (rrf_k + static_cast<double>(r + 1));
  }
  std::vector<std::pair<int, double>> all(fused.begin(), fused.end());
  // Fused score descending, node id ascending (std::map gave ids ascending; stable keeps them).
  std::stable_sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  std::vector<int> out;
  for (size_t i = 0; i < all.size() && static_cast<int>(i) < top_k; ++i) out.push_back(all[i].first);
  return out;
}

// ---- The index ----------------------------------------------------------------------------
namespace {

// a · b in eight partial sums (lanes j, j + 8, ...), added in a fixed order at the end: a
// sequential sum waits on each addition in turn (960 of them for a colour histogram), this
// one runs in SIMD registers. The order is the code's, not the CPU's (and the build does not
// contract to fused multiply-adds, CMakeLists.txt), so the floats do not depend on the machine.
// They can differ from a sequential sum's in the last bits, so a near-tie in the histogram
// ranking could fall the other way than before this change (index mode only; the default
// scenario's index-mode outputs are byte-identical before and after).
float Dot(const float* a, const float* b, size_t n) {
  float lane[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  size_t i = 0;
#if defined(__SSE2__)
  // The same lanes in two SSE registers (x86-64's baseline): each lane's products and sums
  // are the scalar ones, so the result is too.
  __m128 lo = _mm_setzero_ps(), hi = _mm_setzero_ps();
  for (; i + 8 <= n; i += 8) {
    lo = _mm_add_ps(lo, _mm_mul_ps(_mm_loadu_ps(a + i), _mm_loadu_ps(b + i)));
    hi = _mm_add_ps(hi, _mm_mul_ps(_mm_loadu_ps(a + i + 4), _mm_loadu_ps(b + i + 4)));
  }
  _mm_storeu_ps(lane, lo);
  _mm_storeu_ps(lane + 4, hi);
#endif
  for (; i + 8 <= n; i += 8) {
    for (int j = 0; j < 8; ++j) lane[j] += a[i + j] * b[i + j];
  }
  for (; i < n; ++i) lane[i % 8] += a[i] * b[i];
  return ((lane[0] + lane[1]) + (lane[2] + lane[3])) + ((lane[4] + lane[5]) + (lane[6] + lane[7]));
}

// Centred and L2-normalised: the correlation of eq. 4.4 becomes a dot product. All-equal
// bins (no variance) give the zero vector, which correlates with nothing.
std::vector<float> Standardise(const std::vector<float>& h) {
  if (h.empty()) return {};
  double mean = 0;
  for (float x : h) mean += x;
  mean /= static_cast<double>(h.size());
  double norm = 0;
  for (float x : h) norm += (x - mean) * (x - mean);
  norm = std::sqrt(norm);
  std::vector<float> out(h.size(), 0.0f);
  if (norm <= 0) return out;
  for (size_t i = 0; i < h.size(); ++i) out[i] = static_cast<float>((h[i] - mean) / norm);
  return out;
}

// The first `depth` of (node, score > 0), by score descending then node ascending.
std::vector<int> Ranked(std::vector<std::pair<int, double>> scored, int depth) {
  scored.erase(std::remove_if(scored.begin(), scored.end(), [](const auto& p) { return !(p.second > 0); }),
               scored.end());
  auto better = [](const auto& a, const auto& b) {
    return a.second != b.second ? a.second > b.second : a.first < b.first;
  };
  const size_t keep = std::min(scored.size(), static_cast<size_t>(depth));
  std::partial_sort(scored.begin(), scored.begin() + static_cast<long>(keep), scored.end(), better);
  std::vector<int> out;
  for (size_t i = 0; i < keep; ++i) out.push_back(scored[i].first);
  return out;
}

}  // namespace

BowVector BowVectorOf(const Vocabulary& vocabulary, const BowIndex& weights, const Fingerprint& fp) {
  std::vector<int> words;
  for (const auto& [name, data] : fp.ridges) {
    if (!data) continue;
    RetrievalKeys r = data->Keys();
    if (r.descriptor_length != kVocabularyDims || r.descriptors.empty()) continue;
    const cv::Mat m(static_cast<int>(r.descriptors.size() / kVocabularyDims), kVocabularyDims, CV_8U,
                    r.descriptors.data());
    const std::vector<int> w = vocabulary.Transform(m);
    words.insert(words.end(), w.begin(), w.end());
  }
  return weights.Vectorise(words);
}

CandidateIndex::CandidateIndex(const CandidateIndexOptions& options)
    : options_(options), bow_(options.loaded ? BowIndex(*options.loaded) : BowIndex({}, 0)) {
  if (!options_.loaded) throw std::logic_error("CandidateIndex: no vocabulary loaded");
}

NodeKeys CandidateIndex::KeysOf(const Fingerprint& fp, bool with_words) const {
  NodeKeys k;
  std::vector<int> words;
  for (const auto& [name, data] : fp.ridges) {
    if (!data || (!with_words && data->DescriptorKeysOnly())) continue;
    RetrievalKeys r = data->Keys();
    // Local descriptors of the vocabulary's length: their words, every such ridge's together.
    if (with_words && r.descriptor_length == kVocabularyDims && !r.descriptors.empty()) {
      const cv::Mat m(static_cast<int>(r.descriptors.size() / kVocabularyDims), kVocabularyDims, CV_8U,
                      r.descriptors.data());
      const std::vector<int> w = options_.loaded->Transform(m);
      words.insert(words.end(), w.begin(), w.end());
    }
    if (!r.terms.empty()) {
      std::sort(r.terms.begin(), r.terms.end());
      r.terms.erase(std::unique(r.terms.begin(), r.terms.end()), r.terms.end());
      k.terms[name] = std::move(r.terms);
    }
    if (!r.histogram.empty()) k.histograms[name] = Standardise(r.histogram);
  }
  k.bow = bow_.Vectorise(words);
  return k;
}

void CandidateIndex::Add(int id, NodeKeys keys) {
  assert(id == size() && "nodes are added in id order");
  (void)id;
  bow_.Insert(id, keys.bow);
  for (const auto& [ridge, terms] : keys.terms) {
    for (const std::string& t : terms) terms_[ridge].postings[t].push_back(id);
  }
  for (const auto& [ridge, h] : keys.histograms) {
    std::vector<float>& rows = dense_[ridge];
    std::vector<int>& ids = dense_ids_[ridge];
    // A map's histograms all have the same shape; one of another is a broken invariant.
    if (!ids.empty() && rows.size() / ids.size() != h.size()) {
      throw common::InputError("<candidate index>", "histogram", ridge, "histograms of different sizes in one map");
    }
    rows.insert(rows.end(), h.begin(), h.end());
    ids.push_back(id);
  }
  keys.histograms.clear();
  nodes_.push_back(std::move(keys));
}

NodeKeys CandidateIndex::keys(int id) const {
  NodeKeys k = nodes_.at(id);
  for (const auto& [ridge, ids] : dense_ids_) {
    const auto it = std::lower_bound(ids.begin(), ids.end(), id);
    if (it == ids.end() || *it != id) continue;
    const std::vector<float>& rows = dense_.at(ridge);
    const size_t dims = rows.size() / ids.size(), row = static_cast<size_t>(it - ids.begin());
    k.histograms[ridge].assign(rows.begin() + static_cast<long>(row * dims),
                               rows.begin() + static_cast<long>((row + 1) * dims));
  }
  return k;
}

std::vector<RankedSource> CandidateIndex::Rank(const NodeKeys& query) const {
  const int depth = options_.source_depth;
  std::vector<RankedSource> out;
  // Visual words: the BoW index's own ranking (score descending, node id ascending).
  {
    RankedSource s{"bow", {}};
    for (const BowHit& h : bow_.Query(query.bow, depth)) s.nodes.push_back(h.node_id);
    out.push_back(std::move(s));
  }
  // Terms: the sum of the shared terms' idf.
  const double n = static_cast<double>(size());
  for (const auto& [ridge, terms] : query.terms) {
    const auto index = terms_.find(ridge);
    if (index == terms_.end()) continue;
    std::unordered_map<int, double> score;
    for (const std::string& t : terms) {
      const auto p = index->second.postings.find(t);
      if (p == index->second.postings.end()) continue;
      const double idf = std::log(1.0 + n / static_cast<double>(p->second.size()));
      for (int id : p->second) score[id] += idf;
    }
    out.push_back({"terms:" + ridge, Ranked({score.begin(), score.end()}, depth)});
  }
  // Histograms: correlation, brute force over the map.
  for (const auto& [ridge, h] : query.histograms) {
    const auto rows = dense_.find(ridge);
    if (rows == dense_.end()) continue;
    const std::vector<int>& ids = dense_ids_.at(ridge);
    const size_t dims = h.size();
    if (ids.empty() || rows->second.size() / ids.size() != dims) continue;
    std::vector<std::pair<int, double>> scored(ids.size());
    for (size_t r = 0; r < ids.size(); ++r) scored[r] = {ids[r], Dot(rows->second.data() + r * dims, h.data(), dims)};
    out.push_back({"histogram:" + ridge, Ranked(std::move(scored), depth)});
  }
  return out;
}

std::vector<int> CandidateIndex::Candidates(const NodeKeys& query) const {
  return FuseRanks(Rank(query), options_.top_k, options_.rrf_k);
}

std::string CandidateIndex::BowRecord(int id) const { return EncodeBowVector(nodes_.at(id).bow, bow_.vocabulary_id()); }

BowVector CandidateIndex::DecodeBowRecord(const std::string& bytes, const std::string& source) const {
  return DecodeBowVector(bytes, bow_.vocabulary_id(), bow_.WordCount(), source);
}

void CandidateIndex::Rebuild(const std::vector<const Fingerprint*>& creating,
                             const std::map<int, std::string>& bow_records, const std::string& source) {
  bow_.Clear();
  terms_.clear();
  dense_.clear();
  dense_ids_.clear();
  nodes_.clear();
  for (size_t id = 0; id < creating.size(); ++id) {
    const auto rec = bow_records.find(static_cast<int>(id));
    // The terms and histograms are cheap to take again; the words come from the record when
    // it was made with this vocabulary (a record of another one is recomputed, not refused).
    NodeKeys k;
    if (rec != bow_records.end()) {
      uint32_t record_vocabulary = 0;
      if (rec->second.size() >= 5) {
        for (int b = 0; b < 4; ++b)
          record_vocabulary |= static_cast<uint32_t>(static_cast<uint8_t>(rec->second[1 + b])) << (8 * b);
      }
      if (record_vocabulary == bow_.vocabulary_id()) {
        k = KeysOf(*creating[id], false);
        k.bow = DecodeBowRecord(rec->second, source + " (node " + std::to_string(id) + ")");
        Add(static_cast<int>(id), std::move(k));
        continue;
      }
    }
    Add(static_cast<int>(id), KeysOf(*creating[id]));
  }
}

size_t CandidateIndex::MemoryBytes() const {
  size_t bytes = bow_.MemoryBytes();
  for (const auto& [ridge, t] : terms_) {
    for (const auto& [term, ids] : t.postings) bytes += term.capacity() + ids.capacity() * sizeof(int) + 64;
  }
  for (const auto& [ridge, rows] : dense_) bytes += rows.capacity() * sizeof(float);
  for (const auto& [ridge, ids] : dense_ids_) bytes += ids.capacity() * sizeof(int);
  for (const NodeKeys& k : nodes_) {
    bytes += sizeof(NodeKeys) + k.bow.entries.capacity() * sizeof(k.bow.entries[0]);
    for (const auto& [ridge, terms] : k.terms) {
      for (const std::string& t : terms) bytes += sizeof(std::string) + t.capacity();
    }
  }
  return bytes;
}

}  // namespace splintr::slam
