// Internals of sim/world shared between its source files.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "common/errors.h"
#include "sim/world/load.h"
#include "sim/world/world.h"

struct aiMaterial;
struct aiMesh;
namespace YAML { class Node; }
namespace cv::freetype { class FreeType2; }

namespace sim::internal {

// A user-input error naming the file (with ":line" when known), the field and the value.
[[noreturn]] inline void Fail(const std::string& file, const std::string& field,
                              const std::string& problem, const std::string& value = "") {
  throw common::InputError(file, field, value, problem);
}

// "" when `c` is empty (the default) or [r, g, b] in [0, 1] (plan colours, after "#rrggbb"
// was rewritten as a list).
inline std::string CheckColour(const char* key, const std::vector<double>& c) {
  if (c.empty()) return "";
  bool ok = c.size() == 3;
  for (const double x : c) ok = ok && x >= 0 && x <= 1;
  return ok ? "" : std::string(key) + " = <list>: expected [r, g, b] in [0, 1] or \"#rrggbb\"";
}

// A plan colour [r, g, b] as a cv::Vec3f, or `fallback` when it is empty (the default).
inline cv::Vec3f ColourOr(const std::vector<double>& c, cv::Vec3f fallback) {
  if (c.empty()) return fallback;
  return {static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2])};
}

// FNV-1a, a stable string hash for seeding per-object generators.
inline uint64_t Fnv1a(const std::string& s, uint64_t h = 1469598103934665603ull) {
  for (unsigned char c : s) { h ^= c; h *= 1099511628211ull; }
  return h;
}

// ---- Procedural textures (textures.cpp). Colours are RGB in [0,1]; images BGR. ----
// The FreeType2 renderer of a font file (a file name in DejaVu's directory, or an absolute
// path), loaded once per process.
cv::freetype::FreeType2& Font(const std::string& file);
// Text centred horizontally at `cx` with its cap line at `top`, shrunk to fit `max_w`.
void CenteredText(cv::Mat& img, const std::string& text, const std::string& font, int height, int cx, int top,
                  const cv::Scalar& color, int max_w);
// Cork in a wooden frame, w x h px, drawn with `rng`.
cv::Mat CorkBoard(cv::RNG& rng, int w, int h);
// An RGB colour as an 8-bit BGR scalar (0..255), scaled and clamped.
cv::Scalar Bgr(const cv::Vec3f& rgb, float scale = 1.0f);
// A float BGR image in [0, 1] as 8-bit; a w x h float BGR image of one colour.
cv::Mat ToU8(const cv::Mat& img32);
cv::Mat Filled(int w, int h, const cv::Vec3f& rgb);
cv::Mat WallTexture(const std::string& kind, const cv::Vec3f& rgb, uint64_t seed, int size);
cv::Mat RoomPlateTexture(const std::string& number, const cv::Vec3f& rgb, int w, int h);
cv::Mat NamePlateTexture(const std::string& name, const cv::Vec3f& rgb, int w, int h);
cv::Mat PosterTexture(const std::string& title, const std::string& text, int logo_index,
                      uint64_t seed, int w, int h);
cv::Mat LogoTexture(const std::string& text, int logo_index, uint64_t seed, int size);
cv::Mat BulletinTexture(uint64_t seed, int w, int h);
cv::Mat ExitSignTexture(int w, int h);
cv::Mat ElevatorTexture(const cv::Vec3f& rgb, uint64_t seed, int w, int h);
cv::Mat DoorLeafTexture(const cv::Vec3f& rgb, uint64_t seed, int w, int h, bool kick_plate = true);
cv::Mat SignTexture(const std::string& text, const cv::Vec3f& bg, const cv::Vec3f& fg,
                    int w, int h);

// ---- Ground truth (ground_truth_io.cpp). ----
// Reads places/edges/props/doors/lights/ambient from a ground-truth YAML file into
// `world` (keeps meshes and materials). Mesh metadata is not part of this file.
// `y_up` (optional) receives the sidecar's `up_axis: y` for foreign meshes.
void ReadGroundTruthYaml(const std::string& path, World* world, bool* y_up = nullptr);

// ---- ATTRIBUTION (attribution_io.cpp): appends its works to world->attributions. ----
void ReadAttribution(const std::string& path, World* world);

// ---- glTF (gltf_io.cpp). Coordinates: W is +z up, glTF +y up. ----
void WriteGltf(const World& world, const std::string& gltf_path, const std::string& bin_name);
void ReadGltf(const std::string& path, const WorldLoadLimits& limits, World* world);

// ---- assimp (assimp_io.cpp): any other mesh format, assumed +z up unless the
// sidecar says `up_axis: y`. ----
void ReadAssimp(const std::string& path, bool y_up, const WorldLoadLimits& limits, World* world);
// An assimp material's name, diffuse colour (grey 0.8 when it has none) and diffuse texture
// path as written in the file ("" = none).
struct AiMaterial {
  std::string name;
  glm::vec3 color{0.8f};
  std::string texture;
};
AiMaterial ReadAiMaterial(const aiMaterial& am);
// Appends an assimp mesh's vertices (normals: `default_normal` when it has none; uvs with v
// flipped to image rows, as sim::Mesh) and its triangles (points and lines are dropped).
void CopyAiMesh(const aiMesh& am, glm::vec3 default_normal, std::vector<glm::vec3>* positions,
                std::vector<glm::vec3>* normals, std::vector<glm::vec2>* uvs, std::vector<uint32_t>* indices);

// ---- Path safety (world.cpp): a world directory is a trust boundary. ----
// "" when `file` (a path as it will be opened) resolves inside `dir` (symlinks followed, by
// std::filesystem::weakly_canonical), else what is wrong. `uri` is the name as written in the
// file, refused outright when absolute or containing a ".." part.
std::string OutsideDirectory(const std::string& dir, const std::string& file, const std::string& uri);
// `name` as a file name: every character outside [A-Za-z0-9_.-] becomes '_', and so does a
// leading '.' and a '.' after a '.' (no separators, no "..", no hidden files); "" is "_".
std::string SafeFileName(const std::string& name);
// The asset.generator of worlds written by WriteGltf.
inline constexpr const char* kGenerator = "splintr-sim build-world";
// A third-party message made safe to print: printable ASCII only, at most 200 characters.
std::string Printable(const std::string& message);

// ---- The mesh list of a world being built (plan.cpp, dressing.cpp, furniture.cpp). ----
// The build holds `Mesh&` into world.meshes across later meshes' creation (the dressing keeps
// a face mesh while it makes its decal mesh; a door's leaf, hardware and glass meshes are
// fetched together), so the list must never reallocate while a world is built: the build
// reserves kMaxBuildMeshes, and every mesh goes in through PushBuildMesh, which refuses (an
// InputError naming `source`) the one that would not fit instead of moving the others. A
// generated building makes about 250 meshes; a plan within PlanLimits far fewer than this.
inline constexpr size_t kMaxBuildMeshes = size_t{1} << 16;
inline Mesh& PushBuildMesh(World* world, Mesh&& m, const std::string& source) {
  if (world->meshes.size() >= world->meshes.capacity() || world->meshes.size() >= kMaxBuildMeshes) {
    throw common::InputError(source, "meshes", std::to_string(world->meshes.size() + 1),
                             "more meshes than a world may hold (" + std::to_string(kMaxBuildMeshes) + ")");
  }
  world->meshes.push_back(std::move(m));
  return world->meshes.back();
}

}  // namespace sim::internal
