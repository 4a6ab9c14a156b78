#include "splintr/keypoint_ridge.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <mutex>

#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>

#include "byte_lru.h"
#include "common/errors.h"
#include "describe.h"
#include "page_cache_internal.h"
#include "splintr/bytes.h"
#include "splintr/scene.h"

namespace splintr {

// ---- Options ----------------------------------------------------------------------------
void SiftOptions::Visit(common::OptionsVisitor& v) {
  v.Field("max_features", &max_features, "keep the N strongest SIFT keypoints, 0 = all; [0, 100000]");
  v.Field("octave_layers", &octave_layers, "SIFT scales per octave, [1, 10] (Lowe 2004: 3)");
  v.Field("contrast_threshold", &contrast_threshold, "SIFT DoG contrast threshold, (0, 1] (Lowe: 0.04)");
  v.Field("edge_threshold", &edge_threshold, "SIFT principal-curvature ratio, > 0 (Lowe: 10)");
  v.Field("sigma", &sigma, "SIFT base Gaussian blur in pixels, > 0 (Lowe: 1.6)");
}

std::string SiftOptions::Validate() const {
  for (const std::string& m : {common::CheckRange("max_features", max_features, 0, 100000),
                               common::CheckRange("octave_layers", octave_layers, 1, 10),
                               common::CheckRange("contrast_threshold", contrast_threshold, 1e-9, 1.0),
                               common::CheckPositive("edge_threshold", edge_threshold),
                               common::CheckPositive("sigma", sigma)}) {
    if (!m.empty()) return "sift." + m;
  }
  return "";
}

void KeypointVerificationOptions::Visit(common::OptionsVisitor& v) {
  v.Field("min_matches", &min_matches, "mutual matches a view pair needs before RANSAC runs, [4, 10000]");
  v.Field("ransac_threshold_px", &ransac_threshold_px, "homography inlier reprojection error, px, > 0 (as the object ridge)");
  v.Field("max_iterations", &max_iterations, "RANSAC iterations, [1, 100000] (cv::findHomography default 2000)");
  v.Field("confidence", &confidence, "RANSAC confidence, (0, 1) (cv::findHomography default 0.995)");
  v.Field("seed", &seed, "USAC random generator state, the same for every comparison (deterministic)");
  v.Field("inlier_saturation", &inlier_saturation,
          "inliers scoring 1 when both sides have more keypoints, [1, 100000] (ORB-SLAM2 accepts a loop at 40)");
}

std::string KeypointVerificationOptions::Validate() const {
  return common::FirstError({common::CheckRange("min_matches", min_matches, 4, 10000),
                             common::CheckPositive("ransac_threshold_px", ransac_threshold_px),
                             common::CheckRange("max_iterations", max_iterations, 1, 100000),
                             common::CheckRange("confidence", confidence, 1e-9, 1 - 1e-9),
                             common::CheckRange("inlier_saturation", inlier_saturation, 1, 100000)});
}

void KeypointRidgeOptions::Visit(common::OptionsVisitor& v) {
  v.Section("sift", "SIFT detector (thesis 3.2.2)", [this](common::OptionsVisitor& s) { sift.Visit(s); });
  v.Field("ratio", &ratio, "nearest/second-nearest distance ratio, (0, 1] (thesis 4.1.1 via Hess: 0.7)");
  v.Field("orientation_tolerance_deg", &orientation_tolerance_deg,
          "a match is good when keypoint orientations differ by at most this, degrees [0, 180]");
  common::VisitEnum(v, "similarity", &similarity, {"good_ratio", "match_count", "verified"},
                    "good_ratio: good / ratio-test matches (thesis eq. 4.1); match_count: "
                    "min(1, ratio-test matches / match_count_scale) (thesis Fig. 4.8); verified (ours): "
                    "min(1, homography inliers of mutual matches / min(keypoints, inlier_saturation))");
  v.Field("match_count_scale", &match_count_scale, "match_count: matches that score 1, (0, 100000]");
  v.Section("verification", "similarity: verified: RANSAC homography per view pair (ours, issue 13)",
            [this](common::OptionsVisitor& s) { verification.Visit(s); });
  v.Section("kdtree", "FLANN k-d tree of the descriptors", [this](common::OptionsVisitor& s) { kdtree.Visit(s); });
  v.Field("brute_force", &brute_force,
          "2-NN by exact SIMD brute force where it equals the k-d tree's answer (kdtree.eps 0, whole-byte "
          "descriptors); the same similarities, faster (ours, issue 15)");
  v.Field("match_cache_mb", &match_cache_mb,
          "memo of the 2-NN queries between two fingerprints' keypoints, MB, [0, 65536]; 0 = off (results are the same)");
}

std::string KeypointRidgeOptions::Validate() const {
  for (const std::string& m : {sift.Validate(),
                               common::CheckRange("ratio", ratio, 1e-9, 1.0),
                               common::CheckRange("orientation_tolerance_deg", orientation_tolerance_deg, 0, 180),
                               common::CheckRange("match_count_scale", match_count_scale, 1e-9, 100000),
                               common::Prefixed("verification", verification.Validate()),
                               kdtree.Validate().empty() ? "" : "kdtree." + kdtree.Validate(),
                               common::CheckRange("match_cache_mb", match_cache_mb, 0, 65536)}) {
    if (!m.empty()) return m;
  }
  return "";
}

double AngleDifferenceDeg(double a, double b) {
  double d = std::fmod(std::fabs(a - b), 360.0);
  return d > 180.0 ? 360.0 - d : d;
}

// ---- Data -------------------------------------------------------------------------------
namespace {
std::atomic<uint64_t> next_uid{1};

// The match memo: (map uid, input uid) -> the input's 2-NN among the map's keypoints, least
// recently used first out under a byte budget. A lookup that misses computes outside the lock
// (two threads may compute the same pair; both get equal answers).
struct MemoKey {
  uint64_t map, input;
  bool operator==(const MemoKey& o) const { return map == o.map && input == o.input; }
};
struct MemoHash {
  size_t operator()(const MemoKey& k) const { return std::hash<uint64_t>()(k.map * 0x9e3779b97f4a7c15ull ^ k.input); }
};
using MemoValue = std::shared_ptr<const std::vector<Neighbours2>>;
constexpr size_t kMemoOverhead = 96;  // list node, map node, vector header (about)

internal::ByteLru<MemoKey, MemoValue, MemoHash>& MatchMemo() {
  static internal::ByteLru<MemoKey, MemoValue, MemoHash> memo;
  return memo;
}
}  // namespace

// ---- Payload --------------------------------------------------------------------------------
KeypointPayload::KeypointPayload(std::vector<cv::KeyPoint> k, cv::Mat d, KdTreeOptions o)
    : keypoints(std::move(k)), descriptors(std::move(d)), kdtree(o) {
  if (descriptors.empty()) descriptors = cv::Mat(0, 128, CV_32F);
  CV_Assert(descriptors.type() == CV_32F && descriptors.rows == static_cast<int>(keypoints.size()));
  whole_bytes = WholeByteValues(descriptors);
}

const DescriptorIndex& KeypointPayload::Index() const {
  std::call_once(index_once_, [this] { index_ = std::make_unique<DescriptorIndex>(descriptors, kdtree); });
  return *index_;
}

size_t KeypointPayload::Bytes() const {
  // Keypoints, descriptors, and the k-d tree's own copy of them (FLANN reorders the points
  // into leaf order) with its index and nodes (about one per leaf).
  const size_t n = keypoints.size();
  const size_t descriptor_bytes = descriptors.total() * descriptors.elemSize();
  return sizeof(KeypointPayload) + n * sizeof(cv::KeyPoint) + 2 * descriptor_bytes + n * sizeof(int) + 256;
}

// ---- Data -------------------------------------------------------------------------------------
KeypointRidgeData::KeypointRidgeData(std::vector<cv::KeyPoint> keypoints, cv::Mat descriptors, KdTreeOptions kdtree)
    : uid_(next_uid.fetch_add(1)),
      count_(static_cast<int>(keypoints.size())),
      kdtree_(kdtree),
      resident_(std::make_shared<KeypointPayload>(std::move(keypoints), std::move(descriptors), kdtree)) {}

KeypointRidgeData::KeypointRidgeData(int count, std::shared_ptr<const RidgeSource> source, KdTreeOptions kdtree)
    : uid_(next_uid.fetch_add(1)), count_(count), kdtree_(kdtree), source_(std::move(source)) {
  CV_Assert(count_ >= 0 && source_);
}

KeypointRidgeData::~KeypointRidgeData() {
  if (source_) internal::PageCacheErase(uid_);
}

bool KeypointRidgeData::paged() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return source_ != nullptr;
}

