// Furniture props (plan kind `model`, sim/world/src/furniture.cpp): Sweet Home 3D catalog
// models from Debian's sweethome3d-furniture, sized by the catalog, stood against a wall,
// with collision prisms, ground truth and an ATTRIBUTION file; the plan errors of the new
// keys.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <set>

#include "../../support/corridor_plan.h"
#include "../../support/temp_dir.h"
#include "common/errors.h"
#include "sim/world/build.h"
#include "sim/world/load.h"

namespace fs = std::filesystem;

namespace {

// Catalog sizes (PluginFurnitureCatalog.properties of sweethome3d-furniture 1.8), cm:
// BlendSwap-CC-BY #127 "Chair" (chair3, by MatBot) 43.3 x 50.4 x 90.6 (width, depth, height);
// BlendSwap-CC-0 #115 "Dustbin" (by Ndakasha) 23.3 x 23.3 x 35.
constexpr float kChairW = 0.433f, kChairD = 0.504f, kChairH = 0.906f;
constexpr float kBinW = 0.233f, kBinD = 0.233f, kBinH = 0.35f;
constexpr float kSizeTolerance = 1e-4f;  // float metres of a cm figure

// A 10 m corridor along +x (left wall y = +1, right wall y = -1) with a chair on the left at
// 3 m and a dustbin on the right at 6 m.
const std::string kProps =
    "  - {kind: model, corridor: hall, side: left, at: 3.0, name: chair, catalog: BlendSwap-CC-BY,\n"
    "     model: \"Blend Swap CC-BY#chair3\"}\n"
    "  - {kind: model, corridor: hall, side: right, at: 6.0, name: bin, catalog: BlendSwap-CC-0, model: Dustbin}\n";

std::string Plan(const std::string& props) { return splintr::testing::CorridorPlan("furniture", 4, "#d0d0c0", "  []\n", props); }

const sim::World& ChairAndBin() {
  static const sim::World w = sim::BuildWorldFromPlanText(Plan(kProps), "plan.yaml");
  return w;
}

const sim::Prop& PropNamed(const sim::World& w, const std::string& name) {
  for (const sim::Prop& p : w.truth.props)
    if (p.name == name) return p;
  FAIL("no prop " << name);
  return w.truth.props.front();
}

// Bounds in W of the visible (or collision-only) meshes with `label`.
std::pair<glm::vec3, glm::vec3> Bounds(const sim::World& w, int label, bool visible) {
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const sim::Mesh& m : w.meshes) {
    if (m.label != label || m.visible != visible) continue;
    for (const glm::vec3& p : m.positions) {
      const glm::vec3 q(m.X_WM * glm::vec4(p, 1.0f));
      lo = glm::min(lo, q), hi = glm::max(hi, q);
    }
  }
  return {lo, hi};
}

