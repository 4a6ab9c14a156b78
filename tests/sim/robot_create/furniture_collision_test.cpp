// The Create against a furniture model (sim/world kind `model`): the model's convex collision
// prism stops the robot and fires the bumper; the same corridor without it lets it pass.
#include <algorithm>
#include <string>

#include <catch2/catch.hpp>

#include "../../support/corridor_plan.h"
#include "sim/robot_create/create.h"
#include "sim/world/build.h"
#include "sim/world/load.h"

namespace sim {
namespace {

// BlendSwap-CC-BY #127 "Chair" (chair3): 43.3 cm wide, 50.4 cm deep (catalog). Standing free
// 0.75 m from the left wall (y = 1) of a 2 m corridor, it spans y in [-0.254, 0.25] across
// the centre line, x in [4 - 0.2165, 4 + 0.2165].
constexpr double kChairNearX = 4.0 - 0.433 / 2;
constexpr double kContactTolerance = 0.05;  // m: bumper compliance and the prism's facets

double DriveEast(const World& world, bool* bumped) {
  CreateSim robot(StaticCollision(world, {}), CreateOptions{}, OdometryOptions{}, Pose2{2.0, 0.0, 0.0}, 1);
  robot.Drive(0.3, 0.0);
  double max_x = -1e9;
  *bumped = false;
  for (int i = 0; i < 10 * 60; ++i) {  // 10 s at 0.3 m/s: 3 m if nothing is in the way
    robot.Step();
    *bumped = *bumped || robot.Bump().any();
    max_x = std::max(max_x, robot.TruePose_W().x);
  }
  return max_x;
}

TEST_CASE("furniture: the Create driving at a chair stops at it with the bumper", "[integration]") {
  const std::string chair =
      "  - {kind: model, corridor: hall, side: left, at: 4.0, name: chair, catalog: BlendSwap-CC-BY,\n"
      "     model: \"Blend Swap CC-BY#chair3\", offset: 0.75}\n";
  const World with = BuildWorldFromPlanText(splintr::testing::CorridorPlan("chair", 1, "#d0d0c0", "  []\n", chair), "inline");
  const double radius = CreateOptions{}.body_radius_m;
  bool bumped = false;
  const double stop = DriveEast(with, &bumped);
  CHECK(bumped);
  CHECK(stop < kChairNearX - radius + kContactTolerance);
  CHECK(stop > kChairNearX - radius - kContactTolerance);
  // Without the chair the same drive goes past it, unbumped.
  const World without = BuildWorldFromPlanText(splintr::testing::CorridorPlan("empty", 1, "#d0d0c0", "  []\n", "  []\n"), "inline");
  const double free_run = DriveEast(without, &bumped);
  CHECK_FALSE(bumped);
  CHECK(free_run > 4.5);
}

}  // namespace
}  // namespace sim
