// Synthetic cascade training data for the tests: a light square with a dark cross (the
// "object") and textured backgrounds drawn with OpenCV, all from seeded cv::RNG.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace splintr::cascade::testing {

// Draws the object into `img` filling the square `box`.
void DrawObject(cv::Mat* img, const cv::Rect& box, cv::RNG& rng);
// A window-size positive: the object drawn large, jittered and scaled down to `window`.
cv::Mat PositiveWindow(cv::Size window, cv::RNG& rng);
// A grey background of random shapes, lines, blobs and noise (no object).
cv::Mat Texture(cv::Size size, cv::RNG& rng);

// A held-out frame: a texture with the object at `*box` (side in [min_side, max_side]).
cv::Mat FrameWithObject(cv::Size size, int min_side, int max_side, cv::RNG& rng, cv::Rect* box);

// Writes `count` positives as DIR/pos.vec and `images` textures as DIR/bg/*.png plus
// DIR/bg.txt; returns nothing, paths are DIR/pos.vec and DIR/bg.txt.
void WriteTrainingSet(const std::string& dir, cv::Size window, int count, int images, cv::Size image_size,
                      uint64_t seed);

}  // namespace splintr::cascade::testing
