// Floor-plan YAML -> sim::World: corridor walls (clipped at junctions), floors,
// ceilings, ceiling lights, doors with plates and closets behind them, labelled props,
// and the ground-truth place graph.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <optional>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>
#include <yaml-cpp/yaml.h>

#include "common/errors.h"
#include "common/format.h"
#include "common/rng.h"
#include "flyers.h"
#include "furniture.h"
#include "builder.h"
#include "dressing.h"
#include "internal.h"
#include "sim/world/build.h"

namespace sim {
namespace {

// ---------------------------------------------------------------------------------------
// Colours: [r, g, b] in [0, 1], or "#rrggbb" rewritten to that list before loading.

// Rewrites every "#rrggbb" colour of a plan (materials, doors, props) as [r, g, b], so the
// visitor reads one type; any other text there is an error naming its line and key.
void HexColoursToLists(YAML::Node root, const std::string& file) {
  auto fix = [&](YAML::Node entry, const char* key, const std::string& dotted) {
    if (!entry.IsMap() || !entry[key] || !entry[key].IsScalar()) return;
    const std::string s = entry[key].Scalar();
    unsigned v = 0;
    bool ok = s.size() == 7 && s[0] == '#';
    for (size_t k = 1; ok && k < 7; ++k) ok = std::isxdigit(static_cast<unsigned char>(s[k])) != 0;
    if (!ok) {
      throw common::InputError(common::YamlWhere(file, entry[key]), dotted, s,
                               "expected [r, g, b] in [0, 1] or \"#rrggbb\"");
    }
    v = static_cast<unsigned>(std::stoul(s.substr(1), nullptr, 16));
    // Each channel's float, written as the double text of that float: it loads back exactly.
    YAML::Node rgb(YAML::NodeType::Sequence);
    for (const unsigned c : {(v >> 16) & 255, (v >> 8) & 255, v & 255}) {
      rgb.push_back(common::FormatShortest(static_cast<double>(c / 255.0f)));
    }
    entry[key] = rgb;
  };
  if (root["materials"] && root["materials"].IsMap()) {
    for (auto kv : root["materials"]) {
      if (!kv.first.IsScalar()) continue;
      fix(kv.second, "color", "materials." + kv.first.Scalar() + ".color");
      fix(kv.second, "joint_color", "materials." + kv.first.Scalar() + ".joint_color");
    }
  }
  // The dressing's colours, plan-level and per corridor.
  auto fix_dressing = [&](YAML::Node dressing, const std::string& dotted) {
    if (dressing && dressing.IsMap() && dressing["walls"] && dressing["walls"].IsMap())
      fix(dressing["walls"], "baseboard_color", dotted + ".walls.baseboard_color");
  };
  fix_dressing(root["dressing"], "dressing");
  if (root["corridors"] && root["corridors"].IsSequence()) {
    for (size_t i = 0; i < root["corridors"].size(); ++i) {
      YAML::Node c = root["corridors"][i];
      if (c.IsMap()) fix_dressing(c["dressing"], "corridors[" + std::to_string(i) + "].dressing");
    }
  }
  for (const char* list : {"doors", "props"}) {
    if (!root[list] || !root[list].IsSequence()) continue;
    for (size_t i = 0; i < root[list].size(); ++i) {
      const std::string item = std::string(list) + "[" + std::to_string(i) + "]";
      fix(root[list][i], "color", item + ".color");
      fix(root[list][i], "plate_color", item + ".plate_color");
    }
  }
}

using internal::CheckColour;

using internal::ColourOr;

std::string Item(const char* list, size_t i) { return std::string(list) + "[" + std::to_string(i) + "]"; }

}  // namespace

// ---------------------------------------------------------------------------------------
// The schema

const std::vector<const char*>& WallSideNames() {
  static const std::vector<const char*> names = {"left", "right"};
  return names;
}

const std::vector<const char*>& PlanMaterial::KindNames() {
  static const std::vector<const char*> names = {"smooth", "cinder_block", "floor_tile", "ceiling_tile", "carpet"};
  return names;
}

void PlanMaterial::Visit(common::OptionsVisitor& v) {
  common::VisitEnum(v, "kind", &kind, KindNames(), "procedural texture");
  v.Field("color", &color, "[r, g, b] in [0, 1] or \"#rrggbb\"; [] = grey 0.8");
  v.Field("tile", &tile, "metres per texture tile, [0.05, 10]; 0 = the kind's default");
  v.Field("element", &element, "dressed: [w, h] of a block or tile, m; [] = the kind's standard size");
  v.Field("joint", &joint, "dressed: mortar / seam / grid width, m, [0, 0.05]; -1 = the kind's");
  v.Field("joint_color", &joint_color, "dressed: mortar / seam / grid colour; [] = the kind's");
  v.Field("variants", &variants, "dressed: distinct element textures, [1, 64]; -1 = the kind's");
  v.Field("tone", &tone, "dressed: sd of an element's tone, [0, 0.5]; -1 = the kind's");
  v.Field("specular", &specular, "dressed: highlight strength, [0, 1]; -1 = the kind's");
  v.Field("shininess", &shininess, "dressed: Blinn-Phong exponent, [1, 1000]; -1 = 40");
}

std::string PlanMaterial::FirstDressedKey() const {
  if (!element.empty()) return "element";
  if (joint != -1) return "joint";
  if (!joint_color.empty()) return "joint_color";
  if (variants != -1) return "variants";
  if (tone != -1) return "tone";
  if (specular != -1) return "specular";
  if (shininess != -1) return "shininess";
  return "";
}

std::string PlanMaterial::Validate() const {
  std::string e = common::FirstError(
      {CheckColour("color", color), tile == 0 ? "" : common::CheckRange("tile", tile, 0.05, 10),
       joint == -1 ? "" : common::CheckRange("joint", joint, 0, 0.05), CheckColour("joint_color", joint_color),
       variants == -1 ? "" : common::CheckRange("variants", variants, 1, 64),
       tone == -1 ? "" : common::CheckRange("tone", tone, 0, 0.5),
       specular == -1 ? "" : common::CheckRange("specular", specular, 0, 1),
       shininess == -1 ? "" : common::CheckRange("shininess", shininess, 1, 1000)});
  if (e.empty() && !element.empty() &&
      (element.size() != 2 || element[0] < 0.05 || element[0] > 3 || element[1] < 0.05 || element[1] > 3))
    e = "element = <list>: expected [w, h], each in [0.05, 3] m";
  return e;
}

void PlanCorridor::Visit(common::OptionsVisitor& v) {
  v.Field("name", &name, "unique corridor name");
  v.Field("points", &points, "centre polyline [[x, y], ...], m, W");
  v.Field("closed", &closed, "the polyline closes on its first point");
  v.Field("width", &width, "m, [0.6, 20]");
  v.Field("height", &height, "wall height, m, [1.8, 10]");
  v.Field("left", &left, "left wall material (walking first -> last point)");
  v.Field("right", &right, "right wall material");
  v.Field("floor", &floor, "floor material");
  v.Field("ceiling", &ceiling, "ceiling material");
  v.Field("light_spacing", &light_spacing, "ceiling lights along the centre line, m, [0.5, 50]");
  v.Section("dressing", "overrides of the plan's dressing, key by key",
            [this](common::OptionsVisitor& s) { dressing.Visit(s); });
}

std::string PlanCorridor::Validate() const {
  std::string e = common::FirstError({common::CheckRange("width", width, 0.6, 20),
                                      common::CheckRange("height", height, 1.8, 10),
                                      common::CheckRange("light_spacing", light_spacing, 0.5, 50)});
  if (!e.empty()) return e;
  if (points.size() < 2) return "points = <list>: expected at least two [x, y] points";
  for (size_t k = 0; k < points.size(); ++k) {
    if (points[k].size() != 2) return "points = <list>: point " + std::to_string(k) + " is not [x, y]";
    for (const double c : points[k]) {
      if (!std::isfinite(c)) {
        return "points = " + common::FormatShortest(c) + ": point " + std::to_string(k) + " is not finite";
      }
    }
  }
  std::vector<glm::vec2> p;
  for (const auto& q : points) p.emplace_back(q[0], q[1]);
  if (closed) p.push_back(p.front());
  for (size_t k = 0; k + 1 < p.size(); ++k) {
    if (glm::length(p[k + 1] - p[k]) < 0.1f) return "points = <list>: consecutive points closer than 0.1 m";
  }
  return "";
}

void PlanDoor::Visit(common::OptionsVisitor& v) {
  v.Field("corridor", &corridor, "corridor name");
  common::VisitEnum(v, "side", &side, WallSideNames(), "wall, walking first -> last point");
  v.Field("at", &at, "door centre along the corridor, m, >= 0");
  v.Field("number", &number, "room number on the plate (an integer when count > 1)");
  v.Field("name", &name, "name plate below the number; \"\" = none");
  common::VisitEnum(v, "state", &state, DoorStateNames(), "as built");
  v.Field("color", &color, "leaf colour, [r, g, b] or \"#rrggbb\"; [] = brown");
  v.Field("plate_color", &plate_color, "room plate colour; [] = blue");
  common::VisitEnum(v, "hinge", &hinge, {"start", "end"}, "hinge toward the corridor's start or end");
  v.Field("count", &count, "doors in a row, [1, 500]");
  v.Field("spacing", &spacing, "between repeated doors, m, [1, 100]");
  v.Field("number_step", &number_step, "room number increment per repeat, [-100, 100]");
}

std::string PlanDoor::Validate() const {
  std::string e = common::FirstError(
      {common::CheckRange("at", at, 0, 1e6), CheckColour("color", color), CheckColour("plate_color", plate_color),
       common::CheckRange("count", count, 1, 500), common::CheckRange("spacing", spacing, 1, 100),
       common::CheckRange("number_step", number_step, -100, 100)});
  if (e.empty() && count > 1) {
    try {
      (void)std::stoi(number);
    } catch (const std::exception&) {
      e = "number = " + number + ": must be an integer when count > 1";
    }
  }
  return e;
}

const std::vector<const char*>& PlanProp::KindNames() {
  static const std::vector<const char*> names = {"poster",          "logo",      "bulletin_board",
                                                 "exit_sign",       "sign",      "elevator_door",
                                                 "emergency_light", "fire_extinguisher", "water_fountain",
                                                 "model",           "fire_door"};
  return names;
}

const std::vector<const char*>& PlanProp::TextSourceNames() {
  static const std::vector<const char*> names = {"plan", "fortunes", "literature", "riddles"};
  return names;
}

void PlanProp::Visit(common::OptionsVisitor& v) {
  common::VisitEnum(v, "kind", &kind, KindNames(), "what it is");
  v.Field("corridor", &corridor, "corridor name");
  common::VisitEnum(v, "side", &side, WallSideNames(), "wall, walking first -> last point (not for fire_door)");
  v.Field("at", &at, "centre along the corridor, m, >= 0");
  v.Field("name", &name, "Prop::name; \"\" = \"<kind> <index>\"");
  v.Field("title", &title, "large text (posters, logos, signs)");
  v.Field("text", &text, "small text, '|' between lines (posters)");
  v.Field("z", &z, "centre height, m, [0, corridor height]; -1 = the kind's default (flat props)");
  v.Field("width", &width, "m, [0.02, 10]; 0 = the kind's default (flat props)");
  v.Field("height", &height, "m, [0.02, 10]; 0 = the kind's default (flat props; a fire door's opening)");
  v.Field("color", &color, "sign background, elevator door or fire door leaf colour; [] = the kind's default");
  v.Field("photo", &photo, "poster photograph (a python3-skimage sample) or \"auto\"; \"\" = the procedural logo");
  common::VisitEnum(v, "text_source", &text_source, TextSourceNames(),
                    "poster body text: the text key or a fortunes-min corpus; flyers' corpus");
  v.Field("font", &font, "poster font family or \"auto\"; \"\" = dejavu_sans");
  v.Field("flyers", &flyers, "bulletin board: flyers on cork, [0, 60]; 0 = the procedural notes");
  v.Field("catalog", &catalog, "model: sweethome3d-furniture catalog, e.g. BlendSwap-CC-0");
  v.Field("model", &model, "model: the catalog's name or id, e.g. Chair");
  v.Field("variant", &variant, "model: which of the models of that name, [0, 999]; -1 = from the seed");
  v.Field("yaw", &yaw, "model: turn about +z from back-to-the-wall, rad, [-6.2832, 6.2832]");
  v.Field("scale", &scale, "model: on the catalog's size, [0.25, 4]");
  v.Field("offset", &offset, "model: wall to footprint, m, [0, 20]");
  v.Field("elevation", &elevation, "model: base above the floor, m; -1 = the catalog's");
}

namespace {

// "" when `value` is "", "auto" or one of `names`.
std::string CheckName(const char* key, const std::string& value, const std::vector<std::string>& names) {
  if (value.empty() || value == "auto" || std::find(names.begin(), names.end(), value) != names.end()) return "";
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  return std::string(key) + " = " + value + ": must be auto or one of " + list;
}

// "" unless a key that belongs to other kinds was given (differs from its default).
std::string OnlyFor(const char* key, bool given, bool allowed, const std::string& value, const char* kinds) {
  return given && !allowed ? std::string(key) + " = " + value + ": only for kind " + kinds : "";
}

}  // namespace

std::string PlanProp::Validate() const {
  const bool poster = kind == Kind::kPoster, board = kind == Kind::kBulletinBoard, furniture = kind == Kind::kModel;
  const PlanProp d;  // the defaults
  const auto num = [](double x) { return common::FormatShortest(x); };
  return common::FirstError(
      {common::CheckRange("at", at, 0, 1e6), z == -1 ? "" : common::CheckMin("z", z, 0),
       width == 0 ? "" : common::CheckRange("width", width, 0.02, 10),
       height == 0 ? "" : common::CheckRange("height", height, 0.02, 10), CheckColour("color", color),
       // Posters and boards.
       CheckName("photo", photo, PhotoNames()), CheckName("font", font, FontNames()),
       common::CheckRange("flyers", flyers, 0, 60), OnlyFor("photo", !photo.empty(), poster, photo, "poster"),
       OnlyFor("font", !font.empty(), poster, font, "poster"),
       OnlyFor("text_source", text_source != d.text_source, poster || board,
               TextSourceNames()[static_cast<size_t>(text_source)], "poster or bulletin_board"),
       OnlyFor("flyers", flyers != d.flyers, board, std::to_string(flyers), "bulletin_board"),
       board && flyers == 0 && text_source != d.text_source
           ? "text_source = " + std::string(TextSourceNames()[static_cast<size_t>(text_source)]) +
                 ": a bulletin board's corpus is for its flyers (set flyers > 0)"
           : "",
       poster && !text.empty() && text_source != d.text_source
           ? "text = " + text + ": text_source " + TextSourceNames()[static_cast<size_t>(text_source)] +
                 " replaces it (use text_source: plan)"
           : "",
       // Furniture.
       common::CheckRange("variant", variant, -1, 999), common::CheckRange("yaw", yaw, -6.2832, 6.2832),
       common::CheckRange("scale", scale, 0.25, 4), common::CheckRange("offset", offset, 0, 20),
       elevation == -1 ? "" : common::CheckMin("elevation", elevation, 0),
       OnlyFor("catalog", !catalog.empty(), furniture, catalog, "model"),
       OnlyFor("model", !model.empty(), furniture, model, "model"),
       OnlyFor("variant", variant != d.variant, furniture, std::to_string(variant), "model"),
       OnlyFor("yaw", yaw != d.yaw, furniture, num(yaw), "model"),
       OnlyFor("scale", scale != d.scale, furniture, num(scale), "model"),
       OnlyFor("offset", offset != d.offset, furniture, num(offset), "model"),
       OnlyFor("elevation", elevation != d.elevation, furniture, num(elevation), "model"),
       kind == Kind::kFireDoor && (width != 0 || z != -1)
           ? std::string(width != 0 ? "width" : "z") + " = " + num(width != 0 ? width : z) +
                 ": a fire door spans its corridor from the floor (height sets its opening)"
           : "",
       furniture && (width != 0 || height != 0 || z != -1)
           ? std::string(width != 0 ? "width" : height != 0 ? "height" : "z") +
                 " = " + num(width != 0 ? width : height != 0 ? height : z) +
                 ": a model is sized by its catalog (use scale) and stands on the floor (use elevation)"
           : ""});
}

void Plan::Visit(common::OptionsVisitor& v) {
  v.Field("name", &name, "world name");
  v.Field("seed", &seed, "seed of every random draw, [0, 2147483647]");
  v.Field("ambient", &ambient, "ambient light level, [0, 1]");
  v.Field("place_spacing", &place_spacing, "ground-truth places along the corridors, m, [0.2, 10]");
  common::VisitList(v, "corridors", &corridors, "corridors");
  common::VisitList(v, "doors", &doors, "doors along the corridors' walls");
  common::VisitList(v, "props", &props, "labelled props");
  v.Section("dressing", "opt-in: wear, drop ceiling, fixtures, door hardware (sim/world/dressing.h)",
            [this](common::OptionsVisitor& s) { dressing.Visit(s); });
}

std::string Plan::Validate() const {
  std::string e = common::FirstError({common::CheckMin("seed", seed, 0), common::CheckRange("ambient", ambient, 0, 1),
                                      common::CheckRange("place_spacing", place_spacing, 0.2, 10)});
  for (const PlanMaterial& m : materials) {
    if (e.empty()) e = common::Prefixed("materials." + m.name, m.Validate());
    if (e.empty() && !dressed && !m.FirstDressedKey().empty())
      e = "materials." + m.name + "." + m.FirstDressedKey() +
          " = <set>: a per-element material key needs the plan's dressing: section";
  }
  if (e.empty() && dressed) e = common::Prefixed("dressing", dressing.Validate());
  for (size_t i = 0; i < corridors.size() && e.empty(); ++i) {
    e = common::Prefixed(Item("corridors", i), corridors[i].Validate());
    if (e.empty() && dressed) e = common::Prefixed(Item("corridors", i) + ".dressing", corridors[i].dressing.Validate());
    for (size_t j = 0; j < i && e.empty(); ++j) {
      if (corridors[j].name == corridors[i].name) e = Item("corridors", i) + ".name = " + corridors[i].name + ": duplicate corridor";
    }
  }
  for (size_t i = 0; i < doors.size() && e.empty(); ++i) e = common::Prefixed(Item("doors", i), doors[i].Validate());
  for (size_t i = 0; i < props.size() && e.empty(); ++i) e = common::Prefixed(Item("props", i), props[i].Validate());
  return e;
}

void PlanLimits::Visit(common::OptionsVisitor& v) {
  v.Field("max_extent_m", &max_extent_m, "|x| and |y| of every corridor point, m, [1, 1e6]");
  v.Field("max_corridor_length_m", &max_corridor_length_m, "summed centre-line length, m, [1, 1e6]");
  v.Field("max_points", &max_points, "corridor points over the plan, [2, 1000000]");
}

std::string PlanLimits::Validate() const {
  return common::FirstError({common::CheckRange("max_extent_m", max_extent_m, 1, 1e6),
                             common::CheckRange("max_corridor_length_m", max_corridor_length_m, 1, 1e6),
                             common::CheckRange("max_points", max_points, 2, 1000000)});
}

namespace {

// "" when the corridors stay within `limits` (points already finite), else the message.
std::string CheckPlanLimits(const Plan& plan, const PlanLimits& limits) {
  size_t points = 0;
  double length = 0;
  for (size_t i = 0; i < plan.corridors.size(); ++i) {
    const PlanCorridor& c = plan.corridors[i];
    const std::string key = Item("corridors", i) + ".points";
    points += c.points.size();
    if (points > static_cast<size_t>(limits.max_points)) {
      return key + " = <list>: more than " + std::to_string(limits.max_points) + " points in the plan (max_points)";
    }
    for (size_t k = 0; k < c.points.size(); ++k) {
      for (const double x : c.points[k]) {
        if (std::abs(x) > limits.max_extent_m) {
          return key + " = " + common::FormatShortest(x) + ": point " + std::to_string(k) + " is beyond the world extent (|x|, |y| <= " +
                 common::FormatShortest(limits.max_extent_m) + " m, max_extent_m)";
        }
      }
      const size_t next = k + 1 < c.points.size() ? k + 1 : (c.closed ? 0 : k);
      length += std::hypot(c.points[next][0] - c.points[k][0], c.points[next][1] - c.points[k][1]);
    }
    if (length > limits.max_corridor_length_m) {
      return key + " = <list>: the corridors' centre lines exceed " + common::FormatShortest(limits.max_corridor_length_m) +
             " m in all (max_corridor_length_m)";
    }
  }
  return "";
}

}  // namespace

Plan PlanFromYaml(YAML::Node root, const std::string& source, const PlanLimits& limits) {
  common::ThrowIfInvalid(limits.Validate(), "<plan limits>", "");
  if (!root.IsMap()) {
    // Before anything indexes it: yaml-cpp's operator[] throws on a scalar and turns a list
    // into a mapping {0: ...}.
    const std::string value = root.IsScalar() ? root.Scalar() : root.IsSequence() ? "<list>" : "<empty>";
    throw common::InputError(root.IsDefined() && !root.IsNull() ? common::YamlWhere(source, root) : source, "", value,
                             "a floor plan is a YAML mapping (name, corridors, materials, ...)");
  }
  Plan plan;
  plan.source = source;
  HexColoursToLists(root, source);  // in place: a clone would lose the lines
  common::ApplyYaml(root, source, "", [&plan](common::OptionsVisitor& v) { plan.Visit(v); }, {"materials"}, &plan.lines);
  // materials: a mapping, each entry through the visitor under "materials.NAME".
  const YAML::Node materials = root["materials"];
  if (materials && !materials.IsNull() && !materials.IsMap()) {
    throw common::InputError(common::YamlWhere(source, materials), "materials", "",
                             "expected a mapping of name: {kind, color, tile}");
  }
  if (materials && materials.IsMap()) {
    for (const auto& kv : materials) {
      PlanMaterial m;
      m.name = kv.first.Scalar();
      const std::string key = "materials." + m.name;
      plan.lines[key] = kv.first.Mark().line + 1;
      common::ApplyYaml(kv.second, source, key, [&m](common::OptionsVisitor& v) { m.Visit(v); }, {}, &plan.lines);
      plan.materials.push_back(m);
    }
  }
  // Required keys, then the ranges.
  common::RequireKeys(plan.lines, source, "", {"name", "corridors"});
  if (plan.corridors.empty()) {
    throw common::InputError(common::YamlWhere(source, root["corridors"]), "corridors", "", "expected a non-empty list");
  }
  for (size_t i = 0; i < plan.corridors.size(); ++i) {
    common::RequireKeys(plan.lines, source, Item("corridors", i), {"name", "points", "left", "right", "floor", "ceiling"});
  }
  for (size_t i = 0; i < plan.doors.size(); ++i) {
    common::RequireKeys(plan.lines, source, Item("doors", i), {"corridor", "side", "at", "number"});
  }
  for (size_t i = 0; i < plan.props.size(); ++i) {
    const std::string item = Item("props", i);
    if (plan.props[i].kind == PlanProp::Kind::kFireDoor) {
      // It spans the corridor, wall to wall: a side would mean nothing.
      common::RequireKeys(plan.lines, source, item, {"kind", "corridor", "at"});
      if (plan.lines.count(item + ".side"))
        throw common::InputError(source + ":" + std::to_string(plan.lines.at(item + ".side")), item + ".side",
                                 WallSideNames()[static_cast<size_t>(plan.props[i].side)],
                                 "a fire door spans both walls (leave side out)");
    } else {
      common::RequireKeys(plan.lines, source, item, {"kind", "corridor", "side", "at"});
    }
    if (plan.props[i].kind == PlanProp::Kind::kModel)
      common::RequireKeys(plan.lines, source, Item("props", i), {"catalog", "model"});
  }
  // Dressing: the plan's, and each corridor's overrides applied over a copy of it.
  plan.dressed = plan.lines.count("dressing") > 0;
  for (size_t i = 0; i < plan.corridors.size(); ++i) {
    const std::string key = Item("corridors", i) + ".dressing";
    PlanCorridor& c = plan.corridors[i];
    c.dressing = plan.dressing;
    if (!plan.lines.count(key)) continue;
    if (!plan.dressed) {
      throw common::InputError(source + ":" + std::to_string(plan.lines.at(key)), key, "",
                               "a corridor's dressing overrides the plan's: add a plan-level dressing: section");
    }
    const YAML::Node node = root["corridors"][i]["dressing"];
    common::ApplyYaml(node, source, key, [&c](common::OptionsVisitor& v) { c.dressing.Visit(v); }, {}, &plan.lines);
  }
  common::ThrowIfInvalid(plan.Validate(), source, "", &plan.lines);
  common::ThrowIfInvalid(CheckPlanLimits(plan, limits), source, "", &plan.lines);
  return plan;
}

Plan ParsePlan(const std::string& yaml_text, const std::string& source, const PlanLimits& limits) {
  return PlanFromYaml(common::ParseYaml(yaml_text, source), source, limits);
}

Plan LoadPlan(const std::string& plan_path, const PlanLimits& limits) {
  return PlanFromYaml(common::ReadYamlFile(plan_path), plan_path, limits);
}

namespace {


using namespace internal;  // Builder, geometry helpers, segments (builder.h)

class PlanBuilder {
 public:
  explicit PlanBuilder(const Plan& plan) : plan_(plan) {
    b_.plan = &plan;
    b_.source = plan.source;
  }

