#include "splintr/scene.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <optional>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/errors.h"
#include "common/file.h"
#include "common/log.h"
#include "common/stderr_capture.h"

namespace splintr {

void ImageLimits::Visit(common::OptionsVisitor& v) {
  v.Field("max_pixels", &max_pixels,
          "pixels of one image, read from its header before decoding, [1, 268435456] (4096 x 4096: 3.2x the "
          "Logitech C910's 5 MP still)");
  v.Field("max_side", &max_side, "width or height of one image in px, [1, 32767] (HoughLinesP's 16.16 fixed point)");
  v.Field("max_fused_width", &max_fused_width,
          "width of a fused scene in px, [1, 32767] (16384 = 25 views of 640 px; the thesis fuses 2)");
}

std::string ImageLimits::Validate() const {
  return common::FirstError({common::CheckRange("max_pixels", max_pixels, 1, 268435456),
                             common::CheckRange("max_side", max_side, 1, 32767),
                             common::CheckRange("max_fused_width", max_fused_width, 1, 32767)});
}

namespace {

uint32_t BigEndian(const std::string& b, size_t at, int bytes) {
  uint32_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | static_cast<unsigned char>(b[at + i]);
  return v;
}

// Width and height from a PNG's IHDR or a JPEG's start-of-frame marker, without decoding
// (nullopt for other formats or when the header is not found: the decoder then decides).
// Our own few lines rather than cv::imread with IMREAD_REDUCED_* (which still decodes) or a
// second decoder library: the two formats SPLINTR reads from a camera or the renderer keep
// their size at a fixed, documented place (PNG 1.2 §11.2.2; JPEG ITU T.81 §B.2.2).
std::optional<cv::Size> HeaderSize(const std::string& b) {
  static const char kPng[] = "\x89PNG\r\n\x1a\n";
  if (b.size() >= 24 && b.compare(0, 8, kPng, 8) == 0 && b.compare(12, 4, "IHDR") == 0) {
    return cv::Size(static_cast<int>(std::min<uint32_t>(BigEndian(b, 16, 4), INT32_MAX)),
                    static_cast<int>(std::min<uint32_t>(BigEndian(b, 20, 4), INT32_MAX)));
  }
  if (b.size() < 4 || static_cast<unsigned char>(b[0]) != 0xFF || static_cast<unsigned char>(b[1]) != 0xD8) {
    return std::nullopt;
  }
  size_t i = 2;
  while (i + 4 <= b.size()) {
    if (static_cast<unsigned char>(b[i]) != 0xFF) return std::nullopt;
    const unsigned char marker = static_cast<unsigned char>(b[i + 1]);
    if (marker == 0xFF) {  // fill byte
      ++i;
      continue;
    }
    if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD8)) {  // no length
      i += 2;
      continue;
    }
    if (marker == 0xDA || marker == 0xD9) return std::nullopt;  // scan data before any frame
    const uint32_t length = BigEndian(b, i + 2, 2);
    const bool frame = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (frame && i + 9 <= b.size()) {
      return cv::Size(static_cast<int>(BigEndian(b, i + 7, 2)), static_cast<int>(BigEndian(b, i + 5, 2)));
    }
    if (length < 2) return std::nullopt;
    i += 2 + length;
  }
  return std::nullopt;
}

void CheckSize(const std::string& path, cv::Size size, const ImageLimits& limits) {
  const std::string value = std::to_string(size.width) + "x" + std::to_string(size.height);
  if (size.width > limits.max_side || size.height > limits.max_side) {
    throw common::InputError(path, "images.max_side", value,
                             "image side exceeds the limit of " + std::to_string(limits.max_side) + " px");
  }
  if (static_cast<int64_t>(size.width) * size.height > limits.max_pixels) {
    throw common::InputError(path, "images.max_pixels", value,
                             "image exceeds the limit of " + std::to_string(limits.max_pixels) + " pixels");
  }
}

}  // namespace

std::shared_ptr<const void> SceneCache::GetOrCompute(const std::string& key,
                                                     const std::function<std::shared_ptr<const void>()>& make) {
  std::shared_ptr<Entry> entry;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    std::shared_ptr<Entry>& slot = values_[key];
    if (!slot) slot = std::make_shared<Entry>();
    entry = slot;
  }
  // Outside the map's lock: other keys go on while this one is computed. A throwing `make`
  // leaves the entry unset for the next caller.
  std::call_once(entry->once, [&] { entry->value = make(); });
  return entry->value;
}

cv::Mat ToBgr8(const cv::Mat& image, const std::string& what) {
  if (image.empty()) throw common::InputError(what, "", "", "empty image");
  cv::Mat img = image;
  if (img.depth() == CV_16U) {
    img.convertTo(img, CV_8U, 1.0 / 257.0);
  } else if (img.depth() != CV_8U) {
    throw common::InputError(what, "", "", "unsupported image depth (need 8 or 16 bit)");
  }
  cv::Mat out;
  switch (img.channels()) {
    case 1: cv::cvtColor(img, out, cv::COLOR_GRAY2BGR); break;
    case 3: out = img; break;
    case 4: cv::cvtColor(img, out, cv::COLOR_BGRA2BGR); break;
    default: throw common::InputError(what, "", std::to_string(img.channels()), "unsupported channel count");
  }
  return out;
}

