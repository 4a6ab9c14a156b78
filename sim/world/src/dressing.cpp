// The dressed build (dressing.h): block and paint walls with their base, trim, corner guards
// and decals; tiled floors; drop ceilings with lights and services; wall fixtures; door
// hardware. Every draw comes from common::SplitMix64 seeded by Key(plan seed, what, where),
// so the same plan builds the same bytes and one element's draws never shift another's.
#include "dressing.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

#include "common/rng.h"
#include "internal.h"

namespace sim::internal {
namespace {

constexpr float kMortarRecess = 0.003f;   // m: tooled joints sit behind the block faces
constexpr float kDecalOffset = 0.0015f;   // m in front of a wall
constexpr float kTeeDrop = 0.003f;        // m: the grid's face below the tile faces
constexpr float kFixtureDrop = 0.005f;    // m: troffer and diffuser flanges below the tiles
constexpr float kDoorFrame = 0.06f;       // m: AddDoor's frame trim around an opening

// An independent generator per (seed, purpose, index...).
uint64_t Key(uint64_t seed, uint64_t what, int64_t a = 0, int64_t b = 0, int64_t c = 0) {
  uint64_t h = common::Mix(seed ^ (what * 0x9E3779B97F4A7C15ull));
  h = common::Mix(h ^ static_cast<uint64_t>(a));
  h = common::Mix(h ^ static_cast<uint64_t>(b));
  return common::Mix(h ^ static_cast<uint64_t>(c));
}

struct Draw {
  common::SplitMix64 r;
  explicit Draw(uint64_t key) : r(key) {}
  float U() { return static_cast<float>(r.Uniform()); }
  float U(float lo, float hi) { return lo + (hi - lo) * U(); }
  bool Chance(double p) { return r.Uniform() < p; }
  int Below(int n) { return static_cast<int>(r.Below(static_cast<uint64_t>(std::max(n, 1)))); }
  // Approximately standard normal (Irwin-Hall of four uniforms): only + and sqrt, so the
  // same on every platform.
  float N() { return (U() + U() + U() + U() - 2.0f) * 1.7320508f; }
};

// What Key() draws for (distinct constants keep the streams apart).
enum What : uint64_t {
  kBlock = 1, kHeadJoint, kPaint, kFloorTile, kCeilingTile, kLight, kCeilingItem, kDoorDraw, kWallItem,
  kDecalDraw, kTextureSeed
};

// Value noise in about [-1, 1] on a lattice of cell sx x sy, smooth (smoothstep) between.
float ValueNoise(uint64_t seed, float x, float y, float sx, float sy) {
  const float fx = x / sx, fy = y / sy;
  const float ix = std::floor(fx), iy = std::floor(fy);
  auto at = [&](float a, float b) {
    return static_cast<float>(common::Mix(Key(seed, 99, static_cast<int64_t>(a), static_cast<int64_t>(b))) >> 11) *
               0x1.0p-53f * 2.0f - 1.0f;
  };
  auto smooth = [](float t) { return t * t * (3 - 2 * t); };
  const float tx = smooth(fx - ix), ty = smooth(fy - iy);
  const float a = at(ix, iy) + (at(ix + 1, iy) - at(ix, iy)) * tx;
  const float b = at(ix, iy + 1) + (at(ix + 1, iy + 1) - at(ix, iy + 1)) * tx;
  return a + (b - a) * ty;
}

// Keeps a mesh's colour list as long as its positions (white for vertices added without).
void PadColors(Mesh& m) {
  if (m.colors.size() < m.positions.size()) m.colors.resize(m.positions.size(), glm::vec3(1.0f));
}

// A quad (AddQuad's corner order) with one tint per corner.
void AddQuadTinted(Mesh& m, glm::vec3 p00, glm::vec3 p10, glm::vec3 p01, glm::vec3 p11, glm::vec3 n, glm::vec2 uv00,
                   glm::vec2 uv10, glm::vec2 uv01, glm::vec2 uv11, glm::vec3 c00, glm::vec3 c10, glm::vec3 c01,
                   glm::vec3 c11) {
  PadColors(m);
  AddQuad(m, p00, p10, p01, p11, n, uv00, uv10, uv01, uv11);
  m.colors.insert(m.colors.end(), {c00, c10, c01, c11});
}

// A rectangle on a wall line: t0..t1 along, z0..z1 up, `offset` in front (along wl.n).
// uv_a is the texture coordinate at (t0, z1) and uv_b at (t1, z0).
void WallRectQuad(Mesh& m, const WallLine& wl, float t0, float t1, float z0, float z1, float offset, glm::vec2 uv_a,
                  glm::vec2 uv_b, const glm::vec3* tint = nullptr) {
  const glm::vec2 a = wl.o + wl.e * t0 + wl.n * offset, b = wl.o + wl.e * t1 + wl.n * offset;
  const glm::vec3 n(wl.n, 0.0f);
  const glm::vec3 p00(a, z1), p10(b, z1), p01(a, z0), p11(b, z0);
  const glm::vec2 uv00 = uv_a, uv10(uv_b.x, uv_a.y), uv01(uv_a.x, uv_b.y), uv11 = uv_b;
  if (tint) AddQuadTinted(m, p00, p10, p01, p11, n, uv00, uv10, uv01, uv11, *tint, *tint, *tint, *tint);
  else AddQuad(m, p00, p10, p01, p11, n, uv00, uv10, uv01, uv11);
}

// A horizontal rectangle through four world corners (p00..p11 in AddQuad's order) at z.
void FlatQuad(Mesh& m, glm::vec2 p00, glm::vec2 p10, glm::vec2 p01, glm::vec2 p11, float z, float nz, glm::vec2 uv00,
              glm::vec2 uv10, glm::vec2 uv01, glm::vec2 uv11, const glm::vec3* tint = nullptr) {
  const glm::vec3 n(0, 0, nz);
  if (tint)
    AddQuadTinted(m, {p00, z}, {p10, z}, {p01, z}, {p11, z}, n, uv00, uv10, uv01, uv11, *tint, *tint, *tint, *tint);
  else
    AddQuad(m, {p00, z}, {p10, z}, {p01, z}, {p11, z}, n, uv00, uv10, uv01, uv11);
}

// A cylinder between a and b (radius r, n sides) with flat caps; caps' uv map the disc's
// bounding square onto [0, 1]^2.
void AddTube(Mesh& m, glm::vec3 a, glm::vec3 b, float r, int n, bool caps = true) {
  const glm::vec3 ax = glm::normalize(b - a);
  const glm::vec3 ref = std::fabs(ax.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0);
  const glm::vec3 u = glm::normalize(glm::cross(ax, ref)), v = glm::cross(ax, u);
  for (int i = 0; i < n; ++i) {
    const float a0 = 2.0f * float(M_PI) * i / n, a1 = 2.0f * float(M_PI) * (i + 1) / n;
    const glm::vec3 d0 = u * std::cos(a0) + v * std::sin(a0), d1 = u * std::cos(a1) + v * std::sin(a1);
    AddQuad(m, a + d0 * r, a + d1 * r, b + d0 * r, b + d1 * r, glm::normalize(d0 + d1), {float(i) / n, 0},
            {float(i + 1) / n, 0}, {float(i) / n, 1}, {float(i + 1) / n, 1});
  }
  if (!caps) return;
  for (int end = 0; end < 2; ++end) {
    const glm::vec3 c = end ? b : a, nrm = end ? ax : -ax;
    const uint32_t base = static_cast<uint32_t>(m.positions.size());
    m.positions.push_back(c);
    m.normals.push_back(nrm);
    m.uvs.push_back({0.5f, 0.5f});
    for (int i = 0; i <= n; ++i) {
      const float ang = 2.0f * float(M_PI) * i / n;
      const float cu = std::cos(ang), sv = std::sin(ang);
      m.positions.push_back(c + (u * cu + v * sv) * r);
      m.normals.push_back(nrm);
      m.uvs.push_back({0.5f + 0.5f * cu, 0.5f + 0.5f * sv});
    }
    for (int i = 0; i < n; ++i) m.indices.insert(m.indices.end(), {base, base + 1 + i, base + 2 + i});
  }
}

// A flat disc facing n (centre c, radius r), uv over its bounding square (u along `right`).
void AddDisc(Mesh& m, glm::vec3 c, glm::vec3 n, glm::vec3 right, float r, int sides) {
  const glm::vec3 up = glm::cross(n, right);
  const uint32_t base = static_cast<uint32_t>(m.positions.size());
  m.positions.push_back(c);
  m.normals.push_back(n);
  m.uvs.push_back({0.5f, 0.5f});
  for (int i = 0; i <= sides; ++i) {
    const float ang = 2.0f * float(M_PI) * i / sides;
    const float cu = std::cos(ang), sv = std::sin(ang);
    m.positions.push_back(c + (right * cu + up * sv) * r);
    m.normals.push_back(n);
    m.uvs.push_back({0.5f + 0.5f * cu, 0.5f - 0.5f * sv});
  }
  for (int i = 0; i < sides; ++i) m.indices.insert(m.indices.end(), {base, base + 1 + i, base + 2 + i});
}

// Texture coordinates of a fraction (s, t) of an atlas cell, with a flip / quarter turn.
glm::vec2 CellUv(const AtlasLayout& a, int variant, float s, float t, int turn, bool flip) {
  if (flip) s = 1 - s;
  for (int k = 0; k < turn; ++k) std::tie(s, t) = std::make_pair(t, 1 - s);
  const cv::Rect c = AtlasCell(a, variant);
  const float W = float(a.cols * a.cell_w), H = float(a.rows * a.cell_h);
  // Half a texel in from the cell's edge: bilinear filtering never reads the neighbour.
  return {(c.x + 0.5f + s * (c.width - 1.0f)) / W, (c.y + 0.5f + t * (c.height - 1.0f)) / H};
}

// Rectangle subtraction in a segment's local frame: [x0, x1, y0, y1].
using Rect4 = std::array<float, 4>;
void SubtractRect(const Rect4& a, const Rect4& b, std::vector<Rect4>* out) {
  if (b[0] >= a[1] || b[1] <= a[0] || b[2] >= a[3] || b[3] <= a[2]) {
    out->push_back(a);
    return;
  }
  auto add = [&](float x0, float x1, float y0, float y1) {
    if (x1 - x0 > 1e-5f && y1 - y0 > 1e-5f) out->push_back({x0, x1, y0, y1});
  };
  add(a[0], b[0], a[2], a[3]);
  add(b[1], a[1], a[2], a[3]);
  const float x0 = std::max(a[0], b[0]), x1 = std::min(a[1], b[1]);
  add(x0, x1, a[2], b[2]);
  add(x0, x1, b[3], a[3]);
}

// A segment's local frame: origin at its extended start, x along d, y along left.
glm::vec2 LocalOrigin(const Segment& s) { return s.a - s.d * (s.width * 0.5f); }
glm::vec2 ToWorld(const Segment& s, float x, float y) { return LocalOrigin(s) + s.d * x + s.left * y; }

// Module boundaries over [lo, hi]: full modules centred, cut ones at both ends at least half a
// module (the layout rule of lay-in ceilings: border units no smaller than half, e.g. Armstrong
// and USG installation guides); no cut units when the length is a whole number of modules.
std::vector<float> ModuleLines(float lo, float hi, float module) {
  const float len = hi - lo;
  int n = static_cast<int>(std::floor(len / module + 1e-4f));
  float border = (len - n * module) / 2;
  if (border > 1e-3f && border < module / 2 && n >= 1) {
    --n;
    border += module / 2;
  }
  std::vector<float> lines{lo};
  if (border > 1e-3f) lines.push_back(lo + border);
  for (int i = 1; i <= n; ++i) lines.push_back(lo + (border > 1e-3f ? border : 0.0f) + i * module);
  if (hi - lines.back() > 1e-4f) lines.push_back(hi);
  else lines.back() = hi;
  return lines;
}

// Positions along [0, len] for items at most `spacing` apart, at most half of it from the
// ends (`at_most`: the codes' rule), or about `spacing` apart (our estimates).
std::vector<float> Spaced(float len, float spacing, bool at_most) {
  int n = at_most ? static_cast<int>(std::ceil(len / spacing - 1e-4f)) : static_cast<int>(std::lround(len / spacing));
  if (n <= 0) return {};
  std::vector<float> out;
  for (int k = 0; k < n; ++k) out.push_back((k + 0.5f) * len / n);
  return out;
}

}  // namespace

// ---------------------------------------------------------------------------------------
// Materials

DressedMaterial ResolveMaterial(const PlanMaterial& p) {
  DressedMaterial m;
  m.name = p.name;
  m.kind = PlanMaterial::KindNames()[static_cast<size_t>(p.kind)];
  m.color = ColourOr(p.color, {0.8f, 0.8f, 0.8f});
  m.tile = static_cast<float>(p.tile != 0 ? p.tile : (m.kind == "cinder_block" ? 0.8 : m.kind == "smooth" || m.kind == "carpet" ? 1.0 : 1.2));
  m.shininess = 40.0f;
  if (m.kind == "cinder_block") {
    m.element = {0.4064f, 0.2032f};
    m.joint = 0.0095f;
    m.joint_color = m.color * 0.78f;
    m.variants = 16;
    m.tone = 0.04f;
  } else if (m.kind == "floor_tile") {
    m.element = {0.3048f, 0.3048f};
    m.joint = 0.0008f;
    m.joint_color = m.color * 0.7f;
    m.variants = 8;
    m.tone = 0.03f;
    m.specular = 0.04f;  // Fresnel F0 of a polymer floor finish (n ~ 1.5: ((n - 1) / (n + 1))^2)
    m.shininess = 150.0f;
  } else if (m.kind == "ceiling_tile") {
    m.element = {0.6096f, 0.6096f};
    m.joint = 0.0238f;
    m.joint_color = {0.95f, 0.95f, 0.94f};
    m.variants = 8;
    m.tone = 0.012f;
  } else {
    m.tone = m.kind == "carpet" ? 0.03f : 0.02f;
  }
  if (p.element.size() == 2) m.element = {static_cast<float>(p.element[0]), static_cast<float>(p.element[1])};
  if (p.joint != -1) m.joint = static_cast<float>(p.joint);
  if (!p.joint_color.empty()) m.joint_color = ColourOr(p.joint_color, m.joint_color);
  if (p.variants != -1) m.variants = p.variants;
  if (p.tone != -1) m.tone = static_cast<float>(p.tone);
  if (p.specular != -1) m.specular = static_cast<float>(p.specular);
  if (p.shininess != -1) m.shininess = static_cast<float>(p.shininess);
  return m;
}

Dresser::Dresser(const Plan& plan, Builder* builder, const std::vector<Segment>* segments,
                 const std::vector<Corridor>* corridors)
    : plan_(plan), b_(*builder), segs_(*segments), corridors_(*corridors) {
  for (const PlanMaterial& m : plan.materials) materials_[m.name] = ResolveMaterial(m);
}

bool Dresser::Dressed(int corridor) const { return plan_.dressed && D(corridor).enabled; }

const PlanDressing& Dresser::D(int corridor) const { return plan_.corridors.at(static_cast<size_t>(corridor)).dressing; }

const DressedMaterial& Dresser::Mat(const std::string& name) const { return materials_.at(name); }

int Dresser::MaterialIndex(const std::string& name, const std::function<cv::Mat()>& texture, glm::vec3 color,
                           float emissive) {
  const auto it = b_.material_index.find(name);
  if (it != b_.material_index.end()) return it->second;
  return b_.Material(name, texture ? texture() : cv::Mat(), color, emissive);
}

Mesh& Dresser::MeshOf(int material, SurfaceClass surface, bool collides, int door) {
  return b_.MeshFor(material, 0, collides, door, "", surface);
}

void Dresser::AddFixture(const std::string& kind, glm::vec3 p, float yaw, glm::vec3 size, int corridor) {
  Fixture f;
  f.kind = kind;
  f.p_W = p;
  f.yaw = yaw;
  f.size = size;
  f.corridor = corridors_.at(static_cast<size_t>(corridor)).name;
  b_.world.truth.fixtures.push_back(f);
}

// ---------------------------------------------------------------------------------------
// Walls

void Dresser::WallRect(uint64_t line, const WallLine& wl, float t0, float t1, float z0, float z1, float,
                       const std::string& material) {
  if (t1 - t0 < 1e-4f || z1 - z0 < 1e-4f) return;
  const DressedMaterial& m = Mat(material);
  if (m.kind == "cinder_block") BlockRect(line, wl, t0, t1, z0, z1, m);
  else PaintRect(line, wl, t0, t1, z0, z1, m);
}

// Concrete block in running bond: recessed mortar behind, then every block a quad whose
// face is the block's cell less half of each of its four joints (each joint's width drawn
// about the standard within the TMS 602 tolerance: bed joints +-1/8 in, head joints
// -1/4 +3/8 in, here sd 1/16 and 1/10 in), with its own variant, flip and tone.
void Dresser::BlockRect(uint64_t line, const WallLine& wl, float t0, float t1, float z0, float z1,
                        const DressedMaterial& m) {
  const uint64_t seed = b_.seed;
  const int px_w = std::max(8, static_cast<int>(std::lround((m.element.x - m.joint) * 315)));
  const int px_h = std::max(4, static_cast<int>(std::lround((m.element.y - m.joint) * 315)));
  const AtlasLayout atlas = MakeLayout(m.variants, px_w, px_h);
  const int blocks = MaterialIndex(m.name + "_blocks",
                                   [&] { return BlockAtlas(m.color, atlas, Key(seed, kTextureSeed, Fnv1a(m.name))); },
                                   {1, 1, 1});
  const int mortar = MaterialIndex(m.name + "_mortar",
                                   [&] { return MortarTexture(m.joint_color, Key(seed, kTextureSeed, Fnv1a(m.name), 1), 64); },
                                   Lin(m.joint_color));
  // Mortar (the wall's collision surface, 3 mm behind the faces).
  const float u_origin = glm::dot(wl.o, wl.e);
  const float mt = 0.2f;  // m per mortar texture tile
  WallRectQuad(MeshOf(mortar, SurfaceClass::kWall, true), wl, t0, t1, z0, z1, -kMortarRecess,
               {(u_origin + t0) / mt, -z1 / mt}, {(u_origin + t1) / mt, -z0 / mt});
  Mesh& faces = MeshOf(blocks, SurfaceClass::kWall, false);
  const float L = m.element.x, Hc = m.element.y;
  const float u0 = u_origin + t0, u1 = u_origin + t1;
  auto head = [&](int64_t k, int64_t j) {
    Draw d(Key(seed, kHeadJoint, static_cast<int64_t>(line), k, j));
    return std::max(0.002f, m.joint + 0.0025f * d.N());
  };
  for (int64_t k = static_cast<int64_t>(std::floor(z0 / Hc)); k * Hc < z1 - 1e-5f; ++k) {
    const float shift = (k & 1) ? L / 2 : 0.0f;
    for (int64_t j = static_cast<int64_t>(std::floor((u0 - shift) / L)); j * L + shift < u1 - 1e-5f; ++j) {
      Draw d(Key(seed, kBlock, static_cast<int64_t>(line), k, j));
      const float jl = head(k, j), jr = head(k, j + 1);
      const float jb = std::max(0.002f, m.joint + 0.0016f * d.N()), jt = std::max(0.002f, m.joint + 0.0016f * d.N());
      const float fu0 = shift + j * L + jl / 2, fu1 = shift + (j + 1) * L - jr / 2;
      const float fz0 = k * Hc + jb / 2, fz1 = (k + 1) * Hc - jt / 2;
      const int variant = d.Below(m.variants);
      const bool flip_u = d.Chance(0.5), flip_v = d.Chance(0.5);
      const float tone = std::clamp(1.0f + m.tone * d.N(), 0.5f, 1.5f);
      const glm::vec3 tint(tone * (1 + 0.006f * d.N()), tone, tone * (1 + 0.006f * d.N()));
      // Clipped to the rectangle.
      const float cu0 = std::max(fu0, u0), cu1 = std::min(fu1, u1), cz0 = std::max(fz0, z0), cz1 = std::min(fz1, z1);
      if (cu1 - cu0 < 1e-4f || cz1 - cz0 < 1e-4f) continue;
      auto uv = [&](float u, float z) {
        float s = (u - fu0) / (fu1 - fu0), t = (fz1 - z) / (fz1 - fz0);
        if (flip_v) t = 1 - t;
        return CellUv(atlas, variant, s, t, 0, flip_u);
      };
      const float ta = cu0 - u_origin, tb = cu1 - u_origin;
      const glm::vec2 a = wl.o + wl.e * ta, b = wl.o + wl.e * tb;
      const glm::vec3 n(wl.n, 0.0f);
      AddQuadTinted(faces, {a, cz1}, {b, cz1}, {a, cz0}, {b, cz0}, n, uv(cu0, cz1), uv(cu1, cz1), uv(cu0, cz0),
                    uv(cu1, cz0), tint, tint, tint, tint);
    }
  }
}

// Painted wall: the material's plain texture, world-continuous, on a 0.4 m grid whose vertex
// colours carry a low-frequency tone (roller laps, sheen and touch-up differences) drawn from
// value noise in the wall's own coordinates, so the wall never repeats.
void Dresser::PaintRect(uint64_t line, const WallLine& wl, float t0, float t1, float z0, float z1,
                        const DressedMaterial& m) {
  const int mat = MaterialIndex(m.name + "_painted",
                                [&] { return WallTexture(m.kind, m.color, Fnv1a(m.name, b_.seed), m.kind == "smooth" ? 128 : 256); },
                                Lin(m.color));
  Mesh& mesh = MeshOf(mat, SurfaceClass::kWall, true);
  const float u_origin = glm::dot(wl.o, wl.e);
  const uint64_t seed = Key(b_.seed, kPaint, static_cast<int64_t>(line));
  auto tone = [&](float t, float z) {
    const float u = u_origin + t;
    const float v = m.tone * (ValueNoise(seed, u, z, 1.3f, 0.9f) + 0.5f * ValueNoise(seed + 1, u, z, 0.37f, 0.31f));
    return glm::vec3(1.0f + v);
  };
  const int nt = std::max(1, static_cast<int>(std::ceil((t1 - t0) / 0.4f)));
  const int nz = std::max(1, static_cast<int>(std::ceil((z1 - z0) / 0.4f)));
  const glm::vec3 n(wl.n, 0.0f);
  for (int i = 0; i < nt; ++i)
    for (int k = 0; k < nz; ++k) {
      const float ta = t0 + (t1 - t0) * i / nt, tb = t0 + (t1 - t0) * (i + 1) / nt;
      const float za = z0 + (z1 - z0) * k / nz, zb = z0 + (z1 - z0) * (k + 1) / nz;
      const glm::vec2 a = wl.o + wl.e * ta, b = wl.o + wl.e * tb;
      auto uv = [&](float t, float z) { return glm::vec2((u_origin + t) / m.tile, -z / m.tile); };
      AddQuadTinted(mesh, {a, zb}, {b, zb}, {a, za}, {b, za}, n, uv(ta, zb), uv(tb, zb), uv(ta, za), uv(tb, za),
                    tone(ta, zb), tone(tb, zb), tone(ta, za), tone(tb, za));
    }
}

void Dresser::WallPiece(int corridor, int seg, int side, uint64_t line, const WallLine& wl, float t0, float t1,
                        bool convex0, bool convex1, float height, const std::vector<Opening>& openings,
                        const std::string& material) {
  if (t1 - t0 < 0.01f) return;  // a sliver left where two walls meet
  pieces_.push_back({corridor, seg, side, line, wl, t0, t1, height, convex0, convex1, openings, material});
  const PlanDressing& d = D(corridor);
  // Base: rubber cove base along the wall, stopping at door frames.
  const float bh = static_cast<float>(d.walls.baseboard_height);
  if (bh > 0) {
    const cv::Vec3f rgb = ColourOr(d.walls.baseboard_color, {0.07f, 0.07f, 0.07f});
    const int base = MaterialIndex(cv::format("wall_base_%02x%02x%02x", int(rgb[0] * 255), int(rgb[1] * 255), int(rgb[2] * 255)),
                                   nullptr, Lin(rgb));
    Mesh& m = MeshOf(base, SurfaceClass::kWall, false);
    std::vector<std::pair<float, float>> runs{{t0, t1}};
    for (const Opening& o : openings) Subtract(runs, o.t0 - kDoorFrame, o.t1 + kDoorFrame);
    for (auto [a, b] : runs) {
      WallRectQuad(m, wl, a, b, 0.0f, bh, 0.003f, {0, 0}, {1, 1});
      // Its top edge, 3 mm deep.
      const glm::vec2 pa = wl.o + wl.e * a, pb = wl.o + wl.e * b;
      FlatQuad(m, pa + wl.n * 0.003f, pb + wl.n * 0.003f, pa, pb, bh, 1.0f, {0, 0}, {1, 0}, {0, 1}, {1, 1});
    }
  }
  // Ceiling wall angle: a 22 mm leg on the wall and a 22 mm flange under the tiles.
  if (d.walls.wall_angle) {
    const DressedMaterial& ceil = Mat(plan_.corridors[static_cast<size_t>(corridor)].ceiling);
    const int grid = MaterialIndex("ceiling_grid", nullptr, Lin(ceil.kind == "ceiling_tile" ? ceil.joint_color : cv::Vec3f(0.93f, 0.93f, 0.91f)));
    Mesh& m = MeshOf(grid, SurfaceClass::kCeiling, false);
    WallRectQuad(m, wl, t0, t1, height - 0.022f, height, 0.002f, {0, 0}, {1, 1});
    const glm::vec2 pa = wl.o + wl.e * t0, pb = wl.o + wl.e * t1;
    FlatQuad(m, pa, pb, pa + wl.n * 0.024f, pb + wl.n * 0.024f, height - kTeeDrop, -1.0f, {0, 0}, {1, 0}, {0, 1}, {1, 1});
  }
  // Stainless corner guards on outside corners, above the base.
  const float cg = static_cast<float>(d.walls.corner_guard_height), leg = static_cast<float>(d.walls.corner_guard_leg);
  if (cg > 0 && (convex0 || convex1)) {
    const int steel = MaterialIndex("corner_guard_steel", [&] { return BrushedSteelTexture(Key(b_.seed, kTextureSeed, 7), 16, 64); },
                                    {0.72f, 0.73f, 0.74f});
    b_.world.materials[steel].specular = 0.5f;  // brushed stainless (F0 of steel ~0.55)
    b_.world.materials[steel].shininess = 20.0f;
    Mesh& m = MeshOf(steel, SurfaceClass::kWall, false);
    const float z0 = bh, z1 = std::min(height, bh + cg);
    for (int end = 0; end < 2; ++end) {
      if (!(end ? convex1 : convex0)) continue;
      const float a = end ? t1 - leg : t0, b = end ? t1 : t0 + leg;
      WallRectQuad(m, wl, a, b, z0, z1, 0.0015f, {0, 0}, {1, 1});
      const glm::vec2 p = wl.o + wl.e * (end ? t1 : t0);
      AddFixture("corner_guard", glm::vec3(p, (z0 + z1) / 2), std::atan2(wl.n.y, wl.n.x), {leg, z1 - z0, 0.0015f},
                 corridor);
    }
  }
}

void Dresser::Occupy(int seg, int side, float t0, float t1, float z0, float z1, const std::string& kind) {
  taken_[{seg, side}].push_back({t0, t1, z0, z1, kind});
}

bool Dresser::Free(int seg, int side, float t0, float t1, float z0, float z1) const {
  constexpr float kGap = 0.03f;  // m between fixtures
  const auto it = taken_.find({seg, side});
  if (it != taken_.end())
    for (const Taken& x : it->second)
      if (t0 < x.t1 + kGap && t1 > x.t0 - kGap && z0 < x.z1 + kGap && z1 > x.z0 - kGap) return false;
  // On some kept piece of this wall, clear of door openings and their frames.
  for (const Piece& p : pieces_) {
    if (p.seg != seg || p.side != side || t0 < p.t0 + 0.02f || t1 > p.t1 - 0.02f) continue;
    bool clear = z1 < p.height - 0.03f;
    for (const Opening& o : p.openings)
      clear = clear && !(t0 < o.t1 + kDoorFrame + 0.04f && t1 > o.t0 - kDoorFrame - 0.04f && z0 < o.height + kDoorFrame + 0.04f);
    if (clear) return true;
  }
  return false;
}

bool Dresser::PlaceOnWall(int seg, int side, float t, float w, float z, float h, float max_shift, float* placed) {
  for (int k = 0; k * 0.05f <= max_shift + 1e-6f; ++k)
    for (const int sign : {1, -1}) {
      if (k == 0 && sign < 0) continue;
      const float c = t + sign * k * 0.05f;
      if (!Free(seg, side, c - w / 2, c + w / 2, z - h / 2, z + h / 2)) continue;
      Occupy(seg, side, c - w / 2, c + w / 2, z - h / 2, z + h / 2, "fixture");
      *placed = c;
      return true;
    }
  return false;
}

// s along the centre line from the first point; the first and last segments' walls reach
// half a width past the ends (to the end walls).
bool Dresser::AlongToWall(int corridor, float s, int* seg, float* t) const {
  const Corridor& c = corridors_.at(static_cast<size_t>(corridor));
  for (int si : c.segments) {
    const Segment& sg = segs_[si];
    if (s <= sg.s0 + sg.len + 1e-5f || si == c.segments.back()) {
      *seg = si;
      const float lo = si == c.segments.front() ? -sg.width * 0.5f : 0.0f;
      const float hi = si == c.segments.back() ? sg.len + sg.width * 0.5f : sg.len;
      *t = std::clamp(s - sg.s0, lo, hi) + sg.width * 0.5f;
      return true;
    }
  }
  return false;
}

// A box on a wall: its front face textured (upright for a viewer facing the wall), its sides
// in the body colour; a ground-truth fixture.
void Dresser::WallBox(const std::string& kind, int corridor, int seg, int side, float t, float z, glm::vec3 size,
                      int face_material, int body_material) {
  const WallLine wl = WallLineOf(segs_[seg], side);
  const glm::vec2 c = wl.o + wl.e * t;
  const glm::vec2 right = glm::vec2(glm::cross(glm::vec3(-wl.n, 0.0f), glm::vec3(0, 0, 1)));
  const float hw = size.x / 2, hh = size.y / 2, dp = size.z;
  AddPanel(MeshOf(face_material, SurfaceClass::kFixture), c - right * hw, right, size.x, z - hh, z + hh, wl.n, dp);
  Mesh& body = MeshOf(body_material, SurfaceClass::kFixture);
  const glm::vec3 n3(wl.n, 0.0f), r3(right, 0.0f), up(0, 0, 1);
  const glm::vec3 cf(c + wl.n * (dp / 2), z);
  for (const int s : {-1, 1}) {
    const glm::vec3 o = cf + r3 * (s * hw);  // side faces
    AddQuad(body, o - n3 * (dp / 2) + up * hh, o + n3 * (dp / 2) + up * hh, o - n3 * (dp / 2) - up * hh,
            o + n3 * (dp / 2) - up * hh, r3 * float(s), {0, 0}, {1, 0}, {0, 1}, {1, 1});
    const glm::vec3 q = cf + up * (s * hh);  // top and bottom
    AddQuad(body, q - n3 * (dp / 2) - r3 * hw, q - n3 * (dp / 2) + r3 * hw, q + n3 * (dp / 2) - r3 * hw,
            q + n3 * (dp / 2) + r3 * hw, up * float(s), {0, 0}, {1, 0}, {0, 1}, {1, 1});
  }
  AddFixture(kind, glm::vec3(c + wl.n * (dp / 2), z), std::atan2(wl.n.y, wl.n.x), size, corridor);
}

void Dresser::PlaceWallFixtures() {
  const uint64_t seed = b_.seed;
  auto mat = [&](const std::string& name, std::function<cv::Mat()> tex, glm::vec3 c) { return MaterialIndex(name, tex, c); };
  const int plate_body = mat("fixture_ivory", nullptr, {0.93f, 0.91f, 0.85f});
  const int red_body = mat("fixture_red", nullptr, {0.72f, 0.08f, 0.08f});
  const int grey_body = mat("fixture_grey", nullptr, {0.62f, 0.63f, 0.63f});
  const int dark_body = mat("fixture_dark", nullptr, {0.18f, 0.18f, 0.18f});
  const int switch_face = mat("switch_plate", [] { return WallPlateTexture(false, 28, 46); }, {0.93f, 0.91f, 0.85f});
  const int outlet_face = mat("outlet_plate", [] { return WallPlateTexture(true, 28, 46); }, {0.93f, 0.91f, 0.85f});
  const int reader_face = mat("card_reader", [] { return CardReaderTexture(24, 40); }, {0.18f, 0.18f, 0.18f});
  const int pull_face = mat("pull_station", [] { return PullStationTexture(64, 84); }, {0.72f, 0.08f, 0.08f});
  const int strobe_face = mat("strobe", [] { return StrobeTexture(64, 64); }, {0.72f, 0.08f, 0.08f});
  const int thermo_face = mat("thermostat", [] { return ThermostatTexture(40, 56); }, {0.88f, 0.86f, 0.8f});
  const int panel_face = mat("electrical_panel", [] { return PanelDoorTexture(96, 168); }, {0.66f, 0.66f, 0.65f});
  const int cabinet_face = mat("wall_cabinet", [] { return CabinetTexture(80, 110); }, {0.92f, 0.93f, 0.93f});
  const int cabinet_body = mat("fixture_white", nullptr, {0.9f, 0.91f, 0.91f});

  // Beside doors: light switch and card reader on the latch side.
  for (const DoorSite& ds : doors_) {
    if (!Dressed(ds.corridor)) continue;
    const PlanDressing& d = D(ds.corridor);
    Draw r(Key(seed, kWallItem, ds.door, 1));
    const float dir = ds.hinge_end ? -1.0f : 1.0f;
    const float edge = (ds.hinge_end ? ds.t0 : ds.t1) + dir * kDoorFrame;  // outer edge of the frame
    float t = 0;
    const bool reader = r.Chance(d.fixtures.card_reader_fraction);
    const bool sw = r.Chance(d.fixtures.switch_fraction);
    if (reader && PlaceOnWall(ds.seg, ds.side, edge + dir * 0.09f, 0.05f, 1.07f, 0.08f, 0.2f, &t))
      WallBox("card_reader", ds.corridor, ds.seg, ds.side, t, 1.07f, {0.05f, 0.08f, 0.02f}, reader_face, dark_body);
    const float zs = static_cast<float>(d.fixtures.switch_height);
    if (sw && PlaceOnWall(ds.seg, ds.side, edge + dir * (0.15f + 0.035f), 0.07f, zs, 0.114f, 0.3f, &t)) {
      WallBox("light_switch", ds.corridor, ds.seg, ds.side, t, zs, {0.07f, 0.114f, 0.006f}, switch_face, plate_body);
      if (r.Chance(d.walls.grime))
        grime_.push_back({ds.seg, ds.side, t, zs, 0.16f + 0.1f * r.U()});
    }
  }
  for (size_t ci = 0; ci < corridors_.size(); ++ci) {
    const int c = static_cast<int>(ci);
    if (!Dressed(c)) continue;
    const PlanDressing& d = D(c);
    const Corridor& cor = corridors_[ci];
    const float len = cor.length;
    Draw r(Key(seed, kWallItem, c, 2));
    auto place = [&](const std::string& kind, float s, int side, glm::vec3 size, float z, int face, int body,
                     float max_shift) {
      int seg = 0;
      float t = 0, placed = 0;
      if (!AlongToWall(c, s, &seg, &t)) return false;
      if (!PlaceOnWall(seg, side, t, size.x, z, size.y, max_shift, &placed)) return false;
      WallBox(kind, c, seg, side, placed, z, size, face, body);
      return true;
    };
    // Pull stations within 5 ft of each exit (the open ends and the exit signs) and
    // within 200 ft of travel of every point (NFPA 72 17.14.8).
    std::vector<float> pulls;
    const float zp = static_cast<float>(d.fixtures.pull_station_height);
    auto pull_at = [&](float s, int side) {
      for (float q : pulls)
        if (std::fabs(q - s) < 3.0f) return;
      if (place("pull_station", s, side, {0.10f, 0.13f, 0.045f}, zp, pull_face, red_body, 0.5f)) pulls.push_back(s);
    };
    // An end is an exit when its end wall was built (not dropped inside another corridor).
    bool open_start = false, open_end = false;
    for (const Piece& p : pieces_) {
      open_start |= p.side == 2 && p.seg == cor.segments.front();
      open_end |= p.side == 3 && p.seg == cor.segments.back();
    }
    const float half = cor.width / 2;  // the end walls lie half a width past the ends
    if (open_start) pull_at(std::min(1.0f - half, len / 2), r.Below(2));
    if (open_end) pull_at(std::max(len + half - 1.0f, len / 2), r.Below(2));
    std::vector<std::pair<float, int>> signs;  // (s along, side) of this corridor's exit signs
    for (const auto& [key, list] : taken_)
      for (const Taken& x : list) {
        if (x.kind != "exit_sign" || segs_[key.first].corridor != c || key.second > 1) continue;
        const Segment& sg = segs_[key.first];
        signs.emplace_back(sg.s0 + (x.t0 + x.t1) / 2 - sg.width / 2, key.second);
      }
    for (const auto& [s, side] : signs) pull_at(std::clamp(s + 0.8f, 0.0f, len), side);
    for (float s = 61.0f; s < len - 61.0f; s += 61.0f) pull_at(s, r.Below(2));
    // Horn/strobes: within 15 ft of each end, at most `strobe_spacing` apart (NFPA 72 18.5.5).
    {
      const float end = 4.57f, spacing = static_cast<float>(d.fixtures.strobe_spacing);
      std::vector<float> at;
      if (len <= 2 * end + 0.5f) {
        at.push_back(len / 2);  // one covers both ends
      } else {
        const int n = static_cast<int>(std::ceil((len - 2 * end) / spacing - 1e-4f));
        for (int k = 0; k <= n; ++k) at.push_back(end + k * (len - 2 * end) / n);
      }
      int side = r.Below(2);
      for (float s : at) {
        place("strobe", s, side, {0.13f, 0.13f, 0.05f}, static_cast<float>(d.fixtures.strobe_height), strobe_face, red_body, 1.0f);
        side = 1 - side;
      }
    }
    // Thermostats, panelboards and wall access doors: about their spacing apart, seeded sides.
    for (float s : Spaced(len, static_cast<float>(d.fixtures.thermostat_spacing), false))
      place("thermostat", s + r.U(-1, 1), r.Below(2), {0.09f, 0.12f, 0.03f}, static_cast<float>(d.fixtures.thermostat_height),
            thermo_face, plate_body, 1.5f);
    for (float s : Spaced(len, static_cast<float>(d.fixtures.panel_spacing), false))
      place("electrical_panel", s + r.U(-2, 2), r.Below(2), {0.51f, 0.91f, 0.012f}, 1.98f - 0.455f, panel_face, grey_body, 2.5f);
    for (float s : Spaced(len, static_cast<float>(d.fixtures.cabinet_spacing), false))
      place("wall_cabinet", s + r.U(-2, 2), r.Below(2), {0.41f, 0.56f, 0.10f}, 1.19f, cabinet_face, cabinet_body, 3.0f);
    for (float s : Spaced(len, static_cast<float>(d.fixtures.access_panel_spacing), false)) {
      const int side = r.Below(2);
      int seg = 0;
      float t = 0;
      if (!AlongToWall(c, s + r.U(-2, 2), &seg, &t)) continue;
      // Painted like the wall it is set in.
      const std::string wall = side == 0 ? plan_.corridors[ci].left : plan_.corridors[ci].right;
      const cv::Vec3f rgb = Mat(wall).color;
      const int face = mat("wall_access_door_" + wall, [rgb] { return AccessDoorTexture(rgb, 64); }, Lin(rgb));
      float placed = 0;
      if (PlaceOnWall(seg, side, t, 0.305f, 2.1f, 0.305f, 2.0f, &placed))
        WallBox("wall_access_panel", c, seg, side, placed, 2.1f, {0.305f, 0.305f, 0.008f}, face, face);
    }
  }
  // Outlets along every free run of dressed wall (NEC 210.52(A) spacing), both sides.
  for (const Piece& p : pieces_) {
    if (p.side > 1 || !Dressed(p.corridor)) continue;
    const PlanDressing& d = D(p.corridor);
    std::vector<std::pair<float, float>> runs{{p.t0, p.t1}};
    for (const Opening& o : p.openings) Subtract(runs, o.t0 - kDoorFrame, o.t1 + kDoorFrame);
    const float z = static_cast<float>(d.fixtures.outlet_height);
    for (auto [a, b] : runs) {
      if (b - a < 0.6f) continue;
      for (float s : Spaced(b - a, static_cast<float>(d.fixtures.outlet_spacing), true)) {
        float placed = 0;
        if (PlaceOnWall(p.seg, p.side, a + s, 0.07f, z, 0.114f, 0.4f, &placed))
          WallBox("outlet", p.corridor, p.seg, p.side, placed, z, {0.07f, 0.114f, 0.006f}, outlet_face, plate_body);
      }
    }
  }
}

// Handrails (ADA 505): a 1.5 in rail 1.5 in off the wall, its top at handrail_height, on
// brackets at most 1.2 m apart (manufacturers' spacing), returned to the wall at its ends,
// broken at every door.
void Dresser::PlaceHandrails() {
  for (const Piece& p : pieces_) {
    if (p.side > 1 || !Dressed(p.corridor)) continue;
    const auto h = D(p.corridor).fixtures.handrails;
    using H = PlanDressing::Fixtures::Handrails;
    if (h == H::kNone || (h == H::kLeft && p.side != 0) || (h == H::kRight && p.side != 1)) continue;
    const int rail = MaterialIndex("handrail_vinyl", nullptr, {0.74f, 0.68f, 0.56f});
    const int bracket = MaterialIndex("handrail_bracket", nullptr, {0.7f, 0.71f, 0.72f});
    Mesh& m = MeshOf(rail, SurfaceClass::kFixture, true);
    Mesh& bm = MeshOf(bracket, SurfaceClass::kFixture, false);
    constexpr float kR = 0.019f, kOff = 0.038f + 0.019f;
    const float z = static_cast<float>(D(p.corridor).fixtures.handrail_height) - kR;
    std::vector<std::pair<float, float>> runs{{p.t0, p.t1}};
    for (const Opening& o : p.openings) Subtract(runs, o.t0 - kDoorFrame - 0.05f, o.t1 + kDoorFrame + 0.05f);
    for (auto [a, b] : runs) {
      a += 0.1f;
      b -= 0.1f;
      if (b - a < 0.4f) continue;
      auto at = [&](float t, float off) { return glm::vec3(p.wl.o + p.wl.e * t + p.wl.n * off, z); };
      AddTube(m, at(a, kOff), at(b, kOff), kR, 10);
      for (const float t : {a, b}) AddTube(m, at(t, 0.0f), at(t, kOff), kR, 10, false);  // returned to the wall
      const int n = std::max(1, static_cast<int>(std::ceil((b - a) / 1.2f)));
      for (int k = 1; k < n; ++k) {
        const float t = a + (b - a) * k / n;
        AddTube(bm, at(t, 0.0f) - glm::vec3(0, 0, 0.03f), at(t, kOff) - glm::vec3(0, 0, 0.01f), 0.006f, 6);
      }
      const glm::vec2 c = p.wl.o + p.wl.e * ((a + b) / 2) + p.wl.n * (kOff / 2);
      AddFixture("handrail", glm::vec3(c, z), std::atan2(p.wl.n.y, p.wl.n.x), {b - a, 2 * kR, kOff + kR}, p.corridor);
    }
  }
}

void Dresser::Decal(Mesh& m, const WallLine& wl, float t, float z, float w, float h, float offset, DecalKind kind,
                    bool flip) {
  const int k = static_cast<int>(kind);
  const float u0 = (k % 4 + (flip ? 1.0f : 0.0f)) / 4.0f, u1 = (k % 4 + (flip ? 0.0f : 1.0f)) / 4.0f;
  const float v0 = (k / 4) / 4.0f, v1 = (k / 4 + 1) / 4.0f;
  WallRectQuad(m, wl, t - w / 2, t + w / 2, z - h / 2, z + h / 2, offset, {u0, v0}, {u1, v1});
}

// Wear decals on every dressed wall piece, kept off door openings: the grime band above the
// base, scuffs low on the wall, stains, paint runs on painted block, touch-up patches, and
// hand grime around switches.
void Dresser::PlaceDecals() {
  const int atlas = MaterialIndex("wall_decals", [&] { return DecalAtlas(Key(b_.seed, kTextureSeed, 11)); }, {1, 1, 1});
  b_.world.materials[atlas].blend = Material::Blend::kMultiply;
  Mesh& m = MeshOf(atlas, SurfaceClass::kOther, false);
  auto clear_of_doors = [](const Piece& p, float t0, float t1, float z0) {
    for (const Opening& o : p.openings)
      if (t0 < o.t1 + kDoorFrame && t1 > o.t0 - kDoorFrame && z0 < o.height + kDoorFrame) return false;
    return t0 >= p.t0 && t1 <= p.t1;
  };
  for (size_t pi = 0; pi < pieces_.size(); ++pi) {
    const Piece& p = pieces_[pi];
    if (!Dressed(p.corridor)) continue;
    const PlanDressing& d = D(p.corridor);
    Draw r(Key(b_.seed, kDecalDraw, static_cast<int64_t>(p.line), static_cast<int64_t>(std::lround(p.t0 * 1000))));
    const float bh = static_cast<float>(d.walls.baseboard_height);
    const float len = p.t1 - p.t0;
    // Grime band: a strip over each run between doors, its strength baked into its texture.
    if (d.walls.dirt > 0) {
      const int pct = static_cast<int>(std::lround(d.walls.dirt * 100));
      const int dirt = MaterialIndex(cv::format("wall_dirt_%03d", pct), [&] {
        cv::Mat t = DirtBandTexture(Key(b_.seed, kTextureSeed, 12), 256, 32);
        cv::Mat f;
        t.convertTo(f, CV_32FC3, 1.0 / 255);
        f = cv::Scalar(1, 1, 1) - (cv::Scalar(1, 1, 1) - f) * d.walls.dirt;
        f.convertTo(t, CV_8UC3, 255.0);
        return t;
      }, {1, 1, 1});
      b_.world.materials[dirt].blend = Material::Blend::kMultiply;
      Mesh& dm = MeshOf(dirt, SurfaceClass::kOther, false);
      std::vector<std::pair<float, float>> runs{{p.t0, p.t1}};
      for (const Opening& o : p.openings) Subtract(runs, o.t0 - kDoorFrame, o.t1 + kDoorFrame);
      const float phase = r.U(0, 4);
      const float u_origin = glm::dot(p.wl.o, p.wl.e);
      for (auto [a, b] : runs)
        WallRectQuad(dm, p.wl, a, b, bh, bh + 0.3f, kDecalOffset, {(u_origin + a) / 2.5f + phase, 0},
                     {(u_origin + b) / 2.5f + phase, 1});
    }
    // Counted decals: floor(density * length + U) of each, placed uniformly and kept off doors.
    auto count = [&](double per_m) { return static_cast<int>(std::floor(per_m * len + r.U())); };
    struct Spec { double per_m; float z0, z1, w0, w1, aspect0, aspect1; DecalKind kinds[3]; int nkinds; bool block_only; };
    const Spec specs[] = {
        {d.walls.scuffs_per_m, bh + 0.03f, 1.0f, 0.12f, 0.5f, 0.3f, 0.6f, {DecalKind::kScuff0, DecalKind::kScuff1, DecalKind::kScuff2}, 3, false},
        {d.walls.stains_per_m, 0.3f, p.height - 0.3f, 0.1f, 0.35f, 0.8f, 1.2f, {DecalKind::kStain0, DecalKind::kStain1, DecalKind::kStain0}, 2, false},
        {d.walls.drips_per_m, 1.0f, p.height - 0.3f, 0.06f, 0.12f, 2.5f, 4.0f, {DecalKind::kDrip0, DecalKind::kDrip1, DecalKind::kDrip0}, 2, true},
        {d.walls.touchups_per_m, 0.5f, p.height - 0.4f, 0.25f, 0.6f, 0.6f, 1.4f, {DecalKind::kTouchup0, DecalKind::kTouchup1, DecalKind::kTouchup0}, 2, false},
    };
    for (const Spec& s : specs) {
      if (s.block_only && Mat(p.material).kind != "cinder_block") continue;
      const int n = count(s.per_m);
      for (int i = 0; i < n; ++i) {
        const float w = r.U(s.w0, s.w1), h = w * r.U(s.aspect0, s.aspect1);
        const float t = r.U(p.t0 + w / 2, p.t1 - w / 2);
        // Scuffs cluster low: z from the base up, quadratically more likely near it.
        const float u = r.U();
        const float z = s.kinds[0] == DecalKind::kScuff0 ? s.z0 + h / 2 + (s.z1 - s.z0) * u * u : r.U(s.z0 + h / 2, s.z1 - h / 2);
        const DecalKind kind = s.kinds[r.Below(s.nkinds)];
        const bool flip = r.Chance(0.5);
        if (w > len || !clear_of_doors(p, t - w / 2, t + w / 2, z - h / 2)) continue;
        Decal(m, p.wl, t, z, w, h, kDecalOffset, kind, flip);
      }
    }
  }
  // Hand grime around light switches.
  for (const auto& g : grime_) {
    const WallLine wl = WallLineOf(segs_[g.seg], g.side);
    Decal(m, wl, g.t, g.z, g.size, g.size, kDecalOffset, (static_cast<int>(g.t * 100) & 1) ? DecalKind::kSmudge0 : DecalKind::kSmudge1,
          false);
  }
}

void Dresser::Finish() {
  PlaceWallFixtures();
  PlaceHandrails();
  PlaceDecals();
  for (Mesh& m : b_.world.meshes)
    if (!m.colors.empty()) PadColors(m);
}

// ---------------------------------------------------------------------------------------
// Floors and ceilings

// The parts of `rect` (local frame of segment `seg`) that no earlier segment covers: exact
// where the earlier segment is parallel or perpendicular (rectangle subtraction), else a
// part is dropped when its centre lies inside the earlier segment.
std::vector<Rect4> Dresser::Owned(int seg, Rect4 rect) const {
  const Segment& s = segs_[seg];
  std::vector<Rect4> parts{rect};
  for (int j = 0; j < seg && !parts.empty(); ++j) {
    const Segment& o = segs_[j];
    const float c = std::fabs(glm::dot(o.d, s.d));
    std::vector<Rect4> next;
    if (c > 1 - 1e-4f || c < 1e-4f) {
      // The earlier rectangle in this frame (axis-aligned here).
      float x0 = 1e9f, x1 = -1e9f, y0 = 1e9f, y1 = -1e9f;
      const glm::vec2 org = LocalOrigin(s);
      for (const float along : {-o.width / 2, o.len + o.width / 2})
        for (const float across : {-o.width / 2, o.width / 2}) {
          const glm::vec2 p = o.a + o.d * along + o.left * across - org;
          const float x = glm::dot(p, s.d), y = glm::dot(p, s.left);
          x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
        }
      for (const Rect4& r : parts) SubtractRect(r, {x0, x1, y0, y1}, &next);
    } else {
      for (const Rect4& r : parts) {
        const glm::vec2 p = ToWorld(s, (r[0] + r[1]) / 2, (r[2] + r[3]) / 2) - o.a;
        const float along = glm::dot(p, o.d), across = glm::dot(p, o.left);
        if (!(along > -o.width / 2 && along < o.len + o.width / 2 && std::fabs(across) < o.width / 2)) next.push_back(r);
      }
    }
    parts.swap(next);
  }
  return parts;
}

void Dresser::FloorAndCeiling(int seg) {
  Floor(seg);
  Ceiling(seg);
}

// Floors: vinyl tiles on a seam-coloured backing (the collision surface); each tile a quad
// with its own variant, quarter turn and tone, darker and duller in the traffic lane. Other
// floor kinds: the plain texture on the owned parts.
void Dresser::Floor(int seg) {
  const Segment& s = segs_[seg];
  const PlanCorridor& pc = plan_.corridors[static_cast<size_t>(s.corridor)];
  const DressedMaterial& m = Mat(pc.floor);
  const PlanDressing& d = D(s.corridor);
  const float W = s.width, Lx = s.len + W;
  const std::vector<Rect4> owned = Owned(seg, {0.0f, Lx, -W / 2, W / 2});
  const glm::vec2 org = LocalOrigin(s);
  auto corner = [&](float x, float y) { return ToWorld(s, x, y); };
  if (m.kind != "floor_tile") {
    const int mat = MaterialIndex(m.name + "_painted",
                                  [&] { return WallTexture(m.kind, m.color, Fnv1a(m.name, b_.seed), m.kind == "smooth" ? 128 : 256); },
                                  Lin(m.color));
    Mesh& mesh = MeshOf(mat, SurfaceClass::kFloor, true);
    for (const Rect4& r : owned) {
      auto uv = [&](glm::vec2 p) { return glm::vec2(p.x / m.tile, -p.y / m.tile); };
      const glm::vec2 p00 = corner(r[0], r[3]), p10 = corner(r[1], r[3]), p01 = corner(r[0], r[2]), p11 = corner(r[1], r[2]);
      FlatQuad(mesh, p00, p10, p01, p11, 0.0f, 1.0f, uv(p00), uv(p10), uv(p01), uv(p11));
    }
    return;
  }
  const uint64_t seed = b_.seed;
  const int px = std::max(8, static_cast<int>(std::lround(m.element.x * 420)));
  const int py = std::max(8, static_cast<int>(std::lround(m.element.y * 420)));
  const AtlasLayout atlas = MakeLayout(m.variants, px, py);
  const int tiles = MaterialIndex(m.name + "_tiles",
                                  [&] { return FloorTileAtlas(m.color, atlas, Key(seed, kTextureSeed, Fnv1a(m.name))); },
                                  {1, 1, 1});
  b_.world.materials[tiles].specular = m.specular;
  b_.world.materials[tiles].shininess = m.shininess;
  const int seams = MaterialIndex(m.name + "_seams", nullptr, Lin(m.joint_color));
  Mesh& back = MeshOf(seams, SurfaceClass::kFloor, true);
  for (const Rect4& r : owned)
    FlatQuad(back, corner(r[0], r[3]), corner(r[1], r[3]), corner(r[0], r[2]), corner(r[1], r[2]), 0.0f, 1.0f, {0, 0},
             {1, 0}, {0, 1}, {1, 1});
  Mesh& faces = MeshOf(tiles, SurfaceClass::kFloor, false);
  // Tile lines at world-aligned multiples of the element along d and left.
  const float ex = m.element.x, ey = m.element.y;
  const float ox = glm::dot(org, s.d), oy = glm::dot(org, s.left);
  const float wear = static_cast<float>(d.floor.wear);
  for (const Rect4& r : owned) {
    for (int64_t i = static_cast<int64_t>(std::floor((ox + r[0]) / ex)); i * ex < ox + r[1] - 1e-5f; ++i)
      for (int64_t j = static_cast<int64_t>(std::floor((oy + r[2]) / ey)); j * ey < oy + r[3] - 1e-5f; ++j) {
        const float fx0 = i * ex - ox + m.joint / 2, fx1 = (i + 1) * ex - ox - m.joint / 2;
        const float fy0 = j * ey - oy + m.joint / 2, fy1 = (j + 1) * ey - oy - m.joint / 2;
        const float x0 = std::max(fx0, r[0]), x1 = std::min(fx1, r[1]), y0 = std::max(fy0, r[2]), y1 = std::min(fy1, r[3]);
        if (x1 - x0 < 1e-4f || y1 - y0 < 1e-4f) continue;
        Draw dr(Key(seed, kFloorTile, seg, i, j));
        const int variant = dr.Below(m.variants), turn = dr.Below(4);
        const float yc = (y0 + y1) / 2;
        const float lane = std::exp(-(yc * yc) / (0.3f * W * W * 0.25f));  // 1 on the centre line
        const float tone = std::clamp(1.0f + m.tone * dr.N(), 0.5f, 1.5f) * (1.0f - 0.07f * wear * lane);
        const glm::vec3 tint(tone * 0.995f, tone, tone * (1.0f - 0.02f * wear * lane));
        auto uv = [&](float x, float y) { return CellUv(atlas, variant, (x - fx0) / (fx1 - fx0), (fy1 - y) / (fy1 - fy0), turn, false); };
        FlatQuad(faces, corner(x0, y1), corner(x1, y1), corner(x0, y0), corner(x1, y0), 0.0004f, 1.0f, uv(x0, y1),
                 uv(x1, y1), uv(x0, y0), uv(x1, y0), &tint);
      }
  }
}

// What a ceiling cell holds.
struct Dresser::Cell {
  Rect4 r;                 // local rectangle
  bool full = false;       // a whole module, owned by this segment
  int item = 0;            // 0 tile, else an ItemKind (a 2-cell troffer marks both cells)
  int device = 0;          // a small device on the tile (DeviceKind), 0 none
};

namespace {
enum ItemKind { kTile = 0, kTroffer, kSupply, kReturn, kAccess, kTaken };
enum DeviceKind { kNoDevice = 0, kSprinkler, kDetector, kSpeaker };
}  // namespace

// A drop ceiling over a segment's owned area: the grid (main runners along, cross tees
// across, a runner along every seam with an earlier segment), lay-in tiles with their
// condition, troffers on the plan's light spacing, diffusers, returns, access panels,
// sprinklers, smoke detectors and speakers, each on the codes' or our spacing. Ceiling
// kinds other than ceiling_tile get the plain ceiling and the plain lights.
void Dresser::Ceiling(int seg) {
  const Segment& s = segs_[seg];
  const PlanCorridor& pc = plan_.corridors[static_cast<size_t>(s.corridor)];
  const DressedMaterial& m = Mat(pc.ceiling);
  const PlanDressing& d = D(s.corridor);
  const PlanDressing::Ceiling& dc = d.ceiling;
  const float W = s.width, Lx = s.len + W, H = s.height;
  const uint64_t seed = b_.seed;
  auto corner = [&](float x, float y) { return ToWorld(s, x, y); };
  const std::vector<Rect4> owned = Owned(seg, {0.0f, Lx, -W / 2, W / 2});
  if (m.kind != "ceiling_tile") {
    const int mat = MaterialIndex(m.name + "_painted",
                                  [&] { return WallTexture(m.kind, m.color, Fnv1a(m.name, b_.seed), m.kind == "smooth" ? 128 : 256); },
                                  Lin(m.color));
    Mesh& mesh = MeshOf(mat, SurfaceClass::kCeiling, false);
    for (const Rect4& r : owned)
      FlatQuad(mesh, corner(r[0], r[3]), corner(r[1], r[3]), corner(r[0], r[2]), corner(r[1], r[2]), H, -1.0f,
               {0, 0}, {1, 0}, {0, 1}, {1, 1});
  }
  // Grid lines: across (y) from the corridor's centred module layout, along (x) likewise.
  const float ea = m.kind == "ceiling_tile" ? m.element.x : 0.6096f, el = m.kind == "ceiling_tile" ? m.element.y : 0.6096f;
  const std::vector<float> ys = ModuleLines(-W / 2, W / 2, ea), xs = ModuleLines(0.0f, Lx, el);
  const int ncol = static_cast<int>(ys.size()) - 1, nrow = static_cast<int>(xs.size()) - 1;
  std::vector<Cell> cells(static_cast<size_t>(ncol * nrow));
  auto cell = [&](int i, int j) -> Cell& { return cells[static_cast<size_t>(i * ncol + j)]; };
  std::vector<int> full_cols;
  for (int j = 0; j < ncol; ++j)
    if (std::fabs(ys[j + 1] - ys[j] - ea) < 1e-3f) full_cols.push_back(j);
  for (int i = 0; i < nrow; ++i)
    for (int j = 0; j < ncol; ++j) {
      Cell& c = cell(i, j);
      c.r = {xs[i], xs[i + 1], ys[j], ys[j + 1]};
      const std::vector<Rect4> parts = Owned(seg, c.r);
      c.full = std::fabs(xs[i + 1] - xs[i] - el) < 1e-3f && std::fabs(ys[j + 1] - ys[j] - ea) < 1e-3f && parts.size() == 1 &&
               std::fabs(parts[0][0] - c.r[0]) < 1e-5f && std::fabs(parts[0][1] - c.r[1]) < 1e-5f &&
               std::fabs(parts[0][2] - c.r[2]) < 1e-5f && std::fabs(parts[0][3] - c.r[3]) < 1e-5f;
    }
  auto row_at = [&](float x) {
    for (int i = 0; i < nrow; ++i)
      if (x < xs[i + 1]) return i;
    return nrow - 1;
  };
  // Finds a free full cell in column `col` (or, failing that, any full column) near row i.
  auto free_cell = [&](int i, int col, bool for_device, int* ri, int* rj) {
    std::vector<int> cols{col};
    for (int j : full_cols)
      if (j != col) cols.push_back(j);
    for (int j : cols)
      for (int k = 0; k <= 3; ++k)
        for (const int sgn : {1, -1}) {
          const int r = i + sgn * k;
          if (r < 0 || r >= nrow || (k == 0 && sgn < 0) || j < 0 || j >= ncol) continue;
          const Cell& c = cell(r, j);
          if (!c.full || c.item != kTile || (for_device && c.device != kNoDevice)) continue;
          *ri = r, *rj = j;
          return true;
        }
    return false;
  };
  const int ncenter = static_cast<int>(full_cols.size());
  Draw cr(Key(seed, kCeilingItem, seg, 0));
  // Troffers at the plan's light spacing (skipped within 1 m of another light, as undressed).
  struct Troffer { int i0, j0, i1, j1; bool two_by_four, on, parabolic; };
  std::vector<Troffer> troffers;
  if (m.kind == "ceiling_tile" && ncenter > 0) {
    const float ls = corridors_[static_cast<size_t>(s.corridor)].light_spacing;
    int k = 0;
    for (float t = ls * 0.5f; t < s.len; t += ls, ++k) {
      const glm::vec2 p = s.a + s.d * t;
      bool near = false;
      for (const auto& l : b_.world.lights) near |= glm::length(glm::vec2(l.p_W) - p) < 1.0f;
      for (const glm::vec2& q : fixture_lights_) near |= glm::length(q - p) < 1.0f;
      if (near) continue;
      fixture_lights_.push_back(p);
      Draw r(Key(seed, kLight, seg, k));
      Troffer tr{};
      tr.two_by_four = !r.Chance(dc.troffer_2x2_fraction);
      tr.on = !r.Chance(dc.lights_off_fraction);
      tr.parabolic = r.Chance(dc.parabolic_fraction);
      const int i = row_at(W / 2 + t);
      const bool even = ncenter % 2 == 0;
      const int cA = full_cols[static_cast<size_t>(even ? ncenter / 2 - 1 : ncenter / 2)];
      const int cB = even ? full_cols[static_cast<size_t>(ncenter / 2)] : cA;
      const bool square_grid = std::fabs(ea - el) < 1e-3f;
      bool placed = false;
      for (int dk = 0; dk <= 3 && !placed; ++dk)
        for (const int sgn : {1, -1}) {
          const int ri = i + sgn * dk;
          if ((dk == 0 && sgn < 0) || ri < 0 || ri >= nrow) continue;
          if (tr.two_by_four && square_grid) {
            // 2 x 4 over two modules: across the centre pair, or along the centre column.
            const int i1 = even ? ri : ri + 1, j1 = even ? cB : cA;
            if (i1 >= nrow) continue;
            Cell &a = cell(ri, cA), &b = cell(i1, j1);
            if (!a.full || !b.full || a.item || b.item) continue;
            a.item = b.item = kTroffer;
            tr.i0 = ri, tr.j0 = cA, tr.i1 = i1, tr.j1 = j1;
          } else {
            // One module: a 2 x 2 troffer (or a 2 x 4 in a 2 x 4 grid).
            const int j = even ? (r.Chance(0.5) ? cA : cB) : cA;
            Cell& a = cell(ri, j);
            if (!a.full || a.item) continue;
            a.item = kTroffer;
            tr.i0 = tr.i1 = ri, tr.j0 = tr.j1 = j;
            tr.two_by_four = !square_grid;
          }
          placed = true;
          break;
        }
      if (placed) troffers.push_back(tr);
    }
  }
  // Supply diffusers, returns (side columns first), access panels, then the small devices.
  auto place_items = [&](float spacing, bool at_most, int kind, int device, uint64_t what) {
    if (m.kind != "ceiling_tile" || full_cols.empty()) return;
    Draw r(Key(seed, kCeilingItem, seg, static_cast<int64_t>(what)));
    const int col = full_cols[static_cast<size_t>(r.Below(ncenter))];
    for (float t : Spaced(s.len, spacing, at_most)) {
      int ri = 0, rj = 0;
      if (!free_cell(row_at(W / 2 + t), col, device != kNoDevice, &ri, &rj)) continue;
      if (device != kNoDevice) cell(ri, rj).device = device;
      else cell(ri, rj).item = kind;
    }
  };
  place_items(static_cast<float>(dc.supply_spacing), false, kSupply, kNoDevice, 1);
  place_items(static_cast<float>(dc.return_spacing), false, kReturn, kNoDevice, 2);
  place_items(static_cast<float>(dc.smoke_detector_spacing), true, 0, kDetector, 3);
  place_items(static_cast<float>(dc.speaker_spacing), false, 0, kSpeaker, 4);
  place_items(static_cast<float>(dc.sprinkler_spacing), true, 0, kSprinkler, 5);
  for (Cell& c : cells)
    if (m.kind == "ceiling_tile" && c.full && c.item == kTile && c.device == kNoDevice && cr.Chance(dc.access_fraction))
      c.item = kAccess;

  // Tiles.
  if (m.kind == "ceiling_tile") {
    const int replaced = std::max(1, m.variants / 4);
    const int px = std::max(8, static_cast<int>(std::lround(el * 300))), py = std::max(8, static_cast<int>(std::lround(ea * 300)));
    const AtlasLayout atlas = MakeLayout(m.variants + replaced, px, py);
    const int tiles = MaterialIndex(m.name + "_tiles",
                                    [&] { return CeilingTileAtlas(m.color, atlas, replaced, Key(seed, kTextureSeed, Fnv1a(m.name))); },
                                    {1, 1, 1});
    Mesh& faces = MeshOf(tiles, SurfaceClass::kCeiling, false);
    const int decals = MaterialIndex("wall_decals", [&] { return DecalAtlas(Key(seed, kTextureSeed, 11)); }, {1, 1, 1});
    b_.world.materials[decals].blend = Material::Blend::kMultiply;
    Mesh& stains = MeshOf(decals, SurfaceClass::kOther, false);
    for (int i = 0; i < nrow; ++i)
      for (int j = 0; j < ncol; ++j) {
        Cell& c = cell(i, j);
        if (c.item != kTile) continue;
        Draw r(Key(seed, kCeilingTile, seg, i, j));
        const bool newer = r.Chance(dc.replaced_fraction);
        const int variant = newer ? m.variants + r.Below(replaced) : r.Below(m.variants);
        const bool flip = r.Chance(0.5), turn = r.Chance(0.5);
        const float tone = std::clamp(1.0f + m.tone * r.N(), 0.5f, 1.5f) * (newer ? 1.02f : 1.0f);
        const glm::vec3 tint(tone);
        const bool sag = c.full && c.device == kNoDevice && r.Chance(dc.sagging_fraction);
        const bool stained = r.Chance(dc.stained_fraction);
        // The whole module this (possibly cut) tile was cut from: cut tiles keep the
        // module's texture scale, their cut edge at the wall.
        Rect4 mod = c.r;
        if (c.r[1] - c.r[0] < el - 1e-3f) (i == 0 ? mod[0] : mod[1]) = i == 0 ? c.r[1] - el : c.r[0] + el;
        if (c.r[3] - c.r[2] < ea - 1e-3f) (j == 0 ? mod[2] : mod[3]) = j == 0 ? c.r[3] - ea : c.r[2] + ea;
        auto uv = [&](float x, float y) {
          return CellUv(atlas, variant, (x - mod[0]) / (mod[1] - mod[0]), (y - mod[2]) / (mod[3] - mod[2]), turn ? 2 : 0, flip);
        };
        for (const Rect4& q : Owned(seg, c.r)) {
          const float x0 = q[0], x1 = q[1], y0 = q[2], y1 = q[3];
          if (!sag) {
            FlatQuad(faces, corner(x0, y1), corner(x1, y1), corner(x0, y0), corner(x1, y0), H, -1.0f, uv(x0, y1), uv(x1, y1),
                     uv(x0, y0), uv(x1, y0), &tint);
            continue;
          }
          // Sagging: bowed to its centre, or unseated along one edge.
          const float drop = static_cast<float>(dc.sag) * (0.5f + 0.5f * r.U());
          const bool unseated = r.Chance(0.4);
          const int edge = r.Below(4);
          auto z_at = [&](float x, float y) {
            if (!unseated) return H;
            const float fx = (x - x0) / (x1 - x0), fy = (y - y0) / (y1 - y0);
            const float f = edge == 0 ? fx : edge == 1 ? 1 - fx : edge == 2 ? fy : 1 - fy;
            return H - drop * 1.6f * f;
          };
          const float xc = (x0 + x1) / 2, yc = (y0 + y1) / 2;
          const glm::vec3 pc(corner(xc, yc), unseated ? z_at(xc, yc) : H - drop);
          const glm::vec2 pts[4] = {corner(x0, y0), corner(x1, y0), corner(x1, y1), corner(x0, y1)};
          const glm::vec2 loc[4] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
          for (int e = 0; e < 4; ++e) {
            const glm::vec3 pa(pts[e], z_at(loc[e].x, loc[e].y)), pb(pts[(e + 1) % 4], z_at(loc[(e + 1) % 4].x, loc[(e + 1) % 4].y));
            glm::vec3 n = glm::normalize(glm::cross(pb - pa, pc - pa));
            if (n.z > 0) n = -n;
            PadColors(faces);
            const uint32_t base = static_cast<uint32_t>(faces.positions.size());
            faces.positions.insert(faces.positions.end(), {pa, pb, pc});
            faces.normals.insert(faces.normals.end(), {n, n, n});
            faces.uvs.insert(faces.uvs.end(), {uv(loc[e].x, loc[e].y), uv(loc[(e + 1) % 4].x, loc[(e + 1) % 4].y), uv(xc, yc)});
            faces.colors.insert(faces.colors.end(), {tint, tint, tint});
            faces.indices.insert(faces.indices.end(), {base, base + 1, base + 2});
          }
        }
        if (stained && c.full && !sag) {
          // A water stain somewhere on the tile, a quarter turn at random.
          const float size = r.U(0.25f, 0.55f) * std::min(el, ea);
          const float xc = r.U(c.r[0] + size / 2, c.r[1] - size / 2), yc = r.U(c.r[2] + size / 2, c.r[3] - size / 2);
          const int kind = static_cast<int>(r.Chance(0.5) ? DecalKind::kWaterStain0 : DecalKind::kWaterStain1);
          const glm::vec2 uv0((kind % 4) / 4.0f, (kind / 4) / 4.0f), uv1((kind % 4 + 1) / 4.0f, (kind / 4 + 1) / 4.0f);
          FlatQuad(stains, corner(xc - size / 2, yc + size / 2), corner(xc + size / 2, yc + size / 2),
                   corner(xc - size / 2, yc - size / 2), corner(xc + size / 2, yc - size / 2), H - 0.0008f, -1.0f, uv0,
                   {uv1.x, uv0.y}, {uv0.x, uv1.y}, uv1);
        }
      }
    // The grid: main runners along x at interior column lines, cross tees at interior row
    // lines, and a runner on every seam with an earlier segment.
    const int grid = MaterialIndex("ceiling_grid", nullptr, Lin(m.joint_color));
    Mesh& gm = MeshOf(grid, SurfaceClass::kCeiling, false);
    const float hw = m.joint / 2;
    std::vector<Rect4> strips;
    for (int j = 1; j < ncol; ++j) strips.push_back({0.0f, Lx, ys[j] - hw, ys[j] + hw});
    for (int i = 1; i < nrow; ++i) strips.push_back({xs[i] - hw, xs[i] + hw, -W / 2, W / 2});
    for (const Rect4& q : owned) {
      // Seams: owned-part edges that are not this segment's own boundary.
      if (q[0] > 1e-4f) strips.push_back({q[0], q[0] + 2 * hw, q[2], q[3]});
      if (q[1] < Lx - 1e-4f) strips.push_back({q[1] - 2 * hw, q[1], q[2], q[3]});
      if (q[2] > -W / 2 + 1e-4f) strips.push_back({q[0], q[1], q[2], q[2] + 2 * hw});
      if (q[3] < W / 2 - 1e-4f) strips.push_back({q[0], q[1], q[3] - 2 * hw, q[3]});
    }
    // None under a troffer (the fixture spans the module lines it replaces).
    std::vector<Rect4> fixtures;
    for (const Troffer& tr : troffers) {
      const Rect4& a = cell(tr.i0, tr.j0).r;
      const Rect4& b = cell(tr.i1, tr.j1).r;
      fixtures.push_back({std::min(a[0], b[0]) + hw, std::max(a[1], b[1]) - hw, std::min(a[2], b[2]) + hw, std::max(a[3], b[3]) - hw});
    }
    for (const Rect4& st : strips)
      for (const Rect4& q0 : Owned(seg, st)) {
        std::vector<Rect4> pieces{q0};
        for (const Rect4& f : fixtures) {
          std::vector<Rect4> next;
          for (const Rect4& q : pieces) SubtractRect(q, f, &next);
          pieces.swap(next);
        }
        for (const Rect4& q : pieces)
        FlatQuad(gm, corner(q[0], q[3]), corner(q[1], q[3]), corner(q[0], q[2]), corner(q[1], q[2]), H - kTeeDrop, -1.0f,
                 {0, 0}, {1, 0}, {0, 1}, {1, 1});
      }
  }

  // Items.
  const int white = MaterialIndex("fixture_white_metal", nullptr, {0.92f, 0.92f, 0.9f});
  Mesh& wm = MeshOf(white, SurfaceClass::kFixture);
  const float yaw = std::atan2(s.d.y, s.d.x);
  auto box_item = [&](const Rect4& r, int face_mat, float drop) {
    // A flat item face (a flange at drop below the tiles) over the cell.
    FlatQuad(MeshOf(face_mat, SurfaceClass::kFixture), corner(r[0], r[3]), corner(r[1], r[3]), corner(r[0], r[2]),
             corner(r[1], r[2]), H - drop, -1.0f, {0, 0}, {1, 0}, {0, 1}, {1, 1});
  };
  for (const Troffer& tr : troffers) {
    const Rect4& a = cell(tr.i0, tr.j0).r;
    const Rect4& b = cell(tr.i1, tr.j1).r;
    const Rect4 r{std::min(a[0], b[0]), std::max(a[1], b[1]), std::min(a[2], b[2]), std::max(a[3], b[3])};
    const float fl = 0.025f;  // flange width, m
    // Flange ring, the recessed lens and its reveal.
    const Rect4 in{r[0] + fl, r[1] - fl, r[2] + fl, r[3] - fl};
    for (const Rect4& q : std::vector<Rect4>{{r[0], r[1], r[2], in[2]}, {r[0], r[1], in[3], r[3]}, {r[0], in[0], in[2], in[3]}, {in[1], r[1], in[2], in[3]}})
      FlatQuad(wm, corner(q[0], q[3]), corner(q[1], q[3]), corner(q[0], q[2]), corner(q[1], q[2]), H - kFixtureDrop, -1.0f,
               {0, 0}, {1, 0}, {0, 1}, {1, 1});
    const float lens_z = H + 0.015f;
    const glm::vec2 q00 = corner(in[0], in[2]), q10 = corner(in[1], in[2]), q11 = corner(in[1], in[3]), q01 = corner(in[0], in[3]);
    const glm::vec2 ring[4] = {q00, q10, q11, q01};
    for (int e = 0; e < 4; ++e) {
      const glm::vec2 pa = ring[e], pb = ring[(e + 1) % 4];
      const glm::vec2 mid = (pa + pb) * 0.5f, ctr = corner((in[0] + in[1]) / 2, (in[2] + in[3]) / 2);
      const glm::vec3 n(glm::normalize(ctr - mid), 0.0f);
      AddQuad(wm, {pa, lens_z}, {pb, lens_z}, {pa, H - kFixtureDrop}, {pb, H - kFixtureDrop}, n, {0, 0}, {1, 0}, {0, 1}, {1, 1});
    }
    const bool across = std::fabs((in[3] - in[2]) - (in[1] - in[0])) > 0.1f && (in[3] - in[2]) > (in[1] - in[0]);
    const std::string lens_name = std::string("troffer_") + (tr.parabolic ? "parabolic" : "prismatic") + (tr.on ? "" : "_off");
    const bool parabolic = tr.parabolic, on = tr.on;
    const int lens = MaterialIndex(lens_name, [parabolic, on] {
      cv::Mat t = TrofferTexture(parabolic, 3, 6, 48, 96);
      if (!on) t.convertTo(t, CV_8UC3, 0.62);
      return t;
    }, on ? glm::vec3(1.0f, 0.98f, 0.93f) : glm::vec3(0.6f), on ? (parabolic ? 0.85f : 1.0f) : 0.0f);
    // The lens texture is 2 x 4 (v along the long side); a 2 x 2 uses its half.
    const float vmax = tr.i0 == tr.i1 && tr.j0 == tr.j1 && std::fabs(el - ea) < 1e-3f ? 0.5f : 1.0f;
    glm::vec2 u00{0, 0}, u10{1, 0}, u01{0, vmax}, u11{1, vmax};
    if (!across) u00 = {0, 0}, u10 = {0, vmax}, u01 = {1, 0}, u11 = {1, vmax};
    FlatQuad(MeshOf(lens, SurfaceClass::kFixture), q01, q11, q00, q10, lens_z, -1.0f, u00, u10, u01, u11);
    const glm::vec2 ctr = corner((r[0] + r[1]) / 2, (r[2] + r[3]) / 2);
    const bool big = tr.two_by_four;
    const float lx = r[1] - r[0], ly = r[3] - r[2];
    if (tr.on) {
      Light l;
      l.p_W = glm::vec3(ctr, H - 0.1f);
      l.intensity = big ? 0.55f : 0.38f;  // the undressed panels' 0.55; a 2 x 2 about 2/3 of the lumens
      l.size = {std::max(lx, ly) - 2 * fl, std::min(lx, ly) - 2 * fl};
      l.yaw = lx >= ly ? yaw : yaw + float(M_PI / 2);
      l.panel_z = lens_z;
      b_.world.lights.push_back(l);
    }
    AddFixture(std::string(big ? "troffer_2x4" : "troffer_2x2") + (tr.on ? "" : "_off"), glm::vec3(ctr, H - kFixtureDrop),
               lx >= ly ? yaw : yaw + float(M_PI / 2), {std::max(lx, ly), 0.03f, std::min(lx, ly)}, s.corridor);
  }
  const int supply = MaterialIndex("supply_diffuser", [] { return SupplyDiffuserTexture(96); }, {0.92f, 0.92f, 0.92f});
  const int ret = MaterialIndex("return_grille", [] { return ReturnGrilleTexture(96); }, {0.9f, 0.9f, 0.9f});
  const int access = MaterialIndex("ceiling_access_panel", [] { return AccessDoorTexture({0.93f, 0.93f, 0.91f}, 64); },
                                   {0.93f, 0.93f, 0.91f});
  const int speaker = MaterialIndex("speaker_grille", [] { return SpeakerGrilleTexture(64); }, {0.93f, 0.93f, 0.93f});
  const int detector = MaterialIndex("smoke_detector", [] { return DetectorTexture(64); }, {0.95f, 0.95f, 0.94f});
  // Chrome-plated escutcheon and frame (the usual finish in finished ceilings).
  const int chrome = MaterialIndex("sprinkler_chrome", nullptr, {0.8f, 0.8f, 0.82f});
  b_.world.materials[chrome].specular = 0.55f;  // chrome plate
  b_.world.materials[chrome].shininess = 80.0f;
  const int brass = MaterialIndex("sprinkler_frame", nullptr, {0.66f, 0.66f, 0.68f});
  const glm::vec3 down(0, 0, -1), right3(s.d, 0.0f);
  for (int i = 0; i < nrow; ++i)
    for (int j = 0; j < ncol; ++j) {
      const Cell& c = cell(i, j);
      const glm::vec2 ctr = corner((c.r[0] + c.r[1]) / 2, (c.r[2] + c.r[3]) / 2);
      const glm::vec3 cell_size{c.r[1] - c.r[0], 0.02f, c.r[3] - c.r[2]};
      if (c.item == kSupply) {
        box_item(c.r, supply, kFixtureDrop);
        // The diffuser's centre cone drops below the face.
        AddBox(wm, glm::vec3(ctr, H - kFixtureDrop - 0.012f), right3, glm::vec3(s.left, 0.0f), {0, 0, 1},
               {0.09f, 0.09f, 0.012f});
        AddFixture("supply_diffuser", glm::vec3(ctr, H - kFixtureDrop), yaw, cell_size, s.corridor);
      } else if (c.item == kReturn) {
        box_item(c.r, ret, kFixtureDrop);
        AddFixture("return_grille", glm::vec3(ctr, H - kFixtureDrop), yaw, cell_size, s.corridor);
      } else if (c.item == kAccess) {
        box_item(c.r, access, kFixtureDrop);
        AddFixture("ceiling_access_panel", glm::vec3(ctr, H - kFixtureDrop), yaw, cell_size, s.corridor);
      }
      if (c.device == kSpeaker) {
        AddDisc(MeshOf(speaker, SurfaceClass::kFixture), glm::vec3(ctr, H - 0.004f), down, right3, 0.15f, 24);
        AddFixture("speaker", glm::vec3(ctr, H - 0.004f), yaw, {0.3f, 0.008f, 0.3f}, s.corridor);
      } else if (c.device == kDetector) {
        // Photoelectric detector: a 0.13 m x 0.045 m round head on its base.
        Mesh& dm = MeshOf(detector, SurfaceClass::kFixture);
        AddTube(MeshOf(white, SurfaceClass::kFixture), glm::vec3(ctr, H), glm::vec3(ctr, H - 0.045f), 0.065f, 20, false);
        AddDisc(dm, glm::vec3(ctr, H - 0.045f), down, right3, 0.065f, 20);
        AddFixture("smoke_detector", glm::vec3(ctr, H - 0.0225f), yaw, {0.13f, 0.045f, 0.13f}, s.corridor);
      } else if (c.device == kSprinkler) {
        // Pendent sprinkler: chrome escutcheon, brass frame arms and deflector.
        Mesh& ch = MeshOf(chrome, SurfaceClass::kFixture);
        Mesh& br = MeshOf(brass, SurfaceClass::kFixture);
        AddTube(ch, glm::vec3(ctr, H), glm::vec3(ctr, H - 0.012f), 0.036f, 16);
        AddTube(br, glm::vec3(ctr, H - 0.012f), glm::vec3(ctr, H - 0.03f), 0.01f, 8);
        for (const float sgn : {-1.0f, 1.0f})
          AddTube(br, glm::vec3(ctr + s.d * (0.008f * sgn), H - 0.02f), glm::vec3(ctr + s.d * (0.01f * sgn), H - 0.05f), 0.0025f, 6);
        AddTube(br, glm::vec3(ctr, H - 0.05f), glm::vec3(ctr, H - 0.053f), 0.014f, 12);
        AddFixture("sprinkler", glm::vec3(ctr, H - 0.026f), yaw, {0.072f, 0.053f, 0.072f}, s.corridor);
      }
    }
}

// ---------------------------------------------------------------------------------------
// Doors

int Dresser::RoomMaterial(const DoorSite& site) {
  Draw r(Key(b_.seed, kDoorDraw, site.door, 0));
  if (r.Chance(D(site.corridor).doors.lit_room_fraction)) {
    // Lit: lighter finishes, part self-lit (the room's own lights, not modelled as lights
    // so they do not bleed through the corridor walls in the unshadowed baked lighting).
    return MaterialIndex("room_interior_lit", nullptr, {0.82f, 0.8f, 0.74f}, 0.45f);
  }
  return MaterialIndex("room_interior_dark", nullptr, {0.09f, 0.09f, 0.1f}, 0.0f);
}

void Dresser::RoomLight(const DoorSite& site, glm::vec2 c0, glm::vec2 c1, glm::vec2 into, float depth, float top) {
  if (b_.world.materials[static_cast<size_t>(RoomMaterial(site))].emissive <= 0) return;
  const int lamp = MaterialIndex("room_interior_light", [] { return TrofferTexture(false, 3, 6, 48, 96); },
                                 {1.0f, 0.98f, 0.93f}, 1.0f);
  Mesh& m = MeshOf(lamp, SurfaceClass::kOther);
  const glm::vec2 mid = (c0 + c1) * 0.5f + into * (depth * 0.55f);
  const glm::vec2 along = glm::normalize(c1 - c0) * 0.3f, across = into * 0.6f;
  FlatQuad(m, mid - along + across, mid + along + across, mid - along - across, mid + along - across, top - 0.005f, -1.0f,
           {0, 0}, {1, 0}, {0, 0.5f}, {1, 0.5f});
}

// A dressed door leaf in its frame M (x hinge -> latch, y = sgn toward the room, z up; the
// leaf spans y in sgn [0.01, 0.05]): the leaf, with a hole and glass when it has a vision
// lite, lever handles on both faces (ADA 404.2.7: 34-48 in; ours at 1.0 m), a stainless kick
// plate and a parallel-arm closer on the corridor face.
void Dresser::DoorLeaf(const DoorSite& site, float W, float H) {
  const PlanDressing::Doors& dd = D(site.corridor).doors;
  Draw r(Key(b_.seed, kDoorDraw, site.door, 1));
  const bool vision = r.Chance(dd.vision_fraction), kick = r.Chance(dd.kick_plate_fraction),
             closer = r.Chance(dd.closer_fraction);
  const float sg = site.sgn;
  const cv::Vec3f rgb = site.color;
  const std::string key = cv::format("door_leaf_dressed_%02x%02x%02x", int(rgb[0] * 255), int(rgb[1] * 255), int(rgb[2] * 255));
  const int leaf_mat = MaterialIndex(key, [&] { return DoorLeafTexture(rgb, Fnv1a(key, b_.seed), 64, 150, false); }, Lin(rgb));
  // (the painted kick plate of the undressed leaf texture is a real plate here)
  auto door_mesh = [&](int mat, bool collides) -> Mesh& {
    Mesh& m = b_.MeshFor(mat, 0, collides, site.door, "door " + std::to_string(site.door), SurfaceClass::kDoor);
    m.X_WM = site.X_WM;
    return m;
  };
  auto fixture = [&](const std::string& kind, glm::vec3 p_M, glm::vec3 size) {
    AddFixture(kind, glm::vec3(site.X_WM * glm::vec4(p_M, 1.0f)), std::atan2(site.wl.n.y, site.wl.n.x), size, site.corridor);
  };
  const float y0 = sg * 0.01f, y1 = sg * 0.05f;  // corridor face, room face
  Mesh& leaf = door_mesh(leaf_mat, true);
  const float x0 = 0.005f, x1 = W - 0.005f, z0 = 0.0f, z1 = H - 0.01f;
  // The leaf as up to four boxes around the lite; uv by position so the grain is continuous.
  std::vector<std::array<float, 4>> parts;  // [xa, xb, za, zb]
  float gx0 = 0, gx1 = 0, gz0 = 0, gz1 = 0;
  if (vision) {
    gx1 = W - 0.15f, gx0 = gx1 - static_cast<float>(dd.vision_size[0]);
    gz0 = static_cast<float>(dd.vision_sill), gz1 = gz0 + static_cast<float>(dd.vision_size[1]);
    parts = {{x0, x1, z0, gz0}, {x0, x1, gz1, z1}, {x0, gx0, gz0, gz1}, {gx1, x1, gz0, gz1}};
  } else {
    parts = {{x0, x1, z0, z1}};
  }
  auto uv = [&](float x, float z) { return glm::vec2(x / W, 1.0f - z / H); };
  for (const auto& p : parts) {
    const float xa = p[0], xb = p[1], za = p[2], zb = p[3];
    // Both faces.
    for (const float y : {y0, y1}) {
      const glm::vec3 n(0, y == y0 ? -sg : sg, 0);
      AddQuad(leaf, {xa, y, zb}, {xb, y, zb}, {xa, y, za}, {xb, y, za}, n, uv(xa, zb), uv(xb, zb), uv(xa, za), uv(xb, za));
    }
    // Edges (outer and around the lite alike).
    const glm::vec3 ex(1, 0, 0), ez(0, 0, 1);
    AddQuad(leaf, {xa, y0, za}, {xa, y1, za}, {xa, y0, zb}, {xa, y1, zb}, -ex, {0, 0}, {0.02f, 0}, {0, 1}, {0.02f, 1});
    AddQuad(leaf, {xb, y0, za}, {xb, y1, za}, {xb, y0, zb}, {xb, y1, zb}, ex, {0, 0}, {0.02f, 0}, {0, 1}, {0.02f, 1});
    AddQuad(leaf, {xa, y0, za}, {xb, y0, za}, {xa, y1, za}, {xb, y1, za}, -ez, {0, 0}, {1, 0}, {0, 0.02f}, {1, 0.02f});
    AddQuad(leaf, {xa, y0, zb}, {xb, y0, zb}, {xa, y1, zb}, {xb, y1, zb}, ez, {0, 0}, {1, 0}, {0, 0.02f}, {1, 0.02f});
  }
  const int steel = MaterialIndex("door_steel", [&] { return BrushedSteelTexture(Key(b_.seed, kTextureSeed, 8), 32, 16); },
                                  {0.72f, 0.73f, 0.74f});
  b_.world.materials[steel].specular = 0.5f;  // brushed stainless (F0 of steel ~0.55)
  b_.world.materials[steel].shininess = 20.0f;
  const int alu = MaterialIndex("door_hardware", nullptr, {0.7f, 0.7f, 0.68f});
  // The hardware mesh, fetched at each use: door_mesh may add meshes (world.meshes grows),
  // so a reference kept across calls would dangle (found by ASan).
  auto hw = [&]() -> Mesh& { return door_mesh(alu, false); };
  hw();  // created here, so the world's mesh order (and its bytes) stay as they were
  if (vision) {
    // Wired-glass tint over the hole (multiplies the room behind), a steel glazing bead.
    const int glass = MaterialIndex("vision_glass", nullptr, {0.72f, 0.8f, 0.78f});
    b_.world.materials[glass].blend = Material::Blend::kMultiply;
    Mesh& gm = door_mesh(glass, false);
    const float yg = sg * 0.03f;
    AddQuad(gm, {gx0, yg, gz1}, {gx1, yg, gz1}, {gx0, yg, gz0}, {gx1, yg, gz0}, {0, -sg, 0}, {0, 0}, {1, 0}, {0, 1}, {1, 1});
    const float b = 0.015f, yb = y0 - sg * 0.004f;
    for (const auto& q : std::vector<std::array<float, 4>>{{gx0 - b, gx1 + b, gz1, gz1 + b}, {gx0 - b, gx1 + b, gz0 - b, gz0},
                                                            {gx0 - b, gx0, gz0, gz1}, {gx1, gx1 + b, gz0, gz1}})
      AddBox(hw(), {(q[0] + q[1]) / 2, (y0 + yb) / 2, (q[2] + q[3]) / 2}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1},
             {(q[1] - q[0]) / 2, std::fabs(y0 - yb) / 2, (q[3] - q[2]) / 2});
    fixture("vision_lite", {(gx0 + gx1) / 2, y0, (gz0 + gz1) / 2}, {gx1 - gx0, gz1 - gz0, 0.04f});
  }
  // Lever handles on both faces at 1.0 m, the lever pointing to the hinge.
  for (const float face : {y0, y1}) {
    const float out = face == y0 ? -sg : sg;
    const glm::vec3 rose(W - 0.07f, face, 1.0f);
    AddTube(hw(), rose, rose + glm::vec3(0, out * 0.012f, 0), 0.028f, 16);
    AddTube(hw(), rose + glm::vec3(0, out * 0.012f, 0), rose + glm::vec3(0, out * 0.055f, 0), 0.009f, 8);
    AddTube(hw(), rose + glm::vec3(0.008f, out * 0.055f, 0), rose + glm::vec3(-0.115f, out * 0.055f, 0), 0.0095f, 8);
    fixture("lever_handle", rose + glm::vec3(-0.05f, out * 0.03f, 0), {0.13f, 0.06f, 0.06f});
  }
  if (kick) {
    const float kh = static_cast<float>(dd.kick_plate_height);
    const float yk = y0 - sg * 0.0012f;
    AddBox(door_mesh(steel, false), {W / 2, (y0 + yk) / 2, 0.004f + kh / 2}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1},
           {W / 2 - 0.0254f, 0.0006f, kh / 2});
    fixture("kick_plate", {W / 2, y0, 0.004f + kh / 2}, {W - 0.0508f, kh, 0.0012f});
  }
  if (closer) {
    const float yc = y0 - sg * 0.03f;
    AddBox(hw(), {0.2f, yc, H - 0.12f}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.14f, 0.028f, 0.035f});
    AddBox(hw(), {0.5f, y0 - sg * 0.05f, H - 0.09f}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.18f, 0.008f, 0.008f});
    fixture("door_closer", {0.2f, yc, H - 0.12f}, {0.28f, 0.07f, 0.056f});
  }
  if (r.Chance(D(site.corridor).walls.grime)) {
    // Hand grime around the lever on the corridor face.
    const int decals = MaterialIndex("wall_decals", [&] { return DecalAtlas(Key(b_.seed, kTextureSeed, 11)); }, {1, 1, 1});
    b_.world.materials[decals].blend = Material::Blend::kMultiply;
    Mesh& dm = door_mesh(decals, false);
    const int k = static_cast<int>(r.Chance(0.5) ? DecalKind::kSmudge0 : DecalKind::kSmudge1);
    const float sz = 0.22f, yd = y0 - sg * 0.0008f, xc = W - 0.12f, zc = 1.02f;
    const glm::vec2 uv0((k % 4) / 4.0f, (k / 4) / 4.0f), uv1((k % 4 + 1) / 4.0f, (k / 4 + 1) / 4.0f);
    AddQuad(dm, {xc - sz / 2, yd, zc + sz / 2}, {xc + sz / 2, yd, zc + sz / 2}, {xc - sz / 2, yd, zc - sz / 2},
            {xc + sz / 2, yd, zc - sz / 2}, {0, -sg, 0}, uv0, {uv1.x, uv0.y}, {uv0.x, uv1.y}, uv1);
  }
}

}  // namespace sim::internal