  World Build() {
    // The mesh list never moves while the world is built (internal::PushBuildMesh); shrunk at
    // the end.
    b_.world.meshes.reserve(internal::kMaxBuildMeshes);
    b_.world.name = plan_.name;
    b_.seed = static_cast<uint64_t>(plan_.seed);
    b_.world.ambient = static_cast<float>(plan_.ambient);
    place_spacing_ = static_cast<float>(plan_.place_spacing);
    ReadMaterials();
    ReadCorridors();
    if (plan_.dressed) dresser_ = std::make_unique<internal::Dresser>(plan_, &b_, &segs_, &corridors_);
    ReadDoors();
    BuildWalls();
    BuildFloorsCeilingsLights();
    ReadProps();
    if (dresser_) dresser_->Finish();
    BuildPlaces();
    // An undressed plan's meshes carry the classes the loader infers, so they are not
    // written (the worlds built before surface classes keep their bytes).
    if (!plan_.dressed)
      for (Mesh& m : b_.world.meshes) m.surface = InferSurfaceClass(m, b_.world.materials);
    b_.world.meshes.shrink_to_fit();
    return std::move(b_.world);
  }


 private:
  // A build error: "key = value: problem" at the line of `key` in the plan.
  [[noreturn]] void Bad(const std::string& key, const std::string& value, const std::string& problem) const {
    common::ThrowIfInvalid(key + " = " + value + ": " + problem, plan_.source, "", &plan_.lines);
    throw common::InputError(plan_.source, key, value, problem);  // not reached
  }

