// sim/render with real OSMesa rendering: depth accuracy and range, label alignment with
// projected prop corners, determinism, world state (lights, hidden/moved props, doors), the
// surface-class image, specular floors and multiply decals.
#include <catch2/catch.hpp>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <opencv2/imgproc.hpp>

#include "../../support/corridor_plan.h"
#include "../../support/dressed_plan.h"
#include "sim/render/renderer.h"
#include "sim/robot_create/create.h"
#include "sim/world/build.h"
#include "sim/world/load.h"

namespace {

// A 10 m corridor along +x (end wall at x = 11), a door on the left (plate on the latch
// side) and a poster on the right.
const std::string kPlan = splintr::testing::CorridorPlan(
    "render_corridor", 9, "#d0ccc0",
    "  - {corridor: hall, side: left, at: 5.0, number: \"101\"}\n",
    "  - {kind: poster, corridor: hall, side: right, at: 3.0, name: \"poster A\", title: \"HELLO\"}\n");

const sim::World& TestWorld() {
  static const sim::World w = sim::BuildWorldFromPlanText(kPlan, "inline");
  return w;
}

// Depth camera at (x, 0, 0.3) looking along +x at the end wall (x = 11).
glm::mat4 DepthAt(float x) { return sim::ToMat4(sim::Pose2{x, 0, 0}) * glm::translate(glm::mat4(1.0f), {0, 0, 0.3f}); }

// The robot's two cameras, as the tests vary them: the pinhole (the webcam model's own tests
// are in webcam_model_test.cpp).
struct Cameras {
  sim::CameraConfig webcam = sim::CameraConfig::IdealWebcam();
  sim::CameraConfig depth = sim::CameraConfig::Kinect();
};

// Disparity quantisation half-step at depth z plus millimetre rounding: the largest error
// of a noise-free Kinect reading (Δz = z² · step / (f · b)).
double QuantTolerance(const sim::DepthSensor& d, double z) {
  return 0.5 * z * z * d.disparity_step_px / (d.disparity_focal_px * d.baseline_m) + 0.0005 + 1e-6;
}

cv::Mat Centre(const cv::Mat& m, int half) {
  return m(cv::Rect(m.cols / 2 - half, m.rows / 2 - half, 2 * half, 2 * half));
}

const sim::Prop& Plate(const sim::World& w) {
  for (const auto& p : w.truth.props)
    if (p.kind == "room_plate") return p;
  FAIL("no room plate");
  return w.truth.props.front();
}

}  // namespace

TEST_CASE("depth of a wall at a known distance reads back within quantisation", "[render][depth]") {
  Cameras o;
  o.depth.depth.noise = false;
  o.webcam.color.high_res = false;
  sim::Renderer r(TestWorld(), o.webcam, o.depth);
  for (const double z : {0.8, 2.0, 3.5, 4.4}) {
    INFO("z = " << z);
    const cv::Mat d = r.RenderDepth(DepthAt(static_cast<float>(11.0 - z)), {}, 0);
    REQUIRE(d.type() == CV_16UC1);
    REQUIRE(d.size() == cv::Size(640, 480));
    const cv::Mat c = Centre(d, 40);
    double lo, hi;
    cv::minMaxLoc(c, &lo, &hi);
    CHECK(std::fabs(lo / 1000.0 - z) <= QuantTolerance(o.depth.depth, z));
    CHECK(std::fabs(hi / 1000.0 - z) <= QuantTolerance(o.depth.depth, z));
  }
}

TEST_CASE("walls out of the valid range read 0", "[render][depth]") {
  Cameras o;
  o.depth.depth.noise = false;
  sim::Renderer r(TestWorld(), o.webcam, o.depth);
  // 7 m (beyond 4.5 m) and 0.3 m (nearer than 0.5 m).
  for (const double z : {7.0, 0.3}) {
    INFO("z = " << z);
    const cv::Mat d = r.RenderDepth(DepthAt(static_cast<float>(11.0 - z)), {}, 0);
    CHECK(cv::countNonZero(Centre(d, 20)) == 0);
  }
  // The floor nearer than 4.5 m is still seen in the bottom rows at 7 m.
  const cv::Mat far = r.RenderDepth(DepthAt(4.0f), {}, 0);
  CHECK(cv::countNonZero(far.rowRange(470, 480)) > 0);
}

