#include "splintr/text/focus.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace splintr::text {

// ---- Options ----------------------------------------------------------------------------
void FocusOptions::Visit(common::OptionsVisitor& v) {
  v.Field("min_component_px", &min_component_px, "drop binary blobs under this area, px, [0, 1000000] (thesis 3.4.2: 15)");
  v.Field("max_hang_blobs", &max_hang_blobs, "remove overhang/underhang blobs when 1..N of them, [0, 100] (thesis: 2)");
  v.Field("max_rotation_deg", &max_rotation_deg, "rotate when |blob orientation| <= this, degrees [0, 90] (thesis: 70)");
  v.Field("min_rotation_deg", &min_rotation_deg, "no rotated copy below this |orientation|, degrees [0, 90]");
  v.Field("pad_low_res_px", &pad_low_res_px, "grow the blob box by this many low-res px, [0, 50]");
  v.Field("drop_border_blobs", &drop_border_blobs, "drop binary blobs touching the mask boundary (wall, plate edge; our addition)");
  v.Field("min_char_height", &min_char_height, "rescale so the median character is at least this tall, px [4, 400]");
  v.Field("max_char_height", &max_char_height, "... and at most this tall, px [min_char_height, 1000]");
  v.Field("margin_px", &margin_px, "white margin added around the sub-image, px [0, 200]");
  v.Field("deskew", &deskew,
          "ours (issue 17; thesis: false): rotate by the angle of the sharpest horizontal ink projection, not the blob's moments");
  v.Field("deskew_max_deg", &deskew_max_deg, "deskew search range, degrees [0.5, 45]");
}

std::string FocusOptions::Validate() const {
  for (const std::string& m : {common::CheckRange("min_component_px", min_component_px, 0, 1e6),
                               common::CheckRange("max_hang_blobs", max_hang_blobs, 0, 100),
                               common::CheckRange("max_rotation_deg", max_rotation_deg, 0, 90),
                               common::CheckRange("min_rotation_deg", min_rotation_deg, 0, 90),
                               common::CheckRange("pad_low_res_px", pad_low_res_px, 0, 50),
                               common::CheckRange("min_char_height", min_char_height, 4, 400),
                               common::CheckRange("max_char_height", max_char_height, min_char_height, 1000),
                               common::CheckRange("margin_px", margin_px, 0, 200),
                               common::CheckRange("deskew_max_deg", deskew_max_deg, 0.5, 45)}) {
    if (!m.empty()) return m;
  }
  return "";
}

// ---- Focus of attention -----------------------------------------------------------------
int MaskedOtsu(const cv::Mat& gray, const cv::Mat& mask) {
  // Histogram of the masked pixels only.
  double hist[256] = {0};
  double n = 0;
  for (int y = 0; y < gray.rows; ++y) {
    const uchar* g = gray.ptr<uchar>(y);
    const uchar* m = mask.ptr<uchar>(y);
    for (int x = 0; x < gray.cols; ++x) {
      if (m[x]) {
        hist[g[x]] += 1;
        n += 1;
      }
    }
  }
  if (n == 0) return -1;
  // Otsu (1979): the threshold maximising the between-class variance.
  double total = 0;
  for (int i = 0; i < 256; ++i) total += i * hist[i];
  double w0 = 0, sum0 = 0, best = -1;
  int best_t = 0;
  for (int t = 0; t < 256; ++t) {
    w0 += hist[t];
    sum0 += t * hist[t];
    const double w1 = n - w0;
    if (w0 == 0 || w1 == 0) continue;
    const double m0 = sum0 / w0, m1 = (total - sum0) / w1;
    const double between = w0 * w1 * (m0 - m1) * (m0 - m1);
    if (between > best) {
      best = between;
      best_t = t;
    }
  }
  return best_t;
}

