// World queries (nearest place, door poses, static collision), loading dispatch and
// writing of built worlds.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>

#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "common/file.h"
#include "internal.h"
#include "sim/world/build.h"
#include "sim/world/load.h"

namespace fs = std::filesystem;

namespace sim {

void WorldLoadLimits::Visit(common::OptionsVisitor& v) {
  v.Field("max_node_depth", &max_node_depth, "glTF node nesting, [1, 100000]");
  v.Field("max_vertices", &max_vertices, "vertices over all meshes, [1, 100000000]");
  v.Field("max_texture_pixels", &max_texture_pixels, "pixels of one texture image, [1, 268435456]");
}

std::string WorldLoadLimits::Validate() const {
  return common::FirstError({common::CheckRange("max_node_depth", max_node_depth, 1, 100000),
                             common::CheckRange("max_vertices", max_vertices, 1, 100000000),
                             common::CheckRange("max_texture_pixels", max_texture_pixels, 1, 268435456)});
}

namespace internal {

std::string OutsideDirectory(const std::string& dir, const std::string& file, const std::string& uri) {
  const fs::path u(uri);
  if (u.is_absolute()) return "an absolute path; a world's files are named relative to its directory";
  for (const fs::path& part : u) {
    if (part == "..") return "climbs out of the world directory with \"..\"";
  }
  std::error_code ec;
  const fs::path root = fs::weakly_canonical(fs::absolute(dir, ec), ec);
  if (ec) return "the world directory cannot be resolved: " + ec.message();
  const fs::path target = fs::weakly_canonical(fs::absolute(file, ec), ec);
  if (ec) return "cannot be resolved: " + ec.message();
  // Component-wise prefix: /w/hall must not accept /w/hall2/x.
  auto r = root.begin(), t = target.begin();
  for (; r != root.end() && !r->empty(); ++r, ++t) {
    if (t == target.end() || *r != *t) return "resolves outside the world directory (a symlink?)";
  }
  return "";
}

std::string SafeFileName(const std::string& name) {
  std::string out = name.empty() ? "_" : name;
  for (char& c : out) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
                    c == '-' || c == '.';
    if (!ok) c = '_';
  }
  // No leading '.' (hidden files, "..") and no ".." anywhere.
  for (size_t i = 0; i < out.size(); ++i) {
    if (out[i] == '.' && (i == 0 || out[i - 1] == '.')) out[i] = '_';
  }
  return out;
}

std::string Printable(const std::string& message) {
  std::string out;
  for (const char c : message) {
    if (out.size() >= 200) return out + "...";
    out += (c >= 32 && c < 127) ? c : ' ';
  }
  return out;
}

}  // namespace internal

// Linear scan: worlds have at most a few hundred places.
int GroundTruth::NearestPlace(double x, double y) const {
  int best = -1;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (const auto& p : places) {
    const double d2 = (p.x - x) * (p.x - x) + (p.y - y) * (p.y - y);
    if (d2 < best_d2) best_d2 = d2, best = p.id;
  }
  return best;
}

const std::vector<const char*>& DoorStateNames() {
  static const std::vector<const char*> names = {"closed", "ajar", "open"};
  return names;
}

const char* ToString(DoorState state) { return DoorStateNames().at(static_cast<size_t>(state)); }

std::optional<DoorState> DoorStateFromName(const std::string& name) {
  const auto& names = DoorStateNames();
  for (size_t i = 0; i < names.size(); ++i) {
    if (name == names[i]) return static_cast<DoorState>(i);
  }
  return std::nullopt;
}

const std::vector<const char*>& SurfaceClassNames() {
  static const std::vector<const char*> names = {"other", "floor", "wall", "ceiling", "door", "fixture", "prop"};
  return names;
}

const char* ToString(SurfaceClass surface) { return SurfaceClassNames().at(static_cast<size_t>(surface)); }

SurfaceClass InferSurfaceClass(const Mesh& mesh, const std::vector<Material>& materials) {
  if (mesh.door >= 0) return SurfaceClass::kDoor;
  if (mesh.label > 0) return SurfaceClass::kProp;
  const Material* mat =
      mesh.material >= 0 && mesh.material < static_cast<int>(materials.size()) ? &materials[mesh.material] : nullptr;
  if (mat) {
    // The builder's own materials (sim/world/src/plan.cpp).
    const auto starts = [&](const char* prefix) { return mat->name.rfind(prefix, 0) == 0; };
    if (starts("door_frame") || starts("door_handle")) return SurfaceClass::kDoor;
    if (starts("room_interior")) return SurfaceClass::kOther;
    if (mat->emissive > 0) return SurfaceClass::kFixture;
  }
  // By the normals in W.
  if (mesh.normals.empty()) return SurfaceClass::kOther;
  const glm::mat3 R_WM(mesh.X_WM);
  bool up = true, down = true, level = true;
  for (const glm::vec3& n_M : mesh.normals) {
    const glm::vec3 n = R_WM * n_M;
    const float len = glm::length(n);
    const float z = len > 0 ? n.z / len : 0.0f;
    up = up && z > 0.9f;
    down = down && z < -0.9f;
    level = level && std::fabs(z) < 0.1f;
  }
  if (up) return SurfaceClass::kFloor;
  if (down) return SurfaceClass::kCeiling;
  if (level) return SurfaceClass::kWall;
  return SurfaceClass::kOther;
}

