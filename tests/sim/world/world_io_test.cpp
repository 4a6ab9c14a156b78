// sim/world: writing glTF + ground truth, loading through tinygltf and assimp, errors.
#include <catch2/catch.hpp>

#include "../../support/temp_dir.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>
#include <algorithm>

#include "common/errors.h"
#include "sim/world/build.h"
#include "sim/world/load.h"

namespace fs = std::filesystem;

namespace {

const char* kPlan = R"(
name: io_corridor
seed: 5
materials:
  wall: {kind: smooth, color: "#c0d0e0"}
  floor: {kind: floor_tile}
  ceil: {kind: ceiling_tile}
corridors:
  - {name: hall, points: [[0, 0], [6, 0], [6, 4]], left: wall, right: wall, floor: floor, ceiling: ceil}
doors:
  - {corridor: hall, side: right, at: 2.5, number: "7", state: ajar}
props:
  - {kind: exit_sign, corridor: hall, side: left, at: 4.0}
  - {kind: fire_extinguisher, corridor: hall, side: left, at: 2.0}
)";

fs::path TempDir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("splintr_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}


std::string LoadError(const std::string& path) {
  try {
    sim::LoadWorld(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("build -> write -> load keeps triangles, props, doors, places", "[world][io]") {
  const sim::World built = sim::BuildWorldFromPlanText(kPlan, "inline");
  const fs::path dir = TempDir("io");
  sim::WriteWorld(built, dir.string());
  REQUIRE(fs::exists(dir / "world.gltf"));
  REQUIRE(fs::exists(dir / "world.bin"));
  REQUIRE(fs::exists(dir / "ground_truth.yaml"));
  const sim::World loaded = sim::LoadWorld(dir.string());
  CHECK(loaded.meshes.size() == built.meshes.size());
  CHECK(sim::TriangleCount(loaded) == sim::TriangleCount(built));
  CHECK(loaded.truth.props.size() == built.truth.props.size());
  CHECK(loaded.doors.size() == built.doors.size());
  CHECK(loaded.doors[0].state == sim::DoorState::kAjar);
  CHECK(loaded.truth.places.size() == built.truth.places.size());
  CHECK(loaded.truth.edges == built.truth.edges);
  CHECK(loaded.lights.size() == built.lights.size());
  // Geometry comes back in W (the +y-up glTF frame is undone): same world-space vertices.
  for (size_t i = 0; i < built.meshes.size(); ++i) {
    const auto& a = built.meshes[i];
    const auto& b = loaded.meshes[i];
    REQUIRE(a.positions.size() == b.positions.size());
    CHECK(a.label == b.label);
    CHECK(a.door == b.door);
    CHECK(a.collides == b.collides);
    const glm::vec3 pa = glm::vec3(a.X_WM * glm::vec4(a.positions[0], 1));
    const glm::vec3 pb = glm::vec3(b.X_WM * glm::vec4(b.positions[0], 1));
    CHECK(glm::length(pa - pb) < 1e-5f);
  }
  // Textures round-trip bit-exactly (PNG is lossless).
  for (size_t i = 0; i < built.materials.size(); ++i) {
    const auto& a = built.materials[i].texture_bgr;
    const auto& b = loaded.materials[i].texture_bgr;
    REQUIRE(a.empty() == b.empty());
    if (!a.empty()) CHECK(cv::norm(a, b, cv::NORM_INF) == 0);
    CHECK(loaded.materials[i].emissive == Approx(built.materials[i].emissive));
  }
  fs::remove_all(dir);
}

TEST_CASE("building the same plan twice writes identical bytes", "[world][io]") {
  const fs::path a = TempDir("det_a"), b = TempDir("det_b");
  sim::WriteWorld(sim::BuildWorldFromPlanText(kPlan, "inline"), a.string());
  sim::WriteWorld(sim::BuildWorldFromPlanText(kPlan, "inline"), b.string());
  size_t files = 0;
  for (const auto& e : fs::recursive_directory_iterator(a)) {
    if (!e.is_regular_file()) continue;
    ++files;
    const fs::path other = b / fs::relative(e.path(), a);
    REQUIRE(fs::exists(other));
    CHECK(splintr::testing::Slurp(e.path()) == splintr::testing::Slurp(other));
  }
  CHECK(files >= 5);
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST_CASE("an OBJ hallway loads through assimp with a sidecar ground truth", "[world][io]") {
  const fs::path dir = TempDir("obj");
  // A 4 m x 2 m floor and two 2.5 m walls, +z up, one material.
  std::ofstream(dir / "hall.mtl") << "newmtl paint\nKd 0.7 0.6 0.5\n";
  std::ofstream(dir / "hall.obj") << "mtllib hall.mtl\nusemtl paint\n"
                                     "v 0 -1 0\nv 4 -1 0\nv 4 1 0\nv 0 1 0\n"
                                     "v 0 1 2.5\nv 4 1 2.5\nv 0 -1 2.5\nv 4 -1 2.5\n"
                                     "f 1 2 3\nf 1 3 4\n"
                                     "f 4 3 6\nf 4 6 5\n"
                                     "f 1 7 8\nf 1 8 2\n";
  std::ofstream(dir / "hall.yaml") << "name: obj_hall\nup_axis: z\n"
                                      "places:\n  - {id: 0, x: 1, y: 0, yaw: 0}\n  - {id: 1, x: 2, y: 0, yaw: 0}\n"
                                      "edges: [[0, 1]]\n"
                                      "props:\n  - {label: 1, name: sign, kind: sign, p: [2, 0.99, 1.6], yaw: -1.5708, size: [0.3, 0.2]}\n";
  const sim::World w = sim::LoadWorld((dir / "hall.obj").string());
  CHECK(w.name == "obj_hall");
  CHECK(sim::TriangleCount(w) == 6);
  CHECK(w.truth.places.size() == 2);
  CHECK(w.truth.edges.size() == 1);
  CHECK(w.truth.props.size() == 1);
  CHECK(w.truth.NearestPlace(1.9, 0.3) == 1);
  REQUIRE(!w.materials.empty());
  CHECK(w.materials[w.meshes[0].material].color.x == Approx(0.7f));
  // All vertices within the hallway box, z up.
  const sim::CollisionTriangles c = sim::StaticCollision(w, {});
  float zmax = 0;
  for (const auto& v : c.vertices_W) zmax = std::max(zmax, v.z);
  CHECK(zmax == Approx(2.5f));
  fs::remove_all(dir);
}

TEST_CASE("a bad ground-truth sidecar names the file, the line and the dotted key", "[world][io]") {
  const fs::path dir = TempDir("bad_truth");
  std::ofstream(dir / "hall.obj") << "v 0 -1 0\nv 4 -1 0\nv 4 1 0\nf 1 2 3\n";
  struct Case {
    const char* sidecar;
    const char* file;   // file:line
    const char* field;  // dotted key
  };
  for (const Case& k : std::vector<Case>{
           {"name: h\ndoors:\n  - {id: d, state: shut}\n", "hall.yaml:3", "doors[0].state"},
           {"name: h\nplaces:\n  - {id: 0, x: 1, y: 0}\n  - {id: 1, x: one, y: 0}\n", "hall.yaml:4", "places[1].x"},
           {"name: h\nprops:\n  - {label: 0, name: s, p: [0, 0, 1]}\n", "hall.yaml:3", "props[0].label"},
           {"name: h\nplaces:\n  - {id: 0, x: 1, y: 0, heading: 2}\n", "hall.yaml:3", "places[0].heading"},
           {"name: h\nup_axis: z\nlamps: []\n", "hall.yaml:3", "lamps"},
           {"name: h\nedges: {a: 1}\n", "hall.yaml:2", "edges"},
       }) {
    INFO(k.sidecar);
    std::ofstream(dir / "hall.yaml") << k.sidecar;
    try {
      sim::LoadWorld((dir / "hall.obj").string());
      FAIL("no error");
    } catch (const common::InputError& e) {
      CHECK(fs::path(e.file()).filename().string() == k.file);
      CHECK(e.field() == k.field);
    }
  }
  fs::remove_all(dir);
}

TEST_CASE("malformed glTF and missing worlds give clear errors", "[world][io]") {
  const fs::path dir = TempDir("bad");
  std::ofstream(dir / "broken.gltf") << "{ \"asset\": {\"version\": \"2.0\"}, \"meshes\": [ {";
  CHECK_THAT(LoadError((dir / "broken.gltf").string()), Catch::Contains("broken.gltf"));
  // Valid JSON, but an accessor pointing past its buffer.
  std::ofstream(dir / "short.bin", std::ios::binary) << "abcd";
  std::ofstream(dir / "short.gltf")
      << R"({"asset":{"version":"2.0"},"buffers":[{"uri":"short.bin","byteLength":4}],)"
         R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":4}],)"
         R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}],)"
         R"("meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}],"scene":0})";
  CHECK_THAT(LoadError((dir / "short.gltf").string()), Catch::Contains("short.gltf"));
  CHECK_THAT(LoadError("no_such_world_xyz"), Catch::Contains("no_such_world_xyz"));
  std::ofstream(dir / "junk.obj") << "this is not a mesh\n";
  CHECK_THAT(LoadError((dir / "junk.obj").string()), Catch::Contains("junk.obj"));
  fs::remove_all(dir);
}

