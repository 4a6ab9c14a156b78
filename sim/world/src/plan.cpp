// Floor-plan YAML -> sim::World: corridor walls (clipped at junctions), floors,
// ceilings, ceiling lights, doors with plates and closets behind them, labelled props,
// and the ground-truth place graph.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>
#include <yaml-cpp/yaml.h>

#include "internal.h"
#include "sim/world/build.h"

namespace sim {
namespace {

using internal::Fail;

// ---------------------------------------------------------------------------------------
// YAML field access with errors naming the file, field and value.
struct Reader {
  std::string src;

  std::string Dump(const YAML::Node& n) const {
    YAML::Emitter e;
    e << YAML::Flow << n;
    return e.c_str();
  }
  double Num(const YAML::Node& n, const std::string& field) const {
    try {
      return n.as<double>();
    } catch (const YAML::Exception&) {
      Fail(src, field, "expected a number", Dump(n));
    }
  }
  double Num(const YAML::Node& map, const std::string& key, const std::string& field,
             double def, double lo, double hi) const {
    if (!map[key]) return def;
    const double v = Num(map[key], field + "." + key);
    if (!(v >= lo && v <= hi))
      Fail(src, field + "." + key,
           "out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]", Dump(map[key]));
    return v;
  }
  std::string Str(const YAML::Node& map, const std::string& key, const std::string& field,
                  const std::optional<std::string>& def = std::nullopt) const {
    if (!map[key]) {
      if (def) return *def;
      Fail(src, field + "." + key, "missing");
    }
    if (!map[key].IsScalar()) Fail(src, field + "." + key, "expected a string", Dump(map[key]));
    return map[key].as<std::string>();
  }
  // Colour as [r, g, b] in [0,1] or "#rrggbb".
  cv::Vec3f Color(const YAML::Node& map, const std::string& key, const std::string& field,
                  cv::Vec3f def) const {
    const YAML::Node n = map[key];
    if (!n) return def;
    const std::string f = field + "." + key;
    if (n.IsScalar()) {
      const std::string s = n.as<std::string>();
      if (s.size() == 7 && s[0] == '#') {
        try {
          const unsigned v = static_cast<unsigned>(std::stoul(s.substr(1), nullptr, 16));
          return {((v >> 16) & 255) / 255.0f, ((v >> 8) & 255) / 255.0f, (v & 255) / 255.0f};
        } catch (const std::exception&) {
        }
      }
      Fail(src, f, "expected [r, g, b] in [0,1] or \"#rrggbb\"", s);
    }
    if (!n.IsSequence() || n.size() != 3) Fail(src, f, "expected [r, g, b]", Dump(n));
    cv::Vec3f c;
    for (int i = 0; i < 3; ++i) {
      c[i] = static_cast<float>(Num(n[i], f));
      if (c[i] < 0.0f || c[i] > 1.0f) Fail(src, f, "component out of [0, 1]", Dump(n));
    }
    return c;
  }
};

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
  Reader rd;
  uint64_t seed = 1;
  World world;
  std::map<std::string, int> material_index;
  std::map<MeshKey, int> mesh_index;
  std::vector<std::pair<glm::vec2, glm::vec2>> walls2d;  // kept wall pieces, for adjacency
  int texture_count = 0;

