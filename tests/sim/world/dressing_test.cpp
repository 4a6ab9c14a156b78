// The dressed build (sim/world/src/dressing.cpp): every fixture kind where the plan says,
// nothing in a door opening, a block wall that does not repeat, byte-for-byte determinism,
// and the glTF round trip of tints, surface classes, shading and fixtures.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include <glm/gtc/matrix_transform.hpp>

#include "../../support/dressed_plan.h"
#include "../../support/temp_dir.h"
#include "sim/world/build.h"
#include "sim/world/load.h"

namespace fs = std::filesystem;

namespace {

const sim::World& Dressed() {
  static const sim::World w = sim::BuildWorldFromPlanText(splintr::testing::DressedPlan(), "dressed.yaml");
  return w;
}

std::map<std::string, int> Count(const sim::World& w, const std::string& corridor = "") {
  std::map<std::string, int> n;
  for (const sim::Fixture& f : w.truth.fixtures)
    if (corridor.empty() || f.corridor == corridor) ++n[f.kind];
  return n;
}

int Troffers(std::map<std::string, int> n) {
  return n["troffer_2x4"] + n["troffer_2x4_off"] + n["troffer_2x2"] + n["troffer_2x2_off"];
}

// An albedo image of the wall plane y = wall_y of a corridor along y = 0 over x0..x1, z0..z1 at `px`
// metres per pixel: every non-decal triangle in that plane rasterised, the face nearest the
// corridor winning, its texture sampled (nearest texel) times its vertex tint. `face` marks
// pixels of materials whose name ends in `face_suffix` (all pixels when it is empty).
struct Strip {
  cv::Mat grey;  // CV_32F
  cv::Mat face;  // CV_8U, 1 = counts
};

Strip WallStrip(const sim::World& w, float wall_y, float x0, float x1, float z0, float z1, float px,
                const std::string& face_suffix) {
  const int W = static_cast<int>((x1 - x0) / px), H = static_cast<int>((z1 - z0) / px);
  Strip s{cv::Mat(H, W, CV_32F, cv::Scalar(0)), cv::Mat(H, W, CV_8U, cv::Scalar(0))};
  cv::Mat depth(H, W, CV_32F, cv::Scalar(1e9));
  for (const sim::Mesh& m : w.meshes) {
    if (m.material < 0) continue;
    const sim::Material& mat = w.materials[m.material];
    if (mat.blend == sim::Material::Blend::kMultiply || m.door >= 0) continue;
    const bool counts = face_suffix.empty() ||
                        (mat.name.size() >= face_suffix.size() &&
                         mat.name.compare(mat.name.size() - face_suffix.size(), face_suffix.size(), face_suffix) == 0);
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
      glm::vec3 p[3];
      glm::vec2 uv[3];
      glm::vec3 c[3];
      bool on_wall = true;
      for (int k = 0; k < 3; ++k) {
        const uint32_t i = m.indices[t + k];
        p[k] = glm::vec3(m.X_WM * glm::vec4(m.positions[i], 1.0f));
        uv[k] = m.uvs[i];
        c[k] = m.colors.empty() ? glm::vec3(1.0f) : m.colors[i];
        on_wall = on_wall && std::fabs(p[k].y - wall_y) < 0.006f && std::fabs(m.normals[i].y) > 0.9f;
      }
      if (!on_wall) continue;
      // Pixel bounds of the triangle in (x, z).
      const float ax = std::min({p[0].x, p[1].x, p[2].x}), bx = std::max({p[0].x, p[1].x, p[2].x});
      const float az = std::min({p[0].z, p[1].z, p[2].z}), bz = std::max({p[0].z, p[1].z, p[2].z});
      const int i0 = std::max(0, static_cast<int>((ax - x0) / px)), i1 = std::min(W - 1, static_cast<int>((bx - x0) / px));
      const int j0 = std::max(0, static_cast<int>((z1 - bz) / px)), j1 = std::min(H - 1, static_cast<int>((z1 - az) / px));
      const float den = (p[1].x - p[0].x) * (p[2].z - p[0].z) - (p[2].x - p[0].x) * (p[1].z - p[0].z);
      if (std::fabs(den) < 1e-12f) continue;
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
          const float x = x0 + (i + 0.5f) * px, z = z1 - (j + 0.5f) * px;
          const float b1 = ((x - p[0].x) * (p[2].z - p[0].z) - (p[2].x - p[0].x) * (z - p[0].z)) / den;
          const float b2 = ((p[1].x - p[0].x) * (z - p[0].z) - (x - p[0].x) * (p[1].z - p[0].z)) / den;
          const float b0 = 1 - b1 - b2;
          if (b0 < -1e-6f || b1 < -1e-6f || b2 < -1e-6f) continue;
          const float y = b0 * p[0].y + b1 * p[1].y + b2 * p[2].y;
          // Nearer the corridor's centre line (y = 0) wins.
          if (std::fabs(y) >= depth.at<float>(j, i)) continue;
          depth.at<float>(j, i) = std::fabs(y);
          const glm::vec2 q = b0 * uv[0] + b1 * uv[1] + b2 * uv[2];
          const glm::vec3 tint = b0 * c[0] + b1 * c[1] + b2 * c[2];
          float g = mat.color.x * 255.0f;
          if (!mat.texture_bgr.empty()) {
            const cv::Mat& tex = mat.texture_bgr;
            const int u = std::clamp(static_cast<int>((q.x - std::floor(q.x)) * tex.cols), 0, tex.cols - 1);
            const int v = std::clamp(static_cast<int>((q.y - std::floor(q.y)) * tex.rows), 0, tex.rows - 1);
            const cv::Vec3b b = tex.at<cv::Vec3b>(v, u);
            g = (b[0] + b[1] + b[2]) / 3.0f;
          }
          s.grey.at<float>(j, i) = g * (tint.x + tint.y + tint.z) / 3.0f;
          s.face.at<uchar>(j, i) = counts ? 1 : 0;
        }
    }
  }
  return s;
}

