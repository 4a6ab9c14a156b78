// Multi-resolution focus of attention (thesis §3.4.2). A text blob found in the
// low-resolution image is located in the high-resolution companion by scaling; the blob
// mask is upscaled and only the masked high-resolution pixels are copied into a
// sub-image; Otsu's threshold is computed over those pixels only; the binary image loses
// blobs under 15 px and one or two "overhang" / "underhang" blobs; and a copy is rotated
// by the blob's orientation when it lies within +-70 degrees. Without a companion the
// low-resolution image serves (scale 1).
#pragma once

#include <string>

#include <opencv2/core.hpp>

#include "common/options.h"
#include "splintr/text/detector.h"

namespace splintr::text {

struct FocusOptions {
  int min_component_px = 15;     // drop binary blobs under this area, px (thesis: 15), [0, 1e6]
  int max_hang_blobs = 2;        // remove overhang/underhang when 1..this many (thesis: 2), [0, 100]
  double max_rotation_deg = 70;  // rotate only when |orientation| <= this (thesis: 70), [0, 90]
  double min_rotation_deg = 1;   // smaller angles are not worth a second OCR pass, [0, 90]
  int pad_low_res_px = 2;        // grow the blob box by this (low-res px) before mapping, [0, 50]
  bool drop_border_blobs = true;  // drop binary blobs touching the mask's boundary: wall or
                                 // plate edge around the text (our addition); text never
                                 // reaches it as the detection mask is dilated
  int min_char_height = 28;      // rescale so the median character is at least this tall, px, [4, 400]
  int max_char_height = 72;      // ... and at most this tall, px, [min_char_height, 1000]
  int margin_px = 12;            // white margin around the sub-image for the OCR, px, [0, 200]
  // Deskew (ours, issue 17; false = the thesis's blob orientation): the rotated copy turns
  // by the angle whose horizontal projection of the ink is sharpest (text lines aligned
  // with the rows), searched in [-deskew_max_deg, deskew_max_deg] by 0.5 degree steps. The
  // blob's moment orientation is unreliable for a block of several lines.
  bool deskew = false;
  double deskew_max_deg = 15;    // degrees, [0.5, 45]
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

// The sub-images of one blob, ready for OCR: CV_8U, black text on white.
struct FocusImages {
  cv::Mat unrotated;        // empty when no text pixels survived
  cv::Mat rotated;          // empty when the orientation is outside the rotation range
  int text_lines = 0;       // estimated number of text lines (chooses the segmentation mode)
  int components = 0;       // character blobs kept in the unrotated sub-image
};

// The focus of attention for blob `index` of `detection` (found on an image of
// `low_size`), using `gray` (the high-resolution image, or the low-resolution one).
FocusImages FocusOfAttention(const cv::Mat& gray, cv::Size low_size, const TextDetection& detection,
                             int index, const FocusOptions& options);

// The rotation (degrees, getRotationMatrix2D's sense, within +-max_deg by 0.5 degree steps)
// that best aligns the text lines of the binary `ink` (CV_8U, ink 255) with the rows: the
// largest spread of the row sums (projection profile), on a copy at most 320 px wide; the
// smaller angle on ties.
double ProjectionSkew(const cv::Mat& ink, double max_deg);

// Otsu's threshold over the pixels of `gray` (CV_8U) where `mask` is non-zero; -1 when
// the mask is empty.
int MaskedOtsu(const cv::Mat& gray, const cv::Mat& mask);

}  // namespace splintr::text
