// The floor-plan schema (sim/world/build.h) through the options visitor: every bad key, wrong
// type, missing key and out-of-range value names the file, the line and the dotted key;
// colours.
#include <catch2/catch.hpp>

#include "../../support/plan_text.h"
#include "common/errors.h"
#include "sim/world/build.h"
#include "sim/world/load.h"

namespace {

// Two corridors; line numbers below count from the first line of this text.
const std::string kPlan = R"(name: two
seed: 3
materials:
  wall: {kind: cinder_block, color: "#d0d0c0"}
  floor: {kind: floor_tile, color: [0.6, 0.6, 0.6], tile: 0.5}
  ceil: {kind: ceiling_tile}
corridors:
  - {name: a, points: [[0, 0], [10, 0]], left: wall, right: wall, floor: floor, ceiling: ceil}
  - name: b
    points: [[10, 0], [10, 6]]
    width: 2.0
    left: wall
    right: wall
    floor: floor
    ceiling: ceil
doors:
  - {corridor: a, side: left, at: 5.0, number: "101", state: ajar, hinge: end}
props:
  - {kind: logo, corridor: b, side: right, at: 3.0, name: "logo", z: 1.5}
)";

// kPlan with `from` replaced by `to` (which must occur once).
std::string With(const std::string& from, const std::string& to) {
  return splintr::testing::ReplaceOnce(kPlan, from, to);
}

struct Error {
  std::string file, field, what;
};

Error ErrorOf(const std::string& yaml) {
  try {
    sim::BuildWorldFromPlanText(yaml, "plan.yaml");
  } catch (const common::InputError& e) {
    return {e.file(), e.field(), e.what()};
  }
  return {"", "", "no error"};
}

}  // namespace

TEST_CASE("plan: the schema loads keys, defaults and enums", "[world][plan]") {
  const sim::Plan plan = sim::ParsePlan(kPlan, "plan.yaml");
  CHECK(plan.name == "two");
  CHECK(plan.seed == 3);
  CHECK(plan.ambient == 0.35);
  REQUIRE(plan.materials.size() == 3);
  CHECK(plan.materials[0].name == "wall");
  CHECK(plan.materials[0].kind == sim::PlanMaterial::Kind::kCinderBlock);
  CHECK(plan.materials[1].tile == 0.5);
  CHECK(plan.materials[2].color.empty());  // the default grey
  REQUIRE(plan.corridors.size() == 2);
  CHECK(plan.corridors[1].points == std::vector<std::vector<double>>{{10, 0}, {10, 6}});
  CHECK(plan.corridors[1].height == 2.8);
  REQUIRE(plan.doors.size() == 1);
  CHECK(plan.doors[0].state == sim::DoorState::kAjar);
  CHECK(plan.doors[0].hinge == sim::PlanDoor::Hinge::kEnd);
  CHECK(plan.doors[0].side == sim::WallSide::kLeft);
  REQUIRE(plan.props.size() == 1);
  CHECK(plan.props[0].kind == sim::PlanProp::Kind::kLogo);
  CHECK(plan.props[0].z == 1.5);
  CHECK(plan.props[0].width == 0);  // the kind's default
  const sim::World w = sim::BuildWorld(plan);
  CHECK(w.doors.at(0).state == sim::DoorState::kAjar);
  CHECK(sim::ToString(w.doors[0].state) == std::string("ajar"));
}

TEST_CASE("plan: \"#rrggbb\" is exactly the float of each channel / 255", "[world][plan]") {
  const sim::World w = sim::BuildWorldFromPlanText(kPlan, "plan.yaml");
  for (const sim::Material& m : w.materials) {
    if (m.name != "wall") continue;
    CHECK(m.color.x == 0xd0 / 255.0f);
    CHECK(m.color.z == 0xc0 / 255.0f);
    return;
  }
  FAIL("no wall material");
}

// One edit of kPlan and the error it must give: file:line and a part of the message (the
// dotted key, with the value where there is one).
struct Case {
  const char* from;
  const char* to;
  const char* file;
  const char* needle;
};

void CheckErrors(const std::vector<Case>& cases) {
  for (const Case& k : cases) {
    INFO(k.from << " -> " << k.to);
    const Error e = ErrorOf(With(k.from, k.to));
    CHECK(e.file == k.file);
    CHECK_THAT(e.what, Catch::Contains(k.needle));
  }
}

TEST_CASE("plan: a bad key, a wrong type and an out-of-range value name the file, line and dotted key",
          "[world][plan]") {
  CheckErrors({
      // A list item written as a block (corridors[1] spans lines 9-15).
      {"    width: 2.0\n", "    width: 0.2\n", "plan.yaml:11", "corridors[1].width = 0.2"},
      {"    width: 2.0\n", "    width: wide\n", "plan.yaml:11", "field 'corridors[1].width' = 'wide'"},
      {"    width: 2.0\n", "    widht: 2.0\n", "plan.yaml:11", "field 'corridors[1].widht': unknown key"},
      // A flow item, a material, the root, enums, colours.
      {"at: 5.0, number", "at: 5.0, numbr", "plan.yaml:17", "field 'doors[0].numbr'"},
      {"tile: 0.5", "tile: 50", "plan.yaml:5", "materials.floor.tile = 50"},
      {"{kind: ceiling_tile}", "{kind: marble}", "plan.yaml:6", "field 'materials.ceil.kind' = 'marble': must be one of"},
      {"seed: 3", "seed: -3", "plan.yaml:2", "seed = -3"},
      {"seed: 3", "seeds: 3", "plan.yaml:2", "field 'seeds'"},
      {"state: ajar", "state: half", "plan.yaml:17", "field 'doors[0].state' = 'half': must be one of closed, ajar, open"},
      {"\"#d0d0c0\"", "\"#d0d0cx\"", "plan.yaml:4", "field 'materials.wall.color'"},
      {"[0.6, 0.6, 0.6]", "[0.6, 0.6, 1.6]", "plan.yaml:5", "materials.floor.color"},
      {"z: 1.5", "z: -2", "plan.yaml:19", "props[0].z = -2"},
  });
}