  const Plan& plan_;
  Builder b_;
  internal::FurnitureLibrary furniture_;  // catalogs opened on first use
  std::map<std::string, std::pair<std::string, cv::Vec3f>> mat_defs_;  // name -> kind, colour
  std::map<std::string, float> mat_tile_;
  std::vector<Corridor> corridors_;
  std::vector<Segment> segs_;
  std::map<std::pair<int, int>, std::vector<Opening>> openings_;  // (segment, side)
  float place_spacing_ = 1.0f;
  std::unique_ptr<internal::Dresser> dresser_;  // plans with `dressing:` only

  bool Dressed(int corridor) const { return dresser_ && dresser_->Dressed(corridor); }
  // Identifies a wall line for the dressing's seeded draws: side 0, 1 or an end cap 2, 3.
  static uint64_t LineId(size_t seg, int side) { return static_cast<uint64_t>(seg) * 4 + static_cast<uint64_t>(side); }

  // Plan materials: kind (smooth, cinder_block, floor_tile, ceiling_tile, carpet) + colour.
  void ReadMaterials() {
    for (const PlanMaterial& m : plan_.materials) {
      const std::string kind = PlanMaterial::KindNames()[static_cast<size_t>(m.kind)];
      mat_defs_[m.name] = {kind, ColourOr(m.color, {0.8f, 0.8f, 0.8f})};
      const double def_tile = kind == "cinder_block" ? 0.8 : (kind == "smooth" || kind == "carpet") ? 1.0 : 1.2;
      mat_tile_[m.name] = static_cast<float>(m.tile == 0 ? def_tile : m.tile);
    }
  }

  int SurfaceMaterial(const std::string& name, const std::string& field) {
    auto it = mat_defs_.find(name);
    if (it == mat_defs_.end()) Bad(field, name, "unknown material");
    const auto& [kind, color] = it->second;
    const int size = kind == "smooth" ? 128 : 256;
    return b_.Material(name, internal::WallTexture(kind, color, internal::Fnv1a(name, b_.seed), size),
                       Lin(color), 0.0f);
  }