  int Material(const std::string& name, cv::Mat texture, glm::vec3 color, float emissive) {
    auto it = material_index.find(name);
    if (it != material_index.end()) return it->second;
    sim::Material m;
    m.name = name;
    m.texture_bgr = std::move(texture);
    if (!m.texture_bgr.empty()) m.texture_path = "textures/" + name + ".png";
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
  explicit PlanBuilder(const std::string& src) { b_.rd.src = src; }

  World Build(const YAML::Node& root) {
    const Reader& rd = b_.rd;
    if (!root.IsMap()) Fail(rd.src, "(root)", "expected a map");
    b_.world.name = rd.Str(root, "name", "(root)");
    b_.seed = static_cast<uint64_t>(rd.Num(root, "seed", "(root)", 1, 0, 1e15));
    b_.world.ambient = static_cast<float>(rd.Num(root, "ambient", "(root)", 0.35, 0, 1));
    place_spacing_ = static_cast<float>(rd.Num(root, "place_spacing", "(root)", 1.0, 0.2, 10));
    ReadMaterials(root["materials"]);
    ReadCorridors(root["corridors"]);
    ReadDoors(root["doors"]);
    BuildWalls();
    BuildFloorsCeilingsLights();
    ReadProps(root["props"]);
    BuildPlaces();
    return std::move(b_.world);
  }

 private:
  Builder b_;
  std::map<std::string, std::pair<std::string, cv::Vec3f>> mat_defs_;  // name -> kind, colour
  std::map<std::string, float> mat_tile_;
  std::vector<Corridor> corridors_;
  std::vector<Segment> segs_;
  std::map<std::pair<int, int>, std::vector<Opening>> openings_;  // (segment, side)
  float place_spacing_ = 1.0f;

  // Plan materials: kind (smooth, cinder_block, floor_tile, ceiling_tile, carpet) + colour.
  void ReadMaterials(const YAML::Node& n) {
    const Reader& rd = b_.rd;
    if (!n) return;
    if (!n.IsMap()) Fail(rd.src, "materials", "expected a map of name -> {kind, color}");
    for (const auto& kv : n) {
      const std::string name = kv.first.as<std::string>();
      const std::string f = "materials." + name;
      const std::string kind = rd.Str(kv.second, "kind", f, std::string("smooth"));
      static const char* kinds[] = {"smooth", "cinder_block", "floor_tile", "ceiling_tile", "carpet"};
      if (std::find(std::begin(kinds), std::end(kinds), kind) == std::end(kinds))
        Fail(rd.src, f + ".kind", "unknown (smooth, cinder_block, floor_tile, ceiling_tile, carpet)",
             kind);
      mat_defs_[name] = {kind, rd.Color(kv.second, "color", f, {0.8f, 0.8f, 0.8f})};
      const double def_tile = kind == "cinder_block" ? 0.8 : (kind == "smooth" || kind == "carpet") ? 1.0 : 1.2;
      mat_tile_[name] = static_cast<float>(rd.Num(kv.second, "tile", f, def_tile, 0.05, 10));
    }
  }

  int SurfaceMaterial(const std::string& name, const std::string& field) {
    auto it = mat_defs_.find(name);
    if (it == mat_defs_.end()) Fail(b_.rd.src, field, "unknown material", name);
    const auto& [kind, color] = it->second;
    const int size = kind == "smooth" ? 128 : 256;
    return b_.Material(name, internal::WallTexture(kind, color, internal::Fnv1a(name, b_.seed), size),
                       Lin(color), 0.0f);
  }

  void ReadCorridors(const YAML::Node& n) {
    const Reader& rd = b_.rd;
    if (!n || !n.IsSequence() || n.size() == 0)
      Fail(rd.src, "corridors", "expected a non-empty list");
    for (size_t i = 0; i < n.size(); ++i) {
      const YAML::Node c = n[i];
      const std::string f = "corridors[" + std::to_string(i) + "]";
      Corridor cor;
      cor.name = rd.Str(c, "name", f);
      for (const auto& other : corridors_)
        if (other.name == cor.name) Fail(rd.src, f + ".name", "duplicate corridor", cor.name);
      cor.width = static_cast<float>(rd.Num(c, "width", f, 2.0, 0.6, 20));
      cor.height = static_cast<float>(rd.Num(c, "height", f, 2.8, 1.8, 10));
      cor.light_spacing = static_cast<float>(rd.Num(c, "light_spacing", f, 3.0, 0.5, 50));
      cor.wall_mat[0] = SurfaceMaterial(rd.Str(c, "left", f), f + ".left");
      cor.wall_mat[1] = SurfaceMaterial(rd.Str(c, "right", f), f + ".right");
      cor.floor_mat = SurfaceMaterial(rd.Str(c, "floor", f), f + ".floor");
      cor.ceiling_mat = SurfaceMaterial(rd.Str(c, "ceiling", f), f + ".ceiling");
      const bool closed = c["closed"] ? c["closed"].as<bool>() : false;
      const YAML::Node pts = c["points"];
      if (!pts || !pts.IsSequence() || pts.size() < 2)
        Fail(rd.src, f + ".points", "expected at least two [x, y] points");
      std::vector<glm::vec2> p;
      for (size_t k = 0; k < pts.size(); ++k) {
        if (!pts[k].IsSequence() || pts[k].size() != 2)
          Fail(rd.src, f + ".points[" + std::to_string(k) + "]", "expected [x, y]", rd.Dump(pts[k]));
        p.emplace_back(rd.Num(pts[k][0], f + ".points"), rd.Num(pts[k][1], f + ".points"));
      }
      if (closed) p.push_back(p.front());
      const int ci = static_cast<int>(corridors_.size());
      for (size_t k = 0; k + 1 < p.size(); ++k) {
        Segment s;
        s.corridor = ci;
        s.a = p[k];
        s.b = p[k + 1];
        s.len = glm::length(s.b - s.a);
        if (s.len < 0.1f)
          Fail(rd.src, f + ".points", "consecutive points closer than 0.1 m", rd.Dump(pts));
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
    Fail(b_.rd.src, field, "unknown corridor", name);
  }

  Anchor AnchorAt(int ci, float at, const std::string& field) const {
    const Corridor& c = corridors_[ci];
    if (at < 0.0f || at > c.length)
      Fail(b_.rd.src, field, "outside the corridor [0, " + std::to_string(c.length) + "] m",
           std::to_string(at));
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
  void ReadDoors(const YAML::Node& n) {
    const Reader& rd = b_.rd;
    if (!n) return;
    if (!n.IsSequence()) Fail(rd.src, "doors", "expected a list");
    for (size_t i = 0; i < n.size(); ++i) {
      const YAML::Node d = n[i];
      const std::string f = "doors[" + std::to_string(i) + "]";
      const int ci = CorridorIndex(rd.Str(d, "corridor", f), f + ".corridor");
      const int side = SideOf(d, f);
      const float at0 = static_cast<float>(rd.Num(d, "at", f, -1, -1, 1e6));
      if (at0 < 0) Fail(rd.src, f + ".at", "missing");
      const int count = static_cast<int>(rd.Num(d, "count", f, 1, 1, 500));
      const float spacing = static_cast<float>(rd.Num(d, "spacing", f, 3.0, 1.0, 100));
      const std::string number0 = rd.Str(d, "number", f);
      const int step = static_cast<int>(rd.Num(d, "number_step", f, 2, -100, 100));
      const std::string state_s = rd.Str(d, "state", f, std::string("closed"));
      DoorState state;
      if (state_s == "closed") state = DoorState::kClosed;
      else if (state_s == "ajar") state = DoorState::kAjar;
      else if (state_s == "open") state = DoorState::kOpen;
      else Fail(rd.src, f + ".state", "expected closed, ajar or open", state_s);
      const std::string name = rd.Str(d, "name", f, std::string(""));
      const cv::Vec3f color = rd.Color(d, "color", f, {0.55f, 0.38f, 0.22f});
      const cv::Vec3f plate = rd.Color(d, "plate_color", f, {0.15f, 0.22f, 0.35f});
      const std::string hinge = rd.Str(d, "hinge", f, std::string("start"));
      if (hinge != "start" && hinge != "end") Fail(rd.src, f + ".hinge", "expected start or end", hinge);
      for (int k = 0; k < count; ++k) {
        std::string number = number0;
        if (count > 1) {
          try {
            number = std::to_string(std::stoi(number0) + k * step);
          } catch (const std::exception&) {
            Fail(rd.src, f + ".number", "must be an integer when count > 1", number0);
          }
        }
        AddDoor(ci, side, at0 + k * spacing, number, k == 0 ? name : "", state, color, plate,
                hinge == "end", f);
      }
    }
  }

  int SideOf(const YAML::Node& d, const std::string& f) const {
    const std::string s = b_.rd.Str(d, "side", f);
    if (s == "left") return 0;
    if (s == "right") return 1;
    Fail(b_.rd.src, f + ".side", "expected left or right", s);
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
      Fail(b_.rd.src, f + ".at", "door does not fit on its wall segment", std::to_string(at));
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
  void ReadProps(const YAML::Node& n) {
    const Reader& rd = b_.rd;
    if (!n) return;
    if (!n.IsSequence()) Fail(rd.src, "props", "expected a list");
    int logo_counter = 0;
    for (size_t i = 0; i < n.size(); ++i) {
      const YAML::Node p = n[i];
      const std::string f = "props[" + std::to_string(i) + "]";
      const std::string kind = rd.Str(p, "kind", f);
      const int ci = CorridorIndex(rd.Str(p, "corridor", f), f + ".corridor");
      const int side = SideOf(p, f);
      const float at = static_cast<float>(rd.Num(p, "at", f, -1, -1, 1e6));
      if (at < 0) Fail(rd.src, f + ".at", "missing");
      const Anchor an = AnchorAt(ci, at, f + ".at");
      const Segment& s = segs_[an.seg];
      const WallLine wl = Line(s, side);
      const glm::vec2 c = wl.o + wl.e * (an.t_local + s.width * 0.5f);
      const std::string name = rd.Str(p, "name", f, kind + " " + std::to_string(i));
      const std::string title = rd.Str(p, "title", f, std::string(""));
      const std::string text = rd.Str(p, "text", f, std::string(""));
      const uint64_t pseed = internal::Fnv1a(name, b_.seed);
      auto zsize = [&](float z, float w, float h) {
        return std::make_tuple(static_cast<float>(rd.Num(p, "z", f, z, 0, s.height)),
                               static_cast<float>(rd.Num(p, "width", f, w, 0.02, 10)),
                               static_cast<float>(rd.Num(p, "height", f, h, 0.02, 10)));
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
                    internal::SignTexture(title, rd.Color(p, "color", f, {0.1f, 0.3f, 0.15f}),
                                          {1, 1, 1}, 480, 120),
                    0, 0.005f);
      } else if (kind == "elevator_door") {
        auto [z, w, h] = zsize(1.05f, 1.1f, 2.1f);
        AddWallProp(kind, name, title, c, wl.e, wl.n, z, {w, h},
                    internal::ElevatorTexture(rd.Color(p, "color", f, {0.72f, 0.73f, 0.75f}), pseed, 128, 256),
                    0, 0.01f);
      } else if (kind == "emergency_light" || kind == "fire_extinguisher" || kind == "water_fountain") {
        AddSolidProp(kind, name, c, wl.e, wl.n);
      } else {
        Fail(rd.src, f + ".kind",
             "unknown (poster, logo, bulletin_board, exit_sign, sign, elevator_door, "
             "emergency_light, fire_extinguisher, water_fountain)",
             kind);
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

World BuildWorldFromPlanText(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    internal::Fail(source, "(yaml)", "parse error: " + std::string(e.what()));
  }
  try {
    return PlanBuilder(source).Build(root);
  } catch (const YAML::Exception& e) {
    internal::Fail(source, "(yaml)", std::string(e.what()));
  }
}

World BuildWorldFromPlan(const std::string& plan_path) {
  std::ifstream in(plan_path, std::ios::binary);
  if (!in) internal::Fail(plan_path, "(file)", "cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  return BuildWorldFromPlanText(ss.str(), plan_path);
}

}  // namespace sim