void KeypointRidgeData::Spill(std::shared_ptr<const RidgeSource> source) const {
  if (!source) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (source_) return;
  source_ = std::move(source);
  internal::PageCacheInsert(uid_, resident_, resident_->Bytes());
  resident_.reset();
}

std::shared_ptr<const KeypointPayload> KeypointRidgeData::payload() const {
  std::shared_ptr<const RidgeSource> source;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (resident_) return resident_;
    source = source_;
  }
  if (auto hit = internal::PageCacheFind(uid_)) return std::static_pointer_cast<const KeypointPayload>(hit);
  // A miss: read it again (outside the lock; two threads may both read, with equal results).
  const std::shared_ptr<const RidgeData> loaded = source->Load();
  const auto* k = dynamic_cast<const KeypointRidgeData*>(loaded.get());
  if (!k || k->FeatureCount() != count_) {
    throw common::InputError(
        source->Name(), "keypoint", std::to_string(k ? k->FeatureCount() : -1),
        "the stored keypoint ridge is not the one paged out (" + std::to_string(count_) + " keypoints)");
  }
  std::shared_ptr<const KeypointPayload> p = k->payload();
  // Its k-d tree as this data's own options build it (the loading configuration's may differ).
  const KdTreeOptions& o = p->kdtree;
  if (o.leaf_max_size != kdtree_.leaf_max_size || o.eps != kdtree_.eps) {
    p = std::make_shared<KeypointPayload>(p->keypoints, p->descriptors, kdtree_);
  }
  internal::PageCacheInsert(uid_, p, p->Bytes());
  return p;
}

