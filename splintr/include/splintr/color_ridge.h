// Colour histogram ridge (thesis §3.5, similarity §4.1.4): a 2-D hue-saturation histogram
// of the HSV image, 30 hue x 32 saturation bins, normalised. Similarity is OpenCV's
// correlation (eq. 4.4, HISTCMP_CORREL) clamped to [0, 1]. Always takes part (§4.1.7).
#pragma once

#include <opencv2/core.hpp>

#include "splintr/ridge.h"

namespace splintr {

struct ColorRidgeOptions {
  int hue_bins = 30;         // §3.5: 30 hue bins over OpenCV's hue range [0, 180); [2, 180]
  int saturation_bins = 32;  // §3.5: 32 saturation bins over [0, 256); [2, 256]
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

class ColorRidgeData : public RidgeData {
 public:
  ColorRidgeData(cv::Mat histogram, int pixel_count);
  int FeatureCount() const override { return pixel_count_; }
  void Serialize(ByteWriter& out) const override;
  void ToJson(nlohmann::json* out) const override;
  // The pixel count and the histogram's hue and saturation marginals, in their colours.
  void Describe(nlohmann::json* out) const override;
  const cv::Mat& histogram() const { return histogram_; }  // CV_32F hue_bins x saturation_bins, sums to 1
  // The histogram, row-major (compared by eq. 4.4's correlation).
  RetrievalKeys Keys() const override;

 private:
  cv::Mat histogram_;
  int pixel_count_;
};

class ColorRidge : public Ridge {
 public:
  explicit ColorRidge(const ColorRidgeOptions& options = {});
  const char* Name() const override { return "color"; }
  const char* ReportName() const override { return "colorhist"; }
  bool AlwaysIncluded() const override { return true; }
  std::shared_ptr<const RidgeData> Extract(const FusedScene& scene) const override;
  RidgeSimilarity Compare(const RidgeData& input, const RidgeData& map) const override;
  std::shared_ptr<const RidgeData> Deserialize(ByteReader& in) const override;
  void DescribeOptions(common::OptionsVisitor& v) const override;

 private:
  ColorRidgeOptions options_;
};

// Eq. 4.4: correlation of two histograms of the same shape, clamped to [0, 1] (§4.1.4).
double ClampedCorrelation(const cv::Mat& a, const cv::Mat& b);

// Hue-saturation histogram of the BGR pixels under `mask` (may be empty), L1-normalised.
cv::Mat HueSaturationHistogram(const cv::Mat& hsv, const cv::Mat& mask, int hue_bins, int sat_bins);

}  // namespace splintr
