// Route YAML: valid routes parse; malformed ones name the file, the line and the key.
#include "sim/robot_create/route.h"

#include <string>

#include <catch2/catch.hpp>
#include <yaml-cpp/yaml.h>

namespace sim {
namespace {

std::string ErrorOf(const std::string& yaml) {
  try {
    ParseRoute(yaml, "bad_route.yaml");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST_CASE("route: a valid route parses with defaults", "[unit]") {
  const Route r = ParseRoute(R"(
start: {x: 1.5, y: -2, yaw: 0.5}
waypoints:
  - {x: 4, y: -2}
  - kidnap: {x: 0, y: 0}
  - {x: 1, y: 1}
)", "ok.yaml");
  CHECK(r.start.x == 1.5);
  CHECK(r.start.y == -2.0);
  CHECK(r.start.yaw == 0.5);
  CHECK(r.step_m == 1.0);  // thesis ≈ 1 m
  REQUIRE(r.items.size() == 3);
  CHECK(r.items[0].kind == RouteItem::Kind::kWaypoint);
  CHECK(r.items[0].line == 4);
  CHECK(r.items[1].kind == RouteItem::Kind::kKidnap);
  CHECK(r.items[1].pose.yaw == 0.0);
  CHECK(r.items[2].pose.y == 1.0);
}

TEST_CASE("route: malformed routes give file and line and key", "[unit]") {
  // Missing y in the second waypoint (line 5).
  std::string e = ErrorOf("start: {x: 0, y: 0}\nwaypoints:\n  - {x: 1, y: 0}\n\n  - {x: 2}\n");
  CHECK_THAT(e, Catch::Contains("bad_route.yaml:5:") && Catch::Contains("y: missing"));
  // Not a number.
  e = ErrorOf("start: {x: 0, y: zero}\nwaypoints: []\n");
  CHECK_THAT(e, Catch::Contains("bad_route.yaml:1:") && Catch::Contains("'zero'"));
  // Unknown key.
  e = ErrorOf("start: {x: 0, y: 0}\nwaypoints: []\nspeed: 3\n");
  CHECK_THAT(e, Catch::Contains("bad_route.yaml:3:") && Catch::Contains("speed: unknown key"));
  e = ErrorOf("start: {x: 0, y: 0}\nwaypoints:\n  - {x: 1, y: 0, yaw: 2}\n");
  CHECK_THAT(e, Catch::Contains(":3:") && Catch::Contains("waypoints[0].yaw"));
  // Out of range step, missing section, wrong types, broken YAML.
  CHECK_THAT(ErrorOf("start: {x: 0, y: 0}\nstep_m: 0\nwaypoints: []\n"),
             Catch::Contains(":2: step_m"));
  CHECK_THAT(ErrorOf("waypoints: []\n"), Catch::Contains("start: missing"));
  CHECK_THAT(ErrorOf("start: {x: 0, y: 0}\nwaypoints: {x: 1}\n"),
             Catch::Contains(":2: waypoints: expected a list"));
  CHECK_THAT(ErrorOf("start: {x: 0, y: 0\nwaypoints: []\n"), Catch::Contains("bad_route.yaml:"));
  CHECK_THAT(ErrorOf("- 1\n- 2\n"), Catch::Contains("expected a map"));
}

TEST_CASE("route: ToYaml writes a route that parses back the same", "[unit]") {
  const Route r = ParseRoute("start: {x: 1, y: 2, yaw: 0.3}\nstep_m: 0.75\nwaypoints:\n"
                             "  - {x: 4, y: 2}\n  - kidnap: {x: 0, y: 0, yaw: -1}\n", "a.yaml");
  YAML::Emitter e;
  e << ToYaml(r);
  const Route back = ParseRoute(e.c_str(), "b.yaml");
  CHECK(back.start.yaw == 0.3);
  CHECK(back.step_m == 0.75);
  REQUIRE(back.items.size() == 2);
  CHECK(back.items[0].pose.x == 4.0);
  CHECK(back.items[1].kind == RouteItem::Kind::kKidnap);
  CHECK(back.items[1].pose.yaw == -1.0);
}

TEST_CASE("route: a missing file is named", "[unit]") {
  try {
    LoadRoute("/nonexistent/route.yaml");
    FAIL("no exception");
  } catch (const std::runtime_error& e) {
    CHECK_THAT(std::string(e.what()), Catch::Contains("/nonexistent/route.yaml"));
  }
}

TEST_CASE("route: the shipped example routes parse", "[unit]") {
  for (const char* name :
       {"aliasing_corridor_walk.yaml", "boyd_floor1_loop.yaml", "boyd_floor1_kidnap.yaml"}) {
    const Route r = LoadRoute(std::string(SPLINTR_SOURCE_DIR) + "/assets/routes/" + name);
    CHECK_FALSE(r.items.empty());
  }
}

}  // namespace
}  // namespace sim
