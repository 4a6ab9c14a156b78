#include "splintr/color_ridge.h"

#include <algorithm>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "describe.h"
#include "splintr/bytes.h"
#include "splintr/scene.h"

namespace splintr {

void ColorRidgeOptions::Visit(common::OptionsVisitor& v) {
  v.Field("hue_bins", &hue_bins, "hue bins over [0, 180), [2, 180] (thesis 3.5: 30)");
  v.Field("saturation_bins", &saturation_bins, "saturation bins over [0, 256), [2, 256] (thesis 3.5: 32)");
}

std::string ColorRidgeOptions::Validate() const {
  std::string m = common::CheckRange("hue_bins", hue_bins, 2, 180);
  return m.empty() ? common::CheckRange("saturation_bins", saturation_bins, 2, 256) : m;
}

double ClampedCorrelation(const cv::Mat& a, const cv::Mat& b) {
  CV_Assert(a.size == b.size && a.type() == b.type());
  const double c = cv::compareHist(a, b, cv::HISTCMP_CORREL);
  return std::clamp(c, 0.0, 1.0);
}

cv::Mat HueSaturationHistogram(const cv::Mat& hsv, const cv::Mat& mask, int hue_bins, int sat_bins) {
  const int channels[] = {0, 1};
  const int sizes[] = {hue_bins, sat_bins};
  const float hue_range[] = {0.f, 180.f};
  const float sat_range[] = {0.f, 256.f};
  const float* ranges[] = {hue_range, sat_range};
  cv::Mat hist;
  cv::calcHist(&hsv, 1, channels, mask, hist, 2, sizes, ranges, true, false);
  const double sum = cv::sum(hist)[0];
  if (sum > 0) hist /= sum;
  return hist;
}

ColorRidgeData::ColorRidgeData(cv::Mat histogram, int pixel_count)
    : histogram_(std::move(histogram)), pixel_count_(pixel_count) {}

RetrievalKeys ColorRidgeData::Keys() const {
  RetrievalKeys k;
  const cv::Mat h = histogram_.isContinuous() ? histogram_ : histogram_.clone();
  k.histogram.assign(h.ptr<float>(), h.ptr<float>() + h.total());
  return k;
}

void ColorRidgeData::Serialize(ByteWriter& out) const {
  out.I32(pixel_count_);
  out.Mat(histogram_);
}

void ColorRidgeData::ToJson(nlohmann::json* out) const {
  (*out)["color_bins"] = {histogram_.rows, histogram_.cols};
}

void ColorRidgeData::Describe(nlohmann::json* out) const {
  const cv::Mat& h = histogram_;
  internal::SetDescription(
      out,
      std::to_string(pixel_count_) + " pixels, " + std::to_string(h.rows) + "×" + std::to_string(h.cols) +
          " hue–saturation bins",
      pixel_count_ == 0,
      nlohmann::json::array({internal::BarsPart("hue", internal::RowSums(h), internal::HueColors(h.rows)),
       internal::BarsPart("saturation", internal::ColSums(h), internal::SaturationColors(h.cols))}));
}

ColorRidge::ColorRidge(const ColorRidgeOptions& options) : options_(options) {}

void ColorRidge::DescribeOptions(common::OptionsVisitor& v) const {
  ColorRidgeOptions copy = options_;
  copy.Visit(v);
}

std::shared_ptr<const RidgeData> ColorRidge::Extract(const FusedScene& scene) const {
  cv::Mat hsv;
  cv::cvtColor(scene.bgr, hsv, cv::COLOR_BGR2HSV);
  cv::Mat hist = HueSaturationHistogram(hsv, cv::Mat(), options_.hue_bins, options_.saturation_bins);
  return std::make_shared<ColorRidgeData>(std::move(hist), static_cast<int>(scene.bgr.total()));
}

RidgeSimilarity ColorRidge::Compare(const RidgeData& input, const RidgeData& map) const {
  const auto& a = static_cast<const ColorRidgeData&>(input);
  const auto& b = static_cast<const ColorRidgeData&>(map);
  RidgeSimilarity s;
  s.value = ClampedCorrelation(a.histogram(), b.histogram());
  return s;
}

std::shared_ptr<const RidgeData> ColorRidge::Deserialize(ByteReader& in) const {
  const int pixels = in.I32();
  cv::Mat hist = in.Mat();
  if (pixels < 0 || hist.type() != CV_32F || hist.rows != options_.hue_bins || hist.cols != options_.saturation_bins) {
    throw FormatError("colour histogram shape does not match the configured bins");
  }
  return std::make_shared<ColorRidgeData>(std::move(hist), pixels);
}

}  // namespace splintr