RetrievalKeys KeypointRidgeData::Keys() const {
  const auto p = payload();
  const cv::Mat& descriptors = p->descriptors;
  RetrievalKeys k;
  k.descriptor_length = descriptors.cols;
  k.descriptors.resize(descriptors.total());
  for (int r = 0; r < descriptors.rows; ++r) {
    const float* row = descriptors.ptr<float>(r);
    for (int c = 0; c < descriptors.cols; ++c) {
      k.descriptors[static_cast<size_t>(r) * descriptors.cols + c] =
          static_cast<uint8_t>(std::clamp(std::lround(row[c]), 0l, 255l));
    }
  }
  return k;
}

void KeypointRidgeData::Serialize(ByteWriter& out) const {
  const auto p = payload();
  out.U32(static_cast<uint32_t>(p->keypoints.size()));
  for (const cv::KeyPoint& k : p->keypoints) {
    out.F32(k.pt.x);
    out.F32(k.pt.y);
    out.F32(k.size);
    out.F32(k.angle);
    out.F32(k.response);
    out.I32(k.octave);
    out.I32(k.class_id);
  }
  // Whole numbers in [0, 255] (every SIFT descriptor): stored as bytes, exactly (version 3).
  const cv::Mat& descriptors = p->descriptors;
  if (p->whole_bytes && !descriptors.empty()) {
    cv::Mat b;
    descriptors.convertTo(b, CV_8U);
    out.Mat(b);
  } else {
    out.Mat(descriptors);
  }
}

void KeypointRidgeData::ToJson(nlohmann::json* out) const { (*out)["keypoint_count"] = count_; }

void KeypointRidgeData::Describe(nlohmann::json* out) const {
  nlohmann::json parts = nlohmann::json::array();
  if (count_ > 0) {
    const auto p = payload();
    std::vector<double> orientation(12, 0.0);
    for (const cv::KeyPoint& k : p->keypoints) {
      const double a = std::fmod(std::fmod(k.angle, 360.0) + 360.0, 360.0);
      orientation[std::min<size_t>(11, static_cast<size_t>(a / 30.0))] += 1;
    }
    parts.push_back(internal::BarsPart("orientations (0–360°, 30° bins)", orientation));
  }
  internal::SetDescription(out, std::to_string(count_) + " SIFT keypoints", count_ == 0, std::move(parts));
}

// ---- Ridge ------------------------------------------------------------------------------
KeypointRidge::KeypointRidge(const KeypointRidgeOptions& options) : options_(options) {}

