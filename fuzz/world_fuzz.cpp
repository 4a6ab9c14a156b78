// libFuzzer: the world loader (sim/world: glTF through tinygltf, OBJ through assimp, the
// ground-truth sidecar) on arbitrary bytes in a temporary world directory, then the static
// collision Bullet would get. The first byte (mod 3) picks the file: 0 = world.gltf (beside a
// fixed world.bin of floats and indices and a PNG texture), 1 = world.obj (beside a fixed
// world.mtl naming the PNG), 2 = ground_truth.yaml beside a fixed valid world.gltf. A file
// outside the directory (../outside.bin) exists, so a URI climbing out is found and must be
// refused.
#include <cstdint>
#include <cstring>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "fuzz_support.h"
#include "sim/world/load.h"

namespace {

namespace fs = std::filesystem;

// The world directory with its fixed companions, made once.
const fs::path& WorldDir() {
  static const fs::path dir = [] {
    const fs::path root = fuzz::ScratchDir("world");
    const fs::path d = root / "w";
    fs::create_directories(d);
    // world.bin: a unit quad (4 VEC3 positions, 4 VEC3 normals, 4 VEC2 uvs) + 6 uint32
    // indices + 6 uint16 indices, as the seed glTFs address it.
    std::vector<float> f = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0,  // positions
                            0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1,  // normals
                            0, 0, 1, 0, 1, 1, 0, 1};             // uvs
    std::vector<uint32_t> i32 = {0, 1, 2, 0, 2, 3};
    std::vector<uint16_t> i16 = {0, 1, 2, 0, 2, 3};
    std::string bin(reinterpret_cast<const char*>(f.data()), f.size() * 4);
    bin.append(reinterpret_cast<const char*>(i32.data()), i32.size() * 4);
    bin.append(reinterpret_cast<const char*>(i16.data()), i16.size() * 2);
    fuzz::WriteBytes(d / "world.bin", reinterpret_cast<const uint8_t*>(bin.data()), bin.size());
    cv::imwrite((d / "tex.png").string(), cv::Mat(4, 4, CV_8UC3, cv::Scalar(40, 120, 200)));
    const std::string mtl = "newmtl wall\nKd 0.8 0.7 0.6\nmap_Kd tex.png\n";
    fuzz::WriteBytes(d / "world.mtl", reinterpret_cast<const uint8_t*>(mtl.data()), mtl.size());
    fuzz::WriteBytes(root / "outside.bin", reinterpret_cast<const uint8_t*>(bin.data()), bin.size());
    return d;
  }();
  return dir;
}

// A valid world.gltf over world.bin: one quad, no door (the sidecar's doors may be any).
const char* kFixedGltf =
    R"({"asset":{"version":"2.0"},"buffers":[{"uri":"world.bin","byteLength":164}],)"
    R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48},{"buffer":0,"byteOffset":128,"byteLength":24}],)"
    R"("accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3"},)"
    R"({"bufferView":1,"componentType":5125,"count":6,"type":"SCALAR"}],)"
    R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],"nodes":[{"mesh":0}],)"
    R"("scenes":[{"nodes":[0]}],"scene":0})";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const fs::path& dir = WorldDir();
  const int kind = data[0] % 3;
  const bool obj = kind == 1;
  for (const char* f : {"world.obj", "world.gltf", "ground_truth.yaml"}) fs::remove(dir / f);
  const fs::path file = dir / (kind == 0 ? "world.gltf" : kind == 1 ? "world.obj" : "ground_truth.yaml");
  fuzz::WriteBytes(file, data + 1, size - 1);
  if (kind == 2) {
    fuzz::WriteBytes(dir / "world.gltf", reinterpret_cast<const uint8_t*>(kFixedGltf), std::strlen(kFixedGltf));
  }
  fuzz::CleanRejectionsOnly([&] {
    const sim::WorldLoadLimits limits{.max_node_depth = 64, .max_vertices = 100000};
    const sim::World world = sim::LoadWorld(obj ? file.string() : dir.string(), limits);
    (void)sim::StaticCollision(world, {});
  });
  return 0;
}