TEST_CASE("depth noise follows the axial model's size", "[render][depth]") {
  Cameras o;
  sim::Renderer r(TestWorld(), o.webcam, o.depth);
  const cv::Mat d = r.RenderDepth(DepthAt(9.0f), {}, 42);
  cv::Mat c;
  Centre(d, 60).convertTo(c, CV_64F, 1e-3);
  cv::Scalar mean, sd;
  cv::meanStdDev(c, mean, sd, c > 0);
  // σz(2 m) = 0.0012 + 0.0019 · 1.6² = 6.1 mm, quantised in 11.5 mm steps: sqrt(6.1² + 11.5²/12) ≈ 6.9 mm.
  CHECK(mean[0] == Approx(2.0).margin(0.005));
  CHECK(sd[0] > 0.0035);
  CHECK(sd[0] < 0.014);
}

TEST_CASE("depth pixels at a depth discontinuity are dropped", "[render][depth]") {
  // Facing an open doorway 1 m away: the jamb edges jump from the wall (1 m) to the
  // closet's back wall (2.5 m). Rows at the camera's height cross both jambs.
  const glm::mat4 X_WD = sim::ToMat4(sim::Pose2{5.0, 0.0, M_PI / 2}) * glm::translate(glm::mat4(1.0f), {0, 0, 1.0f});
  sim::WorldState open;
  open.doors = {sim::DoorState::kOpen};
  auto zeros_in_band = [&](bool dropout) {
    Cameras o;
    o.depth.depth.noise = false;
    o.depth.depth.dropout = dropout;
    sim::Renderer r(TestWorld(), o.webcam, o.depth);
    const cv::Mat d = r.RenderDepth(X_WD, open, 0);
    const cv::Mat band = d.rowRange(220, 260);
    return band.rows * band.cols - cv::countNonZero(band);
  };
  CHECK(zeros_in_band(false) == 0);
  CHECK(zeros_in_band(true) >= 2 * 40);  // at least one column per jamb
}

TEST_CASE("a door plate lands where its projected corners say", "[render][labels]") {
  const sim::World& w = TestWorld();
  const sim::Prop& plate = Plate(w);
  for (const bool high_res : {true, false}) {
    INFO("high_res = " << high_res);
    Cameras o;
    o.webcam.color.high_res = high_res;
    sim::Renderer r(w, o.webcam, o.depth);
    // Robot at the plate's x on the corridor centre, facing the left wall (+y).
    const glm::mat4 X_WR = sim::ToMat4(sim::Pose2{plate.p_W.x - 0.1, 0.0, M_PI / 2});
    const glm::mat4 X_WC = X_WR * o.webcam.X_RC();
    const sim::Views v = r.CaptureAt(X_WR, {}, 0);
    REQUIRE(v.labels.size() == cv::Size(640, 480));
    REQUIRE(v.rgb.size() == cv::Size(640, 480));
    CHECK(v.rgb_hi.empty() == !high_res);
    // Projected corners of the plate (right of a viewer facing it, upright).
    const glm::vec3 n(std::cos(plate.yaw), std::sin(plate.yaw), 0), right(n.y, -n.x, 0), up(0, 0, 1);
    std::vector<cv::Point2f> poly;
    for (const glm::vec2 c : {glm::vec2(-1, 1), glm::vec2(1, 1), glm::vec2(1, -1), glm::vec2(-1, -1)}) {
      glm::vec2 uv;
      REQUIRE(sim::ProjectToWebcam(plate.p_W + right * (c.x * plate.size.x / 2) + up * (c.y * plate.size.y / 2),
                                   X_WC, o.webcam, &uv));
      poly.emplace_back(uv.x, uv.y);
    }
    const cv::Rect box = cv::boundingRect(poly);
    REQUIRE((box & cv::Rect(0, 0, 640, 480)) == box);  // fully in view
    CHECK(box.width > 40);                             // 15 cm at ~1 m: a readable size
    // Pixels 1.5 px inside carry the label; pixels 1.5 px outside do not.
    constexpr double kMargin = 1.5;  // px: rasterisation + nearest downsampling
    int inside = 0, outside = 0, bad_in = 0, bad_out = 0;
    for (int y = box.y - 5; y < box.y + box.height + 5; ++y)
      for (int x = box.x - 5; x < box.x + box.width + 5; ++x) {
        const double dist = cv::pointPolygonTest(poly, cv::Point2f(x + 0.5f, y + 0.5f), true);
        const bool is_plate = v.labels.at<uint16_t>(y, x) == plate.label;
        if (dist > kMargin) ++inside, bad_in += !is_plate;
        if (dist < -kMargin) ++outside, bad_out += is_plate;
      }
    CHECK(inside > 500);
    CHECK(outside > 100);
    CHECK(bad_in == 0);
    CHECK(bad_out == 0);
    // PropsInView agrees: box within 2 px, fully visible.
    const auto seen = sim::PropsInView(v.labels, w, X_WC, o.webcam);
    const auto it = std::find_if(seen.begin(), seen.end(), [&](const sim::PropInView& p) { return p.label == plate.label; });
    REQUIRE(it != seen.end());
    CHECK(std::abs(it->box.x - box.x) <= 2);
    CHECK(std::abs(it->box.y - box.y) <= 2);
    CHECK(std::abs(it->box.width - box.width) <= 3);
    CHECK(it->visible_fraction > 0.9);
    CHECK(it->visible_fraction <= 1.0);
  }
}

