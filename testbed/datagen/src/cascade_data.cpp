#include "testbed/datagen/cascade_data.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <random>
#include <set>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <yaml-cpp/yaml.h>

#include "sim/render/renderer.h"
#include "sim/world/load.h"
#include "splintr/cascade/vec.h"
#include "splintr/config.h"
#include "common/errors.h"
#include "common/file.h"
#include "common/json.h"
#include "common/options.h"
#include "common/rng.h"

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace testbed::datagen {
// The simulator types this module renders with.
using sim::CameraConfig;
using sim::Mesh;
using sim::Place;
using sim::ProjectToWebcam;
using sim::Prop;
using sim::PropInView;
using sim::PropsInView;
using sim::Renderer;
using sim::Views;
using sim::World;
using sim::WorldState;

namespace internal {
namespace {

constexpr double kDeg = M_PI / 180.0;

// ---------------------------------------------------------------------------------------
// Random draws. Each sample attempt has its own generator, seeded from (seed, stream,
// index, attempt) through common::Mix (SplitMix64), so a sample depends on nothing drawn
// before it. Uniforms are built from raw 53-bit draws (portable, unlike std:: distributions).

enum Stream : uint64_t { kPositive = 1, kNegative = 2, kEval = 3 };

class Rng {
 public:
  Rng(int seed, Stream stream, int index, int attempt)
      : g_(common::Mix(common::Mix(common::Mix(static_cast<uint64_t>(seed)) ^ stream) ^ static_cast<uint64_t>(index)) ^
           (static_cast<uint64_t>(attempt) << 32)) {}
  double Uniform(double lo, double hi) { return lo + (hi - lo) * (static_cast<double>(g_() >> 11) * 0x1.0p-53); }
  int Index(int n) { return std::min(n - 1, static_cast<int>(Uniform(0, n))); }
  bool Chance(double p) { return Uniform(0, 1) < p; }
  uint64_t Bits() { return g_(); }

 private:
  std::mt19937_64 g_;
};

// ---------------------------------------------------------------------------------------
// Free space: the camera must be clear of every triangle of the world and see a nearby
// ground-truth place point, so it stands in a corridor and not in or behind a wall.

struct Triangle {
  glm::vec3 a, b, c, lo, hi;  // corners and axis-aligned bounds, W
};

// Closest point on triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
glm::vec3 ClosestOnTriangle(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  const glm::vec3 ab = b - a, ac = c - a, ap = p - a;
  const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const glm::vec3 bp = p - b;
  const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const glm::vec3 cp = p - c;
  const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const float denom = 1.0f / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

// Segment p0-p1 crosses triangle (Möller–Trumbore), strictly inside the segment.
bool SegmentHits(const glm::vec3& p0, const glm::vec3& p1, const Triangle& t) {
  const glm::vec3 d = p1 - p0, e1 = t.b - t.a, e2 = t.c - t.a, h = glm::cross(d, e2);
  const float det = glm::dot(e1, h);
  if (std::abs(det) < 1e-12f) return false;
  const float inv = 1.0f / det;
  const glm::vec3 s = p0 - t.a;
  const float u = inv * glm::dot(s, h);
  if (u < 0 || u > 1) return false;
  const glm::vec3 q = glm::cross(s, e1);
  const float v = inv * glm::dot(d, q);
  if (v < 0 || u + v > 1) return false;
  const float k = inv * glm::dot(e2, q);
  return k > 1e-4f && k < 1 - 1e-4f;
}

class FreeSpace {
 public:
  FreeSpace(const World& world, const DatagenOptions& o) : world_(world), o_(o) {
    // Every drawn triangle, colliding or not (ceilings do not collide), doors as built.
    for (const Mesh& m : world.meshes) {
      const glm::mat4 X_WM = m.door >= 0 ? DoorLeafPose(world, m, world.doors[m.door].state) : m.X_WM;
      auto at = [&](uint32_t i) { return glm::vec3(X_WM * glm::vec4(m.positions[i], 1.0f)); };
      for (size_t i = 0; i + 2 < m.indices.size(); i += 3) {
        Triangle t{at(m.indices[i]), at(m.indices[i + 1]), at(m.indices[i + 2]), {}, {}};
        t.lo = glm::min(t.a, glm::min(t.b, t.c));
        t.hi = glm::max(t.a, glm::max(t.b, t.c));
        tris_.push_back(t);
      }
    }
  }

  // True when p_W is clear of the geometry and sees a place point within reach.
  bool Contains(const glm::vec3& p) const {
    // Clearance.
    const float r = static_cast<float>(o_.clearance_m), r2 = r * r;
    for (const Triangle& t : tris_) {
      if (p.x < t.lo.x - r || p.x > t.hi.x + r || p.y < t.lo.y - r || p.y > t.hi.y + r || p.z < t.lo.z - r ||
          p.z > t.hi.z + r)
        continue;
      const glm::vec3 d = ClosestOnTriangle(p, t.a, t.b, t.c) - p;
      if (glm::dot(d, d) < r2) return false;
    }
    // Line of sight to one of the places within reach, nearest first.
    std::vector<std::pair<double, const Place*>> near;
    for (const Place& q : world_.truth.places) {
      const double d = std::hypot(q.x - p.x, q.y - p.y);
      if (d <= o_.max_place_distance_m) near.emplace_back(d, &q);
    }
    std::sort(near.begin(), near.end(), [](const auto& a, const auto& b) { return a.first < b.first || (a.first == b.first && a.second->id < b.second->id); });
    for (size_t k = 0; k < near.size() && k < 3; ++k) {
      const glm::vec3 q(near[k].second->x, near[k].second->y, o_.place_sight_height_m);
      if (Visible(p, q)) return true;
    }
    return false;
  }

  bool Visible(const glm::vec3& p0, const glm::vec3& p1) const {
    const glm::vec3 lo = glm::min(p0, p1), hi = glm::max(p0, p1);
    for (const Triangle& t : tris_) {
      if (t.hi.x < lo.x || t.lo.x > hi.x || t.hi.y < lo.y || t.lo.y > hi.y || t.hi.z < lo.z || t.lo.z > hi.z) continue;
      if (SegmentHits(p0, p1, t)) return false;
    }
    return true;
  }

 private:
  const World& world_;
  const DatagenOptions& o_;
  std::vector<Triangle> tris_;
};

// ---------------------------------------------------------------------------------------
// Camera poses. C is a REP-103 link frame: x = viewing direction, y left, z up.

// A frame whose x axis is `f` (unit), y horizontal (left), z up-ish, at p_W.
glm::mat4 LookAlong(const glm::vec3& p, const glm::vec3& f) {
  glm::vec3 y = glm::cross(glm::vec3(0, 0, 1), f);
  if (glm::length(y) < 1e-6f) y = glm::vec3(0, 1, 0);
  y = glm::normalize(y);
  const glm::vec3 z = glm::cross(f, y);
  glm::mat4 X(1.0f);
  X[0] = glm::vec4(f, 0), X[1] = glm::vec4(y, 0), X[2] = glm::vec4(z, 0), X[3] = glm::vec4(p, 1);
  return X;
}

// A positive draw around `prop` (P: x = outward normal, z up), see DatagenOptions.
struct PositiveDraw {
  double distance_m = 0, azimuth_rad = 0, elevation_rad = 0, roll_rad = 0;
  glm::vec2 aim_px{0.0f};  // where the prop centre is aimed, px from the image centre
  glm::mat4 X_WC{1.0f};
};

PositiveDraw DrawAround(const Prop& prop, const DatagenOptions& o, const CameraConfig& w, Rng& rng) {
  PositiveDraw d;
  d.distance_m = rng.Uniform(o.distance_min_m, o.distance_max_m);
  d.azimuth_rad = rng.Uniform(-o.azimuth_max_deg, o.azimuth_max_deg) * kDeg;
  d.elevation_rad = rng.Uniform(o.elevation_min_deg, o.elevation_max_deg) * kDeg;
  d.roll_rad = rng.Uniform(-o.roll_max_deg, o.roll_max_deg) * kDeg;
  d.aim_px = glm::vec2(rng.Uniform(-1, 1) * o.aim_jitter * 0.5 * w.width, rng.Uniform(-1, 1) * o.aim_jitter * 0.5 * w.height);
  // Camera position in P, then W.
  const glm::vec3 n(std::cos(prop.yaw), std::sin(prop.yaw), 0.0f), left(-n.y, n.x, 0.0f), up(0, 0, 1);
  const float ce = static_cast<float>(std::cos(d.elevation_rad));
  const glm::vec3 p = prop.p_W + static_cast<float>(d.distance_m) *
                                     (ce * static_cast<float>(std::cos(d.azimuth_rad)) * n +
                                      ce * static_cast<float>(std::sin(d.azimuth_rad)) * left +
                                      static_cast<float>(std::sin(d.elevation_rad)) * up);
  // Look at the prop, turn so its centre lands at aim_px, then roll about the line of sight
  // (which keeps the prop centre where it was aimed).
  const glm::vec3 f = glm::normalize(prop.p_W - p);
  const glm::mat4 X0 = LookAlong(p, f);
  const sim::Intrinsics k = w.OutputIntrinsics();
  const glm::vec3 r_C = glm::normalize(glm::vec3(1.0f, static_cast<float>(-d.aim_px.x / k.fx), static_cast<float>(-d.aim_px.y / k.fy)));
  glm::mat4 Q(1.0f);  // takes r_C to the x axis
  const glm::vec3 axis = glm::cross(r_C, glm::vec3(1, 0, 0));
  if (glm::length(axis) > 1e-7f) Q = glm::rotate(glm::mat4(1.0f), std::asin(std::min(1.0f, glm::length(axis))), glm::normalize(axis));
  const glm::mat4 roll = glm::translate(glm::mat4(1.0f), p) * glm::rotate(glm::mat4(1.0f), static_cast<float>(d.roll_rad), f) *
                         glm::translate(glm::mat4(1.0f), -p);
  d.X_WC = roll * X0 * Q;
  return d;
}

// A hallway view: near a random place, yaw uniform, height / pitch / roll in range.
struct HallwayDraw {
  int place = -1;
  double yaw_rad = 0, pitch_rad = 0, roll_rad = 0, height_m = 0;
  glm::mat4 X_WC{1.0f};
};

HallwayDraw DrawHallway(const World& world, const DatagenOptions& o, Rng& rng) {
  HallwayDraw d;
  const Place& q = world.truth.places[rng.Index(static_cast<int>(world.truth.places.size()))];
  d.place = q.id;
  const double x = q.x + rng.Uniform(-o.position_jitter_m, o.position_jitter_m);
  const double y = q.y + rng.Uniform(-o.position_jitter_m, o.position_jitter_m);
  d.yaw_rad = rng.Uniform(0, 2 * M_PI);
  d.height_m = rng.Uniform(o.camera_height_min_m, o.camera_height_max_m);
  d.pitch_rad = rng.Uniform(o.pitch_min_deg, o.pitch_max_deg) * kDeg;
  d.roll_rad = rng.Uniform(-o.hallway_roll_max_deg, o.hallway_roll_max_deg) * kDeg;
  // A camera chain of its own (yaw, height, pitch, roll), not a robot base pose.
  glm::mat4 X = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(x, y, 0.0f)), static_cast<float>(d.yaw_rad),
                            glm::vec3(0, 0, 1));
  X = glm::translate(X, glm::vec3(0, 0, static_cast<float>(d.height_m)));
  X = glm::rotate(X, static_cast<float>(-d.pitch_rad), glm::vec3(0, 1, 0));
  d.X_WC = glm::rotate(X, static_cast<float>(d.roll_rad), glm::vec3(1, 0, 0));
  return d;
}

// ---------------------------------------------------------------------------------------
// Acceptance of one instance in one frame.

enum class Seen { kGood, kNotVisible, kBorder, kSmall, kOblique };

const char* SeenName(Seen s) {
  switch (s) {
    case Seen::kGood: return "good";
    case Seen::kNotVisible: return "below_visible_fraction";
    case Seen::kBorder: return "cut_by_border";
    case Seen::kSmall: return "too_small";
    case Seen::kOblique: return "outside_view_ranges";
  }
  return "?";
}

// The prop's front rectangle stays `border_px` inside the image and projects in front.
bool RectangleInside(const Prop& prop, const glm::mat4& X_WC, const CameraConfig& w, int border_px, cv::Rect2f* bounds) {
  const glm::vec3 n(std::cos(prop.yaw), std::sin(prop.yaw), 0.0f), e(-n.y, n.x, 0.0f), z(0, 0, 1);
  float u0 = 1e9f, v0 = 1e9f, u1 = -1e9f, v1 = -1e9f;
  for (glm::vec2 c : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
    glm::vec2 uv;
    if (!ProjectToWebcam(prop.p_W + e * (c.x * prop.size.x / 2) + z * (c.y * prop.size.y / 2), X_WC, w, &uv)) return false;
    u0 = std::min(u0, uv.x), v0 = std::min(v0, uv.y), u1 = std::max(u1, uv.x), v1 = std::max(v1, uv.y);
  }
  if (bounds) *bounds = cv::Rect2f(u0, v0, u1 - u0, v1 - v0);
  return u0 >= border_px && v0 >= border_px && u1 <= w.width - border_px && v1 <= w.height - border_px;
}

Seen Judge(const Prop& prop, const PropInView& in, const glm::mat4& X_WC, const CameraConfig& w, const DatagenOptions& o) {
  const cv::Rect inner(o.border_px, o.border_px, w.width - 2 * o.border_px, w.height - 2 * o.border_px);
  if ((in.box & inner) != in.box || !RectangleInside(prop, X_WC, w, o.border_px, nullptr)) return Seen::kBorder;
  if (in.visible_fraction < o.min_visible_fraction) return Seen::kNotVisible;
  if (std::min(in.box.width, in.box.height) < o.min_box_px) return Seen::kSmall;
  // Seen from outside the azimuth / elevation ranges positives are drawn from (eval frames;
  // 0.5° of slack for positives, which are inside by construction).
  const glm::vec3 n(std::cos(prop.yaw), std::sin(prop.yaw), 0.0f), left(-n.y, n.x, 0.0f);
  const glm::vec3 d = glm::vec3(X_WC[3]) - prop.p_W;
  const double along = glm::dot(d, n), side = glm::dot(d, left);
  const double az = std::atan2(side, along) / kDeg, el = std::atan2(d.z, std::hypot(along, side)) / kDeg;
  if (std::abs(az) > o.azimuth_max_deg + 0.5 || el < o.elevation_min_deg - 0.5 || el > o.elevation_max_deg + 0.5)
    return Seen::kOblique;
  return Seen::kGood;
}

// ---------------------------------------------------------------------------------------
// Appearance: occluder patch and sensor noise.

// Pastes a rectangle over one side of `box`, filled from elsewhere in the frame, covering
// about `target` of the box; returns the fraction of the prop's label pixels it covers.
double PasteOccluder(cv::Mat& bgr, const cv::Mat& labels, int label, const cv::Rect& box, double target, Rng& rng,
                     cv::Rect* patch_out) {
  const int side = rng.Index(4);  // 0 left, 1 right, 2 top, 3 bottom
  const double over = rng.Uniform(0.1, 0.5);  // overhang beyond the box, fraction of its side
  cv::Rect r;
  if (side < 2) {
    const int w = std::max(1, static_cast<int>(std::lround(target * box.width)));
    const int oh = static_cast<int>(over * box.width);
    r = side == 0 ? cv::Rect(box.x - oh, box.y, w + oh, box.height) : cv::Rect(box.br().x - w, box.y, w + oh, box.height);
    const int ext = static_cast<int>(rng.Uniform(0, 0.3) * box.height);
    r.y -= ext, r.height += ext + static_cast<int>(rng.Uniform(0, 0.3) * box.height);
  } else {
    const int h = std::max(1, static_cast<int>(std::lround(target * box.height)));
    const int oh = static_cast<int>(over * box.height);
    r = side == 2 ? cv::Rect(box.x, box.y - oh, box.width, h + oh) : cv::Rect(box.x, box.br().y - h, box.width, h + oh);
    const int ext = static_cast<int>(rng.Uniform(0, 0.3) * box.width);
    r.x -= ext, r.width += ext + static_cast<int>(rng.Uniform(0, 0.3) * box.width);
  }
  r &= cv::Rect(0, 0, bgr.cols, bgr.rows);
  if (r.empty()) return 0.0;
  // Source: a same-size patch of the frame that does not touch the box.
  cv::Mat fill;
  for (int k = 0; k < 30 && fill.empty(); ++k) {
    if (bgr.cols <= r.width || bgr.rows <= r.height) break;
    const cv::Rect s(rng.Index(bgr.cols - r.width), rng.Index(bgr.rows - r.height), r.width, r.height);
    if ((s & box).empty()) fill = bgr(s).clone();
  }
  if (fill.empty()) fill = cv::Mat(r.size(), bgr.type(), cv::mean(bgr));
  fill.copyTo(bgr(r));
  *patch_out = r;
  // Covered prop pixels.
  const cv::Mat mine = labels == label;
  const int all = cv::countNonZero(mine);
  return all > 0 ? static_cast<double>(cv::countNonZero(mine(r))) / all : 0.0;
}

// Gaussian noise of std-dev `sigma` (8-bit levels), seeded; rounds and saturates.
void AddNoise(cv::Mat& bgr, double sigma, uint64_t seed) {
  if (sigma <= 0) return;
  cv::RNG rng(seed);
  cv::Mat noise(bgr.size(), CV_32FC3), f;
  rng.fill(noise, cv::RNG::NORMAL, 0.0, sigma);
  bgr.convertTo(f, CV_32FC3);
  f += noise;
  f.convertTo(bgr, CV_8UC3);
}

// The window-size grey sample of `box`: grown by `margin` per side, widened to the window's
// aspect about its centre, border-replicated where it leaves the frame, INTER_AREA.
cv::Mat WindowSample(const cv::Mat& bgr, const cv::Rect& box, const DatagenOptions& o) {
  double w = box.width * (1 + 2 * o.crop_margin), h = box.height * (1 + 2 * o.crop_margin);
  const double aspect = static_cast<double>(o.window_width) / o.window_height;
  if (w / h < aspect) w = h * aspect; else h = w / aspect;
  const double cx = box.x + box.width / 2.0, cy = box.y + box.height / 2.0;
  const cv::Rect crop(static_cast<int>(std::lround(cx - w / 2)), static_cast<int>(std::lround(cy - h / 2)),
                      std::max(1, static_cast<int>(std::lround(w))), std::max(1, static_cast<int>(std::lround(h))));
  const cv::Rect inside = crop & cv::Rect(0, 0, bgr.cols, bgr.rows);
  cv::Mat grey, padded, out;
  cv::cvtColor(bgr(inside), grey, cv::COLOR_BGR2GRAY);
  cv::copyMakeBorder(grey, padded, inside.y - crop.y, crop.br().y - inside.br().y, inside.x - crop.x,
                     crop.br().x - inside.br().x, cv::BORDER_REPLICATE);
  cv::resize(padded, out, cv::Size(o.window_width, o.window_height), 0, 0, cv::INTER_AREA);
  return out;
}

// ---------------------------------------------------------------------------------------
// Output.

void WritePng(const fs::path& path, const cv::Mat& img) { sim::WritePng(path.string(), img); }

std::string FileName(const char* dir, int index) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s/img_%04d.png", dir, index + 1);
  return buf;
}

std::string BoxesLine(const std::string& path, const std::vector<cv::Rect>& boxes) {
  std::ostringstream s;
  s << path << ' ' << boxes.size();
  for (const cv::Rect& b : boxes) s << ' ' << b.x << ' ' << b.y << ' ' << b.width << ' ' << b.height;
  s << '\n';
  return s.str();
}

Json BoxJson(const cv::Rect& b) { return Json::array({b.x, b.y, b.width, b.height}); }

// X_WC as position and roll-pitch-yaw (REP-103 fixed-axis x-y-z: R = Rz(yaw) Ry(pitch) Rx(roll)).
Json PoseJson(const glm::mat4& X) {
  const double r20 = X[0][2], r21 = X[1][2], r22 = X[2][2], r10 = X[0][1], r00 = X[0][0];
  const double pitch = std::asin(std::clamp(-r20, -1.0, 1.0));
  const double roll = std::atan2(r21, r22), yaw = std::atan2(r10, r00);
  auto r6 = [](double v) { return std::round(v * 1e6) / 1e6; };
  return Json{{"p_m", {r6(X[3][0]), r6(X[3][1]), r6(X[3][2])}}, {"rpy_rad", {r6(roll), r6(pitch), r6(yaw)}}};
}

double R6(double v) { return std::round(v * 1e6) / 1e6; }

// DatagenOptions as JSON, through the options visitor.
Json PropJson(const Prop& p) {
  return Json{{"label", p.label}, {"name", p.name}, {"kind", p.kind},
              {"p_W_m", {R6(p.p_W.x), R6(p.p_W.y), R6(p.p_W.z)}}, {"yaw_rad", R6(p.yaw)},
              {"size_m", {R6(p.size.x), R6(p.size.y)}}};
}

}  // namespace
}  // namespace internal

