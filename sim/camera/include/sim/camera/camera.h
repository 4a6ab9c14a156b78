// sim::CameraConfig — one camera on the robot, in the spirit of Drake's CameraConfig: the
// pinhole intrinsics, the clip planes, the mount pose X_RC on the robot base R and the sensor
// model of its kind — a colour webcam (supersampled render, exposure, gain, noise) or a
// Kinect-like depth camera (range, Nguyen et al. noise, quantisation, dropout). sim/render
// draws through it and sim/robot_create mounts it; neither depends on the other.
//
// Frames (REP-103): R is the robot base (origin on the floor under the disc's centre, x
// forward, y left, z up); C is the camera's link frame (x = viewing direction, y left, z up);
// X_WC = X_WR · X_RC. Pixels: u to the right, v down, (0, 0) the top-left corner of the first
// pixel, so the centre of a w x h image is (w/2, h/2).
//
// Two instances describe the thesis's robot (§4.2.1, §5.2.6): CameraConfig::Webcam() and
// CameraConfig::Kinect(). Every default names its source in the member's comment.
#pragma once

#include <string>

#include <glm/glm.hpp>

#include "common/options.h"
#include "sim/camera/sensor_model.h"

namespace sim {

// The pinhole focal length, px, of an image `size_px` wide (or high) whose field of view
// across that size is `fov_rad`: f = (size/2) / tan(fov/2). The one place this formula lives.
double FocalLengthPx(double size_px, double fov_rad);

// Pinhole intrinsics at one image size (the output image, or a supersampled render of it).
struct Intrinsics {
  int width = 0, height = 0;  // px
  double fx = 0, fy = 0;      // focal lengths, px
  double cx = 0, cy = 0;      // principal point, px from the top-left corner of pixel (0, 0)
  // Pixel of a point p_C in the camera link frame C; false when it is not in front
  // (x_C <= 1e-6 m).
  bool Project(const glm::vec3& p_C, glm::vec2* uv_px) const;
};

// Where a camera sits on the robot base R: X_RC is a translation by (x, y, z) and a tilt of
// the viewing direction up by pitch_up_rad (a rotation of R about its y axis by −pitch).
struct CameraMount {
  double x_m = 0.0;               // forward of R's origin, m, [-1, 1]
  double y_m = 0.0;               // left of R's origin, m, [-1, 1]
  double z_m = 0.992;             // above the floor, m, [0.05, 3]
  double pitch_up_rad = 0.7854;   // viewing direction above horizontal, rad, [-π/2, π/2]
  glm::mat4 X_RC() const;         // the camera link frame C on R
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;   // empty = ok, else "key = value: problem"
};

// The webcam's sensor (kind kColor). Source: the thesis (§4.2.1) captured 1600x1200 frames of
// a Logitech C910 and downsampled them to 640x480. The sensor model (sensor_model.h) makes it
// a webcam rather than a perfect pinhole; `sensor_model.ideal: true` gives the pinhole back.
struct ColorSensor {
  bool high_res = true;           // render render_width x render_height, INTER_AREA down to
                                  // the output size (the thesis's 1600x1200 -> 640x480);
                                  // false: render the output size directly, no rgb_hi
  int render_width = 1600;        // supersampled render width, px, [width, 4096]
  int render_height = 1200;       // supersampled render height, px, [height, 4096]
  float exposure = 1.0f;          // fixed (manual) exposure multiplier, [0.05, 10]: ideal, on the
                                  // rendered value; sensor model, on the exposure time
                                  // (sensor_model.exposure_time_s at 1)
  float gain = 1.0f;              // fixed (manual) gain multiplier after exposure, [0.05, 10]:
                                  // ideal, on the rendered value; sensor model, analogue gain
  double noise_sigma = 0.0;       // the ideal camera's seeded Gaussian noise on the rendered
                                  // image, std-dev in 8-bit levels, [0, 50]; 0 = off; the
                                  // sensor model has its own (sensor_model.noise)
  WebcamSensorModel sensor_model; // the webcam beyond the pinhole (sensor_model.h)
  void Visit(common::OptionsVisitor& v);
  std::string Validate(int width, int height) const;
};

// The Kinect v1 depth model (kind kDepth). Noise model: Nguyen, Izadi & Lovell, "Modeling
// Kinect sensor noise for improved 3D reconstruction and tracking", 3DIMPVT 2012.
struct DepthSensor {
  float min_m = 0.5f;             // nearest valid depth, m, [0.05, max_m] (Kinect v1 ≈ 0.5)
  float max_m = 4.5f;             // farthest valid depth, m, [min_m, 60] (Kinect v1 ≈ 4.5)
  bool noise = true;              // random axial + lateral noise on/off
  bool quantise = true;           // disparity quantisation on/off (deterministic)
  bool dropout = true;            // edge / grazing-angle dropout on/off (deterministic)
  double axial_a = 0.0012;        // σz = a + b·(z − c)², m, [0, 1] (Nguyen et al. 2012)
  double axial_b = 0.0019;        // 1/m, [0, 1] (Nguyen et al. 2012)
  double axial_c = 0.4;           // m, [0, 10] (Nguyen et al. 2012)
  double lateral_sigma_px = 0.8;  // lateral noise std-dev, px, [0, 5] (Nguyen et al. ≈ 0.8 px
                                  // away from grazing angles)
  double baseline_m = 0.075;      // IR projector–camera baseline, m, [0.01, 1] (Kinect v1)
  double disparity_focal_px = 580.0;  // IR camera focal length for disparity, px, [10, 1e4]
                                      // (Kinect v1 calibrations: ≈ 580)
  double disparity_step_px = 0.125;   // disparity quantisation, px, [1e-3, 1] (1/8 sub-pixel)
  double edge_jump_m = 0.05;      // drop pixels next to a depth jump larger than
                                  // edge_jump_m·z², m at 1 m, [0, 10] (ours)
  double grazing_max_rad = 1.4835;  // drop pixels seen at incidence > 85°, rad, [0.01, π/2] (ours)
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

// The camera's motion when a frame is taken: the robot base R's, at the moment of the capture
// (sim::CreateSim's TrueSpeed, TrueTurnRate and Time). The webcam model blurs along it and
// advances its auto exposure by the frames streamed since the previous capture. The default
// is at rest, long enough for auto exposure to have settled on the view.
struct CaptureMotion {
  double speed_mps = 0.0;         // base speed along its x axis, m/s (its sign does not matter:
                                  // the blur is symmetric about mid-exposure)
  double turn_rate_radps = 0.0;   // base yaw rate about the world's z axis, rad/s
  double time_s = -1.0;           // simulated time of the capture, s; < 0 = unknown, the camera
                                  // has been looking at this view long enough to settle
};

struct CameraConfig {
  // What the camera senses. Not a YAML key: the instance decides (Webcam(), Kinect()), and
  // only that kind's sensor section is read and dumped.
  enum class Kind { kColor, kDepth };
  Kind kind = Kind::kColor;