cv::Mat ReadImage(const std::string& path, const ImageLimits& limits) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw common::InputError(path, "", "", "no such image file");
  const std::string bytes = common::ReadFile(path);
  const std::optional<cv::Size> header = HeaderSize(bytes);
  if (header) CheckSize(path, *header, limits);
  const bool jpeg = bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0xFF &&
                    static_cast<unsigned char>(bytes[1]) == 0xD8;
  cv::Mat img;
  std::string printed;
  {
    common::StderrCapture capture;
    try {
      // From the file, not imdecode: libjpeg's file source warns on a truncated file, the
      // memory source OpenCV uses for imdecode stops without a word.
      img = cv::imread(path, cv::IMREAD_UNCHANGED);
    } catch (const cv::Exception& e) {
      img.release();
      printed = e.err;
    }
    const std::string more = capture.Finish();
    printed = printed.empty() ? more : (more.empty() ? printed : more + "; " + printed);
  }
  const std::string said = printed.empty() ? "" : " (decoder: " + printed + ")";
  if (img.empty()) throw common::InputError(path, "", "", "cannot read image (corrupt or not an image)" + said);
  // libjpeg pads a truncated or damaged file with grey and only warns: a decode check, and
  // the end-of-image marker (ITU T.81 §B.2.1) must be there.
  if (jpeg && !printed.empty()) throw common::InputError(path, "", "", "corrupt or truncated JPEG" + said);
  if (jpeg && bytes.rfind("\xFF\xD9") == std::string::npos) {
    throw common::InputError(path, "", "", "truncated JPEG (no end-of-image marker)");
  }
  if (!printed.empty()) common::Log(common::LogLevel::kDebug, path + ": image decoder: " + printed);
  CheckSize(path, img.size(), limits);  // formats without a header check
  return ToBgr8(img, path);
}

Scene LoadScene(const std::vector<std::string>& paths, const std::vector<std::string>& hi_paths,
                const ImageLimits& limits) {
  if (paths.empty()) throw common::InputError("<arguments>", "images", "", "no image given");
  if (!hi_paths.empty() && hi_paths.size() != paths.size()) {
    throw common::InputError("<arguments>", "hi", std::to_string(hi_paths.size()),
                     "need one high-resolution image per view (" + std::to_string(paths.size()) + ")");
  }
  Scene scene;
  for (size_t i = 0; i < paths.size(); ++i) {
    View v;
    v.image = ReadImage(paths[i], limits);
    if (!hi_paths.empty()) v.image_hi = ReadImage(hi_paths[i], limits);
    scene.views.push_back(std::move(v));
  }
  return scene;
}

namespace {
// Side-by-side concatenation at a common height; records each view's rectangle. Throws
// common::InputError when the fused width would exceed `max_width`.
cv::Mat Concat(const std::vector<cv::Mat>& images, std::vector<cv::Rect>* rects, int max_width,
               const std::string& what) {
  const int h = images.front().rows;
  int64_t width = 0;
  for (const cv::Mat& img : images) {
    width += img.rows == h ? img.cols : std::max<int64_t>(1, std::llround(img.cols * double(h) / img.rows));
  }
  if (width > max_width) {
    throw common::InputError(what, "images.max_fused_width", std::to_string(width),
                             "fused scene of " + std::to_string(images.size()) + " views exceeds the limit of " +
                                 std::to_string(max_width) + " px");
  }
  std::vector<cv::Mat> scaled;
  int x = 0;
  for (const cv::Mat& img : images) {
    cv::Mat s = img;
    if (img.rows != h) {
      const int w = std::max(1, static_cast<int>(std::lround(img.cols * double(h) / img.rows)));
      cv::resize(img, s, cv::Size(w, h), 0, 0, cv::INTER_AREA);
    }
    rects->emplace_back(x, 0, s.cols, h);
    x += s.cols;
    scaled.push_back(s);
  }
  cv::Mat out;
  if (scaled.size() == 1) {
    out = scaled.front();
  } else {
    cv::hconcat(scaled, out);
  }
  return out;
}
}  // namespace

FusedScene Fuse(const Scene& scene, const ImageLimits& limits) {
  if (scene.views.empty()) throw common::InputError("<scene>", "views", "", "a scene needs at least one view");
  std::vector<cv::Mat> lo, hi;
  bool all_hi = true;
  for (size_t i = 0; i < scene.views.size(); ++i) {
    const std::string what = "<scene view " + std::to_string(i) + ">";
    if (!scene.views[i].image.empty()) CheckSize(what, scene.views[i].image.size(), limits);
    if (!scene.views[i].image_hi.empty()) CheckSize(what + " (high resolution)", scene.views[i].image_hi.size(), limits);
    lo.push_back(ToBgr8(scene.views[i].image, what));
    if (scene.views[i].image_hi.empty()) {
      all_hi = false;
    } else {
      hi.push_back(ToBgr8(scene.views[i].image_hi, what + " (high resolution)"));
    }
  }
  FusedScene f;
  f.bgr = Concat(lo, &f.views, limits.max_fused_width, "<scene>");
  cv::cvtColor(f.bgr, f.gray, cv::COLOR_BGR2GRAY);
  if (all_hi) f.bgr_hi = Concat(hi, &f.views_hi, limits.max_fused_width, "<scene> (high resolution)");
  return f;
}

}  // namespace splintr
