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
//   props: [{kind, corridor, side, at, name, title, text, z, width, height, color,
//            photo, text_source, font,               posters
//            flyers,                                 bulletin boards
//            catalog, model, variant, yaw, scale, offset, elevation}]   kind model (furniture)
//   dressing: {enabled, walls: {...}, floor: {...}, ceiling: {...}, fixtures: {...},
//              doors: {...}}                     opt-in (sim/world/dressing.h); corridors may
//                                                override it with their own `dressing:`
//   materials get optional per-element keys for dressed plans: element, joint, joint_color,
//   variants, tone, specular, shininess
// A colour is [r, g, b] in [0, 1] or "#rrggbb". Unknown keys, wrong types, missing required
// keys and out-of-range values throw common::InputError naming the file, the line and the
// dotted key ("corridors[1].width").
// Doors are 0.9 m x 2.1 m with a 0.15 m x 0.12 m room plate at 1.6 m on the latch side
// and an optional 0.25 m x 0.06 m name plate below it; a shallow closet sits behind each.
// Furniture (`kind: model`) comes from Debian's sweethome3d-furniture catalogs
// (/usr/share/sweethome3d/furniture/*.sh3f): the OBJ is loaded through assimp, scaled to the
// catalog's width x depth x height (times `scale`), stood with its back `offset` from the wall
// (or turned by `yaw`), and copied into the world's meshes and textures with an invisible
// convex collision prism; photo posters and flyer boards copy python3-skimage photographs,
// fonts-* glyphs and fortunes-min text into their textures. Such worlds also get an
// ATTRIBUTION file listing every third-party work with its author and licence. A built world
// reads nothing outside its directory.
// Walls are clipped where corridors overlap, so polylines that meet form junctions and
// loops. Places every ~place_spacing along each centre line; edges join places closer
// than 1.6 spacings whose segment crosses no wall.
#pragma once

#include <string>
#include <vector>

