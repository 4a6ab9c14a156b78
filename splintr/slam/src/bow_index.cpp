#include "splintr/slam/bow_index.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "common/errors.h"
#include "splintr/bytes.h"

namespace splintr::slam {

namespace {
constexpr uint8_t kBowRecordVersion = 1;
constexpr double kL1Tolerance = 1e-4;  // a record's weights sum to 1 within this (float weights)
}  // namespace

BowIndex::BowIndex(std::vector<float> idf, uint32_t vocabulary_id)
    : idf_(std::move(idf)), vocabulary_id_(vocabulary_id), postings_(idf_.size()) {}

BowVector BowIndex::Vectorise(const std::vector<int>& words) const {
  // Term counts per word (tf up to the common factor 1/n, which the L1 normalisation removes).
  std::vector<int> sorted = words;
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::pair<uint32_t, double>> weighted;
  double sum = 0;
  for (size_t i = 0; i < sorted.size();) {
    size_t j = i;
    while (j < sorted.size() && sorted[j] == sorted[i]) ++j;
    const int w = sorted[i];
    const bool known = w >= 0 && static_cast<size_t>(w) < idf_.size();
    assert(known && "word id outside the vocabulary");
    if (known && idf_[w] > 0) {
      const double value = double(j - i) * idf_[w];
      weighted.emplace_back(static_cast<uint32_t>(w), value);
      sum += value;
    }
    i = j;
  }
  // L1 normalisation.
  BowVector v;
  v.entries.reserve(weighted.size());
  for (const auto& [w, value] : weighted) {
    const float x = static_cast<float>(value / sum);
    if (x > 0) v.entries.emplace_back(w, x);
  }
  return v;
}

BowVector BowIndex::Add(int node_id, const std::vector<int>& words) {
  BowVector v = Vectorise(words);
  Insert(node_id, v);
  return v;
}

void BowIndex::Insert(int node_id, const BowVector& vector) {
  for (const auto& [w, weight] : vector.entries) {
    if (w >= idf_.size()) {
      throw common::InputError("<bow>", "word", std::to_string(w),
                               "word outside the vocabulary of " + std::to_string(idf_.size()) + " words");
    }
  }
  if (Contains(node_id)) Remove(node_id);
  // A slot for the node (a freed one first); postings name slots, not ids, to stay 8 bytes.
  uint32_t slot;
  if (!free_slots_.empty()) {
    slot = free_slots_.back();
    free_slots_.pop_back();
    slots_[slot] = node_id;
  } else {
    slot = static_cast<uint32_t>(slots_.size());
    slots_.push_back(node_id);
  }
  slot_of_[node_id] = slot;
  for (const auto& [w, weight] : vector.entries) postings_[w].push_back({slot, weight});
}

bool BowIndex::Remove(int node_id) {
  const auto it = slot_of_.find(node_id);
  if (it == slot_of_.end()) return false;
  const uint32_t slot = it->second;
  for (std::vector<Posting>& list : postings_) {
    list.erase(std::remove_if(list.begin(), list.end(), [slot](const Posting& p) { return p.slot == slot; }),
               list.end());
  }
  slots_[slot] = -1;
  free_slots_.push_back(slot);
  slot_of_.erase(it);
  return true;
}

void BowIndex::Clear() {
  for (std::vector<Posting>& list : postings_) std::vector<Posting>().swap(list);
  slots_.clear();
  free_slots_.clear();
  slot_of_.clear();
}

BowVector BowIndex::VectorOf(int node_id) const {
  BowVector v;
  const auto it = slot_of_.find(node_id);
  if (it == slot_of_.end()) return v;
  // Words ascending, as Vectorise made them; a node has at most one posting per word.
  for (size_t w = 0; w < postings_.size(); ++w) {
    for (const Posting& p : postings_[w]) {
      if (p.slot == it->second) {
        v.entries.emplace_back(static_cast<uint32_t>(w), p.weight);
        break;
      }
    }
  }
  return v;
}

void BowIndex::Reserve(const std::vector<size_t>& more) {
  for (size_t w = 0; w < more.size() && w < postings_.size(); ++w) {
    if (more[w] > 0) postings_[w].reserve(postings_[w].size() + more[w]);
  }
}

void BowIndex::ShrinkToFit() {
  for (std::vector<Posting>& list : postings_) list.shrink_to_fit();
  slots_.shrink_to_fit();
  free_slots_.shrink_to_fit();
}

std::vector<BowHit> BowIndex::Query(const std::vector<int>& words, int top_k) const {
  return Query(Vectorise(words), top_k);
}

std::vector<BowHit> BowIndex::Query(const BowVector& query, int top_k) const {
  // Accumulate over the inverted file: 1/2 (|q| + |v| - |q - v|) = min(q, v) per shared word.
  // Each node's sum runs in the query's word order, so a score does not depend on the order
  // nodes were added in.
  std::vector<double> acc(slots_.size(), 0.0);
  std::vector<uint32_t> touched;
  for (const auto& [w, q] : query.entries) {
    if (w >= postings_.size()) continue;
    for (const Posting& p : postings_[w]) {
      if (acc[p.slot] == 0.0) touched.push_back(p.slot);
      acc[p.slot] += std::min(q, p.weight);
    }
  }
  std::vector<BowHit> hits;
  hits.reserve(touched.size());
  for (uint32_t s : touched) hits.push_back({slots_[s], std::clamp(acc[s], 0.0, 1.0)});
  // Best first, ties by node id.
  const auto better = [](const BowHit& a, const BowHit& b) {
    return a.score != b.score ? a.score > b.score : a.node_id < b.node_id;
  };
  if (top_k > 0 && static_cast<size_t>(top_k) < hits.size()) {
    std::partial_sort(hits.begin(), hits.begin() + top_k, hits.end(), better);
    hits.resize(static_cast<size_t>(top_k));
  } else {
    std::sort(hits.begin(), hits.end(), better);
  }
  return hits;
}

size_t BowIndex::MemoryBytes() const {
  size_t bytes = sizeof(*this) + idf_.capacity() * sizeof(float) + postings_.capacity() * sizeof(postings_[0]);
  for (const std::vector<Posting>& list : postings_) bytes += list.capacity() * sizeof(Posting);
  bytes += slots_.capacity() * sizeof(int) + free_slots_.capacity() * sizeof(uint32_t);
  // An unordered_map element: its value, the next pointer and the cached hash (libstdc++), plus
  // one bucket pointer per bucket.
  bytes += slot_of_.size() * (sizeof(std::pair<const int, uint32_t>) + 2 * sizeof(void*)) +
           slot_of_.bucket_count() * sizeof(void*);
  return bytes;
}

std::string EncodeBowVector(const BowVector& vector, uint32_t vocabulary_id) {
  ByteWriter w;
  w.U8(kBowRecordVersion);
  w.U32(vocabulary_id);
  w.U32(static_cast<uint32_t>(vector.entries.size()));
  for (const auto& [word, weight] : vector.entries) {
    w.U32(word);
    w.F32(weight);
  }
  return w.bytes();
}

uint32_t BowRecordVocabulary(const std::string& bytes) {
  if (bytes.size() < 5) return 0;
  ByteReader r(std::string_view(bytes).substr(1, 4));
  return r.U32();
}

void CountBowRecordWords(const std::string& bytes, std::vector<size_t>* per_word) {
  if (bytes.size() < 9) return;
  ByteReader r(std::string_view(bytes).substr(5));
  const uint32_t count = r.U32();
  if (r.remaining() != 8 * static_cast<size_t>(count)) return;
  for (uint32_t i = 0; i < count; ++i) {
    const uint32_t word = r.U32();
    r.U32();  // the weight
    if (word < per_word->size()) (*per_word)[word] += 1;
  }
}

BowVector DecodeBowVector(const std::string& bytes, uint32_t vocabulary_id, int word_count, const std::string& source) {
  BowVector v;
  try {
    ByteReader r(bytes);
    const uint8_t version = r.U8();
    if (version != kBowRecordVersion) {
      throw common::InputError(source, "version", std::to_string(version), "unsupported BoW record version");
    }
    const uint32_t id = r.U32();
    if (id != vocabulary_id) {
      throw common::InputError(source, "vocabulary", std::to_string(id),
                               "BoW record of another vocabulary (this one is " + std::to_string(vocabulary_id) + ")");
    }
    const uint32_t count = r.U32();
    if (count != r.remaining() / 8 || r.remaining() % 8 != 0) {
      throw common::InputError(
          source, "count", std::to_string(count),
          "BoW record length does not match its count (" + std::to_string(r.remaining()) + " bytes of entries)");
    }
    v.entries.reserve(count);
    double sum = 0;
    for (uint32_t i = 0; i < count; ++i) {
      const uint32_t word = r.U32();
      const float weight = r.FiniteF32();
      if (word >= static_cast<uint32_t>(word_count) || (i > 0 && word <= v.entries.back().first)) {
        throw common::InputError(source, "word", std::to_string(word),
                                 "word ids must ascend and be below " + std::to_string(word_count));
      }
      if (!(weight > 0)) throw common::InputError(source, "weight", std::to_string(weight), "weight must be > 0");
      v.entries.emplace_back(word, weight);
      sum += weight;
    }
    if (count > 0 && std::abs(sum - 1.0) > kL1Tolerance) {
      throw common::InputError(source, "weights", std::to_string(sum), "weights must sum to 1 (L1-normalised)");
    }
  } catch (const FormatError& e) {
    throw common::InputError(source, "", "", std::string("malformed BoW record: ") + e.what());
  }
  return v;
}

double L1Score(const BowVector& a, const BowVector& b) {
  // |a - b|_1 over the union of the words (both lists ascend).
  double d = 0;
  size_t i = 0, j = 0;
  while (i < a.entries.size() || j < b.entries.size()) {
    if (j == b.entries.size() || (i < a.entries.size() && a.entries[i].first < b.entries[j].first)) {
      d += a.entries[i++].second;
    } else if (i == a.entries.size() || b.entries[j].first < a.entries[i].first) {
      d += b.entries[j++].second;
    } else {
      d += std::abs(double(a.entries[i++].second) - double(b.entries[j++].second));
    }
  }
  return std::clamp(1.0 - 0.5 * d, 0.0, 1.0);
}

}  // namespace splintr::slam
