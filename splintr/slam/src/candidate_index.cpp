#include "splintr/slam/candidate_index.h"

#if defined(__x86_64__)
#include <immintrin.h>
#define SPLINTR_HAVE_AVX2_KERNEL 1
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
namespace internal {

int32_t KeyDotScalar(const int8_t* a, const int8_t* b, size_t n) {
  int32_t sum = 0;
  for (size_t i = 0; i < n; ++i) sum += int32_t{a[i]} * int32_t{b[i]};
  return sum;
}

namespace {
#ifdef SPLINTR_HAVE_AVX2_KERNEL
// 32 bins at a time: bytes widened to 16 bits, products summed in pairs into 32 bits (vpmaddwd).
__attribute__((target("avx2"))) int32_t KeyDotAvx2(const int8_t* a, const int8_t* b, size_t n) {
  __m256i acc = _mm256_setzero_si256();
  size_t i = 0;
  for (; i + 32 <= n; i += 32) {
    const __m256i va = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(a + i));
    const __m256i vb = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(b + i));
    const __m256i a_lo = _mm256_cvtepi8_epi16(_mm256_castsi256_si128(va));
    const __m256i a_hi = _mm256_cvtepi8_epi16(_mm256_extracti128_si256(va, 1));
    const __m256i b_lo = _mm256_cvtepi8_epi16(_mm256_castsi256_si128(vb));
    const __m256i b_hi = _mm256_cvtepi8_epi16(_mm256_extracti128_si256(vb, 1));
    acc = _mm256_add_epi32(acc, _mm256_madd_epi16(a_lo, b_lo));
    acc = _mm256_add_epi32(acc, _mm256_madd_epi16(a_hi, b_hi));
  }
  __m128i s = _mm_add_epi32(_mm256_castsi256_si128(acc), _mm256_extracti128_si256(acc, 1));
  s = _mm_add_epi32(s, _mm_shuffle_epi32(s, 0x4E));
  s = _mm_add_epi32(s, _mm_shuffle_epi32(s, 0xB1));
  return _mm_cvtsi128_si32(s) + KeyDotScalar(a + i, b + i, n - i);
}

bool HaveAvx2() {
  static const bool have = __builtin_cpu_supports("avx2");
  return have;
}
#endif
}  // namespace

int32_t KeyDot(const int8_t* a, const int8_t* b, size_t n) {
#ifdef SPLINTR_HAVE_AVX2_KERNEL
  if (HaveAvx2()) return KeyDotAvx2(a, b, n);
#endif
  return KeyDotScalar(a, b, n);
}

float QuantiseKey(const std::vector<float>& x, int8_t* out) {
  float max = 0;
  for (float v : x) {
    if (std::isfinite(v)) max = std::max(max, std::fabs(v));
  }
  const float s = max / 127.0f;
  if (!(s > 0) || !std::isfinite(s)) {
    std::fill(out, out + x.size(), int8_t{0});
    return 0;
  }
  for (size_t i = 0; i < x.size(); ++i) {
    out[i] = std::isfinite(x[i]) ? static_cast<int8_t>(std::clamp(std::lround(x[i] / s), -127L, 127L)) : int8_t{0};
  }
  return s;
}

}  // namespace internal

