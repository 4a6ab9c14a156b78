#include <catch2/catch.hpp>

#include <opencv2/imgproc.hpp>

#include "splintr/text/focus.h"

namespace splintr::text {
namespace {

TEST_CASE("Otsu over the masked pixels only") {
  // Masked: half 100, half 200. Unmasked: a large black area that pulls the whole-image
  // threshold below 100, lumping 100 and 200 together.
  cv::Mat gray(100, 100, CV_8U, cv::Scalar(0));
  cv::Mat mask = cv::Mat::zeros(gray.size(), CV_8U);
  gray(cv::Rect(0, 0, 10, 20)).setTo(100);
  gray(cv::Rect(10, 0, 10, 20)).setTo(200);
  mask(cv::Rect(0, 0, 20, 20)).setTo(255);
  const int t = MaskedOtsu(gray, mask);
  CHECK(t >= 100);
  CHECK(t < 200);
  cv::Mat dummy;
  CHECK(cv::threshold(gray, dummy, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU) < 100);
  CHECK(MaskedOtsu(gray, cv::Mat::zeros(gray.size(), CV_8U)) == -1);
}

// A detection of one blob covering `box` on a `size` image.
TextDetection OneBlob(cv::Size size, cv::Rect box, double angle) {
  TextDetection d;
  d.labels = cv::Mat::zeros(size, CV_32S);
  d.labels(box).setTo(1);
  d.mask = d.labels > 0;
  d.blobs.push_back({box, box.area(), angle});
  return d;
}

TEST_CASE("Focus of attention: small blobs, overhang and the border are removed") {
  // Three "characters" (20x30 bars) in a row, a 3x3 speck (< 15 px), one overhang blob
  // above the row, and a wall strip touching the sub-image border.
  cv::Mat gray(200, 300, CV_8U, cv::Scalar(220));
  for (int k = 0; k < 3; ++k) gray(cv::Rect(60 + 50 * k, 100, 20, 30)).setTo(30);
  gray(cv::Rect(240, 140, 3, 3)).setTo(30);
  gray(cv::Rect(110, 60, 12, 12)).setTo(30);
  gray(cv::Rect(40, 40, 4, 120)).setTo(30);
  const TextDetection d = OneBlob(gray.size(), cv::Rect(40, 40, 220, 120), 0.0);
  FocusOptions o;
  o.min_char_height = 4;  // no rescaling: the output keeps the blob geometry
  o.margin_px = 0;
  const FocusImages f = FocusOfAttention(gray, gray.size(), d, 0, o);
  REQUIRE_FALSE(f.unrotated.empty());
  CHECK(f.rotated.empty());  // orientation 0: nothing to correct
  CHECK(f.text_lines == 1);
  // What remains is the three bars: 3 dark components, cropped to them.
  cv::Mat ink = f.unrotated < 128, labels;
  CHECK(cv::connectedComponents(ink, labels) - 1 == 3);
  CHECK(f.unrotated.rows == 30);
  CHECK(f.unrotated.cols == 120);
}

TEST_CASE("Focus of attention: rotated copy only within +-70 degrees, and light text on dark") {
  cv::Mat gray(200, 300, CV_8U, cv::Scalar(30));
  for (int k = 0; k < 3; ++k) gray(cv::Rect(60 + 50 * k, 80, 20, 30)).setTo(230);
  FocusOptions o;
  o.margin_px = 0;
  const FocusImages f = FocusOfAttention(gray, gray.size(), OneBlob(gray.size(), cv::Rect(50, 70, 150, 50), 15.0), 0, o);
  REQUIRE_FALSE(f.unrotated.empty());
  CHECK_FALSE(f.rotated.empty());
  // Light-on-dark text comes out black on white: the output starts at the first bar
  // (cropped to the ink, no margin) and the gap between bars is white.
  CHECK(f.unrotated.at<uchar>(15, 10) == 0);
  CHECK(f.unrotated.at<uchar>(15, 35) == 255);
  const FocusImages g = FocusOfAttention(gray, gray.size(), OneBlob(gray.size(), cv::Rect(50, 70, 150, 50), 80.0), 0, o);
  CHECK(g.rotated.empty());
}

}  // namespace
}  // namespace splintr::text
