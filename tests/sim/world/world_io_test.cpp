// sim/world: writing glTF + ground truth, loading through tinygltf and assimp, errors.
#include <catch2/catch.hpp>

#include "../../support/temp_dir.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>
#include <algorithm>
#include <limits>
#include <set>

#include <opencv2/imgcodecs.hpp>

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
           // Non-finite numbers and edges to no place (issue 14).
           {"name: h\nplaces:\n  - {id: 0, x: .nan, y: 0}\n", "hall.yaml:3", "places[0].x"},
           {"name: h\nlights:\n  - {p: [0, .inf, 2]}\n", "hall.yaml:3", "lights[0].p"},
           {"name: h\nplaces:\n  - {id: 0, x: 1, y: 0}\nedges:\n  - [0, 7]\n", "hall.yaml:5", "edges[0]"},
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

// ---- Hostile worlds (issue 14): offsets that wrap, cycles, limits, files outside the world.

namespace {

// A glTF of one triangle over `bin` (36 bytes of positions), with `accessor` and `view`
// replacing the defaults and `extra` appended to the top-level object.
std::string TriangleGltf(const std::string& accessor = R"({"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"})",
                         const std::string& view = R"({"buffer":0,"byteOffset":0,"byteLength":36})",
                         const std::string& buffer_uri = "tri.bin", const std::string& nodes = R"([{"mesh":0}])") {
  return R"({"asset":{"version":"2.0"},"buffers":[{"uri":")" + buffer_uri + R"(","byteLength":36}],"bufferViews":[)" + view +
         R"(],"accessors":[)" + accessor + R"(],"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"nodes":)" + nodes +
         R"(,"scenes":[{"nodes":[0]}],"scene":0})";
}

void WriteTriangleBin(const fs::path& p) {
  const float v[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  std::ofstream(p, std::ios::binary).write(reinterpret_cast<const char*>(v), sizeof(v));
}

// The InputError of loading `path` (fails the test when there is none).
common::InputError LoadInputError(const std::string& path, const sim::WorldLoadLimits& limits = {}) {
  try {
    sim::LoadWorld(path, limits);
  } catch (const common::InputError& e) {
    return e;
  }
  FAIL("loaded without an error: " << path);
  return common::InputError("", "", "", "");
}

}  // namespace

TEST_CASE("glTF: offsets and counts that wrap the bounds check are refused, never read", "[world][io][hostile]") {
  const fs::path dir = TempDir("wrap");
  WriteTriangleBin(dir / "tri.bin");
  // The valid triangle loads.
  std::ofstream(dir / "ok.gltf") << TriangleGltf();
  CHECK(sim::TriangleCount(sim::LoadWorld((dir / "ok.gltf").string())) == 1);
  struct Case { const char* name; std::string accessor, view; };
  for (const Case& c : std::vector<Case>{
           // start + stride * (count - 1) wraps to a small number: the old check passed it.
           {"accessor offset near 2^64", R"({"bufferView":0,"byteOffset":18446744073709551600,"componentType":5126,"count":3,"type":"VEC3"})",
            R"({"buffer":0,"byteOffset":0,"byteLength":36})"},
           {"view offset near 2^64", R"({"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"})",
            R"({"buffer":0,"byteOffset":18446744073709551604,"byteLength":36})"},
           {"stride past its view", R"({"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"})",
            R"({"buffer":0,"byteOffset":0,"byteLength":36,"byteStride":252})"},
           {"view longer than its buffer", R"({"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"})",
            R"({"buffer":0,"byteOffset":4,"byteLength":36})"},
           {"accessor past its view", R"({"bufferView":0,"byteOffset":4,"componentType":5126,"count":3,"type":"VEC3"})",
            R"({"buffer":0,"byteOffset":0,"byteLength":36})"},
           // Negative or fractional: tinygltf would take a negative offset as 0 silently.
           {"negative accessor offset", R"({"bufferView":0,"byteOffset":-4,"componentType":5126,"count":3,"type":"VEC3"})",
            R"({"buffer":0,"byteOffset":0,"byteLength":36})"},
           {"negative view length", R"({"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"})",
            R"({"buffer":0,"byteOffset":0,"byteLength":-36})"},
           {"fractional count", R"({"bufferView":0,"componentType":5126,"count":2.5,"type":"VEC3"})",
            R"({"buffer":0,"byteOffset":0,"byteLength":36})"},
           {"count beyond the vertex limit", R"({"bufferView":0,"componentType":5126,"count":4611686018427387904,"type":"VEC3"})",
            R"({"buffer":0,"byteOffset":0,"byteLength":36})"},
       }) {
    INFO(c.name);
    std::ofstream(dir / "bad.gltf") << TriangleGltf(c.accessor, c.view);
    const common::InputError e = LoadInputError((dir / "bad.gltf").string());
    CHECK_THAT(e.file(), Catch::Contains("bad.gltf"));
    CHECK_THAT(e.field(), Catch::StartsWith("accessors[0]") || Catch::StartsWith("bufferViews[0]"));
  }
  fs::remove_all(dir);
}