void KeypointRidge::DescribeOptions(common::OptionsVisitor& v) const {
  KeypointRidgeOptions copy = options_;
  copy.Visit(v);
}

void KeypointRidge::DetectSift(const cv::Mat& gray, const SiftOptions& o,
                               std::vector<cv::KeyPoint>* keypoints, cv::Mat* descriptors) {
  cv::Ptr<cv::SIFT> sift = cv::SIFT::create(o.max_features, o.octave_layers, o.contrast_threshold,
                                            o.edge_threshold, o.sigma);
  sift->detectAndCompute(gray, cv::noArray(), *keypoints, *descriptors);
  if (descriptors->empty()) *descriptors = cv::Mat(0, 128, CV_32F);
}

std::shared_ptr<const KeypointRidge::SiftFeatures> KeypointRidge::SceneSift(const FusedScene& scene,
                                                                            const SiftOptions& o) {
  char key[160];
  std::snprintf(key, sizeof(key), "sift %d %d %.17g %.17g %.17g", o.max_features, o.octave_layers,
                o.contrast_threshold, o.edge_threshold, o.sigma);
  return std::static_pointer_cast<const SiftFeatures>(scene.cache->GetOrCompute(key, [&] {
    auto f = std::make_shared<SiftFeatures>();
    DetectSift(scene.gray, o, &f->keypoints, &f->descriptors);
    return std::shared_ptr<const void>(f);
  }));
}

std::shared_ptr<const RidgeData> KeypointRidge::Extract(const FusedScene& scene) const {
  const auto f = SceneSift(scene, options_.sift);
  return std::make_shared<KeypointRidgeData>(f->keypoints, f->descriptors, options_.kdtree);
}

std::shared_ptr<const std::vector<Neighbours2>> KeypointRidge::Forward(const KeypointRidgeData& input,
                                                                       const KeypointRidgeData& map) const {
  const auto query = [&] {
    const auto in = input.payload(), mp = map.payload();
    if (options_.brute_force &&
        ExactKnn2MatchesTree(mp->kdtree.eps, in->whole_bytes, mp->whole_bytes, in->descriptors.cols)) {
      return std::make_shared<const std::vector<Neighbours2>>(ExactKnn2(in->descriptors, mp->descriptors));
    }
    return std::make_shared<const std::vector<Neighbours2>>(mp->Index().Knn2(in->descriptors));
  };
  if (options_.match_cache_mb <= 0) return query();
  const MemoKey key{map.uid(), input.uid()};
  if (auto hit = MatchMemo().Find(key)) return hit;
  auto value = query();
  MatchMemo().Insert(key, value, value->size() * sizeof(Neighbours2) + kMemoOverhead,
                     static_cast<size_t>(options_.match_cache_mb) << 20);
  return value;
}

KeypointMatchCounts KeypointRidge::Match(const KeypointRidgeData& input, const KeypointRidgeData& map) const {
  // For every input keypoint, its nearest neighbour in the map's tree (§4.1.1).
  KeypointMatchCounts c;
  const auto forward = Forward(input, map);
  const std::vector<Neighbours2>& nn = *forward;
  const auto in = input.payload(), mp = map.payload();
  for (size_t i = 0; i < nn.size(); ++i) {
    if (!PassesRatioTest(nn[i], options_.ratio)) continue;
    ++c.total;
    const double d = AngleDifferenceDeg(in->keypoints[i].angle, mp->keypoints[nn[i].first].angle);
    if (d <= options_.orientation_tolerance_deg) ++c.good;
  }
  return c;
}

