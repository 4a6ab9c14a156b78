// The `dressing:` schema (sim/world/dressing.h) and the dressed material keys: defaults, the
// per-corridor overrides, and every bad key, wrong type and out-of-range value naming the file,
// the line and the dotted key.
#include <catch2/catch.hpp>

#include "../../support/dressed_plan.h"
#include "../../support/plan_text.h"
#include "common/errors.h"
#include "sim/world/build.h"

namespace {

// One corridor, dressed; line numbers below count from the first line of this text.
const std::string kPlan = R"(name: d
materials:
  wall: {kind: cinder_block, variants: 8, joint: 0.01}
  floor: {kind: floor_tile}
  ceil: {kind: ceiling_tile, element: [0.6096, 1.2192]}
corridors:
  - {name: a, points: [[0, 0], [10, 0]], left: wall, right: wall, floor: floor, ceiling: ceil}
  - name: b
    points: [[10, 0], [10, 6]]
    left: wall
    right: wall
    floor: floor
    ceiling: ceil
    dressing: {fixtures: {handrails: left}, walls: {scuffs_per_m: 2}}
dressing:
  walls: {dirt: 0.3}
  ceiling: {sprinkler_spacing: 3.0}
)";

std::string With(const std::string& from, const std::string& to) {
  return splintr::testing::ReplaceOnce(kPlan, from, to);
}

struct Error {
  std::string file, what;
};

Error ErrorOf(const std::string& yaml) {
  try {
    sim::ParsePlan(yaml, "plan.yaml");
  } catch (const common::InputError& e) {
    return {e.file(), e.what()};
  }
  return {"", "no error"};
}

}  // namespace

TEST_CASE("dressing: opt-in, defaults from the standards, corridor overrides key by key", "[world][dressing]") {
  const sim::Plan plan = sim::ParsePlan(kPlan, "plan.yaml");
  CHECK(plan.dressed);
  CHECK(plan.dressing.walls.dirt == 0.3);
  CHECK(plan.dressing.ceiling.sprinkler_spacing == 3.0);
  CHECK(plan.dressing.walls.baseboard_height == Approx(0.1016));    // 4 in cove base
  CHECK(plan.dressing.fixtures.pull_station_height == Approx(1.17)); // NFPA 72: 42-48 in
  CHECK(plan.dressing.doors.vision_sill == Approx(1.09));           // ADA 404.2.11: 43 in
  // Corridor a inherits the plan's dressing; b overrides two keys and keeps the rest.
  const sim::PlanDressing& a = plan.corridors[0].dressing;
  const sim::PlanDressing& b = plan.corridors[1].dressing;
  CHECK(a.fixtures.handrails == sim::PlanDressing::Fixtures::Handrails::kNone);
  CHECK(a.walls.scuffs_per_m == plan.dressing.walls.scuffs_per_m);
  CHECK(b.fixtures.handrails == sim::PlanDressing::Fixtures::Handrails::kLeft);
  CHECK(b.walls.scuffs_per_m == 2.0);
  CHECK(b.walls.dirt == 0.3);                     // from the plan
  CHECK(b.ceiling.sprinkler_spacing == 3.0);      // from the plan
  // Material keys.
  CHECK(plan.materials[0].variants == 8);
  CHECK(plan.materials[0].joint == 0.01);
  CHECK(plan.materials[1].variants == -1);         // the kind's default
  CHECK(plan.materials[2].element == std::vector<double>{0.6096, 1.2192});
  // Without `dressing:` nothing is dressed.
  const sim::Plan plain = sim::ParsePlan(
      "name: p\nmaterials: {w: {kind: smooth}}\ncorridors:\n  - {name: a, points: [[0, 0], [4, 0]], left: w, "
      "right: w, floor: w, ceiling: w}\n",
      "plain.yaml");
  CHECK_FALSE(plain.dressed);
  // The shared test plan parses too.
  CHECK(sim::ParsePlan(splintr::testing::DressedPlan(), "dressed.yaml").dressed);
}

