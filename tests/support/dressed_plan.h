// A small dressed floor plan for simulator tests (sim/world/dressing.h): an L of two 2 m
// corridors, `block` along +x from (0, 0) to (10, 0) in cinder block and `paint` along +y from
// (10, 0) to (10, 8) in painted drywall with handrails on both walls; doors on both, exit
// signs near the two open ends. The door hardware and switch fractions are 1 and the
// thermostat, panel, access-door and cabinet spacings short, so every fixture kind appears a known
// number of times.
#pragma once

#include <string>

namespace splintr::testing {

inline std::string DressedPlan(int seed = 11, const std::string& extra_dressing = "") {
  return "name: dressed\nseed: " + std::to_string(seed) + R"(
materials:
  cmu: {kind: cinder_block, color: "#dcd6c6"}
  paint: {kind: smooth, color: "#e4dccb"}
  vct: {kind: floor_tile, color: "#b9b2a3"}
  act: {kind: ceiling_tile, color: "#eeede8"}
corridors:
  - {name: block, points: [[0, 0], [10, 0]], width: 2.0, height: 2.75, left: cmu, right: cmu,
     floor: vct, ceiling: act, light_spacing: 3.0}
  - {name: paint, points: [[10, 0], [10, 8]], width: 2.0, height: 2.75, left: paint, right: paint,
     floor: vct, ceiling: act, light_spacing: 3.0, dressing: {fixtures: {handrails: both}}}
doors:
  - {corridor: block, side: left, at: 3.0, count: 2, spacing: 4.0, number: "101"}
  - {corridor: block, side: right, at: 5.0, number: "102", state: ajar}
  - {corridor: paint, side: left, at: 4.0, number: "201", hinge: end}
  - {corridor: paint, side: right, at: 5.5, number: "202", state: open}
props:
  - {kind: exit_sign, corridor: block, side: left, at: 0.6, z: 2.45}
  - {kind: exit_sign, corridor: paint, side: right, at: 7.5, z: 2.45}
  - {kind: fire_extinguisher, corridor: block, side: right, at: 7.5}
dressing:
  fixtures: {switch_fraction: 1, card_reader_fraction: 1, thermostat_spacing: 5, panel_spacing: 8,
             access_panel_spacing: 6, cabinet_spacing: 9}
  doors: {kick_plate_fraction: 1, vision_fraction: 1, closer_fraction: 1}
)" + extra_dressing;
}

}  // namespace splintr::testing
