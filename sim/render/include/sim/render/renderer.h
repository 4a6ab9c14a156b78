// sim::Renderer — OSMesa off-screen OpenGL (4.5 core, llvmpipe) renderer of a sim::World:
// a Logitech-like webcam (RGB at 1600x1200 downsampled to 640x480, plus a label image
// aligned with the 640x480 RGB) and a Kinect-like depth camera (640x480, millimetres).
//
// Frames: camera frames C (webcam) and D (depth camera) are REP-103 link frames:
// x = viewing direction, y left, z up. The renderer converts to GL/optical internally.
// The robot base frame B is REP-103 too; MountOptions places C and D on B.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>
#include <opencv2/core.hpp>

#include "sim/world/world.h"

namespace YAML { class Node; }

namespace sim {

// What changes from one scenario / frame to the next; the World itself is immutable.
struct WorldState {
  std::vector<DoorState> doors;        // one per World::doors; empty = as built
  float light_level = 1.0f;            // scales ceiling lights and ambient, [0, 4]
  std::vector<int> hidden_labels;      // props (by label) not drawn
  std::vector<std::pair<int, glm::mat4>> moved_props;  // label -> new X_WP; prop frame P:
                                       // origin Prop::p_W, x = outward normal (Prop::yaw),
                                       // z up (see PropPose). Every mesh with that label
                                       // moves rigidly with it.
};

// The webcam. Defaults: Logitech HD Pro Webcam C910 (diagonal FOV 78° per Logitech's
// spec sheet; at 4:3 this is a horizontal FOV of 2·atan(0.8·tan 39°) = 65.8°), captured at
// 1600x1200 and downsampled to 640x480 as in the thesis (§4.2.1).
struct WebcamOptions {
  int width_hi = 1600;                 // high-resolution width, px, [16, 4096]
  int height_hi = 1200;                // high-resolution height, px, [16, 4096]
  int width = 640;                     // low-resolution width, px, [16, width_hi]
  int height = 480;                    // low-resolution height, px, [16, height_hi]
  double hfov_rad = 1.1487;            // horizontal FOV, rad, (0.1, 2.8); C910: 65.8°
  bool high_res = true;                // render width_hi x height_hi and INTER_AREA down;
                                       // false: render width x height directly, rgb_hi empty
  float exposure = 1.0f;               // fixed exposure multiplier on radiance, [0.05, 10]
  float gain = 1.0f;                   // fixed gain multiplier after exposure, [0.05, 10]
  double noise_sigma = 0.0;            // Gaussian sensor noise std-dev, 8-bit levels, [0, 50];
                                       // 0 = off
  float near_m = 0.05f;                // near clip plane, metres, (0, far_m)
  float far_m = 60.0f;                 // far clip plane, metres, (near_m, 1000]
  std::string Validate() const;        // empty = ok
};

// The Kinect-like depth camera. Noise model: Nguyen, Izadi & Lovell, "Modeling Kinect
// sensor noise for improved 3D reconstruction and tracking", 3DIMPVT 2012.
struct DepthCameraOptions {
  int width = 640;                     // px, [16, 4096]
  int height = 480;                    // px, [16, 4096]
  double hfov_rad = 0.99484;           // horizontal FOV, rad; Kinect v1 57°
  double vfov_rad = 0.75049;           // vertical FOV, rad; Kinect v1 43°
  float min_m = 0.5f;                  // nearest valid depth, metres (Kinect v1 ≈ 0.5)
  float max_m = 4.5f;                  // farthest valid depth, metres (Kinect v1 ≈ 4.5)
  bool noise = true;                   // random axial + lateral noise on/off
  bool quantise = true;                // disparity quantisation on/off (deterministic)
  bool dropout = true;                 // edge / grazing-angle dropout on/off (deterministic)
  double axial_a = 0.0012;             // σz = a + b·(z − c)², metres (Nguyen et al. 2012)
  double axial_b = 0.0019;             // 1/metre
  double axial_c = 0.4;                // metres
  double lateral_sigma_px = 0.8;       // lateral noise std-dev, px (Nguyen et al. ≈ 0.8 px
                                       // away from grazing angles), [0, 5]
  double baseline_m = 0.075;           // IR projector–camera baseline, metres (Kinect v1)
  double disparity_focal_px = 580.0;   // IR camera focal length used for disparity, px
  double disparity_step_px = 0.125;    // disparity quantisation, px (1/8 sub-pixel), (0, 1]
  double edge_jump_m = 0.05;           // drop pixels next to a depth jump larger than
                                       // edge_jump_m·z², metres at 1 m, [0, 10]
  double grazing_max_rad = 1.4835;     // drop pixels seen at incidence > 85°, rad, (0, π/2]
  std::string Validate() const;        // empty = ok
};

// Where the cameras sit on the robot base B (thesis §4.2.1: webcam on a tripod raised
// about 3 ft and tilted up about 45°; Kinect low and level). A simple fixed mount; the
// robot model may supply its own poses instead.
struct MountOptions {
  glm::vec3 p_BC{0.0f, 0.0f, 1.0f};    // webcam position on B, metres (≈1.0 m above floor)
  float webcam_pitch_up_rad = 0.7854f; // webcam tilt above horizontal, rad, [-π/2, π/2]
  glm::vec3 p_BD{0.05f, 0.0f, 0.3f};   // Kinect position on B, metres
  float depth_pitch_up_rad = 0.0f;     // Kinect tilt above horizontal, rad, [-π/2, π/2]
  glm::mat4 X_BC() const;              // webcam pose on B
  glm::mat4 X_BD() const;              // depth camera pose on B
  std::string Validate() const;        // empty = ok
};

struct RendererOptions {
  WebcamOptions webcam;
  DepthCameraOptions depth;
  MountOptions mount;
  int mipmap_anisotropy = 1;           // texture anisotropic filtering, [1, 16]; 1 = off
  float light_sample_m = 1.0f;         // lighting is baked per vertex; triangles are split
                                       // until no edge is longer than this, metres, [0.1, 100]
  std::string Validate() const;        // empty = ok
};

// Loads options from YAML (keys = member names; nested maps webcam/depth/mount).
// Throws std::runtime_error naming the field and value on bad input.
RendererOptions RendererOptionsFromYaml(const YAML::Node& node);

// The as-built pose X_WP of a prop: origin p_W, x along its outward normal, z up.
glm::mat4 PropPose(const Prop& prop);

// Base pose X_WB from a 2-D pose (x, y metres, yaw radians) on the floor.
glm::mat4 BasePose(double x, double y, double yaw);

// What one capture returns.
struct Views {
  cv::Mat rgb_hi;     // width_hi x height_hi CV_8UC3 BGR (empty if !webcam.high_res)
  cv::Mat rgb;        // width x height CV_8UC3 BGR (INTER_AREA from rgb_hi)
  cv::Mat depth_mm;   // depth camera, CV_16UC1 millimetres, 0 = invalid
  cv::Mat labels;     // aligned with `rgb`, CV_16UC1 prop label, 0 = none
};

// A labelled prop seen in a labels image.
struct PropInView {
  int label = 0;                 // Prop::label
  cv::Rect box;                  // tight bounding box of its visible pixels, px
  int visible_pixels = 0;        // pixels carrying the label
  double visible_fraction = 0.0; // visible_pixels / pixels its unoccluded projection
                                 // would cover (clipped to the image); [0, 1]
};

// Every prop present in `labels` (a Views::labels image taken at X_WC through `webcam`),
// sorted by label. The visible fraction compares with the prop's projected rectangle
// (Prop::p_W, yaw, size) clipped to the image; props with no visible pixel are omitted.
std::vector<PropInView> PropsInView(const cv::Mat& labels, const World& world,
                                    const glm::mat4& X_WC, const WebcamOptions& webcam);

// Projects a world point through the webcam intrinsics (at width x height) seen from
// X_WC. Returns false when the point is behind the camera. `uv_px` has origin at the
// top-left pixel corner (pixel (0,0) covers [0,1)x[0,1)).
bool ProjectToWebcam(const glm::vec3& p_W, const glm::mat4& X_WC,
                     const WebcamOptions& webcam, glm::vec2* uv_px);

// Wall-clock split of the last Capture / RenderDepth, milliseconds (for bench/).
struct RenderTimings {
  double color_draw_ms = 0;   // webcam colour + label pass, until GL finished
  double color_read_ms = 0;   // glReadPixels of colour and labels
  double downsample_ms = 0;   // INTER_AREA / nearest downsampling and sensor noise
  double depth_draw_ms = 0;   // depth pass, until GL finished
  double depth_read_ms = 0;   // glReadPixels of the depth pass
  double kinect_ms = 0;       // Kinect noise / quantisation / dropout model
};

class Renderer {
 public:
  // `world` is not owned and must outlive the renderer. Throws std::runtime_error if the
  // options are invalid or no OSMesa GL 4.5 core context can be created.
  Renderer(const World& world, const RendererOptions& options);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Webcam at X_WC and depth camera at X_WD, both in W. Same poses + state + seed give
  // byte-identical images.
  Views Capture(const glm::mat4& X_WC, const glm::mat4& X_WD, const WorldState& state,
                uint64_t noise_seed);

  // Depth camera only (for exploration), CV_16UC1 millimetres, 0 = invalid.
  cv::Mat RenderDepth(const glm::mat4& X_WD, const WorldState& state, uint64_t noise_seed);

  const RendererOptions& options() const;
  const RenderTimings& last_timings() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sim
