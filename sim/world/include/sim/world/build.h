// Building worlds from floor-plan YAML and writing them as glTF 2.0 + ground truth.
//
// A plan (see assets/hallways/*/plan.yaml for full examples) lists corridors (centre
// polylines with width, wall height and per-wall / floor / ceiling materials, ceiling
// lights), doors along their walls (state, room-number plate, optional name plate) and
// labelled props (posters, logos, exit signs, emergency lights, fire extinguishers,
// water fountains, bulletin boards, elevator doors). Every random draw (texture
// variation, logos) comes from the plan's `seed`, so a plan builds to the same bytes.
//
// The schema is the structs below (metres, radians, W: x, y on the floor, z up), each read
// through the options visitor (common/options.h): a new key is one line in a Visit().
//   name, seed, ambient, place_spacing
//   materials: {NAME: {kind, color, tile}}          a mapping: the key names the material
//   corridors: [{name, points, closed, width, height, left, right, floor, ceiling,
//                light_spacing}]                     left/right are seen walking first -> last
//   doors: [{corridor, side, at, number, name, state, color, plate_color, hinge, count,
//            spacing, number_step}]                  count > 1 repeats the door
//   props: [{kind, corridor, side, at, name, title, text, z, width, height, color}]
// A colour is [r, g, b] in [0, 1] or "#rrggbb". Unknown keys, wrong types, missing required
// keys and out-of-range values throw common::InputError naming the file, the line and the
// dotted key ("corridors[1].width").
// Doors are 0.9 m x 2.1 m with a 0.15 m x 0.12 m room plate at 1.6 m on the latch side
// and an optional 0.25 m x 0.06 m name plate below it; a shallow closet sits behind each.
// Walls are clipped where corridors overlap, so polylines that meet form junctions and
// loops. Places every ~place_spacing along each centre line; edges join places closer
// than 1.6 spacings whose segment crosses no wall.
#pragma once

#include <string>
#include <vector>

#include "common/options.h"
#include "sim/world/world.h"

namespace YAML { class Node; }