  void ReadCorridors() {
    for (size_t i = 0; i < plan_.corridors.size(); ++i) {
      const PlanCorridor& c = plan_.corridors[i];
      const std::string f = Item("corridors", i);
      Corridor cor;
      cor.name = c.name;
      cor.width = static_cast<float>(c.width);
      cor.height = static_cast<float>(c.height);
      cor.light_spacing = static_cast<float>(c.light_spacing);
      if (plan_.dressed && c.dressing.enabled) {
        // Dressed: the dresser makes its own materials from these names.
        for (const auto& [name, key] : {std::pair{c.left, ".left"}, {c.right, ".right"}, {c.floor, ".floor"}, {c.ceiling, ".ceiling"}})
          if (!mat_defs_.count(name)) Bad(f + key, name, "unknown material");
        cor.wall_mat[0] = cor.wall_mat[1] = cor.floor_mat = cor.ceiling_mat = -1;
      } else {
        cor.wall_mat[0] = SurfaceMaterial(c.left, f + ".left");
        cor.wall_mat[1] = SurfaceMaterial(c.right, f + ".right");
        cor.floor_mat = SurfaceMaterial(c.floor, f + ".floor");
        cor.ceiling_mat = SurfaceMaterial(c.ceiling, f + ".ceiling");
      }
      const bool closed = c.closed;
      std::vector<glm::vec2> p;
      for (const std::vector<double>& q : c.points) p.emplace_back(q[0], q[1]);  // [x, y] (validated)
      if (closed) p.push_back(p.front());
      const int ci = static_cast<int>(corridors_.size());
      for (size_t k = 0; k + 1 < p.size(); ++k) {
        Segment s;
        s.corridor = ci;
        s.a = p[k];
        s.b = p[k + 1];
        s.len = glm::length(s.b - s.a);  // >= 0.1 m (validated)
        s.d = (s.b - s.a) / s.len;
        s.left = {-s.d.y, s.d.x};
        s.width = cor.width;
        s.height = cor.height;
        s.s0 = cor.length;
        s.cap_start = !closed && k == 0;
        s.cap_end = !closed && k + 2 == p.size();
        cor.length += s.len;
        cor.segments.push_back(static_cast<int>(segs_.size()));
        segs_.push_back(s);
      }
      corridors_.push_back(cor);
    }
  }

  int CorridorIndex(const std::string& name, const std::string& field) const {
    for (size_t i = 0; i < corridors_.size(); ++i)
      if (corridors_[i].name == name) return static_cast<int>(i);
    Bad(field, name, "unknown corridor");
  }

  Anchor AnchorAt(int ci, float at, const std::string& field) const {
    const Corridor& c = corridors_[ci];
    if (at < 0.0f || at > c.length)
      Bad(field, common::FormatShortest(at), "outside the corridor [0, " + common::FormatShortest(c.length) + "] m");
    for (int si : c.segments) {
      const Segment& s = segs_[si];
      if (at <= s.s0 + s.len + 1e-6f) return {si, s.a + s.d * (at - s.s0), at - s.s0};
    }
    const Segment& s = segs_[c.segments.back()];
    return {c.segments.back(), s.b, s.len};
  }

  WallLine Line(const Segment& s, int side) const { return WallLineOf(s, side); }

  // The pieces 0..length of segment `si`'s wall line `wl` that lie outside every other
  // segment's free space (what BuildWalls builds; junctions cut the rest away).
  std::vector<std::pair<float, float>> KeptPieces(int si, const WallLine& wl) const {
    std::vector<std::pair<float, float>> keep{{0.0f, wl.length}};
    for (size_t sj = 0; sj < segs_.size(); ++sj) {
      if (static_cast<int>(sj) == si) continue;
      if (auto iv = InsideInterval(segs_[sj], wl.o, wl.e, 1e-4f)) Subtract(keep, iv->first, iv->second);
    }
    return keep;
  }

  // Doors: openings in walls, leaves hinged in them, frames, closets behind, plates.
  void ReadDoors() {
    for (size_t i = 0; i < plan_.doors.size(); ++i) {
      const PlanDoor& d = plan_.doors[i];
      const std::string f = Item("doors", i);
      const int ci = CorridorIndex(d.corridor, f + ".corridor");
      const int side = d.side == WallSide::kLeft ? 0 : 1;
      const float at0 = static_cast<float>(d.at);
      const float spacing = static_cast<float>(d.spacing);
      const cv::Vec3f color = ColourOr(d.color, {0.55f, 0.38f, 0.22f});
      const cv::Vec3f plate = ColourOr(d.plate_color, {0.15f, 0.22f, 0.35f});
      for (int k = 0; k < d.count; ++k) {
        // A row's numbers count on from the first (an integer when count > 1, validated).
        const std::string number = d.count > 1 ? std::to_string(std::stoi(d.number) + k * d.number_step) : d.number;
        AddDoor(ci, side, at0 + k * spacing, number, k == 0 ? d.name : "", d.state, color, plate,
                d.hinge == PlanDoor::Hinge::kEnd, f);
      }
    }
  }

  void AddDoor(int ci, int side, float at, const std::string& number, const std::string& name,
               DoorState state, const cv::Vec3f& color, const cv::Vec3f& plate_rgb,
               bool hinge_end, const std::string& f) {
    constexpr float kW = 0.9f, kH = 2.1f, kFrame = 0.06f;  // door 0.9 m x 2.1 m
    const Anchor an = AnchorAt(ci, at, f + ".at");
    const Segment& s = segs_[an.seg];
    const WallLine wl = Line(s, side);
    const float tc = an.t_local + s.width * 0.5f;  // wall-line parameter of the door centre
    if (tc - kW / 2 - kFrame < 0 || tc + kW / 2 + kFrame > wl.length)
      Bad(f + ".at", common::FormatShortest(at), "the door does not fit on its wall segment");
    openings_[{an.seg, side}].push_back({tc - kW / 2, tc + kW / 2, kH});

    // Door record and hinged leaf (modelled closed). Leaf frame M: x along the wall
    // from hinge to latch, z up, y = z × x; the room lies on the side -n.
    const int door_index = static_cast<int>(b_.world.doors.size());
    Door door;
    door.id = "door " + number;
    door.room_number = number;
    door.state = state;
    const glm::vec2 start = wl.o + wl.e * (tc - kW / 2), end = wl.o + wl.e * (tc + kW / 2);
    const glm::vec2 hinge2 = hinge_end ? end : start;
    const glm::vec2 x2 = hinge_end ? -wl.e : wl.e;
    const glm::vec3 xM(x2, 0.0f), zM(0, 0, 1), yM = glm::cross(zM, xM);
    const float sgn = glm::dot(glm::vec2(yM), -wl.n) > 0 ? 1.0f : -1.0f;  // +y is room side?
    door.hinge_W = glm::vec3(hinge2, 0.0f);
    door.open_sign = sgn;
    b_.world.doors.push_back(door);
    glm::mat4 X_WM(1.0f);
    X_WM[0] = glm::vec4(xM, 0);
    X_WM[1] = glm::vec4(yM, 0);
    X_WM[2] = glm::vec4(zM, 0);
    X_WM[3] = glm::vec4(door.hinge_W, 1);
    const bool dressed = Dressed(ci);
    internal::DoorSite site;
    if (dressed) {
      site.corridor = ci, site.seg = an.seg, site.side = side, site.door = door_index, site.wl = wl;
      site.t0 = tc - kW / 2, site.t1 = tc + kW / 2, site.height = kH, site.hinge_end = hinge_end;
      site.X_WM = X_WM, site.sgn = sgn, site.color = color;
      dresser_->DoorLeaf(site, kW, kH);
      dresser_->AddDoorSite(site);
    } else {
      const std::string key = cv::format("door_leaf_%02x%02x%02x", int(color[0] * 255),
                                         int(color[1] * 255), int(color[2] * 255));
      const int leaf_mat = b_.Material(
          key, internal::DoorLeafTexture(color, internal::Fnv1a(key, b_.seed), 64, 150), Lin(color), 0);
      const int handle_mat = b_.Material("door_handle", {}, {0.75f, 0.75f, 0.72f}, 0);
      Mesh leaf;
      leaf.name = "door leaf " + number;
      leaf.material = leaf_mat;
      leaf.door = door_index;
      leaf.X_WM = X_WM;
      AddBox(leaf, glm::vec3(kW / 2, sgn * 0.03f, kH / 2 - 0.005f), {1, 0, 0}, {0, 1, 0}, {0, 0, 1},
             glm::vec3(kW / 2 - 0.005f, 0.02f, kH / 2 - 0.01f));
      Mesh handle;
      handle.name = "door handle " + number;
      handle.material = handle_mat;
      handle.door = door_index;
      handle.collides = false;
      handle.X_WM = X_WM;
      AddBox(handle, glm::vec3(kW - 0.1f, sgn * 0.03f, 1.0f), {1, 0, 0}, {0, 1, 0}, {0, 0, 1},
             glm::vec3(0.06f, 0.05f, 0.015f));
      internal::PushBuildMesh(&b_.world, std::move(leaf), plan_.source);
      internal::PushBuildMesh(&b_.world, std::move(handle), plan_.source);
    }

    // Frame trim around the opening, slightly proud of the wall.
    const int frame_mat = b_.Material("door_frame", {}, {0.35f, 0.33f, 0.3f}, 0);
    Mesh& fm = b_.MeshFor(frame_mat, 0, false, -1, "", SurfaceClass::kDoor);
    AddPanel(fm, start - wl.e * kFrame, wl.e, kFrame, 0, kH + kFrame, wl.n, 0.004f);
    AddPanel(fm, end, wl.e, kFrame, 0, kH + kFrame, wl.n, 0.004f);
    AddPanel(fm, start, wl.e, kW, kH, kH + kFrame, wl.n, 0.004f);

    // A closet behind the door, so an open door shows a dim room.
    const int room_mat = dressed ? dresser_->RoomMaterial(site) : b_.Material("room_interior", {}, {0.45f, 0.42f, 0.38f}, 0);
    Mesh& rm = b_.MeshFor(room_mat, 0, true, -1, "", SurfaceClass::kOther);
    const float depth = 1.5f, wide = 0.2f, top = kH + 0.05f;
    const glm::vec2 r = -wl.n;  // into the room
    const glm::vec2 c0 = start - wl.e * wide, c1 = end + wl.e * wide;
    const glm::vec3 z(0, 0, 1);
    auto v3 = [](glm::vec2 p, float zz) { return glm::vec3(p, zz); };
    AddQuad(rm, v3(c0 + r * depth, top), v3(c1 + r * depth, top), v3(c0 + r * depth, 0),
            v3(c1 + r * depth, 0), glm::vec3(wl.n, 0), {0, 0}, {1, 0}, {0, 1}, {1, 1});
    AddQuad(rm, v3(c0, top), v3(c0 + r * depth, top), v3(c0, 0), v3(c0 + r * depth, 0),
            glm::vec3(wl.e, 0), {0, 0}, {1, 0}, {0, 1}, {1, 1});
    AddQuad(rm, v3(c1, top), v3(c1 + r * depth, top), v3(c1, 0), v3(c1 + r * depth, 0),
            glm::vec3(-wl.e, 0), {0, 0}, {1, 0}, {0, 1}, {1, 1});
    AddQuad(rm, v3(c0, 0.001f), v3(c1, 0.001f), v3(c0 + r * depth, 0.001f), v3(c1 + r * depth, 0.001f), z,
            {0, 0}, {1, 0}, {0, 1}, {1, 1});
    AddQuad(rm, v3(c0, top), v3(c1, top), v3(c0 + r * depth, top), v3(c1 + r * depth, top), -z,
            {0, 0}, {1, 0}, {0, 1}, {1, 1});
    if (dressed) dresser_->RoomLight(site, c0, c1, r, depth, top);

    // Room-number plate on the latch side at 1.6 m (0.15 m x 0.12 m), optional name
    // plate below it (0.25 m x 0.06 m).
    const glm::vec2 latch_dir = hinge_end ? -wl.e : wl.e;
    const glm::vec2 latch = hinge_end ? start : end;
    const glm::vec2 plate_c = latch + latch_dir * (kFrame + 0.15f);
    AddWallProp("room_plate", "room plate " + number, number, plate_c, wl.e, wl.n, 1.6f,
                {0.15f, 0.12f}, internal::RoomPlateTexture(number, plate_rgb, 300, 240), 0.0f, 0.006f);
    if (!name.empty())
      AddWallProp("name_plate", "name plate " + number, name, plate_c, wl.e, wl.n, 1.46f,
                  {0.25f, 0.06f}, internal::NamePlateTexture(name, {0.92f, 0.9f, 0.85f}, 500, 120),
                  0.0f, 0.006f);
    if (dressed) {
      const float tp = glm::dot(plate_c - wl.o, wl.e);
      dresser_->Occupy(an.seg, side, tp - 0.125f, tp + 0.125f, name.empty() ? 1.54f : 1.43f, 1.66f, "room_plate");
    }
  }

