// Recognition with Tesseract 5 through its C++ API (thesis §3.4.3, which used 3.01 with
// Cube; Cube no longer exists, so the LSTM engine). One engine per thread, initialised
// once on first use and kept for the thread's life. Library code changes no process-wide
// state: an application calls ConfigureTesseractProcess() once in main.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "common/options.h"
#include "splintr/text/layout.h"

namespace splintr::text {

struct OcrOptions {
  // Directory holding <language>.traineddata (Debian: tesseract-ocr-eng).
  std::string tessdata = "/usr/share/tesseract-ocr/5/tessdata";
  std::string language = "eng";  // traineddata name
  // The thesis's whitelist (§3.4.3): digits, letters, space and ;:.,\/'!#
  std::string whitelist =
      "0123456789abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ ;:.,\\/'!#";
  // Page segmentation mode, -1 = per sub-image (7 single line when one text line, else 6
  // uniform block); otherwise a Tesseract PSM in [3, 13].
  int page_seg_mode = -1;
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

// Process-wide set-up, called once from an application's main (the apps and the test main
// do): unless the environment sets OMP_THREAD_LIMIT, Tesseract's OpenMP regions run on one
// thread (Tesseract has no API for this; on 2 cores it is 4-5x faster), and Leptonica's
// messages go to common::Log at debug level instead of stderr.
void ConfigureTesseractProcess();

// Throws common::InputError naming the file when <tessdata>/<language>.traineddata is missing.
void CheckTessdata(const OcrOptions& options);

// Text Tesseract reads in `image` (CV_8U grey or binary, dark text on light), with page
// segmentation mode `psm`. Lines are joined by single spaces; leading and trailing
// whitespace removed. Uses this thread's engine for (tessdata, language, whitelist).
std::string Recognize(const cv::Mat& image, int psm, const OcrOptions& options);
// The same, one string per non-empty text line Tesseract returns.
std::vector<std::string> RecognizeLines(const cv::Mat& image, int psm, const OcrOptions& options);

// Tesseract's layout analysis of `image` (CV_8U grey, page segmentation without
// recognition): its horizontal text blocks (PTIsTextType: flowing, heading, caption,
// pull-out, table, inline equation; not vertical text) with their line counts, in
// Tesseract's reading order. This thread's engine.
std::vector<LayoutBlock> LayoutTextBlocks(const cv::Mat& image, const OcrOptions& options);

// Tesseract's page segmentation modes used here.
constexpr int kPsmAuto = 3;
constexpr int kPsmSingleBlock = 6;
constexpr int kPsmSingleLine = 7;

}  // namespace splintr::text
