// Edge-based text detection of Samarabandu & Liu (2007, thesis ref. [64]) on the
// low-resolution image, with the thesis's deviations (§3.4.1 footnote 1): no edge
// thinning, and a 3x3 closing after the 7x7 dilation of the feature clustering step.
//   1. Gaussian pyramid; each level filtered by the four compass line operators
//      (0, 45, 90, 135 degrees); magnitudes resized to full size and summed per direction.
//   2. Feature map: weighted sum over directions (90 degree edges weigh more) times the
//      orientation variety (how many directions are present in a window), so strong,
//      dense, multi-oriented edges (text) stand out.
//   3. Otsu threshold of the feature map (never below an absolute floor nor a multiple of
//      the map's median), specks removed, then the dilation and closing cluster
//      characters into text blobs.
//   4. Blobs too small, too thin, or larger than a third of one view (wall texture such
//      as cinder block, §3.4.1) are dropped.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "common/options.h"

namespace splintr::text {

struct TextDetectorOptions {
  int pyramid_levels = 3;          // Gaussian pyramid levels incl. the image, [1, 6]
  double vertical_weight = 2.0;    // weight of the 90 degree edge map vs 1 for the others, [0, 10]
  int variety_window = 7;          // px window counting edge directions, odd, [3, 31]
  double edge_floor = 24.0;        // a direction is "present" above this response, grey levels, >= 0
  double min_feature = 28.0;       // feature threshold never below this, grey levels, >= 0
  double median_factor = 2.0;      // ... nor below this x the map's median (texture level), >= 0
  int min_edge_px = 12;            // drop thresholded specks under this many px before
                                   // clustering (keeps texture from bridging), [0, 10000]
  int dilation = 7;                // feature clustering dilation, px square, [1, 31] (S&L: 7)
  int closing = 3;                 // closing after the dilation, px square, [0, 31] (thesis: 3)
  int min_blob_area = 60;          // drop blobs under this many px (low res), [0, 1e6]
  int min_blob_height = 8;         // drop blobs lower than this, px (low res), [1, 1000]
  double max_height_to_width = 2.5;  // drop tall thin blobs (door frames, pipes), > 0
  double max_blob_fraction = 1.0 / 3.0;  // drop blobs larger than this fraction of one view
                                         // (thesis §3.4.1: 1/3 of 640x480), (0, 1]
  // Detection at every scale (ours, issue 17; 1 = the thesis's single scale): the whole
  // detection also runs on the image halved scales-1 times (its Gaussian pyramid), so
  // letters too large for the 640x480 operators (a sign filling half the view) become
  // text-sized. A coarser blob is added when finer blobs cover less than half of it, or
  // when it groups two or more finer blobs (text lines into a block), which it replaces.
  int scales = 1;                  // [1, 4]
  // Large blocks (ours, issue 17; false = the thesis): blobs larger than max_blob_fraction
  // of a view are kept as text blocks (a page, a flyer filling the view) instead of being
  // dropped as wall texture; the pipeline reads such a block with Tesseract's own layout
  // analysis (page segmentation mode 3) on its grey pixels, each line validated as a
  // sentence; the validation rules then reject what texture reads as.
  bool keep_large_blobs = false;
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

// One text blob in the low-resolution image.
struct TextBlob {
  cv::Rect box;                 // bounding box, px
  int area = 0;                 // pixel count
  double orientation_deg = 0;   // principal axis angle, image frame (y down), (-90, 90]
};

struct TextDetection {
  cv::Mat mask;                 // CV_8U, 255 on kept text blobs, size of the input
  cv::Mat labels;               // CV_32S, blob i + 1 on its pixels, 0 elsewhere
  std::vector<TextBlob> blobs;  // in label order (raster order of first pixel)
  cv::Mat feature;              // CV_32F feature map (grey-level units), for inspection
  double threshold = 0;         // the threshold applied to `feature`
};

// Detects text blobs in a grey CV_8U image (already pre-processed). `view_area` is the
// pixel area of one view (blobs larger than max_blob_fraction of it are dropped).
TextDetection DetectText(const cv::Mat& gray, const TextDetectorOptions& options, double view_area);

}  // namespace splintr::text
