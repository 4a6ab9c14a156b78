// Internals of the plan builder shared by plan.cpp (corridors, walls, doors, props, places)
// and dressing.cpp (a plan's `dressing`: materials with per-element variation, drop
// ceilings, fixtures, decals): mesh and material accumulation, geometry primitives and
// the corridor segments. Everything here is deterministic.
#pragma once

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <glm/glm.hpp>
#include <opencv2/core.hpp>

#include "internal.h"
#include "sim/world/world.h"

namespace sim {
struct Plan;
}

namespace sim::internal {

// An RGB colour as a glm vector.
inline glm::vec3 Lin(const cv::Vec3f& c) { return {c[0], c[1], c[2]}; }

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
  std::string source = "<plan>";      // the plan file, for errors
  uint64_t seed = 1;
  World world;
  std::map<std::string, int> material_index;
  std::map<MeshKey, int> mesh_index;
  std::vector<std::pair<glm::vec2, glm::vec2>> walls2d;  // kept wall pieces, for adjacency
  int texture_count = 0;
  std::set<std::string> texture_files;  // texture file names taken, without the extension

  // `ext`: the texture's file type, ".png" or ".jpg" (photographs).
  int Material(const std::string& name, cv::Mat texture, glm::vec3 color, float emissive,
               const char* ext = ".png") {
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
      m.texture_path = "textures/" + file + ext;
    }
    m.color = color;
    m.emissive = emissive;
    world.materials.push_back(std::move(m));
    return material_index[name] = static_cast<int>(world.materials.size()) - 1;
  }

  // The mesh of a key, created on first use with `surface` (its class; an undressed plan's
  // meshes take the inferred class at the end of the build, see PlanBuilder::Build).
  Mesh& MeshFor(int material, int label = 0, bool collides = true, int door = -1,
                const std::string& name = "", SurfaceClass surface = SurfaceClass::kOther) {
    MeshKey key{material, label, door, collides};
    auto it = mesh_index.find(key);
    if (it != mesh_index.end()) return world.meshes[it->second];
    Mesh m;
    m.name = name.empty() ? world.materials[material].name : name;
    m.material = material;
    m.label = label;
    m.collides = collides;
    m.door = door;
    m.surface = label > 0 && surface == SurfaceClass::kOther ? SurfaceClass::kProp : surface;
    Mesh& added = PushBuildMesh(&world, std::move(m), source);
    mesh_index[key] = static_cast<int>(world.meshes.size()) - 1;
    return added;
  }
};

// A quad p00 (uv00) .. p11: p00-p10 along u, p00-p01 along v.
inline void AddQuad(Mesh& m, glm::vec3 p00, glm::vec3 p10, glm::vec3 p01, glm::vec3 p11, glm::vec3 n,
             glm::vec2 uv00, glm::vec2 uv10, glm::vec2 uv01, glm::vec2 uv11) {
  const uint32_t b = static_cast<uint32_t>(m.positions.size());
  m.positions.insert(m.positions.end(), {p00, p10, p01, p11});
  m.normals.insert(m.normals.end(), {n, n, n, n});
  m.uvs.insert(m.uvs.end(), {uv00, uv10, uv01, uv11});
  m.indices.insert(m.indices.end(), {b, b + 1, b + 3, b, b + 3, b + 2});
}

// A vertical rectangle on a wall: from 2-D point a along unit e for `w` metres, from z0
// to z1, facing n (horizontal). Texture covers the rectangle once (v = 0 at the top).
inline void AddPanel(Mesh& m, glm::vec2 a, glm::vec2 e, float w, float z0, float z1, glm::vec2 n,
              float offset) {
  const glm::vec3 o(a + n * offset, 0.0f), ev(e, 0.0f), nv(n, 0.0f);
  AddQuad(m, o + glm::vec3(0, 0, z1), o + ev * w + glm::vec3(0, 0, z1), o + glm::vec3(0, 0, z0),
          o + ev * w + glm::vec3(0, 0, z0), nv, {0, 0}, {1, 0}, {0, 1}, {1, 1});
}

// A box centred at c with axes ex, ey, ez (unit) and half sizes `half`, every face
// outward. Each face's texture is upright: on vertical faces v runs down, u to the
// viewer's right; on horizontal faces u, v follow the box's x and y.
inline void AddBox(Mesh& m, glm::vec3 c, glm::vec3 ex, glm::vec3 ey, glm::vec3 ez, glm::vec3 half) {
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
inline void AddCylinder(Mesh& m, glm::vec3 base, float r, float h, int n) {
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
inline std::optional<std::pair<float, float>> InsideInterval(const Segment& s, glm::vec2 o, glm::vec2 e,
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
inline void Subtract(std::vector<std::pair<float, float>>& iv, float a, float b) {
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

inline bool SegmentsCross(glm::vec2 p, glm::vec2 q, glm::vec2 a, glm::vec2 b) {
  auto cross = [](glm::vec2 u, glm::vec2 v) { return u.x * v.y - u.y * v.x; };
  const float d1 = cross(q - p, a - p), d2 = cross(q - p, b - p);
  const float d3 = cross(b - a, p - a), d4 = cross(b - a, q - a);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 &&
         d4 != 0;
}

// A wall line of segment s, side 0 = left, 1 = right: origin (at t = 0, i.e. the
// extended start), direction, inward normal (towards the corridor centre).
struct WallLine { glm::vec2 o, e, n; float length; };
inline WallLine WallLineOf(const Segment& s, int side) {
  const float h = s.width * 0.5f;
  const glm::vec2 off = side == 0 ? s.left * h : -s.left * h;
  return {s.a - s.d * h + off, s.d, -glm::normalize(off), s.len + s.width};
}

// Where a distance along a corridor falls: segment, point on the centre line.
struct Anchor { int seg; glm::vec2 p; float t_local; };


}  // namespace sim::internal
