// Building worlds from floor-plan YAML and writing them as glTF 2.0 + ground truth.
//
// A plan (see assets/hallways/*/plan.yaml for full examples) lists corridors (centre
// polylines with width, wall height and per-wall / floor / ceiling materials, ceiling
// lights), doors along their walls (state, room-number plate, optional name plate) and
// labelled props (posters, logos, exit signs, emergency lights, fire extinguishers,
// water fountains, bulletin boards, elevator doors). Every random draw (texture
// variation, logos) comes from the plan's `seed`, so a plan builds to the same bytes.
//
// Plan schema (metres, radians, W: x, y on the floor, z up):
//   name, seed (>= 0), ambient [0,1] = 0.35, place_spacing = 1.0
//   materials: {NAME: {kind: smooth|cinder_block|floor_tile|ceiling_tile|carpet,
//                      color: [r,g,b] in [0,1] or "#rrggbb", tile: metres per texture tile}}
//   corridors: [{name, points: [[x,y],...], closed: false, width = 2.0 [0.6,20],
//                height = 2.8 [1.8,10], left, right, floor, ceiling (material names),
//                light_spacing = 3.0}]           left/right are seen walking first -> last
//   doors: [{corridor, side: left|right, at (m along the corridor), number, name?,
//            state: closed|ajar|open, color?, plate_color?, hinge: start|end,
//            count = 1, spacing = 3.0, number_step = 2}]   count > 1 repeats the door
//   props: [{kind: poster|logo|bulletin_board|exit_sign|sign|elevator_door|
//                  emergency_light|fire_extinguisher|water_fountain,
//            corridor, side, at, name?, title?, text? ('|' separates lines), z?, width?,
//            height?, color?}]
// Doors are 0.9 m x 2.1 m with a 0.15 m x 0.12 m room plate at 1.6 m on the latch side
// and an optional 0.25 m x 0.06 m name plate below it; a shallow closet sits behind each.
// Walls are clipped where corridors overlap, so polylines that meet form junctions and
// loops. Places every ~place_spacing along each centre line; edges join places closer
// than 1.6 spacings whose segment crosses no wall.
#pragma once

#include <string>

#include "sim/world/world.h"

namespace sim {

// Builds a world from plan YAML text. `source` names the text in error messages.
// Throws std::runtime_error "<source>: <field>: <problem> (<value>)" on bad input.
World BuildWorldFromPlanText(const std::string& yaml_text, const std::string& source);

// Reads and builds a plan file.
World BuildWorldFromPlan(const std::string& plan_path);

// Writes `world` into `dir` (created if needed): world.gltf, world.bin, textures/*.png
// and ground_truth.yaml. Each file is written to a temporary name and renamed into place;
// PNGs in DIR/textures/ that this world does not use are removed.
// Byte-for-byte deterministic for the same world.
void WriteWorld(const World& world, const std::string& dir);

// Writes only the ground truth (places, edges, props, doors, lights) as YAML; this is
// also the sidecar format for foreign meshes loaded through assimp.
void WriteGroundTruthYaml(const World& world, const std::string& path);

// Counts over all meshes (for tests and summaries).
size_t TriangleCount(const World& world);

}  // namespace sim