  // Intrinsics of the output image. Defaults: the webcam (see Webcam()).
  int width = 640;                // output width, px, [16, 4096]
  int height = 480;               // output height, px, [16, 4096]
  double hfov_rad = 1.1487;       // horizontal field of view, rad, [0.1, 2.8]
  double vfov_rad = 0.0;          // vertical field of view, rad, [0.1, 2.8]; 0 = square
                                  // pixels (fy = fx)
  double center_x_px = -1.0;      // principal point x, px, [0, width]; < 0 = the image centre
  double center_y_px = -1.0;      // principal point y, px, [0, height]; < 0 = the image centre
  float near_m = 0.05f;           // near clip plane, m, [1e-3, far_m] (ours)
  float far_m = 60.0f;            // far clip plane, m, [near_m, 1000] (ours: past every hallway)
  CameraMount mount;              // X_RC, the pose on the robot base R
  ColorSensor color;              // kind kColor only
  DepthSensor depth;              // kind kDepth only

  // The thesis's webcam (§4.2.1): a Logitech HD Pro Webcam C910, 78° diagonal FOV (Logitech's
  // spec sheet; at 4:3 a horizontal FOV of 2·atan(0.8·tan 39°) = 65.8°), 1600x1200
  // downsampled to 640x480, on a tripod raised 3 ft above the Create's top (0.078 m + 0.914 m
  // = 0.992 m) and tilted up 45°, with its sensor model (sensor_model.h: manual exposure,
  // vignetting, sensor noise, sRGB tone curve, MJPEG).
  static CameraConfig Webcam();
  // The same camera as the perfect pinhole of before the sensor model (sensor_model.ideal):
  // for tests of the pinhole itself and for data whose own augmentation models the camera.
  static CameraConfig IdealWebcam();
  // The thesis's Kinect v1 (§5.2.6: exploration toward depth): 640x480, 57° x 43°
  // (Microsoft's Kinect for Windows spec), low on the robot (0.30 m, 5 cm ahead of the
  // centre, ours) and level.
  static CameraConfig Kinect();

  // Intrinsics at the output size, and at any other size of the same view (the
  // supersampled render): same fields of view, the principal point scaled.
  Intrinsics OutputIntrinsics() const { return IntrinsicsAt(width, height); }
  Intrinsics IntrinsicsAt(int w, int h) const;
  // The size the camera renders at: render_width x render_height for a high_res colour
  // camera, else the output size.
  int RenderWidth() const;
  int RenderHeight() const;
  glm::mat4 X_RC() const { return mount.X_RC(); }

  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;   // empty = ok, else "key = value: problem"
};

}  // namespace sim