TEST_CASE("glTF: a node listing itself or an ancestor, or nesting past the limit, is refused", "[world][io][hostile]") {
  const fs::path dir = TempDir("cycle");
  WriteTriangleBin(dir / "tri.bin");
  for (const std::string& nodes : {std::string(R"([{"mesh":0,"children":[0]}])"),
                                  std::string(R"([{"children":[1]},{"children":[2]},{"mesh":0,"children":[1]}])"),
                                  std::string(R"([{"children":[1,1]},{"mesh":0}])")}) {
    INFO(nodes);
    std::ofstream(dir / "cycle.gltf") << TriangleGltf(R"({"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"})",
                                                      R"({"buffer":0,"byteOffset":0,"byteLength":36})", "tri.bin", nodes);
    const common::InputError e = LoadInputError((dir / "cycle.gltf").string());
    CHECK_THAT(e.field(), Catch::StartsWith("nodes["));
    CHECK_THAT(e.problem(), Catch::Contains("cycle"));
  }
  // A chain 10 deep: fine by default, refused with max_node_depth 5.
  std::string chain = "[";
  for (int i = 0; i < 10; ++i) chain += (i ? "," : "") + (i < 9 ? R"({"children":[)" + std::to_string(i + 1) + "]}" : R"({"mesh":0})");
  chain += "]";
  std::ofstream(dir / "deep.gltf") << TriangleGltf(R"({"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"})",
                                                   R"({"buffer":0,"byteOffset":0,"byteLength":36})", "tri.bin", chain);
  CHECK(sim::TriangleCount(sim::LoadWorld((dir / "deep.gltf").string())) == 1);
  const common::InputError e = LoadInputError((dir / "deep.gltf").string(), sim::WorldLoadLimits{.max_node_depth = 5});
  CHECK(e.field() == "nodes[5]");
  CHECK_THAT(e.problem(), Catch::Contains("max_node_depth"));
  // And the vertex limit.
  const common::InputError v = LoadInputError((dir / "deep.gltf").string(), sim::WorldLoadLimits{.max_vertices = 2});
  CHECK_THAT(v.problem(), Catch::Contains("vertex limit"));
  fs::remove_all(dir);
}