namespace {

struct Component {
  cv::Rect box;
  double cy;
  int label;
};

// Black-on-white binary image of `ink` (255 = text) cropped to its content, rescaled so the
// median character height lies in range, with a white margin.
cv::Mat Finish(const cv::Mat& ink, const std::vector<Component>& comps, const FocusOptions& o) {
  cv::Rect content = comps[0].box;
  std::vector<int> heights;
  for (const Component& c : comps) {
    content |= c.box;
    heights.push_back(c.box.height);
  }
  std::nth_element(heights.begin(), heights.begin() + heights.size() / 2, heights.end());
  const double median = std::max(1, heights[heights.size() / 2]);
  double scale = 1.0;
  if (median < o.min_char_height) scale = o.min_char_height / median;
  if (median > o.max_char_height) scale = o.max_char_height / median;
  cv::Mat crop = ink(content).clone();
  if (scale != 1.0) {
    cv::resize(crop, crop, cv::Size(), scale, scale, scale > 1 ? cv::INTER_CUBIC : cv::INTER_AREA);
    cv::threshold(crop, crop, 127, 255, cv::THRESH_BINARY);
  }
  cv::Mat out;
  cv::copyMakeBorder(255 - crop, out, o.margin_px, o.margin_px, o.margin_px, o.margin_px, cv::BORDER_CONSTANT, 255);
  return out;
}

// Blobs of the binary `ink` of at least min_component_px, without those touching `edge`
// (when not empty). `labels` receives the component labels.
std::vector<Component> CharacterBlobs(const cv::Mat& ink, const cv::Mat& edge, const FocusOptions& o, cv::Mat* labels) {
  cv::Mat stats, centroids;
  const int n = cv::connectedComponentsWithStats(ink, *labels, stats, centroids, 8, CV_32S);
  std::vector<char> touches(n, 0);
  if (!edge.empty()) {
    for (int y = 0; y < edge.rows; ++y) {
      const uchar* e = edge.ptr<uchar>(y);
      const int* l = labels->ptr<int>(y);
      for (int x = 0; x < edge.cols; ++x) {
        if (e[x] && l[x]) touches[l[x]] = 1;
      }
    }
  }
  std::vector<Component> comps;
  for (int i = 1; i < n; ++i) {
    if (stats.at<int>(i, cv::CC_STAT_AREA) < o.min_component_px || touches[i]) continue;
    comps.push_back({cv::Rect(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                              stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT)),
                     centroids.at<double>(i, 1), i});
  }
  return comps;
}

// Text lines: components grouped by vertical overlap of their centroids.
int CountLines(std::vector<Component> comps) {
  std::sort(comps.begin(), comps.end(), [](const Component& a, const Component& b) { return a.cy < b.cy; });
  int lines = 0;
  double bottom = -1e9;
  for (const Component& c : comps) {
    if (c.cy > bottom) {
      ++lines;
      bottom = c.box.y + c.box.height;
    } else {
      bottom = std::max<double>(bottom, c.box.y + c.box.height);
    }
  }
  return lines;
}

}  // namespace

double ProjectionSkew(const cv::Mat& ink, double max_deg) {
  cv::Mat small = ink;
  if (ink.empty()) return 0;
  if (ink.cols > 320) {
    cv::resize(ink, small, cv::Size(320, std::max(1, cvRound(ink.rows * 320.0 / ink.cols))), 0, 0, cv::INTER_AREA);
  }
  const cv::Point2f c(small.cols / 2.0f, small.rows / 2.0f);
  const int diag = cvCeil(std::hypot(small.cols, small.rows));
  double best = -1, best_angle = 0;
  const int steps = static_cast<int>(std::floor(max_deg / 0.5));
  for (int k = 0; k <= 2 * steps; ++k) {
    // 0, +0.5, -0.5, +1, ... so that ties keep the smaller angle.
    const double a = (k % 2 == 1 ? 1 : -1) * 0.5 * ((k + 1) / 2);
    cv::Mat r = cv::getRotationMatrix2D(c, a, 1.0), rot;
    r.at<double>(0, 2) += diag / 2.0 - c.x;
    r.at<double>(1, 2) += diag / 2.0 - c.y;
    cv::warpAffine(small, rot, r, cv::Size(diag, diag), cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0);
    cv::Mat rows;
    cv::reduce(rot, rows, 1, cv::REDUCE_SUM, CV_64F);
    cv::Scalar mean, sd;
    cv::meanStdDev(rows, mean, sd);
    if (sd[0] > best * (1 + 1e-9)) {
      best = sd[0];
      best_angle = a;
    }
  }
  return best_angle;
}

