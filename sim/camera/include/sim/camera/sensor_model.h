// sim::WebcamSensorModel — the options of the webcam's image formation beyond the pinhole: what
// a Logitech HD Pro Webcam C910 (the thesis's camera, §4.2.1, §5.2.6) does to the light between
// the scene and the frame the robot's software reads. sim/render applies it (webcam_model.h);
// this header only describes it, so sim/config and scenarios can load and dump it.
//
// The stages, in the order light meets them (each an option with its default and source):
//   motion blur     the camera's motion over the exposure (robot turn rate and speed)
//   lens distortion Brown–Conrady k1, k2 (off by default; see LensDistortionOptions)
//   vignetting      cos⁴ falloff, partly corrected by the ISP
//   exposure        manual (the thesis's setting) or auto exposure with per-frame lag
//   sensor noise    Poisson shot noise + Gaussian read noise in electrons (EMVA 1288)
//   tone curve      sRGB (IEC 61966-2-1), quantised to 8 bits
//   JPEG            the camera's MJPEG at a fixed quality (UVC webcams deliver 1600x1200 so)
//   undistortion    what the robot's software would do (cv::undistort), off by default
//
// Radiometric convention: the renderer's value of a pixel at exposure 1 (what the ideal camera
// shows, in [0, 1]) is read as an sRGB-encoded value; its sRGB decoding is the pixel's relative
// linear radiance, 1 = the sensor's full well at exposure 1 and gain 1. So the model with every
// stage off gives back the ideal camera's image.
//
// `ideal: true` switches the whole model off: today's perfect pinhole (exposure × gain on the
// rendered value, optional Gaussian noise_sigma, no lens, sensor, tone or JPEG model).
#pragma once

#include <string>

#include "common/options.h"