// Normalised correlation of the strip with itself shifted by `lag` pixels along x, over the
// pixel pairs where both count.
double Autocorrelation(const Strip& s, int lag) {
  double n = 0, sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  for (int j = 0; j < s.grey.rows; ++j)
    for (int i = 0; i + lag < s.grey.cols; ++i) {
      if (!s.face.at<uchar>(j, i) || !s.face.at<uchar>(j, i + lag)) continue;
      const double a = s.grey.at<float>(j, i), b = s.grey.at<float>(j, i + lag);
      n += 1, sa += a, sb += b, saa += a * a, sbb += b * b, sab += a * b;
    }
  if (n < 100) return 0;
  const double cov = sab / n - (sa / n) * (sb / n);
  const double va = saa / n - (sa / n) * (sa / n), vb = sbb / n - (sb / n) * (sb / n);
  return cov / std::sqrt(va * vb);
}

}  // namespace

TEST_CASE("dressing: every fixture kind appears where the plan says", "[world][dressing]") {
  const sim::World& w = Dressed();
  auto all = Count(w);
  auto block = Count(w, "block"), paint = Count(w, "paint");
  // Ceiling (per segment: `block` 10 m, `paint` 8 m long).
  CHECK(Troffers(block) == 3);  // light_spacing 3 m: at 1.5, 4.5 and 7.5 m
  CHECK(Troffers(paint) == 3);
  CHECK(block["sprinkler"] == 3);       // NFPA 13: ceil(10 / 3.66), at most 15 ft apart
  CHECK(paint["sprinkler"] == 3);       // ceil(8 / 3.66)
  CHECK(block["smoke_detector"] == 2);  // NFPA 72: ceil(10 / 9.14)
  CHECK(paint["smoke_detector"] == 1);
  CHECK(all["speaker"] == 2);           // about 7.6 m apart: one per segment
  CHECK(all["supply_diffuser"] == 2);
  CHECK(all["return_grille"] == 2);
  // Walls: one outside corner, guarded on both of its walls.
  CHECK(all["corner_guard"] == 2);
  // Exits: the two open ends (the exit signs beside them need no second station).
  CHECK(all["pull_station"] == 2);
  CHECK(block["strobe"] == 2);          // within 15 ft of both ends of 10 m
  CHECK(paint["strobe"] == 1);          // 8 m: one covers both ends
  CHECK(block["thermostat"] == 2);      // spacing 5 m
  CHECK(paint["thermostat"] == 2);
  CHECK(all["electrical_panel"] == 2);  // spacing 8 m
  CHECK(all["wall_access_panel"] == 3); // spacing 6 m: 2 + 1
  CHECK(block["wall_cabinet"] == 1);    // spacing 9 m: one per corridor
  CHECK(paint["wall_cabinet"] == 1);
  CHECK(block["outlet"] >= 4);
  CHECK(paint["outlet"] >= 3);
  CHECK(block["handrail"] == 0);        // only `paint` asks for them, on both walls
  CHECK(paint["handrail"] >= 4);        // each wall broken by its door
  // Doors (five, every fraction 1): switch and reader beside each, hardware on each.
  const int doors = static_cast<int>(w.doors.size());
  REQUIRE(doors == 5);
  CHECK(all["light_switch"] == doors);
  CHECK(all["card_reader"] == doors);
  CHECK(all["vision_lite"] == doors);
  CHECK(all["kick_plate"] == doors);
  CHECK(all["door_closer"] == doors);
  CHECK(all["lever_handle"] == 2 * doors);
  // Heights from the standards.
  for (const sim::Fixture& f : w.truth.fixtures) {
    INFO(f.kind << " at " << f.p_W.x << ", " << f.p_W.y << ", " << f.p_W.z);
    if (f.kind == "pull_station") CHECK(f.p_W.z == Approx(1.17));
    if (f.kind == "light_switch") CHECK(f.p_W.z + f.size.y / 2 <= 1.22 + 1e-4);  // ADA 308.2: 48 in
    if (f.kind == "wall_cabinet") CHECK(f.size.z <= 0.1016 + 1e-4);                // ADA 307.2: 4 in
    if (f.kind == "strobe") CHECK((f.p_W.z >= 2.03 && f.p_W.z <= 2.44));           // NFPA 72: 80-96 in
    if (f.kind == "handrail") CHECK(f.p_W.z + f.size.y / 2 == Approx(0.91));     // ADA 505.4
    if (f.kind == "sprinkler" || f.kind == "smoke_detector") CHECK(f.p_W.z > 2.6);
  }
  // Lights: one per troffer that is on.
  CHECK(static_cast<int>(w.lights.size()) == all["troffer_2x4"] + all["troffer_2x2"]);
}

