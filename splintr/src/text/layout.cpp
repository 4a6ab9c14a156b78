#include "splintr/text/layout.h"

namespace splintr::text {

void LayoutOptions::Visit(common::OptionsVisitor& v) {
  v.Field("enabled", &enabled,
          "ours (thesis: off): Tesseract's layout analysis (PSM 2) as a second proposal source, its blocks read whole");
  v.Field("analysis_scale", &analysis_scale,
          "the layout analyses the scene at this many times the low-resolution size (from the companion when present), [1, 4]");
  v.Field("detector", &detector, "keep the thesis's edge-based detector beside the layout (false: the layout alone)");
  v.Field("min_lines", &min_lines, "a layout block with at least this many text lines is read as a block, [1, 100]");
  v.Field("merge_gap_lines", &merge_gap_lines,
          "layout blocks closer than this many line heights are merged (a paragraph split in two), 0 = never, [0, 10]");
  v.Field("deskew", &deskew,
          "also analyse the scene turned by its projection-profile skew, keep the analysis with more text lines");
  v.Field("deskew_max_deg", &deskew_max_deg, "skew searched within this, degrees, [0.5, 45]");
  v.Field("deskew_min_deg", &deskew_min_deg, "a smaller skew is not analysed again, degrees, [0, 45]");
  v.Field("max_blocks", &max_blocks, "layout blocks read per scene, largest first, [1, 1000]");
  v.Field("min_block_height_px", &min_block_height_px, "ignore layout blocks lower than this, low-res px, [1, 1000]");
  v.Field("line_height_px", &line_height_px,
          "a block is scaled so its lines are about this tall before reading, px, [8, 400]");
  v.Field("cover_fraction", &cover_fraction,
          "a detector blob with at least this share of its box inside a block that gave a sentence is not read again, [0.01, 1]");
  v.Field("page_seg_mode", &page_seg_mode, "Tesseract page segmentation mode a block is read with, [3, 13] (6: one block)");
}

std::string LayoutOptions::Validate() const {
  for (const std::string& m : {common::CheckRange("analysis_scale", analysis_scale, 1.0, 4.0),
                               common::CheckRange("min_lines", min_lines, 1, 100),
                               common::CheckRange("merge_gap_lines", merge_gap_lines, 0.0, 10.0),
                               common::CheckRange("deskew_max_deg", deskew_max_deg, 0.5, 45.0),
                               common::CheckRange("deskew_min_deg", deskew_min_deg, 0.0, 45.0),
                               common::CheckRange("max_blocks", max_blocks, 1, 1000),
                               common::CheckRange("min_block_height_px", min_block_height_px, 1, 1000),
                               common::CheckRange("line_height_px", line_height_px, 8.0, 400.0),
                               common::CheckRange("cover_fraction", cover_fraction, 0.01, 1.0),
                               common::CheckRange("page_seg_mode", page_seg_mode, 3, 13)}) {
    if (!m.empty()) return m;
  }
  if (deskew_min_deg > deskew_max_deg) {
    return "deskew_min_deg = " + std::to_string(deskew_min_deg) + ": must not exceed deskew_max_deg (" +
           std::to_string(deskew_max_deg) + ")";
  }
  return "";
}

}  // namespace splintr::text