namespace {

using internal::KeyDot;
using internal::QuantiseKey;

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

void CandidateIndex::Add(int id, NodeKeys keys) { Insert(id, std::move(keys), true); }

void CandidateIndex::Insert(int id, NodeKeys keys, bool keep_vector) {
  assert(id == size() && "nodes are added in id order");
  bow_.Insert(id, keys.bow);
  for (const auto& [ridge, terms] : keys.terms) {
    for (const std::string& t : terms) terms_[ridge].postings[t].push_back(id);
  }
  for (const auto& [ridge, h] : keys.histograms) {
    DenseKeys& d = dense_[ridge];
    // A map's histograms all have the same shape; one of another is a broken invariant.
    if (!d.ids.empty() && d.dims != h.size()) {
      throw common::InputError("<candidate index>", "histogram", ridge, "histograms of different sizes in one map");
    }
    if (h.size() > internal::kMaxKeyBins) {
      throw common::InputError(
          "<candidate index>", "histogram", ridge,
          std::to_string(h.size()) + " bins: more than the one-byte keys' " + std::to_string(internal::kMaxKeyBins));
    }
    d.dims = h.size();
    const size_t row = d.ids.size();
    if (row % DenseKeys::kRowsPerBlock == 0) {
      d.blocks.emplace_back();
      d.blocks.back().reserve(DenseKeys::kRowsPerBlock * d.dims);
    }
    std::vector<int8_t>& block = d.blocks.back();
    // (A copied index's last block has no spare capacity: reserved again, not doubled.)
    if (block.capacity() < DenseKeys::kRowsPerBlock * d.dims) block.reserve(DenseKeys::kRowsPerBlock * d.dims);
    block.resize(block.size() + d.dims);
    d.scales.push_back(QuantiseKey(h, block.data() + block.size() - d.dims));
    d.ids.push_back(id);
  }
  // Empty ones too: BowRecord never scans the postings for them.
  if (keep_vector) unsaved_bow_.emplace(id, std::move(keys.bow));
  size_ = id + 1;
}

void CandidateIndex::ForgetVectorsBelow(int id) {
  unsaved_bow_.erase(unsaved_bow_.begin(), unsaved_bow_.lower_bound(id));
}

std::vector<int> CandidateIndex::UnsavedBelow(int id) const {
  std::vector<int> out;
  for (auto it = unsaved_bow_.begin(); it != unsaved_bow_.end() && it->first < id; ++it) out.push_back(it->first);
  return out;
}

NodeKeys CandidateIndex::keys(int id) const {
  NodeKeys k;
  if (id < 0 || id >= size()) throw std::out_of_range("CandidateIndex::keys: no node " + std::to_string(id));
  const auto bow = unsaved_bow_.find(id);
  k.bow = bow != unsaved_bow_.end() ? bow->second : bow_.VectorOf(id);
  for (const auto& [ridge, t] : terms_) {
    for (const auto& [term, ids] : t.postings) {
      if (std::binary_search(ids.begin(), ids.end(), id)) k.terms[ridge].push_back(term);  // terms ascending
    }
  }
  for (const auto& [ridge, d] : dense_) {
    const auto it = std::lower_bound(d.ids.begin(), d.ids.end(), id);
    if (it == d.ids.end() || *it != id) continue;
    const size_t row = static_cast<size_t>(it - d.ids.begin());
    const int8_t* q = d.Row(row);
    std::vector<float>& h = k.histograms[ridge];
    for (size_t i = 0; i < d.dims; ++i) h.push_back(d.scales[row] * static_cast<float>(q[i]));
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
  // Histograms: correlation of the one-byte keys, brute force over the map.
  for (const auto& [ridge, h] : query.histograms) {
    const auto found = dense_.find(ridge);
    if (found == dense_.end()) continue;
    const DenseKeys& d = found->second;
    if (d.ids.empty() || d.dims != h.size()) continue;
    std::vector<int8_t> q(h.size());
    const double sq = QuantiseKey(h, q.data());
    std::vector<std::pair<int, double>> scored(d.ids.size());
    for (size_t r = 0; r < d.ids.size(); ++r) {
      scored[r] = {d.ids[r], sq * d.scales[r] * static_cast<double>(KeyDot(d.Row(r), q.data(), d.dims))};
    }
    out.push_back({"histogram:" + ridge, Ranked(std::move(scored), depth)});
  }
  return out;
}

std::vector<int> CandidateIndex::Candidates(const NodeKeys& query) const {
  return FuseRanks(Rank(query), options_.top_k, options_.rrf_k);
}

std::string CandidateIndex::BowRecord(int id) const {
  if (id < 0 || id >= size()) throw std::out_of_range("CandidateIndex::BowRecord: no node " + std::to_string(id));
  const auto it = unsaved_bow_.find(id);
  return EncodeBowVector(it != unsaved_bow_.end() ? it->second : bow_.VectorOf(id), bow_.vocabulary_id());
}

BowVector CandidateIndex::DecodeBowRecord(const std::string& bytes, const std::string& source) const {
  return DecodeBowVector(bytes, bow_.vocabulary_id(), bow_.WordCount(), source);
}

void CandidateIndex::Rebuild(const std::vector<const Fingerprint*>& creating,
                             const std::map<int, std::string>& bow_records, const std::string& source) {
  bow_.Clear();
  terms_.clear();
  dense_.clear();
  unsaved_bow_.clear();
  size_ = 0;
  // The postings each word will get from the records, so the lists are allocated once.
  {
    std::vector<size_t> more(static_cast<size_t>(bow_.WordCount()), 0);
    for (const auto& [id, rec] : bow_records) {
      if (id >= 0 && static_cast<size_t>(id) < creating.size() && BowRecordVocabulary(rec) == bow_.vocabulary_id()) {
        CountBowRecordWords(rec, &more);
      }
    }
    bow_.Reserve(more);
  }
  for (size_t id = 0; id < creating.size(); ++id) {
    const auto rec = bow_records.find(static_cast<int>(id));
    // The terms and histograms are cheap to take again; the words come from the record when
    // it was made with this vocabulary (a record of another one is recomputed, not refused).
    if (rec != bow_records.end() && BowRecordVocabulary(rec->second) == bow_.vocabulary_id()) {
      NodeKeys k = KeysOf(*creating[id], false);
      k.bow = DecodeBowRecord(rec->second, source + " (node " + std::to_string(id) + ")");
      Insert(static_cast<int>(id), std::move(k), false);  // stored already: the vector not kept
      continue;
    }
    Insert(static_cast<int>(id), KeysOf(*creating[id]), true);
  }
  // The lists grew by doubling; a rebuilt map keeps only what it holds.
  bow_.ShrinkToFit();
  for (auto& [ridge, t] : terms_) {
    for (auto& [term, ids] : t.postings) ids.shrink_to_fit();
  }
  for (auto& [ridge, d] : dense_) {
    d.scales.shrink_to_fit();
    d.ids.shrink_to_fit();
  }
}

size_t CandidateIndex::MemoryBytes() const {
  size_t bytes = bow_.MemoryBytes();
  for (const auto& [ridge, t] : terms_) {
    for (const auto& [term, ids] : t.postings) bytes += term.capacity() + ids.capacity() * sizeof(int) + 64;
  }
  for (const auto& [ridge, d] : dense_) {
    for (const std::vector<int8_t>& b : d.blocks) bytes += b.capacity();
    bytes += d.blocks.capacity() * sizeof(d.blocks[0]) + d.scales.capacity() * sizeof(float) +
             d.ids.capacity() * sizeof(int);
  }
  for (const auto& [id, v] : unsaved_bow_) bytes += sizeof(v) + 48 + v.entries.capacity() * sizeof(v.entries[0]);
  return bytes;
}

}  // namespace splintr::slam
