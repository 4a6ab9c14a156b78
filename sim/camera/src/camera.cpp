#include "sim/camera/camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "common/format.h"

namespace sim {
namespace {
constexpr double kHalfPi = 1.57079632679489661923;
}  // namespace

double FocalLengthPx(double size_px, double fov_rad) { return 0.5 * size_px / std::tan(0.5 * fov_rad); }

bool Intrinsics::Project(const glm::vec3& p_C, glm::vec2* uv_px) const {
  if (p_C.x <= 1e-6f) return false;
  // C is a link frame (x forward, y left, z up): u grows with -y, v with -z.
  uv_px->x = static_cast<float>(cx - fx * p_C.y / p_C.x);
  uv_px->y = static_cast<float>(cy - fy * p_C.z / p_C.x);
  return true;
}

// ---------------------------------------------------------------------------------------
// Mount

glm::mat4 CameraMount::X_RC() const {
  // Translate, then pitch up: a rotation about y by −pitch tips +x up toward +z.
  const glm::mat4 X = glm::translate(glm::mat4(1.0f), glm::vec3(static_cast<float>(x_m), static_cast<float>(y_m),
                                                                 static_cast<float>(z_m)));
  return glm::rotate(X, static_cast<float>(-pitch_up_rad), glm::vec3(0.0f, 1.0f, 0.0f));
}

void CameraMount::Visit(common::OptionsVisitor& v) {
  v.Field("x_m", &x_m, "forward of the robot base R's origin, m, [-1, 1]");
  v.Field("y_m", &y_m, "left of R's origin, m, [-1, 1]");
  v.Field("z_m", &z_m, "above the floor, m, [0.05, 3]");
  v.Field("pitch_up_rad", &pitch_up_rad, "viewing direction above horizontal, rad, [-pi/2, pi/2]");
}

std::string CameraMount::Validate() const {
  return common::FirstError({common::CheckRange("x_m", x_m, -1, 1), common::CheckRange("y_m", y_m, -1, 1),
                             common::CheckRange("z_m", z_m, 0.05, 3),
                             common::CheckRange("pitch_up_rad", pitch_up_rad, -kHalfPi, kHalfPi)});
}

// ---------------------------------------------------------------------------------------
// Sensors

void ColorSensor::Visit(common::OptionsVisitor& v) {
  v.Field("high_res", &high_res,
          "render render_width x render_height and INTER_AREA down to width x height (thesis 4.2.1: "
          "1600x1200 -> 640x480); false: render the output size, no rgb_hi");
  v.Field("render_width", &render_width, "supersampled render width, px, [width, 4096]");
  v.Field("render_height", &render_height, "supersampled render height, px, [height, 4096]");
  v.Field("exposure", &exposure,
          "fixed exposure multiplier, [0.05, 10]; ideal: on the rendered value, sensor model: on the exposure time");
  v.Field("gain", &gain, "fixed gain multiplier after exposure, [0.05, 10]; sensor model: analogue gain");
  v.Field("noise_sigma", &noise_sigma,
          "the ideal camera's seeded Gaussian noise, 8-bit levels, [0, 50]; 0 = off (sensor model: see its noise)");
  v.Section("sensor_model", "the webcam beyond the pinhole: Logitech C910 (ideal: true = perfect pinhole)",
            [this](common::OptionsVisitor& s) { sensor_model.Visit(s); });
}

std::string ColorSensor::Validate(int width, int height) const {
  return common::FirstError({common::CheckRange("render_width", render_width, width, 4096),
                             common::CheckRange("render_height", render_height, height, 4096),
                             common::CheckRange("exposure", exposure, 0.05, 10),
                             common::CheckRange("gain", gain, 0.05, 10),
                             common::CheckRange("noise_sigma", noise_sigma, 0, 50),
                             noise_sigma > 0 && !sensor_model.ideal
                                 ? "noise_sigma = " + common::FormatShortest(noise_sigma) +
                                       ": the ideal camera's noise; set sensor_model.ideal: true (the sensor model "
                                       "has its own, sensor_model.noise)"
                                 : "",
                             common::Prefixed("sensor_model", sensor_model.Validate())});
}

void DepthSensor::Visit(common::OptionsVisitor& v) {
  v.Field("min_m", &min_m, "nearest valid depth, m, [0.05, max_m] (Kinect v1: 0.5)");
  v.Field("max_m", &max_m, "farthest valid depth, m, [min_m, 60] (Kinect v1: 4.5)");
  v.Field("noise", &noise, "random axial and lateral noise (Nguyen, Izadi & Lovell 2012)");
  v.Field("quantise", &quantise, "disparity quantisation (deterministic)");
  v.Field("dropout", &dropout, "dropout at depth edges and grazing angles (deterministic)");
  v.Field("axial_a", &axial_a, "axial noise sigma_z = a + b (z - c)^2: a, m, [0, 1] (Nguyen et al.)");
  v.Field("axial_b", &axial_b, "b, 1/m, [0, 1] (Nguyen et al.)");
  v.Field("axial_c", &axial_c, "c, m, [0, 10] (Nguyen et al.)");
  v.Field("lateral_sigma_px", &lateral_sigma_px, "lateral noise std-dev, px, [0, 5] (Nguyen et al.: 0.8)");
  v.Field("baseline_m", &baseline_m, "IR projector-camera baseline, m, [0.01, 1] (Kinect v1: 0.075)");
  v.Field("disparity_focal_px", &disparity_focal_px, "IR camera focal length for disparity, px, [10, 10000]");
  v.Field("disparity_step_px", &disparity_step_px, "disparity quantisation step, px, [0.001, 1] (1/8 sub-pixel)");
  v.Field("edge_jump_m", &edge_jump_m, "drop pixels beside a depth jump above edge_jump_m z^2, m, [0, 10]");
  v.Field("grazing_max_rad", &grazing_max_rad, "drop pixels seen at a larger incidence angle, rad, [0.01, pi/2]");
}

std::string DepthSensor::Validate() const {
  return common::FirstError({common::CheckRange("min_m", min_m, 0.05, max_m),
                             common::CheckRange("max_m", max_m, min_m, 60),
                             common::CheckRange("axial_a", axial_a, 0, 1), common::CheckRange("axial_b", axial_b, 0, 1),
                             common::CheckRange("axial_c", axial_c, 0, 10),
                             common::CheckRange("lateral_sigma_px", lateral_sigma_px, 0, 5),
                             common::CheckRange("baseline_m", baseline_m, 0.01, 1),
                             common::CheckRange("disparity_focal_px", disparity_focal_px, 10, 10000),
                             common::CheckRange("disparity_step_px", disparity_step_px, 1e-3, 1),
                             common::CheckRange("edge_jump_m", edge_jump_m, 0, 10),
                             common::CheckRange("grazing_max_rad", grazing_max_rad, 0.01, kHalfPi)});
}

// ---------------------------------------------------------------------------------------
// The camera

CameraConfig CameraConfig::Webcam() { return CameraConfig{}; }

CameraConfig CameraConfig::IdealWebcam() {
  CameraConfig c = Webcam();
  c.color.sensor_model.ideal = true;
  return c;
}

CameraConfig CameraConfig::Kinect() {
  CameraConfig c;
  c.kind = Kind::kDepth;
  c.width = 640;
  c.height = 480;
  c.hfov_rad = 0.99484;  // 57°
  c.vfov_rad = 0.75049;  // 43°
  c.mount = CameraMount{.x_m = 0.05, .y_m = 0.0, .z_m = 0.30, .pitch_up_rad = 0.0};
  return c;
}

Intrinsics CameraConfig::IntrinsicsAt(int w, int h) const {
  Intrinsics k;
  k.width = w;
  k.height = h;
  k.fx = FocalLengthPx(w, hfov_rad);
  k.fy = vfov_rad > 0 ? FocalLengthPx(h, vfov_rad) : k.fx;
  k.cx = center_x_px < 0 ? 0.5 * w : center_x_px * w / width;
  k.cy = center_y_px < 0 ? 0.5 * h : center_y_px * h / height;
  return k;
}

int CameraConfig::RenderWidth() const { return kind == Kind::kColor && color.high_res ? color.render_width : width; }
int CameraConfig::RenderHeight() const {
  return kind == Kind::kColor && color.high_res ? color.render_height : height;
}

void CameraConfig::Visit(common::OptionsVisitor& v) {
  v.Field("width", &width, "output image width, px, [16, 4096]");
  v.Field("height", &height, "output image height, px, [16, 4096]");
  v.Field("hfov_rad", &hfov_rad, "horizontal field of view, rad, [0.1, 2.8]");
  v.Field("vfov_rad", &vfov_rad, "vertical field of view, rad, [0.1, 2.8]; 0 = square pixels");
  v.Field("center_x_px", &center_x_px, "principal point x, px, [0, width]; < 0 = the image centre");
  v.Field("center_y_px", &center_y_px, "principal point y, px, [0, height]; < 0 = the image centre");
  v.Field("near_m", &near_m, "near clip plane, m, [0.001, far_m]");
  v.Field("far_m", &far_m, "far clip plane, m, [near_m, 1000]");
  v.Section("mount", "X_RC: the camera's pose on the robot base R (REP-103 link frame, x = view direction)",
            [this](common::OptionsVisitor& s) { mount.Visit(s); });
  if (kind == Kind::kColor) {
    v.Section("color", "colour sensor: supersampling, exposure, gain, noise",
              [this](common::OptionsVisitor& s) { color.Visit(s); });
  } else {
    v.Section("depth", "Kinect depth model (Nguyen, Izadi & Lovell 2012)",
              [this](common::OptionsVisitor& s) { depth.Visit(s); });
  }
}

std::string CameraConfig::Validate() const {
  const std::string e = common::FirstError(
      {common::CheckRange("width", width, 16, 4096), common::CheckRange("height", height, 16, 4096),
       common::CheckRange("hfov_rad", hfov_rad, 0.1, 2.8),
       vfov_rad == 0 ? "" : common::CheckRange("vfov_rad", vfov_rad, 0.1, 2.8),
       center_x_px < 0 ? "" : common::CheckRange("center_x_px", center_x_px, 0, width),
       center_y_px < 0 ? "" : common::CheckRange("center_y_px", center_y_px, 0, height),
       common::CheckRange("near_m", near_m, 1e-3, far_m), common::CheckRange("far_m", far_m, near_m, 1000),
       common::Prefixed("mount", mount.Validate())});
  if (!e.empty()) return e;
  if (kind == Kind::kDepth) return common::Prefixed("depth", depth.Validate());
  if (const std::string c = color.Validate(width, height); !c.empty()) return common::Prefixed("color", c);
  // The lens must not fold the image over out to its corners.
  const LensDistortionOptions& d = color.sensor_model.distortion;
  const Intrinsics k = OutputIntrinsics();
  const double corner = std::hypot(std::max(k.cx, width - k.cx) / k.fx, std::max(k.cy, height - k.cy) / k.fy);
  if (d.enabled && DistortionFolds(d.k1, d.k2, corner))
    return "color.sensor_model.distortion.k1 = " + common::FormatShortest(d.k1) + ": with k2 = " +
           common::FormatShortest(d.k2) + " the lens folds the image over inside its field of view";
  return "";
}

}  // namespace sim
