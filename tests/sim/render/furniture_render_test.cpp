// Furniture models in the label image and the depth image: a chair and a bin from the
// sweethome3d-furniture catalogs show under their own labels where their boxes project, and
// their invisible collision prisms are not drawn.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "../../support/corridor_plan.h"
#include "sim/render/renderer.h"
#include "sim/robot_create/create.h"
#include "sim/world/build.h"
#include "sim/world/load.h"

namespace {

// A chair on the left at 3 m and a dustbin on the right at 4 m of a 10 m corridor along +x.
const std::string kProps =
    "  - {kind: model, corridor: hall, side: left, at: 3.0, name: chair, catalog: BlendSwap-CC-BY,\n"
    "     model: \"Blend Swap CC-BY#chair3\"}\n"
    "  - {kind: model, corridor: hall, side: right, at: 4.0, name: bin, catalog: BlendSwap-CC-0, model: Dustbin}\n";

const sim::Prop& Named(const sim::World& w, const std::string& name) {
  for (const auto& p : w.truth.props)
    if (p.name == name) return p;
  FAIL("no prop " << name);
  return w.truth.props.front();
}

}  // namespace

TEST_CASE("furniture: models show under their labels where their boxes project", "[render][labels]") {
  const sim::World w =
      sim::BuildWorldFromPlanText(splintr::testing::CorridorPlan("furniture", 4, "#d0d0c0", "  []\n", kProps), "inline");
  // The thesis's webcam looks up 45° and never sees a chair; this one is level, 0.99 m up.
  sim::CameraConfig webcam = sim::CameraConfig::Webcam();
  webcam.mount.pitch_up_rad = 0.0;
  webcam.color.high_res = false;
  sim::Renderer r(w, webcam, sim::CameraConfig::Kinect());
  const glm::mat4 X_WR = sim::ToMat4(sim::Pose2{0.5, 0.0, 0.0});
  const glm::mat4 X_WC = X_WR * webcam.X_RC();
  const sim::Views v = r.CaptureAt(X_WR, {}, 0);
  const auto seen = sim::PropsInView(v.labels, w, X_WC, webcam);
  for (const std::string name : {"chair", "bin"}) {
    INFO(name);
    const sim::Prop& p = Named(w, name);
    const auto it = std::find_if(seen.begin(), seen.end(), [&](const sim::PropInView& s) { return s.label == p.label; });
    REQUIRE(it != seen.end());
    CHECK(it->visible_pixels > 300);
    // The labelled pixels lie within the projection of the prop's box (a margin of 2 px), and
    // cover the projection of its centre's column.
    glm::vec2 lo(1e9f), hi(-1e9f);
    const glm::vec3 n(std::cos(p.yaw), std::sin(p.yaw), 0), right(n.y, -n.x, 0);
    for (int sx = -1; sx <= 1; sx += 2)
      for (int sy = -1; sy <= 1; sy += 2)
        for (int sz = -1; sz <= 1; sz += 2) {
          glm::vec2 uv;
          REQUIRE(sim::ProjectToWebcam(p.p_W + right * (sx * p.size.x / 2) + n * (sy * p.depth / 2) +
                                           glm::vec3(0, 0, sz * p.size.y / 2),
                                       X_WC, webcam, &uv));
          lo = glm::min(lo, uv), hi = glm::max(hi, uv);
        }
    CHECK(it->box.x >= lo.x - 2);
    CHECK(it->box.x + it->box.width <= hi.x + 2);
    CHECK(it->box.y >= lo.y - 2);
    CHECK(it->box.y + it->box.height <= std::min(hi.y, 480.0f) + 2);
    glm::vec2 centre;
    REQUIRE(sim::ProjectToWebcam(p.p_W, X_WC, webcam, &centre));
    CHECK(it->box.contains(cv::Point(static_cast<int>(centre.x), it->box.y + it->box.height / 2)));
  }
  // Hiding the chair takes all of its pixels, so no invisible prism was drawn under its label.
  sim::WorldState hidden;
  hidden.hidden_labels = {Named(w, "chair").label};
  const sim::Views h = r.CaptureAt(X_WR, hidden, 0);
  CHECK(cv::countNonZero(h.labels == Named(w, "chair").label) == 0);
  // Collision-only prisms are not drawn at all: the world with the prisms removed renders the
  // same colour image.
  sim::World no_hulls = w;
  no_hulls.meshes.erase(std::remove_if(no_hulls.meshes.begin(), no_hulls.meshes.end(),
                                       [](const sim::Mesh& m) { return !m.visible; }),
                        no_hulls.meshes.end());
  REQUIRE(no_hulls.meshes.size() + 2 == w.meshes.size());
  sim::Renderer r2(no_hulls, webcam, sim::CameraConfig::Kinect());
  CHECK(cv::norm(r2.CaptureAt(X_WR, {}, 0).rgb, v.rgb, cv::NORM_INF) == 0);
}

TEST_CASE("furniture: the Kinect sees a chair in front of the wall", "[render][depth]") {
  const std::string chair =
      "  - {kind: model, corridor: hall, side: left, at: 3.0, name: chair, catalog: BlendSwap-CC-BY,\n"
      "     model: \"Blend Swap CC-BY#chair3\", offset: 0.75}\n";
  const sim::World w =
      sim::BuildWorldFromPlanText(splintr::testing::CorridorPlan("furniture", 4, "#d0d0c0", "  []\n", chair), "inline");
  sim::CameraConfig webcam = sim::CameraConfig::Webcam();
  webcam.color.high_res = false;
  sim::CameraConfig kinect = sim::CameraConfig::Kinect();
  kinect.depth.noise = false;
  sim::Renderer r(w, webcam, kinect);
  // From x = 1 on the centre line, facing +x: the chair's front (x ≈ 2.78) is nearer than the
  // end wall (x = 11).
  const cv::Mat d = r.RenderDepthAt(sim::ToMat4(sim::Pose2{1.0, 0.0, 0.0}), {}, 0);
  const cv::Mat centre = d(cv::Rect(d.cols / 2 - 40, 0, 80, d.rows / 2));  // above the horizon: no floor
  double lo = 0, hi = 0;
  cv::minMaxLoc(centre, &lo, &hi, nullptr, nullptr, centre > 0);
  CHECK(lo > 1500);
  CHECK(lo < 2600);  // chair parts 1.5-2.6 m away (the mount is 5 cm ahead of the robot's centre)
}
