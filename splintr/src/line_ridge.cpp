#include "splintr/line_ridge.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "common/errors.h"
#include "describe.h"
#include "splintr/bytes.h"
#include "splintr/color_ridge.h"
#include "splintr/scene.h"

namespace splintr {

void LineRidgeOptions::Visit(common::OptionsVisitor& v) {
  v.Field("equalize", &equalize, "histogram equalisation before smoothing (thesis 3.6)");
  v.Field("blur_kernel", &blur_kernel, "Gaussian kernel size in px, odd, [1, 31]");
  v.Field("blur_sigma", &blur_sigma, "Gaussian sigma in px, [0, 20]; 0 = from the kernel size");
  v.Field("canny_low", &canny_low, "Canny low threshold, [0, 1000]");
  v.Field("canny_high", &canny_high, "Canny high threshold, [canny_low, 1000]");
  v.Field("hough_rho", &hough_rho, "Hough distance resolution in px, > 0");
  v.Field("hough_theta_deg", &hough_theta_deg, "Hough angle resolution in degrees, (0, 90]");
  v.Field("hough_threshold", &hough_threshold, "Hough accumulator votes, >= 1");
  v.Field("min_line_length", &min_line_length, "shortest line kept in px, >= 0");
  v.Field("max_line_gap", &max_line_gap, "largest gap joined within one line in px, >= 0");
  v.Field("orientation_bins", &orientation_bins, "orientation bins over [0, 180) deg (thesis 3.6: 30)");
  v.Field("length_bins", &length_bins, "length bins over [0, length_cap] (thesis 3.6: 115)");
  v.Field("length_cap", &length_cap, "lengths above this count as this, px (thesis 3.6: 255)");
  v.Field("hue_bins", &hue_bins, "line colour hue bins (thesis 3.6: 30)");
  v.Field("saturation_bins", &saturation_bins, "line colour saturation bins (thesis 3.6: 32)");
  v.Field("use_orientation", &use_orientation, "average the orientation histogram's correlation");
  v.Field("use_length", &use_length, "average the length histogram's correlation (thesis: off)");
  v.Field("use_color", &use_color, "average the line colour histogram's correlation");
}

std::string LineRidgeOptions::Validate() const {
  if (blur_kernel % 2 == 0) return "blur_kernel = " + std::to_string(blur_kernel) + ": must be odd";
  for (const std::string& m :
       {common::CheckRange("blur_kernel", blur_kernel, 1, 31), common::CheckRange("blur_sigma", blur_sigma, 0, 20),
        common::CheckRange("canny_low", canny_low, 0, 1000), common::CheckRange("canny_high", canny_high, canny_low, 1000),
        common::CheckPositive("hough_rho", hough_rho), common::CheckRange("hough_theta_deg", hough_theta_deg, 1e-6, 90),
        common::CheckMin("hough_threshold", hough_threshold, 1), common::CheckRange("min_line_length", min_line_length, 0, 1e6),
        common::CheckRange("max_line_gap", max_line_gap, 0, 1e6), common::CheckRange("orientation_bins", orientation_bins, 2, 360),
        common::CheckRange("length_bins", length_bins, 2, 1000), common::CheckPositive("length_cap", length_cap),
        common::CheckRange("hue_bins", hue_bins, 2, 180), common::CheckRange("saturation_bins", saturation_bins, 2, 256)}) {
    if (!m.empty()) return m;
  }
  if (!use_orientation && !use_length && !use_color) return "use_orientation, use_length, use_color: at least one must be true";
  return "";
}

LineRidgeData::LineRidgeData(std::vector<cv::Vec4i> lines, cv::Mat orientation, cv::Mat length, cv::Mat color,
                             int line_pixel_count)
    : count_(static_cast<int>(lines.size())),
      orientation_(std::move(orientation)),
      length_(std::move(length)),
      color_(std::move(color)),
      line_pixel_count_(line_pixel_count) {
  const bool fits = std::all_of(lines.begin(), lines.end(), [](const cv::Vec4i& l) {
    for (int k = 0; k < 4; ++k) {
      if (l[k] < std::numeric_limits<int16_t>::min() || l[k] > std::numeric_limits<int16_t>::max()) return false;
    }
    return true;
  });
  if (fits) {
    narrow_.reserve(lines.size() * 4);
    for (const cv::Vec4i& l : lines) {
      for (int k = 0; k < 4; ++k) narrow_.push_back(static_cast<int16_t>(l[k]));
    }
  } else {
    wide_.reserve(lines.size() * 4);
    for (const cv::Vec4i& l : lines) {
      for (int k = 0; k < 4; ++k) wide_.push_back(l[k]);
    }
  }
}

std::vector<cv::Vec4i> LineRidgeData::lines() const {
  std::vector<cv::Vec4i> out(static_cast<size_t>(count_));
  for (size_t i = 0; i < out.size(); ++i) {
    for (int k = 0; k < 4; ++k) out[i][k] = wide_.empty() ? narrow_[4 * i + k] : wide_[4 * i + k];
  }
  return out;
}

void LineRidgeData::Serialize(ByteWriter& out) const {
  out.U32(static_cast<uint32_t>(count_));
  for (size_t i = 0; i < 4 * static_cast<size_t>(count_); ++i) out.I32(wide_.empty() ? narrow_[i] : wide_[i]);
  out.Mat(orientation_);
  out.Mat(length_);
  out.Mat(color_);
  out.I32(line_pixel_count_);
}

void LineRidgeData::ToJson(nlohmann::json* out) const {
  (*out)["line_count"] = count_;
  (*out)["line_pixel_count"] = line_pixel_count_;
}

void LineRidgeData::Describe(nlohmann::json* out) const {
  nlohmann::json parts = nlohmann::json::array({internal::BarsPart("orientation (0–180°)", internal::Elements(orientation_))});
  if (!color_.empty()) {
    parts.push_back(internal::BarsPart("line colour hue", internal::RowSums(color_), internal::HueColors(color_.rows)));
  }
  internal::SetDescription(out,
                           std::to_string(count_) + " lines, " + std::to_string(line_pixel_count_) + " line pixels",
                           count_ == 0, std::move(parts));
}

LineRidge::LineRidge(const LineRidgeOptions& options) : options_(options) {}

void LineRidge::DescribeOptions(common::OptionsVisitor& v) const {
  LineRidgeOptions copy = options_;
  copy.Visit(v);
}

std::vector<cv::Vec4i> LineRidge::DetectLines(const cv::Mat& gray) const {
  // HoughLinesP walks each line in 16.16 fixed point (a coordinate << 16 in an int): from
  // 32768 px on it overflows and reads outside the image (a 40000 px wide scene crashed). Fuse
  // refuses such scenes (images.max_fused_width, images.max_side); this guards other callers.
  constexpr int kHoughMaxSide = 32767;
  if (gray.cols > kHoughMaxSide || gray.rows > kHoughMaxSide) {
    throw common::InputError("<scene>", "images.max_fused_width", std::to_string(gray.cols) + "x" + std::to_string(gray.rows),
                             "too large for the line ridge (HoughLinesP handles at most 32767 px a side)");
  }
  // grey -> equalise -> smooth -> Canny -> probabilistic Hough (§3.6).
  // Never in place: `gray` belongs to the scene and the other ridges read it after us.
  cv::Mat g;
  if (options_.equalize) {
    cv::equalizeHist(gray, g);
  } else {
    g = gray.clone();
  }
  cv::GaussianBlur(g, g, cv::Size(options_.blur_kernel, options_.blur_kernel), options_.blur_sigma);
  cv::Mat edges;
  cv::Canny(g, edges, options_.canny_low, options_.canny_high, 3);
  std::vector<cv::Vec4i> lines;
  cv::HoughLinesP(edges, lines, options_.hough_rho, options_.hough_theta_deg * CV_PI / 180.0,
                  options_.hough_threshold, options_.min_line_length, options_.max_line_gap);
  return lines;
}

std::shared_ptr<const LineRidgeData> LineRidge::Histograms(const cv::Mat& bgr, std::vector<cv::Vec4i> lines) const {
  const LineRidgeOptions& o = options_;
  cv::Mat ori = cv::Mat::zeros(1, o.orientation_bins, CV_32F);
  cv::Mat len = cv::Mat::zeros(1, o.length_bins, CV_32F);
  cv::Mat col = cv::Mat::zeros(o.hue_bins, o.saturation_bins, CV_32F);
  cv::Mat hsv;
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  int pixels = 0;
  for (const cv::Vec4i& l : lines) {
    // Orientation in [0, 180) and capped length of each line.
    const double dx = l[2] - l[0], dy = l[3] - l[1];
    double angle = std::atan2(dy, dx) * 180.0 / CV_PI;
    angle = std::fmod(angle + 360.0, 180.0);
    const int ob = std::min(o.orientation_bins - 1, static_cast<int>(angle / 180.0 * o.orientation_bins));
    ori.at<float>(0, ob) += 1.f;
    const double length = std::min(std::hypot(dx, dy), o.length_cap);
    const int lb = std::min(o.length_bins - 1, static_cast<int>(length / o.length_cap * o.length_bins));
    len.at<float>(0, lb) += 1.f;
    // Hue and saturation sampled along the line.
    cv::LineIterator it(hsv, cv::Point(l[0], l[1]), cv::Point(l[2], l[3]), 8);
    for (int i = 0; i < it.count; ++i, ++it) {
      const cv::Vec3b p = hsv.at<cv::Vec3b>(it.pos());
      const int hb = std::min(o.hue_bins - 1, p[0] * o.hue_bins / 180);
      const int sb = std::min(o.saturation_bins - 1, p[1] * o.saturation_bins / 256);
      col.at<float>(hb, sb) += 1.f;
      ++pixels;
    }
  }
  // Normalise each histogram to unit sum.
  for (cv::Mat* h : {&ori, &len, &col}) {
    const double s = cv::sum(*h)[0];
    if (s > 0) *h /= s;
  }
  return std::make_shared<LineRidgeData>(std::move(lines), ori, len, col, pixels);
}

std::shared_ptr<const RidgeData> LineRidge::Extract(const FusedScene& scene) const {
  return Histograms(scene.bgr, DetectLines(scene.gray));
}

RidgeSimilarity LineRidge::Compare(const RidgeData& input, const RidgeData& map) const {
  const auto& a = static_cast<const LineRidgeData&>(input);
  const auto& b = static_cast<const LineRidgeData&>(map);
  // Eq. 4.5's lines term: the mean of the clamped correlations in use (§4.1.5).
  RidgeSimilarity s;
  if (options_.use_orientation) s.parts.emplace_back("ori", ClampedCorrelation(a.orientation(), b.orientation()));
  if (options_.use_length) s.parts.emplace_back("len", ClampedCorrelation(a.length(), b.length()));
  if (options_.use_color) s.parts.emplace_back("color", ClampedCorrelation(a.color(), b.color()));
  double sum = 0;
  for (const auto& p : s.parts) sum += p.second;
  s.value = s.parts.empty() ? 0.0 : sum / s.parts.size();
  return s;
}

std::shared_ptr<const RidgeData> LineRidge::Deserialize(ByteReader& in) const {
  const uint32_t n = in.U32();
  if (n > in.remaining() / 16) throw FormatError("line count out of range");
  std::vector<cv::Vec4i> lines(n);
  for (cv::Vec4i& l : lines) {
    for (int k = 0; k < 4; ++k) l[k] = in.I32();
  }
  cv::Mat ori = in.Mat(), len = in.Mat(), col = in.Mat();
  const int pixels = in.I32();
  const LineRidgeOptions& o = options_;
  if (ori.type() != CV_32F || ori.cols != o.orientation_bins || len.type() != CV_32F ||
      len.cols != o.length_bins || col.type() != CV_32F || col.rows != o.hue_bins ||
      col.cols != o.saturation_bins || pixels < 0) {
    throw FormatError("line histograms do not match the configured bins");
  }
  return std::make_shared<LineRidgeData>(std::move(lines), ori, len, col, pixels);
}

}  // namespace splintr