namespace sim {

// Auto exposure of the camera's ISP: meters each streamed frame and moves the exposure a
// fraction of the way to the target per frame, so the exposure lags a change of view.
struct AutoExposureOptions {
  // Thesis §6 ("Text Detection and Recognition"): "We deactivated the camera's automatic
  // light adjustment feature". Logitech's name for it is RightLight, and with RightLight off
  // the exposure is set by hand (Logitech Webcam Software help, Advanced Settings: "If you
  // disable RightLight, use the sliders to adjust the image settings manually"). So the
  // thesis's C910 ran at a fixed exposure: off by default.
  bool enabled = false;
  enum class Metering { kMean, kCenterWeighted };
  Metering metering = Metering::kCenterWeighted;  // mean | center_weighted (ours)
  double center_sigma = 0.5;     // centre-weighted metering: Gaussian weight with this σ, as a
                                 // fraction of the half-diagonal, [0.05, 10] (ours)
  double target = 0.424;         // metered mean output luma to reach, [0.05, 0.95]: 108/255, the
                                 // middle of OmniVision's default AEC stable range 0x63–0x75
                                 // (OV7670 datasheet, registers AEB and AEW)
  double stable_band = 0.035;    // no correction while |metered − target| <= this, [0, 0.5]:
                                 // half that range (9/255)
  double rate = 0.15;            // fraction of the log-exposure error corrected per frame, (0, 1]
                                 // (ours: 90% of a step in 14 frames, half a second at 30 fps)
  double min_exposure_time_s = 1e-4;  // shortest exposure, s, [1e-6, 1] (Logitech Webcam
                                      // Software help: "up to 1/10000 second")
  double max_gain = 8.0;         // analogue gain the AE may add once the exposure time is the
                                 // frame time, [1, 64] (ours: 18 dB, typical of webcam sensors)
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

// Vignetting: natural cos⁴ falloff of the irradiance with the field angle θ, of which the
// ISP's lens-shading correction leaves the fraction `strength`: V(θ) = 1 − s·(1 − cos⁴θ).
struct VignettingOptions {
  bool enabled = true;
  double strength = 0.5;         // [0, 1]; 0 = none, 1 = the full cos⁴ law (ours: no measurement
                                 // of a C910 is published; at its 39° corner 0.68 of the centre)
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

// Sensor noise in the linear domain, the EMVA 1288 model: the signal is μe = (relative radiance)
// · (exposure time / exposure_time_s) · full_well_e electrons, Poisson distributed (shot
// noise), plus Gaussian read noise; the output y = K·(e + read) with K = gain / full_well_e,
// so σy² = K²·σread² + K·μy (EMVA 1288, the linear camera model).
struct SensorNoiseOptions {
  bool enabled = true;
  double full_well_e = 6000.0;   // electrons at saturation, [100, 1e6] (ours: typical of the
                                 // 1.4–2.2 µm pixels of webcam sensors of the C910's time; its
                                 // sensor's datasheet is not public)
  double read_noise_e = 3.0;     // temporal dark noise, electrons rms, [0, 1000] (ours, same)
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

// Motion blur: the image moves during the exposure when the robot still turns or drives at
// the capture (CaptureMotion). The render is the mid-exposure view; the blur is the mean of
// the view shifted along the motion field over ±half the exposure time (symmetric, so the
// sign of the motion does not matter).
struct MotionBlurOptions {
  bool enabled = true;
  double scene_depth_m = 2.0;    // depth assumed for the translational part of the motion
                                 // field, m, [0.1, 100] (ours: hallway walls 1–3 m away; the
                                 // rotational part needs no depth)
  double min_px = 0.25;          // a blur shorter than this (render px, at the image corners) is
                                 // not applied, [0, 10] (ours: 0.1 px of the 640x480 output)
  int max_samples = 64;          // time samples along the blur, [2, 1024]
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

// The camera's MJPEG compression (cv::imencode, IMWRITE_JPEG_QUALITY) of the frame it
// delivers: the render size (the thesis's 1600x1200; the 640x480 is the host's downsampling).
struct JpegOptions {
  bool enabled = true;
  int quality = 85;              // IJG quality, [1, 100] (ours: UVC webcams fix the MJPEG quality
                                 // in firmware and do not report it; no C910 table is at hand)
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

// Brown–Conrady radial distortion of the lens (OpenCV's model: x_d = x_u (1 + k1 r² + k2 r⁴),
// r² = x_u² + y_u², normalised coordinates) and the robot's undistortion (cv::undistort with
// the same intrinsics and k1, k2). Off by default: no calibration of a C910 is published
// (Logitech gives only the 78° field of view), the thesis neither calibrated nor undistorted,
// and calibrations of other 640x480 USB webcams range from k1 = −0.5 to +0.13, so any default
// would put an invented number into every frame. Turn it on to test SPLINTR on distorted (or,
// with undistort, undistorted) frames.
struct LensDistortionOptions {
  bool enabled = false;
  double k1 = -0.05;             // [-1, 1] (ours: a mild barrel, within that range)
  double k2 = 0.0;               // [-1, 1]
  bool undistort = false;        // the robot undistorts each frame (cv::undistort) before use
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

// True when the radial distortion r ↦ r (1 + k1 r² + k2 r⁴) stops growing (its slope falls to
// 0.05) before it reaches the distorted normalised radius rd_max (an image's corner): the
// lens would fold the image over.
bool DistortionFolds(double k1, double k2, double rd_max);

struct WebcamSensorModel {
  bool ideal = false;            // true: the perfect pinhole (every stage below off, fixed
                                 // exposure × gain on the rendered value, noise_sigma)
  double frame_rate_hz = 30.0;   // frames streamed per second, [1, 120] (Logitech's C910 data
                                 // sheet: video up to 30 fps); the longest exposure is 1 / rate
  double exposure_time_s = 1.0 / 30.0;  // exposure time at exposure 1, s, [1e-5, 1/frame_rate]
                                 // (ours: indoors a webcam runs at the frame time)
  AutoExposureOptions auto_exposure;
  VignettingOptions vignetting;
  SensorNoiseOptions noise;
  MotionBlurOptions motion_blur;
  JpegOptions jpeg;
  LensDistortionOptions distortion;
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

}  // namespace sim
