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
#include "sim/world/load.h"
#include "../../support/temp_dir.h"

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

TEST_CASE("generate-route: the benchmark's twenty routes drive to their end without a bump", "[integration]") {
  // sweeps/benchmark.yaml as `splintr-sim sweep` makes its buildings: seeds 1001-1020, the
  // styles cycled, small, named gen_<style>_<seed>; the route over the world as written and
  // loaded again, revisit share 0.3, three kidnaps; the run's seed is the building's.
  const auto& styles = GenerateOptions::StyleNames();
  for (int seed = 1001; seed <= 1020; ++seed) {
    GenerateOptions o;
    o.seed = seed;
    o.style = static_cast<GenerateOptions::Style>((seed - 1001) % 4);
    o.size = GenerateOptions::Size::kSmall;
    o.name = std::string("gen_") + styles[static_cast<size_t>(o.style)] + "_" + std::to_string(seed);
    splintr::testing::TempDir dir;
    WriteWorld(BuildWorldFromPlanText(GeneratePlanYaml(o), "plan.yaml"), dir.path());
    const World world = LoadWorld(dir.path());
    RouteGenerateOptions ro;
    ro.seed = seed;
    ro.revisit_share = 0.3;
    ro.kidnaps = 3;
    const Route route = GenerateRoute(world, ro);
    CreateSim robot(StaticCollision(world, {}), CreateOptions{}, OdometryOptions{}, route.start,
                    static_cast<uint64_t>(seed));
    bool bumped = false;
    int kidnaps = 0;
    const RouteResult r = RunRoute(
        robot, route, MotionOptions{}, CaptureOptions{}, [&](const RouteEvent& e) { kidnaps += e.kidnapped ? 1 : 0; },
        [&](View, const CreateSim& c) { bumped = bumped || c.Bump().any(); });
    INFO(o.name << ": " << r.stops << " stops");
    CHECK(r.blocked_legs == 0);
    CHECK_FALSE(bumped);
    CHECK(kidnaps == 3);  // as asked (repeated draws once gave two)
    CHECK(r.stops > 50);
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