TEST_CASE("same pose and seed give byte-identical images and seeds change the noise", "[render][determinism]") {
  Cameras o;
  o.webcam.color.noise_sigma = 2.0;
  const glm::mat4 X_WR = sim::ToMat4(sim::Pose2{4.0, 0.2, 0.7});
  const glm::mat4 X_WC = X_WR * o.webcam.X_RC(), X_WD = X_WR * o.depth.X_RC();
  sim::Renderer a(TestWorld(), o.webcam, o.depth);
  const sim::Views v1 = a.Capture(X_WC, X_WD, {}, 7);
  const sim::Views v2 = a.Capture(X_WC, X_WD, {}, 7);
  sim::Renderer b(TestWorld(), o.webcam, o.depth);
  const sim::Views v3 = b.CaptureAt(X_WR, {}, 7);  // the same poses from the mounts
  for (const sim::Views* v : {&v2, &v3}) {
    CHECK(cv::norm(v1.rgb_hi, v->rgb_hi, cv::NORM_INF) == 0);
    CHECK(cv::norm(v1.rgb, v->rgb, cv::NORM_INF) == 0);
    CHECK(cv::norm(v1.depth_mm, v->depth_mm, cv::NORM_INF) == 0);
    CHECK(cv::norm(v1.labels, v->labels, cv::NORM_INF) == 0);
  }
  const sim::Views v4 = a.Capture(X_WC, X_WD, {}, 8);
  CHECK(cv::norm(v1.rgb, v4.rgb, cv::NORM_INF) > 0);
  CHECK(cv::norm(v1.depth_mm, v4.depth_mm, cv::NORM_INF) > 0);
  CHECK(cv::norm(v1.labels, v4.labels, cv::NORM_INF) == 0);  // labels carry no noise
  // Not a black frame.
  CHECK(cv::mean(v1.rgb)[1] > 40);
}

TEST_CASE("a webcam-only capture gives the full capture's images without a depth frame", "[render][determinism]") {
  const sim::World& w = TestWorld();
  const glm::mat4 X_WR = sim::ToMat4(sim::Pose2{4.0, 0.2, 0.7});
  Cameras o;
  o.webcam.color.noise_sigma = 2.0;
  // The ideal camera with noise, and the C910 model (its auto exposure carries between
  // captures, so each renderer takes the same sequence: full, webcam-only, full, webcam-only).
  for (const sim::CameraConfig& webcam : {o.webcam, sim::CameraConfig::Webcam()}) {
    sim::Renderer full(w, webcam, o.depth), only(w, webcam, o.depth);
    for (uint64_t seed : {7u, 8u}) {
      const sim::Views a = full.CaptureAt(X_WR, {}, seed), b = only.CaptureWebcamAt(X_WR, {}, seed);
      CHECK(b.depth_mm.empty());
      CHECK_FALSE(a.depth_mm.empty());
      CHECK(only.last_timings().depth_draw_ms == 0);
      REQUIRE(a.rgb.size() == b.rgb.size());
      CHECK(cv::norm(a.rgb, b.rgb, cv::NORM_INF) == 0);
      CHECK(a.rgb_hi.size() == b.rgb_hi.size());
      if (!a.rgb_hi.empty()) CHECK(cv::norm(a.rgb_hi, b.rgb_hi, cv::NORM_INF) == 0);
      CHECK(cv::norm(a.labels, b.labels, cv::NORM_INF) == 0);
      CHECK(cv::norm(a.surface, b.surface, cv::NORM_INF) == 0);
      CHECK(cv::mean(b.rgb)[1] > 20);  // not a black frame
    }
  }
}

