#include "splintr/text/detector.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace splintr::text {

// ---- Options ----------------------------------------------------------------------------
void TextDetectorOptions::Visit(common::OptionsVisitor& v) {
  v.Field("pyramid_levels", &pyramid_levels, "Gaussian pyramid levels incl. the image, [1, 6] (Samarabandu & Liu)");
  v.Field("vertical_weight", &vertical_weight, "weight of the 90 degree edge map (others 1), [0, 10]");
  v.Field("variety_window", &variety_window, "odd window in px counting edge directions present, [3, 31]");
  v.Field("edge_floor", &edge_floor, "a direction counts as present above this response, grey levels, >= 0");
  v.Field("min_feature", &min_feature, "feature-map threshold never below this, grey levels, >= 0");
  v.Field("median_factor", &median_factor, "feature-map threshold never below this x the median, >= 0");
  v.Field("min_edge_px", &min_edge_px, "drop thresholded specks under this many px before clustering, [0, 10000]");
  v.Field("dilation", &dilation, "feature clustering dilation, square px, [1, 31] (Samarabandu & Liu: 7)");
  v.Field("closing", &closing, "closing after the dilation, square px, 0 = none, [0, 31] (thesis 3.4.1: 3)");
  v.Field("min_blob_area", &min_blob_area, "drop blobs under this many low-res px, [0, 1000000]");
  v.Field("min_blob_height", &min_blob_height, "drop blobs lower than this, low-res px, [1, 1000]");
  v.Field("max_height_to_width", &max_height_to_width, "drop blobs taller than this x their width, > 0");
  v.Field("max_blob_fraction", &max_blob_fraction,
          "drop blobs larger than this fraction of one view (wall texture), (0, 1] (thesis 3.4.1: 1/3)");
  v.Field("scales", &scales,
          "ours (issue 17; thesis: 1): also detect on the image halved scales-1 times, so large letters are found, [1, 4]");
  v.Field("keep_large_blobs", &keep_large_blobs,
          "ours (issue 17; thesis: false): keep blobs above max_blob_fraction as text blocks (a page filling the view)");
}

std::string TextDetectorOptions::Validate() const {
  for (const std::string& m : {common::CheckRange("pyramid_levels", pyramid_levels, 1, 6),
                               common::CheckRange("vertical_weight", vertical_weight, 0, 10),
                               common::CheckRange("variety_window", variety_window, 3, 31),
                               variety_window % 2 == 1 ? "" : "variety_window = " + std::to_string(variety_window) + ": must be odd",
                               common::CheckRange("edge_floor", edge_floor, 0, 1e6),
                               common::CheckRange("min_feature", min_feature, 0, 1e6),
                               common::CheckRange("median_factor", median_factor, 0, 1e3),
                               common::CheckRange("min_edge_px", min_edge_px, 0, 10000),
                               common::CheckRange("dilation", dilation, 1, 31),
                               common::CheckRange("closing", closing, 0, 31),
                               common::CheckRange("min_blob_area", min_blob_area, 0, 1e6),
                               common::CheckRange("min_blob_height", min_blob_height, 1, 1000),
                               common::CheckPositive("max_height_to_width", max_height_to_width),
                               common::CheckRange("max_blob_fraction", max_blob_fraction, 1e-9, 1.0),
                               common::CheckRange("scales", scales, 1, 4)}) {
    if (!m.empty()) return m;
  }
  return "";
}