float DoorOpenAngle(DoorState state) {
  switch (state) {
    case DoorState::kClosed: return 0.0f;
    case DoorState::kAjar: return glm::radians(20.0f);
    case DoorState::kOpen: return glm::radians(90.0f);
  }
  return 0.0f;
}

// The leaf's frame is rotated about the vertical hinge axis: X_WM' = T(h) Rz(θ) T(-h) X_WM.
glm::mat4 DoorLeafPose(const World& world, const Mesh& leaf, DoorState state) {
  if (leaf.door < 0 || leaf.door >= static_cast<int>(world.doors.size())) return leaf.X_WM;
  const Door& d = world.doors[leaf.door];
  const float angle = d.open_sign * DoorOpenAngle(state);
  glm::mat4 r = glm::translate(glm::mat4(1.0f), d.hinge_W);
  r = glm::rotate(r, angle, glm::vec3(0, 0, 1));
  r = glm::translate(r, -d.hinge_W);
  return r * leaf.X_WM;
}

CollisionTriangles StaticCollision(const World& world, const std::vector<DoorState>& doors) {
  if (!doors.empty() && doors.size() != world.doors.size())
    throw std::invalid_argument("StaticCollision: doors has " + std::to_string(doors.size()) +
                                " states, world " + world.name + " has " +
                                std::to_string(world.doors.size()) + " doors");
  CollisionTriangles out;
  for (const Mesh& m : world.meshes) {
    if (!m.collides) continue;
    glm::mat4 X_WM = m.X_WM;
    if (m.door >= 0)
      X_WM = DoorLeafPose(world, m, doors.empty() ? world.doors[m.door].state : doors[m.door]);
    const uint32_t base = static_cast<uint32_t>(out.vertices_W.size());
    for (const auto& p : m.positions) out.vertices_W.push_back(glm::vec3(X_WM * glm::vec4(p, 1.0f)));
    for (uint32_t i : m.indices) out.indices.push_back(base + i);
  }
  return out;
}

size_t TriangleCount(const World& world) {
  size_t n = 0;
  for (const auto& m : world.meshes) n += m.indices.size() / 3;
  return n;
}

namespace {

// A texture path WriteWorld may write: "textures/NAME.png" with NAME a safe file name
// (internal::SafeFileName's alphabet, no leading dot).
bool IsTexturePath(const std::string& p) {
  const std::string pre = "textures/";
  for (const std::string ext : {".png", ".jpg"}) {
    if (p.size() <= pre.size() + ext.size() || p.compare(0, pre.size(), pre) != 0 ||
        p.compare(p.size() - ext.size(), ext.size(), ext) != 0)
      continue;
    const std::string name = p.substr(pre.size(), p.size() - pre.size() - ext.size());
    return !name.empty() && name == internal::SafeFileName(name);
  }
  return false;
}

// The textures an earlier build-world wrote into `dir`: the image URIs of its world.gltf, when
// that file is ours (asset.generator) and each URI is a texture path. Unreadable or foreign
// files give none: then nothing is deleted.
std::vector<std::string> PreviouslyWrittenTextures(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  if (!fs::is_regular_file(dir / "world.gltf", ec)) return names;
  try {
    const nlohmann::json j = nlohmann::json::parse(common::ReadFile((dir / "world.gltf").string()));
    if (j.value("/asset/generator"_json_pointer, std::string()) != internal::kGenerator) return names;
    for (const auto& img : j.value("images", nlohmann::json::array())) {
      const std::string uri = img.value("uri", std::string());
      if (IsTexturePath(uri)) names.push_back(fs::path(uri).filename().string());
    }
  } catch (const std::exception&) {
    names.clear();
  }
  return names;
}

}  // namespace