TEST_CASE("world state - light level and hidden and moved props and door states", "[render][state]") {
  const sim::World& w = TestWorld();
  const sim::Prop& plate = Plate(w);
  Cameras o;
  o.webcam.color.high_res = false;
  sim::Renderer r(w, o.webcam, o.depth);
  const glm::mat4 X_WR = sim::ToMat4(sim::Pose2{plate.p_W.x - 0.1, 0.0, M_PI / 2});
  const glm::mat4 X_WC = X_WR * o.webcam.X_RC(), X_WD = X_WR * o.depth.X_RC();
  const sim::Views base = r.Capture(X_WC, X_WD, {}, 0);
  const int plate_px = cv::countNonZero(base.labels == plate.label);
  REQUIRE(plate_px > 500);
  // Dimmer light, darker image.
  sim::WorldState dim;
  dim.light_level = 0.5f;
  CHECK(cv::mean(r.Capture(X_WC, X_WD, dim, 0).rgb)[1] < 0.8 * cv::mean(base.rgb)[1]);
  // Hidden plate: no pixel of it.
  sim::WorldState hidden;
  hidden.hidden_labels = {plate.label};
  CHECK(cv::countNonZero(r.Capture(X_WC, X_WD, hidden, 0).labels == plate.label) == 0);
  // Plate moved 0.2 m to the viewer's left (-x in W here): its box moves left.
  sim::WorldState moved;
  moved.moved_props = {{plate.label, glm::translate(glm::mat4(1.0f), glm::vec3(-0.2f, 0, 0)) * sim::PropPose(plate)}};
  const cv::Rect b0 = cv::boundingRect(base.labels == plate.label);
  const cv::Rect b1 = cv::boundingRect(r.Capture(X_WC, X_WD, moved, 0).labels == plate.label);
  CHECK(b1.x < b0.x - 40);
  CHECK(std::abs(b1.y - b0.y) <= 2);
  // Opening the door changes what the depth camera sees through the doorway.
  const glm::mat4 X_WD_door = sim::ToMat4(sim::Pose2{5.0, 0.0, M_PI / 2}) * glm::translate(glm::mat4(1.0f), {0, 0, 0.3f});
  sim::WorldState open;
  open.doors = {sim::DoorState::kOpen};
  const cv::Mat closed_d = r.RenderDepth(X_WD_door, {}, 0), open_d = r.RenderDepth(X_WD_door, open, 0);
  cv::Scalar mc = cv::mean(Centre(closed_d, 20)), mo = cv::mean(Centre(open_d, 20));
  CHECK(mc[0] == Approx(1000 + 30).margin(40));  // leaf just behind the wall plane, 1 m away
  CHECK(mo[0] > mc[0] + 1000);                    // closet back wall 1.5 m further
  // Wrong number of door states is an error.
  sim::WorldState bad;
  bad.doors = {sim::DoorState::kOpen, sim::DoorState::kOpen};
  CHECK_THROWS_AS(r.RenderDepth(X_WD_door, bad, 0), std::invalid_argument);
}

namespace {

const sim::World& DressedWorld() {
  static const sim::World w = sim::BuildWorldFromPlanText(splintr::testing::DressedPlan(), "dressed.yaml");
  return w;
}

bool In(sim::SurfaceClass c, std::initializer_list<sim::SurfaceClass> set) {
  return std::find(set.begin(), set.end(), c) != set.end();
}

}  // namespace