  // A flat labelled prop on a wall, centred at 2-D point c, height z (centre).
  int AddWallProp(const std::string& kind, const std::string& name, const std::string& text,
                  glm::vec2 c, glm::vec2 e, glm::vec2 n, float z, glm::vec2 size, cv::Mat texture,
                  float emissive, float offset, const char* ext = ".png") {
    const int label = static_cast<int>(b_.world.truth.props.size()) + 1;
    const std::string mat_name = cv::format("prop_%03d_", label) + kind;
    const int mat = b_.Material(mat_name, std::move(texture), {1, 1, 1}, emissive, ext);
    Mesh& m = b_.MeshFor(mat, label, false, -1, name);
    // Texture upright and unmirrored: u runs to the right of a viewer facing the wall.
    const glm::vec2 right = glm::vec2(glm::cross(glm::vec3(-n, 0.0f), glm::vec3(0, 0, 1)));
    (void)e;
    AddPanel(m, c - right * (size.x / 2), right, size.x, z - size.y / 2, z + size.y / 2, n, offset);
    Prop p;
    p.label = label;
    p.name = name;
    p.kind = kind;
    p.p_W = glm::vec3(c + n * offset, z);
    p.yaw = std::atan2(n.y, n.x);
    p.size = size;
    p.text = text;
    b_.world.truth.props.push_back(p);
    return label;
  }

  // Walls: every segment side clipped against all other segments' free space, with
  // door openings cut out and lintels above them; end caps for open polylines.
  void BuildWalls() {
    for (size_t si = 0; si < segs_.size(); ++si) {
      const Segment& s = segs_[si];
      const Corridor& c = corridors_[s.corridor];
      for (int side = 0; side < 2; ++side) {
        const WallLine wl = Line(s, side);
        const std::vector<std::pair<float, float>> keep = KeptPieces(static_cast<int>(si), wl);
        auto& ops = openings_[{static_cast<int>(si), side}];
        std::vector<std::pair<float, float>> full = keep;
        for (const auto& o : ops) Subtract(full, o.t0, o.t1);
        if (Dressed(s.corridor)) {
          // Dressed: the material's elements, then per kept piece its base, trim, guards (an
          // end strictly inside the line is where another corridor's space cut it: convex).
          const PlanCorridor& pc = plan_.corridors[static_cast<size_t>(s.corridor)];
          const std::string& mat = side == 0 ? pc.left : pc.right;
          const uint64_t line = LineId(si, side);
          for (auto [t0, t1] : full) dresser_->WallRect(line, wl, t0, t1, 0.0f, s.height, s.height, mat);
          for (const auto& o : ops) dresser_->WallRect(line, wl, o.t0, o.t1, o.height, s.height, s.height, mat);
          for (auto [t0, t1] : keep) {
            std::vector<Opening> in;
            for (const auto& o : ops)
              if (o.t0 >= t0 && o.t1 <= t1) in.push_back(o);
            dresser_->WallPiece(s.corridor, static_cast<int>(si), side, line, wl, t0, t1, t0 > 1e-4f,
                                t1 < wl.length - 1e-4f, s.height, in, mat);
          }
        } else {
          const float tile = mat_tile_[b_.world.materials[c.wall_mat[side]].name];
          Mesh& m = b_.MeshFor(c.wall_mat[side], 0, true, -1, "", SurfaceClass::kWall);
          for (auto [t0, t1] : full) WallQuad(m, wl, t0, t1, 0.0f, s.height, tile);
          for (const auto& o : ops) WallQuad(m, wl, o.t0, o.t1, o.height, s.height, tile);
        }
        for (auto [t0, t1] : keep)
          b_.walls2d.emplace_back(wl.o + wl.e * t0, wl.o + wl.e * t1);
      }
      // End caps across open ends, dropped where they lie in another corridor.
      for (int end = 0; end < 2; ++end) {
        if ((end == 0 && !s.cap_start) || (end == 1 && !s.cap_end)) continue;
        const float h = s.width * 0.5f;
        const glm::vec2 mid = end == 0 ? s.a - s.d * h : s.b + s.d * h;
        const glm::vec2 o = mid + (end == 0 ? s.left : -s.left) * h;
        const glm::vec2 e = end == 0 ? -s.left : s.left;
        const glm::vec2 n = end == 0 ? s.d : -s.d;
        std::vector<std::pair<float, float>> keep{{0.0f, s.width}};
        for (size_t sj = 0; sj < segs_.size(); ++sj) {
          if (sj == si) continue;
          if (auto iv = InsideInterval(segs_[sj], o, e, -1e-3f)) Subtract(keep, iv->first, iv->second);
        }
        WallLine wl{o, e, n, s.width};
        for (auto [t0, t1] : keep) {
          if (Dressed(s.corridor)) {
            const std::string& mat = plan_.corridors[static_cast<size_t>(s.corridor)].left;
            const uint64_t line = LineId(si, 2 + end);
            dresser_->WallRect(line, wl, t0, t1, 0.0f, s.height, s.height, mat);
            dresser_->WallPiece(s.corridor, static_cast<int>(si), 2 + end, line, wl, t0, t1, false, false, s.height, {}, mat);
          } else {
            const int mat = c.wall_mat[0];
            WallQuad(b_.MeshFor(mat, 0, true, -1, "", SurfaceClass::kWall), wl, t0, t1, 0.0f, s.height,
                     mat_tile_[b_.world.materials[mat].name]);
          }
          b_.walls2d.emplace_back(o + e * t0, o + e * t1);
        }
      }
    }
  }

  // A wall rectangle between wall-line parameters t0..t1 and heights z0..z1, with
  // world-continuous texture coordinates.
  static void WallQuad(Mesh& m, const WallLine& wl, float t0, float t1, float z0, float z1,
                       float tile) {
    if (t1 - t0 < 1e-4f || z1 - z0 < 1e-4f) return;
    const glm::vec3 a(wl.o + wl.e * t0, 0.0f), b(wl.o + wl.e * t1, 0.0f);
    const float u0 = (glm::dot(wl.o, wl.e) + t0) / tile, u1 = (glm::dot(wl.o, wl.e) + t1) / tile;
    AddQuad(m, a + glm::vec3(0, 0, z1), b + glm::vec3(0, 0, z1), a + glm::vec3(0, 0, z0),
            b + glm::vec3(0, 0, z0), glm::vec3(wl.n, 0.0f), {u0, -z1 / tile}, {u1, -z1 / tile},
            {u0, -z0 / tile}, {u1, -z0 / tile});
  }

