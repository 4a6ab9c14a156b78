// The image side of the webcam sensor model (options: sim/camera/sensor_model.h): what a
// Logitech C910 does to the pinhole render before the robot's software sees the frame. Each
// stage is a function of images (unit-tested alone); sim::WebcamModel chains them in the
// order light meets them and carries the auto exposure from one capture to the next. The
// renderer hands it the pinhole render in floating point (headroom above white) and its
// labels; it returns the frames the robot reads.
//
// Images: linear images are CV_32FC3 BGR (or CV_32FC1) of relative radiance, 1 = the sensor's
// full well at exposure 1 (sensor_model.h, "Radiometric convention"). Pixel coordinates are
// sim::Intrinsics': (0, 0) the top-left corner of the first pixel (OpenCV's cv::remap and
// cv::undistort put pixel centres on integers; the functions convert).
#pragma once

#include <cstdint>

#include <glm/glm.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/camera/camera.h"

namespace sim {

// ---- Tone curve: sRGB (IEC 61966-2-1) ----------------------------------------------------
// Encoded value -> linear, and back. Above 1 both continue the power branch (the render's
// headroom), below 0 they clamp to 0.
double SrgbDecode(double encoded);
double SrgbEncode(double linear);
// Linear BGR (any range) -> 8-bit BGR: clamped to [0, 1], sRGB-encoded, rounded to the
// nearest of 256 levels (exactly: by the level boundaries in the linear domain).
cv::Mat ToneMap8(const cv::Mat& linear);

// ---- Lens: Brown–Conrady radial distortion -----------------------------------------------
// Normalised image coordinates (x, y) = ((u − cx) / fx, (v − cy) / fy): distorted
// x_d = x_u (1 + k1 r² + k2 r⁴) with r² = |x_u|², and its inverse (Newton on the radius;
// the distortion must be monotone over the radii asked: sim::DistortionFolds).
glm::dvec2 DistortNormalized(glm::dvec2 x_u, double k1, double k2);
glm::dvec2 UndistortNormalized(glm::dvec2 x_d, double k1, double k2);
// The distorted image of a pinhole image `pinhole` taken with intrinsics `K_pinhole`, as a
// camera with intrinsics K and distortion k1, k2 sees it (bilinear; labels: pass nearest).
// K_pinhole may have a shorter focal length than K, to cover a barrel lens's wider field.
cv::Mat Distort(const cv::Mat& pinhole, const Intrinsics& K_pinhole, const Intrinsics& K, double k1, double k2,
                int interpolation = cv::INTER_LINEAR);
// The robot's undistortion of a frame of the camera (K, k1, k2): cv::undistort (images) or
// its maps with nearest sampling (labels, interpolation = cv::INTER_NEAREST), to the pinhole
// image with intrinsics K.
cv::Mat Undistort(const cv::Mat& distorted, const Intrinsics& K, double k1, double k2,
                  int interpolation = cv::INTER_LINEAR);

// ---- Vignetting -----------------------------------------------------------------------------
// The factor V = 1 − s (1 − cos⁴θ) per pixel of an image with intrinsics K (CV_32FC1), θ the
// field angle of the pixel's ray (through the undistorted point when `distortion` is on).
cv::Mat VignettingMap(const Intrinsics& K, const VignettingOptions& o, const LensDistortionOptions& distortion);

// ---- Motion blur ----------------------------------------------------------------------------
// The image displacement, px over the exposure, of the point seen at pixel `uv_px` of a
// camera with intrinsics K mounted at X_RC on a base moving as `motion` (yaw rate about z_R,
// speed along x_R), for a scene at depth `depth_m` along the optical axis (the rotational
// part does not depend on it): the motion field (Longuet-Higgins & Prazdny 1980) times the
// exposure time.
glm::dvec2 BlurDisplacementPx(glm::dvec2 uv_px, const Intrinsics& K, const glm::mat4& X_RC,
                              const CaptureMotion& motion, double exposure_s, double depth_m);
// The longest displacement at the image's corners and edge midpoints, px.
double MaxBlurPx(const Intrinsics& K, const glm::mat4& X_RC, const CaptureMotion& motion, double exposure_s,
                 double depth_m);
// `linear` averaged along the displacement over ±half the exposure (symmetric about the
// render, the mid-exposure view); returned unchanged when MaxBlurPx < o.min_px.
cv::Mat MotionBlur(const cv::Mat& linear, const Intrinsics& K, const glm::mat4& X_RC, const CaptureMotion& motion,
                   double exposure_s, const MotionBlurOptions& o);

// ---- Sensor ----------------------------------------------------------------------------------
// Exposure and read-out (EMVA 1288): electrons μe = linear · time_rel · full_well (clipped at
// the full well), shot noise (variance μe) and read noise (σ²) drawn as one Gaussian of their
// summed variance, seeded per row from `seed`; output linear DN = electrons · gain / full_well,
// clipped to [0, 1]. With noise off: min(linear · time_rel, 1) · gain, clipped.
cv::Mat Expose(const cv::Mat& linear, double time_rel, double gain, const SensorNoiseOptions& o, uint64_t seed);
// Expose then ToneMap8 in one pass, equal to ToneMap8(Expose(...)) value for value (what the
// camera model does per frame; eight values at a time where the CPU has AVX2).
cv::Mat ExposeToneMap8(const cv::Mat& linear, double time_rel, double gain, const SensorNoiseOptions& o, uint64_t seed);

// ---- Auto exposure ---------------------------------------------------------------------------
// The AE's view of a frame: linear luminance (Rec. 709 weights on linear BGR) averaged down to
// 64x48 (CV_32FC1).
cv::Mat MeteringImage(const cv::Mat& linear);
// The metered output luma at total exposure E (time · gain): the mean (or centre-weighted
// mean) of sRGB-encoded min(E · Y, 1) over the metering image, in [0, 1].
double MeteredLuma(const cv::Mat& meter, double exposure, const AutoExposureOptions& o);
// One streamed frame's AE correction: outside the stable band, E ← E · (decode(target) /
// decode(metered))^rate, clamped to [min_exposure, max_exposure].
double AutoExposureStep(const cv::Mat& meter, double exposure, const AutoExposureOptions& o, double min_exposure,
                        double max_exposure);

// ---- JPEG -------------------------------------------------------------------------------------
// cv::imencode(".jpg", IMWRITE_JPEG_QUALITY = quality) then cv::imdecode: what the robot
// decodes from the camera's MJPEG frame.
cv::Mat JpegRoundTrip(const cv::Mat& bgr8, int quality);

// ---- The camera -------------------------------------------------------------------------------
// What the webcam carries from one capture to the next: its auto exposure.
struct WebcamState {
  bool streaming = false;   // false after power-on or Reset: the next capture's AE settles on
                            // its own view first (the camera was looking at it long enough)
  double exposure = 1.0;    // total exposure E = exposure time / exposure_time_s · gain
  double time_s = -1.0;     // simulated time of the last capture, s
  cv::Mat meter;            // the last capture's metering image (MeteringImage)
  long frames = 0;          // AE frames streamed since power-on
};

// One capture's result.
struct WebcamFrame {
  cv::Mat rgb_hi;           // delivered frame at the render size, CV_8UC3 (empty unless high_res)
  cv::Mat rgb;              // at the output size, CV_8UC3 (INTER_AREA from rgb_hi)
  cv::Mat labels;           // aligned with rgb, CV_16UC1
  double exposure = 1.0;    // the capture's total exposure E
  double exposure_time_s = 0.0;  // its exposure time
};

class WebcamModel {
 public:
  // The shader's scale on radiance, 1 / kHeadroom: values up to kHeadroom times the
  // exposure-1 white survive the render's clamp (sRGB-encoded: 28x in linear).
  static constexpr float kHeadroom = 4.0f;