TEST_CASE("glTF and OBJ: files outside the world directory are never read, and no bytes of them printed",
          "[world][io][hostile]") {
  const fs::path root = TempDir("escape");
  const fs::path dir = root / "world";
  fs::create_directories(dir / "sub");
  // A secret outside the world, 36 bytes so a glTF buffer of that length would accept it.
  std::ofstream(root / "secret.bin") << "SECRET-BYTES-OUTSIDE-THE-WORLD-DIR!!";
  fs::create_symlink(root / "secret.bin", dir / "link.bin");
  cv::imwrite((root / "secret.png").string(), cv::Mat(4, 4, CV_8UC3, cv::Scalar(1, 2, 3)));
  for (const std::string& uri : {std::string("../secret.bin"), std::string("sub/../../secret.bin"), std::string("link.bin"),
                                std::string("%2e%2e/secret.bin"), (root / "secret.bin").string()}) {
    INFO(uri);
    std::ofstream(dir / "world.gltf") << TriangleGltf(R"({"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"})",
                                                      R"({"buffer":0,"byteOffset":0,"byteLength":36})", uri);
    const common::InputError e = LoadInputError(dir.string());
    CHECK_THAT(e.what(), !Catch::Contains("SECRET"));
  }
  std::ofstream(dir / "world.gltf") << TriangleGltf(R"({"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"})",
                                                    R"({"buffer":0,"byteOffset":0,"byteLength":36})", "../secret.bin");
  const common::InputError e = LoadInputError(dir.string());
  CHECK(e.field() == "buffers[0].uri");
  CHECK(e.value() == "../secret.bin");
  CHECK_THAT(e.problem(), Catch::Contains("out of the world directory"));
  // An absolute URI is named as such (tinygltf would join it to the directory: "not found").
  std::ofstream(dir / "world.gltf") << TriangleGltf(R"({"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"})",
                                                    R"({"buffer":0,"byteOffset":0,"byteLength":36})",
                                                    (root / "secret.bin").string());
  const common::InputError abs = LoadInputError(dir.string());
  CHECK(abs.field() == "buffers[0].uri");
  CHECK(abs.value() == (root / "secret.bin").string());
  CHECK_THAT(abs.problem(), Catch::Contains("absolute path"));
  // An image URI climbing out.
  WriteTriangleBin(dir / "tri.bin");
  std::ofstream(dir / "img.gltf")
      << R"({"asset":{"version":"2.0"},"buffers":[{"uri":"tri.bin","byteLength":36}],"bufferViews":[{"buffer":0,"byteLength":36}],)"
         R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}],"images":[{"uri":"../secret.png"}],)"
         R"("textures":[{"source":0}],"materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}],)"
         R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"material":0}]}],"nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}],"scene":0})";
  const common::InputError img = LoadInputError((dir / "img.gltf").string());
  CHECK(img.field() == "images[0].uri");
  CHECK(img.value() == "../secret.png");
  // OBJ: a material library and a texture outside the directory.
  std::ofstream(root / "evil.mtl") << "newmtl m\nKd 1 0 0\n";
  std::ofstream(dir / "lib.obj") << "mtllib ../evil.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl m\nf 1 2 3\n";
  const common::InputError lib = LoadInputError((dir / "lib.obj").string());
  CHECK(lib.value() == "../evil.mtl");
  std::ofstream(dir / "tex.mtl") << "newmtl m\nKd 1 0 0\nmap_Kd ../secret.png\n";
  std::ofstream(dir / "tex.obj") << "mtllib tex.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl m\nf 1 2 3\n";
  const common::InputError tex = LoadInputError((dir / "tex.obj").string());
  CHECK_THAT(tex.field(), Catch::StartsWith("materials[") && Catch::EndsWith("].texture"));
  CHECK(tex.value() == "../secret.png");
  fs::remove_all(root);
}

TEST_CASE("glTF: non-finite vertices are refused", "[world][io][hostile]") {
  const fs::path dir = TempDir("nan");
  const float v[9] = {0, 0, 0, std::numeric_limits<float>::quiet_NaN(), 0, 0, 0, std::numeric_limits<float>::infinity(), 0};
  std::ofstream(dir / "tri.bin", std::ios::binary).write(reinterpret_cast<const char*>(v), sizeof(v));
  std::ofstream(dir / "nan.gltf") << TriangleGltf();
  CHECK_THAT(LoadInputError((dir / "nan.gltf").string()).problem(), Catch::Contains("not finite"));
  fs::remove_all(dir);
}

