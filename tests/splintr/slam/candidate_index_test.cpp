// The candidate index (issue 15): the fusion rule, each source's ranking, the rebuild from
// stored BoW vectors, and index mode in the SLAM engine and the map store. Fingerprints are
// built from ridge data directly (no extraction): keypoint descriptors drawn from Gaussian
// blobs (distinct places = distinct blobs), words read, objects and colour histograms.
#include "splintr/slam/candidate_index.h"

#include <cmath>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <yaml-cpp/yaml.h>

#include "../../support/temp_dir.h"
#include "common/errors.h"
#include "common/rng.h"
#include "scripted.h"
#include "splintr/color_ridge.h"
#include "splintr/keypoint_ridge.h"
#include "splintr/object_ridge.h"
#include "splintr/slam/bow_similarity.h"
#include "splintr/slam/engine.h"
#include "splintr/slam/slam_config.h"
#include "splintr/slam/store.h"
#include "splintr/text_ridge.h"

namespace splintr::slam {
namespace {

constexpr int kBlobs = 16;
constexpr int kPerBlob = 12;  // descriptors a place draws from each of its blobs

// Blob centres in [20, 235]^128 (neighbours ~1000 apart in L2; members ~45 from their centre).
std::vector<std::array<float, 128>> Centres() {
  common::SplitMix64 rng(42);
  std::vector<std::array<float, 128>> c(kBlobs);
  for (auto& centre : c) {
    for (float& x : centre) x = static_cast<float>(rng.Uniform(20, 235));
  }
  return c;
}

cv::Mat Descriptors(const std::vector<int>& blobs, uint64_t seed) {
  static const auto centres = Centres();
  common::SplitMix64 rng(seed);
  cv::Mat m(static_cast<int>(blobs.size()) * kPerBlob, 128, CV_32F);
  int r = 0;
  for (int b : blobs) {
    for (int k = 0; k < kPerBlob; ++k, ++r) {
      for (int d = 0; d < 128; ++d) {
        const double u1 = 1.0 - rng.Uniform(), u2 = rng.Uniform();
        const double n = std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
        m.at<float>(r, d) = static_cast<float>(std::clamp(std::round(centres[b][d] + 4.0 * n), 0.0, 255.0));
      }
    }
  }
  return m;
}

// A vocabulary of the blobs: 16 words at most (branching 4, depth 2), trained on every blob.
std::shared_ptr<const Vocabulary> BlobVocabulary() {
  std::vector<cv::Mat> images;
  for (int i = 0; i < kBlobs; ++i) images.push_back(Descriptors({i, (i + 1) % kBlobs}, 1000 + i));
  return std::make_shared<const Vocabulary>(
      Vocabulary::Train(images, VocabularyOptions{.branching = 4, .depth = 2, .kmeans_iterations = 20, .seed = 3}));
}

// A place: its blobs, the words read there, its objects, and a colour histogram peaked at `hue`.
Fingerprint Place(const std::vector<int>& blobs, const std::vector<std::string>& sentences,
                  const std::vector<std::string>& objects, int hue, uint64_t seed) {
  Fingerprint fp;
  const cv::Mat d = Descriptors(blobs, seed);
  std::vector<cv::KeyPoint> kps(static_cast<size_t>(d.rows), cv::KeyPoint(10, 10, 3));
  fp.ridges.emplace_back("keypoint", std::make_shared<KeypointRidgeData>(kps, d, KdTreeOptions{}));
  fp.ridges.emplace_back("text", std::make_shared<TextRidgeData>(sentences));
  std::vector<ObjectDetection> found;
  for (const std::string& o : objects) found.push_back({o, cv::Rect2f(0, 0, 10, 10), true, 0});
  fp.ridges.emplace_back("object", std::make_shared<ObjectRidgeData>(found));
  cv::Mat h(30, 32, CV_32F, cv::Scalar(0.0f));
  h.at<float>(hue % 30, 5) = 0.6f;
  h.at<float>((hue + 1) % 30, 6) = 0.4f;
  fp.ridges.emplace_back("color", std::make_shared<ColorRidgeData>(h, 1000));
  return fp;
}

// Eight distinct places: place i has blobs 2i and 2i+1, a room number, objects and a hue.
std::vector<Fingerprint> Places() {
  std::vector<Fingerprint> out;
  for (int i = 0; i < 8; ++i) {
    out.push_back(Place({2 * i, 2 * i + 1}, {"ROOM " + std::to_string(1100 + i)}, {i % 2 ? "exit_sign" : "iai_logo"},
                        3 * i, 50 + i));
  }
  return out;
}

CandidateIndexOptions Options(int top_k) {
  CandidateIndexOptions o;
  o.top_k = top_k;
  o.loaded = BlobVocabulary();
  return o;
}

TEST_CASE("candidate fusion: reciprocal-rank fusion, ties by node id, top K") {
  // A ranks 1, 2, 3; B ranks 3, 4. With k = 60: 3 has 1/63 + 1/61, 1 has 1/61, 2 and 4 1/62.
  const std::vector<RankedSource> sources = {{"a", {1, 2, 3}}, {"b", {3, 4}}};
  CHECK(FuseRanks(sources, 10, 60) == std::vector<int>{3, 1, 2, 4});
  CHECK(FuseRanks(sources, 2, 60) == std::vector<int>{3, 1});
  // A node both sources rank second beats one a single source ranks first.
  CHECK(FuseRanks({{"a", {7, 5}}, {"b", {8, 5}}}, 1, 60) == std::vector<int>{5});
  // Ties (same ranks in different sources) go to the lower node id.
  CHECK(FuseRanks({{"a", {9}}, {"b", {4}}}, 2, 60) == std::vector<int>{4, 9});
  CHECK(FuseRanks({}, 5, 60).empty());
  CHECK(FuseRanks({{"a", {}}}, 5, 60).empty());
}

TEST_CASE("candidate index: every source ranks the place it shares keys with first") {
  CandidateIndex index(Options(3));
  const std::vector<Fingerprint> places = Places();
  for (int i = 0; i < 8; ++i) index.Add(i, index.KeysOf(places[i]));
  REQUIRE(index.size() == 8);
  // A new view of place 5: the same blobs (other draws), sentence, objects and hue.
  const Fingerprint again = Place({10, 11}, {"ROOM 1105"}, {"exit_sign"}, 15, 999);
  const std::vector<RankedSource> ranks = index.Rank(index.KeysOf(again));
  std::map<std::string, std::vector<int>> by_name;
  for (const RankedSource& r : ranks) by_name[r.name] = r.nodes;
  REQUIRE(by_name.count("bow"));
  REQUIRE(by_name.count("terms:text"));
  REQUIRE(by_name.count("terms:object"));
  REQUIRE(by_name.count("histogram:color"));
  CHECK(by_name["bow"].front() == 5);
  CHECK(by_name["terms:text"].front() == 5);  // ROOM is everywhere, 1105 only there
  CHECK(by_name["histogram:color"].front() == 5);
  // The objects alone cannot tell the odd places apart: all four rank, by id.
  CHECK(by_name["terms:object"] == std::vector<int>{1, 3, 5, 7});
  const std::vector<int> c = index.Candidates(index.KeysOf(again));
  REQUIRE(c.size() == 3);
  CHECK(c.front() == 5);
}

TEST_CASE("candidate index rebuilt from stored BoW vectors equals the incrementally built one") {
  const CandidateIndexOptions o = Options(4);
  CandidateIndex incremental(o);
  const std::vector<Fingerprint> places = Places();
  std::map<int, std::string> records;
  for (int i = 0; i < 8; ++i) {
    incremental.Add(i, incremental.KeysOf(places[i]));
    records[i] = incremental.BowRecord(i);
  }
  std::vector<const Fingerprint*> creating;
  for (const Fingerprint& fp : places) creating.push_back(&fp);
  CandidateIndex from_records(o), recomputed(o);
  from_records.Rebuild(creating, records, "<test>");
  recomputed.Rebuild(creating, {}, "<test>");
  const Fingerprint query = Place({6, 7}, {"ROOM 1103"}, {"exit_sign"}, 9, 77);
  for (const CandidateIndex* rebuilt : {&from_records, &recomputed}) {
    REQUIRE(rebuilt->size() == 8);
    for (int i = 0; i < 8; ++i) CHECK(rebuilt->keys(i) == incremental.keys(i));
    CHECK(rebuilt->Candidates(rebuilt->KeysOf(query)) == incremental.Candidates(incremental.KeysOf(query)));
  }
  CHECK(incremental.keys(3).bow.entries.size() > 0);
  // A record of another vocabulary is recomputed, not used.
  CandidateIndexOptions other = o;
  other.loaded = std::make_shared<const Vocabulary>(Vocabulary::Train(
      {Descriptors({0, 1}, 1), Descriptors({2, 3}, 2)}, VocabularyOptions{.branching = 2, .depth = 1, .seed = 1}));
  CandidateIndex foreign(other);
  foreign.Rebuild(creating, records, "<test>");
  const NodeKeys kept = foreign.keys(0), fresh = foreign.KeysOf(places[0]);
  CHECK(kept.bow == fresh.bow);
  CHECK(kept.terms == fresh.terms);
  REQUIRE(kept.histograms.size() == 1);
  REQUIRE(kept.histograms.at("color").size() == fresh.histograms.at("color").size());
}

// The largest |x_i| of a histogram: its one-byte key's step is this / 127.
float MaxAbs(const std::vector<float>& x) {
  float m = 0;
  for (float v : x) m = std::max(m, std::fabs(v));
  return m;
}

// A histogram of `bins` random non-negative bins with a few peaks (like a colour histogram).
std::vector<float> RandomHistogram(size_t bins, common::SplitMix64* rng) {
  std::vector<float> h(bins);
  for (float& x : h) x = rng->Uniform() < 0.8 ? 0.0f : static_cast<float>(rng->Uniform());
  for (int k = 0; k < 3; ++k) h[rng->Below(bins)] += static_cast<float>(5 * rng->Uniform());
  return h;
}

Fingerprint HistogramOnly(const std::vector<float>& h) {
  Fingerprint fp;
  fp.ridges.emplace_back(
      "color", std::make_shared<ColorRidgeData>(
                   cv::Mat(1, static_cast<int>(h.size()), CV_32F, const_cast<float*>(h.data())).clone(), 1000));
  return fp;
}

TEST_CASE("candidate index: the one-byte keys' dot product is exact, SIMD or not, at any length and offset") {
  common::SplitMix64 rng(5);
  std::vector<int8_t> a(140), b(140);
  for (size_t i = 0; i < a.size(); ++i) {
    a[i] = static_cast<int8_t>(static_cast<int>(rng.Below(255)) - 127);
    b[i] = static_cast<int8_t>(static_cast<int>(rng.Below(255)) - 127);
  }
  for (size_t offset : {size_t{0}, size_t{1}, size_t{3}}) {
    for (size_t n = 0; n + offset <= 131; ++n) {
      int64_t ref = 0;
      for (size_t i = 0; i < n; ++i) ref += int64_t{a[offset + i]} * int64_t{b[offset + i]};
      CHECK(internal::KeyDot(a.data() + offset, b.data() + offset, n) == ref);
      CHECK(internal::KeyDotScalar(a.data() + offset, b.data() + offset, n) == ref);
    }
  }
  // The extremes: every product 127^2 or -127^2.
  const std::vector<int8_t> hi(960, 127), lo(960, -127);
  CHECK(internal::KeyDot(hi.data(), hi.data(), 960) == 960 * 127 * 127);
  CHECK(internal::KeyDot(hi.data(), lo.data(), 960) == -960 * 127 * 127);
  // Keys: non-finite bins count as 0; a zero histogram gives the zero key.
  std::vector<int8_t> q(4, 9);
  CHECK(internal::QuantiseKey({0.5f, -1.0f, std::nanf(""), INFINITY}, q.data()) == Approx(1.0f / 127));
  CHECK(q == std::vector<int8_t>{64, -127, 0, 0});
  CHECK(internal::QuantiseKey({0.0f, 0.0f, 0.0f, 0.0f}, q.data()) == 0.0f);
  CHECK(q == std::vector<int8_t>{0, 0, 0, 0});
}

TEST_CASE("candidate index: histograms kept as one-byte keys, within half a step of the standardised bins") {
  common::SplitMix64 rng(7);
  // 960 bins (the colour ridge's default), 33 bins (not a multiple of the SIMD width).
  for (size_t bins : {size_t{960}, size_t{33}}) {
    CandidateIndex one(Options(5));
    const Fingerprint fp = HistogramOnly(RandomHistogram(bins, &rng));
    const NodeKeys fresh = one.KeysOf(fp);
    one.Add(0, fresh);
    const std::vector<float>& x = fresh.histograms.at("color");
    const std::vector<float> kept = one.keys(0).histograms.at("color");
    REQUIRE(kept.size() == bins);
    const float step = MaxAbs(x) / 127.0f;
    REQUIRE(step > 0);
    float worst = 0;
    for (size_t i = 0; i < bins; ++i) worst = std::max(worst, std::fabs(kept[i] - x[i]));
    CHECK(worst <= step / 2 * 1.0001f);
    CHECK(worst > 0);  // it is quantised, not the floats
  }
  // An all-equal histogram standardises to zeros: its key is zero and it ranks nowhere.
  CandidateIndex flat(Options(5));
  flat.Add(0, flat.KeysOf(HistogramOnly(std::vector<float>(960, 2.0f))));
  const std::vector<float> zeros = flat.keys(0).histograms.at("color");
  CHECK(zeros == std::vector<float>(960, 0.0f));
  bool ranked = false;
  for (const RankedSource& r : flat.Rank(flat.KeysOf(HistogramOnly(RandomHistogram(960, &rng))))) {
    if (r.name != "histogram:color") continue;
    ranked = true;
    CHECK(r.nodes.empty());
  }
  CHECK(ranked);
  // 33 bins (not a multiple of the SIMD width): a copy of a node's histogram ranks it first,
  // in the float correlation's order wherever those scores are 0.05 apart.
  CandidateIndex small(Options(5));
  std::vector<std::vector<float>> standardised;
  for (int i = 0; i < 40; ++i) {
    NodeKeys k = small.KeysOf(HistogramOnly(RandomHistogram(33, &rng)));
    standardised.push_back(k.histograms.at("color"));
    small.Add(i, std::move(k));
  }
  for (int target : {0, 17, 39}) {
    const NodeKeys q = small.KeysOf(HistogramOnly(standardised[target]));
    std::vector<std::pair<double, int>> ref;
    for (int i = 0; i < 40; ++i) {
      double dot = 0;
      for (size_t b = 0; b < 33; ++b) dot += double{q.histograms.at("color")[b]} * standardised[i][b];
      if (dot > 0) ref.emplace_back(-dot, i);
    }
    std::sort(ref.begin(), ref.end());
    std::vector<int> got;
    for (const RankedSource& r : small.Rank(q)) {
      if (r.name == "histogram:color") got = r.nodes;
    }
    REQUIRE(!got.empty());
    CHECK(got.front() == target);
    for (size_t r = 0; r + 1 < ref.size() && r + 1 < got.size(); ++r) {
      if (-ref[r].first - -ref[r + 1].first > 0.05) {
        // Everything the reference puts before this gap, the index puts before it too.
        std::vector<int> ref_head, got_head(got.begin(), got.begin() + static_cast<long>(r + 1));
        for (size_t k = 0; k <= r; ++k) ref_head.push_back(ref[k].second);
        std::sort(ref_head.begin(), ref_head.end());
        std::sort(got_head.begin(), got_head.end());
        CHECK(got_head == ref_head);
      }
    }
  }
}

TEST_CASE("candidate index: the histogram ranking by one-byte keys agrees with the float correlation") {
  // 2,500 random histograms (three blocks of rows, the last partly filled); each query is a
  // noisy copy of one of them. The reference ranks by the float dot product of the standardised
  // histograms; the index must put the same node first, and its top 10 must be the reference's
  // wherever the reference's scores are further apart than the keys' error.
  constexpr int kNodes = 2500;
  common::SplitMix64 rng(11);
  CandidateIndexOptions o = Options(5);
  o.source_depth = 10;
  CandidateIndex index(o);
  std::vector<std::vector<float>> standardised;
  for (int i = 0; i < kNodes; ++i) {
    NodeKeys k = index.KeysOf(HistogramOnly(RandomHistogram(960, &rng)));
    standardised.push_back(k.histograms.at("color"));
    index.Add(i, std::move(k));
  }
  REQUIRE(index.size() == kNodes);
  int same_first = 0, queries = 0;
  for (int target : {0, 1023, 1024, 2047, 2048, 2499, 77, 1500}) {
    std::vector<float> noisy = index.keys(target).histograms.at("color");
    for (float& v : noisy) v += static_cast<float>(0.01 * (rng.Uniform() - 0.5));
    const NodeKeys q = index.KeysOf(HistogramOnly(noisy));
    const std::vector<float>& qx = q.histograms.at("color");
    std::vector<std::pair<double, int>> ref;
    for (int i = 0; i < kNodes; ++i) {
      double dot = 0;
      for (size_t b = 0; b < qx.size(); ++b) dot += double{qx[b]} * standardised[i][b];
      ref.emplace_back(-dot, i);
    }
    std::sort(ref.begin(), ref.end());
    std::vector<int> got;
    for (const RankedSource& r : index.Rank(q)) {
      if (r.name == "histogram:color") got = r.nodes;
    }
    REQUIRE(got.size() == 10);
    ++queries;
    same_first += got.front() == ref.front().second;
    CHECK(got.front() == target);
    // Each of the reference's first 10 whose score beats the 11th's by more than 0.05 is in.
    for (int r = 0; r < 10; ++r) {
      if (-ref[r].first - -ref[10].first > 0.05) CHECK(std::count(got.begin(), got.end(), ref[r].second) == 1);
    }
  }
  CHECK(same_first == queries);
}

TEST_CASE("candidate index: forgetting stored BoW vectors keeps every record and answer, in less memory") {
  CandidateIndex index(Options(4));
  std::vector<Fingerprint> places = Places();
  // A ninth node without descriptors: an empty BoW vector, recorded as such.
  std::vector<float> h(30 * 32);
  for (size_t i = 0; i < h.size(); ++i) h[i] = static_cast<float>(i % 7);
  places.push_back(HistogramOnly(h));
  std::vector<std::string> records;
  for (int i = 0; i < 9; ++i) {
    index.Add(i, index.KeysOf(places[i]));
    records.push_back(index.BowRecord(i));
    CHECK(index.DecodeBowRecord(records.back(), "<test>").entries.empty() == (i == 8));
  }
  const Fingerprint query = Place({6, 7}, {"ROOM 1103"}, {"exit_sign"}, 9, 77);
  const std::vector<RankedSource> before = index.Rank(index.KeysOf(query));
  const size_t bytes_before = index.MemoryBytes();
  CHECK(index.UnsavedBelow(9) == std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8});
  index.ForgetVectorsBelow(5);
  CHECK(index.UnsavedBelow(9) == std::vector<int>{5, 6, 7, 8});
  CHECK(index.MemoryBytes() < bytes_before);
  for (int i = 0; i < 9; ++i) CHECK(index.BowRecord(i) == records[i]);  // 0-4 read back from the postings
  const std::vector<RankedSource> after = index.Rank(index.KeysOf(query));
  REQUIRE(after.size() == before.size());
  for (size_t s = 0; s < after.size(); ++s) CHECK(after[s].nodes == before[s].nodes);
  index.ForgetVectorsBelow(9);
  CHECK(index.UnsavedBelow(9).empty());
  for (int i = 0; i < 9; ++i) CHECK(index.BowRecord(i) == records[i]);
  CHECK_THROWS_AS(index.BowRecord(9), std::out_of_range);
}

// Scores a node's match by its place (node id % 8 == the step's place), so exhaustive and
// index modes see the same similarities.
class ByPlace : public NodeSimilarity {
 public:
  explicit ByPlace(std::vector<int> place_of_step) : place_(std::move(place_of_step)) {}
  std::vector<NodeScore> Score(const SlamMap& map, const std::vector<int>& nodes, const Fingerprint&, int step,
                               const CompareContext&) const override {
    std::vector<NodeScore> out;
    for (int n : nodes) {
      const bool same = place_[map.node(n).created_step] == place_[step];
      out.push_back({n, same ? 0.9 : 0.2, same, {}, {}});
    }
    return out;
  }

