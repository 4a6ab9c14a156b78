// Straight line ridge (thesis §3.6, similarity §4.1.5). Grey -> histogram equalisation ->
// Gaussian smoothing -> Canny -> probabilistic Hough. Three normalised histograms:
// orientation (30 bins over 0-180 deg), length (capped at 255 px, 115 bins) and line colour
// (hue-saturation 30x32 sampled along each line), plus the line pixel count. Similarity is
// the mean of the clamped correlations of the sub-histograms in use; the thesis left the
// length histogram out, and so do our defaults.
#pragma once

#include <opencv2/core.hpp>

#include "splintr/ridge.h"

namespace splintr {

struct LineRidgeOptions {
  // Pre-processing and detection (§3.6; the thesis gives no numbers: our choices).
  bool equalize = true;             // histogram equalisation before smoothing
  int blur_kernel = 5;              // Gaussian kernel size in px, odd, [1, 31]
  double blur_sigma = 0.0;          // Gaussian sigma in px, [0, 20]; 0 = from the kernel size
  double canny_low = 50.0;          // Canny hysteresis low threshold, [0, 1000]
  double canny_high = 150.0;        // Canny hysteresis high threshold, [canny_low, 1000]
  double hough_rho = 1.0;           // Hough distance resolution in px, > 0
  double hough_theta_deg = 1.0;     // Hough angle resolution in degrees, (0, 90]
  int hough_threshold = 50;         // Hough accumulator votes, >= 1
  double min_line_length = 30.0;    // shortest line kept in px, >= 0
  double max_line_gap = 10.0;       // largest gap joined within a line in px, >= 0
  // Histograms (§3.6).
  int orientation_bins = 30;        // over [0, 180) degrees
  int length_bins = 115;            // over [0, length_cap]
  double length_cap = 255.0;        // longer lines count as this long, px
  int hue_bins = 30;                // line colour, hue over [0, 180)
  int saturation_bins = 32;         // line colour, saturation over [0, 256)
  // Similarity (§4.1.5): which sub-histograms are averaged.
  bool use_orientation = true;
  bool use_length = false;          // "not too discriminative", left out in the thesis
  bool use_color = true;
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

class LineRidgeData : public RidgeData {
 public:
  LineRidgeData(std::vector<cv::Vec4i> lines, cv::Mat orientation, cv::Mat length, cv::Mat color,
                int line_pixel_count);
  int FeatureCount() const override { return count_; }
  void Serialize(ByteWriter& out) const override;
  void ToJson(nlohmann::json* out) const override;
  // Line and line-pixel counts, the orientation histogram and the line colour's hue marginal.
  void Describe(nlohmann::json* out) const override;

  std::vector<cv::Vec4i> lines() const;                           // x1, y1, x2, y2 in the fused image
  const cv::Mat& orientation() const { return orientation_; }     // CV_32F 1 x orientation_bins
  const cv::Mat& length() const { return length_; }               // CV_32F 1 x length_bins
  const cv::Mat& color() const { return color_; }                 // CV_32F hue x saturation
  int line_pixel_count() const { return line_pixel_count_; }

 private:
  // The segments are kept only to be serialised again and counted (the comparison uses the
  // histograms), so compactly (issue 15: a map node's resident bytes): 16-bit coordinates
  // when every one fits (any image below 32,768 pixels a side), else 32-bit. Exact either way.
  int count_ = 0;
  std::vector<int16_t> narrow_;  // 4 per segment, or empty
  std::vector<int32_t> wide_;    // 4 per segment when a coordinate does not fit 16 bits
  cv::Mat orientation_, length_, color_;
  int line_pixel_count_;
};

class LineRidge : public Ridge {
 public:
  explicit LineRidge(const LineRidgeOptions& options = {});
  const char* Name() const override { return "lines"; }
  const char* ReportName() const override { return "lines"; }
  std::shared_ptr<const RidgeData> Extract(const FusedScene& scene) const override;
  RidgeSimilarity Compare(const RidgeData& input, const RidgeData& map) const override;
  std::shared_ptr<const RidgeData> Deserialize(ByteReader& in) const override;
  void DescribeOptions(common::OptionsVisitor& v) const override;

  // The histograms of a given set of lines over a BGR image (exposed for tests).
  std::shared_ptr<const LineRidgeData> Histograms(const cv::Mat& bgr, std::vector<cv::Vec4i> lines) const;
  // Line detection alone.
  std::vector<cv::Vec4i> DetectLines(const cv::Mat& gray) const;

 private:
  LineRidgeOptions options_;
};

}  // namespace splintr