TEST_CASE("dressing: pull stations are within 5 ft of each exit", "[world][dressing]") {
  // NFPA 72 17.14.8: the open ends at x = -1 (block) and y = 9 (paint).
  const sim::World& w = Dressed();
  bool west = false, north = false;
  for (const sim::Fixture& f : w.truth.fixtures) {
    if (f.kind != "pull_station") continue;
    west |= f.p_W.x - (-1.0f) <= 1.524f;
    north |= 9.0f - f.p_W.y <= 1.524f && f.p_W.x > 8.9f;
  }
  CHECK(west);
  CHECK(north);
}

TEST_CASE("dressing: no wall fixture lies in a door opening or on its frame", "[world][dressing]") {
  const sim::World& w = Dressed();
  const std::set<std::string> on_walls = {"light_switch", "card_reader", "outlet", "pull_station", "strobe",
                                          "thermostat", "electrical_panel", "wall_access_panel", "handrail",
                                          "corner_guard"};
  int checked = 0;
  for (const sim::Mesh& leaf : w.meshes) {
    if (leaf.door < 0 || !leaf.collides) continue;
    const sim::Door& d = w.doors[leaf.door];
    const glm::vec3 along = glm::normalize(glm::vec3(leaf.X_WM[0]));  // hinge -> latch, in the wall
    const glm::vec3 normal(-along.y, along.x, 0.0f);
    for (const sim::Fixture& f : w.truth.fixtures) {
      if (!on_walls.count(f.kind)) continue;
      const glm::vec3 rel = f.p_W - d.hinge_W;
      if (std::fabs(glm::dot(rel, normal)) > 0.15f) continue;  // not on this door's wall
      ++checked;
      INFO(f.kind << " at " << f.p_W.x << ", " << f.p_W.y << ", " << f.p_W.z << " beside door " << d.id);
      const float s = glm::dot(rel, along);
      const bool below_head = f.p_W.z - f.size.y / 2 < 2.1f + 0.06f;
      const bool overlaps = s + f.size.x / 2 > -0.06f && s - f.size.x / 2 < 0.9f + 0.06f;
      CHECK_FALSE((below_head && overlaps));
    }
  }
  CHECK(checked > 20);
}