TEST_CASE("build-world: material names cannot leave textures/, and only its own stale textures are deleted",
          "[world][io][hostile]") {
  const fs::path root = TempDir("names");
  const fs::path dir = root / "out";
  const std::string plan = R"(name: evil
materials:
  "../../escaped": {kind: smooth}
  "a/b": {kind: smooth}
  "a_b": {kind: carpet}
  ".hidden": {kind: floor_tile}
  ceil: {kind: ceiling_tile}
corridors:
  - {name: hall, points: [[0, 0], [4, 0]], left: "../../escaped", right: "a/b", floor: ".hidden", ceiling: ceil}
  - {name: side, points: [[4, 0], [4, 3]], left: a_b, right: a_b, floor: ".hidden", ceiling: ceil}
)";
  const sim::World world = sim::BuildWorldFromPlanText(plan, "evil.yaml");
  std::set<std::string> paths;
  for (const sim::Material& m : world.materials) {
    if (m.texture_path.empty()) continue;
    INFO(m.texture_path);
    CHECK_THAT(m.texture_path, Catch::StartsWith("textures/"));
    CHECK(m.texture_path.find('/', 9) == std::string::npos);
    CHECK(m.texture_path.find("..") == std::string::npos);
    CHECK(m.texture_path[9] != '.');
    CHECK(paths.insert(m.texture_path).second);  // "a/b" and "a_b" get distinct files
  }
  fs::create_directories(dir / "textures");
  std::ofstream(dir / "textures" / "users_own.png") << "mine";
  sim::WriteWorld(world, dir.string());
  CHECK_FALSE(fs::exists(root / "escaped.png"));
  CHECK_FALSE(fs::exists(fs::temp_directory_path() / "escaped.png"));
  CHECK(fs::exists(dir / "textures" / "users_own.png"));
  // A rebuild of another plan removes the first build's textures it does not use, keeps the user's.
  const std::string first_texture = (dir / *paths.begin()).string();
  REQUIRE(fs::exists(first_texture));
  sim::WriteWorld(sim::BuildWorldFromPlanText(kPlan, "inline"), dir.string());
  CHECK_FALSE(fs::exists(first_texture));
  CHECK(splintr::testing::Slurp(dir / "textures" / "users_own.png") == "mine");
  // The rebuilt world loads (its own textures all there).
  CHECK(sim::TriangleCount(sim::LoadWorld(dir.string())) > 0);
  fs::remove_all(root);
}

TEST_CASE("OBJ: a material library that is a directory, missing or URL-like is refused before assimp",
          "[world][io][hostile]") {
  // fopen succeeds on a directory, and assimp's OBJ importer then threw while reading the
  // "library" and never closed it; a URL-like "wor://" made it erase a negative length (both
  // fuzz_world, under ASan). The library must be a regular file in the mesh's directory.
  const fs::path dir = TempDir("mtl_dir");
  fs::create_directories(dir / "lib");
  for (const std::string& lib : {std::string("lib"), std::string("."), std::string("world://."), std::string("wor://"),
                                 std::string("missing.mtl")}) {
    INFO(lib);
    std::ofstream(dir / "m.obj") << "v 0 0 0\nmtllib " << lib << "\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    const common::InputError e = LoadInputError((dir / "m.obj").string());
    CHECK(e.file() == (dir / "m.obj").string() + ":2");
    CHECK(e.field() == "mtllib");
    CHECK(e.value() == lib);
  }
  // A library beside the mesh loads.
  std::ofstream(dir / "ok.mtl") << "newmtl m\nKd 1 0 0\n";
  std::ofstream(dir / "m.obj") << "mtllib ok.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl m\nf 1 2 3\n";
  CHECK(sim::TriangleCount(sim::LoadWorld((dir / "m.obj").string())) == 1);
  fs::remove_all(dir);
}

TEST_CASE("OBJ: face indices that name no vertex are refused with the line, before assimp", "[world][io][hostile]") {
  // assimp threw on them halfway through its mesh and leaked it (fuzz_world, LeakSanitizer).
  const fs::path dir = TempDir("obj_index");
  const std::string head = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n";
  for (const auto& [face, token] : std::vector<std::pair<std::string, std::string>>{
           {"f 1 2 5", "5"}, {"f 1 2 0", "0"}, {"f 1 2 -4", "-4"}, {"f 1/2 2/1 3/1", "1/2"},
           {"f 1//2 2//1 3//1", "1//2"}, {"f 1 2 x", "x"}, {"f 1 2 3.5", "3.5"}}) {
    INFO(face);
    std::ofstream(dir / "m.obj") << head << face << "\n";
    const common::InputError e = LoadInputError((dir / "m.obj").string());
    CHECK(e.file() == (dir / "m.obj").string() + ":6");
    CHECK(e.field() == "f");
    CHECK(e.value() == token);
  }
  // Valid forms load: plain, v/vt, v//vn, v/vt/vn and negative (relative) indices.
  std::ofstream(dir / "m.obj") << head << "f 1 2 3\nf 1/1 2/1 3/1\nf 1//1 2//1 3//1\nf 1/1/1 2/1/1 3/1/1\nf -3 -2 -1\n";
  CHECK(sim::TriangleCount(sim::LoadWorld((dir / "m.obj").string())) == 5);
  fs::remove_all(dir);
}