TEST_CASE("surface classes: ceiling above the wall/ceiling edge, wall below it", "[render][surface]") {
  using S = sim::SurfaceClass;
  for (const bool high_res : {false, true}) {
    INFO("high_res = " << high_res);
    Cameras o;
    o.webcam.color.high_res = high_res;
    sim::Renderer r(DressedWorld(), o.webcam, o.depth);
    // The robot in `block` facing its left wall (y = 1), the wall's top edge at z = 2.75.
    const glm::mat4 X_WR = sim::ToMat4(sim::Pose2{6.2, 0.0, M_PI / 2});
    const glm::mat4 X_WC = X_WR * o.webcam.X_RC();
    const sim::Views v = r.CaptureAt(X_WR, {}, 0);
    REQUIRE(v.surface.type() == CV_8UC1);
    REQUIRE(v.surface.size() == v.rgb.size());
    // The edge's image row at each column (a straight line: project two points of it).
    glm::vec2 a, b;
    REQUIRE(sim::ProjectToWebcam({5.0f, 1.0f, 2.75f}, X_WC, o.webcam, &a));
    REQUIRE(sim::ProjectToWebcam({7.4f, 1.0f, 2.75f}, X_WC, o.webcam, &b));
    constexpr int kMargin = 4;  // px: the wall angle trim (22 mm) and rasterisation at the edge
    int above = 0, above_ok = 0, below = 0, below_ok = 0;
    int counts[8] = {0};
    for (int y = 0; y < v.surface.rows; ++y)
      for (int x = 0; x < v.surface.cols; ++x) {
        const int value = std::min<int>(v.surface.at<uint8_t>(y, x), 7);
        ++counts[value];
        const float edge = a.y + (b.y - a.y) * (x + 0.5f - a.x) / (b.x - a.x);
        const S c = static_cast<S>(value);
        if (y + 0.5f < edge - kMargin) ++above, above_ok += In(c, {S::kCeiling, S::kFixture});
        if (y + 0.5f > edge + kMargin) ++below, below_ok += In(c, {S::kWall, S::kDoor, S::kFixture, S::kProp});
      }
    CHECK(counts[7] == 0);  // every value a SurfaceClass
    CHECK(above > 30000);
    CHECK(below > 30000);
    CHECK(above_ok > 0.97 * above);
    CHECK(below_ok > 0.97 * below);
    CHECK(counts[static_cast<int>(S::kCeiling)] > 30000);
    CHECK(counts[static_cast<int>(S::kWall)] > 30000);
    CHECK(counts[static_cast<int>(S::kFixture)] > 0);  // the ceiling's fixtures at least
  }
  // A world built before surface classes renders its inferred classes.
  Cameras o;
  sim::Renderer r(TestWorld(), o.webcam, o.depth);
  const sim::Views v = r.CaptureAt(sim::ToMat4(sim::Pose2{3.0, 0.0, M_PI / 2}), {}, 0);
  CHECK(cv::countNonZero(v.surface == static_cast<int>(sim::SurfaceClass::kWall)) > 30000);
  CHECK(cv::countNonZero(v.surface == static_cast<int>(sim::SurfaceClass::kCeiling)) > 30000);
}

TEST_CASE("specular: a waxed floor shows highlights of the ceiling lights, a matte one does not", "[render][shading]") {
  // The webcam tilted down at the floor of `block` under its lights.
  Cameras o;
  o.webcam.mount.pitch_up_rad = -0.6;
  const glm::mat4 X_WR = sim::ToMat4(sim::Pose2{3.0, 0.0, 0.0});
  sim::World matte = DressedWorld();
  int waxed = 0;
  for (sim::Material& m : matte.materials)
    if (m.name == "vct_tiles") waxed += m.specular > 0, m.specular = 0;
  REQUIRE(waxed == 1);
  sim::Renderer rs(DressedWorld(), o.webcam, o.depth), rm(matte, o.webcam, o.depth);
  const sim::Views s = rs.CaptureAt(X_WR, {}, 0), m = rm.CaptureAt(X_WR, {}, 0);
  const cv::Mat floor = s.surface == static_cast<int>(sim::SurfaceClass::kFloor);
  REQUIRE(cv::countNonZero(floor) > 50000);
  cv::Mat gs, gm;
  cv::cvtColor(s.rgb, gs, cv::COLOR_BGR2GRAY);
  cv::cvtColor(m.rgb, gm, cv::COLOR_BGR2GRAY);
  // Never darker, and somewhere much brighter (a highlight), only on the floor.
  cv::Mat diff;
  cv::subtract(gs, gm, diff, cv::noArray(), CV_16S);
  double lo = 0, hi = 0;
  cv::minMaxLoc(diff, &lo, &hi, nullptr, nullptr, floor);
  CHECK(lo >= 0);
  CHECK(hi > 40);
  // Away from the floor (2 px: the 640x480 image averages the 1600x1200 render) nothing changes.
  cv::Mat near_floor;
  cv::dilate(floor, near_floor, cv::Mat(), cv::Point(-1, -1), 2);
  cv::minMaxLoc(diff, &lo, &hi, nullptr, nullptr, ~near_floor);
  CHECK(hi == 0);
  CHECK(lo == 0);
}

TEST_CASE("decals darken what they cover and never brighten it; ids are the surface's", "[render][shading]") {
  // The webcam level and low, facing the left wall of `block` (base grime, scuffs).
  Cameras o;
  o.webcam.mount.pitch_up_rad = -0.35;
  const glm::mat4 X_WR = sim::ToMat4(sim::Pose2{8.5, 0.0, M_PI / 2});
  sim::World bare = DressedWorld();
  int removed = 0;
  for (sim::Mesh& m : bare.meshes)
    if (m.material >= 0 && bare.materials[m.material].blend == sim::Material::Blend::kMultiply)
      m.indices.clear(), ++removed;
  REQUIRE(removed >= 2);
  sim::Renderer rd(DressedWorld(), o.webcam, o.depth), rb(bare, o.webcam, o.depth);
  const sim::Views d = rd.CaptureAt(X_WR, {}, 0), b = rb.CaptureAt(X_WR, {}, 0);
  cv::Mat darker, brighter;
  cv::compare(d.rgb.reshape(1), b.rgb.reshape(1), darker, cv::CMP_LT);
  cv::compare(d.rgb.reshape(1), b.rgb.reshape(1), brighter, cv::CMP_GT);
  CHECK(cv::countNonZero(brighter) == 0);
  CHECK(cv::countNonZero(darker) > 2000);
  CHECK(cv::countNonZero(d.labels != b.labels) == 0);
  CHECK(cv::countNonZero(d.surface != b.surface) == 0);
  CHECK(cv::countNonZero(d.depth_mm != b.depth_mm) == 0);
}

