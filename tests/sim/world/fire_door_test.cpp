// Cross-corridor fire doors (plan prop kind `fire_door`): a frame across the corridor, a pair
// of leaves held open flat against the side walls by electromagnetic holders, each holder a
// ground-truth fixture; the dressing's wall fixtures keep clear of the wall the leaves cover;
// plans that would put a leaf over a door or past a junction are refused with the key named.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "../../support/dressed_plan.h"
#include "sim/world/build.h"

namespace {

// The dressed test plan (tests/support/dressed_plan.h: `block` along +x, 2 m wide, its left
// wall at y = +1, doors at 3.0 and 7.0 on the left, 5.0 on the right) with `prop` added.
std::string WithProp(const std::string& prop) {
  std::string plan = splintr::testing::DressedPlan();
  const std::string key = "props:\n";
  plan.insert(plan.find(key) + key.size(), prop);
  return plan;
}

const std::string kFireDoor = "  - {kind: fire_door, corridor: block, at: 1.2, name: smoke door}\n";

// The wall the open leaves cover: from the frame (1.2 - 0.073) to past the free edge.
constexpr float kCoverX0 = 1.2f - 0.073f, kCoverX1 = 1.2f + 0.073f + 0.95f + 0.045f;

// Wall fixtures (not ceiling ones) of `block` centred on the covered span below 2.2 m.
int FixturesUnderLeaves(const sim::World& w) {
  int n = 0;
  for (const sim::Fixture& f : w.truth.fixtures)
    if (f.corridor == "block" && f.kind != "fire_door_holder" && std::fabs(f.p_W.y) > 0.85f && f.p_W.z < 2.2f &&
        f.p_W.x + f.size.x / 2 > kCoverX0 && f.p_W.x - f.size.x / 2 < kCoverX1)
      ++n;
  return n;
}

}  // namespace

TEST_CASE("fire door: a labelled pair across the corridor, a holder on each wall behind the free edge",
          "[world][dressing]") {
  const sim::World w = sim::BuildWorldFromPlanText(WithProp(kFireDoor), "fire_door.yaml");
  const sim::Prop* door = nullptr;
  for (const sim::Prop& p : w.truth.props)
    if (p.kind == "fire_door") door = &p;
  REQUIRE(door != nullptr);
  CHECK(door->name == "smoke door");
  CHECK(door->p_W.x == Approx(1.2));
  CHECK(door->size.x == Approx(2.0));            // wall to wall
  CHECK(door->size.y == Approx(2.13 + 0.05));    // 7 ft opening and its head
  int labelled = 0, colliding = 0;
  for (const sim::Mesh& m : w.meshes)
    if (m.label == door->label) {
      ++labelled;
      colliding += m.collides ? 1 : 0;
    }
  CHECK(labelled >= 3);   // frame, leaves, hardware, glass
  CHECK(colliding >= 2);  // the frame and the leaves stop the robot
  int holders = 0;
  bool left = false, right = false;
  for (const sim::Fixture& f : w.truth.fixtures) {
    if (f.kind != "fire_door_holder") continue;
    ++holders;
    INFO("holder at " << f.p_W.x << ", " << f.p_W.y << ", " << f.p_W.z);
    CHECK(f.corridor == "block");
    CHECK(f.p_W.z == Approx(1.83));
    CHECK(f.p_W.x > 1.2 + 0.073 + 0.95 - 0.2);  // behind the leaf's free edge
    CHECK(f.p_W.x < 1.2 + 0.073 + 0.95);
    CHECK(std::fabs(f.p_W.y) == Approx(1.0 - 0.0305).margin(1e-3));  // on the wall, 61 mm deep
    left |= f.p_W.y > 0;
    right |= f.p_W.y < 0;
  }
  CHECK(holders == 2);
  CHECK(left);
  CHECK(right);
}

TEST_CASE("fire door: the dressing's wall fixtures keep clear of the wall the open leaves cover", "[world][dressing]") {
  const sim::World without = sim::BuildWorldFromPlanText(splintr::testing::DressedPlan(), "plain.yaml");
  const sim::World with = sim::BuildWorldFromPlanText(WithProp(kFireDoor), "fire_door.yaml");
  // Without the door, that stretch of wall carries fixtures (outlets, a pull station ...);
  // with it, none of them is behind a leaf.
  CHECK(FixturesUnderLeaves(without) > 0);
  CHECK(FixturesUnderLeaves(with) == 0);
}

TEST_CASE("fire door: a leaf over a door, past a junction or a frame above the ceiling is refused with the key named",
          "[world][plan]") {
  auto error = [](const std::string& prop) {
    try {
      (void)sim::BuildWorldFromPlanText(WithProp(prop), "fire_door.yaml");
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("built");
  };
  // At 2.0 m the left leaf would reach 3.07 m, over door 101 (2.55-3.45 m).
  CHECK_THAT(error("  - {kind: fire_door, corridor: block, at: 2.0}\n"),
             Catch::Contains("props[0].at") && Catch::Contains("would cover a door on the left wall"));
  // At 8.5 m the leaves would reach 9.67 m, past x = 9 where `paint` opens the left wall.
  CHECK_THAT(error("  - {kind: fire_door, corridor: block, at: 8.5}\n"),
             Catch::Contains("props[0].at") && Catch::Contains("into a junction"));
  CHECK_THAT(error("  - {kind: fire_door, corridor: block, at: 1.2, height: 2.8}\n"),
             Catch::Contains("props[0].height = 2.8") && Catch::Contains("ceiling"));
  CHECK_THAT(error("  - {kind: fire_door, corridor: block, side: left, at: 1.2}\n"),
             Catch::Contains("field 'props[0].side' = 'left'") && Catch::Contains("spans both walls"));
  CHECK_THAT(error("  - {kind: fire_door, corridor: block, at: 1.2, width: 1.5}\n"),
             Catch::Contains("props[0].width = 1.5"));
  CHECK(error(kFireDoor) == "built");
}
