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
      if (kv.first.IsScalar()) fix(kv.second, "color", "materials." + kv.first.Scalar() + ".color");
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

// "" when `c` is empty (the default) or [r, g, b] in [0, 1].
std::string CheckColour(const char* key, const std::vector<double>& c) {
  if (c.empty()) return "";
  bool ok = c.size() == 3;
  for (const double x : c) ok = ok && x >= 0 && x <= 1;
  return ok ? "" : std::string(key) + " = <list>: expected [r, g, b] in [0, 1] or \"#rrggbb\"";
}

cv::Vec3f ColourOr(const std::vector<double>& c, cv::Vec3f fallback) {
  if (c.empty()) return fallback;
  return {static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2])};
}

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
}

std::string PlanMaterial::Validate() const {
  return common::FirstError(
      {CheckColour("color", color), tile == 0 ? "" : common::CheckRange("tile", tile, 0.05, 10)});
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
                                                 "emergency_light", "fire_extinguisher", "water_fountain"};
  return names;
}

void PlanProp::Visit(common::OptionsVisitor& v) {
  common::VisitEnum(v, "kind", &kind, KindNames(), "what it is");
  v.Field("corridor", &corridor, "corridor name");
  common::VisitEnum(v, "side", &side, WallSideNames(), "wall, walking first -> last point");
  v.Field("at", &at, "centre along the corridor, m, >= 0");
  v.Field("name", &name, "Prop::name; \"\" = \"<kind> <index>\"");
  v.Field("title", &title, "large text (posters, logos, signs)");
  v.Field("text", &text, "small text, '|' between lines (posters)");
  v.Field("z", &z, "centre height, m, [0, corridor height]; -1 = the kind's default (flat props)");
  v.Field("width", &width, "m, [0.02, 10]; 0 = the kind's default (flat props)");
  v.Field("height", &height, "m, [0.02, 10]; 0 = the kind's default (flat props)");
  v.Field("color", &color, "sign background or elevator door colour; [] = the kind's default");
}

std::string PlanProp::Validate() const {
  return common::FirstError({common::CheckRange("at", at, 0, 1e6), z == -1 ? "" : common::CheckMin("z", z, 0),
                             width == 0 ? "" : common::CheckRange("width", width, 0.02, 10),
                             height == 0 ? "" : common::CheckRange("height", height, 0.02, 10),
                             CheckColour("color", color)});
}

void Plan::Visit(common::OptionsVisitor& v) {
  v.Field("name", &name, "world name");
  v.Field("seed", &seed, "seed of every random draw, [0, 2147483647]");
  v.Field("ambient", &ambient, "ambient light level, [0, 1]");
  v.Field("place_spacing", &place_spacing, "ground-truth places along the corridors, m, [0.2, 10]");
  common::VisitList(v, "corridors", &corridors, "corridors");
  common::VisitList(v, "doors", &doors, "doors along the corridors' walls");
  common::VisitList(v, "props", &props, "labelled props");
}