  // Floors and ceilings per segment rectangle; ceiling lights along the centre line.
  void BuildFloorsCeilingsLights() {
    // (made first, as it always was, unless the plan is dressed)
    int light_mat = plan_.dressed ? -1 : b_.Material("ceiling_light", {}, {1.0f, 0.98f, 0.92f}, 1.0f);
    for (size_t si = 0; si < segs_.size(); ++si) {
      const Segment& s = segs_[si];
      const Corridor& c = corridors_[s.corridor];
      if (Dressed(s.corridor)) {
        // Dressed: tiles, the drop ceiling and its troffers; a plain ceiling keeps the panels.
        dresser_->FloorAndCeiling(static_cast<int>(si));
        const std::string& ceiling = plan_.corridors[static_cast<size_t>(s.corridor)].ceiling;
        if (mat_defs_.at(ceiling).first == "ceiling_tile") continue;
      } else {
        BuildFloorCeiling(s, c);
      }
      if (light_mat < 0) light_mat = b_.Material("ceiling_light", {}, {1.0f, 0.98f, 0.92f}, 1.0f);
      // Lights: 1.2 m x 0.3 m panels, skipped where another light is within 1 m.
      for (float t = c.light_spacing * 0.5f; t < s.len; t += c.light_spacing) {
        const glm::vec2 p = s.a + s.d * t;
        bool near = false;
        for (const auto& l : b_.world.lights) near |= glm::length(glm::vec2(l.p_W) - p) < 1.0f;
        if (near) continue;
        Light l;
        l.p_W = glm::vec3(p, s.height - 0.1f);
        l.intensity = 0.55f;
        b_.world.lights.push_back(l);
        Mesh& lm = b_.MeshFor(light_mat, 0, false, -1, "", SurfaceClass::kFixture);
        const glm::vec3 a(p - s.d * 0.6f, s.height - 0.01f), e(s.d * 1.2f, 0), w(s.left * 0.3f, 0);
        AddQuad(lm, a + w * 0.5f, a + e + w * 0.5f, a - w * 0.5f, a + e - w * 0.5f, {0, 0, -1},
                {0, 0}, {1, 0}, {0, 1}, {1, 1});
      }
    }
  }

  // The undressed floor and ceiling of a segment: one quad each over its rectangle.
  void BuildFloorCeiling(const Segment& s, const Corridor& c) {
      const float h = s.width * 0.5f;
      const glm::vec2 p0 = s.a - s.d * h + s.left * h, p1 = s.b + s.d * h + s.left * h;
      const glm::vec2 p2 = s.a - s.d * h - s.left * h, p3 = s.b + s.d * h - s.left * h;
      const float dz = 0.0004f * static_cast<float>(s.corridor);  // no z-fighting at junctions
      auto uv = [](glm::vec2 p, float tile) { return glm::vec2(p.x / tile, -p.y / tile); };
      const float tf = mat_tile_[b_.world.materials[c.floor_mat].name];
      const float tc = mat_tile_[b_.world.materials[c.ceiling_mat].name];
      AddQuad(b_.MeshFor(c.floor_mat, 0, true, -1, "", SurfaceClass::kFloor), glm::vec3(p0, dz), glm::vec3(p1, dz), glm::vec3(p2, dz),
              glm::vec3(p3, dz), {0, 0, 1}, uv(p0, tf), uv(p1, tf), uv(p2, tf), uv(p3, tf));
      const float zc = s.height - dz;
      AddQuad(b_.MeshFor(c.ceiling_mat, 0, false, -1, "", SurfaceClass::kCeiling), glm::vec3(p0, zc), glm::vec3(p1, zc),
              glm::vec3(p2, zc), glm::vec3(p3, zc), {0, 0, -1}, uv(p0, tc), uv(p1, tc), uv(p2, tc),
              uv(p3, tc));
  }

  // Props: kind, corridor, side, at (m along the corridor), optional z (centre
  // height), size, name, title/text.
  void ReadProps() {
    int logo_counter = 0;
    for (size_t i = 0; i < plan_.props.size(); ++i) {
      const PlanProp& p = plan_.props[i];
      const std::string f = Item("props", i);
      const std::string kind = PlanProp::KindNames()[static_cast<size_t>(p.kind)];
      const int ci = CorridorIndex(p.corridor, f + ".corridor");
      const int side = p.side == WallSide::kLeft ? 0 : 1;
      const float at = static_cast<float>(p.at);
      const Anchor an = AnchorAt(ci, at, f + ".at");
      const Segment& s = segs_[an.seg];
      const WallLine wl = Line(s, side);
      const glm::vec2 c = wl.o + wl.e * (an.t_local + s.width * 0.5f);
      const std::string name = p.name.empty() ? kind + " " + std::to_string(i) : p.name;
      const std::string& title = p.title;
      const std::string& text = p.text;
      const uint64_t pseed = internal::Fnv1a(name, b_.seed);
      if (kind == "fire_door") {  // spans the corridor: its own wall space on both sides
        AddFireDoor(p, f, name, ci, an);
        continue;
      }
      // Flat props: the kind's centre height and size unless the plan gives them.
      auto zsize = [&](float z, float w, float h) {
        if (p.z != -1 && p.z > s.height) Bad(f + ".z", common::FormatShortest(p.z), "above the corridor's ceiling");
        return std::make_tuple(p.z == -1 ? z : static_cast<float>(p.z), p.width == 0 ? w : static_cast<float>(p.width),
                               p.height == 0 ? h : static_cast<float>(p.height));
      };
      if (kind == "poster") {
        auto [z, w, h] = zsize(1.6f, 0.6f, 0.9f);
        const int logo = logo_counter++;
        if (!p.photo.empty() || !p.font.empty() || p.text_source != PlanProp::TextSource::kPlan) {
          AddPhotoPoster(p, f, name, c, wl, z, {w, h}, logo, pseed);
        } else {
          AddWallProp(kind, name, title, c, wl.e, wl.n, z, {w, h},
                      internal::PosterTexture(title, text, logo, pseed, 300, 450), 0, 0.005f);
        }
      } else if (kind == "model") {
        AddModel(p, f, i, c, wl.n, s);
      } else if (kind == "bulletin_board" && p.flyers > 0) {
        auto [z, w, h] = zsize(1.5f, 1.2f, 0.9f);
        AddFlyerBoard(p, f, name, c, wl, z, {w, h}, pseed);
      } else if (kind == "logo") {
        auto [z, w, h] = zsize(1.8f, 0.5f, 0.5f);
        AddWallProp(kind, name, title, c, wl.e, wl.n, z, {w, h},
                    internal::LogoTexture(title, logo_counter++, pseed, 256), 0, 0.005f);
      } else if (kind == "bulletin_board") {
        auto [z, w, h] = zsize(1.5f, 1.2f, 0.9f);
        AddWallProp(kind, name, title, c, wl.e, wl.n, z, {w, h},
                    internal::BulletinTexture(pseed, 360, 270), 0, 0.02f);
      } else if (kind == "exit_sign") {
        auto [z, w, h] = zsize(2.35f, 0.32f, 0.2f);
        AddWallProp(kind, name, "EXIT", c, wl.e, wl.n, z, {w, h}, internal::ExitSignTexture(320, 200),
                    0.8f, 0.03f);
      } else if (kind == "sign") {
        auto [z, w, h] = zsize(1.9f, 0.6f, 0.15f);
        AddWallProp(kind, name, title, c, wl.e, wl.n, z, {w, h},
                    internal::SignTexture(title, ColourOr(p.color, {0.1f, 0.3f, 0.15f}),
                                          {1, 1, 1}, 480, 120),
                    0, 0.005f);
      } else if (kind == "elevator_door") {
        auto [z, w, h] = zsize(1.05f, 1.1f, 2.1f);
        AddWallProp(kind, name, title, c, wl.e, wl.n, z, {w, h},
                    internal::ElevatorTexture(ColourOr(p.color, {0.72f, 0.73f, 0.75f}), pseed, 128, 256),
                    0, 0.01f);
      } else {  // emergency_light, fire_extinguisher, water_fountain
        AddSolidProp(kind, name, c, wl.e, wl.n);
      }
      // Its wall space, which the dressing's fixtures keep clear of.
      if (Dressed(ci)) {
        const Prop& pr = b_.world.truth.props.back();
        const float tc = an.t_local + s.width * 0.5f;
        dresser_->Occupy(an.seg, side, tc - pr.size.x / 2, tc + pr.size.x / 2, pr.p_W.z - pr.size.y / 2,
                         pr.p_W.z + pr.size.y / 2, kind);
      }
    }
  }

  // Texture resolution of photo posters and flyer boards, px per metre: 1 px/mm on a poster;
  // 1.28 px/mm on a board so 6 mm flyer text keeps 7 px (the webcam's 1600x1200 frame sees
  // ≈ 1.2 px/mm at 1 m).
  static constexpr float kPosterPxPerM = 1000.0f, kBoardPxPerM = 1280.0f;

  // "auto" -> one of `names` drawn from `seed`; "" -> `fallback`.
  static std::string Pick(const std::string& value, const std::vector<std::string>& names, uint64_t seed,
                          const std::string& fallback) {
    if (value.empty()) return fallback;
    if (value != "auto") return value;
    return names[common::Mix(seed) % names.size()];
  }

  // The corpus a prop's text_source names (`fallback` for plan); a missing package is an
  // error at the text_source key.
  const internal::Corpus& CorpusOf(const PlanProp& p, const std::string& f, const std::string& fallback) {
    const std::string name = p.text_source == PlanProp::TextSource::kPlan
                                 ? fallback
                                 : PlanProp::TextSourceNames()[static_cast<size_t>(p.text_source)];
    try {
      return internal::LoadCorpus(name);
    } catch (const std::exception& e) {
      Bad(f + ".text_source", name, e.what());
    }
  }

  // A poster with a photograph and real text (flyers.h), its texture a JPEG.
  void AddPhotoPoster(const PlanProp& p, const std::string& f, const std::string& name, glm::vec2 c,
                      const WallLine& wl, float z, glm::vec2 size, int logo, uint64_t pseed) {
    const std::string photo = Pick(p.photo, PhotoNames(), pseed ^ 0x70686f746full, "");
    const std::string font = Pick(p.font, FontNames(), pseed ^ 0x666f6e74ull, "dejavu_sans");
    const internal::Corpus* corpus =
        p.text_source == PlanProp::TextSource::kPlan ? nullptr : &CorpusOf(p, f, "fortunes");
    const int w = std::max(64, static_cast<int>(std::lround(size.x * kPosterPxPerM)));
    const int h = std::max(64, static_cast<int>(std::lround(size.y * kPosterPxPerM)));
    const internal::PosterLayout layout = internal::MakePosterLayout(p.title, p.text, photo, font, logo, pseed, w, h, corpus);
    cv::Mat texture;
    try {
      texture = internal::DrawPoster(layout);
    } catch (const std::exception& e) {
      Bad(f + ".photo", photo, e.what());
    }
    AddWallProp("poster", name, p.title, c, wl.e, wl.n, z, size, texture, 0, 0.005f, ".jpg");
    internal::AttributePoster(layout, corpus ? corpus->name : "", name, &b_.world);
  }