std::string ErrorOf(const std::string& props) {
  try {
    sim::BuildWorldFromPlanText(Plan(props), "plan.yaml");
  } catch (const common::InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("furniture: a chair and a bin get the catalog's sizes, against their walls", "[world][furniture]") {
  const sim::World& w = ChairAndBin();
  const sim::Prop& chair = PropNamed(w, "chair");
  const sim::Prop& bin = PropNamed(w, "bin");
  CHECK(chair.kind == "model");
  CHECK(chair.model == "Blend Swap CC-BY#chair3");
  CHECK(chair.size.x == Approx(kChairW).margin(kSizeTolerance));
  CHECK(chair.size.y == Approx(kChairH).margin(kSizeTolerance));
  CHECK(chair.depth == Approx(kChairD).margin(kSizeTolerance));
  CHECK(bin.model == "Blend Swap CC-0#dustbin");
  CHECK(bin.size.x == Approx(kBinW).margin(kSizeTolerance));
  CHECK(bin.size.y == Approx(kBinH).margin(kSizeTolerance));
  CHECK(bin.depth == Approx(kBinD).margin(kSizeTolerance));
  // The chair on the left wall (y = 1) faces the corridor (-y); its box spans the catalog
  // size: x along the wall, y from 1 - offset - depth to 1 - offset, z from the floor.
  CHECK(std::sin(chair.yaw) == Approx(-1.0).margin(1e-5));
  const auto [lo, hi] = Bounds(w, chair.label, true);
  CHECK(hi.x - lo.x == Approx(kChairW).margin(1e-3));
  CHECK(hi.y == Approx(1.0f - 0.01f).margin(1e-3));
  CHECK(hi.y - lo.y == Approx(kChairD).margin(1e-3));
  CHECK(lo.z == Approx(0.0f).margin(1e-4));
  CHECK(hi.z == Approx(kChairH).margin(1e-3));
  CHECK(chair.p_W.x == Approx(3.0f).margin(1e-3));
  CHECK(chair.p_W.z == Approx(kChairH / 2).margin(1e-3));
  // The bin on the right wall (y = -1) faces +y.
  CHECK(std::sin(bin.yaw) == Approx(1.0).margin(1e-5));
  const auto [blo, bhi] = Bounds(w, bin.label, true);
  CHECK(blo.y == Approx(-1.0f + 0.01f).margin(1e-3));
  CHECK(bhi.z == Approx(kBinH).margin(1e-3));
}

TEST_CASE("furniture: models are drawn without colliding; an invisible prism collides", "[world][furniture]") {
  const sim::World& w = ChairAndBin();
  for (const std::string name : {"chair", "bin"}) {
    INFO(name);
    const sim::Prop& p = PropNamed(w, name);
    int visible = 0, hulls = 0;
    for (const sim::Mesh& m : w.meshes) {
      if (m.label != p.label) continue;
      CHECK(m.collides == !m.visible);
      (m.visible ? visible : hulls) += 1;
    }
    CHECK(visible >= 1);
    CHECK(hulls == 1);
    // The prism is convex and contains the model: its bounds equal the model's.
    const auto [lo, hi] = Bounds(w, p.label, true);
    const auto [plo, phi] = Bounds(w, p.label, false);
    CHECK(glm::length(lo - plo) < 1e-4f);
    CHECK(glm::length(hi - phi) < 1e-4f);
  }
  // The static collision holds the prisms, and no model triangle.
  size_t colliding = 0;
  for (const sim::Mesh& m : w.meshes) colliding += m.collides ? m.indices.size() : 0;
  CHECK(sim::StaticCollision(w, {}).indices.size() == colliding);
}

TEST_CASE("furniture: scale, yaw, offset and variant place and pick the model", "[world][furniture]") {
  const sim::World w = sim::BuildWorldFromPlanText(
      Plan("  - {kind: model, corridor: hall, side: left, at: 3.0, name: big, catalog: BlendSwap-CC-0, model: Dustbin,"
           " scale: 1.5}\n"
           "  - {kind: model, corridor: hall, side: left, at: 6.0, name: turned, catalog: BlendSwap-CC-BY,"
           " model: \"Blend Swap CC-BY#chair3\", yaw: 1.5707963, offset: 0.5}\n"
           "  - {kind: model, corridor: hall, side: right, at: 8.0, name: second, catalog: BlendSwap-CC-0, model: chair,"
           " variant: 1}\n"),
      "plan.yaml");
  const sim::Prop& big = PropNamed(w, "big");
  CHECK(big.size.y == Approx(1.5f * kBinH).margin(kSizeTolerance));
  CHECK(big.depth == Approx(1.5f * kBinD).margin(kSizeTolerance));
  // Turned a quarter: its width now runs across the corridor, 0.5 m from the left wall.
  const sim::Prop& turned = PropNamed(w, "turned");
  const auto [lo, hi] = Bounds(w, turned.label, true);
  CHECK(hi.y == Approx(1.0f - 0.5f).margin(1e-3));
  CHECK(hi.y - lo.y == Approx(kChairW).margin(1e-3));
  CHECK(hi.x - lo.x == Approx(kChairD).margin(1e-3));
  CHECK(std::cos(turned.yaw) == Approx(1.0).margin(1e-5));  // faces +x
  // BlendSwap-CC-0 has several models called "Chair"; variant 1 is the second in catalog
  // order (#79, sillaBlanca).
  CHECK(PropNamed(w, "second").model == "Blend Swap CC-0#sillaBlanca");
}

TEST_CASE("furniture: the seed picks among models of one name, the same one every build", "[world][furniture]") {
  auto pick = [](int seed) {
    const std::string plan = "name: p\nseed: " + std::to_string(seed) +
                             "\nmaterials: {w: {kind: smooth}}\ncorridors:\n"
                             "  - {name: hall, points: [[0, 0], [10, 0]], left: w, right: w, floor: w, ceiling: w}\n"
                             "props:\n  - {kind: model, corridor: hall, side: left, at: 3.0, catalog: BlendSwap-CC-0,"
                             " model: Chair}\n";
    return sim::BuildWorldFromPlanText(plan, "plan.yaml").truth.props.at(0).model;
  };
  CHECK(pick(1) == pick(1));
  std::set<std::string> seen;
  for (int seed = 1; seed <= 8; ++seed) seen.insert(pick(seed));
  CHECK(seen.size() >= 2);  // 10 chairs in the catalog: eight seeds do not all pick one
}

TEST_CASE("furniture: ATTRIBUTION names each model's creator, catalog and licence", "[world][furniture]") {
  splintr::testing::TempDir dir;
  sim::WriteWorld(ChairAndBin(), dir.path());
  const std::string text = splintr::testing::Slurp(dir / "ATTRIBUTION");
  CHECK_THAT(text, Catch::Contains("kind: model"));
  CHECK_THAT(text, Catch::Contains("Blend Swap CC-BY#chair3"));
  CHECK_THAT(text, Catch::Contains("author: \"MatBot\""));
  CHECK_THAT(text, Catch::Contains("Creative Commons Attribution 3.0"));
  CHECK_THAT(text, Catch::Contains("Blend Swap CC-0#dustbin"));
  CHECK_THAT(text, Catch::Contains("author: \"Ndakasha\""));
  CHECK_THAT(text, Catch::Contains("Public domain"));
  CHECK_THAT(text, Catch::Contains("BlendSwap-CC-0.sh3f"));
  // It loads back with the world, and nothing in the world points outside its directory.
  const sim::World loaded = sim::LoadWorld(dir.path());
  REQUIRE(loaded.attributions.size() == ChairAndBin().attributions.size());
  CHECK(loaded.attributions[0].used_by == std::vector<std::string>{"chair"});
  const std::string gltf = splintr::testing::Slurp(dir / "world.gltf");
  CHECK(gltf.find("/usr/") == std::string::npos);
  for (const sim::Material& m : loaded.materials)
    if (!m.texture_path.empty()) CHECK(fs::exists(fs::path(dir.path()) / m.texture_path));
  // The loaded world keeps the props and the invisible prisms.
  CHECK(loaded.truth.props.size() == ChairAndBin().truth.props.size());
  CHECK(PropNamed(loaded, "chair").depth == Approx(kChairD).margin(1e-5));
  size_t hidden = 0;
  for (const sim::Mesh& m : loaded.meshes) hidden += !m.visible;
  CHECK(hidden == 2);
}

TEST_CASE("furniture: two builds write the same bytes", "[world][furniture]") {
  splintr::testing::TempDir a, b;
  sim::WriteWorld(sim::BuildWorldFromPlanText(Plan(kProps), "plan.yaml"), a.path());
  sim::WriteWorld(sim::BuildWorldFromPlanText(Plan(kProps), "plan.yaml"), b.path());
  size_t files = 0;
  for (const auto& e : fs::recursive_directory_iterator(a.path())) {
    if (!e.is_regular_file()) continue;
    ++files;
    const fs::path rel = fs::relative(e.path(), a.path());
    INFO(rel.string());
    CHECK(splintr::testing::Slurp(e.path().string()) == splintr::testing::Slurp(b / rel.string()));
  }
  CHECK(files >= 6);  // gltf, bin, ground truth, ATTRIBUTION, wall/floor/ceiling textures, ...
}

TEST_CASE("furniture: plan errors name the line and key of a bad model prop", "[world][furniture][plan]") {
  // Each prop line is line 13 of the plan (CorridorPlan's header, then "props:").
  const std::string head = "  - {kind: model, corridor: hall, side: left, at: 3.0, ";
  struct Case {
    std::string rest, needle;
  };
  for (const Case& k : std::vector<Case>{
           {"catalog: NoSuchCatalog, model: Chair}", "props[0].catalog = NoSuchCatalog: no such furniture catalog"},
           {"catalog: ../etc, model: Chair}", "props[0].catalog = ../etc: no such furniture catalog"},
           {"catalog: BlendSwap-CC-0, model: Chiar}", "props[0].model = Chiar: no model of that name or id"},
           {"catalog: BlendSwap-CC-0, model: Dustbin, variant: 3}", "props[0].variant = 3: catalog BlendSwap-CC-0 has 1"},
           {"catalog: BlendSwap-CC-0, model: Dustbin, scale: 5}", "props[0].scale = 5"},
           {"catalog: BlendSwap-CC-0, model: Dustbin, scale: big}", "field 'props[0].scale' = 'big'"},
           {"catalog: BlendSwap-CC-0, modle: Dustbin}", "field 'props[0].modle': unknown key"},
           {"catalog: BlendSwap-CC-0}", "field 'props[0].model': missing"},
           {"catalog: BlendSwap-CC-0, model: Dustbin, width: 0.5}", "props[0].width = 0.5: a model is sized by its catalog"},
           {"catalog: BlendSwap-CC-0, model: Dustbin, offset: 1.9}", "props[0].offset = 1.9: the model reaches"},
           {"catalog: BlendSwap-CC-0, model: Dustbin, elevation: 3.5}", "props[0].elevation = 3.5: above the corridor's ceiling"},
           {"catalog: KatorLegaz, model: Full bookcase, scale: 1.5}", "props[0].scale = 1.5: the model's top"},
       }) {
    INFO(k.rest);
    const std::string e = ErrorOf(head + k.rest + "\n");
    CHECK_THAT(e, Catch::Contains("plan.yaml:13"));
    CHECK_THAT(e, Catch::Contains(k.needle));
  }
  // Model keys on other kinds, poster keys on models.
  CHECK_THAT(ErrorOf("  - {kind: poster, corridor: hall, side: left, at: 3.0, catalog: BlendSwap-CC-0}\n"),
             Catch::Contains("props[0].catalog = BlendSwap-CC-0: only for kind model"));
  CHECK_THAT(ErrorOf("  - {kind: model, corridor: hall, side: left, at: 3.0, catalog: BlendSwap-CC-0, model: Dustbin,"
                     " photo: chelsea}\n"),
             Catch::Contains("props[0].photo = chelsea: only for kind poster"));
}
