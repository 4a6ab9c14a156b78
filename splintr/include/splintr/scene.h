// A scene: what SPLINTR sees at one location. One or more views, each a low-resolution
// image (the ridges' input, 640x480 from the robot) and optionally its high-resolution
// companion (1600x1200, used by the text ridge's focus of attention, thesis §3.4.2).
// Nothing else: no pose, no labels.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "common/options.h"

namespace splintr {

// Limits on what an image file or a fused scene may be (issue 14): beyond them a clean
// common::InputError, never an allocation failure or a crash inside OpenCV. Configured as the
// `images:` section of the configuration.
struct ImageLimits {
  // Pixels of one image, checked from the PNG/JPEG header before decoding. 16,777,216
  // (4096 x 4096): 3.2x the Logitech C910's largest still (2592 x 1944 = 5.0 MP, Logitech
  // datasheet); our views are 640 x 480 and 1600 x 1200. [1, 268435456]
  int max_pixels = 4096 * 4096;
  // Width or height of one image, px. 16384. [1, 32767]: OpenCV's HoughLinesP walks lines in
  // 16.16 fixed point (x << 16 in an int), which overflows from 32768 px.
  int max_side = 16384;
  // Width of a fused scene (views side by side), low or high resolution, px. 16384 = 25 views
  // of 640 px (the thesis fuses 2, the robot takes 4 per stop, §4.2.1). [1, 32767], as max_side.
  int max_fused_width = 16384;
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

struct View {
  cv::Mat image;     // CV_8UC3 BGR, low resolution
  cv::Mat image_hi;  // CV_8UC3 BGR, same view at high resolution; may be empty
};

struct Scene {
  std::vector<View> views;  // left to right, e.g. {left, right} as in thesis §4.2.1
};

// Intermediate results computed once per scene and shared between ridges (the SIFT
// features of the keypoint and object ridges). Thread-safe.
class SceneCache {
 public:
  // The value stored under `key`, computed by `make` on first use. Thread-safe; ridges
  // extracting in parallel wait only for the key they need (each key computed once).
  std::shared_ptr<const void> GetOrCompute(const std::string& key,
                                           const std::function<std::shared_ptr<const void>()>& make);

 private:
  struct Entry {
    std::once_flag once;
    std::shared_ptr<const void> value;
  };
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<Entry>> values_;
};

// The views fused side by side (thesis §4.2.1, Fig. 4.7c), as the ridges consume them.
struct FusedScene {
  cv::Mat bgr;                        // fused low-resolution image, CV_8UC3
  cv::Mat gray;                       // bgr as CV_8UC1
  cv::Mat bgr_hi;                     // fused high-resolution image, or empty
  std::vector<cv::Rect> views;        // each view's rectangle in bgr
  std::vector<cv::Rect> views_hi;     // each view's rectangle in bgr_hi (when present)
  std::shared_ptr<SceneCache> cache = std::make_shared<SceneCache>();
};

// Fuses the views. Views of different heights are scaled to the first view's height.
// High-resolution images are used only when every view has one. Throws common::InputError on an
// empty scene, an empty or unsupported image, or a fused width beyond `limits`.
FusedScene Fuse(const Scene& scene, const ImageLimits& limits = {});

// Reads an image file as 8-bit BGR (grey and BGRA are converted). Throws common::InputError naming
// the path when it is missing, unreadable, empty, corrupt or truncated (a JPEG whose decoder
// warned, e.g. "Premature end of JPEG file"), or beyond `limits` (PNG and JPEG sizes are read
// from the header, before decoding). What the image libraries print while decoding is captured:
// folded into the error, or logged (common::Log, debug) when the image decoded cleanly.
cv::Mat ReadImage(const std::string& path, const ImageLimits& limits = {});

// A scene from image paths, one view each, with optional high-resolution companions
// (`hi_paths` empty, or one per view).
Scene LoadScene(const std::vector<std::string>& paths, const std::vector<std::string>& hi_paths = {},
                const ImageLimits& limits = {});

// Converts any 1/3/4-channel 8/16-bit image to CV_8UC3 BGR. `what` names it in errors.
cv::Mat ToBgr8(const cv::Mat& image, const std::string& what);

}  // namespace splintr