  // A cork board with `flyers` overlapping flyers (flyers.h), its texture a JPEG.
  void AddFlyerBoard(const PlanProp& p, const std::string& f, const std::string& name, glm::vec2 c,
                     const WallLine& wl, float z, glm::vec2 size, uint64_t pseed) {
    const internal::Corpus& corpus = CorpusOf(p, f, "fortunes");
    const int w = std::max(64, static_cast<int>(std::lround(size.x * kBoardPxPerM)));
    const int h = std::max(64, static_cast<int>(std::lround(size.y * kBoardPxPerM)));
    const internal::BoardLayout layout = internal::MakeBoardLayout(pseed, p.flyers, w, h, kBoardPxPerM, corpus);
    cv::Mat texture;
    try {
      texture = internal::DrawBoard(layout);
    } catch (const std::exception& e) {
      Bad(f + ".flyers", std::to_string(p.flyers), e.what());
    }
    // Its ground-truth text: the title, else the flyers' headlines ('|' between them).
    std::string text = p.title;
    for (const internal::FlyerLayout& flyer : layout.flyers)
      if (p.title.empty() && !flyer.headline.empty()) text += (text.empty() ? "" : "|") + flyer.headline;
    AddWallProp("bulletin_board", name, text, c, wl.e, wl.n, z, size, texture, 0, 0.02f, ".jpg");
    internal::AttributeBoard(layout, name, &b_.world);
  }

  // A furniture model (furniture.h) at point c of a wall line with inward normal n, on
  // segment s.
  void AddModel(const PlanProp& p, const std::string& f, size_t index, glm::vec2 c, glm::vec2 n, const Segment& s) {
    const std::string seed_name = p.name.empty() ? "model " + std::to_string(index) : p.name;
    const internal::Catalog* catalog = nullptr;
    const internal::CatalogModel* model = nullptr;
    common::ThrowIfInvalid(common::Prefixed(f, furniture_.Resolve(p.catalog, p.model, p.variant,
                                                                  internal::Fnv1a(seed_name, b_.seed), &catalog, &model)),
                           plan_.source, "", &plan_.lines);
    const internal::LoadedModel* geometry = nullptr;
    try {
      geometry = &furniture_.Geometry(*catalog, *model);
    } catch (const std::exception& e) {
      Bad(f + ".model", p.model, e.what());
    }
    if (p.elevation != -1 && p.elevation > s.height)
      Bad(f + ".elevation", common::FormatShortest(p.elevation), "above the corridor's ceiling");
    internal::FurniturePlacement pl;
    pl.wall_point = c;
    pl.inward = n;
    pl.offset = static_cast<float>(p.offset);
    pl.yaw = static_cast<float>(p.yaw);
    pl.scale = static_cast<float>(p.scale);
    pl.elevation = static_cast<float>(p.elevation);
    pl.prop_name = p.name.empty() ? model->name + " " + std::to_string(index) : p.name;
    const internal::PlacedFurniture placed = internal::AddFurniture(*catalog, *model, *geometry, pl, &b_.world);
    const Prop& prop = b_.world.truth.props.back();
    if (placed.reach > s.width)
      Bad(f + ".offset", common::FormatShortest(p.offset),
          "the model reaches " + common::FormatShortest(placed.reach) + " m from its wall, past the corridor's " +
              common::FormatShortest(s.width) + " m width");
    if (prop.p_W.z + prop.size.y / 2 > s.height + 1e-4f)
      Bad(f + ".scale", common::FormatShortest(p.scale),
          "the model's top (" + common::FormatShortest(prop.p_W.z + prop.size.y / 2) + " m) is above the ceiling");
  }

  // A cross-corridor fire (smoke-barrier) door: a hollow-metal frame across the corridor
  // with the barrier's partition above it to the ceiling, and a pair of leaves swung open
  // toward the corridor's end (increasing `at`) and held flat against the side walls by
  // wall-mounted electromagnetic holders. NFPA 101 7.2.1.8 lets a door in a smoke barrier
  // stand open only on such a holder, released by the fire alarm or a smoke detector; the
  // holders are what a corridor shows of it. Sizes: a 7 ft (2.13 m) opening, a 1 3/4 in
  // (45 mm) leaf, a 5 3/4 in (0.146 m) deep frame with a 2 in (0.05 m) face, a 4 x 25 in
  // (100 in^2) wired-glass lite per leaf (the traditional size limit of wired glass in
  // 90-minute doors; our reading of NFPA 80), a holder 3.5 in square standing 2.4 in off the
  // wall (the size of common surface holders) at 1.83 m, 0.1 m from the leaf's free edge
  // (our estimate of the usual mounting). The leaves, frame and pull handles carry the prop's
  // label; the holders are ground-truth fixtures ("fire_door_holder").
  void AddFireDoor(const PlanProp& p, const std::string& f, const std::string& name, int ci, const Anchor& an) {
    constexpr float kFD = 0.146f, kFace = 0.05f, kLeafT = 0.045f, kHold = 0.061f, kHoldW = 0.089f;
    const Segment& s = segs_[an.seg];
    const float H = p.height == 0 ? 2.13f : static_cast<float>(p.height);
    if (H + kFace > s.height)
      Bad(f + ".height", common::FormatShortest(H), "the opening and its frame (" + common::FormatShortest(H + kFace) +
                                                       " m) do not fit under the corridor's " +
                                                       common::FormatShortest(s.height) + " m ceiling");
    if (H < 1.98f) Bad(f + ".height", common::FormatShortest(H), "below the 6 ft 6 in (1.98 m) a door opening needs");
    const float leaf = (s.width - 2 * kFace) / 2;  // each leaf of the pair
    if (leaf > 1.22f)
      Bad(f + ".corridor", p.corridor, "the corridor (" + common::FormatShortest(s.width) +
                                           " m) is wider than a pair of 4 ft fire door leaves and their frame");
    if (leaf < 0.6f)
      Bad(f + ".corridor", p.corridor, "the corridor (" + common::FormatShortest(s.width) + " m) is too narrow for a pair of leaves");
    const float tc = an.t_local + s.width * 0.5f;  // wall-line parameter of the frame's centre
    const float hinge_t = tc + kFD / 2, free_t = hinge_t + leaf + kLeafT;
    // The wall space the open leaves cover: on the segment, clear of doors.
    for (int side = 0; side < 2; ++side) {
      const WallLine wl = Line(s, side);
      // On one kept piece of the wall (not across a junction where another corridor cut it).
      bool fits = false;
      for (auto [k0, k1] : KeptPieces(an.seg, wl)) fits |= k0 <= tc - kFD / 2 && free_t + 0.1f <= k1;
      if (!fits)
        Bad(f + ".at", common::FormatShortest(p.at),
            std::string("the open fire door does not fit on the ") + (side == 0 ? "left" : "right") +
                " wall (it would reach past the wall's end or into a junction)");
      const auto it = openings_.find({an.seg, side});
      if (it != openings_.end())
        for (const Opening& o : it->second)
          if (o.t0 - 0.06f < free_t + 0.1f && o.t1 + 0.06f > tc - kFD / 2)
            Bad(f + ".at", common::FormatShortest(p.at),
                std::string("the open fire door would cover a door on the ") + (side == 0 ? "left" : "right") + " wall");
    }
    const int label = static_cast<int>(b_.world.truth.props.size()) + 1;
    const cv::Vec3f rgb = ColourOr(p.color, {0.55f, 0.56f, 0.53f});  // factory-primed grey
    const int leaf_mat = b_.Material(cv::format("fire_door_leaf_%02x%02x%02x", int(rgb[0] * 255), int(rgb[1] * 255),
                                                int(rgb[2] * 255)), {}, Lin(rgb), 0);
    const int frame_mat = b_.Material("fire_door_frame", {}, {0.42f, 0.43f, 0.42f}, 0);
    const int steel = b_.Material("fire_door_hardware", {}, {0.7f, 0.71f, 0.72f}, 0);
    const int holder_mat = b_.Material("fire_door_holder", {}, {0.86f, 0.86f, 0.84f}, 0);
    const int glass = b_.Material("fire_door_glass", {}, {0.6f, 0.66f, 0.64f}, 0);
    b_.world.materials[glass].blend = Material::Blend::kMultiply;
    const std::string wall = plan_.corridors[static_cast<size_t>(ci)].left;
    const auto wall_it = mat_defs_.find(wall);
    const cv::Vec3f wall_rgb = wall_it == mat_defs_.end() ? cv::Vec3f(0.8f, 0.8f, 0.8f) : wall_it->second.second;
    const int transom = b_.Material("smoke_barrier_" + wall, {}, Lin(wall_rgb), 0);
    const glm::vec3 d(s.d, 0), l(s.left, 0), z(0, 0, 1);
    const glm::vec3 c(an.p, 0);  // the frame's centre on the floor
    const float hw = s.width / 2;
    // Frame: jambs against each wall, the head across, the partition above to the ceiling.
    Mesh& fm = b_.MeshFor(frame_mat, label, true, -1, name, SurfaceClass::kDoor);
    for (const float k : {1.0f, -1.0f})
      AddBox(fm, c + l * (k * (hw - kFace / 2)) + z * ((H + kFace) / 2), d, l, z, {kFD / 2, kFace / 2, (H + kFace) / 2});
    AddBox(fm, c + z * (H + kFace / 2), d, l, z, {kFD / 2, hw - kFace, kFace / 2});
    if (s.height - (H + kFace) > 1e-3f)
      AddBox(b_.MeshFor(transom, 0, false, -1, "", SurfaceClass::kWall), c + z * ((H + kFace + s.height) / 2), d, l, z,
             {kFD / 2 - 0.01f, hw - 0.001f, (s.height - H - kFace) / 2});
    // The leaves, open against the walls: boxes around the lite, glass, a pull, the holder.
    Mesh& lm = b_.MeshFor(leaf_mat, label, true, -1, name, SurfaceClass::kDoor);
    Mesh& hm = b_.MeshFor(steel, label, false, -1, name, SurfaceClass::kDoor);
    Mesh& gm = b_.MeshFor(glass, label, false, -1, name, SurfaceClass::kDoor);
    Mesh& om = b_.MeshFor(holder_mat, 0, false, -1, "", SurfaceClass::kFixture);
    const float lite_w = 0.1016f, lite_h = 0.635f, lite_sill = 1.09f;
    for (int side = 0; side < 2; ++side) {
      const glm::vec3 n = side == 0 ? -l : l;       // inward normal of this wall
      const glm::vec3 wall_pt = c + (side == 0 ? l : -l) * hw;
      auto at = [&](float along, float off, float zz) { return wall_pt + d * along + n * off + z * zz; };
      const float a0 = kFD / 2 + 0.003f, a1 = kFD / 2 + leaf;  // along, from the frame's centre
      const float y0 = kHold, y1 = kHold + kLeafT;            // off the wall
      const float la0 = a1 - 0.15f - lite_w, la1 = a1 - 0.15f;  // the lite, near the free edge
      const std::vector<std::array<float, 4>> parts = {{a0, a1, 0.0f, lite_sill}, {a0, a1, lite_sill + lite_h, H - 0.01f},
                                                       {a0, la0, lite_sill, lite_sill + lite_h},
                                                       {la1, a1, lite_sill, lite_sill + lite_h}};
      for (const auto& q : parts)
        AddBox(lm, at((q[0] + q[1]) / 2, (y0 + y1) / 2, (q[2] + q[3]) / 2), d, n, z,
               {(q[1] - q[0]) / 2, kLeafT / 2, (q[3] - q[2]) / 2});
      AddQuad(gm, at(la0, y1 - 0.02f, lite_sill + lite_h), at(la1, y1 - 0.02f, lite_sill + lite_h), at(la0, y1 - 0.02f, lite_sill),
              at(la1, y1 - 0.02f, lite_sill), n, {0, 0}, {1, 0}, {0, 1}, {1, 1});
      // A vertical pull on the corridor face near the free edge, 0.9-1.2 m.
      AddBox(hm, at(a1 - 0.07f, y1 + 0.035f, 1.05f), d, n, z, {0.0125f, 0.0125f, 0.15f});
      for (const float zz : {0.92f, 1.18f}) AddBox(hm, at(a1 - 0.07f, y1 + 0.0175f, zz), d, n, z, {0.01f, 0.0175f, 0.01f});
      // The holder on the wall behind the leaf's free edge, its armature plate on the leaf.
      const float hz = std::min(1.83f, H - 0.15f), ha = a1 - 0.1f;
      AddBox(om, at(ha, kHold / 2, hz), d, n, z, {kHoldW / 2, kHold / 2, kHoldW / 2});
      AddCylinder(hm, at(ha, kHold - 0.001f, hz - 0.035f), 0.035f, 0.07f, 12);  // (a disc seen edge-on from the corridor)
      Fixture fx;
      fx.kind = "fire_door_holder";
      fx.p_W = at(ha, kHold / 2, hz);
      fx.yaw = std::atan2(n.y, n.x);
      fx.size = {kHoldW, kHoldW, kHold};
      fx.corridor = corridors_[static_cast<size_t>(ci)].name;
      b_.world.truth.fixtures.push_back(fx);
      if (Dressed(ci)) {
        const float t0 = tc - kFD / 2 - 0.02f, t1 = free_t + 0.1f;
        dresser_->Occupy(an.seg, side, t0, t1, 0.0f, s.height, "fire_door");
      }
    }
    Prop pr;
    pr.label = label;
    pr.name = name;
    pr.kind = "fire_door";
    pr.p_W = glm::vec3(an.p, (H + kFace) / 2);
    pr.yaw = std::atan2(s.d.y, s.d.x);
    pr.size = {s.width, H + kFace};
    b_.world.truth.props.push_back(pr);
  }

