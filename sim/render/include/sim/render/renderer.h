// sim::Renderer — OSMesa off-screen OpenGL (4.5 core, llvmpipe) renderer of a sim::World:
// a Logitech-like webcam (RGB at 1600x1200 downsampled to 640x480, plus a label image and
// a surface-class image aligned with the 640x480 RGB) and a Kinect-like depth camera (640x480, millimetres).
//
// Frames: camera frames C (webcam) and D (depth camera) are REP-103 link frames:
// x = viewing direction, y left, z up. The renderer converts to GL/optical internally.
// Each camera's CameraConfig (sim/camera) gives its intrinsics, sensor model and its mount
// X_RC on the robot base R; CaptureAt(X_WR) renders both from a base pose.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>
#include <opencv2/core.hpp>

#include "common/options.h"
#include "sim/camera/camera.h"
#include "sim/render/webcam_model.h"
#include "sim/world/world.h"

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

// Renderer settings that belong to no camera.
struct RendererOptions {
  int mipmap_anisotropy = 1;           // texture anisotropic filtering, [1, 16]; 1 = off (ours)
  float light_sample_m = 1.0f;         // lighting is baked per vertex; triangles are split
                                       // until no edge is longer than this, m, [0.1, 100] (ours)
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;        // empty = ok, else "key = value: problem"
};

// The as-built pose X_WP of a prop: origin p_W, x along its outward normal, z up.
glm::mat4 PropPose(const Prop& prop);

// What one capture returns.
struct Views {
  cv::Mat rgb_hi;     // webcam render size CV_8UC3 BGR (empty unless webcam color.high_res)
  cv::Mat rgb;        // webcam output size CV_8UC3 BGR (INTER_AREA from rgb_hi)
  cv::Mat depth_mm;   // depth camera, CV_16UC1 millimetres, 0 = invalid
  cv::Mat labels;     // aligned with `rgb`, CV_16UC1 prop label, 0 = none
  cv::Mat surface;    // aligned with `rgb`, CV_8UC1 sim::SurfaceClass of each pixel (0 = other,
                      // also where nothing was drawn); decals and glass leave it unchanged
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
                                    const glm::mat4& X_WC, const CameraConfig& webcam);

// Projects a world point through the webcam's output intrinsics seen from X_WC. Returns
// false when the point is behind the camera. `uv_px` has origin at the top-left pixel
// corner (pixel (0,0) covers [0,1)x[0,1)).
bool ProjectToWebcam(const glm::vec3& p_W, const glm::mat4& X_WC,
                     const CameraConfig& webcam, glm::vec2* uv_px);

// Writes an image (8-bit BGR, 16-bit depth or labels) as PNG through common::WriteFileAtomic;
// the same image always gives the same bytes. Throws common::InputError naming the path.
void WritePng(const std::string& path, const cv::Mat& image);

// Wall-clock split of the last Capture / RenderDepth, milliseconds (for bench/).
struct RenderTimings {
  double color_draw_ms = 0;   // webcam colour + label pass, until GL finished
  double color_read_ms = 0;   // glReadPixels of colour and labels
  double downsample_ms = 0;   // INTER_AREA / nearest downsampling and sensor noise, or the
                              // whole webcam model (webcam_model.h) when it is on
  double depth_draw_ms = 0;   // depth pass, until GL finished
  double depth_read_ms = 0;   // glReadPixels of the depth pass
  double kinect_ms = 0;       // Kinect noise / quantisation / dropout model
};

class Renderer {
 public:
  // `world` is not owned and must outlive the renderer. `webcam` is a colour camera, `depth`
  // a depth camera (CameraConfig::Webcam() / Kinect() and their edits). Throws
  // std::invalid_argument if a configuration is invalid or of the wrong kind, and
  // std::runtime_error if no OSMesa GL 4.5 core context can be created.
  Renderer(const World& world, const CameraConfig& webcam, const CameraConfig& depth,
           const RendererOptions& options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Webcam at X_WC and depth camera at X_WD, both in W; `motion` is the camera's at the
  // capture (motion blur, and the auto exposure's frames since the previous capture; default
  // at rest). Same poses + state + seed + webcam state (webcam_state()) + motion give
  // byte-identical images; with the default motion, a fresh renderer's first capture and any
  // capture after ResetWebcam() do.
  Views Capture(const glm::mat4& X_WC, const glm::mat4& X_WD, const WorldState& state,
                uint64_t noise_seed, const CaptureMotion& motion = {});
  // Both cameras on their mounts from the robot base pose X_WR (X_WC = X_WR · X_RC).
  Views CaptureAt(const glm::mat4& X_WR, const WorldState& state, uint64_t noise_seed,
                  const CaptureMotion& motion = {});
  // The webcam alone (Views::depth_mm empty): the same images as Capture's, without the depth
  // pass, for callers that do not use the depth frame.
  Views CaptureWebcam(const glm::mat4& X_WC, const WorldState& state, uint64_t noise_seed,
                      const CaptureMotion& motion = {});
  Views CaptureWebcamAt(const glm::mat4& X_WR, const WorldState& state, uint64_t noise_seed,
                        const CaptureMotion& motion = {});

  // The webcam model's state carried between captures (auto exposure); the default state for
  // the ideal camera. Set it to repeat a capture of a sequence; Reset to power-on.
  WebcamState webcam_state() const;
  void SetWebcamState(const WebcamState& s);
  void ResetWebcam();

  // Depth camera only (for exploration), CV_16UC1 millimetres, 0 = invalid.
  cv::Mat RenderDepth(const glm::mat4& X_WD, const WorldState& state, uint64_t noise_seed);
  // The depth camera on its mount from the robot base pose X_WR.
  cv::Mat RenderDepthAt(const glm::mat4& X_WR, const WorldState& state, uint64_t noise_seed);

  const CameraConfig& webcam() const;
  const CameraConfig& depth() const;
  const RendererOptions& options() const;
  const RenderTimings& last_timings() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sim