// ---------------------------------------------------------------------------------------
// The webcam model through the renderer (its stages alone: webcam_model_test.cpp).

namespace {

// The C910 model with every stage off but those a test names.
sim::CameraConfig BareC910() {
  sim::CameraConfig c = sim::CameraConfig::Webcam();
  sim::WebcamSensorModel& m = c.color.sensor_model;
  m.vignetting.enabled = m.noise.enabled = m.motion_blur.enabled = m.jpeg.enabled = false;
  m.auto_exposure.enabled = m.distortion.enabled = false;
  return c;
}

// Mean absolute difference of two 8-bit images over a centred region (a fraction of each side).
double MeanAbsDiff(const cv::Mat& a, const cv::Mat& b, double fraction = 1.0) {
  const cv::Rect r(static_cast<int>(a.cols * (1 - fraction) / 2), static_cast<int>(a.rows * (1 - fraction) / 2),
                   static_cast<int>(a.cols * fraction), static_cast<int>(a.rows * fraction));
  cv::Mat d;
  cv::absdiff(a(r), b(r), d);
  return cv::mean(d.reshape(1))[0];
}

// Sharpness: mean |Laplacian| of the green channel.
double Sharpness(const cv::Mat& bgr) {
  cv::Mat g, lap;
  cv::extractChannel(bgr, g, 1);
  cv::Laplacian(g, lap, CV_32F);
  return cv::mean(cv::abs(lap))[0];
}

}  // namespace

TEST_CASE("webcam model: with every stage off it renders the ideal pinhole's frame; the C910 differs as it should",
          "[render][webcam]") {
  const sim::World& w = TestWorld();
  const sim::Prop& plate = Plate(w);
  const glm::mat4 X_WR = sim::ToMat4(sim::Pose2{plate.p_W.x - 0.6, 0.0, M_PI / 3});
  const sim::CameraConfig kinect = sim::CameraConfig::Kinect();
  sim::Renderer ideal(w, sim::CameraConfig::IdealWebcam(), kinect);
  sim::Renderer bare(w, BareC910(), kinect);
  sim::Renderer c910(w, sim::CameraConfig::Webcam(), kinect);
  const sim::Views vi = ideal.CaptureAt(X_WR, {}, 3), vb = bare.CaptureAt(X_WR, {}, 3), vc = c910.CaptureAt(X_WR, {}, 3);
  REQUIRE(vb.rgb_hi.size() == cv::Size(1600, 1200));
  REQUIRE(vc.rgb.size() == cv::Size(640, 480));
  // The floating-point render with headroom decodes to the very 8-bit values of the pinhole.
  // llvmpipe's own float -> 8-bit conversion of the pinhole rounds a value within float
  // precision of a level boundary now and then the other way: 36 of 5.76 M values here.
  cv::Mat diff;
  cv::absdiff(vb.rgb_hi, vi.rgb_hi, diff);
  CHECK(cv::norm(diff, cv::NORM_INF) <= 1);
  CHECK(cv::countNonZero(diff.reshape(1)) < 1e-5 * diff.total() * 3);
  CHECK(cv::norm(vb.rgb, vi.rgb, cv::NORM_INF) <= 1);
  CHECK(cv::norm(vb.labels, vi.labels, cv::NORM_INF) == 0);
  CHECK(cv::norm(vb.depth_mm, vi.depth_mm, cv::NORM_INF) == 0);
  // The C910 (manual exposure): the centre as bright as the pinhole's (noise is zero-mean,
  // JPEG keeps means), the corners darker by the vignetting, geometry and depth untouched.
  const cv::Rect centre(280, 200, 80, 80), corner(0, 0, 60, 45);
  CHECK(cv::mean(vc.rgb(centre))[1] == Approx(cv::mean(vi.rgb(centre))[1]).margin(2.0));
  const double ratio = sim::SrgbDecode(cv::mean(vc.rgb(corner))[1] / 255) / sim::SrgbDecode(cv::mean(vi.rgb(corner))[1] / 255);
  CHECK(ratio < 0.85);
  CHECK(ratio > 0.6);
  CHECK(cv::norm(vc.labels, vi.labels, cv::NORM_INF) == 0);
  CHECK(cv::norm(vc.depth_mm, vi.depth_mm, cv::NORM_INF) == 0);
  CHECK(MeanAbsDiff(vc.rgb, vi.rgb, 0.3) > 0.3);  // noise and JPEG in the middle, too
  // Deterministic: a second camera at the same pose and seed; another seed changes the noise only.
  sim::Renderer again(w, sim::CameraConfig::Webcam(), kinect);
  const sim::Views va = again.CaptureAt(X_WR, {}, 3);
  CHECK(cv::norm(va.rgb_hi, vc.rgb_hi, cv::NORM_INF) == 0);
  CHECK(cv::norm(va.rgb, vc.rgb, cv::NORM_INF) == 0);
  const sim::Views v4 = again.CaptureAt(X_WR, {}, 4);
  CHECK(cv::norm(v4.rgb, vc.rgb, cv::NORM_INF) > 0);
  CHECK(MeanAbsDiff(v4.rgb, vc.rgb) < 3.0);
}