std::string Plan::Validate() const {
  std::string e = common::FirstError({common::CheckMin("seed", seed, 0), common::CheckRange("ambient", ambient, 0, 1),
                                      common::CheckRange("place_spacing", place_spacing, 0.2, 10)});
  for (const PlanMaterial& m : materials) {
    if (e.empty()) e = common::Prefixed("materials." + m.name, m.Validate());
  }
  for (size_t i = 0; i < corridors.size() && e.empty(); ++i) {
    e = common::Prefixed(Item("corridors", i), corridors[i].Validate());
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
    common::RequireKeys(plan.lines, source, Item("props", i), {"kind", "corridor", "side", "at"});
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

glm::vec3 Lin(const cv::Vec3f& c) { return {c[0], c[1], c[2]}; }

// ---------------------------------------------------------------------------------------
// Geometry accumulation: one mesh per (material, label, collides, door) key.
struct MeshKey {
  int material, label, door;
  bool collides;
  bool operator<(const MeshKey& o) const {
    return std::tie(material, label, door, collides) < std::tie(o.material, o.label, o.door, o.collides);
  }
};

struct Builder {
  const Plan* plan = nullptr;         // not owned
  uint64_t seed = 1;
  World world;
  std::map<std::string, int> material_index;
  std::map<MeshKey, int> mesh_index;
  std::vector<std::pair<glm::vec2, glm::vec2>> walls2d;  // kept wall pieces, for adjacency
  int texture_count = 0;
  std::set<std::string> texture_files;  // texture file names taken, without ".png"

  int Material(const std::string& name, cv::Mat texture, glm::vec3 color, float emissive) {
    auto it = material_index.find(name);
    if (it != material_index.end()) return it->second;
    sim::Material m;
    m.name = name;
    m.texture_bgr = std::move(texture);
    // The texture's file name: the material name made safe (a plan's names are user input),
    // and distinct from every earlier texture's even when two names sanitise alike.
    if (!m.texture_bgr.empty()) {
      const std::string safe = internal::SafeFileName(name);
      std::string file = safe;
      for (int k = 2; texture_files.count(file); ++k) file = safe + "_" + std::to_string(k);
      texture_files.insert(file);
      m.texture_path = "textures/" + file + ".png";
    }
    m.color = color;
    m.emissive = emissive;
    world.materials.push_back(std::move(m));
    return material_index[name] = static_cast<int>(world.materials.size()) - 1;
  }

  Mesh& MeshFor(int material, int label = 0, bool collides = true, int door = -1,
                const std::string& name = "") {
    MeshKey key{material, label, door, collides};
    auto it = mesh_index.find(key);
    if (it != mesh_index.end()) return world.meshes[it->second];
    Mesh m;
    m.name = name.empty() ? world.materials[material].name : name;
    m.material = material;
    m.label = label;
    m.collides = collides;
    m.door = door;
    world.meshes.push_back(std::move(m));
    mesh_index[key] = static_cast<int>(world.meshes.size()) - 1;
    return world.meshes.back();
  }
};

// A quad p00 (uv00) .. p11: p00-p10 along u, p00-p01 along v.
void AddQuad(Mesh& m, glm::vec3 p00, glm::vec3 p10, glm::vec3 p01, glm::vec3 p11, glm::vec3 n,
             glm::vec2 uv00, glm::vec2 uv10, glm::vec2 uv01, glm::vec2 uv11) {
  const uint32_t b = static_cast<uint32_t>(m.positions.size());
  m.positions.insert(m.positions.end(), {p00, p10, p01, p11});
  m.normals.insert(m.normals.end(), {n, n, n, n});
  m.uvs.insert(m.uvs.end(), {uv00, uv10, uv01, uv11});
  m.indices.insert(m.indices.end(), {b, b + 1, b + 3, b, b + 3, b + 2});
}

// A vertical rectangle on a wall: from 2-D point a along unit e for `w` metres, from z0
// to z1, facing n (horizontal). Texture covers the rectangle once (v = 0 at the top).
void AddPanel(Mesh& m, glm::vec2 a, glm::vec2 e, float w, float z0, float z1, glm::vec2 n,
              float offset) {
  const glm::vec3 o(a + n * offset, 0.0f), ev(e, 0.0f), nv(n, 0.0f);
  AddQuad(m, o + glm::vec3(0, 0, z1), o + ev * w + glm::vec3(0, 0, z1), o + glm::vec3(0, 0, z0),
          o + ev * w + glm::vec3(0, 0, z0), nv, {0, 0}, {1, 0}, {0, 1}, {1, 1});
}

// A box centred at c with axes ex, ey, ez (unit) and half sizes `half`, every face
// outward. Each face's texture is upright: on vertical faces v runs down, u to the
// viewer's right; on horizontal faces u, v follow the box's x and y.
void AddBox(Mesh& m, glm::vec3 c, glm::vec3 ex, glm::vec3 ey, glm::vec3 ez, glm::vec3 half) {
  const glm::vec3 axes[3] = {ex, ey, ez};
  auto extent = [&](glm::vec3 dir) {
    float e = 0.0f;
    for (int i = 0; i < 3; ++i) e += std::fabs(glm::dot(dir, axes[i])) * half[i];
    return e;
  };
  for (int a = 0; a < 3; ++a)
    for (int s = -1; s <= 1; s += 2) {
      const glm::vec3 n = axes[a] * static_cast<float>(s);
      glm::vec3 up(0, 0, 1);
      if (std::fabs(n.z) > 0.5f) up = axes[(a + 2) % 3];
      const glm::vec3 right = glm::normalize(glm::cross(-n, up));
      up = glm::cross(right, -n);
      const glm::vec3 u = right * extent(right), v = up * extent(up);
      const glm::vec3 f = c + n * half[a];
      AddQuad(m, f - u + v, f + u + v, f - u - v, f + u - v, n, {0, 0}, {1, 0}, {0, 1}, {1, 1});
    }
}

// A vertical cylinder (n-sided prism) with caps.
void AddCylinder(Mesh& m, glm::vec3 base, float r, float h, int n) {
  for (int i = 0; i < n; ++i) {
    const float a0 = 2.0f * float(M_PI) * i / n, a1 = 2.0f * float(M_PI) * (i + 1) / n;
    const glm::vec3 d0(std::cos(a0), std::sin(a0), 0), d1(std::cos(a1), std::sin(a1), 0);
    const glm::vec3 nm = glm::normalize(d0 + d1);
    AddQuad(m, base + d0 * r + glm::vec3(0, 0, h), base + d1 * r + glm::vec3(0, 0, h),
            base + d0 * r, base + d1 * r, nm, {float(i) / n, 0}, {float(i + 1) / n, 0},
            {float(i) / n, 1}, {float(i + 1) / n, 1});
    const uint32_t b = static_cast<uint32_t>(m.positions.size());
    const glm::vec3 top = base + glm::vec3(0, 0, h);
    m.positions.insert(m.positions.end(), {top, top + d0 * r, top + d1 * r});
    m.normals.insert(m.normals.end(), 3, glm::vec3(0, 0, 1));
    m.uvs.insert(m.uvs.end(), 3, glm::vec2(0.5f, 0.5f));
    m.indices.insert(m.indices.end(), {b, b + 1, b + 2});
  }
}

// ---------------------------------------------------------------------------------------
// Corridors: polylines of segments; each segment's free space is a rectangle extended by
// half the width past both ends, so consecutive segments overlap at corners.
struct Segment {
  int corridor;
  glm::vec2 a, b, d, left;  // endpoints, unit direction, unit left normal
  float len, width, height;
  float s0;                 // distance along the polyline at a
  bool cap_start, cap_end;
};

struct Corridor {
  std::string name;
  float width, height;
  int wall_mat[2];          // 0 = left, 1 = right
  int floor_mat, ceiling_mat;
  float light_spacing;
  std::vector<int> segments;
  float length = 0.0f;
};

// Interval of t in which o + t·e lies strictly inside segment rectangle s (shrunk by eps).
std::optional<std::pair<float, float>> InsideInterval(const Segment& s, glm::vec2 o, glm::vec2 e,
                                                      float eps) {
  const float ext = s.width * 0.5f;
  float lo = -1e9f, hi = 1e9f;
  auto slab = [&](glm::vec2 axis, float a, float b) {
    const float p = glm::dot(o, axis), q = glm::dot(e, axis);
    if (std::fabs(q) < 1e-9f) {
      if (p <= a || p >= b) lo = 1, hi = 0;
      return;
    }
    float t0 = (a - p) / q, t1 = (b - p) / q;
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
  };
  const float ad = glm::dot(s.a, s.d), al = glm::dot(s.a, s.left);
  slab(s.d, ad - ext + eps, ad + s.len + ext - eps);
  slab(s.left, al - ext + eps, al + ext - eps);
  if (hi <= lo) return std::nullopt;
  return std::make_pair(lo, hi);
}

// Subtracts [a, b] from a sorted list of disjoint intervals.
void Subtract(std::vector<std::pair<float, float>>& iv, float a, float b) {
  std::vector<std::pair<float, float>> out;
  for (auto [x, y] : iv) {
    if (b <= x || a >= y) { out.emplace_back(x, y); continue; }
    if (a > x) out.emplace_back(x, a);
    if (b < y) out.emplace_back(b, y);
  }
  iv.swap(out);
}

// An opening in a wall line (door), in wall-line parameter t.
struct Opening { float t0, t1, height; };

bool SegmentsCross(glm::vec2 p, glm::vec2 q, glm::vec2 a, glm::vec2 b) {
  auto cross = [](glm::vec2 u, glm::vec2 v) { return u.x * v.y - u.y * v.x; };
  const float d1 = cross(q - p, a - p), d2 = cross(q - p, b - p);
  const float d3 = cross(b - a, p - a), d4 = cross(b - a, q - a);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 &&
         d4 != 0;
}

// Where a distance along a corridor falls: segment, point on the centre line.
struct Anchor { int seg; glm::vec2 p; float t_local; };

class PlanBuilder {
 public:
  explicit PlanBuilder(const Plan& plan) : plan_(plan) { b_.plan = &plan; }

  World Build() {
    b_.world.name = plan_.name;
    b_.seed = static_cast<uint64_t>(plan_.seed);
    b_.world.ambient = static_cast<float>(plan_.ambient);
    place_spacing_ = static_cast<float>(plan_.place_spacing);
    ReadMaterials();
    ReadCorridors();
    ReadDoors();
    BuildWalls();
    BuildFloorsCeilingsLights();
    ReadProps();
    BuildPlaces();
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
  std::map<std::string, std::pair<std::string, cv::Vec3f>> mat_defs_;  // name -> kind, colour
  std::map<std::string, float> mat_tile_;
  std::vector<Corridor> corridors_;
  std::vector<Segment> segs_;
  std::map<std::pair<int, int>, std::vector<Opening>> openings_;  // (segment, side)
  float place_spacing_ = 1.0f;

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
      cor.wall_mat[0] = SurfaceMaterial(c.left, f + ".left");
      cor.wall_mat[1] = SurfaceMaterial(c.right, f + ".right");
      cor.floor_mat = SurfaceMaterial(c.floor, f + ".floor");
      cor.ceiling_mat = SurfaceMaterial(c.ceiling, f + ".ceiling");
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

  // A wall line of segment s, side 0 = left, 1 = right: origin (at t = 0, i.e. the
  // extended start), direction, inward normal (towards the corridor centre).
  struct WallLine { glm::vec2 o, e, n; float length; };
  WallLine Line(const Segment& s, int side) const {
    const float h = s.width * 0.5f;
    const glm::vec2 off = side == 0 ? s.left * h : -s.left * h;
    return {s.a - s.d * h + off, s.d, -glm::normalize(off), s.len + s.width};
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
    const std::string key = cv::format("door_leaf_%02x%02x%02x", int(color[0] * 255),
                                       int(color[1] * 255), int(color[2] * 255));
    const int leaf_mat = b_.Material(
        key, internal::DoorLeafTexture(color, internal::Fnv1a(key, b_.seed), 64, 150), Lin(color), 0);
    const int handle_mat = b_.Material("door_handle", {}, {0.75f, 0.75f, 0.72f}, 0);
    {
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
      b_.world.meshes.push_back(std::move(leaf));
      b_.world.meshes.push_back(std::move(handle));
    }

    // Frame trim around the opening, slightly proud of the wall.
    const int frame_mat = b_.Material("door_frame", {}, {0.35f, 0.33f, 0.3f}, 0);
    Mesh& fm = b_.MeshFor(frame_mat, 0, false);
    AddPanel(fm, start - wl.e * kFrame, wl.e, kFrame, 0, kH + kFrame, wl.n, 0.004f);
    AddPanel(fm, end, wl.e, kFrame, 0, kH + kFrame, wl.n, 0.004f);
    AddPanel(fm, start, wl.e, kW, kH, kH + kFrame, wl.n, 0.004f);

    // A closet behind the door, so an open door shows a dim room.
    const int room_mat = b_.Material("room_interior", {}, {0.45f, 0.42f, 0.38f}, 0);
    Mesh& rm = b_.MeshFor(room_mat, 0, true);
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
  }

  // A flat labelled prop on a wall, centred at 2-D point c, height z (centre).
  int AddWallProp(const std::string& kind, const std::string& name, const std::string& text,
                  glm::vec2 c, glm::vec2 e, glm::vec2 n, float z, glm::vec2 size, cv::Mat texture,
                  float emissive, float offset) {
    const int label = static_cast<int>(b_.world.truth.props.size()) + 1;
    const std::string mat_name = cv::format("prop_%03d_", label) + kind;
    const int mat = b_.Material(mat_name, std::move(texture), {1, 1, 1}, emissive);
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
        std::vector<std::pair<float, float>> keep{{0.0f, wl.length}};
        for (size_t sj = 0; sj < segs_.size(); ++sj) {
          if (sj == si) continue;
          if (auto iv = InsideInterval(segs_[sj], wl.o, wl.e, 1e-4f)) Subtract(keep, iv->first, iv->second);
        }
        auto& ops = openings_[{static_cast<int>(si), side}];
        std::vector<std::pair<float, float>> full = keep;
        for (const auto& o : ops) Subtract(full, o.t0, o.t1);
        const float tile = mat_tile_[b_.world.materials[c.wall_mat[side]].name];
        Mesh& m = b_.MeshFor(c.wall_mat[side]);
        for (auto [t0, t1] : full) WallQuad(m, wl, t0, t1, 0.0f, s.height, tile);
        for (const auto& o : ops) WallQuad(m, wl, o.t0, o.t1, o.height, s.height, tile);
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
        const int mat = c.wall_mat[0];
        Mesh& m = b_.MeshFor(mat);
        WallLine wl{o, e, n, s.width};
        for (auto [t0, t1] : keep) {
          WallQuad(m, wl, t0, t1, 0.0f, s.height, mat_tile_[b_.world.materials[mat].name]);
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
    const int light_mat = b_.Material("ceiling_light", {}, {1.0f, 0.98f, 0.92f}, 1.0f);
    for (size_t si = 0; si < segs_.size(); ++si) {
      const Segment& s = segs_[si];
      const Corridor& c = corridors_[s.corridor];
      const float h = s.width * 0.5f;
      const glm::vec2 p0 = s.a - s.d * h + s.left * h, p1 = s.b + s.d * h + s.left * h;
      const glm::vec2 p2 = s.a - s.d * h - s.left * h, p3 = s.b + s.d * h - s.left * h;
      const float dz = 0.0004f * static_cast<float>(s.corridor);  // no z-fighting at junctions
      auto uv = [](glm::vec2 p, float tile) { return glm::vec2(p.x / tile, -p.y / tile); };
      const float tf = mat_tile_[b_.world.materials[c.floor_mat].name];
      const float tc = mat_tile_[b_.world.materials[c.ceiling_mat].name];
      AddQuad(b_.MeshFor(c.floor_mat), glm::vec3(p0, dz), glm::vec3(p1, dz), glm::vec3(p2, dz),
              glm::vec3(p3, dz), {0, 0, 1}, uv(p0, tf), uv(p1, tf), uv(p2, tf), uv(p3, tf));
      const float zc = s.height - dz;
      AddQuad(b_.MeshFor(c.ceiling_mat, 0, false), glm::vec3(p0, zc), glm::vec3(p1, zc),
              glm::vec3(p2, zc), glm::vec3(p3, zc), {0, 0, -1}, uv(p0, tc), uv(p1, tc), uv(p2, tc),
              uv(p3, tc));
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
        Mesh& lm = b_.MeshFor(light_mat, 0, false);
        const glm::vec3 a(p - s.d * 0.6f, s.height - 0.01f), e(s.d * 1.2f, 0), w(s.left * 0.3f, 0);
        AddQuad(lm, a + w * 0.5f, a + e + w * 0.5f, a - w * 0.5f, a + e - w * 0.5f, {0, 0, -1},
                {0, 0}, {1, 0}, {0, 1}, {1, 1});
      }
    }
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
      // Flat props: the kind's centre height and size unless the plan gives them.
      auto zsize = [&](float z, float w, float h) {
        if (p.z != -1 && p.z > s.height) Bad(f + ".z", common::FormatShortest(p.z), "above the corridor's ceiling");
        return std::make_tuple(p.z == -1 ? z : static_cast<float>(p.z), p.width == 0 ? w : static_cast<float>(p.width),
                               p.height == 0 ? h : static_cast<float>(p.height));
      };
      if (kind == "poster") {
        auto [z, w, h] = zsize(1.6f, 0.6f, 0.9f);
        AddWallProp(kind, name, title, c, wl.e, wl.n, z, {w, h},
                    internal::PosterTexture(title, text, logo_counter++, pseed, 300, 450), 0, 0.005f);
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
    }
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
