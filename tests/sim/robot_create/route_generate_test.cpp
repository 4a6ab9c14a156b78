// Generated routes (sim/robot_create/route_generate.h) in generated buildings: the Create drives
// each one to its end without a bump, its stops pass (nearly) every place, the requested share
// of places is revisited, kidnaps land on ground the route had already passed, and the same
// options give the same route.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <set>

#include "sim/robot_create/behaviours.h"
#include "sim/robot_create/route_generate.h"
#include "sim/world/build.h"
#include "sim/world/generate.h"

namespace sim {
namespace {

World Generated(int seed, GenerateOptions::Style style) {
  GenerateOptions o;
  o.seed = seed;
  o.style = style;
  return BuildWorldFromPlanText(GeneratePlanYaml(o), "generated.yaml");
}

TEST_CASE("generate-route: the Create drives a generated route without a bump, past every place, revisiting",
          "[integration]") {
  for (const auto& [seed, style] : {std::pair{3, GenerateOptions::Style::kOffice}, std::pair{8, GenerateOptions::Style::kHospital}}) {
    const World world = Generated(seed, style);
    RouteGenerateOptions ro;
    ro.seed = seed;
    ro.revisit_share = 0.3;
    ro.kidnaps = 2;
    const Route route = GenerateRoute(world, ro);
    CHECK(RouteYaml(GenerateRoute(world, ro)) == RouteYaml(route));  // deterministic
    CreateSim robot(StaticCollision(world, {}), CreateOptions{}, OdometryOptions{}, route.start, 3);
    std::map<int, int> passes;  // place id -> stops within 0.5 m
    std::set<int> before_kidnap;
    std::vector<Pose2> kidnaps;
    bool bumped = false;
    const RouteResult r = RunRoute(
        robot, route, MotionOptions{}, CaptureOptions{},
        [&](const RouteEvent& e) {
          const Pose2 p = robot.TruePose_W();
          if (e.kidnapped) kidnaps.push_back(p);
          const int id = world.truth.NearestPlace(p.x, p.y);
          for (const Place& q : world.truth.places)
            if (q.id == id && std::hypot(q.x - p.x, q.y - p.y) < 0.5) {
              if (e.kidnapped) CHECK(passes.count(id));  // onto mapped ground
              ++passes[id];
            }
        },
        [&](View, const CreateSim& c) { bumped = bumped || c.Bump().any(); });
    INFO(world.name << ": " << passes.size() << " of " << world.truth.places.size() << " places passed");
    CHECK(r.blocked_legs == 0);
    CHECK_FALSE(bumped);
    CHECK(kidnaps.size() == 2);
    const double n = static_cast<double>(world.truth.places.size());
    int twice = 0;
    for (const auto& [id, k] : passes) twice += k > 1 ? 1 : 0;
    CHECK(passes.size() >= 0.9 * n);
    CHECK(twice >= 0.3 * n * 0.9);
  }
}

TEST_CASE("generate-route: out-of-range options name the key", "[unit]") {
  RouteGenerateOptions o;
  o.revisit_share = 2;
  CHECK(o.Validate().find("revisit_share = 2") != std::string::npos);
  o = RouteGenerateOptions{};
  o.kidnaps = -1;
  CHECK(o.Validate().find("kidnaps = -1") != std::string::npos);
}

}  // namespace
}  // namespace sim