TEST_CASE("webcam model: a capture right after a turn is blurred, a settled one is not", "[render][webcam]") {
  const sim::World& w = TestWorld();
  sim::CameraConfig c = sim::CameraConfig::Webcam();
  sim::Renderer r(w, c, sim::CameraConfig::Kinect());
  sim::CreateSim robot(sim::StaticCollision(w, {}), sim::CreateOptions{}, sim::OdometryOptions{},
                       sim::Pose2{4.0, 0.0, 0.3}, 1);
  // Turning in place: captured without settling.
  robot.Drive(0.0, 1.0);
  robot.Run(1.0);
  const sim::CaptureMotion turning = robot.CameraMotion();
  REQUIRE(std::fabs(turning.turn_rate_radps) > 0.5);
  const sim::Views blurred = r.CaptureAt(robot.X_WR(), {}, 9, turning);
  const sim::Views sharp = r.CaptureAt(robot.X_WR(), {}, 9);
  CHECK(Sharpness(blurred.rgb_hi) < 0.8 * Sharpness(sharp.rgb_hi));
  CHECK(cv::norm(blurred.labels, sharp.labels, cv::NORM_INF) == 0);  // the mid-exposure view
  CHECK(cv::mean(blurred.rgb)[1] == Approx(cv::mean(sharp.rgb)[1]).margin(2.0));  // light is kept
  // Stopped and settled (the capture routine's 0.25 s and more): no blur, the very frame of
  // a capture at rest.
  robot.Drive(0.0, 0.0);
  robot.Run(1.0);
  const sim::CaptureMotion settled = robot.CameraMotion();
  CHECK(std::fabs(settled.turn_rate_radps) < 1e-3);
  const sim::Views at_rest = r.CaptureAt(robot.X_WR(), {}, 9, settled);
  CHECK(cv::norm(at_rest.rgb_hi, r.CaptureAt(robot.X_WR(), {}, 9).rgb_hi, cv::NORM_INF) == 0);
}

TEST_CASE("webcam model: auto exposure carries from capture to capture: a dark view after a bright one is dark first",
          "[render][webcam]") {
  const sim::World& w = TestWorld();
  sim::CameraConfig c = sim::CameraConfig::Webcam();
  c.color.sensor_model.auto_exposure.enabled = true;
  sim::Renderer r(w, c, sim::CameraConfig::Kinect());
  const glm::mat4 X_WR = sim::ToMat4(sim::Pose2{3.0, 0.0, 0.0});
  sim::WorldState bright, dim;
  bright.light_level = 2.0f;
  dim.light_level = 0.4f;
  auto mean = [](const sim::Views& v) { return cv::mean(v.rgb)[1]; };
  // The dim view as the camera shows it once settled on it (a fresh camera settles first).
  const double settled = mean(r.CaptureAt(X_WR, dim, 1));
  r.ResetWebcam();
  const sim::Views first = r.CaptureAt(X_WR, bright, 1, {.time_s = 5.0});
  const double e_bright = r.webcam_state().exposure;
  // The lights dim between two frames: the next capture is exposed for the bright scene.
  const sim::Views dark = r.CaptureAt(X_WR, dim, 1, {.time_s = 5.0 + 1.0 / 30});
  CHECK(mean(dark) < settled - 30);
  // Then, a capture every 0.2 s (6 frames), it brightens to the settled frame within 2 s.
  std::vector<double> means{mean(dark)};
  for (int k = 1; k <= 10; ++k) means.push_back(mean(r.CaptureAt(X_WR, dim, 1, {.time_s = 5.0 + 1.0 / 30 + 0.2 * k})));
  for (size_t k = 1; k < means.size(); ++k) CHECK(means[k] >= means[k - 1] - 0.5);
  CHECK(means[1] < settled - 10);                            // not in one step: it lags
  CHECK(means.back() == Approx(settled).margin(3.0));       // within the stable band
  CHECK(r.webcam_state().exposure > 2 * e_bright);
  // A saved state repeats a capture of the sequence byte for byte.
  r.ResetWebcam();
  r.CaptureAt(X_WR, bright, 1, {.time_s = 5.0});
  const sim::WebcamState after_bright = r.webcam_state();
  const sim::Views d1 = r.CaptureAt(X_WR, dim, 1, {.time_s = 5.0 + 1.0 / 30});
  CHECK(cv::norm(d1.rgb, dark.rgb, cv::NORM_INF) == 0);
  r.SetWebcamState(after_bright);
  CHECK(cv::norm(r.CaptureAt(X_WR, dim, 1, {.time_s = 5.0 + 1.0 / 30}).rgb, dark.rgb, cv::NORM_INF) == 0);
}