// ---- Detection --------------------------------------------------------------------------
namespace {

// The compass line operators at 0, 45, 90 and 135 degrees.
std::array<cv::Mat, 4> CompassKernels() {
  return {(cv::Mat_<float>(3, 3) << -1, -1, -1, 2, 2, 2, -1, -1, -1),
          (cv::Mat_<float>(3, 3) << -1, -1, 2, -1, 2, -1, 2, -1, -1),
          (cv::Mat_<float>(3, 3) << -1, 2, -1, -1, 2, -1, -1, 2, -1),
          (cv::Mat_<float>(3, 3) << 2, -1, -1, -1, 2, -1, -1, -1, 2)};
}

// Median of a non-negative CV_32F map, from a 1024-bin histogram up to `hi`.
double MedianOfFloat(const cv::Mat& f, double hi) {
  if (hi <= 0) return 0;
  std::vector<int> hist(1024, 0);
  const double k = 1023.0 / hi;
  for (int y = 0; y < f.rows; ++y) {
    const float* p = f.ptr<float>(y);
    for (int x = 0; x < f.cols; ++x) ++hist[std::min(1023, static_cast<int>(p[x] * k))];
  }
  const size_t half = f.total() / 2;
  size_t acc = 0;
  for (int b = 0; b < 1024; ++b) {
    acc += hist[b];
    if (acc > half) return (b + 0.5) / k;
  }
  return hi;
}

// Otsu threshold of the values of a CV_32F map, computed on a 256-bin histogram up to `hi`.
double OtsuOfFloat(const cv::Mat& f, double hi) {
  if (hi <= 0) return 0;
  cv::Mat u8;
  f.convertTo(u8, CV_8U, 255.0 / hi);
  cv::Mat dummy;
  const double t = cv::threshold(u8, dummy, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  return t * hi / 255.0;
}

// Blob orientation from second-order central moments: 0.5 atan2(2 mu11, mu20 - mu02).
void Orient(TextDetection* det) {
  TextDetection& out = *det;
  for (size_t b = 0; b < out.blobs.size(); ++b) {
    const cv::Rect& box = out.blobs[b].box;
    const cv::Mat m = out.labels(box) == static_cast<int>(b) + 1;
    const cv::Moments mo = cv::moments(m, true);
    out.blobs[b].orientation_deg = 0.5 * std::atan2(2 * mo.mu11, mo.mu20 - mo.mu02) * 180.0 / CV_PI;
  }
}

// The thesis's detection at one scale (every step of the header's outline).
TextDetection DetectOneScale(const cv::Mat& gray, const TextDetectorOptions& o, double view_area) {
  CV_Assert(gray.type() == CV_8UC1 && !gray.empty());
  const cv::Size size = gray.size();

  // Directional edge magnitudes summed over the pyramid levels, per direction.
  const std::array<cv::Mat, 4> kernels = CompassKernels();
  std::array<cv::Mat, 4> edges;
  for (cv::Mat& e : edges) e = cv::Mat::zeros(size, CV_32F);
  cv::Mat level;
  gray.convertTo(level, CV_32F);
  for (int l = 0; l < o.pyramid_levels; ++l) {
    if (l > 0) {
      if (level.cols < 8 || level.rows < 8) break;
      cv::pyrDown(level, level);
    }
    for (int d = 0; d < 4; ++d) {
      cv::Mat r;
      cv::filter2D(level, r, CV_32F, kernels[d]);
      r = cv::abs(r);
      if (l > 0) cv::resize(r, r, size, 0, 0, cv::INTER_LINEAR);
      edges[d] += r / static_cast<float>(o.pyramid_levels);
    }
  }

  // Orientation variety: directions present within the window, 0..4, as a weight in [0, 1].
  cv::Mat variety = cv::Mat::zeros(size, CV_32F);
  const cv::Mat window = cv::getStructuringElement(cv::MORPH_RECT, {o.variety_window, o.variety_window});
  for (int d = 0; d < 4; ++d) {
    cv::Mat present = edges[d] > o.edge_floor, spread;
    cv::dilate(present, spread, window);
    cv::Mat f;
    spread.convertTo(f, CV_32F, 1.0 / 255.0);
    variety += f;
  }
  variety /= 4.0f;

  // Feature map: direction-weighted strength (90 degrees emphasised) times the variety.
  const double weights[4] = {1.0, 1.0, o.vertical_weight, 1.0};
  cv::Mat feature = cv::Mat::zeros(size, CV_32F);
  double wsum = 0;
  for (int d = 0; d < 4; ++d) {
    feature += edges[d] * weights[d];
    wsum += weights[d];
  }
  feature = feature.mul(variety) / (wsum > 0 ? wsum : 1.0);

  // Threshold: Otsu over the map, never below the absolute floor nor the texture level.
  double fmax = 0;
  cv::minMaxLoc(feature, nullptr, &fmax);
  const double t = std::max({OtsuOfFloat(feature, fmax), o.min_feature, o.median_factor * MedianOfFloat(feature, fmax)});
  cv::Mat text = feature > t;

  // Specks (isolated texture responses) removed before clustering.
  if (o.min_edge_px > 0) {
    cv::Mat sl, ss, sc;
    const int sn = cv::connectedComponentsWithStats(text, sl, ss, sc, 8, CV_32S);
    std::vector<uchar> keep(sn, 0);
    for (int i = 1; i < sn; ++i) keep[i] = ss.at<int>(i, cv::CC_STAT_AREA) >= o.min_edge_px ? 255 : 0;
    for (int y = 0; y < text.rows; ++y) {
      const int* l = sl.ptr<int>(y);
      uchar* p = text.ptr<uchar>(y);
      for (int x = 0; x < text.cols; ++x) p[x] = keep[l[x]];
    }
  }

  // Feature clustering: 7x7 dilation, then the thesis's 3x3 closing.
  cv::dilate(text, text, cv::getStructuringElement(cv::MORPH_RECT, {o.dilation, o.dilation}));
  if (o.closing > 0) {
    cv::morphologyEx(text, text, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, {o.closing, o.closing}));
  }

  // Connected components, filtered by size, shape and the wall-texture rule.
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(text, labels, stats, centroids, 8, CV_32S);
  std::vector<int> remap(n, 0);
  TextDetection out;
  out.feature = feature;
  out.threshold = t;
  for (int i = 1; i < n; ++i) {
    const int area = stats.at<int>(i, cv::CC_STAT_AREA);
    const cv::Rect box(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                       stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT));
    if (area < o.min_blob_area || box.height < o.min_blob_height) continue;
    if (box.height > o.max_height_to_width * box.width) continue;
    if (area > o.max_blob_fraction * view_area && !o.keep_large_blobs) continue;
    remap[i] = static_cast<int>(out.blobs.size()) + 1;
    out.blobs.push_back({box, area, 0.0});
  }
  out.labels = cv::Mat::zeros(size, CV_32S);
  for (int y = 0; y < size.height; ++y) {
    const int* src = labels.ptr<int>(y);
    int* dst = out.labels.ptr<int>(y);
    for (int x = 0; x < size.width; ++x) dst[x] = remap[src[x]];
  }
  out.mask = out.labels > 0;

