#include "splintr/text/pipeline.h"

#include <chrono>

#include <opencv2/imgproc.hpp>

#include "splintr/text_ridge.h"

namespace splintr::text {
namespace {

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

cv::Mat Gray(const cv::Mat& bgr) {
  if (bgr.channels() == 1) return bgr;
  cv::Mat g;
  cv::cvtColor(bgr, g, cv::COLOR_BGR2GRAY);
  return g;
}

// Validated sentences of one sub-image's OCR; empty list when dropped.
std::vector<std::string> Validated(const std::string& raw, const Dictionary& d, const TextValidationOptions& o) {
  const std::string s = ValidateSentence(raw, d, o);
  return s.empty() ? std::vector<std::string>{} : std::vector<std::string>{s};
}

}  // namespace

TextPipelineResult RunTextPipeline(const cv::Mat& bgr_lo, const cv::Mat& bgr_hi, int views,
                                   const TextRidgeOptions& o, const Dictionary& dictionary) {
  TextPipelineResult r;

  // Pre-processing (§3.4.1): equalise, then Gaussian smoothing; detection at low resolution.
  auto t0 = std::chrono::steady_clock::now();
  cv::Mat gray = Gray(bgr_lo);
  // Never in place: `gray` may share the caller's pixels.
  cv::Mat pre;
  if (o.equalize) {
    cv::equalizeHist(gray, pre);
  } else {
    pre = gray.clone();
  }
  if (o.gaussian_kernel > 0) cv::GaussianBlur(pre, pre, {o.gaussian_kernel, o.gaussian_kernel}, 0);
  const double view_area = static_cast<double>(gray.total()) / std::max(1, views);
  const TextDetection det = DetectText(pre, o.detector, view_area);
  r.blobs = static_cast<int>(det.blobs.size());
  r.detect_ms = MsSince(t0);

  // The image the focus of attention reads: the companion, or the low-resolution image.
  const cv::Mat focus_gray = (o.use_high_resolution && !bgr_hi.empty()) ? Gray(bgr_hi) : gray;

  const double sx = static_cast<double>(focus_gray.cols) / gray.cols, sy = static_cast<double>(focus_gray.rows) / gray.rows;
  for (int b = 0; b < r.blobs; ++b) {
    // A text block (kept by keep_large_blobs, issue 17): Tesseract's own layout analysis on
    // the block's grey pixels, each line validated as a sentence, as the whole-image baseline
    // does on the whole image.
    if (det.blobs[b].area > o.detector.max_blob_fraction * view_area) {
      t0 = std::chrono::steady_clock::now();
      const cv::Rect& lo = det.blobs[b].box;
      const cv::Rect hi = cv::Rect(cvRound(lo.x * sx), cvRound(lo.y * sy), cvRound(lo.width * sx), cvRound(lo.height * sy)) &
                          cv::Rect(0, 0, focus_gray.cols, focus_gray.rows);
      for (const std::string& line : RecognizeLines(focus_gray(hi).clone(), kPsmAuto, o.ocr)) {
        r.raw.push_back(line);
        std::string s = ValidateSentence(line, dictionary, o.validation);
        if (!s.empty()) r.sentences.push_back(std::move(s));
      }
      r.ocr_ms += MsSince(t0);
      continue;
    }
    // Focus of attention (§3.4.2).
    t0 = std::chrono::steady_clock::now();
    const FocusImages f = FocusOfAttention(focus_gray, gray.size(), det, b, o.focus);
    r.focus_ms += MsSince(t0);
    if (f.unrotated.empty()) continue;

    // Recognition of the unrotated and the rotated sub-image; keep whichever validates more.
    t0 = std::chrono::steady_clock::now();
    const int psm = o.ocr.page_seg_mode >= 0 ? o.ocr.page_seg_mode : (f.text_lines <= 1 ? kPsmSingleLine : kPsmSingleBlock);
    std::string raw = Recognize(f.unrotated, psm, o.ocr);
    std::vector<std::string> best = Validated(raw, dictionary, o.validation);
    if (o.rotate && !f.rotated.empty()) {
      const std::string raw_rot = Recognize(f.rotated, psm, o.ocr);
      std::vector<std::string> rot = Validated(raw_rot, dictionary, o.validation);
      if (ValidatedChars(rot) > ValidatedChars(best)) {
        best = std::move(rot);
        raw = raw_rot;
      }
    }
    if (!raw.empty()) r.raw.push_back(raw);
    for (std::string& s : best) r.sentences.push_back(std::move(s));
    r.ocr_ms += MsSince(t0);
  }
  return r;
}

std::vector<std::string> WholeImageBaseline(const cv::Mat& bgr, const TextRidgeOptions& o, const Dictionary& dictionary,
                                            std::vector<std::string>* raw) {
  // Tesseract's own page layout on the whole grey image; each line is a sentence.
  std::vector<std::string> out;
  for (const std::string& line : RecognizeLines(Gray(bgr), kPsmAuto, o.ocr)) {
    if (raw) raw->push_back(line);
    const std::string s = ValidateSentence(line, dictionary, o.validation);
    if (!s.empty()) out.push_back(s);
  }
  return out;
}

}  // namespace splintr::text
