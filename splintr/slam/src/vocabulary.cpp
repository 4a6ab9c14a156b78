#include "splintr/slam/vocabulary.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <filesystem>
#include <limits>
#include <numeric>
#include <thread>

#include "common/errors.h"
#include "common/file.h"
#include "common/rng.h"
#include "splintr/bytes.h"

namespace splintr::slam {

void VocabularyOptions::Visit(common::OptionsVisitor& v) {
  v.Field("branching", &branching, "k, children per node, [2, 100] (Nister & Stewenius 2006, DBoW2: 10)");
  v.Field("depth", &depth,
          "L, levels below the root, [1, 10], branching^depth <= 10^7 words (ours: 5 = 10^5 words; DBoW2's "
          "ORB vocabulary: 6)");
  v.Field("kmeans_iterations", &kmeans_iterations,
          "Lloyd iterations per node at most, [1, 1000]; stops when no assignment changes (ours: 20)");
  v.Field("seed", &seed, "seed of the k-means++ seeding and the descriptor sample, [0, 2^31)");
  v.Field("max_descriptors", &max_descriptors,
          "training descriptors given to k-means at most (seeded sample), 0 = all, [0, 100000000] (ours: 10^6)");
  v.Field("threads", &threads, "worker threads, 0 = hardware concurrency, [0, 256]; the result does not depend on it");
}

std::string VocabularyOptions::Validate() const {
  const std::string m =
      common::FirstError({common::CheckRange("branching", branching, 2, 100), common::CheckRange("depth", depth, 1, 10),
                          common::CheckRange("kmeans_iterations", kmeans_iterations, 1, 1000),
                          common::CheckRange("seed", seed, 0, std::numeric_limits<int>::max()),
                          common::CheckRange("max_descriptors", max_descriptors, 0, 100000000),
                          common::CheckRange("threads", threads, 0, 256)});
  if (!m.empty()) return m;
  if (std::pow(double(branching), double(depth)) > 1e7) {
    return "depth = " + std::to_string(depth) + ": branching^depth must be at most 10^7 words (branching " +
           std::to_string(branching) + ")";
  }
  return "";
}

namespace {

constexpr char kMagic[] = "SPLVOCAB";  // 8 bytes, no terminator written
constexpr size_t kMagicSize = 8;
constexpr size_t kHeaderSize = kMagicSize + 4 + 8;  // magic, version, payload bytes
constexpr uint32_t kMaxNodes = 20000000;            // > 10^7 words and their inner nodes

using Centre = std::array<uint8_t, kVocabularyDims>;

// Squared L2 distance of a uint8 point to a float centre. Eight partial sums in a fixed order,
// so the compiler may vectorise it without reassociating (the result is the same everywhere).
inline float Dist2(const uint8_t* p, const float* c) {
  float s[8] = {};
  for (int d = 0; d < kVocabularyDims; d += 8) {
    for (int j = 0; j < 8; ++j) {
      const float diff = float(p[d + j]) - c[d + j];
      s[j] += diff * diff;
    }
  }
  return ((s[0] + s[1]) + (s[2] + s[3])) + ((s[4] + s[5]) + (s[6] + s[7]));
}

// The same of a float descriptor to a uint8 centre (Transform).
inline float Dist2(const float* q, const uint8_t* c) {
  float s[8] = {};
  for (int d = 0; d < kVocabularyDims; d += 8) {
    for (int j = 0; j < 8; ++j) {
      const float diff = q[d + j] - float(c[d + j]);
      s[j] += diff * diff;
    }
  }
  return ((s[0] + s[1]) + (s[2] + s[3])) + ((s[4] + s[5]) + (s[6] + s[7]));
}

// Runs fn(begin, end) over [0, n) in contiguous chunks on up to `threads` threads; serially when
// the work is small. Callers only write per-index results, so the split never shows.
template <typename F>
void ParallelFor(size_t n, int threads, size_t work_per_item, const F& fn) {
  constexpr size_t kMinWorkPerThread = 1 << 18;  // below this a thread costs more than it saves
  const size_t useful = std::max<size_t>(1, n * work_per_item / kMinWorkPerThread);
  const size_t t = std::min<size_t>(static_cast<size_t>(threads), std::min(useful, n));
  if (t <= 1) {
    fn(size_t{0}, n);
    return;
  }
  std::vector<std::thread> pool;
  const size_t chunk = (n + t - 1) / t;
  for (size_t i = 0; i < t; ++i) {
    const size_t b = i * chunk, e = std::min(n, b + chunk);
    if (b < e) pool.emplace_back([&fn, b, e] { fn(b, e); });
  }
  for (std::thread& th : pool) th.join();
}

// Training data: descriptors as uint8 rows (lossless for SIFT, see the header).
struct Points {
  std::vector<uint8_t> data;  // rows x 128
  const uint8_t* row(size_t i) const { return data.data() + i * kVocabularyDims; }
};

// Checks one training or query matrix: N x 128, CV_32F or CV_8U.
void CheckDescriptors(const cv::Mat& m, const std::string& what) {
  if (m.empty()) return;
  if (m.cols != kVocabularyDims || (m.type() != CV_32F && m.type() != CV_8U)) {
    throw common::InputError(what, "descriptors", std::to_string(m.rows) + "x" + std::to_string(m.cols),
                             "expected N x 128 descriptors, CV_32F or CV_8U");
  }
}

// Row r of a CV_32F or CV_8U descriptor matrix as uint8 (rounded, saturated).
void RowToU8(const cv::Mat& m, int r, uint8_t* out) {
  if (m.type() == CV_8U) {
    std::copy_n(m.ptr<uint8_t>(r), kVocabularyDims, out);
    return;
  }
  const float* p = m.ptr<float>(r);
  for (int d = 0; d < kVocabularyDims; ++d) out[d] = cv::saturate_cast<uint8_t>(p[d]);
}

// One node's k-means (k-means++ seeding, Arthur & Vassilvitskii 2007; then Lloyd): the rounded
// centres of the non-empty clusters, and each point's cluster under those rounded centres.
struct Split {
  std::vector<Centre> centres;
  std::vector<uint32_t> members;  // per point: index into centres
};

// Index of the nearest of `centres` (float) to point p; ties to the lower index.
inline uint32_t Nearest(const uint8_t* p, const std::vector<float>& centres, size_t k) {
  uint32_t best = 0;
  float best_d = std::numeric_limits<float>::infinity();
  for (size_t c = 0; c < k; ++c) {
    const float d = Dist2(p, centres.data() + c * kVocabularyDims);
    if (d < best_d) best_d = d, best = static_cast<uint32_t>(c);
  }
  return best;
}

Split KMeans(const Points& pts, const std::vector<uint32_t>& idx, int k, int iterations, uint64_t seed, int threads) {
  const size_t n = idx.size();
  common::SplitMix64 rng(seed);
  std::vector<float> centres;  // k x 128
  auto add_centre = [&](uint32_t point) {
    const uint8_t* p = pts.row(point);
    centres.insert(centres.end(), p, p + kVocabularyDims);
  };

  // k-means++: the first centre uniform, each next one with probability ∝ D(x)^2.
  add_centre(idx[rng.Below(n)]);
  std::vector<float> d2(n);
  ParallelFor(n, threads, kVocabularyDims, [&](size_t b, size_t e) {
    for (size_t i = b; i < e; ++i) d2[i] = Dist2(pts.row(idx[i]), centres.data());
  });
  while (static_cast<int>(centres.size() / kVocabularyDims) < k) {
    double total = 0;
    for (float v : d2) total += v;
    if (total <= 0) break;  // every point sits on a centre: fewer clusters than k
    const double target = rng.Uniform() * total;
    double acc = 0;
    size_t pick = n;
    for (size_t i = 0; i < n; ++i) {
      acc += d2[i];
      if (d2[i] > 0 && acc > target) {
        pick = i;
        break;
      }
    }
    if (pick == n) {  // rounding at the very end of the sum: the last point off a centre
      for (size_t i = n; i-- > 0;) {
        if (d2[i] > 0) {
          pick = i;
          break;
        }
      }
    }
    add_centre(idx[pick]);
    const float* c = centres.data() + centres.size() - kVocabularyDims;
    ParallelFor(n, threads, kVocabularyDims, [&](size_t b, size_t e) {
      for (size_t i = b; i < e; ++i) d2[i] = std::min(d2[i], Dist2(pts.row(idx[i]), c));
    });
  }
  const size_t kk = centres.size() / kVocabularyDims;

  // Lloyd: assign (per point, in parallel), then the means (serially, in point order).
  std::vector<uint32_t> assign(n, std::numeric_limits<uint32_t>::max());
  std::vector<uint32_t> next(n);
  std::vector<double> sums(kk * kVocabularyDims);
  std::vector<size_t> counts(kk);
  for (int it = 0; it < iterations; ++it) {
    ParallelFor(n, threads, kk * kVocabularyDims, [&](size_t b, size_t e) {
      for (size_t i = b; i < e; ++i) next[i] = Nearest(pts.row(idx[i]), centres, kk);
    });
    if (next == assign) break;
    assign.swap(next);
    std::fill(sums.begin(), sums.end(), 0.0);
    std::fill(counts.begin(), counts.end(), 0);
    for (size_t i = 0; i < n; ++i) {
      const uint8_t* p = pts.row(idx[i]);
      double* s = sums.data() + assign[i] * kVocabularyDims;
      for (int d = 0; d < kVocabularyDims; ++d) s[d] += p[d];
      ++counts[assign[i]];
    }
    for (size_t c = 0; c < kk; ++c) {
      if (counts[c] == 0) continue;  // an empty cluster keeps its centre (dropped below if still empty)
      for (int d = 0; d < kVocabularyDims; ++d) {
        centres[c * kVocabularyDims + d] = static_cast<float>(sums[c * kVocabularyDims + d] / double(counts[c]));
      }
    }
  }

  // Round the centres, reassign with the rounded ones (as Transform will), drop empty clusters.
  std::vector<float> rounded(centres.size());
  for (size_t i = 0; i < centres.size(); ++i) rounded[i] = std::clamp(std::nearbyint(centres[i]), 0.f, 255.f);
  ParallelFor(n, threads, kk * kVocabularyDims, [&](size_t b, size_t e) {
    for (size_t i = b; i < e; ++i) next[i] = Nearest(pts.row(idx[i]), rounded, kk);
  });
  std::vector<size_t> used(kk, 0);
  for (uint32_t a : next) ++used[a];
  std::vector<uint32_t> renumber(kk, 0);
  Split s;
  for (size_t c = 0; c < kk; ++c) {
    if (!used[c]) continue;
    renumber[c] = static_cast<uint32_t>(s.centres.size());
    Centre centre;
    for (int d = 0; d < kVocabularyDims; ++d) centre[d] = static_cast<uint8_t>(rounded[c * kVocabularyDims + d]);
    s.centres.push_back(centre);
  }
  s.members.resize(n);
  for (size_t i = 0; i < n; ++i) s.members[i] = renumber[next[i]];
  return s;
}

// The distinct points among idx (as centres), in first-seen order.
std::vector<Centre> DistinctPoints(const Points& pts, const std::vector<uint32_t>& idx) {
  std::vector<Centre> out;
  for (uint32_t i : idx) {
    Centre c;
    std::copy_n(pts.row(i), kVocabularyDims, c.begin());
    if (std::find(out.begin(), out.end(), c) == out.end()) out.push_back(c);
  }
  return out;
}

[[noreturn]] void Bad(const std::string& source, const std::string& field, const std::string& value,
                      const std::string& problem) {
  throw common::InputError(source, field, value, problem);
}

}  // namespace

Vocabulary Vocabulary::Train(const std::vector<cv::Mat>& images, const VocabularyOptions& options,
                             const SiftOptions& sift, const Progress& progress) {
  common::ThrowIfInvalid(options.Validate(), "<training>", "vocabulary");
  const int threads =
      options.threads > 0 ? options.threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  auto say = [&](const std::string& line) {
    if (progress) progress(line);
  };

  // Every descriptor, and which images have any.
  int64_t total = 0, with_descriptors = 0;
  for (size_t i = 0; i < images.size(); ++i) {
    CheckDescriptors(images[i], "<training image " + std::to_string(i) + ">");
    total += images[i].rows;
    with_descriptors += images[i].rows > 0;
  }
  if (with_descriptors < 2) {
    Bad("<training>", "images", std::to_string(with_descriptors),
        "need at least two images with descriptors (with one, every idf = log(N/n_i) is 0)");
  }

  // The k-means sample: all descriptors, or a seeded uniform subset (partial Fisher-Yates) in
  // the original order.
  std::vector<uint64_t> chosen(static_cast<size_t>(total));
  std::iota(chosen.begin(), chosen.end(), uint64_t{0});
  if (options.max_descriptors > 0 && total > options.max_descriptors) {
    common::SplitMix64 rng(common::Mix(static_cast<uint64_t>(options.seed) ^ 0x73616D706C65ull));  // "sample"
    for (size_t i = 0; i < static_cast<size_t>(options.max_descriptors); ++i) {
      std::swap(chosen[i], chosen[i + rng.Below(chosen.size() - i)]);
    }
    chosen.resize(static_cast<size_t>(options.max_descriptors));
    std::sort(chosen.begin(), chosen.end());
  }
  Points pts;
  pts.data.resize(chosen.size() * kVocabularyDims);
  {
    size_t image = 0;
    int64_t image_start = 0;
    for (size_t j = 0; j < chosen.size(); ++j) {
      while (static_cast<int64_t>(chosen[j]) >= image_start + images[image].rows) image_start += images[image++].rows;
      RowToU8(images[image], static_cast<int>(chosen[j] - image_start), pts.data.data() + j * kVocabularyDims);
    }
  }
  say("descriptors: " + std::to_string(total) + " in " + std::to_string(images.size()) + " images, " +
      std::to_string(chosen.size()) + " for k-means");

  // The tree, breadth first: each node's children are appended together, so they are
  // contiguous and come after their parent; node numbers depend on nothing but the data.
  Vocabulary v;
  v.options_ = options;
  v.provenance_ = {sift, static_cast<int64_t>(images.size()), total, static_cast<int64_t>(chosen.size())};
  struct Pending {
    uint32_t node;
    int level;
    std::vector<uint32_t> points;
  };
  std::deque<Pending> queue;
  v.nodes_.push_back(Node{});
  {
    std::vector<uint32_t> all(chosen.size());
    std::iota(all.begin(), all.end(), 0u);
    queue.push_back({0, 0, std::move(all)});
  }
  int level_seen = -1;
  while (!queue.empty()) {
    Pending p = std::move(queue.front());
    queue.pop_front();
    if (p.level != level_seen) {
      level_seen = p.level;
      say("level " + std::to_string(p.level) + ": " + std::to_string(queue.size() + 1) + " nodes to split");
    }
    // A node with at most k points gets one child per distinct point (as DBoW2); otherwise k-means.
    Split s;
    if (p.points.size() <= static_cast<size_t>(options.branching)) {
      s.centres = DistinctPoints(pts, p.points);
      for (uint32_t i : p.points) {
        Centre c;
        std::copy_n(pts.row(i), kVocabularyDims, c.begin());
        s.members.push_back(
            static_cast<uint32_t>(std::find(s.centres.begin(), s.centres.end(), c) - s.centres.begin()));
      }
    } else {
      s = KMeans(pts, p.points, options.branching, options.kmeans_iterations,
                 common::Mix(common::Mix(static_cast<uint64_t>(options.seed)) ^ p.node), threads);
    }
    // One cluster only (all points equal): this node is a leaf.
    if (s.centres.size() <= 1) continue;
    const uint32_t first = static_cast<uint32_t>(v.nodes_.size());
    v.nodes_[p.node].first_child = first;
    v.nodes_[p.node].child_count = static_cast<uint32_t>(s.centres.size());
    std::vector<std::vector<uint32_t>> members(s.centres.size());
    for (size_t i = 0; i < p.points.size(); ++i) members[s.members[i]].push_back(p.points[i]);
    for (size_t c = 0; c < s.centres.size(); ++c) {
      Node child;
      child.centre = s.centres[c];
      v.nodes_.push_back(child);
      if (p.level + 1 < options.depth && members[c].size() > 1) {
        queue.push_back({first + static_cast<uint32_t>(c), p.level + 1, std::move(members[c])});
      }
    }
  }
  // Words: the leaves in node order.
  for (uint32_t i = 1; i < v.nodes_.size(); ++i) {
    if (v.nodes_[i].child_count == 0) {
      v.nodes_[i].word = static_cast<int32_t>(v.word_nodes_.size());
      v.word_nodes_.push_back(i);
    }
  }
  if (v.word_nodes_.empty()) Bad("<training>", "descriptors", "", "all training descriptors are identical: no words");

  // idf = log(N / n_i) over every descriptor of every image (DBoW2's TF_IDF; a word no
  // training image has gets 0, as in DBoW2).
  std::vector<std::vector<int>> words(images.size());
  ParallelFor(images.size(), threads, 1 << 16, [&](size_t b, size_t e) {
    for (size_t i = b; i < e; ++i) words[i] = v.Transform(images[i]);
  });
  std::vector<int64_t> df(v.word_nodes_.size(), 0);
  for (std::vector<int>& w : words) {
    std::sort(w.begin(), w.end());
    w.erase(std::unique(w.begin(), w.end()), w.end());
    for (int id : w) ++df[id];
  }
  v.idf_.resize(df.size());
  for (size_t i = 0; i < df.size(); ++i) {
    v.idf_[i] = df[i] > 0 ? static_cast<float>(std::log(double(images.size()) / double(df[i]))) : 0.f;
  }
  say("words: " + std::to_string(v.word_nodes_.size()) + " (" + std::to_string(v.nodes_.size()) + " nodes)");
  v.Finish();
  return v;
}

int Vocabulary::Word(const float* q) const {
  uint32_t n = 0;
  while (nodes_[n].child_count > 0) {
    const Node& parent = nodes_[n];
    uint32_t best = parent.first_child;
    float best_d = std::numeric_limits<float>::infinity();
    for (uint32_t c = parent.first_child; c < parent.first_child + parent.child_count; ++c) {
      const float d = Dist2(q, nodes_[c].centre.data());
      if (d < best_d) best_d = d, best = c;
    }
    n = best;
  }
  return nodes_[n].word;
}

std::vector<int> Vocabulary::Transform(const cv::Mat& descriptors) const {
  CheckDescriptors(descriptors, "<descriptors>");
  std::vector<int> out(static_cast<size_t>(descriptors.rows));
  if (nodes_.empty()) return std::vector<int>(out.size(), -1);  // an untrained vocabulary has no words
  std::array<float, kVocabularyDims> row;
  for (int r = 0; r < descriptors.rows; ++r) {
    if (descriptors.type() == CV_32F) {
      out[r] = Word(descriptors.ptr<float>(r));
    } else {
      const uint8_t* p = descriptors.ptr<uint8_t>(r);
      for (int d = 0; d < kVocabularyDims; ++d) row[d] = p[d];
      out[r] = Word(row.data());
    }
  }
  return out;
}

std::string Vocabulary::Encode() const {
  ByteWriter p;
  p.U32(static_cast<uint32_t>(options_.branching));
  p.U32(static_cast<uint32_t>(options_.depth));
  p.U32(static_cast<uint32_t>(options_.kmeans_iterations));
  p.U32(static_cast<uint32_t>(options_.seed));
  p.U32(static_cast<uint32_t>(options_.max_descriptors));
  p.I32(provenance_.sift.max_features);
  p.I32(provenance_.sift.octave_layers);
  p.F64(provenance_.sift.contrast_threshold);
  p.F64(provenance_.sift.edge_threshold);
  p.F64(provenance_.sift.sigma);
  p.U64(static_cast<uint64_t>(provenance_.training_images));
  p.U64(static_cast<uint64_t>(provenance_.training_descriptors));
  p.U64(static_cast<uint64_t>(provenance_.sampled_descriptors));
  p.U32(static_cast<uint32_t>(nodes_.size()));
  for (const Node& n : nodes_) {
    p.U32(n.first_child);
    p.U32(n.child_count);
    p.I32(n.word);
    p.Raw(std::string_view(reinterpret_cast<const char*>(n.centre.data()), n.centre.size()));
  }
  p.U32(static_cast<uint32_t>(word_nodes_.size()));
  for (size_t w = 0; w < word_nodes_.size(); ++w) {
    p.U32(word_nodes_[w]);
    p.F32(idf_[w]);
  }
  ByteWriter out;
  out.Raw(std::string_view(kMagic, kMagicSize));
  out.U32(kVocabularyVersion);
  out.U64(p.bytes().size());
  out.Raw(p.bytes());
  const uint32_t crc = Crc32(out.bytes());
  out.U32(crc);
  return out.bytes();
}

Vocabulary Vocabulary::Decode(const std::string& bytes, const std::string& source) {
  // Header, version, length and checksum first, so corruption never reaches the parser.
  if (bytes.size() < kMagicSize || bytes.compare(0, kMagicSize, kMagic, kMagicSize) != 0) {
    Bad(source, "", "", "not a SPLINTR vocabulary (bad magic)");
  }
  if (bytes.size() < kHeaderSize + 4) {
    Bad(source, "", std::to_string(bytes.size()) + " bytes", "truncated vocabulary (shorter than its header)");
  }
  ByteReader header(std::string_view(bytes).substr(kMagicSize, kHeaderSize - kMagicSize));
  const uint32_t version = header.U32();
  if (version == 0 || version > kVocabularyVersion) {
    Bad(source, "version", std::to_string(version),
        "unsupported vocabulary version (this build reads 1.." + std::to_string(kVocabularyVersion) + ")");
  }
  const uint64_t payload = header.U64();
  const uint64_t have = bytes.size();
  if (payload > have || have < kHeaderSize + payload + 4) {
    Bad(source, "", std::to_string(have) + " bytes",
        payload > have
            ? "truncated vocabulary (the header promises a payload of " + std::to_string(payload) + " bytes)"
            : "truncated vocabulary (the header promises " + std::to_string(kHeaderSize + payload + 4) + " bytes)");
  }
  if (have > kHeaderSize + payload + 4) {
    Bad(source, "", std::to_string(have) + " bytes",
        "trailing bytes after the vocabulary (expected " + std::to_string(kHeaderSize + payload + 4) + ")");
  }
  const std::string_view body(bytes.data(), bytes.size() - 4);
  ByteReader tail(std::string_view(bytes).substr(bytes.size() - 4));
  if (Crc32(body) != tail.U32()) Bad(source, "", "", "corrupt vocabulary (checksum mismatch)");

  // The payload: options, provenance, nodes, words; every field checked.
  Vocabulary v;
  ByteReader r(body.substr(kHeaderSize));
  try {
    VocabularyOptions& o = v.options_;
    o.branching = static_cast<int>(std::min<uint32_t>(r.U32(), 1u << 30));
    o.depth = static_cast<int>(std::min<uint32_t>(r.U32(), 1u << 30));
    o.kmeans_iterations = static_cast<int>(std::min<uint32_t>(r.U32(), 1u << 30));
    o.seed = static_cast<int>(std::min<uint32_t>(r.U32(), 0x7FFFFFFFu));
    o.max_descriptors = static_cast<int>(std::min<uint32_t>(r.U32(), 1u << 30));
    const std::string invalid = o.Validate();
    if (!invalid.empty()) Bad(source, "options", "", "invalid options: " + invalid);
    SiftOptions& s = v.provenance_.sift;
    s.max_features = r.I32();
    s.octave_layers = r.I32();
    s.contrast_threshold = r.F64();
    s.edge_threshold = r.F64();
    s.sigma = r.F64();
    const std::string sift_invalid = s.Validate();
    if (!sift_invalid.empty()) Bad(source, "provenance", "", "invalid SIFT settings: " + sift_invalid);
    v.provenance_.training_images = static_cast<int64_t>(r.U64());
    v.provenance_.training_descriptors = static_cast<int64_t>(r.U64());
    v.provenance_.sampled_descriptors = static_cast<int64_t>(r.U64());

    // Nodes: a tree rooted at 0 whose children are contiguous, after their parent, each with
    // one parent, no deeper than `depth`, no wider than `branching`; leaves are the words.
    const uint32_t node_count = r.U32();
    if (node_count == 0 || node_count > kMaxNodes || node_count > r.remaining() / (12 + kVocabularyDims)) {
      Bad(source, "nodes", std::to_string(node_count), "node count out of range or beyond the file");
    }
    v.nodes_.resize(node_count);
    for (Node& n : v.nodes_) {
      n.first_child = r.U32();
      n.child_count = r.U32();
      n.word = r.I32();
      const std::string_view c = r.Raw(kVocabularyDims);
      std::copy(c.begin(), c.end(), n.centre.begin());
    }
    std::vector<int> level(node_count, -1);
    level[0] = 0;
    uint32_t expected_next = 1;  // breadth-first: the next child block starts here
    for (uint32_t i = 0; i < node_count; ++i) {
      const Node& n = v.nodes_[i];
      const std::string where = "node " + std::to_string(i);
      if (level[i] < 0) Bad(source, where, "", "node has no parent");
      if (n.child_count == 0) {
        if (n.first_child != 0) Bad(source, where, std::to_string(n.first_child), "a leaf with a first child");
        continue;
      }
      if (n.word != -1) Bad(source, where, std::to_string(n.word), "an inner node with a word");
      if (n.child_count < 2 || n.child_count > static_cast<uint32_t>(o.branching)) {
        Bad(source, where, std::to_string(n.child_count), "child count outside [2, branching]");
      }
      if (level[i] + 1 > o.depth) Bad(source, where, "", "deeper than the vocabulary's depth");
      if (n.first_child != expected_next || uint64_t{n.first_child} + n.child_count > node_count) {
        Bad(source, where, std::to_string(n.first_child), "children out of order or beyond the node table");
      }
      for (uint32_t c = n.first_child; c < n.first_child + n.child_count; ++c) level[c] = level[i] + 1;
      expected_next += n.child_count;
    }
    if (expected_next != node_count) Bad(source, "nodes", std::to_string(node_count), "nodes outside the tree");

    // Words: dense ids, each naming its own leaf, with a finite idf >= 0.
    const uint32_t word_count = r.U32();
    if (word_count == 0 || word_count > node_count || word_count > r.remaining() / 8) {
      Bad(source, "words", std::to_string(word_count), "word count out of range or beyond the file");
    }
    v.word_nodes_.resize(word_count);
    v.idf_.resize(word_count);
    for (uint32_t w = 0; w < word_count; ++w) {
      v.word_nodes_[w] = r.U32();
      v.idf_[w] = r.FiniteF32();
      const std::string where = "word " + std::to_string(w);
      if (v.word_nodes_[w] >= node_count || v.nodes_[v.word_nodes_[w]].word != static_cast<int32_t>(w) ||
          v.nodes_[v.word_nodes_[w]].child_count != 0) {
        Bad(source, where, std::to_string(v.word_nodes_[w]), "word does not name its leaf");
      }
      if (v.idf_[w] < 0) Bad(source, where, std::to_string(v.idf_[w]), "negative idf");
    }
    uint32_t leaves = 0;
    for (uint32_t i = 1; i < node_count; ++i) leaves += v.nodes_[i].child_count == 0;
    if (leaves != word_count || v.nodes_[0].child_count == 0) {
      Bad(source, "words", std::to_string(word_count), "leaves without a word (" + std::to_string(leaves) + " leaves)");
    }
    if (!r.done()) Bad(source, "", "", "bytes left over after the word table");
  } catch (const FormatError& e) {
    Bad(source, "", "", std::string("malformed vocabulary: ") + e.what());
  }
  v.id_ = Crc32(body);  // the file's own checksum
  return v;
}

void Vocabulary::Finish() {
  // The checksum of everything before the file's CRC (not of the whole file: a message followed
  // by its own CRC-32 always checks to the same constant).
  const std::string bytes = Encode();
  id_ = Crc32(std::string_view(bytes).substr(0, bytes.size() - 4));
}

void Vocabulary::Save(const std::string& path) const { common::WriteFileAtomic(path, Encode()); }

Vocabulary Vocabulary::Load(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) Bad(path, "", "", "no such vocabulary file");
  return Decode(common::ReadFile(path), path);
}

}  // namespace splintr::slam