using namespace internal;

// ---------------------------------------------------------------------------------------
// Options.

void DatagenOptions::Visit(common::OptionsVisitor& v) {
  v.Field("world", &world, "world name (assets/hallways/NAME) or directory");
  v.Field("object", &object, "prop name (e.g. \"IAI logo\") or prop kind (e.g. exit_sign)");
  v.Field("positives", &positives, "positive samples, [1, 100000] (training mode)");
  v.Field("negatives", &negatives, "negative frames, [0, 100000] (training mode)");
  v.Field("eval", &eval, "evaluation mode: `frames` hallway/aimed frames listing every instance");
  v.Field("frames", &frames, "evaluation frames, [1, 100000] (eval mode)");
  v.Field("seed", &seed, "seed of every random draw, >= 0");
  v.Field("window_width", &window_width, ".vec sample width, px, [4, 256]");
  v.Field("window_height", &window_height, ".vec sample height, px, [4, 256]");
  v.Field("distance_min_m", &distance_min_m, "positive camera-prop distance, m, [0.2, 50]");
  v.Field("distance_max_m", &distance_max_m, "m, [distance_min_m, 50]");
  v.Field("azimuth_max_deg", &azimuth_max_deg, "|azimuth| from the prop's outward normal, deg, [0, 85]");
  v.Field("elevation_min_deg", &elevation_min_deg, "camera above the prop's horizontal plane, deg, [-85, 85]");
  v.Field("elevation_max_deg", &elevation_max_deg, "deg, [elevation_min_deg, 85]");
  v.Field("roll_max_deg", &roll_max_deg, "|roll| about the line of sight, deg, [0, 90]");
  v.Field("aim_jitter", &aim_jitter, "prop centre within this fraction of the half-image from the centre, [0, 1]");
  v.Field("light_min", &light_min, "light level (WorldState::light_level), [0, 4]");
  v.Field("light_max", &light_max, "[light_min, 4]");
  v.Field("noise_min", &noise_min, "Gaussian noise std-dev on the 640x480 frame, 8-bit levels, [0, 50]");
  v.Field("noise_max", &noise_max, "[noise_min, 50]");
  v.Field("occlusion_probability", &occlusion_probability, "chance of an occluder patch on a positive, [0, 1]");
  v.Field("occlusion_max", &occlusion_max, "largest fraction of the prop's pixels the patch covers, [0, 0.9]");
  v.Field("min_visible_fraction", &min_visible_fraction, "least rendered visible fraction of the prop, [0, 1]");
  v.Field("min_box_px", &min_box_px, "least shorter box side, px, [1, 480]");
  v.Field("border_px", &border_px, "box and projected prop keep this far from the image border, px, [0, 100]");
  v.Field("max_attempts", &max_attempts, "camera draws per sample before giving up, [1, 100000]");
  v.Field("clearance_m", &clearance_m, "camera's least distance to any triangle (walls, floor, ceiling, props), m, [0, 2]");
  v.Field("max_place_distance_m", &max_place_distance_m, "a ground-truth place within this, in sight, m, (0, 20]");
  v.Field("place_sight_height_m", &place_sight_height_m, "height of the place point sighted, m, [0.05, 10]");
  v.Field("position_jitter_m", &position_jitter_m, "hallway views: x/y offset from the place, m, [0, 5]");
  v.Field("camera_height_min_m", &camera_height_min_m, "hallway views: camera height, m, [0.05, 10]");
  v.Field("camera_height_max_m", &camera_height_max_m, "m, [camera_height_min_m, 10]");
  v.Field("pitch_min_deg", &pitch_min_deg, "hallway views: pitch up, deg, [-89, 89] (robot: 45)");
  v.Field("pitch_max_deg", &pitch_max_deg, "deg, [pitch_min_deg, 89]");
  v.Field("hallway_roll_max_deg", &hallway_roll_max_deg, "hallway views: |roll|, deg, [0, 90]");
  v.Field("eval_aimed_fraction", &eval_aimed_fraction, "eval frames aimed at a random instance, [0, 1]");
  v.Field("crop_margin", &crop_margin, ".vec crop: box grown by this fraction per side, [0, 2]");
  v.Field("high_res", &high_res, "render 1600x1200 then INTER_AREA to 640x480 (as the runner)");
  v.Field("save_labels", &save_labels, "also write labels/img_NNNN.png (16-bit prop labels)");
  v.Field("webcam_model", &webcam_model,
          "render through the robot's webcam model (CameraConfig::Webcam(), the C910) instead of the ideal pinhole");
}

