// The bag-of-words inverted index (issue 15): DBoW2's L1 score through the inverted file
// against the definition, determinism, incremental building and the node record.
#include "splintr/slam/bow_index.h"

#include <algorithm>
#include <cmath>

#include <catch2/catch.hpp>

#include "common/errors.h"
#include "common/rng.h"

namespace splintr::slam {
namespace {

// Scores agree within this: weights are floats (2^-24 relative), summed over ~100 words in
// different orders by the index (shared words) and the definition (the union).
constexpr double kScoreTolerance = 1e-6;
constexpr int kWords = 1000;

std::vector<float> RandomIdf(uint64_t seed) {
  common::SplitMix64 rng(seed);
  std::vector<float> idf(kWords);
  for (float& x : idf) x = static_cast<float>(rng.Uniform(0.1, 3.0));
  return idf;
}

// `n` word ids, skewed towards low ids (squared uniform), so nodes share words.
std::vector<int> RandomWords(common::SplitMix64* rng, int n) {
  std::vector<int> w(n);
  for (int& x : w) {
    const double u = rng->Uniform();
    x = static_cast<int>(u * u * kWords);
  }
  return w;
}

std::vector<std::vector<int>> RandomNodes(int count, uint64_t seed) {
  common::SplitMix64 rng(seed);
  std::vector<std::vector<int>> nodes;
  for (int i = 0; i < count; ++i) nodes.push_back(RandomWords(&rng, 50 + static_cast<int>(rng.Below(150))));
  return nodes;
}

template <typename F>
std::string ErrorOf(F&& f) {
  try {
    f();
  } catch (const common::InputError& e) {
    return e.what();
  }
  return "";
}

TEST_CASE("bow vector: tf-idf, L1-normalised, idf-0 words dropped") {
  const BowIndex index({0.f, 1.f, 2.f, 0.5f}, 1);
  // Word 1 twice (2 x 1), word 2 once (1 x 2), word 0 (idf 0) dropped: 2/4 and 2/4.
  const BowVector v = index.Vectorise({1, 0, 2, 1, 0});
  REQUIRE(v.entries.size() == 2);
  CHECK(v.entries[0].first == 1);
  CHECK(v.entries[1].first == 2);
  CHECK(v.entries[0].second == 0.5f);
  CHECK(v.entries[1].second == 0.5f);
  CHECK(index.Vectorise({}).entries.empty());
  CHECK(index.Vectorise({0, 0}).entries.empty());
}

TEST_CASE("bow index: a node's own words rank it first with score 1, scores in [0, 1]") {
  BowIndex index(RandomIdf(1), 7);
  const auto nodes = RandomNodes(60, 2);
  for (size_t i = 0; i < nodes.size(); ++i) index.Add(static_cast<int>(i) * 3, nodes[i]);  // ids 0, 3, 6, ...
  CHECK(index.size() == 60);
  for (int probe : {0, 17, 59}) {
    const std::vector<BowHit> hits = index.Query(nodes[probe], 5);
    REQUIRE(hits.size() == 5);
    CHECK(hits[0].node_id == probe * 3);
    CHECK(hits[0].score == Approx(1.0).margin(kScoreTolerance));
    CHECK(hits[1].score < hits[0].score);
    for (const BowHit& h : hits) {
      CHECK(h.score >= 0.0);
      CHECK(h.score <= 1.0);
    }
    for (size_t i = 1; i < hits.size(); ++i) CHECK(hits[i - 1].score >= hits[i].score);
  }
}

TEST_CASE("bow index: scores through the inverted file equal the L1 definition") {
  BowIndex index(RandomIdf(3), 7);
  const auto nodes = RandomNodes(80, 4);
  std::vector<BowVector> vectors;
  for (size_t i = 0; i < nodes.size(); ++i) vectors.push_back(index.Add(static_cast<int>(i), nodes[i]));
  common::SplitMix64 rng(5);
  for (int q = 0; q < 10; ++q) {
    const BowVector query = index.Vectorise(RandomWords(&rng, 120));
    const std::vector<BowHit> hits = index.Query(query, 0);
    std::vector<double> got(nodes.size(), 0.0);
    for (const BowHit& h : hits) got[h.node_id] = h.score;
    for (size_t i = 0; i < nodes.size(); ++i) {
      INFO("query " << q << " node " << i);
      CHECK(got[i] == Approx(L1Score(query, vectors[i])).margin(kScoreTolerance));
    }
  }
  // Without a word in common the definition gives 0 and the index returns nothing.
  BowIndex disjoint({1.f, 1.f, 1.f, 1.f}, 1);
  disjoint.Add(4, {0, 1});
  CHECK(disjoint.Query(std::vector<int>{2, 3}, 0).empty());
  CHECK(L1Score(disjoint.Vectorise({0, 1}), disjoint.Vectorise({2, 3})) == 0.0);
}

TEST_CASE("bow index: adding nodes one by one equals building at once, in any order") {
  const auto nodes = RandomNodes(40, 6);
  const std::vector<float> idf = RandomIdf(7);
  common::SplitMix64 rng(8);
  std::vector<std::vector<int>> queries;
  for (int q = 0; q < 5; ++q) queries.push_back(RandomWords(&rng, 100));

  // Incremental: after each add, the index answers as one built from scratch with those nodes
  // inserted in reverse order.
  BowIndex incremental(idf, 1);
  for (size_t n = 0; n < nodes.size(); ++n) {
    incremental.Add(static_cast<int>(n), nodes[n]);
    if (n % 10 != 9) continue;
    BowIndex batch(idf, 1);
    for (size_t i = n + 1; i-- > 0;) batch.Add(static_cast<int>(i), nodes[i]);
    for (const auto& q : queries) CHECK(incremental.Query(q, 10) == batch.Query(q, 10));
  }
}

TEST_CASE("bow index: ties are broken by node id, whatever the insertion order") {
  BowIndex index(RandomIdf(9), 1);
  const std::vector<int> words = {5, 6, 7, 7, 100};
  for (int id : {9, 3, 12, 5}) index.Add(id, words);
  index.Add(1, {5, 900});  // shares one word: scores lower
  const std::vector<BowHit> all = index.Query(words, 0);
  REQUIRE(all.size() == 5);
  CHECK(all[0].node_id == 3);
  CHECK(all[1].node_id == 5);
  CHECK(all[2].node_id == 9);
  CHECK(all[3].node_id == 12);
  CHECK(all[4].node_id == 1);
  CHECK(all[0].score == all[3].score);
  CHECK(all[4].score < all[3].score);
  const std::vector<BowHit> two = index.Query(words, 2);
  REQUIRE(two.size() == 2);
  CHECK(two[0].node_id == 3);
  CHECK(two[1].node_id == 5);
}

TEST_CASE("bow index: remove, replace, clear") {
  BowIndex index(RandomIdf(10), 1);
  const auto nodes = RandomNodes(20, 11);
  for (size_t i = 0; i < nodes.size(); ++i) index.Add(static_cast<int>(i), nodes[i]);
  const std::vector<BowHit> before = index.Query(nodes[4], 0);
  REQUIRE(before[0].node_id == 4);

  CHECK(index.Remove(4));
  CHECK_FALSE(index.Remove(4));
  CHECK_FALSE(index.Contains(4));
  CHECK(index.size() == 19);
  std::vector<BowHit> expected;
  for (const BowHit& h : before) {
    if (h.node_id != 4) expected.push_back(h);
  }
  CHECK(index.Query(nodes[4], 0) == expected);

  // Re-adding (into the freed slot) restores the first answer; replacing an id moves it.
  index.Add(4, nodes[4]);
  CHECK(index.Query(nodes[4], 0) == before);
  index.Add(4, nodes[7]);
  CHECK(index.size() == 20);
  const std::vector<BowHit> moved = index.Query(nodes[7], 2);
  CHECK(moved[0].score == moved[1].score);
  CHECK(moved[0].node_id == 4);
  CHECK(moved[1].node_id == 7);

  index.Clear();
  CHECK(index.size() == 0);
  CHECK(index.Query(nodes[7], 0).empty());
}

TEST_CASE("bow record: round trip, and the index rebuilt from records answers the same") {
  const std::vector<float> idf = RandomIdf(12);
  BowIndex index(idf, 0xC0FFEE);
  const auto nodes = RandomNodes(30, 13);
  std::vector<std::string> records;
  for (size_t i = 0; i < nodes.size(); ++i) {
    records.push_back(EncodeBowVector(index.Add(static_cast<int>(i), nodes[i]), index.vocabulary_id()));
  }
  BowIndex rebuilt(idf, 0xC0FFEE);
  for (size_t i = 0; i < records.size(); ++i) {
    const BowVector v = DecodeBowVector(records[i], 0xC0FFEE, kWords, "node " + std::to_string(i));
    CHECK(v == index.Vectorise(nodes[i]));
    rebuilt.Insert(static_cast<int>(i), v);
  }
  for (const auto& q : nodes) CHECK(rebuilt.Query(q, 10) == index.Query(q, 10));
}

TEST_CASE("bow record: its vocabulary and words read without decoding, malformed ones counted as nothing") {
  const BowVector v{{{2, 0.25f}, {5, 0.5f}, {9, 0.25f}}};
  const std::string rec = EncodeBowVector(v, 0xC0FFEE);
  CHECK(BowRecordVocabulary(rec) == 0xC0FFEEu);
  CHECK(BowRecordVocabulary(rec.substr(0, 4)) == 0u);
  std::vector<size_t> per_word(8, 0);  // word 9 beyond: skipped
  CountBowRecordWords(rec, &per_word);
  CountBowRecordWords(rec, &per_word);
  CHECK(per_word == std::vector<size_t>{0, 0, 2, 0, 0, 2, 0, 0});
  // Truncated or padded: its count does not match its length.
  CountBowRecordWords(rec.substr(0, rec.size() - 1), &per_word);
  CountBowRecordWords(rec + "x", &per_word);
  CountBowRecordWords(rec.substr(0, 8), &per_word);
  CHECK(per_word == std::vector<size_t>{0, 0, 2, 0, 0, 2, 0, 0});
}

TEST_CASE("bow record: corrupt records are refused, naming the source") {
  const BowIndex index(RandomIdf(14), 77);
  const std::string good = EncodeBowVector(index.Vectorise({1, 2, 3, 3}), 77);
  REQUIRE(DecodeBowVector(good, 77, kWords, "r").entries.size() == 3);
  CHECK_THAT(ErrorOf([&] { DecodeBowVector(good, 78, kWords, "node 5"); }),
             Catch::Contains("node 5") && Catch::Contains("another vocabulary"));
  CHECK_THAT(ErrorOf([&] { DecodeBowVector(good.substr(0, good.size() - 3), 77, kWords, "node 5"); }),
             Catch::Contains("node 5") && Catch::Contains("length"));
  CHECK_THAT(ErrorOf([&] { DecodeBowVector(good.substr(0, 3), 77, kWords, "node 5"); }),
             Catch::Contains("node 5") && Catch::Contains("malformed"));
  CHECK_THAT(ErrorOf([&] { DecodeBowVector(good, 77, 2, "node 5"); }), Catch::Contains("below 2"));
  std::string version = good;
  version[0] = 9;
  CHECK_THAT(ErrorOf([&] { DecodeBowVector(version, 77, kWords, "node 5"); }), Catch::Contains("version"));
  // Words out of order (swap the first two entries' word ids: bytes 9..12 and 17..20).
  std::string order = good;
  for (int b = 0; b < 4; ++b) std::swap(order[9 + b], order[17 + b]);
  CHECK_THAT(ErrorOf([&] { DecodeBowVector(order, 77, kWords, "node 5"); }), Catch::Contains("ascend"));
  // Weights that do not sum to 1: halve the first weight's float (exponent byte - 1 ... via a
  // rebuilt record).
  BowVector unnormalised = index.Vectorise({1, 2});
  unnormalised.entries[0].second *= 0.5f;
  CHECK_THAT(ErrorOf([&] { DecodeBowVector(EncodeBowVector(unnormalised, 77), 77, kWords, "node 5"); }),
             Catch::Contains("sum to 1"));
  // Inserting a vector with a word beyond the vocabulary.
  BowIndex small({1.f, 1.f}, 1);
  CHECK_THAT(ErrorOf([&] { small.Insert(0, BowVector{{{5, 1.f}}}); }), Catch::Contains("outside the vocabulary"));
}

TEST_CASE("bow index with a trained vocabulary: an image's descriptors find its node") {
  // Descriptors: 12 images, each a distinct random mix of 40 random blobs.
  common::SplitMix64 rng(21);
  std::vector<std::array<float, 128>> centres(40);
  for (auto& c : centres) {
    for (float& x : c) x = static_cast<float>(rng.Uniform(20, 235));
  }
  std::vector<cv::Mat> images;
  for (int i = 0; i < 12; ++i) {
    cv::Mat m(60, 128, CV_32F);
    for (int r = 0; r < m.rows; ++r) {
      const auto& c = centres[rng.Below(centres.size())];
      for (int d = 0; d < 128; ++d) m.at<float>(r, d) = std::round(c[d] + static_cast<float>(rng.Uniform(-6, 6)));
    }
    images.push_back(m);
  }
  const Vocabulary voc = Vocabulary::Train(images, VocabularyOptions{.branching = 6, .depth = 2, .seed = 3});
  BowIndex index(voc);
  CHECK(index.vocabulary_id() == voc.id());
  CHECK(index.WordCount() == voc.WordCount());
  for (size_t i = 0; i < images.size(); ++i) index.Add(static_cast<int>(i), voc.Transform(images[i]));
  for (size_t i = 0; i < images.size(); ++i) {
    const std::vector<BowHit> hits = index.Query(voc.Transform(images[i]), 1);
    REQUIRE(hits.size() == 1);
    CHECK(hits[0].node_id == static_cast<int>(i));
  }
}

}  // namespace
}  // namespace splintr::slam