namespace sim {

// Which wall of a corridor, seen walking from its first point to its last.
enum class WallSide { kLeft, kRight };
const std::vector<const char*>& WallSideNames();  // "left", "right"

// A surface material: a procedural texture of `kind` in `color`.
struct PlanMaterial {
  enum class Kind { kSmooth, kCinderBlock, kFloorTile, kCeilingTile, kCarpet };
  static const std::vector<const char*>& KindNames();  // smooth, cinder_block, floor_tile, ...
  std::string name;                 // the key in `materials` (not a field)
  Kind kind = Kind::kSmooth;        // texture kind
  std::vector<double> color;        // [r, g, b] in [0, 1] or "#rrggbb"; empty = grey 0.8
  double tile = 0.0;                // metres per texture tile, [0.05, 10]; 0 = the kind's
                                    // default (cinder block 0.8, smooth and carpet 1.0, floor
                                    // and ceiling tiles 1.2)
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

struct PlanCorridor {
  std::string name;                           // unique; required
  std::vector<std::vector<double>> points;    // centre polyline [[x, y], ...], at least two,
                                              // consecutive ones >= 0.1 m apart, m; required
  bool closed = false;                        // the polyline closes on its first point
  double width = 2.0;                         // m, [0.6, 20]
  double height = 2.8;                        // wall height, m, [1.8, 10]
  std::string left, right, floor, ceiling;    // material names; required
  double light_spacing = 3.0;                 // ceiling lights along the centre line, m, [0.5, 50]
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

struct PlanDoor {
  enum class Hinge { kStart, kEnd };          // hinge on the side toward the corridor's start / end
  std::string corridor;                       // corridor name; required
  WallSide side = WallSide::kLeft;            // required
  double at = 0.0;                            // door centre along the corridor, m, >= 0; required
  std::string number;                         // room number on the plate; required (an integer
                                              // when count > 1)
  std::string name;                           // name plate below the number; empty = none
  DoorState state = DoorState::kClosed;       // as built
  std::vector<double> color;                  // leaf colour; empty = brown (0.55, 0.38, 0.22)
  std::vector<double> plate_color;            // room plate colour; empty = blue (0.15, 0.22, 0.35)
  Hinge hinge = Hinge::kStart;
  int count = 1;                              // doors in a row, [1, 500]
  double spacing = 3.0;                       // between repeated doors, m, [1, 100]
  int number_step = 2;                        // room number increment per repeat, [-100, 100]
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

struct PlanProp {
  enum class Kind {
    kPoster, kLogo, kBulletinBoard, kExitSign, kSign, kElevatorDoor,  // flat, on the wall
    kEmergencyLight, kFireExtinguisher, kWaterFountain                // solid
  };
  static const std::vector<const char*>& KindNames();  // poster, logo, bulletin_board, ...
  Kind kind = Kind::kPoster;                  // required
  std::string corridor;                       // corridor name; required
  WallSide side = WallSide::kLeft;            // required
  double at = 0.0;                            // centre along the corridor, m, >= 0; required
  std::string name;                           // Prop::name; empty = "<kind> <index>"
  std::string title;                          // large text (posters, logos, signs)
  std::string text;                           // small text ('|' separates lines; posters)
  double z = -1.0;                            // centre height, m, [0, corridor height]; -1 = the
                                              // kind's default (flat props only)
  double width = 0.0;                         // m, [0.02, 10]; 0 = the kind's default (flat props)
  double height = 0.0;                        // m, [0.02, 10]; 0 = the kind's default (flat props)
  std::vector<double> color;                  // sign background / elevator door colour; empty =
                                              // the kind's default
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

struct Plan {
  std::string name;                           // the world's name; required
  int seed = 1;                               // seed of every random draw, [0, 2147483647]
  double ambient = 0.35;                      // ambient light level, [0, 1]
  double place_spacing = 1.0;                 // ground-truth places along the corridors, m, [0.2, 10]
  std::vector<PlanMaterial> materials;        // by name (a YAML mapping, read by PlanFromYaml)
  std::vector<PlanCorridor> corridors;        // at least one; required
  std::vector<PlanDoor> doors;
  std::vector<PlanProp> props;
  std::string source;                         // the file it came from (not a key)
  common::YamlLines lines;                    // line of every key read, for build errors

  // Every key but `materials` (a mapping of named entries, which the visitor's lists are not).
  void Visit(common::OptionsVisitor& v);
  // Checks that need no geometry (the builder checks names, lengths and fits).
  std::string Validate() const;
};

// What a plan may ask the builder for: a plan is untrusted input, and building time grows
// with its corridors' length (places, lights, wall pieces) and its points (wall clipping is
// quadratic in segments). Exceeding one is an InputError naming the file, line and key.
// Defaults: the shipped plans span < 100 m with < 100 m of corridor and < 60 points.
struct PlanLimits {
  double max_extent_m = 1000;           // |x| and |y| of every corridor point, m, [1, 1e6]: a
                                        // 2 km x 2 km floor is larger than any building's
  double max_corridor_length_m = 5000;  // summed centre-line length, m, [1, 1e6]
  int max_points = 2000;                // corridor points over the plan, [2, 1000000]
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

// Parses a plan; `source` names the text in errors. Throws common::InputError. PlanFromYaml
// rewrites the document's "#rrggbb" colours as [r, g, b] lists in place. Every number must
// be finite; the plan must stay within `limits`.
Plan PlanFromYaml(YAML::Node root, const std::string& source, const PlanLimits& limits = {});
Plan ParsePlan(const std::string& yaml_text, const std::string& source, const PlanLimits& limits = {});
Plan LoadPlan(const std::string& plan_path, const PlanLimits& limits = {});

// Builds the world of a plan. Throws common::InputError naming the plan's file, line and key
// when a name is unknown or something does not fit (a door past its corridor's end).
World BuildWorld(const Plan& plan);

// ParsePlan / LoadPlan, then BuildWorld.
World BuildWorldFromPlanText(const std::string& yaml_text, const std::string& source);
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