std::string DatagenOptions::Validate() const {
  using common::CheckRange;
  if (world.empty()) return "world: a world is required";
  if (object.empty()) return "object: an object (prop name or kind) is required";
  for (const std::string& m :
       {common::CheckRange("positives", positives, 1, 100000), common::CheckRange("negatives", negatives, 0, 100000),
        common::CheckRange("frames", frames, 1, 100000), common::CheckMin("seed", seed, 0),
        common::CheckRange("window_width", window_width, 4, 256), common::CheckRange("window_height", window_height, 4, 256),
        common::CheckRange("distance_min_m", distance_min_m, 0.2, 50), common::CheckRange("distance_max_m", distance_max_m, distance_min_m, 50),
        common::CheckRange("azimuth_max_deg", azimuth_max_deg, 0, 85), common::CheckRange("elevation_min_deg", elevation_min_deg, -85, 85),
        common::CheckRange("elevation_max_deg", elevation_max_deg, elevation_min_deg, 85), common::CheckRange("roll_max_deg", roll_max_deg, 0, 90),
        common::CheckRange("aim_jitter", aim_jitter, 0, 1), common::CheckRange("light_min", light_min, 0, 4),
        common::CheckRange("light_max", light_max, light_min, 4), common::CheckRange("noise_min", noise_min, 0, 50),
        common::CheckRange("noise_max", noise_max, noise_min, 50), common::CheckRange("occlusion_probability", occlusion_probability, 0, 1),
        common::CheckRange("occlusion_max", occlusion_max, 0, 0.9), common::CheckRange("min_visible_fraction", min_visible_fraction, 0, 1),
        common::CheckRange("min_box_px", min_box_px, 1, 480), common::CheckRange("border_px", border_px, 0, 100),
        common::CheckRange("max_attempts", max_attempts, 1, 100000), common::CheckRange("clearance_m", clearance_m, 0, 2),
        common::CheckRange("max_place_distance_m", max_place_distance_m, 1e-6, 20),
        common::CheckRange("place_sight_height_m", place_sight_height_m, 0.05, 10),
        common::CheckRange("position_jitter_m", position_jitter_m, 0, 5), common::CheckRange("camera_height_min_m", camera_height_min_m, 0.05, 10),
        common::CheckRange("camera_height_max_m", camera_height_max_m, camera_height_min_m, 10),
        common::CheckRange("pitch_min_deg", pitch_min_deg, -89, 89), common::CheckRange("pitch_max_deg", pitch_max_deg, pitch_min_deg, 89),
        common::CheckRange("hallway_roll_max_deg", hallway_roll_max_deg, 0, 90),
        common::CheckRange("eval_aimed_fraction", eval_aimed_fraction, 0, 1), common::CheckRange("crop_margin", crop_margin, 0, 2)}) {
    if (!m.empty()) return m;
  }
  return "";
}