  // `webcam` is a colour camera with sensor_model.ideal false (asserted). Precomputes the
  // lens maps at the render size.
  explicit WebcamModel(const CameraConfig& webcam);

  // The intrinsics the pinhole render must use at w x h: the camera's, with the focal length
  // shortened for a barrel lens so the render covers the distorted frame's corners.
  Intrinsics PinholeIntrinsics(int w, int h) const;

  // One capture: `render` CV_32FC4 RGBA at the render size as GL reads it back (the shader's
  // value, scaled by 1 / kHeadroom), `labels` CV_16UC1 aligned with it; `motion` the camera's at the capture;
  // `seed` the noise seed. Advances the state.
  WebcamFrame Capture(const cv::Mat& render, const cv::Mat& labels, const CaptureMotion& motion, uint64_t seed);

  // An id image at the render size (labels, surface classes) through the frame's geometric
  // stages only (lens, undistortion, downsampling; nearest sampling), aligned with `rgb`.
  cv::Mat Geometry(const cv::Mat& ids) const;

  const WebcamState& state() const { return state_; }
  void set_state(const WebcamState& s) { state_ = s; }
  void Reset() { state_ = WebcamState{}; }

 private:
  // The capture's total exposure: manual, or the AE after the frames streamed since the
  // previous capture (its view cross-faded into this one's).
  double Exposure(const cv::Mat& meter, const CaptureMotion& motion);
  // `in` through the lens's precomputed maps: distort (Distort's) or undistort (those of
  // cv::undistort: initUndistortRectifyMap, constant border).
  cv::Mat Remap(const cv::Mat& in, bool distort, int interpolation) const;

  CameraConfig camera_;
  Intrinsics K_;            // the camera's intrinsics at the render size
  Intrinsics K_pinhole_;    // the pinhole render's
  cv::Mat vignetting_;      // CV_32FC1 at the render size, empty when off
  cv::Mat distort_x_, distort_y_;      // Distort's maps at the render size (lens on)
  cv::Mat undistort_x_, undistort_y_;  // the undistortion's (lens and undistort on)
  WebcamState state_;
};

}  // namespace sim