std::vector<KeypointMatch> KeypointRidge::MutualMatches(const KeypointRidgeData& input, const KeypointRidgeData& map) const {
  // Forward: each input keypoint's nearest map neighbour, ratio-tested (§4.1.1).
  const auto forward_memo = Forward(input, map);
  const std::vector<Neighbours2>& forward = *forward_memo;
  std::vector<int> candidates;  // map keypoints some input keypoint chose, in first-chosen order
  const auto mp = map.payload();
  std::vector<int> slot(mp->keypoints.size(), -1);
  for (size_t i = 0; i < forward.size(); ++i) {
    if (!PassesRatioTest(forward[i], options_.ratio)) continue;
    const int j = forward[i].first;
    if (slot[j] < 0) {
      slot[j] = static_cast<int>(candidates.size());
      candidates.push_back(j);
    }
  }
  if (candidates.empty()) return {};
  // Backward: the chosen map keypoints' nearest neighbours among the input's (each queried once).
  cv::Mat queries(static_cast<int>(candidates.size()), mp->descriptors.cols, CV_32F);
  for (size_t k = 0; k < candidates.size(); ++k)
    mp->descriptors.row(candidates[k]).copyTo(queries.row(static_cast<int>(k)));
  const auto in = input.payload();
  std::vector<Neighbours2> backward;
  if (options_.brute_force && ExactKnn2MatchesTree(in->kdtree.eps, mp->whole_bytes, in->whole_bytes, queries.cols)) {
    // By brute force (ExactKnn2: the exact tree's distances). Here the nearest's index decides,
    // so at a tie, where the tree may keep another of the tied rows, the tree answers: the
    // result is the tree's exactly.
    backward = ExactKnn2(queries, in->descriptors);
    for (size_t k = 0; k < backward.size(); ++k) {
      if (backward[k].second >= 0 && backward[k].dist1_sq == backward[k].dist2_sq) {
        backward[k] = in->Index().Knn2(queries.row(static_cast<int>(k))).at(0);
      }
    }
  } else {
    backward = in->Index().Knn2(queries);
  }
  std::vector<KeypointMatch> out;
  for (size_t i = 0; i < forward.size(); ++i) {
    if (!PassesRatioTest(forward[i], options_.ratio)) continue;
    const int j = forward[i].first;
    if (backward[slot[j]].first == static_cast<int>(i)) out.push_back({static_cast<int>(i), j});
  }
  return out;
}

int KeypointRidge::VerifiedInliers(const KeypointRidgeData& input, const KeypointRidgeData& map,
                                   const std::vector<KeypointMatch>& matches, const ViewLayout& input_views,
                                   const ViewLayout& map_views, const ViewOrder& order) const {
  // Views of different counts cannot be paired: each side is then one view.
  const bool paired = input_views.count() == map_views.count() && static_cast<int>(order.size()) == map_views.count();
  const ViewLayout one;
  const ViewLayout& iv = paired ? input_views : one;
  const ViewLayout& mv = paired ? map_views : one;
  const int views = paired ? map_views.count() : 1;
  // The matches of each view pair (map view p, input view order[p]), in view coordinates.
  std::vector<std::vector<cv::Point2f>> src(views), dst(views);
  const auto in = input.payload(), mp = map.payload();
  for (const KeypointMatch& m : matches) {
    const cv::Point2f a = in->keypoints[m.input].pt, b = mp->keypoints[m.map].pt;
    const int vi = iv.ViewAt(a.x), p = mv.ViewAt(b.x);
    if (paired && order[p] != vi) continue;
    src[p].emplace_back(a.x - static_cast<float>(iv.Offset(vi)), a.y);
    dst[p].emplace_back(b.x - static_cast<float>(mv.Offset(p)), b.y);
  }
  // A homography per pair with enough matches: USAC (MSAC score, inner local optimisation) with
  // its generator state set from the options on every call, serial.
  const KeypointVerificationOptions& o = options_.verification;
  cv::UsacParams params;
  params.confidence = o.confidence;
  params.maxIterations = o.max_iterations;
  params.threshold = o.ransac_threshold_px;
  params.randomGeneratorState = o.seed;
  params.isParallel = false;
  params.sampler = cv::SAMPLING_UNIFORM;
  params.score = cv::SCORE_METHOD_MSAC;
  params.loMethod = cv::LOCAL_OPTIM_INNER_LO;
  int inliers = 0;
  for (int p = 0; p < views; ++p) {
    if (static_cast<int>(src[p].size()) < o.min_matches) continue;
    cv::Mat mask;
    try {
      const cv::Mat h = cv::findHomography(src[p], dst[p], mask, params);
      if (!h.empty() && !mask.empty()) inliers += cv::countNonZero(mask);
    } catch (const cv::Exception&) {
      // Degenerate points (e.g. all on one line): no homography, no inliers.
    }
  }
  return inliers;
}

double KeypointRidge::VerifiedSimilarity(int inliers, int input_keypoints, int map_keypoints) const {
  const double scale = std::min({static_cast<double>(input_keypoints), static_cast<double>(map_keypoints),
                                 options_.verification.inlier_saturation});
  return scale > 0 ? std::min(1.0, inliers / scale) : 0.0;
}