TEST_CASE("dressing: a block wall does not repeat along the corridor; the undressed cinder texture does",
          "[world][dressing]") {
  // The right wall of `block` (y = -1) above its door (x = 5, up to 2.16 m): 9 m x 0.5 m.
  const Strip dressed = WallStrip(Dressed(), -1.0f, 0.5f, 9.5f, 2.2f, 2.7f, 0.005f, "_blocks");
  // The same wall undressed: the plan without `dressing:` and its dressed keys.
  std::string plain = splintr::testing::DressedPlan();
  plain = plain.substr(0, plain.find("dressing:\n"));
  plain.replace(plain.find(", dressing: {fixtures: {handrails: both}}"), std::string(", dressing: {fixtures: {handrails: both}}").size(), "");
  const sim::World undressed = sim::BuildWorldFromPlanText(plain, "plain.yaml");
  const Strip old = WallStrip(undressed, -1.0f, 0.5f, 9.5f, 2.2f, 2.7f, 0.005f, "");
  REQUIRE(cv::countNonZero(dressed.face) > 50000);
  REQUIRE(cv::countNonZero(old.face) > 50000);
  // Our bound: block faces one or two blocks apart are different blocks (another variant,
  // flip and tone), so their correlation stays small; 0.3 leaves room for the shared
  // statistics of the variants. The old texture repeats exactly every 0.8 m (its `tile`).
  constexpr double kMaxCorrelation = 0.3;
  const double old_period = Autocorrelation(old, 160);  // 0.8 m at 5 mm
  CHECK(old_period > 0.9);
  CHECK(old_period > kMaxCorrelation);
  for (const int lag : {81, 160, 163}) {  // one block (0.4064 m), the old period, two blocks
    INFO("lag " << lag * 0.005 << " m");
    CHECK(Autocorrelation(dressed, lag) < kMaxCorrelation);
  }
}

TEST_CASE("dressing: the same plan builds the same bytes; another seed builds another world", "[world][dressing]") {
  splintr::testing::TempDir a, b, c;
  sim::WriteWorld(sim::BuildWorldFromPlanText(splintr::testing::DressedPlan(11), "d.yaml"), a.path());
  sim::WriteWorld(sim::BuildWorldFromPlanText(splintr::testing::DressedPlan(11), "d.yaml"), b.path());
  sim::WriteWorld(sim::BuildWorldFromPlanText(splintr::testing::DressedPlan(12), "d.yaml"), c.path());
  size_t files = 0;
  for (const auto& e : fs::recursive_directory_iterator(a.path())) {
    if (!e.is_regular_file()) continue;
    ++files;
    const fs::path rel = fs::relative(e.path(), a.path());
    INFO(rel.string());
    CHECK(splintr::testing::Slurp(e.path()) == splintr::testing::Slurp(b / rel.string()));
  }
  CHECK(files > 20);
  CHECK(splintr::testing::Slurp(a / "world.bin") != splintr::testing::Slurp(c / "world.bin"));
  CHECK(splintr::testing::Slurp(a / "ground_truth.yaml") != splintr::testing::Slurp(c / "ground_truth.yaml"));
}

