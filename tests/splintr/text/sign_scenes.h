// Synthetic signs for the text ridge's tests and benchmark: room plates, name plates and
// posters rendered with cv::freetype in DejaVu fonts onto painted walls, cinder block and
// doors, at 1600x1200, then downsampled with INTER_AREA to 640x480 as the robot does.
// Every draw comes from the seed given.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace splintr::text::testing {

enum class Background { kPaint, kCinderBlock, kDoor, kCarpet };
const char* BackgroundName(Background b);

struct SignSpec {
  std::vector<std::string> lines;         // text lines, top to bottom
  std::string font = "DejaVuSans-Bold.ttf";  // file in /usr/share/fonts/truetype/dejavu
  cv::Scalar plate_bgr{40, 40, 40};        // plate colour
  cv::Scalar ink_bgr{235, 235, 235};       // text colour
  double width_frac = 0.15;                // plate width / image width, [0.05, 0.25]
  cv::Point2d center_frac{0.5, 0.4};       // plate centre / image size
  double angle_deg = 0;                    // in-plane rotation
  double perspective = 0;                  // corner jitter / plate width, [0, 0.1]
  double blur_sigma = 0;                   // Gaussian blur at 1600x1200, px
  double noise_sigma = 0;                  // Gaussian noise at 1600x1200, grey levels
  double light = 1.0;                      // overall gain
  double light_gradient = 0;               // extra gain from left to right edge, e.g. -0.3
  Background background = Background::kPaint;
  uint64_t seed = 1;
};

struct SignScene {
  cv::Mat hi;  // 1600x1200 BGR
  cv::Mat lo;  // 640x480 BGR (INTER_AREA)
};

// A background of `size` (no text).
cv::Mat RenderBackground(Background b, cv::Size size, uint64_t seed);

// The sign on its background, with rotation, perspective, blur, noise and lighting.
SignScene RenderSign(const SignSpec& spec);

// A scene with no text at all: background, lighting and noise only.
SignScene RenderNoText(Background b, double light, double noise_sigma, uint64_t seed);

// Issue 5's sign texts at each plate width of `widths` (fractions of the image width, up to
// 0.9), on paint, with mild seeded rotation (+-5 deg), blur and noise (issue 17).
std::vector<SignSpec> ScaleSet(const std::vector<double>& widths, uint64_t seed);

// A notice board (cork) with a dense printed flyer pinned slightly askew: a headline and a
// paragraph in DejaVu Serif; `lines` receives the text lines (issue 17).
SignScene RenderNoticeBoard(uint64_t seed, std::vector<std::string>* lines);

// A printed page of small body text (twelve lines, serif) filling most of the view on a
// desk, turned by 4-9 degrees either way (seeded): a slanted page, the case of
// ridges.text.layout.deskew. Its lines go to `lines`.
SignScene RenderTurnedPage(uint64_t seed, std::vector<std::string>* lines);

// The measurement sets: `count` seeded variations over the sign texts of the issue
// (room plates 515 / 412B, name plates, posters) and all backgrounds.
std::vector<SignSpec> TextSet(int count, uint64_t seed);

}  // namespace splintr::text::testing

namespace splintr::text {
class Dictionary;
}

namespace splintr::text::testing {

// The words of a sign the validation rules can keep (KeepWord true), split by kind.
struct TruthWords {
  std::vector<std::string> numbers;  // words with a digit: "515", "412B", "210"
  std::vector<std::string> words;    // dictionary words: "ROBOTICS", "Science"
};
TruthWords KeepableWords(const SignSpec& spec, const Dictionary& dictionary);

// Counts for word recall: words of `truth` found among the words of `sentences`.
struct RecallCount {
  int numbers = 0, numbers_found = 0, words = 0, words_found = 0;
  void Add(const TruthWords& truth, const std::vector<std::string>& sentences);
  double NumberRecall() const { return numbers ? double(numbers_found) / numbers : 0; }
  double WordRecall() const { return words ? double(words_found) / words : 0; }
};

// The no-text set: plain walls, cinder block close up, textured carpet and a door without
// a sign, seeded
// variations of lighting and noise.
std::vector<SignScene> NoTextSet(int per_background, uint64_t seed);

}  // namespace splintr::text::testing
