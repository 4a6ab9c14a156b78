#include "splintr/keypoint_ridge.h"

#include <numeric>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "../support/scenes.h"
#include "splintr/scene.h"
#include "splintr/synthetic.h"

namespace splintr {
namespace {

// A unit descriptor along axis `i` (128-D SIFT layout).
cv::Mat Axis(int i, float scale = 1.f) {
  cv::Mat d = cv::Mat::zeros(1, 128, CV_32F);
  d.at<float>(0, i) = scale;
  return d;
}

std::shared_ptr<KeypointRidgeData> Hand(const std::vector<cv::Mat>& rows, const std::vector<float>& angles) {
  std::vector<cv::KeyPoint> kps;
  cv::Mat desc;
  for (size_t i = 0; i < rows.size(); ++i) {
    kps.emplace_back(cv::Point2f(10.f * i, 5.f), 4.f, angles[i]);
    desc.push_back(rows[i]);
  }
  return std::make_shared<KeypointRidgeData>(kps, desc, KdTreeOptions{});
}

using testing::FusedOf;

TEST_CASE("Eq. 4.1 counts good matches over ratio-test matches") {
  // Map: four orthogonal descriptors at 10, 20, 30, 40 degrees.
  auto map = Hand({Axis(0), Axis(1), Axis(2), Axis(3)}, {10, 20, 30, 40});
  // Input: axis 0 at 12 deg (good), axis 1 at 200 deg (matched, orientation off), and a
  // descriptor equidistant from axes 2 and 3 (fails the ratio test).
  cv::Mat mid = (Axis(2) + Axis(3)) / std::sqrt(2.f);
  auto input = Hand({Axis(0), Axis(1), mid}, {12, 200, 33});
  KeypointRidge ridge;
  const KeypointMatchCounts c = ridge.Match(*input, *map);
  CHECK(c.total == 2);
  CHECK(c.good == 1);
  CHECK(ridge.Compare(*input, *map).value == Approx(0.5).margin(1e-12));

  // A tolerance of 180 degrees makes every ratio-test match good.
  KeypointRidge lax(KeypointRidgeOptions{.orientation_tolerance_deg = 180});
  CHECK(lax.Compare(*input, *map).value == Approx(1.0).margin(1e-12));
  // No ratio-test match at all scores 0.
  auto lonely = Hand({mid}, {0});
  CHECK(ridge.Compare(*lonely, *map).value == 0.0);
}

TEST_CASE("Orientation differences wrap around 360 degrees") {
  CHECK(AngleDifferenceDeg(350, 10) == Approx(20));
  CHECK(AngleDifferenceDeg(10, 350) == Approx(20));
  CHECK(AngleDifferenceDeg(0, 180) == Approx(180));
  CHECK(AngleDifferenceDeg(90, 90) == Approx(0));
}

TEST_CASE("A revisited place scores far higher than a different place") {
  const cv::Mat place = synthetic::Place({640, 480}, 1);
  const cv::Mat again = synthetic::Revisit(place, 12, -6, 3.0, 1.03, 3.0, 99);
  const cv::Mat other = synthetic::Place({640, 480}, 2);
  KeypointRidge ridge;
  auto a = ridge.Extract(FusedOf(place));
  auto b = ridge.Extract(FusedOf(again));
  auto c = ridge.Extract(FusedOf(other));
  REQUIRE(a->FeatureCount() > 100);
  const KeypointMatchCounts same = ridge.Match(static_cast<const KeypointRidgeData&>(*b),
                                               static_cast<const KeypointRidgeData&>(*a));
  const KeypointMatchCounts diff = ridge.Match(static_cast<const KeypointRidgeData&>(*c),
                                               static_cast<const KeypointRidgeData&>(*a));
  // A 3 degree revisit keeps most matched orientations within the 20 degree tolerance (measured
  // 107/121 = 0.88), above the 0.7 match threshold; the few ratio-test matches of a different
  // place (measured 3/10) are
  // chance matches whose orientations mostly disagree.
  CHECK(ridge.Compare(*b, *a).value > 0.7);
  CHECK(ridge.Compare(*c, *a).value < 0.5);
  CHECK(same.total > 5 * std::max(diff.total, 1));
  // Extraction is deterministic.
  auto a2 = ridge.Extract(FusedOf(place));
  const auto& k1 = static_cast<const KeypointRidgeData&>(*a);
  const auto& k2 = static_cast<const KeypointRidgeData&>(*a2);
  REQUIRE(k1.FeatureCount() == k2.FeatureCount());
  CHECK(cv::norm(k1.payload()->descriptors, k2.payload()->descriptors, cv::NORM_INF) == 0.0);
}

TEST_CASE("The match memo changes no comparison: every similarity, repeated, with and without it") {
  const cv::Mat place = synthetic::Place({640, 480}, 1);
  const cv::Mat again = synthetic::Revisit(place, 12, -6, 3.0, 1.03, 3.0, 99);
  const cv::Mat other = synthetic::Place({640, 480}, 2);
  KeypointRidge extractor;
  const auto a = extractor.Extract(FusedOf(place)), b = extractor.Extract(FusedOf(again)),
             c = extractor.Extract(FusedOf(other));
  for (const KeypointSimilarity sim :
       {KeypointSimilarity::kGoodRatio, KeypointSimilarity::kMatchCount, KeypointSimilarity::kVerified}) {
    KeypointRidge memo(KeypointRidgeOptions{.similarity = sim});
    KeypointRidge plain(KeypointRidgeOptions{.similarity = sim, .match_cache_mb = 0});
    REQUIRE(memo.options().match_cache_mb > 0);
    for (int round = 0; round < 2; ++round)  // the second round answers from the memo
      for (const auto* pair : {&b, &c}) {
        INFO("similarity " << static_cast<int>(sim) << ", round " << round);
        const double with = memo.Compare(**pair, *a).value, without = plain.Compare(**pair, *a).value;
        CHECK(with == without);  // exactly: the same neighbours
      }
    // The memo is keyed by both sides: the reverse direction is its own query.
    CHECK(memo.Compare(*a, *b).value == plain.Compare(*a, *b).value);
  }
  // And the memo's answer is the tree's (the default brute force's: the same distances, the same
  // nearest unless two are tied).
  KeypointRidge memo;
  const auto& ka = static_cast<const KeypointRidgeData&>(*a);
  const auto& kb = static_cast<const KeypointRidgeData&>(*b);
  const std::vector<Neighbours2> direct = ka.payload()->Index().Knn2(kb.payload()->descriptors);
  for (int round = 0; round < 2; ++round) {
    const auto memoised = memo.Forward(kb, ka);
    REQUIRE(memoised->size() == direct.size());
    for (size_t i = 0; i < direct.size(); ++i) {
      if (direct[i].dist1_sq < direct[i].dist2_sq) CHECK(memoised->at(i).first == direct[i].first);
      CHECK(memoised->at(i).dist1_sq == direct[i].dist1_sq);
      CHECK(memoised->at(i).dist2_sq == direct[i].dist2_sq);
    }
  }
  CHECK(ka.uid() != kb.uid());
}

TEST_CASE("Brute-force 2-NN equals the k-d tree's: the same distances, the same similarities") {
  KeypointRidge extractor;
  std::vector<std::shared_ptr<const RidgeData>> scenes;
  for (int seed = 1; seed <= 4; ++seed) {
    const cv::Mat place = synthetic::Place({640, 480}, seed);
    scenes.push_back(extractor.Extract(FusedOf(place)));
    scenes.push_back(extractor.Extract(FusedOf(synthetic::Revisit(place, 10 * seed, -5, 2.0 * seed, 1.02, 3.0, seed))));
  }
  // SIFT's descriptors are whole byte values: the brute force applies.
  for (const auto& d : scenes) REQUIRE(static_cast<const KeypointRidgeData&>(*d).payload()->whole_bytes);
  int tied = 0, queries = 0;
  for (const KeypointSimilarity sim :
       {KeypointSimilarity::kGoodRatio, KeypointSimilarity::kMatchCount, KeypointSimilarity::kVerified}) {
    const KeypointRidge brute(KeypointRidgeOptions{.similarity = sim, .brute_force = true, .match_cache_mb = 0});
    const KeypointRidge tree(KeypointRidgeOptions{.similarity = sim, .brute_force = false, .match_cache_mb = 0});
    for (const auto& in : scenes) {
      for (const auto& map : scenes) {
        INFO("similarity " << static_cast<int>(sim));
        CHECK(brute.Compare(*in, *map).value == tree.Compare(*in, *map).value);
        const auto& ki = static_cast<const KeypointRidgeData&>(*in);
        const auto& km = static_cast<const KeypointRidgeData&>(*map);
        if (sim == KeypointSimilarity::kVerified) CHECK(brute.MutualMatches(ki, km) == tree.MutualMatches(ki, km));
        if (sim != KeypointSimilarity::kGoodRatio) continue;
        const auto b = brute.Forward(ki, km), t = tree.Forward(ki, km);
        REQUIRE(b->size() == t->size());
        for (size_t i = 0; i < b->size(); ++i) {
          ++queries;
          CHECK(b->at(i).dist1_sq == t->at(i).dist1_sq);
          CHECK(b->at(i).dist2_sq == t->at(i).dist2_sq);
          if (t->at(i).dist1_sq < t->at(i).dist2_sq) {
            CHECK(b->at(i).first == t->at(i).first);
          } else {
            ++tied;
            CHECK_FALSE(PassesRatioTest(b->at(i), 0.7));
          }
        }
      }
    }
  }
  CHECK(queries > 1000);
  INFO(tied << " tied queries");
  // Mutual matches where the backward query ties: input rows repeated (the same descriptor at
  // two keypoints, as SIFT gives at one point with two orientations). The tree answers those,
  // so the matches are the tree's.
  {
    const auto& base = static_cast<const KeypointRidgeData&>(*scenes[0]);
    const auto& other = static_cast<const KeypointRidgeData&>(*scenes[1]);
    const auto p = base.payload();
    std::vector<cv::KeyPoint> kps = p->keypoints;
    cv::Mat desc = p->descriptors.clone();
    const int n = desc.rows;
    for (int r = 0; r < n; r += 3) {  // every third row once more, at the end
      kps.push_back(kps[r]);
      desc.push_back(desc.row(r).clone());
    }
    const KeypointRidgeData doubled(kps, desc, p->kdtree);
    const KeypointRidge brute(KeypointRidgeOptions{.similarity = KeypointSimilarity::kVerified, .match_cache_mb = 0});
    const KeypointRidge tree(
        KeypointRidgeOptions{.similarity = KeypointSimilarity::kVerified, .brute_force = false, .match_cache_mb = 0});
    for (const KeypointRidgeData* map : {&base, &other}) {
      // Input: the doubled set; the map's keypoints then see two equally near input rows.
      CHECK(brute.MutualMatches(doubled, *map) == tree.MutualMatches(doubled, *map));
      CHECK(brute.MutualMatches(*map, doubled) == tree.MutualMatches(*map, doubled));
    }
    CHECK_FALSE(brute.MutualMatches(doubled, other).empty());
    // The fallback is exercised: some backward query ties, and there the tree keeps another
    // of the tied rows than brute force's lowest (else this check would prove nothing).
    const auto q = other.payload();
    const std::vector<Neighbours2> b = ExactKnn2(q->descriptors, desc);
    const std::vector<Neighbours2> t = doubled.payload()->Index().Knn2(q->descriptors);
    int differ = 0;
    for (size_t k = 0; k < b.size(); ++k) differ += b[k].dist1_sq == b[k].dist2_sq && b[k].first != t[k].first;
    CHECK(differ > 0);
  }
  // Descriptors that are not whole byte values take the tree.
  cv::Mat frac(3, 128, CV_32F, cv::Scalar(0.5f));
  CHECK_FALSE(WholeByteValues(frac));
  CHECK(WholeByteValues(cv::Mat(3, 128, CV_32F, cv::Scalar(255.0f))));
  CHECK_FALSE(WholeByteValues(cv::Mat(3, 128, CV_32F, cv::Scalar(256.0f))));
  // Edge sizes: no train rows, one train row (no second neighbour), no queries.
  const cv::Mat one(1, 128, CV_32F, cv::Scalar(3.0f)), two(2, 128, CV_32F, cv::Scalar(1.0f));
  CHECK(ExactKnn2(two, cv::Mat(0, 128, CV_32F)).at(0).first == -1);
  const auto single = ExactKnn2(two, one);
  CHECK(single.at(1).first == 0);
  CHECK(single.at(1).second == -1);
  CHECK(single.at(1).dist1_sq == 4.0f * 128);
  CHECK(ExactKnn2(cv::Mat(0, 128, CV_32F), two).empty());
}

TEST_CASE("ExactKnn2 gives a scalar reference's neighbours and distances, in every column count it takes") {
  cv::RNG rng(18);
  // 128 and 256 columns (and 16) take the integer kernel where the CPU has AVX2, 130 and 7 the
  // float path; values spread over the whole byte range and crowded at small ones (SIFT's).
  int compared = 0, ties = 0;
  for (const int cols : {7, 16, 128, 130, 256}) {
    for (const int rows : {1, 2, 37, 300}) {
      for (const int top : {256, 8}) {
        cv::Mat q8(rows + 5, cols, CV_8U), t8(rows, cols, CV_8U), q, t;
        rng.fill(q8, cv::RNG::UNIFORM, 0, top);
        rng.fill(t8, cv::RNG::UNIFORM, 0, top);
        t8.row(0).copyTo(q8.row(0));  // an exact repeat: distance 0
        q8.convertTo(q, CV_32F);
        t8.convertTo(t, CV_32F);
        const std::vector<Neighbours2> got = ExactKnn2(q, t);
        REQUIRE(got.size() == static_cast<size_t>(q.rows));
        for (int i = 0; i < q.rows; ++i) {
          std::vector<double> d(t.rows);
          for (int j = 0; j < t.rows; ++j) d[j] = cv::norm(q.row(i), t.row(j), cv::NORM_L2SQR);
          std::vector<int> order(t.rows);
          std::iota(order.begin(), order.end(), 0);
          std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return d[a] < d[b]; });
          INFO("cols " << cols << " rows " << rows << " query " << i);
          CHECK(got[i].first == order[0]);
          CHECK(got[i].dist1_sq == static_cast<float>(d[order[0]]));
          if (t.rows > 1) {
            CHECK(got[i].dist2_sq == static_cast<float>(d[order[1]]));
            // At a tie for second the index may be either tied row.
            CHECK(d[got[i].second] == d[order[1]]);
            ties += d[order[1]] == d[order[0]];
          } else {
            CHECK(got[i].second == -1);
          }
          ++compared;
        }
        CHECK(got[0].dist1_sq == 0.0f);
      }
    }
    // The largest distance there is: all 0 against all 255, below 2^24 at 256 columns.
    const cv::Mat zeros(1, cols, CV_32F, cv::Scalar(0.0f)), full(2, cols, CV_32F, cv::Scalar(255.0f));
    const auto far = ExactKnn2(zeros, full);
    CHECK(far.at(0).first == 0);
    CHECK(far.at(0).dist1_sq == static_cast<float>(255 * 255 * cols));
    CHECK(far.at(0).dist2_sq == static_cast<float>(255 * 255 * cols));
  }
  CHECK(compared > 3000);
  INFO(ties << " tied nearest pairs");
}