void ApplyDatagenYaml(const std::string& path, DatagenOptions* options, common::YamlLines* lines) {
  const YAML::Node root = common::ReadYamlFile(path);
  if (!root.IsNull() && !root.IsMap()) throw common::InputError(path, "", "", "datagen options are a YAML mapping");
  common::ApplyYaml(root, path, "", [options](common::OptionsVisitor& v) { options->Visit(v); }, {}, lines);
}

std::string DatagenYaml(const DatagenOptions& options) {
  DatagenOptions copy = options;
  return common::DumpYaml([&copy](common::OptionsVisitor& v) { copy.Visit(v); });
}

void ParseWindow(const std::string& text, int* width, int* height) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X'))
    throw common::InputError("<argument>", "--window", text, "expected WxH, e.g. 24x24");
  if (w < 4 || w > 256 || h < 4 || h > 256)
    throw common::InputError("<argument>", "--window", text, "each side must be in [4, 256] px");
  *width = w, *height = h;
}

std::vector<const Prop*> MatchProps(const World& world, const std::string& object) {
  std::vector<const Prop*> out;
  for (const Prop& p : world.truth.props)
    if (p.name == object) out.push_back(&p);
  if (out.empty())
    for (const Prop& p : world.truth.props)
      if (p.kind == object) out.push_back(&p);
  if (out.empty()) {
    std::set<std::string> kinds;
    std::string names;
    for (const Prop& p : world.truth.props) {
      kinds.insert(p.kind);
      names += (names.empty() ? "" : ", ") + p.name;
    }
    std::string ks;
    for (const std::string& k : kinds) ks += (ks.empty() ? "" : ", ") + k;
    throw common::InputError("<argument>", "--object", object,
                              "no prop of that name or kind in world " + world.name + "; kinds: " + ks + "; names: " + names);
  }
  return out;
}

