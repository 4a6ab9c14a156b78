// The Create in a shipped world (assets/hallways/boyd_floor1) through sim_world's
// StaticCollision: shipped routes run without getting stuck, stops land where the route
// says, the hallway walls stop the robot and fire the bumper, and a dressed world's fixtures
// leave its corridors drivable.
#include <cmath>
#include <string>

#include <catch2/catch.hpp>

#include "../../support/dressed_plan.h"
#include "sim/robot_create/behaviours.h"
#include "sim/world/build.h"
#include "sim/world/load.h"

namespace sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kStopTolerance = 0.10;  // m: odometry-driven stops after ≤ 12 m of legs

const World& Boyd() {
  static const World world = LoadWorld("boyd_floor1");
  return world;
}

TEST_CASE("world: the boyd_floor1 kidnap route runs unblocked and stops on the route",
          "[integration]") {
  const Route route = LoadRoute(std::string(SPLINTR_SOURCE_DIR) +
                                "/assets/routes/boyd_floor1_kidnap.yaml");
  CreateSim robot(StaticCollision(Boyd(), {}), CreateOptions{}, OdometryOptions{}, route.start, 3);
  std::vector<Pose2> stops;
  std::vector<bool> kidnapped;
  bool bumped = false;
  const RouteResult r = RunRoute(
      robot, route, MotionOptions{}, CaptureOptions{},
      [&](const RouteEvent& e) {
        stops.push_back(robot.TruePose_W());
        kidnapped.push_back(e.kidnapped);
      },
      [&](View, const CreateSim& c) { bumped = bumped || c.Bump().any(); });
  CHECK(r.blocked_legs == 0);
  CHECK_FALSE(bumped);
  // Start + 4 m east (4 stops) + after the kidnap + 3 m north (3 stops).
  REQUIRE(stops.size() == 9);
  for (int k = 0; k <= 4; ++k) CHECK(std::hypot(stops[k].x - (2.0 + k), stops[k].y) < kStopTolerance);
  CHECK(kidnapped[5]);
  for (int k = 5; k <= 8; ++k)
    CHECK(std::hypot(stops[k].x, stops[k].y - (4.0 + (k - 5))) < kStopTolerance);
  // Every stop is on the place graph (within a corridor half-width of a place).
  for (const Pose2& p : stops) {
    const int id = Boyd().truth.NearestPlace(p.x, p.y);
    for (const Place& q : Boyd().truth.places)
      if (q.id == id) CHECK(std::hypot(q.x - p.x, q.y - p.y) < 1.0);
  }
}

TEST_CASE("world: a hallway wall stops the robot and fires the bumper", "[integration]") {
  // Outer hallway south leg: centre line y = 0, 2 m wide, so its south wall face is y = −1.
  CreateSim robot(StaticCollision(Boyd(), {}), CreateOptions{}, OdometryOptions{},
                  Pose2{5.5, 0.0, -kPi / 2}, 1);
  robot.Drive(0.3, 0.0);
  bool bumped = false;
  double min_y = 1e9;
  for (int i = 0; i < 6 * 60; ++i) {
    robot.Step();
    bumped = bumped || robot.Bump().any();
    min_y = std::min(min_y, robot.TruePose_W().y);
  }
  CHECK(bumped);
  CHECK(min_y > -1.0 + robot.options().body_radius_m - 0.01);
  CHECK(min_y < -1.0 + robot.options().body_radius_m + 0.05);
}

TEST_CASE("world: the dressed dressing_demo corridors stay drivable along and beside their centre lines",
          "[integration]") {
  // Its fixtures (baseboards, corner guards, handrails, pull stations, door hardware ...)
  // collide like its walls; lanes 0.4 m off the centre line leave the Create's edge 0.27 m
  // from the wall, nearer than any route drives.
  static const World world = LoadWorld("dressing_demo");
  struct Lane { Pose2 start; double length_m; };
  const Lane lanes[] = {{{0.5, 0.0, 0.0}, 14.5}, {{0.5, 0.4, 0.0}, 14.5}, {{0.5, -0.4, 0.0}, 14.5},
                        {{16.0, 1.2, kPi / 2}, 10.0}, {{16.4, 1.2, kPi / 2}, 10.0},
                        {{15.6, 1.2, kPi / 2}, 10.0}};
  for (const Lane& lane : lanes) {
    CreateSim robot(StaticCollision(world, {}), CreateOptions{}, OdometryOptions{}, lane.start, 5);
    robot.Drive(0.4, 0.0);
    bool bumped = false;
    const int steps = static_cast<int>(lane.length_m / 0.4 * 60);
    for (int i = 0; i < steps; ++i) {
      robot.Step();
      bumped = bumped || robot.Bump().any();
    }
    const Pose2 end = robot.TruePose_W();
    INFO("lane from " << lane.start.x << ", " << lane.start.y << " ends at " << end.x << ", " << end.y);
    CHECK_FALSE(bumped);
    CHECK(std::hypot(end.x - lane.start.x, end.y - lane.start.y) > 0.9 * lane.length_m);
  }
}


// Drives east along y = lane_y from x = 0.4 for 2.6 m; whether the bumper fired, the x where it
// first did (in *bump_x) and where the robot ended (in *end_x).
bool BumpsEast(const World& world, double lane_y, double* end_x, double* bump_x = nullptr) {
  CreateSim robot(StaticCollision(world, {}), CreateOptions{}, OdometryOptions{}, Pose2{0.4, lane_y, 0.0}, 5);
  robot.Drive(0.4, 0.0);
  bool bumped = false;
  for (int i = 0; i < static_cast<int>(2.6 / 0.4 * 60); ++i) {
    robot.Step();
    if (!bumped && robot.Bump().any() && bump_x) *bump_x = robot.TruePose_W().x;
    bumped = bumped || robot.Bump().any();
  }
  *end_x = robot.TruePose_W().x;
  return bumped;
}

TEST_CASE("world: the Create drives through an open fire door and bumps into a leaf held against the wall",
          "[integration]") {
  // tests/support/dressed_plan.h's `block` (2 m wide, left wall at y = +1) with a fire door at
  // 1.2 m: its leaves lie 61-106 mm off the walls from x = 1.27 to 2.27 m.
  std::string plan = splintr::testing::DressedPlan();
  plan.insert(plan.find("props:\n") + 7, "  - {kind: fire_door, corridor: block, at: 1.2}\n");
  const World with = BuildWorldFromPlanText(plan, "fire_door.yaml");
  const World without = BuildWorldFromPlanText(splintr::testing::DressedPlan(), "plain.yaml");
  double end_x = 0;
  for (const double y : {0.0, 0.4, -0.4}) {
    INFO("lane y = " << y);
    CHECK_FALSE(BumpsEast(with, y, &end_x));
    CHECK(end_x > 2.8);
  }
  // A lane whose edge passes 0.08 m from the left wall: clear of the wall, not of the leaf.
  const double hug = 1.0 - 0.08 - CreateOptions{}.body_radius_m;
  CHECK_FALSE(BumpsEast(without, hug, &end_x));
  double bump_x = 0;
  CHECK(BumpsEast(with, hug, &end_x, &bump_x));
  // First contact at the leaf's hinge edge (the Create's front reaches it a radius early; it
  // then glances off the 26 mm it overlapped).
  CHECK(bump_x + CreateOptions{}.body_radius_m > 1.27 - 0.05);
  CHECK(bump_x + CreateOptions{}.body_radius_m < 1.27 + 0.1);
}

}  // namespace
}  // namespace sim
