#include "sim/camera/sensor_model.h"

namespace sim {

void AutoExposureOptions::Visit(common::OptionsVisitor& v) {
  v.Field("enabled", &enabled,
          "auto exposure; off: the exposure and gain are fixed (thesis 6: the camera's automatic light "
          "adjustment, Logitech's RightLight, was deactivated, which makes the exposure manual)");
  common::VisitEnum(v, "metering", &metering, {"mean", "center_weighted"}, "what the AE averages");
  v.Field("center_sigma", &center_sigma, "centre-weighted metering: Gaussian sigma, fraction of the half-diagonal, [0.05, 10]");
  v.Field("target", &target, "metered mean output luma to reach, [0.05, 0.95] (OV7670 AEC stable range 0x63-0x75: middle)");
  v.Field("stable_band", &stable_band, "no correction while |metered - target| <= this, [0, 0.5] (OV7670: half the range)");
  v.Field("rate", &rate, "fraction of the log-exposure error corrected per frame, (0, 1] (ours)");
  v.Field("min_exposure_time_s", &min_exposure_time_s, "shortest exposure, s, [1e-6, 1] (Logitech: 1/10000 s)");
  v.Field("max_gain", &max_gain, "analogue gain added once the exposure time is the frame time, [1, 64] (ours)");
}

std::string AutoExposureOptions::Validate() const {
  return common::FirstError({common::CheckRange("center_sigma", center_sigma, 0.05, 10),
                             common::CheckRange("target", target, 0.05, 0.95),
                             common::CheckRange("stable_band", stable_band, 0, 0.5),
                             common::CheckRange("rate", rate, 1e-6, 1),
                             common::CheckRange("min_exposure_time_s", min_exposure_time_s, 1e-6, 1),
                             common::CheckRange("max_gain", max_gain, 1, 64)});
}

void VignettingOptions::Visit(common::OptionsVisitor& v) {
  v.Field("enabled", &enabled, "irradiance falloff toward the corners");
  v.Field("strength", &strength,
          "fraction of the cos^4 law left after lens-shading correction, V = 1 - s (1 - cos^4 theta), [0, 1] (ours)");
}

std::string VignettingOptions::Validate() const { return common::CheckRange("strength", strength, 0, 1); }

void SensorNoiseOptions::Visit(common::OptionsVisitor& v) {
  v.Field("enabled", &enabled, "Poisson shot noise and Gaussian read noise in electrons (EMVA 1288)");
  v.Field("full_well_e", &full_well_e, "electrons at saturation (exposure 1, relative radiance 1), [100, 1e6] (ours)");
  v.Field("read_noise_e", &read_noise_e, "read (temporal dark) noise, electrons rms, [0, 1000] (ours)");
}

std::string SensorNoiseOptions::Validate() const {
  return common::FirstError({common::CheckRange("full_well_e", full_well_e, 100, 1e6),
                             common::CheckRange("read_noise_e", read_noise_e, 0, 1000)});
}

void MotionBlurOptions::Visit(common::OptionsVisitor& v) {
  v.Field("enabled", &enabled, "blur along the motion field when the robot moves at the capture");
  v.Field("scene_depth_m", &scene_depth_m, "depth assumed for the translational motion field, m, [0.1, 100] (ours)");
  v.Field("min_px", &min_px, "shorter blurs (render px at the corners) are not applied, [0, 10] (ours)");
  v.Field("max_samples", &max_samples, "time samples along the blur, [2, 1024]");
}

std::string MotionBlurOptions::Validate() const {
  return common::FirstError({common::CheckRange("scene_depth_m", scene_depth_m, 0.1, 100),
                             common::CheckRange("min_px", min_px, 0, 10),
                             common::CheckRange("max_samples", max_samples, 2, 1024)});
}

void JpegOptions::Visit(common::OptionsVisitor& v) {
  v.Field("enabled", &enabled, "the camera's MJPEG compression of the frame it delivers");
  v.Field("quality", &quality, "IJG quality, [1, 100] (ours: UVC webcams do not report theirs)");
}

std::string JpegOptions::Validate() const { return common::CheckRange("quality", quality, 1, 100); }

void LensDistortionOptions::Visit(common::OptionsVisitor& v) {
  v.Field("enabled", &enabled,
          "Brown-Conrady radial distortion (off: no C910 calibration is published and the thesis did not undistort)");
  v.Field("k1", &k1, "x_d = x_u (1 + k1 r^2 + k2 r^4), normalised coordinates, [-1, 1] (ours: a mild barrel)");
  v.Field("k2", &k2, "[-1, 1]");
  v.Field("undistort", &undistort, "the robot undistorts each frame (cv::undistort, same intrinsics)");
}

std::string LensDistortionOptions::Validate() const {
  return common::FirstError({common::CheckRange("k1", k1, -1, 1), common::CheckRange("k2", k2, -1, 1)});
}

bool DistortionFolds(double k1, double k2, double rd_max) {
  // Walk r up until r (1 + k1 r² + k2 r⁴) reaches rd_max; its slope 1 + 3 k1 r² + 5 k2 r⁴
  // must stay positive on the way.
  constexpr double kStep = 1e-3;
  for (double r = 0; r < 100; r += kStep) {
    const double r2 = r * r;
    if (r * (1 + k1 * r2 + k2 * r2 * r2) >= rd_max) return false;
    if (1 + 3 * k1 * r2 + 5 * k2 * r2 * r2 <= 0.05) return true;
  }
  return true;
}

void WebcamSensorModel::Visit(common::OptionsVisitor& v) {
  v.Field("ideal", &ideal,
          "true: the perfect pinhole (fixed exposure x gain on the rendered value, noise_sigma; every stage below off)");
  v.Field("frame_rate_hz", &frame_rate_hz, "frames streamed per second, [1, 120] (Logitech C910: up to 30 fps)");
  v.Field("exposure_time_s", &exposure_time_s, "exposure time at exposure 1, s, [1e-5, 1/frame_rate_hz] (ours)");
  v.Section("auto_exposure", "auto exposure with per-frame lag (off: manual, as the thesis ran it)",
            [this](common::OptionsVisitor& s) { auto_exposure.Visit(s); });
  v.Section("vignetting", "cos^4 falloff, partly corrected", [this](common::OptionsVisitor& s) { vignetting.Visit(s); });
  v.Section("noise", "sensor noise, EMVA 1288 (Poisson shot + Gaussian read)",
            [this](common::OptionsVisitor& s) { noise.Visit(s); });
  v.Section("motion_blur", "blur from the robot's motion at the capture",
            [this](common::OptionsVisitor& s) { motion_blur.Visit(s); });
  v.Section("jpeg", "MJPEG of the delivered frame", [this](common::OptionsVisitor& s) { jpeg.Visit(s); });
  v.Section("distortion", "Brown-Conrady lens distortion and the robot's undistortion",
            [this](common::OptionsVisitor& s) { distortion.Visit(s); });
}

std::string WebcamSensorModel::Validate() const {
  return common::FirstError(
      {common::CheckRange("frame_rate_hz", frame_rate_hz, 1, 120),
       common::CheckRange("exposure_time_s", exposure_time_s, 1e-5, 1.0 / frame_rate_hz),
       common::Prefixed("auto_exposure", auto_exposure.Validate()),
       common::Prefixed("vignetting", vignetting.Validate()), common::Prefixed("noise", noise.Validate()),
       common::Prefixed("motion_blur", motion_blur.Validate()), common::Prefixed("jpeg", jpeg.Validate()),
       common::Prefixed("distortion", distortion.Validate())});
}

}  // namespace sim