std::string DatagenReport::Summary() const {
  char buf[512];
  const int written = positives + negatives + frames;
  std::snprintf(buf, sizeof buf,
                "%d positives, %d negatives, %d eval frames in %.1f s (%.2f samples/s); %d draws, rejected: "
                "%d free space, %d not visible, %d border, %d small, %d instance in negative",
                positives, negatives, frames, seconds, seconds > 0 ? written / seconds : 0.0, attempts, rejected_free_space,
                rejected_not_visible, rejected_border, rejected_small, rejected_instance);
  return buf;
}

// ---------------------------------------------------------------------------------------
// Generation.

DatagenReport GenerateCascadeData(const World& world, const DatagenOptions& o, const std::string& out_dir,
                                  Renderer* renderer) {
  const auto t0 = std::chrono::steady_clock::now();
  common::ThrowIfInvalid(o.Validate(), "<options>", "");
  if (world.truth.places.empty()) throw common::InputError(world.directory, "places", "", "the world has no ground-truth places");
  const std::vector<const Prop*> targets = MatchProps(world, o.object);
  std::set<std::string> kinds;
  for (const Prop* p : targets) kinds.insert(p->kind);
  std::set<int> target_labels, kind_labels;
  for (const Prop* p : targets) target_labels.insert(p->label);
  for (const Prop& p : world.truth.props)
    if (kinds.count(p.kind)) kind_labels.insert(p.label);
  auto prop_of = [&world](int label) -> const Prop* {
    for (const Prop& p : world.truth.props)
      if (p.label == label) return &p;
    return nullptr;
  };

  // Renderer and free space.
  std::unique_ptr<Renderer> own;
  if (!renderer) {
    // The ideal pinhole by default: the data's own light and noise draws are its
    // augmentation, and the shipped cascades are trained on it (docs/cascades.md); the
    // robot's C910 model to evaluate them on what SPLINTR sees.
    CameraConfig webcam = o.webcam_model ? CameraConfig::Webcam() : CameraConfig::IdealWebcam();
    webcam.color.high_res = o.high_res;
    own = std::make_unique<Renderer>(world, webcam, CameraConfig::Kinect());
    renderer = own.get();
  }
  const CameraConfig& cam = renderer->webcam();
  const FreeSpace free_space(world, o);

  // Output directories.
  const fs::path out(out_dir);
  std::error_code ec;
  for (const char* sub : {"", "pos", "neg", "frames", "labels"}) {
    if ((sub == std::string("pos") || sub == std::string("neg")) && o.eval) continue;
    if (sub == std::string("frames") && !o.eval) continue;
    if (sub == std::string("labels") && !o.save_labels) continue;
    fs::create_directories(out / sub, ec);
    if (ec) throw common::InputError((out / sub).string(), "--out", out_dir, "cannot create directory: " + ec.message());
  }

  DatagenReport report;
  Json samples = Json::array();
  std::string info, bg, ignore;
  std::vector<cv::Mat> vec;

  // One capture with light and noise from `rng`; returns the frame, labels, visible props.
  struct Shot {
    Views views;
    std::vector<PropInView> seen;
    double light = 1, noise = 0;
    uint64_t noise_seed = 0;
  };
  auto capture = [&](const glm::mat4& X_WC, Rng& rng) {
    Shot s;
    s.light = rng.Uniform(o.light_min, o.light_max);
    s.noise = rng.Uniform(o.noise_min, o.noise_max);
    s.noise_seed = rng.Bits();
    WorldState state;
    state.light_level = static_cast<float>(s.light);
    // Each sample its own capture: the model's state (exposure, frame count) starts afresh,
    // so a sample does not depend on the ones drawn before it. The ideal pinhole has no
    // noise of its own (its noise is the draw above), so the seed only reaches the model.
    if (o.webcam_model) renderer->ResetWebcam();
    s.views = renderer->Capture(X_WC, X_WC, state, o.webcam_model ? s.noise_seed : 0);
    s.seen = PropsInView(s.views.labels, world, X_WC, cam);
    return s;
  };
  auto no_view = [&](const char* what, int index) {
    throw common::InputError("<options>", "max_attempts", std::to_string(o.max_attempts),
                              std::string("no acceptable view for ") + what + " " + std::to_string(index + 1) + " of " +
                                  o.object + " in " + world.name + " (" + report.Summary() + ")");
  };
  // Sorts the matched instances of a frame into boxes and ignore boxes.
  auto instances = [&](const Shot& s, const glm::mat4& X_WC, int first_label, std::vector<cv::Rect>* boxes,
                       std::vector<cv::Rect>* ignores, Json* list) {
    for (int pass = 0; pass < 2; ++pass) {
      for (const PropInView& in : s.seen) {
        if (!target_labels.count(in.label) || (pass == 0) != (in.label == first_label)) continue;
        const Prop* p = prop_of(in.label);
        const Seen judged = Judge(*p, in, X_WC, cam, o);
        (judged == Seen::kGood ? boxes : ignores)->push_back(in.box);
        list->push_back(Json{{"label", in.label}, {"name", p->name}, {"box", BoxJson(in.box)},
                             {"visible_fraction", R6(in.visible_fraction)}, {"visible_pixels", in.visible_pixels},
                             {"status", judged == Seen::kGood ? "box" : "ignore"}, {"reason", SeenName(judged)}});
      }
    }
  };

  if (!o.eval) {
    // Positives.
    for (int i = 0; i < o.positives; ++i) {
      bool done = false;
      for (int a = 0; a < o.max_attempts && !done; ++a) {
        Rng rng(o.seed, kPositive, i, a);
        const Prop& prop = *targets[rng.Index(static_cast<int>(targets.size()))];
        const PositiveDraw d = DrawAround(prop, o, cam, rng);
        ++report.attempts;
        // Cheap geometric checks before rendering.
        cv::Rect2f proj;
        if (!RectangleInside(prop, d.X_WC, cam, o.border_px, &proj)) { ++report.rejected_border; continue; }
        if (std::min(proj.width, proj.height) < o.min_box_px) { ++report.rejected_small; continue; }
        if (!free_space.Contains(glm::vec3(d.X_WC[3]))) { ++report.rejected_free_space; continue; }
        // Render and judge from the label image.
        Shot s = capture(d.X_WC, rng);
        const PropInView* in = nullptr;
        for (const PropInView& q : s.seen)
          if (q.label == prop.label) in = &q;
        if (!in) { ++report.rejected_not_visible; continue; }
        const Seen judged = Judge(prop, *in, d.X_WC, cam, o);
        if (judged == Seen::kBorder) { ++report.rejected_border; continue; }
        if (judged == Seen::kNotVisible) { ++report.rejected_not_visible; continue; }
        if (judged == Seen::kSmall || judged == Seen::kOblique) { ++report.rejected_small; continue; }
        // Occluder, noise, then the frame and its window sample.
        cv::Mat frame = s.views.rgb;
        double occluded = 0.0;
        cv::Rect patch;
        if (o.occlusion_max > 0 && rng.Chance(o.occlusion_probability))
          occluded = PasteOccluder(frame, s.views.labels, prop.label, in->box, rng.Uniform(0.05, 1.0) * o.occlusion_max, rng, &patch);
        AddNoise(frame, s.noise, s.noise_seed);
        const std::string file = FileName("pos", i);
        WritePng(out / file, frame);
        if (o.save_labels) WritePng(out / FileName("labels", i), s.views.labels);
        vec.push_back(WindowSample(frame, in->box, o));
        std::vector<cv::Rect> boxes, ignores;
        Json list = Json::array();
        instances(s, d.X_WC, prop.label, &boxes, &ignores, &list);
        info += BoxesLine(file, boxes);
        Json rec{{"file", file}, {"type", "positive"}, {"index", i}, {"attempt", a},
                 {"prop", prop.name}, {"label", prop.label}, {"box", BoxJson(in->box)},
                 {"X_WC", PoseJson(d.X_WC)}, {"distance_m", R6(d.distance_m)}, {"azimuth_rad", R6(d.azimuth_rad)},
                 {"elevation_rad", R6(d.elevation_rad)}, {"roll_rad", R6(d.roll_rad)},
                 {"aim_px", {R6(d.aim_px.x), R6(d.aim_px.y)}}, {"light_level", R6(s.light)},
                 {"noise_sigma", R6(s.noise)}, {"occlusion_fraction", R6(occluded)},
                 {"occluder_box", patch.empty() ? Json(nullptr) : BoxJson(patch)},
                 {"visible_fraction", R6(in->visible_fraction)}, {"instances", list}};
        samples.push_back(rec);
        ++report.positives;
        done = true;
      }
      if (!done) no_view("positive", i);
    }
    // Negatives.
    for (int i = 0; i < o.negatives; ++i) {
      bool done = false;
      for (int a = 0; a < o.max_attempts && !done; ++a) {
        Rng rng(o.seed, kNegative, i, a);
        const HallwayDraw d = DrawHallway(world, o, rng);
        ++report.attempts;
        if (!free_space.Contains(glm::vec3(d.X_WC[3]))) { ++report.rejected_free_space; continue; }
        Shot s = capture(d.X_WC, rng);
        bool instance = false;
        for (const PropInView& q : s.seen) instance |= kind_labels.count(q.label) > 0;
        if (instance) { ++report.rejected_instance; continue; }
        cv::Mat frame = s.views.rgb;
        AddNoise(frame, s.noise, s.noise_seed);
        const std::string file = FileName("neg", i);
        WritePng(out / file, frame);
        if (o.save_labels) WritePng(out / (std::string("labels/neg_") + fs::path(file).filename().string()), s.views.labels);
        bg += file + "\n";
        samples.push_back(Json{{"file", file}, {"type", "negative"}, {"index", i}, {"attempt", a}, {"place", d.place},
                               {"X_WC", PoseJson(d.X_WC)}, {"height_m", R6(d.height_m)}, {"yaw_rad", R6(d.yaw_rad)},
                               {"pitch_rad", R6(d.pitch_rad)}, {"roll_rad", R6(d.roll_rad)}, {"light_level", R6(s.light)},
                               {"noise_sigma", R6(s.noise)}});
        ++report.negatives;
        done = true;
      }
      if (!done) no_view("negative", i);
    }
  } else {
    // Evaluation frames: aimed or hallway views, every instance listed.
    for (int i = 0; i < o.frames; ++i) {
      bool done = false;
      for (int a = 0; a < o.max_attempts && !done; ++a) {
        Rng rng(o.seed, kEval, i, a);
        const bool aimed = rng.Chance(o.eval_aimed_fraction);
        Json rec{{"file", FileName("frames", i)}, {"type", aimed ? "eval_aimed" : "eval_hallway"}, {"index", i}, {"attempt", a}};
        glm::mat4 X_WC;
        if (aimed) {
          const Prop& prop = *targets[rng.Index(static_cast<int>(targets.size()))];
          const PositiveDraw d = DrawAround(prop, o, cam, rng);
          X_WC = d.X_WC;
          rec["aimed_at"] = prop.name;
          rec["distance_m"] = R6(d.distance_m), rec["azimuth_rad"] = R6(d.azimuth_rad);
          rec["elevation_rad"] = R6(d.elevation_rad), rec["roll_rad"] = R6(d.roll_rad);
        } else {
          const HallwayDraw d = DrawHallway(world, o, rng);
          X_WC = d.X_WC;
          rec["place"] = d.place, rec["height_m"] = R6(d.height_m), rec["yaw_rad"] = R6(d.yaw_rad);
          rec["pitch_rad"] = R6(d.pitch_rad), rec["roll_rad"] = R6(d.roll_rad);
        }
        ++report.attempts;
        if (!free_space.Contains(glm::vec3(X_WC[3]))) { ++report.rejected_free_space; continue; }
        Shot s = capture(X_WC, rng);
        cv::Mat frame = s.views.rgb;
        AddNoise(frame, s.noise, s.noise_seed);
        const std::string file = FileName("frames", i);
        WritePng(out / file, frame);
        if (o.save_labels) WritePng(out / FileName("labels", i), s.views.labels);
        std::vector<cv::Rect> boxes, ignores;
        Json list = Json::array();
        instances(s, X_WC, -1, &boxes, &ignores, &list);
        info += BoxesLine(file, boxes);
        ignore += BoxesLine(file, ignores);
        rec["X_WC"] = PoseJson(X_WC);
        rec["light_level"] = R6(s.light), rec["noise_sigma"] = R6(s.noise);
        rec["occlusion_fraction"] = 0.0;
        rec["instances"] = list;
        samples.push_back(rec);
        ++report.frames;
        done = true;
      }
      if (!done) no_view("eval frame", i);
    }
  }

  // List files, the .vec, and the manifest.
  common::WriteFileAtomic((out / "info.dat").string(), info);
  if (!o.eval) {
    common::WriteFileAtomic((out / "bg.txt").string(), bg);
    splintr::cascade::WriteVec((out / "pos.vec").string(), vec, o.window_width, o.window_height);
  } else {
    common::WriteFileAtomic((out / "ignore.dat").string(), ignore);
  }
  DatagenOptions copy = o;
  const Json options = common::OptionsToJson([&copy](common::OptionsVisitor& v) { copy.Visit(v); });
  Json props = Json::array();
  for (const Prop* p : targets) props.push_back(PropJson(*p));
  Json kinds_json = Json::array();
  for (const std::string& k : kinds) kinds_json.push_back(k);
  Json manifest{
      {"format", "splintr cascade-data 1"},
      {"frames", "REP-103: metres, radians; X_WC = pose of webcam C (x forward, y left, z up) in world W; "
                 "rpy_rad = fixed-axis roll, pitch, yaw (R = Rz Ry Rx); boxes [x, y, w, h] px in the 640x480 frame"},
      {"world", world.name},
      {"options", options},
      {"webcam", {{"width", cam.width}, {"height", cam.height}, {"hfov_rad", R6(cam.hfov_rad)}, {"high_res", cam.color.high_res}, {"model", o.webcam_model ? "C910 (CameraConfig::Webcam)" : "ideal pinhole"}}},
      {"props", props},
      {"negative_kinds", kinds_json},
      {"counts", {{"positives", report.positives}, {"negatives", report.negatives}, {"frames", report.frames},
                  {"attempts", report.attempts}, {"rejected_free_space", report.rejected_free_space},
                  {"rejected_not_visible", report.rejected_not_visible}, {"rejected_border", report.rejected_border},
                  {"rejected_small", report.rejected_small}, {"rejected_instance", report.rejected_instance}}},
      {"samples", samples}};
  common::WriteFileAtomic((out / "manifest.json").string(), manifest.dump(1) + "\n");
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return report;
}

}  // namespace testbed::datagen