  Orient(&out);
  return out;
}

}  // namespace

TextDetection DetectText(const cv::Mat& gray, const TextDetectorOptions& o, double view_area) {
  TextDetection out = DetectOneScale(gray, o, view_area);
  if (o.scales <= 1) return out;

  // Blobs of every scale as full-size masks, finest first.
  struct Blob {
    cv::Mat mask;  // CV_8U, full size
    cv::Rect box;
    int area;
  };
  std::vector<Blob> kept;
  for (size_t b = 0; b < out.blobs.size(); ++b) {
    kept.push_back({out.labels == static_cast<int>(b) + 1, out.blobs[b].box, out.blobs[b].area});
  }
  cv::Mat level = gray;
  for (int s = 1; s < o.scales; ++s) {
    if (level.cols < 32 || level.rows < 32) break;
    cv::pyrDown(level, level);
    const double k = static_cast<double>(gray.cols) / level.cols;
    const TextDetection coarse = DetectOneScale(level, o, view_area / (k * k));
    cv::Mat up;
    cv::resize(coarse.labels, up, gray.size(), 0, 0, cv::INTER_NEAREST);
    for (size_t c = 0; c < coarse.blobs.size(); ++c) {
      const cv::Mat m = up == static_cast<int>(c) + 1;
      const int area = cv::countNonZero(m);
      if (area == 0) continue;
      // Coverage by the finer blobs, and how many of them it groups.
      int covered = 0, grouped = 0;
      for (const Blob& f : kept) {
        const int inter = cv::countNonZero(f.mask & m);
        covered += inter;
        grouped += inter >= 0.8 * f.area ? 1 : 0;
      }
      if (covered >= 0.5 * area && grouped < 2) continue;
      // The coarse blob replaces the finer blobs it contains.
      kept.erase(std::remove_if(kept.begin(), kept.end(),
                                [&](const Blob& f) { return cv::countNonZero(f.mask & m) >= 0.8 * f.area; }),
                 kept.end());
      kept.push_back({m, cv::boundingRect(m), area});
    }
  }

  // Relabel: blobs in raster order of their boxes' top-left corners, later ones on top.
  std::stable_sort(kept.begin(), kept.end(), [](const Blob& a, const Blob& b) {
    return a.box.y != b.box.y ? a.box.y < b.box.y : a.box.x < b.box.x;
  });
  out.blobs.clear();
  out.labels = cv::Mat::zeros(gray.size(), CV_32S);
  for (size_t b = 0; b < kept.size(); ++b) {
    out.labels.setTo(static_cast<int>(b) + 1, kept[b].mask);
    out.blobs.push_back({kept[b].box, kept[b].area, 0.0});
  }
  // Recount areas (overlaps went to the later blob; an emptied blob reads nothing).
  for (size_t b = 0; b < kept.size(); ++b) out.blobs[b].area = cv::countNonZero(out.labels == static_cast<int>(b) + 1);
  out.mask = out.labels > 0;
  Orient(&out);
  return out;
}

}  // namespace splintr::text