TEST_CASE("A blank image has no keypoints") {
  KeypointRidge ridge;
  CHECK(ridge.Extract(FusedOf(cv::Mat(480, 640, CV_8UC3, cv::Scalar(128, 128, 128))))->FeatureCount() == 0);
}

TEST_CASE("Keypoint options reject out-of-range values") {
  CHECK(KeypointRidgeOptions{}.Validate().empty());
  CHECK(KeypointRidgeOptions{.ratio = 1.5}.Validate().find("ratio") != std::string::npos);
  CHECK(KeypointRidgeOptions{.orientation_tolerance_deg = -1}.Validate().find("orientation_tolerance_deg") !=
        std::string::npos);
  CHECK(KeypointRidgeOptions{.sift = {.sigma = 0}}.Validate().find("sift.sigma") != std::string::npos);
  CHECK(KeypointRidgeOptions{.match_count_scale = 0}.Validate().find("match_count_scale") != std::string::npos);
  CHECK(KeypointRidgeOptions{.match_cache_mb = -1}.Validate().find("match_cache_mb") != std::string::npos);
}

TEST_CASE("The match_count similarity is the ratio-test matches over the scale, capped at 1 (Fig. 4.8)") {
  // Two ratio-test matches (one of them good), as in the eq. 4.1 case above.
  auto map = Hand({Axis(0), Axis(1), Axis(2), Axis(3)}, {10, 20, 30, 40});
  const cv::Mat mid = (Axis(2) + Axis(3)) / std::sqrt(2.f);
  auto input = Hand({Axis(0), Axis(1), mid}, {12, 200, 33});
  const KeypointRidge count(KeypointRidgeOptions{.similarity = KeypointSimilarity::kMatchCount, .match_count_scale = 8});
  CHECK(count.Compare(*input, *map).value == 2.0 / 8);
  const KeypointRidge capped(KeypointRidgeOptions{.similarity = KeypointSimilarity::kMatchCount, .match_count_scale = 1});
  CHECK(capped.Compare(*input, *map).value == 1.0);
  // The default is eq. 4.1 with 100 matches as the scale.
  CHECK(KeypointRidgeOptions{}.similarity == KeypointSimilarity::kGoodRatio);
  CHECK(KeypointRidgeOptions{}.match_count_scale == 100.0);
}