  // Solid props built from boxes and cylinders, labelled as one prop.
  void AddSolidProp(const std::string& kind, const std::string& name, glm::vec2 c, glm::vec2 e,
                    glm::vec2 n) {
    const int label = static_cast<int>(b_.world.truth.props.size()) + 1;
    Prop p;
    p.label = label;
    p.name = name;
    p.kind = kind;
    p.yaw = std::atan2(n.y, n.x);
    const glm::vec3 ev(e, 0), nv(n, 0), z(0, 0, 1);
    if (kind == "fire_extinguisher") {
      // Red cylinder 0.16 m x 0.5 m on a bracket, black valve on top (centre 1.15 m).
      const int red = b_.Material("extinguisher_red", {}, {0.75f, 0.05f, 0.05f}, 0);
      const int black = b_.Material("extinguisher_black", {}, {0.08f, 0.08f, 0.08f}, 0);
      const glm::vec3 base = glm::vec3(c + n * 0.1f, 0.9f);
      AddCylinder(b_.MeshFor(red, label, true, -1, name), base, 0.08f, 0.5f, 16);
      AddBox(b_.MeshFor(black, label, true, -1, name), base + glm::vec3(0, 0, 0.55f), ev, nv, z,
             {0.03f, 0.03f, 0.05f});
      p.p_W = base + glm::vec3(0, 0, 0.3f);
      p.size = {0.16f, 0.6f};
    } else if (kind == "water_fountain") {
      // Stainless box 0.45 m wide, 0.35 m deep, basin at 0.9 m; dark basin insert.
      const int steel = b_.Material("fountain_steel", {}, {0.7f, 0.72f, 0.74f}, 0);
      const int dark = b_.Material("fountain_basin", {}, {0.25f, 0.27f, 0.3f}, 0);
      const glm::vec3 cen = glm::vec3(c + n * 0.18f, 0.75f);
      AddBox(b_.MeshFor(steel, label, true, -1, name), cen, ev, nv, z, {0.225f, 0.175f, 0.15f});
      AddQuad(b_.MeshFor(dark, label, false, -1, name),
              cen + glm::vec3(0, 0, 0.152f) - ev * 0.17f + nv * 0.12f,
              cen + glm::vec3(0, 0, 0.152f) + ev * 0.17f + nv * 0.12f,
              cen + glm::vec3(0, 0, 0.152f) - ev * 0.17f - nv * 0.12f,
              cen + glm::vec3(0, 0, 0.152f) + ev * 0.17f - nv * 0.12f, z, {0, 0}, {1, 0}, {0, 1},
              {1, 1});
      p.p_W = cen;
      p.size = {0.45f, 0.3f};
    } else {
      // Emergency light: white box 0.32 x 0.12 x 0.1 m at 2.4 m, two bright lamp heads.
      const int body = b_.Material("emergency_light_body", {}, {0.92f, 0.92f, 0.9f}, 0);
      const int lamp = b_.Material("emergency_light_lamp", {}, {1.0f, 0.95f, 0.8f}, 0.9f);
      const glm::vec3 cen = glm::vec3(c + n * 0.05f, 2.4f);
      AddBox(b_.MeshFor(body, label, false, -1, name), cen, ev, nv, z, {0.16f, 0.05f, 0.06f});
      for (int k = -1; k <= 1; k += 2)
        AddBox(b_.MeshFor(lamp, label, false, -1, name), cen + ev * (0.11f * k) + nv * 0.07f - z * 0.07f,
               ev, nv, z, {0.04f, 0.04f, 0.03f});
      p.p_W = cen;
      p.size = {0.32f, 0.12f};
    }
    b_.world.truth.props.push_back(p);
  }

  // Places every ~place_spacing along each corridor's centre line, dropping those within
  // half a spacing of an earlier one; edges between places closer than 1.6 spacings
  // whose connecting segment crosses no wall.
  void BuildPlaces() {
    auto& places = b_.world.truth.places;
    for (const Corridor& c : corridors_) {
      const int n = std::max(1, static_cast<int>(std::round(c.length / place_spacing_)));
      const bool closed = !segs_[c.segments.front()].cap_start && !segs_[c.segments.back()].cap_end;
      const float step = c.length / n;
      for (int k = 0; k <= (closed ? n - 1 : n); ++k) {
        const float at = std::min(c.length, k * step);
        const Anchor an = AnchorAt(static_cast<int>(&c - corridors_.data()), at, "places");
        bool near = false;
        for (const auto& p : places)
          near |= glm::length(glm::vec2(p.x, p.y) - an.p) < 0.5f * place_spacing_;
        if (near) continue;
        Place pl;
        pl.id = static_cast<int>(places.size());
        pl.x = an.p.x;
        pl.y = an.p.y;
        pl.yaw = std::atan2(segs_[an.seg].d.y, segs_[an.seg].d.x);
        pl.corridor = c.name;
        places.push_back(pl);
      }
    }
    for (size_t i = 0; i < places.size(); ++i)
      for (size_t j = i + 1; j < places.size(); ++j) {
        const glm::vec2 a(places[i].x, places[i].y), b(places[j].x, places[j].y);
        if (glm::length(a - b) > 1.6f * place_spacing_) continue;
        bool blocked = false;
        for (const auto& [w0, w1] : b_.walls2d) blocked |= SegmentsCross(a, b, w0, w1);
        if (!blocked) b_.world.truth.edges.emplace_back(places[i].id, places[j].id);
      }
  }
};

}  // namespace

World BuildWorld(const Plan& plan) { return PlanBuilder(plan).Build(); }

World BuildWorldFromPlanText(const std::string& yaml_text, const std::string& source) {
  return BuildWorld(ParsePlan(yaml_text, source));
}

World BuildWorldFromPlan(const std::string& plan_path) { return BuildWorld(LoadPlan(plan_path)); }

}  // namespace sim
