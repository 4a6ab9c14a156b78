#include "splintr/text/pipeline.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "splintr/text/focus.h"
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

// Tesseract's lines of `image` in mode `psm`, each validated as a sentence (§3.4.3) into
// `sentences`, the raw lines into `raw` when given. Returns how many sentences it kept.
size_t ReadValidatedLines(const cv::Mat& image, int psm, const TextRidgeOptions& o, const Dictionary& dictionary,
                          std::vector<std::string>* raw, std::vector<std::string>* sentences) {
  const size_t before = sentences->size();
  for (const std::string& line : RecognizeLines(image, psm, o.ocr)) {
    if (raw) raw->push_back(line);
    std::string s = ValidateSentence(line, dictionary, o.validation);
    if (!s.empty()) sentences->push_back(std::move(s));
  }
  return sentences->size() - before;
}

// Is at least `fraction` of `box` inside one of `blocks`?
bool Covered(const cv::Rect& box, const std::vector<cv::Rect>& blocks, double fraction) {
  for (const cv::Rect& k : blocks) {
    if (box.area() > 0 && (box & k).area() > 0 && (box & k).area() >= fraction * box.area()) return true;
  }
  return false;
}

// The layout blocks of `analysed` with enough lines, merged where closer than
// merge_gap_lines line heights (in reading order: the earlier block absorbs the later one;
// the merged block keeps the smaller line height and counts its lines from its height, so
// two columns side by side are not taken for twice the lines). `to_lo_y`: analysed px to
// low-res px, vertically.
std::vector<LayoutBlock> AnalysedBlocks(const cv::Mat& analysed, double to_lo_y, const TextRidgeOptions& o) {
  const LayoutOptions& lo = o.layout;
  std::vector<LayoutBlock> blocks;
  for (const LayoutBlock& b : LayoutTextBlocks(analysed, o.ocr)) {
    if (b.lines >= lo.min_lines && b.box.height * to_lo_y >= lo.min_block_height_px) blocks.push_back(b);
  }
  for (bool merged = lo.merge_gap_lines > 0; merged;) {
    merged = false;
    for (size_t i = 0; i < blocks.size() && !merged; ++i) {
      for (size_t j = i + 1; j < blocks.size() && !merged; ++j) {
        const double line_h = std::min(blocks[i].line_height, blocks[j].line_height);
        const int g = cvRound(lo.merge_gap_lines * line_h);
        const cv::Rect grown(blocks[i].box.x - g, blocks[i].box.y - g, blocks[i].box.width + 2 * g, blocks[i].box.height + 2 * g);
        if ((grown & blocks[j].box).area() == 0) continue;
        blocks[i].box |= blocks[j].box;
        blocks[i].line_height = line_h;
        blocks[i].lines = std::max(1, static_cast<int>(std::lround(blocks[i].box.height / std::max(1.0, line_h))));
        blocks.erase(blocks.begin() + static_cast<std::ptrdiff_t>(j));
        merged = true;
      }
    }
  }
  return blocks;
}

int Lines(const std::vector<LayoutBlock>& blocks) {
  int n = 0;
  for (const LayoutBlock& b : blocks) n += b.lines;
  return n;
}

// `image` turned by `angle` degrees about its centre (getRotationMatrix2D's sense), the same
// size, uncovered corners white; identity for angle 0.
cv::Mat Turned(const cv::Mat& image, double angle) {
  if (angle == 0) return image;
  const cv::Mat r = cv::getRotationMatrix2D(cv::Point2f(image.cols / 2.0f, image.rows / 2.0f), angle, 1.0);
  cv::Mat out;
  cv::warpAffine(image, out, r, image.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(255));
  return out;
}

// The bounding box, in the unturned image, of `box` of the image turned by `angle`.
cv::Rect Unturned(const cv::Rect& box, cv::Size size, double angle) {
  if (angle == 0) return box;
  cv::Mat r = cv::getRotationMatrix2D(cv::Point2f(size.width / 2.0f, size.height / 2.0f), angle, 1.0), inv;
  cv::invertAffineTransform(r, inv);
  std::vector<cv::Point2f> corners = {cv::Point2f(box.x, box.y), cv::Point2f(box.x + box.width, box.y),
                                      cv::Point2f(box.x, box.y + box.height),
                                      cv::Point2f(box.x + box.width, box.y + box.height)},
                           back;
  cv::transform(corners, back, inv);
  return cv::boundingRect(back);
}

// Images handed to Tesseract stay within this side and pixel count (Tesseract refuses sides
// over 32767 px; a fused scene may be 16384 px wide): a larger scale is reduced to fit.
constexpr int kMaxOcrSide = 8192;
constexpr double kMaxOcrPixels = 32e6;
double FitScale(cv::Size size, double scale) {
  const double side = std::max(size.width, size.height) * scale;
  if (side > kMaxOcrSide) scale *= kMaxOcrSide / side;
  const double px = static_cast<double>(size.area()) * scale * scale;
  if (px > kMaxOcrPixels) scale *= std::sqrt(kMaxOcrPixels / px);
  return scale;
}

