// Deterministic synthetic images for tests, benchmarks and the demo: textured patches,
// hallway-like places, warped pastes, line grids. Every draw comes from the seed given.
// A separate library (splintr_synthetic), never linked into the core.
#pragma once

#include <cstdint>

#include <opencv2/core.hpp>

namespace splintr::synthetic {

// A strongly textured patch (random rectangles, ellipses, strokes and glyphs on a
// coloured background): rich in SIFT keypoints, unique per seed.
cv::Mat TexturedPatch(cv::Size size, uint64_t seed);

// A hallway-like place: a painted wall with a door, a frame, a few posters and a floor
// strip. Different seeds give different places.
cv::Mat Place(cv::Size size, uint64_t seed);

// The same scene seen again: shifted by (dx, dy) px, rotated by angle_deg about the centre,
// scaled, plus Gaussian pixel noise of `noise_sigma` grey levels (seeded).
cv::Mat Revisit(const cv::Mat& image, double dx, double dy, double angle_deg, double scale, double noise_sigma,
                uint64_t seed);

// Pastes `patch` into `scene` centred at `center`, rotated by angle_deg and scaled.
void PasteWarped(cv::Mat& scene, const cv::Mat& patch, cv::Point2f center, double angle_deg, double scale);

// A grid of dark lines on a light background, rotated by angle_deg.
cv::Mat LineGrid(cv::Size size, int spacing, double angle_deg, int thickness = 2);

// The image with every hue shifted by `delta` (OpenCV hue units, 0-180).
cv::Mat HueShift(const cv::Mat& bgr, int delta);

}  // namespace splintr::synthetic