 private:
  std::vector<int> place_;
};

TEST_CASE("index mode: with K covering the true place the map equals exhaustive mode's; recall measured") {
  // A tour of places 0..7, then 2, 3, 4 again (a loop closure at 2, path following on).
  const std::vector<int> tour = {0, 1, 2, 3, 4, 5, 6, 7, 2, 3, 4};
  const std::vector<Fingerprint> places = Places();
  const ByPlace similarity(tour);
  SlamOptions exhaustive;
  SlamOptions indexed;
  indexed.candidates = Candidates::kIndex;
  indexed.index = Options(2);
  indexed.index.measure_recall = true;
  SlamState a, b;
  CandidateIndex index(indexed.index);
  std::vector<Event> ea, eb;
  for (size_t k = 0; k < tour.size(); ++k) {
    // Each visit a new view of its place (other descriptor draws).
    const Fingerprint fp = Place({2 * tour[k], 2 * tour[k] + 1}, {"ROOM " + std::to_string(1100 + tour[k])},
                                 {tour[k] % 2 ? "exit_sign" : "iai_logo"}, 3 * tour[k], 500 + k);
    ea.push_back(Step(exhaustive, similarity, &a, fp));
    eb.push_back(Step(indexed, similarity, &b, fp, "", &index));
  }
  CHECK(a == b);
  REQUIRE(index.size() == b.map.size());
  for (size_t k = 0; k < tour.size(); ++k) {
    CHECK(ea[k].decision == eb[k].decision);
    CHECK(ea[k].node == eb[k].node);
  }
  // Step 8 (place 2 again) searched the whole map: with K = 2 plus the look-ahead set it
  // compared fewer nodes than the exhaustive search, and missed none of its matches.
  REQUIRE(eb[8].index_searches.size() == 1);
  const IndexSearch& s = eb[8].index_searches.front();
  CHECK(s.measured);
  CHECK(s.exhaustive == std::vector<int>{2});
  CHECK(s.missed.empty());
  CHECK(eb[8].compared < ea[8].compared);
  CHECK(ea[8].index_searches.empty());
  CHECK(eb[8].decision == Decision::kLoopClosed);
}

TEST_CASE("index mode: a match outside the candidates is listed as missed") {
  // The place 0 again, but its keys look like place 6's: the index proposes 6 (and the
  // look-ahead set of the current node); the exhaustive search matches node 0.
  const std::vector<int> tour = {0, 1, 2, 3, 4, 5, 6, 7, 0};
  const ByPlace similarity(tour);
  SlamOptions o;
  o.candidates = Candidates::kIndex;
  o.index = Options(1);
  o.index.measure_recall = true;
  CandidateIndex index(o.index);
  SlamState st;
  const std::vector<Fingerprint> places = Places();
  Event last;
  for (size_t k = 0; k < tour.size(); ++k) {
    const int looks_like = k == 8 ? 6 : tour[k];
    const Fingerprint fp = Place({2 * looks_like, 2 * looks_like + 1}, {}, {}, 3 * looks_like, 700 + k);
    last = Step(o, similarity, &st, fp, "", &index);
  }
  REQUIRE(last.index_searches.size() == 1);
  CHECK(last.index_searches[0].exhaustive == std::vector<int>{0});
  CHECK(last.index_searches[0].missed == std::vector<int>{0});
  CHECK(last.decision == Decision::kNewNode);  // what the index mode decided from its candidates
  nlohmann::json j;
  last.ToJson(&j);
  CHECK(j.at("index_searches").at(0).at("missed") == nlohmann::json::array({0}));
}

TEST_CASE("bow similarity: the L1 score of the keypoint words alone, a match above its threshold") {
  const std::shared_ptr<const Vocabulary> vocabulary = BlobVocabulary();
  const BowSimilarity bow(vocabulary, 0.5);
  SlamMap map;
  map.AddNode(Place({0, 1}, {"ROOM 1100"}, {}, 0, 1), 0);  // blobs 0, 1
  map.AddNode(Place({2, 3}, {"ROOM 1100"}, {}, 0, 2), 1);  // other blobs, the same words and hue
  const Fingerprint again = Place({0, 1}, {}, {}, 20, 3);  // blobs 0, 1 drawn again, other hue
  const std::vector<NodeScore> s = bow.Score(map, {0, 1}, again, 2, CompareContext{});
  REQUIRE(s.size() == 2);
  CHECK(s[0].node == 0);
  CHECK(s[0].total > 0.5);
  CHECK(s[0].match);
  CHECK(s[1].total < 0.1);  // the text and the colour do not count
  CHECK_FALSE(s[1].match);
  REQUIRE(s[0].ridges.size() == 1);
  CHECK(s[0].ridges[0].first == "bow");
  CHECK(bow.Between(again, map.node(0).fingerprints[0]) == Approx(s[0].total));
  CHECK(bow.Between(again, again) == Approx(1.0));
}

TEST_CASE("index mode without an index is refused; exhaustive mode's events have no index key") {
  SlamOptions o;
  o.candidates = Candidates::kIndex;
  testing::Scripted s;
  SlamState st;
  CHECK_THROWS_AS(Step(o, s, &st, Fingerprint{}), std::invalid_argument);
  SlamState plain;
  const Event e = Step(SlamOptions{}, s, &plain, Fingerprint{});
  nlohmann::json j;
  e.ToJson(&j);
  CHECK_FALSE(j.contains("index_searches"));
}

TEST_CASE("slam.candidates and slam.index from YAML: defaults, the vocabulary beside the file, bad values named") {
  splintr::testing::TempDir dir;
  const SlamConfig defaults = SlamConfig::FromYaml(YAML::Node(), "<defaults>");
  CHECK(defaults.slam.candidates == Candidates::kExhaustive);
  CHECK(defaults.slam.index.loaded == nullptr);  // exhaustive: nothing loaded
  CHECK(defaults.slam.index.top_k == 30);
  // A vocabulary file beside the YAML.
  BlobVocabulary()->Save(dir / "blobs.voc");
  const std::string yaml = dir.Write("c.yaml", "slam: {candidates: index, index: {vocabulary: blobs.voc, top_k: 7}}\n");
  const SlamConfig c = SlamConfig::FromFile(yaml);
  CHECK(c.slam.candidates == Candidates::kIndex);
  REQUIRE(c.slam.index.loaded);
  CHECK(c.slam.index.loaded->id() == BlobVocabulary()->id());
  CHECK(c.slam.index.top_k == 7);
  // The dump round-trips (with the resolved path).
  CHECK(SlamConfig::FromYaml(YAML::Load(c.ToYaml()), "dump").ToYaml() == c.ToYaml());
  // Bad input: a missing vocabulary, a K out of range.
  const std::string missing = dir.Write("m.yaml", "slam: {candidates: index, index: {vocabulary: nope.voc}}\n");
  try {
    SlamConfig::FromFile(missing);
    FAIL("no error");
  } catch (const common::InputError& e) {
    CHECK(e.file() == missing);
    CHECK(e.field() == "slam.index.vocabulary");
    CHECK(e.value().find("nope.voc") != std::string::npos);
  }
  const std::string bad_k = dir.Write("k.yaml", "slam: {index: {top_k: 0}}\n");
  CHECK_THROWS_WITH(SlamConfig::FromFile(bad_k), Catch::Contains("top_k"));
}

TEST_CASE("map store: BoW vectors committed with the step; the index rebuilt on open equals the incremental one") {
  splintr::testing::TempDir dir;
  const Config config = Config::Defaults();
  SlamOptions o;
  o.candidates = Candidates::kIndex;
  o.index = Options(3);
  const std::vector<int> tour = {0, 1, 2, 3, 4, 5, 6, 7, 2, 3};
  const ByPlace similarity(tour);
  CandidateIndex index(o.index);
  SlamState st;
  {
    MapStore store(dir / "map.db", MapStore::Mode::kReadWrite, config);
    for (size_t k = 0; k < tour.size(); ++k) {
      const Fingerprint fp = Place({2 * tour[k], 2 * tour[k] + 1}, {"ROOM " + std::to_string(1100 + tour[k])},
                                   {"exit_sign"}, 3 * tour[k], 900 + k);
      const Event e = Step(o, similarity, &st, fp, "", &index);
      store.Commit(st, e, {}, &index);
    }
  }
  MapStore store(dir / "map.db", MapStore::Mode::kReadOnly, config);
  const SlamState loaded = store.Load();
  const std::map<int, std::string> records = store.BowRecords();
  REQUIRE(static_cast<int>(records.size()) == st.map.size());
  const std::unique_ptr<CandidateIndex> rebuilt = BuildCandidateIndex(o, loaded.map, records, store.path());
  REQUIRE(rebuilt->size() == index.size());
  for (int i = 0; i < index.size(); ++i) CHECK(rebuilt->keys(i) == index.keys(i));
  // A map written without an index (no bow table) opens and rebuilds from its fingerprints.
  {
    MapStore plain(dir / "plain.db", MapStore::Mode::kReadWrite, config);
    SlamState p;
    testing::Scripted s;
    const Event e = Step(SlamOptions{}, s, &p, Place({0, 1}, {}, {}, 0, 1));
    plain.Commit(p, e);
    CHECK(plain.BowRecords().empty());
    const std::unique_ptr<CandidateIndex> from_fps = BuildCandidateIndex(o, plain.Load().map, {}, plain.path());
    CHECK(from_fps->size() == 1);
    CHECK_FALSE(from_fps->keys(0).bow.entries.empty());
    // Mapping on in index mode: the next commit stores the rebuilt node's vector too.
    CHECK(from_fps->UnsavedBelow(1) == std::vector<int>{0});
    const std::string rebuilt_record = from_fps->BowRecord(0);
    const Event e2 = Step(o, similarity, &p, Place({4, 5}, {}, {}, 6, 2), "", from_fps.get());
    plain.Commit(p, e2, {}, from_fps.get());
    const std::map<int, std::string> now = plain.BowRecords();
    CHECK(now.size() == static_cast<size_t>(p.map.size()));
    REQUIRE(now.count(0));
    CHECK(now.at(0) == rebuilt_record);
    CHECK(from_fps->UnsavedBelow(from_fps->size()).empty());
  }
}

}  // namespace
}  // namespace splintr::slam