FocusImages FocusOfAttention(const cv::Mat& gray, cv::Size low_size, const TextDetection& detection, int index,
                             const FocusOptions& o) {
  FocusImages out;
  const TextBlob& blob = detection.blobs[index];
  const double sx = static_cast<double>(gray.cols) / low_size.width;
  const double sy = static_cast<double>(gray.rows) / low_size.height;

  // The blob box, padded, in low and high resolution.
  const cv::Rect lo = (blob.box + cv::Size(2 * o.pad_low_res_px, 2 * o.pad_low_res_px) -
                       cv::Point(o.pad_low_res_px, o.pad_low_res_px)) & cv::Rect({0, 0}, low_size);
  const cv::Rect hi = cv::Rect(cvRound(lo.x * sx), cvRound(lo.y * sy), cvRound(lo.width * sx), cvRound(lo.height * sy)) &
                      cv::Rect(0, 0, gray.cols, gray.rows);
  if (hi.width < 2 || hi.height < 2) return out;

  // Upscaled blob mask; copy only the masked high-resolution pixels.
  cv::Mat mask_lo = detection.labels(lo) == index + 1, mask;
  cv::resize(mask_lo, mask, hi.size(), 0, 0, cv::INTER_NEAREST);
  const cv::Mat sub = gray(hi);

  // Otsu over the masked pixels only.
  const int t = MaskedOtsu(sub, mask);
  if (t < 0) return out;
  const cv::Mat dark = (sub <= t) & mask, light = (sub > t) & mask;

  // The ink is the class that yields more character blobs (small blobs and, as an option,
  // blobs touching the mask boundary removed); ties go to the minority class.
  cv::Mat edge;
  if (o.drop_border_blobs) {
    cv::Mat inner;
    cv::erode(mask, inner, cv::Mat(), {-1, -1}, 1, cv::BORDER_CONSTANT, 0);
    edge = mask & ~inner;
  }
  cv::Mat labels_dark, labels_light;
  const std::vector<Component> comps_dark = CharacterBlobs(dark, edge, o, &labels_dark);
  const std::vector<Component> comps_light = CharacterBlobs(light, edge, o, &labels_light);
  bool use_dark = cv::countNonZero(dark) <= cv::countNonZero(light);
  if (comps_dark.size() != comps_light.size()) use_dark = comps_dark.size() > comps_light.size();
  const cv::Mat& ink = use_dark ? dark : light;
  const cv::Mat& labels = use_dark ? labels_dark : labels_light;
  std::vector<Component> comps = use_dark ? comps_dark : comps_light;
  if (comps.empty()) return out;

  // Overhang (centroid above the mean top) and underhang (below the mean bottom): removed
  // when there are one or two of them.
  double mean_top = 0, mean_bottom = 0;
  for (const Component& c : comps) {
    mean_top += c.box.y;
    mean_bottom += c.box.y + c.box.height;
  }
  mean_top /= comps.size();
  mean_bottom /= comps.size();
  std::vector<char> drop(comps.size(), 0);
  for (int side = 0; side < 2; ++side) {
    std::vector<size_t> hang;
    for (size_t k = 0; k < comps.size(); ++k) {
      if (side == 0 ? comps[k].cy < mean_top : comps[k].cy > mean_bottom) hang.push_back(k);
    }
    if (!hang.empty() && static_cast<int>(hang.size()) <= o.max_hang_blobs) {
      for (size_t k : hang) drop[k] = 1;
    }
  }
  std::vector<Component> kept;
  cv::Mat clean = cv::Mat::zeros(ink.size(), CV_8U);
  for (size_t k = 0; k < comps.size(); ++k) {
    if (drop[k]) continue;
    kept.push_back(comps[k]);
    clean.setTo(255, labels == comps[k].label);
  }
  if (kept.empty()) return out;
  out.text_lines = CountLines(kept);
  out.components = static_cast<int>(kept.size());
  out.unrotated = Finish(clean, kept, o);

  // Rotated copy, correcting the blob's orientation (rotation about the centre, canvas grown).
  const double angle = o.deskew ? ProjectionSkew(clean, o.deskew_max_deg) : blob.orientation_deg;
  if (std::fabs(angle) <= o.max_rotation_deg && std::fabs(angle) >= o.min_rotation_deg) {
    const cv::Point2f c(clean.cols / 2.0f, clean.rows / 2.0f);
    cv::Mat r = cv::getRotationMatrix2D(c, angle, 1.0);
    const cv::Rect2f bb = cv::RotatedRect(c, clean.size(), static_cast<float>(angle)).boundingRect2f();
    r.at<double>(0, 2) += bb.width / 2.0 - c.x;
    r.at<double>(1, 2) += bb.height / 2.0 - c.y;
    cv::Mat rotated;
    cv::warpAffine(clean, rotated, r, cv::Size(cvCeil(bb.width), cvCeil(bb.height)), cv::INTER_LINEAR,
                   cv::BORDER_CONSTANT, 0);
    cv::threshold(rotated, rotated, 127, 255, cv::THRESH_BINARY);
    cv::Mat rl, rs, rc;
    const int rn = cv::connectedComponentsWithStats(rotated, rl, rs, rc, 8, CV_32S);
    std::vector<Component> rcomps;
    for (int i = 1; i < rn; ++i) {
      rcomps.push_back({cv::Rect(rs.at<int>(i, cv::CC_STAT_LEFT), rs.at<int>(i, cv::CC_STAT_TOP),
                                 rs.at<int>(i, cv::CC_STAT_WIDTH), rs.at<int>(i, cv::CC_STAT_HEIGHT)),
                        rc.at<double>(i, 1), i});
    }
    if (!rcomps.empty()) out.rotated = Finish(rotated, rcomps, o);
  }
  return out;
}

}  // namespace splintr::text