TEST_CASE("shipped worlds load by name and match their plans", "[world][io]") {
  for (const std::string name : {"boyd_floor1", "boyd_floor1_plain", "aliasing_corridor", "elevator_lobbies", "furniture_demo", "dressing_demo"}) {
    INFO(name);
    const fs::path dir = fs::path(SPLINTR_SOURCE_DIR) / "assets" / "hallways" / name;
    const sim::World loaded = sim::LoadWorld(name);
    const sim::World built = sim::BuildWorldFromPlan((dir / "plan.yaml").string());
    CHECK(loaded.name == name);
    CHECK(sim::TriangleCount(loaded) == sim::TriangleCount(built));
    CHECK(loaded.truth.props.size() == built.truth.props.size());
    CHECK(loaded.truth.places.size() == built.truth.places.size());
  }
  // boyd_floor1: ≈70 m of corridor at 1 m spacing, props of every kind.
  const sim::World boyd = sim::LoadWorld("boyd_floor1");
  CHECK(boyd.truth.places.size() >= 65);
  CHECK(boyd.truth.places.size() <= 80);
  for (const std::string kind : {"room_plate", "name_plate", "poster", "logo", "exit_sign", "emergency_light",
                                 "fire_extinguisher", "water_fountain", "bulletin_board", "elevator_door"}) {
    INFO(kind);
    CHECK(std::any_of(boyd.truth.props.begin(), boyd.truth.props.end(), [&](const sim::Prop& p) { return p.kind == kind; }));
  }
}