#include "common/options.h"
#include "sim/world/dressing.h"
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
  // Per-element variation, for plans with `dressing:` only (an undressed plan rejects them);
  // -1 / [] = the kind's default. Dressed, cinder block, floor and ceiling tiles are built
  // element by element (each block or tile its own quad with a variant texture, flip and
  // tone), smooth walls get a low-frequency tone over the wall.
  std::vector<double> element;      // [w, h] of one block or tile, m, each [0.05, 3]: cinder_block
                                    // [0.4064, 0.2032] (CMU 16 x 8 in nominal, ASTM C90 modular
                                    // sizes), floor_tile [0.3048, 0.3048] (12 in vinyl composition
                                    // tile, ASTM F1066), ceiling_tile [0.6096, 0.6096] (2 x 2 ft
                                    // lay-in; [0.6096, 1.2192] is 2 x 4 ft: w across the corridor)
  double joint = -1;                // m, [0, 0.05]: mortar 0.0095 (3/8 in, TMS 602 3.3 B), vinyl
                                    // tile 0.0008 (butt joints), ceiling grid face 0.0238 (15/16 in
                                    // tee, ASTM C635)
  std::vector<double> joint_color;  // mortar / seam / grid colour; [] = 0.78 x the block colour,
                                    // 0.7 x the tile colour, white grid (0.93, 0.93, 0.91)
  int variants = -1;                // distinct element textures, [1, 64]; -1 = 16 blocks, 8 tiles
  double tone = -1;                 // sd of an element's tone, [0, 0.5]; -1 = 0.04 blocks (our
                                    // estimate), 0.03 floor tiles, 0.012 ceiling tiles, 0.02
                                    // smooth walls (low-frequency)
  double specular = -1;             // Fresnel reflectance at normal incidence F0, [0, 1]; -1 = 0.04
                                    // for floor_tile (a waxed polymer finish, n ~ 1.5), else 0
  double shininess = -1;            // gloss (Blinn-Phong exponent; blur 1/sqrt rad), [1, 1000];
                                    // -1 = 150 for floor_tile, else 40
  std::string FirstDressedKey() const;  // the first per-element key set, "" = none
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
  PlanDressing dressing;                      // `dressing:` overrides of the plan's dressing, key
                                              // by key (needs a plan-level `dressing:`); after
                                              // loading, the corridor's effective dressing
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
    kEmergencyLight, kFireExtinguisher, kWaterFountain,               // solid
    kModel,                                                           // a furniture catalog model
    kFireDoor                                                         // a cross-corridor door pair
                                                                      // held open by magnets
  };
  static const std::vector<const char*>& KindNames();  // poster, logo, bulletin_board, ..., model, fire_door
  // Where a poster's body text comes from: the `text` key, or a seeded entry of a fortune-mod
  // corpus (Debian fortunes-min: /usr/share/games/fortunes/NAME).
  enum class TextSource { kPlan, kFortunes, kLiterature, kRiddles };
  static const std::vector<const char*>& TextSourceNames();  // plan, fortunes, literature, riddles
  Kind kind = Kind::kPoster;                  // required
  std::string corridor;                       // corridor name; required
  WallSide side = WallSide::kLeft;            // required (not for fire_door)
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
  // Posters. Any of these set draws the photo layout (header band, photograph, body text);
  // none keeps the procedural poster.
  std::string photo;                          // a photograph of sim::PhotoNames() or "auto" (drawn
                                              // from the seed); "" = the procedural logo
  TextSource text_source = TextSource::kPlan; // body text: `text`, or a corpus entry (seeded)
  std::string font;                           // a family of sim::FontNames() or "auto"; "" =
                                              // dejavu_sans
  // Bulletin boards.
  int flyers = 0;                             // flyers pinned on a cork board, [0, 60]; 0 = the
                                              // procedural notes. Their text comes from
                                              // text_source's corpus (plan = fortunes)
  // Furniture (kind model).
  std::string catalog;                        // catalog file stem in /usr/share/sweethome3d/furniture,
                                              // e.g. BlendSwap-CC-0; required
  std::string model;                          // the catalog's name (case-insensitive, e.g. Chair)
                                              // or id (Blend Swap CC-0#plasticChair); required
  int variant = -1;                           // of several models with that name, the k-th in
                                              // catalog order, [0, 999]; -1 = drawn from the seed
  double yaw = 0.0;                           // turn about +z from "back to the wall, facing the
                                              // corridor", rad, [-6.2832, 6.2832]
  double scale = 1.0;                         // on the catalog's size, [0.25, 4]
  double offset = 0.01;                       // wall to the model's footprint, m, [0, 20]; the
                                              // default keeps a flat back off the wall's plane
  double elevation = -1.0;                    // base above the floor, m, [0, corridor height];
                                              // -1 = the catalog's (0 unless wall-mounted)
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

// The names a plan's `photo` and `font` accept (besides "auto"), e.g. "chelsea", "liberation_serif".
std::vector<std::string> PhotoNames();
std::vector<std::string> FontNames();

struct Plan {
  std::string name;                           // the world's name; required
  int seed = 1;                               // seed of every random draw, [0, 2147483647]
  double ambient = 0.35;                      // ambient light level, [0, 1]
  double place_spacing = 1.0;                 // ground-truth places along the corridors, m, [0.2, 10]
  std::vector<PlanMaterial> materials;        // by name (a YAML mapping, read by PlanFromYaml)
  std::vector<PlanCorridor> corridors;        // at least one; required
  std::vector<PlanDoor> doors;
  std::vector<PlanProp> props;
  PlanDressing dressing;                      // `dressing:` (see sim/world/dressing.h)
  bool dressed = false;                       // the plan has a `dressing:` section (not a key)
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

// Writes `world` into `dir` (created if needed): world.gltf, world.bin, textures/*.png (and
// *.jpg for photographs and furniture textures), ground_truth.yaml and, when the world holds
// third-party works, ATTRIBUTION. Each file is written to a temporary name and renamed into
// place; textures in DIR/textures/ that this world does not use are removed, and so is a stale
// ATTRIBUTION. Byte-for-byte deterministic for the same world.
void WriteWorld(const World& world, const std::string& dir);

// Writes only the ground truth (places, edges, props, doors, lights) as YAML; this is
// also the sidecar format for foreign meshes loaded through assimp.
void WriteGroundTruthYaml(const World& world, const std::string& path);

// Writes world.attributions as the ATTRIBUTION file (YAML: a commented list of {kind, title,
// author, licence, source, used_by}).
void WriteAttribution(const World& world, const std::string& path);

// Counts over all meshes (for tests and summaries).
size_t TriangleCount(const World& world);

}  // namespace sim
