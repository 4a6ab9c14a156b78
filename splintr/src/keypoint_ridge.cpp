#include "splintr/keypoint_ridge.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>
#include <opencv2/features2d.hpp>

#include "describe.h"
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

void KeypointRidgeOptions::Visit(common::OptionsVisitor& v) {
  v.Section("sift", "SIFT detector (thesis 3.2.2)", [this](common::OptionsVisitor& s) { sift.Visit(s); });
  v.Field("ratio", &ratio, "nearest/second-nearest distance ratio, (0, 1] (thesis 4.1.1 via Hess: 0.7)");
  v.Field("orientation_tolerance_deg", &orientation_tolerance_deg,
          "a match is good when keypoint orientations differ by at most this, degrees [0, 180]");
  common::VisitEnum(v, "similarity", &similarity, {"good_ratio", "match_count"},
                    "good_ratio: good / ratio-test matches (thesis eq. 4.1); match_count: "
                    "min(1, ratio-test matches / match_count_scale) (thesis Fig. 4.8)");
  v.Field("match_count_scale", &match_count_scale, "match_count: matches that score 1, (0, 100000]");
  v.Section("kdtree", "FLANN k-d tree of the descriptors", [this](common::OptionsVisitor& s) { kdtree.Visit(s); });
}

std::string KeypointRidgeOptions::Validate() const {
  for (const std::string& m : {sift.Validate(),
                               common::CheckRange("ratio", ratio, 1e-9, 1.0),
                               common::CheckRange("orientation_tolerance_deg", orientation_tolerance_deg, 0, 180),
                               common::CheckRange("match_count_scale", match_count_scale, 1e-9, 100000),
                               kdtree.Validate().empty() ? "" : "kdtree." + kdtree.Validate()}) {
    if (!m.empty()) return m;
  }
  return "";
}

double AngleDifferenceDeg(double a, double b) {
  double d = std::fmod(std::fabs(a - b), 360.0);
  return d > 180.0 ? 360.0 - d : d;
}

// ---- Data -------------------------------------------------------------------------------
KeypointRidgeData::KeypointRidgeData(std::vector<cv::KeyPoint> keypoints, cv::Mat descriptors,
                                     KdTreeOptions kdtree)
    : keypoints_(std::move(keypoints)), descriptors_(std::move(descriptors)), kdtree_(kdtree) {
  if (descriptors_.empty()) descriptors_ = cv::Mat(0, 128, CV_32F);
  CV_Assert(descriptors_.type() == CV_32F && descriptors_.rows == static_cast<int>(keypoints_.size()));
}

const DescriptorIndex& KeypointRidgeData::Index() const {
  std::call_once(index_once_, [this] { index_ = std::make_unique<DescriptorIndex>(descriptors_, kdtree_); });
  return *index_;
}

void KeypointRidgeData::Serialize(ByteWriter& out) const {
  out.U32(static_cast<uint32_t>(keypoints_.size()));
  for (const cv::KeyPoint& k : keypoints_) {
    out.F32(k.pt.x);
    out.F32(k.pt.y);
    out.F32(k.size);
    out.F32(k.angle);
    out.F32(k.response);
    out.I32(k.octave);
    out.I32(k.class_id);
  }
  out.Mat(descriptors_);
}

void KeypointRidgeData::ToJson(nlohmann::json* out) const {
  (*out)["keypoint_count"] = keypoints_.size();
}

void KeypointRidgeData::Describe(nlohmann::json* out) const {
  nlohmann::json parts = nlohmann::json::array();
  if (!keypoints_.empty()) {
    std::vector<double> orientation(12, 0.0);
    for (const cv::KeyPoint& k : keypoints_) {
      const double a = std::fmod(std::fmod(k.angle, 360.0) + 360.0, 360.0);
      orientation[std::min<size_t>(11, static_cast<size_t>(a / 30.0))] += 1;
    }
    parts.push_back(internal::BarsPart("orientations (0–360°, 30° bins)", orientation));
  }
  internal::SetDescription(out, std::to_string(keypoints_.size()) + " SIFT keypoints", keypoints_.empty(),
                           std::move(parts));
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

KeypointMatchCounts KeypointRidge::Match(const KeypointRidgeData& input, const KeypointRidgeData& map) const {
  // For every input keypoint, its nearest neighbour in the map's tree (§4.1.1).
  KeypointMatchCounts c;
  const std::vector<Neighbours2> nn = map.Index().Knn2(input.descriptors());
  for (size_t i = 0; i < nn.size(); ++i) {
    if (!PassesRatioTest(nn[i], options_.ratio)) continue;
    ++c.total;
    const double d = AngleDifferenceDeg(input.keypoints()[i].angle, map.keypoints()[nn[i].first].angle);
    if (d <= options_.orientation_tolerance_deg) ++c.good;
  }
  return c;
}

RidgeSimilarity KeypointRidge::Compare(const RidgeData& input, const RidgeData& map) const {
  const KeypointMatchCounts c =
      Match(static_cast<const KeypointRidgeData&>(input), static_cast<const KeypointRidgeData&>(map));
  RidgeSimilarity s;
  if (options_.similarity == KeypointSimilarity::kMatchCount) {
    s.value = std::min(1.0, c.total / options_.match_count_scale);
  } else {
    // Eq. 4.1: numGoodMatches / numTotalMatches; no match at all scores 0.
    s.value = c.total > 0 ? static_cast<double>(c.good) / c.total : 0.0;
  }
  return s;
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
  if (d.type() != CV_32F || d.rows != static_cast<int>(n) || d.cols != 128) {
    throw FormatError("keypoint descriptors do not match the keypoints");
  }
  return std::make_shared<KeypointRidgeData>(std::move(kps), std::move(d), options_.kdtree);
}

}  // namespace splintr