TEST_CASE("webcam model: lens distortion bends the frame and the labels alike, undistortion restores the pinhole",
          "[render][webcam]") {
  const sim::World& w = TestWorld();
  const sim::Prop& plate = Plate(w);
  // The plate off-centre (toward a corner), where the lens moves it most.
  const glm::mat4 X_WR = sim::ToMat4(sim::Pose2{plate.p_W.x - 1.0, 0.0, M_PI / 2 - 0.45});
  const sim::CameraConfig kinect = sim::CameraConfig::Kinect();
  sim::CameraConfig lens = BareC910(), undistorted = BareC910();
  lens.color.sensor_model.distortion = {.enabled = true, .k1 = -0.08, .k2 = 0.0, .undistort = false};
  undistorted.color.sensor_model.distortion = {.enabled = true, .k1 = -0.08, .k2 = 0.0, .undistort = true};
  sim::Renderer pinhole(w, BareC910(), kinect), distorted(w, lens, kinect), restored(w, undistorted, kinect);
  const sim::Views vp = pinhole.CaptureAt(X_WR, {}, 0), vd = distorted.CaptureAt(X_WR, {}, 0),
                   vu = restored.CaptureAt(X_WR, {}, 0);
  // The plate's label centroid moves as Brown-Conrady moves its pinhole centroid (a region's
  // centroid is not mapped exactly: the lens's stretch varies over the plate; 1.5 px).
  const cv::Moments mp = cv::moments(vp.labels == plate.label, true), md = cv::moments(vd.labels == plate.label, true);
  REQUIRE(mp.m00 > 300);
  REQUIRE(md.m00 > 300);
  const sim::Intrinsics K = lens.OutputIntrinsics();
  const glm::dvec2 x_u((mp.m10 / mp.m00 + 0.5 - K.cx) / K.fx, (mp.m01 / mp.m00 + 0.5 - K.cy) / K.fy);
  const glm::dvec2 x_d = sim::DistortNormalized(x_u, -0.08, 0.0);
  const cv::Point2d predicted(K.cx + K.fx * x_d.x, K.cy + K.fy * x_d.y);
  const cv::Point2d seen(md.m10 / md.m00 + 0.5, md.m01 / md.m00 + 0.5);
  CHECK(std::hypot(predicted.x - (mp.m10 / mp.m00 + 0.5), predicted.y - (mp.m01 / mp.m00 + 0.5)) > 3.0);
  CHECK(std::hypot(seen.x - predicted.x, seen.y - predicted.y) < 1.5);
  // The distorted frame differs from the pinhole's; undistorted it is the pinhole frame again
  // up to two bilinear resamplings at 1600x1200 (averaged by the 640x480 downsampling) in the
  // middle 80% (undistorting a barrel lens's frame leaves no empty border there).
  CHECK(MeanAbsDiff(vd.rgb, vp.rgb, 0.8) > 2.5);
  CHECK(MeanAbsDiff(vu.rgb, vp.rgb, 0.8) < 1.5);
  const cv::Moments mu = cv::moments(vu.labels == plate.label, true);
  CHECK(std::hypot(mu.m10 / mu.m00 - mp.m10 / mp.m00, mu.m01 / mu.m00 - mp.m01 / mp.m00) < 0.5);
}