// world.gltf + world.bin + textures/*.png + ground_truth.yaml. The glTF pair is written
// into a temporary sub-directory and renamed into place; PNGs and YAML atomically.
// Stale textures: only PNGs the previous build-world's world.gltf in DIR listed (its own
// output) and this world does not use are removed; any other file in DIR/textures/ stays.
// (Not a fresh directory renamed over textures/: that would delete a user's files in it too.)
void WriteWorld(const World& world, const std::string& dir) {
  std::error_code ec;
  fs::create_directories(fs::path(dir) / "textures", ec);
  if (ec) internal::Fail(dir, "", "cannot create the directory: " + ec.message());
  const std::vector<std::string> earlier = PreviouslyWrittenTextures(dir);
  // Textures, each once: PNG, or JPEG (quality 90) for the photographic ones a builder named
  // *.jpg.
  std::vector<std::string> written;
  for (size_t i = 0; i < world.materials.size(); ++i) {
    const Material& m = world.materials[i];
    if (m.texture_bgr.empty()) continue;
    if (!IsTexturePath(m.texture_path))
      internal::Fail(dir, "materials[" + std::to_string(i) + "].texture",
                     "not a texture path this writer makes (textures/NAME.png or .jpg, NAME of [A-Za-z0-9_.-])",
                     internal::Printable(m.texture_path));
    std::vector<uchar> bytes;
    if (fs::path(m.texture_path).extension() == ".jpg")
      cv::imencode(".jpg", m.texture_bgr, bytes, {cv::IMWRITE_JPEG_QUALITY, 90});
    else
      cv::imencode(".png", m.texture_bgr, bytes, {cv::IMWRITE_PNG_COMPRESSION, 9});
    common::WriteFileAtomic((fs::path(dir) / m.texture_path).string(),
                              std::string(bytes.begin(), bytes.end()));
    written.push_back(fs::path(m.texture_path).filename().string());
  }
  for (const std::string& name : earlier)
    if (std::find(written.begin(), written.end(), name) == written.end())
      fs::remove(fs::path(dir) / "textures" / name, ec);
  // glTF + bin via a temporary directory.
  const fs::path tmp = fs::path(dir) / ".tmp_gltf";
  fs::create_directories(tmp);
  internal::WriteGltf(world, (tmp / "world.gltf").string(), "world.bin");
  fs::rename(tmp / "world.bin", fs::path(dir) / "world.bin");
  fs::rename(tmp / "world.gltf", fs::path(dir) / "world.gltf");
  fs::remove_all(tmp);
  WriteGroundTruthYaml(world, (fs::path(dir) / "ground_truth.yaml").string());
  // The licences of third-party works, when there are any.
  const fs::path attribution = fs::path(dir) / "ATTRIBUTION";
  if (!world.attributions.empty()) WriteAttribution(world, attribution.string());
  else fs::remove(attribution, ec);
}

// name -> <source>/assets/hallways/<name>/; directory -> its world.gltf; file -> by
// extension (.gltf/.glb tinygltf, else assimp) with an optional sidecar YAML.
World LoadWorld(const std::string& name_or_path, const WorldLoadLimits& limits) {
  common::ThrowIfInvalid(limits.Validate(), "<world load limits>", "");
  fs::path p(name_or_path);
  if (!fs::exists(p) && p.is_relative() && !name_or_path.empty() &&
      name_or_path.find('/') == std::string::npos)
    p = fs::path(SPLINTR_SOURCE_DIR) / "assets" / "hallways" / name_or_path;
  if (!fs::exists(p))
    internal::Fail(name_or_path, "", "no such world name, directory or file");
  World world;
  fs::path mesh_file = p, truth_file;
  if (fs::is_directory(p)) {
    mesh_file = p / "world.gltf";
    if (fs::exists(p / "ground_truth.yaml")) truth_file = p / "ground_truth.yaml";
    if (!fs::exists(mesh_file)) internal::Fail(mesh_file.string(), "", "missing");
  } else {
    for (fs::path cand : {fs::path(p).replace_extension(".yaml"), fs::path(p.string() + ".yaml"),
                          p.parent_path() / "ground_truth.yaml"})
      if (fs::exists(cand) && cand != p) { truth_file = cand; break; }
  }
  world.directory = mesh_file.parent_path().string();
  world.name = fs::is_directory(p) ? fs::path(p).lexically_normal().filename().string()
                                   : p.stem().string();
  if (world.name.empty()) world.name = p.parent_path().filename().string();
  std::string ext = mesh_file.extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(c));
  bool y_up = false;  // a sidecar may state a foreign mesh's up axis
  if (!truth_file.empty()) internal::ReadGroundTruthYaml(truth_file.string(), &world, &y_up);
  if (fs::is_directory(p) && fs::exists(p / "ATTRIBUTION")) internal::ReadAttribution((p / "ATTRIBUTION").string(), &world);
  if (ext == ".gltf" || ext == ".glb") {
    internal::ReadGltf(mesh_file.string(), limits, &world);
  } else {
    internal::ReadAssimp(mesh_file.string(), y_up, limits, &world);
  }
  return world;
}

}  // namespace sim