cv::Rect Scaled(const cv::Rect& r, double fx, double fy) {
  return cv::Rect(cvRound(r.x * fx), cvRound(r.y * fy), cvRound(r.width * fx), cvRound(r.height * fy));
}

// Tesseract's layout blocks of the scene (AnalysedBlocks), at most max_blocks, the largest
// first; with deskew, also on the scene turned by its projection-profile skew, the analysis
// with more text lines kept. Each block is cut from `focus_gray` (turned alike), scaled to
// the option's line height and read as a block; every line is validated into r->raw /
// r->sentences, and r->layout_boxes gets every block read. Returns the boxes (low-res px of
// the unturned scene) of the blocks that gave a validated sentence.
std::vector<cv::Rect> ReadLayoutBlocks(const cv::Mat& gray, const cv::Mat& focus_gray, const TextRidgeOptions& o,
                                       const Dictionary& dictionary, TextPipelineResult* r) {
  const LayoutOptions& lo = o.layout;
  // The analysed image: the low-resolution image, or the scene at analysis_scale times its
  // size (from the companion when there is one), within Tesseract's limits.
  cv::Mat analysed = gray;
  const double scale = FitScale(gray.size(), lo.analysis_scale);
  const cv::Size size(std::max(1, cvRound(gray.cols * scale)), std::max(1, cvRound(gray.rows * scale)));
  if (scale > 1.0 + 1e-9) {
    if (focus_gray.size() == size) {
      analysed = focus_gray;
    } else {
      cv::resize(focus_gray, analysed, size, 0, 0, focus_gray.cols > size.width ? cv::INTER_AREA : cv::INTER_CUBIC);
    }
  } else if (scale < 1.0 - 1e-9) {
    cv::resize(gray, analysed, size, 0, 0, cv::INTER_AREA);
  }
  // Analysed px to low-res px, and low-res px to focus px, per axis (a companion need not
  // have the low-resolution image's aspect).
  const double to_lo_x = static_cast<double>(gray.cols) / analysed.cols;
  const double to_lo_y = static_cast<double>(gray.rows) / analysed.rows;
  const double sx = static_cast<double>(focus_gray.cols) / gray.cols, sy = static_cast<double>(focus_gray.rows) / gray.rows;
  std::vector<LayoutBlock> blocks = AnalysedBlocks(analysed, to_lo_y, o);
  double angle = 0;
  // Deskew turns the analysed and the focus image alike: only where both keep the low-res
  // image's aspect (a turn does not commute with a stretch).
  const bool same_aspect = std::abs(sx - sy) <= 0.01 * sx && std::abs(to_lo_x - to_lo_y) <= 0.01 * to_lo_x;
  if (lo.deskew && same_aspect) {
    // The skew of the thin dark strokes (a black-hat, closing minus image, 7 px, then Otsu:
    // print, not the dark surroundings of a page) by their horizontal projection profile
    // (focus.h).
    cv::Mat strokes, ink;
    cv::morphologyEx(analysed, strokes, cv::MORPH_BLACKHAT, cv::getStructuringElement(cv::MORPH_RECT, {7, 7}));
    cv::threshold(strokes, ink, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
    const double skew = ProjectionSkew(ink, lo.deskew_max_deg);
    if (skew != 0 && std::fabs(skew) >= lo.deskew_min_deg) {
      std::vector<LayoutBlock> turned = AnalysedBlocks(Turned(analysed, skew), to_lo_y, o);
      if (Lines(turned) > Lines(blocks)) {
        blocks = std::move(turned);
        angle = skew;
      }
    }
  }
  r->layout_skew_deg = angle;
  // The largest first (ties: Tesseract's reading order), at most max_blocks, then read in
  // reading order.
  std::vector<size_t> order(blocks.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return blocks[a].box.area() > blocks[b].box.area(); });
  if (order.size() > static_cast<size_t>(lo.max_blocks)) order.resize(lo.max_blocks);
  std::sort(order.begin(), order.end());

  std::vector<cv::Rect> gave;
  const cv::Mat source = Turned(focus_gray, angle);
  const cv::Rect whole(0, 0, source.cols, source.rows);
  const double fx = to_lo_x * sx, fy = to_lo_y * sy;  // analysed px to focus px
  for (size_t i : order) {
    const LayoutBlock& b = blocks[i];
    const double line_h = b.line_height * fy;  // focus px
    const int pad = cvRound(0.5 * line_h);
    const cv::Rect box = (Scaled(b.box, fx, fy) + cv::Size(2 * pad, 2 * pad) - cv::Point(pad, pad)) & whole;
    if (box.width < 2 || box.height < 2) continue;
    const double want = std::clamp(lo.line_height_px / std::max(1.0, line_h), 0.25, 4.0);
    const double cut_scale = FitScale(box.size(), want);
    cv::Mat cut = source(box);  // the OCR copies a non-continuous view itself
    if (std::abs(cut_scale - 1.0) >= 0.05) {
      const cv::Size size(std::max(1, cvRound(box.width * cut_scale)), std::max(1, cvRound(box.height * cut_scale)));
      cv::resize(source(box), cut, size, 0, 0, cut_scale < 1 ? cv::INTER_AREA : cv::INTER_CUBIC);
    }
    const size_t kept = ReadValidatedLines(cut, lo.page_seg_mode, o, dictionary, &r->raw, &r->sentences);
    const cv::Rect in_lo = Scaled(Unturned(b.box, analysed.size(), angle), to_lo_x, to_lo_y);
    r->layout_boxes.push_back(in_lo);
    // Only a block that gave a sentence spares the detector's blobs inside it.
    if (kept > 0) gave.push_back(in_lo);
  }
  return gave;
}

}  // namespace