TEST_CASE("Keypoint data describes its count and a 30-degree orientation histogram") {
  nlohmann::json d;
  Hand({Axis(0), Axis(1), Axis(2)}, {12, 200, 359.5f})->Describe(&d);
  CHECK(d["summary"] == "3 SIFT keypoints");
  CHECK(d["empty"] == false);
  REQUIRE(d["parts"].size() == 1);
  CHECK(d["parts"][0]["kind"] == "bars");
  CHECK(d["parts"][0]["values"] == std::vector<double>{1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
  nlohmann::json none;
  KeypointRidgeData({}, cv::Mat(), KdTreeOptions{}).Describe(&none);
  CHECK(none["summary"] == "0 SIFT keypoints");
  CHECK(none["empty"] == true);
  CHECK(none["parts"].empty());
}

TEST_CASE("Mutual matches: each map keypoint at most once, to the input keypoint that is its own nearest") {
  auto map = Hand({Axis(0), Axis(1), Axis(2), Axis(3)}, {0, 0, 0, 0});
  // Input 0 and 1 both choose map 0; map 0's nearest input is 0, so only (0, 0) and (2, 1) stay.
  auto input = Hand({Axis(0), Axis(0, 1.1f), Axis(1)}, {0, 0, 0});
  KeypointRidge ridge;
  CHECK(ridge.MutualMatches(*input, *map) == std::vector<KeypointMatch>{{0, 0}, {2, 1}});
  // The ratio test still applies: equidistant from axes 2 and 3, no match.
  cv::Mat mid = (Axis(2) + Axis(3)) / std::sqrt(2.f);
  CHECK(ridge.MutualMatches(*Hand({mid}, {0}), *map).empty());
}

TEST_CASE("The verified similarity: inliers over the smaller keypoint set, saturating at inlier_saturation") {
  KeypointRidge ridge;  // saturation 40 (ORB-SLAM2's loop acceptance)
  CHECK(ridge.VerifiedSimilarity(20, 1000, 1000) == Approx(0.5));
  CHECK(ridge.VerifiedSimilarity(40, 1000, 500) == 1.0);
  CHECK(ridge.VerifiedSimilarity(400, 1000, 500) == 1.0);  // never above 1
  CHECK(ridge.VerifiedSimilarity(10, 20, 1000) == Approx(0.5));  // a sparse scene's own count
  CHECK(ridge.VerifiedSimilarity(0, 0, 0) == 0.0);
  CHECK(KeypointRidgeOptions{.verification = {.min_matches = 3}}.Validate().find("verification.min_matches") !=
        std::string::npos);
  CHECK(KeypointRidgeOptions{.verification = {.inlier_saturation = 0}}.Validate().find("inlier_saturation") !=
        std::string::npos);
}

TEST_CASE("Verified keypoints: a revisit keeps its geometry, a different place and shuffled points do not") {
  const cv::Mat place = synthetic::Place({640, 480}, 1);
  const cv::Mat again = synthetic::Revisit(place, 12, -6, 3.0, 1.03, 3.0, 99);
  const cv::Mat other = synthetic::Place({640, 480}, 2);
  KeypointRidge ridge(KeypointRidgeOptions{.similarity = KeypointSimilarity::kVerified});
  auto a = ridge.Extract(FusedOf(place));
  auto b = ridge.Extract(FusedOf(again));
  auto c = ridge.Extract(FusedOf(other));
  const auto& ka = static_cast<const KeypointRidgeData&>(*a);
  const auto& kb = static_cast<const KeypointRidgeData&>(*b);
  const auto& kc = static_cast<const KeypointRidgeData&>(*c);
  const std::vector<KeypointMatch> same = ridge.MutualMatches(kb, ka);
  const int inliers = ridge.VerifiedInliers(kb, ka, same, {}, {}, IdentityOrder(1));
  INFO("mutual matches " << same.size() << ", inliers " << inliers);
  CHECK(inliers >= 40);
  CHECK(inliers <= static_cast<int>(same.size()));
  CHECK(ridge.Compare(*b, *a).value == 1.0);
  // A different place: few chance matches, and they agree on no homography.
  CHECK(ridge.Compare(*c, *a).value < 0.25);
  CHECK(ridge.VerifiedInliers(kc, ka, ridge.MutualMatches(kc, ka), {}, {}, IdentityOrder(1)) < 10);
  // The same descriptors at shuffled positions: matched, but not one geometry.
  std::vector<cv::KeyPoint> shuffled = kb.payload()->keypoints;
  cv::RNG rng(5);
  for (cv::KeyPoint& k : shuffled) k.pt = {rng.uniform(0.f, 640.f), rng.uniform(0.f, 480.f)};
  const KeypointRidgeData scrambled(shuffled, kb.payload()->descriptors, KdTreeOptions{});
  CHECK(ridge.MutualMatches(scrambled, ka).size() == same.size());
  CHECK(ridge.Compare(scrambled, ka).value < 0.25);
  // Deterministic.
  CHECK(ridge.VerifiedInliers(kb, ka, same, {}, {}, IdentityOrder(1)) == inliers);
  // The thesis's eq. 4.1 is unchanged by the option's existence.
  CHECK(KeypointRidge().Compare(*b, *a).value > 0.7);
}

}  // namespace
}  // namespace splintr