TEST_CASE("dressing: tints, surface classes, shading, decals and fixtures survive the glTF round trip",
          "[world][dressing][io]") {
  const sim::World& built = Dressed();
  splintr::testing::TempDir dir;
  sim::WriteWorld(built, dir.path());
  const sim::World loaded = sim::LoadWorld(dir.path());
  REQUIRE(loaded.meshes.size() == built.meshes.size());
  std::set<sim::SurfaceClass> classes;
  for (size_t i = 0; i < built.meshes.size(); ++i) {
    INFO(built.meshes[i].name);
    CHECK(loaded.meshes[i].surface == built.meshes[i].surface);
    CHECK(loaded.meshes[i].colors == built.meshes[i].colors);
    classes.insert(loaded.meshes[i].surface);
  }
  for (const sim::SurfaceClass c : {sim::SurfaceClass::kFloor, sim::SurfaceClass::kWall, sim::SurfaceClass::kCeiling,
                                    sim::SurfaceClass::kDoor, sim::SurfaceClass::kFixture, sim::SurfaceClass::kProp})
    CHECK(classes.count(c));
  int specular = 0, multiply = 0;
  for (size_t i = 0; i < built.materials.size(); ++i) {
    CHECK(loaded.materials[i].specular == built.materials[i].specular);
    CHECK(loaded.materials[i].blend == built.materials[i].blend);
    specular += built.materials[i].specular > 0;
    multiply += built.materials[i].blend == sim::Material::Blend::kMultiply;
  }
  CHECK(specular >= 2);  // the waxed floor tiles, steel
  CHECK(multiply >= 2);  // decals, glass
  REQUIRE(loaded.truth.fixtures.size() == built.truth.fixtures.size());
  for (size_t i = 0; i < built.truth.fixtures.size(); ++i) {
    CHECK(loaded.truth.fixtures[i].kind == built.truth.fixtures[i].kind);
    CHECK(loaded.truth.fixtures[i].corridor == built.truth.fixtures[i].corridor);
    CHECK(glm::length(loaded.truth.fixtures[i].p_W - built.truth.fixtures[i].p_W) < 1e-5f);
  }
}

TEST_CASE("surface classes: worlds built before them load with the classes the builder meant", "[world][dressing]") {
  // An undressed plan: walls, floor, ceiling, lights, doors, frames and props by inference.
  const sim::World w = sim::LoadWorld("aliasing_corridor");
  std::map<std::string, sim::SurfaceClass> by_material;
  for (const sim::Mesh& m : w.meshes) by_material[w.materials[m.material].name] = m.surface;
  CHECK(by_material["cinder"] == sim::SurfaceClass::kWall);
  CHECK(by_material["vinyl"] == sim::SurfaceClass::kFloor);
  CHECK(by_material["ceiling"] == sim::SurfaceClass::kCeiling);
  CHECK(by_material["ceiling_light"] == sim::SurfaceClass::kFixture);
  CHECK(by_material["door_frame"] == sim::SurfaceClass::kDoor);
  CHECK(by_material["room_interior"] == sim::SurfaceClass::kOther);
  for (const sim::Mesh& m : w.meshes) {
    if (m.door >= 0) CHECK(m.surface == sim::SurfaceClass::kDoor);
    if (m.label > 0) CHECK(m.surface == sim::SurfaceClass::kProp);
  }
  CHECK(std::string(sim::ToString(sim::SurfaceClass::kFixture)) == "fixture");
  CHECK(sim::SurfaceClassNames().size() == 7);
}