RidgeSimilarity KeypointRidge::Compare(const RidgeData& input, const RidgeData& map) const {
  const auto& in = static_cast<const KeypointRidgeData&>(input);
  const auto& mp = static_cast<const KeypointRidgeData&>(map);
  RidgeSimilarity s;
  if (options_.similarity == KeypointSimilarity::kVerified) {
    const int inliers = VerifiedInliers(in, mp, MutualMatches(in, mp), ViewLayout{}, ViewLayout{}, IdentityOrder(1));
    s.value = VerifiedSimilarity(inliers, in.FeatureCount(), mp.FeatureCount());
    return s;
  }
  const KeypointMatchCounts c = Match(in, mp);
  if (options_.similarity == KeypointSimilarity::kMatchCount) {
    s.value = std::min(1.0, c.total / options_.match_count_scale);
  } else {
    // Eq. 4.1: numGoodMatches / numTotalMatches; no match at all scores 0.
    s.value = c.total > 0 ? static_cast<double>(c.good) / c.total : 0.0;
  }
  return s;
}

std::shared_ptr<const RidgeData> KeypointRidge::Rearranged(const std::shared_ptr<const RidgeData>& data,
                                                           const ViewLayout& layout, const ViewOrder& order) const {
  if (!layout.known() || IsIdentity(order)) return data;
  const auto& d = static_cast<const KeypointRidgeData&>(*data);
  const auto p = d.payload();
  std::vector<cv::KeyPoint> moved = p->keypoints;
  for (cv::KeyPoint& k : moved) k.pt.x = static_cast<float>(RearrangedX(layout, order, k.pt.x));
  return std::make_shared<KeypointRidgeData>(std::move(moved), p->descriptors, options_.kdtree);
}

std::vector<RidgeSimilarity> KeypointRidge::CompareArranged(const std::shared_ptr<const RidgeData>& input,
                                                            const RidgeData& map, const RidgeComparison& how) const {
  if (options_.similarity != KeypointSimilarity::kVerified) {
    return std::vector<RidgeSimilarity>(how.orders.size(), Compare(*input, map));
  }
  const auto& in = static_cast<const KeypointRidgeData&>(*input);
  const auto& mp = static_cast<const KeypointRidgeData&>(map);
  const std::vector<KeypointMatch> matches = MutualMatches(in, mp);
  std::vector<RidgeSimilarity> out;
  for (const ViewOrder& order : how.orders) {
    RidgeSimilarity s;
    s.value = VerifiedSimilarity(VerifiedInliers(in, mp, matches, how.input_views, how.map_views, order),
                                 in.FeatureCount(), mp.FeatureCount());
    out.push_back(std::move(s));
  }
  return out;
}

std::shared_ptr<const RidgeData> KeypointRidge::Deserialize(ByteReader& in) const {
  const uint32_t n = in.U32();
  if (n > in.remaining() / 28) throw FormatError("keypoint count out of range");
  std::vector<cv::KeyPoint> kps(n);
  for (cv::KeyPoint& k : kps) {
    k.pt.x = in.FiniteF32();
    k.pt.y = in.FiniteF32();
    k.size = in.FiniteF32();
    k.angle = in.FiniteF32();
    k.response = in.FiniteF32();
    k.octave = in.I32();
    k.class_id = in.I32();
  }
  cv::Mat d = in.Mat();
  if (d.empty()) d = cv::Mat(0, 128, CV_32F);
  // Bytes (version 3, SIFT's whole values) read back as the same floats.
  if (d.type() == CV_8U) d.convertTo(d, CV_32F);
  if (d.type() != CV_32F || d.rows != static_cast<int>(n) || d.cols != 128) {
    throw FormatError("keypoint descriptors do not match the keypoints");
  }
  return std::make_shared<KeypointRidgeData>(std::move(kps), std::move(d), options_.kdtree);
}

std::shared_ptr<const RidgeData> KeypointRidge::Paged(int feature_count,
                                                      std::shared_ptr<const RidgeSource> source) const {
  return std::make_shared<KeypointRidgeData>(feature_count, std::move(source), options_.kdtree);
}

}  // namespace splintr
