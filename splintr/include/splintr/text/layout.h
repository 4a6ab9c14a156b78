// A second proposal source for the text ridge (ours, issue 17; off by default = the thesis):
// Tesseract's own page layout analysis (page segmentation without recognition, PSM 2) finds
// blocks of text lines, as on a printed page, a notice board or a sign that fills the view,
// where the edge-based detector of §3.4.1 finds separate lines or nothing (its threshold
// follows the texture around dense small print). A block of at least `min_lines` lines is
// cut from the companion (or the low-resolution image), scaled so that its lines are about
// `line_height_px` tall, and read with a block segmentation mode; each line Tesseract
// returns is validated as a sentence (§3.4.3). Detector blobs lying mostly inside a block
// that was read are not read again; the other blobs take the thesis's path.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "common/options.h"

namespace splintr::text {

struct LayoutOptions {
  bool enabled = false;         // Tesseract's layout analysis as a second proposal source
  double analysis_scale = 1;    // the layout analyses the scene at this many times the
                                // low-resolution size (the companion resized, or the
                                // low-resolution image enlarged without one), at about
                                // scale^2 the cost; on the training split 1 did best, [1, 4]
  bool detector = true;         // keep the thesis's detector beside it (false: layout alone,
                                // to measure the source by itself)
  int min_lines = 1;            // a block with at least this many text lines is read as a
                                // block, [1, 100]; fewer-line blocks are left to the detector
  double merge_gap_lines = 1;   // blocks closer than this many line heights are merged into
                                // one (a paragraph the layout split), 0 = never, [0, 10]
  bool deskew = true;           // also analyse the scene turned by its skew (the projection
                                // profile of its thin dark strokes) and keep the analysis
                                // with more text lines: a slanted page or flyer, whose lines
                                // the layout misses (training split: turned pages 0.43 ->
                                // 1.00 of the words, boards 0.93 -> 1.00; +10-20 ms a scene)
  double deskew_max_deg = 10;   // skew searched within this, degrees, [0.5, 45]
  double deskew_min_deg = 1;    // a smaller skew is not analysed again, degrees, [0, 45]
  int max_blocks = 12;          // blocks read per scene, largest first, [1, 1000]
  int min_block_height_px = 8;  // ignore blocks lower than this (low-res px), [1, 1000]
  double line_height_px = 40;   // scale the cut so a line is about this tall, px, [8, 400]
                                // (Tesseract reads best with capitals of 20-40 px)
  double cover_fraction = 0.5;  // a detector blob with at least this share of its box inside
                                // a block that gave a sentence is not read again, [0.01, 1]
  int page_seg_mode = 6;        // how a block is read: 6 one uniform block, 3 automatic,
                                // 4 a column of lines of different sizes, [3, 13]
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

// One block of text Tesseract's layout analysis found.
struct LayoutBlock {
  cv::Rect box;            // in the analysed image, px
  int lines = 0;           // text lines in the block
  double line_height = 0;  // px: box height / lines (the smaller one's when blocks merge)
};

}  // namespace splintr::text