TextPipelineResult RunTextPipeline(const cv::Mat& bgr_lo, const cv::Mat& bgr_hi, int views, const TextRidgeOptions& o,
                                   const Dictionary& dictionary, bool keep_images) {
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
  const bool detect = !o.layout.enabled || o.layout.detector;
  const TextDetection det = detect ? DetectText(pre, o.detector, view_area) : TextDetection{};
  r.blobs = static_cast<int>(det.blobs.size());
  r.detect_ms = MsSince(t0);

  // The image the focus of attention reads: the companion, or the low-resolution image.
  const cv::Mat focus_gray = (o.use_high_resolution && !bgr_hi.empty()) ? Gray(bgr_hi) : gray;

  const double sx = static_cast<double>(focus_gray.cols) / gray.cols, sy = static_cast<double>(focus_gray.rows) / gray.rows;
  // The second proposal source (ridges.text.layout, issue 17): blocks read whole.
  std::vector<cv::Rect> read_blocks;  // low-res px: the layout blocks that gave a sentence
  if (o.layout.enabled) {
    t0 = std::chrono::steady_clock::now();
    read_blocks = ReadLayoutBlocks(gray, focus_gray, o, dictionary, &r);
    r.layout_ms = MsSince(t0);
  }
  for (int b = 0; b < r.blobs; ++b) {
    if (Covered(det.blobs[b].box, read_blocks, o.layout.cover_fraction)) {
      ++r.blobs_covered;
      continue;
    }
    // A text block (kept by keep_large_blobs, issue 17): Tesseract's own layout analysis on
    // the block's grey pixels, each line validated as a sentence, as the whole-image baseline
    // does on the whole image.
    if (det.blobs[b].area > o.detector.max_blob_fraction * view_area) {
      t0 = std::chrono::steady_clock::now();
      const cv::Rect hi = Scaled(det.blobs[b].box, sx, sy) & cv::Rect(0, 0, focus_gray.cols, focus_gray.rows);
      ReadValidatedLines(focus_gray(hi), kPsmAuto, o, dictionary, &r.raw, &r.sentences);
      r.ocr_ms += MsSince(t0);
      continue;
    }
    // Focus of attention (§3.4.2).
    t0 = std::chrono::steady_clock::now();
    const FocusImages f = FocusOfAttention(focus_gray, gray.size(), det, b, o.focus);
    r.focus_ms += MsSince(t0);
    BlobRecord rec;
    rec.blob = b;
    rec.box = det.blobs[b].box;
    rec.components = f.components;
    if (keep_images) {
      rec.unrotated = f.unrotated;
      rec.rotated = f.rotated;
    }
    if (f.unrotated.empty()) {
      r.blob_records.push_back(rec);
      continue;
    }

    // Recognition of the unrotated and the rotated sub-image; keep whichever validates more.
    t0 = std::chrono::steady_clock::now();
    const int psm = o.ocr.page_seg_mode >= 0 ? o.ocr.page_seg_mode : (f.text_lines <= 1 ? kPsmSingleLine : kPsmSingleBlock);
    std::string raw = Recognize(f.unrotated, psm, o.ocr);
    rec.raw = raw;
    std::vector<std::string> best = Validated(raw, dictionary, o.validation);
    if (o.rotate && !f.rotated.empty()) {
      const std::string raw_rot = Recognize(f.rotated, psm, o.ocr);
      rec.raw_rotated = raw_rot;
      std::vector<std::string> rot = Validated(raw_rot, dictionary, o.validation);
      if (ValidatedChars(rot) > ValidatedChars(best)) {
        best = std::move(rot);
        raw = raw_rot;
        rec.used_rotated = true;
      }
    }
    if (!raw.empty()) r.raw.push_back(raw);
    rec.sentences = static_cast<int>(best.size());
    for (std::string& s : best) r.sentences.push_back(std::move(s));
    rec.ocr_ms = MsSince(t0);
    r.ocr_ms += rec.ocr_ms;
    r.blob_records.push_back(rec);
  }
  return r;
}

std::vector<std::string> WholeImageBaseline(const cv::Mat& bgr, const TextRidgeOptions& o, const Dictionary& dictionary,
                                            std::vector<std::string>* raw) {
  // Tesseract's own page layout on the whole grey image; each line is a sentence.
  std::vector<std::string> out;
  ReadValidatedLines(Gray(bgr), kPsmAuto, o, dictionary, raw, &out);
  return out;
}

}  // namespace splintr::text