TEST_CASE("dressing: a bad key, a wrong type and an out-of-range value name the file, line and dotted key",
          "[world][dressing]") {
  struct Case {
    const char* from;
    const char* to;
    const char* file;
    const char* needle;
  };
  const Case cases[] = {
      // Plan-level: bad key, wrong type, out of range, an enum.
      {"walls: {dirt: 0.3}", "walls: {dirt: 0.3, grit: 1}", "plan.yaml:16", "field 'dressing.walls.grit': unknown key"},
      {"walls: {dirt: 0.3}", "walls: {dirt: lots}", "plan.yaml:16", "field 'dressing.walls.dirt' = 'lots'"},
      {"walls: {dirt: 0.3}", "walls: {dirt: 1.3}", "plan.yaml:16", "dressing.walls.dirt = 1.3"},
      {"sprinkler_spacing: 3.0", "sprinkler_spacing: 6.0", "plan.yaml:17", "dressing.ceiling.sprinkler_spacing = 6"},
      {"dressing:\n  walls", "dressing:\n  wals", "plan.yaml:16", "field 'dressing.wals': unknown key"},
      // Per corridor.
      {"handrails: left", "handrails: middle", "plan.yaml:14",
       "field 'corridors[1].dressing.fixtures.handrails' = 'middle': must be one of none, left, right, both"},
      {"scuffs_per_m: 2", "scuffs_per_m: 20", "plan.yaml:14", "corridors[1].dressing.walls.scuffs_per_m = 20"},
      {"scuffs_per_m: 2", "scuff_per_m: 2", "plan.yaml:14", "field 'corridors[1].dressing.walls.scuff_per_m': unknown key"},
      // Dressed material keys.
      {"variants: 8", "variants: 0", "plan.yaml:3", "materials.wall.variants = 0"},
      {"variants: 8", "variants: many", "plan.yaml:3", "field 'materials.wall.variants' = 'many'"},
      {"joint: 0.01", "joint: 0.5", "plan.yaml:3", "materials.wall.joint = 0.5"},
      {"[0.6096, 1.2192]", "[0.6096]", "plan.yaml:5", "materials.ceil.element = <list>"},
      {"{kind: floor_tile}", "{kind: floor_tile, specular: 2}", "plan.yaml:4", "materials.floor.specular = 2"},
      // Doors: the lite must fit the leaf.
      {"ceiling: {sprinkler_spacing: 3.0}", "doors: {vision_size: [0.1, 1.0]}", "plan.yaml:17", "doors.vision_size"},
  };
  for (const Case& k : cases) {
    INFO(k.from << " -> " << k.to);
    const Error e = ErrorOf(With(k.from, k.to));
    CHECK(e.file == k.file);
    CHECK_THAT(e.what, Catch::Contains(k.needle));
  }
}

TEST_CASE("dressing: dressed keys need the plan-level section", "[world][dressing]") {
  // A corridor override without the plan's dressing.
  const std::string no_plan_dressing = With("dressing:\n  walls: {dirt: 0.3}\n  ceiling: {sprinkler_spacing: 3.0}\n", "");
  Error e = ErrorOf(no_plan_dressing);
  CHECK(e.file == "plan.yaml:14");
  CHECK_THAT(e.what, Catch::Contains("corridors[1].dressing") && Catch::Contains("plan-level dressing"));
  // A dressed material key in an undressed plan.
  std::string undressed = kPlan.substr(0, kPlan.find("dressing:\n  walls"));
  const std::string override_line = "    dressing: {fixtures: {handrails: left}, walls: {scuffs_per_m: 2}}\n";
  undressed.erase(undressed.find(override_line), override_line.size());
  e = ErrorOf(undressed);
  CHECK(e.file == "plan.yaml:3");
  CHECK_THAT(e.what, Catch::Contains("materials.wall.joint") && Catch::Contains("dressing: section"));
}