TEST_CASE("plan: the shipped plans rebuild their shipped worlds byte for byte", "[world][io]") {
  for (const std::string name : {"boyd_floor1", "boyd_floor1_plain", "aliasing_corridor", "elevator_lobbies", "cascade_eval", "furniture_demo", "dressing_demo"}) {
    INFO(name);
    const fs::path shipped = fs::path(SPLINTR_SOURCE_DIR) / "assets" / "hallways" / name;
    const fs::path out = fs::temp_directory_path() / ("splintr_rebuild_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(out);
    sim::WriteWorld(sim::BuildWorldFromPlan((shipped / "plan.yaml").string()), out.string());
    size_t files = 0;
    for (const auto& e : fs::recursive_directory_iterator(out)) {
      if (!e.is_regular_file()) continue;
      ++files;
      const fs::path rel = fs::relative(e.path(), out);
      INFO(rel.string());
      REQUIRE(fs::exists(shipped / rel));
      CHECK(splintr::testing::Slurp(e.path()) == splintr::testing::Slurp(shipped / rel));
    }
    // And nothing shipped is missing from the rebuild (plan.yaml is the input).
    size_t shipped_files = 0;
    for (const auto& e : fs::recursive_directory_iterator(shipped)) shipped_files += e.is_regular_file();
    CHECK(files + 1 == shipped_files);
    fs::remove_all(out);
  }
}
