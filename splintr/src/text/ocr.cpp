#include "splintr/text/ocr.h"

#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <sys/stat.h>
#include <tuple>

#include <leptonica/allheaders.h>
#include <tesseract/baseapi.h>

#include "common/errors.h"
#include "common/log.h"
#include "common/threads.h"

namespace splintr::text {

// ---- Options ----------------------------------------------------------------------------
void OcrOptions::Visit(common::OptionsVisitor& v) {
  v.Field("tessdata", &tessdata, "directory with <language>.traineddata (tesseract-ocr-eng)");
  v.Field("language", &language, "Tesseract language / traineddata name");
  v.Field("whitelist", &whitelist, "characters Tesseract may return (thesis 3.4.3)");
  v.Field("page_seg_mode", &page_seg_mode,
          "Tesseract page segmentation mode, -1 = per sub-image (7 one line, 6 block), else [3, 13]");
}

std::string OcrOptions::Validate() const {
  if (page_seg_mode != -1 && (page_seg_mode < 3 || page_seg_mode > 13)) {
    return "page_seg_mode = " + std::to_string(page_seg_mode) + ": must be -1 or in [3, 13]";
  }
  if (language.empty()) return "language = '': must name a traineddata file";
  if (whitelist.empty()) return "whitelist = '': must allow some characters";
  return "";
}

void CheckTessdata(const OcrOptions& o) {
  const std::string file = o.tessdata + "/" + o.language + ".traineddata";
  struct stat st {};
  if (stat(file.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) {
    throw common::InputError(file, "ridges.text.ocr.tessdata", o.tessdata, "Tesseract language data not found (install tesseract-ocr-eng)");
  }
}

// ---- Process set-up ---------------------------------------------------------------------
namespace {

// Leptonica's messages ("Error in boxClipToRectangle" on empty layouts) are not errors of
// ours: they go to the log at debug level, never straight to stderr.
void LeptonicaToLog(const char* message) {
  std::string m = message ? message : "";
  while (!m.empty() && (m.back() == '\n' || m.back() == '\r')) m.pop_back();
  common::Log(common::LogLevel::kDebug, "leptonica: " + m);
}

}  // namespace

void ConfigureTesseractProcess() {
  // Tesseract 5 has no API of its own to limit its OpenMP threads (common/threads.h).
  common::LimitOpenMpThreads();
  leptSetStderrHandler(&LeptonicaToLog);
}

// ---- Engine -----------------------------------------------------------------------------
namespace {

struct EngineDeleter {
  void operator()(tesseract::TessBaseAPI* api) const {
    api->End();
    delete api;
  }
};
using Engine = std::unique_ptr<tesseract::TessBaseAPI, EngineDeleter>;

// This thread's engine for the given data, language and whitelist; created once.
tesseract::TessBaseAPI& ThreadEngine(const OcrOptions& o) {
  thread_local std::map<std::tuple<std::string, std::string, std::string>, Engine> engines;
  auto key = std::make_tuple(o.tessdata, o.language, o.whitelist);
  auto it = engines.find(key);
  if (it != engines.end()) return *it->second;

  CheckTessdata(o);
  Engine api(new tesseract::TessBaseAPI());
  if (api->Init(o.tessdata.c_str(), o.language.c_str(), tesseract::OEM_LSTM_ONLY) != 0) {
    throw common::InputError(o.tessdata + "/" + o.language + ".traineddata", "ridges.text.ocr.tessdata", o.tessdata,
                     "Tesseract could not initialise with this language data");
  }
  api->SetVariable("tessedit_char_whitelist", o.whitelist.c_str());
  api->SetVariable("debug_file", "/dev/null");
  return *engines.emplace(std::move(key), std::move(api)).first->second;
}

}  // namespace

namespace {

// Whitespace runs collapsed to single spaces, trimmed.
std::string Normalize(const std::string& text) {
  std::string out;
  bool space = false;
  for (char c : text) {
    const bool ws = c == ' ' || c == '\n' || c == '\t' || c == '\r' || c == '\f';
    if (ws) {
      space = !out.empty();
      continue;
    }
    if (space) out += ' ';
    space = false;
    out += c;
  }
  return out;
}

// Tesseract's UTF-8 text of `image` with this thread's engine.
std::string RawText(const cv::Mat& image, int psm, const OcrOptions& o) {
  CV_Assert(image.type() == CV_8UC1);
  if (image.empty()) return "";
  tesseract::TessBaseAPI& api = ThreadEngine(o);
  api.SetPageSegMode(static_cast<tesseract::PageSegMode>(psm));
  const cv::Mat img = image.isContinuous() ? image : image.clone();
  api.SetImage(img.data, img.cols, img.rows, 1, static_cast<int>(img.step));
  api.SetSourceResolution(300);
  std::unique_ptr<char[]> text(api.GetUTF8Text());
  api.Clear();
  return text ? std::string(text.get()) : std::string();
}

}  // namespace

std::string Recognize(const cv::Mat& image, int psm, const OcrOptions& o) {
  return Normalize(RawText(image, psm, o));
}

std::vector<LayoutBlock> LayoutTextBlocks(const cv::Mat& image, const OcrOptions& o) {
  CV_Assert(image.empty() || image.type() == CV_8UC1);
  std::vector<LayoutBlock> blocks;
  if (image.empty()) return blocks;
  tesseract::TessBaseAPI& api = ThreadEngine(o);
  api.SetPageSegMode(tesseract::PSM_AUTO_ONLY);
  const cv::Mat img = image.isContinuous() ? image : image.clone();
  api.SetImage(img.data, img.cols, img.rows, 1, static_cast<int>(img.step));
  api.SetSourceResolution(300);
  std::unique_ptr<tesseract::PageIterator> it(api.AnalyseLayout());
  if (it) {
    bool more = true;
    while (more) {
      // Horizontal text only: vertical text cannot be read as a block of rows.
      const tesseract::PolyBlockType type = it->BlockType();
      const bool text = PTIsTextType(type) && type != tesseract::PT_VERTICAL_TEXT;
      int l = 0, t = 0, r = 0, b = 0;
      const bool boxed = it->BoundingBox(tesseract::RIL_BLOCK, &l, &t, &r, &b);
      // Count the block's lines, leaving the iterator on its last line.
      int lines = 0;
      while (true) {
        ++lines;
        if (it->IsAtFinalElement(tesseract::RIL_BLOCK, tesseract::RIL_TEXTLINE)) break;
        if (!it->Next(tesseract::RIL_TEXTLINE)) break;
      }
      if (text && boxed && r > l && b > t) {
        blocks.push_back({cv::Rect(l, t, r - l, b - t), lines, static_cast<double>(b - t) / lines});
      }
      more = it->Next(tesseract::RIL_BLOCK);
    }
  }
  it.reset();
  api.Clear();
  return blocks;
}

std::vector<std::string> RecognizeLines(const cv::Mat& image, int psm, const OcrOptions& o) {
  std::vector<std::string> lines;
  const std::string text = RawText(image, psm, o);
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = Normalize(text.substr(start, end - start));
    if (!line.empty()) lines.push_back(std::move(line));
    start = end + 1;
  }
  return lines;
}

}  // namespace splintr::text
