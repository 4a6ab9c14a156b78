// The recognized-text pipeline of thesis §3.4 on one fused scene: pre-processing,
// detection on the low-resolution image, focus of attention on the high-resolution
// companion (or the low-resolution image without one), Tesseract on the rotated and
// unrotated sub-images, validation. Also the whole-image baseline used by tests and the
// benchmark (Tesseract with no detection).
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace splintr {
struct TextRidgeOptions;
}

namespace splintr::text {

class Dictionary;

// One detector blob's way through the focus of attention and the OCR (for the benchmark and
// `splintr fingerprint --text-dump`).
struct BlobRecord {
  int blob = -1;           // its index among the detector's blobs
  cv::Rect box;            // its box, low-resolution px
  int components = 0;      // character blobs the focus of attention kept (0: nothing to read)
  double ocr_ms = 0;       // Tesseract calls and validation for this blob
  int sentences = 0;       // validated sentences it gave
  std::string raw;         // Tesseract's text of the unrotated sub-image
  std::string raw_rotated;    // ... of the rotated one ("" when not read)
  bool used_rotated = false;  // the rotated reading validated more characters and was kept
  // With RunTextPipeline's keep_images only: the sub-images Tesseract read (black on white).
  cv::Mat unrotated, rotated;
};

// What the pipeline found, with timings for the benchmark.
struct TextPipelineResult {
  std::vector<BlobRecord> blob_records;  // per detector blob read (not those inside layout blocks)
  std::vector<std::string> sentences;  // validated sentences (the ridge)
  std::vector<std::string> raw;        // Tesseract's sentences before validation, per sub-image kept
  int blobs = 0;                       // text blobs detected
  std::vector<cv::Rect> layout_boxes;  // layout blocks read (ridges.text.layout), low-res px
  int blobs_covered = 0;               // detector blobs not read again: inside a block that gave a sentence
  double layout_skew_deg = 0;          // the turn of the layout analysis kept (layout.deskew)
  double detect_ms = 0;                // pre-processing + detection
  double focus_ms = 0;                 // focus of attention (all blobs)
  double ocr_ms = 0;                   // recognition + validation
  double layout_ms = 0;                // layout analysis + reading its blocks (ridges.text.layout)
};

// Runs the pipeline. `bgr_lo`: fused low-resolution image (CV_8UC3); `bgr_hi`: its
// companion or empty; `views`: how many views are fused (one view's area bounds blobs);
// `keep_images`: each blob record also keeps its sub-images (for inspection; the result is
// the same either way).
TextPipelineResult RunTextPipeline(const cv::Mat& bgr_lo, const cv::Mat& bgr_hi, int views,
                                   const TextRidgeOptions& options, const Dictionary& dictionary,
                                   bool keep_images = false);

// Baseline: Tesseract in automatic page segmentation on the whole grey image (no
// detection), each returned line validated as a sentence. `raw` receives the lines.
std::vector<std::string> WholeImageBaseline(const cv::Mat& bgr, const TextRidgeOptions& options,
                                            const Dictionary& dictionary, std::vector<std::string>* raw = nullptr);

}  // namespace splintr::text