TEST_CASE("plan: missing keys and build errors name the item's line", "[world][plan]") {
  CheckErrors({
      {"  - {corridor: a, side: left, at: 5.0, number: \"101\"", "  - {corridor: a, at: 5.0, number: \"101\"",
       "plan.yaml:17", "field 'doors[0].side': missing"},
      {"    ceiling: ceil\n", "", "plan.yaml:9", "field 'corridors[1].ceiling': missing"},
      {"    left: wall\n", "    left: brick\n", "plan.yaml:12", "corridors[1].left = brick: unknown material"},
      {"corridor: b, side: right", "corridor: c, side: right", "plan.yaml:19", "props[0].corridor = c: unknown corridor"},
      {"at: 3.0, name", "at: 30.0, name", "plan.yaml:19", "outside the corridor"},
      {"z: 1.5", "z: 3.5", "plan.yaml:19", "props[0].z = 3.5: above the corridor's ceiling"},
      {"    points: [[10, 0], [10, 6]]\n", "    points: [[10, 0], [10, 0.05]]\n", "plan.yaml:10",
       "corridors[1].points = <list>: consecutive points closer than 0.1 m"},
      {"  - name: b\n", "  - name: a\n", "plan.yaml:9", "corridors[1].name = a: duplicate corridor"},
      {"number: \"101\"", "number: \"A1\", count: 2", "plan.yaml:17", "doors[0].number = A1: must be an integer"},
  });
}

TEST_CASE("plan: non-finite and far-away coordinates are refused by the world-extent limit", "[world][plan][hostile]") {
  CheckErrors({
      {"[[0, 0], [10, 0]]", "[[0, 0], [.inf, 0]]", "plan.yaml:8", "field 'corridors[0].points' = '.inf': must be a finite number"},
      {"[[0, 0], [10, 0]]", "[[0, 0], [10, -.inf]]", "plan.yaml:8", "field 'corridors[0].points' = '-.inf': must be a finite number"},
      {"[[0, 0], [10, 0]]", "[[.nan, 0], [10, 0]]", "plan.yaml:8", "field 'corridors[0].points' = '.nan': must be a finite number"},
      {"[[0, 0], [10, 0]]", "[[0, 0], [1e9, 0]]", "plan.yaml:8", "point 1 is beyond the world extent"},
      {"[[10, 0], [10, 6]]", "[[10, 0], [10, 1001]]", "plan.yaml:10", "corridors[1].points = 1001"},
      {"at: 5.0, number", "at: .nan, number", "plan.yaml:17", "field 'doors[0].at' = '.nan': must be a finite number"},
      {"z: 1.5", "z: .nan", "plan.yaml:19", "field 'props[0].z' = '.nan'"},
      {"tile: 0.5", "tile: .inf", "plan.yaml:5", "field 'materials.floor.tile' = '.inf'"},
      {"seed: 3\n", "seed: 3\nambient: .nan\n", "plan.yaml:3", "field 'ambient' = '.nan'"},
  });
  // The other limits: summed length and points, as options of the loader.
  const auto error_with = [](const sim::PlanLimits& limits) -> std::string {
    try {
      sim::ParsePlan(kPlan, "plan.yaml", limits);
    } catch (const common::InputError& e) {
      return e.what();
    }
    return "no error";
  };
  CHECK_THAT(error_with({.max_corridor_length_m = 12}), Catch::Contains("plan.yaml:10") && Catch::Contains("max_corridor_length_m"));
  CHECK_THAT(error_with({.max_points = 3}), Catch::Contains("plan.yaml:10") && Catch::Contains("max_points"));
  CHECK_THAT(error_with({.max_extent_m = 9}), Catch::Contains("plan.yaml:8") && Catch::Contains("max_extent_m"));
  CHECK(error_with({}) == "no error");
}

TEST_CASE("plan: unknown keys anywhere are refused with file:line and the dotted key", "[world][plan][hostile]") {
  CheckErrors({
      {"seed: 3\n", "seed: 3\nlights: 4\n", "plan.yaml:3", "field 'lights': unknown key"},
      {"{kind: ceiling_tile}", "{kind: ceiling_tile, shine: 1}", "plan.yaml:6", "field 'materials.ceil.shine': unknown key"},
      {"name: \"logo\"", "name: \"logo\", colour: red", "plan.yaml:19", "field 'props[0].colour': unknown key"},
  });
}

TEST_CASE("plan: a document that is a scalar, a list or empty is refused naming the file", "[world][plan][hostile]") {
  // yaml-cpp's operator[] throws on a scalar (no file name) and turns a list into {0: ...}
  // ("field '0': unknown key"): the root is checked first.
  for (const char* text : {"42\n", "just words\n", "- a\n- b\n", "[1, 2]\n", ""}) {
    INFO("'" << text << "'");
    try {
      sim::ParsePlan(text, "plan.yaml");
      FAIL("accepted");
    } catch (const common::InputError& e) {
      CHECK_THAT(e.file(), Catch::StartsWith("plan.yaml"));
      CHECK_THAT(e.problem(), Catch::Contains("a floor plan is a YAML mapping"));
    }
  }
}
