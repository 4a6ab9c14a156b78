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

namespace YAML { class Node; }

namespace sim::internal {

// A user-input error naming the file (with ":line" when known), the field and the value.
[[noreturn]] inline void Fail(const std::string& file, const std::string& field,
                              const std::string& problem, const std::string& value = "") {
  throw common::InputError(file, field, value, problem);
}

// FNV-1a, a stable string hash for seeding per-object generators.
inline uint64_t Fnv1a(const std::string& s, uint64_t h = 1469598103934665603ull) {
  for (unsigned char c : s) { h ^= c; h *= 1099511628211ull; }
  return h;
}

// ---- Procedural textures (textures.cpp). Colours are RGB in [0,1]; images BGR. ----
cv::Mat WallTexture(const std::string& kind, const cv::Vec3f& rgb, uint64_t seed, int size);
cv::Mat RoomPlateTexture(const std::string& number, const cv::Vec3f& rgb, int w, int h);
cv::Mat NamePlateTexture(const std::string& name, const cv::Vec3f& rgb, int w, int h);
cv::Mat PosterTexture(const std::string& title, const std::string& text, int logo_index,
                      uint64_t seed, int w, int h);
cv::Mat LogoTexture(const std::string& text, int logo_index, uint64_t seed, int size);
cv::Mat BulletinTexture(uint64_t seed, int w, int h);
cv::Mat ExitSignTexture(int w, int h);
cv::Mat ElevatorTexture(const cv::Vec3f& rgb, uint64_t seed, int w, int h);
cv::Mat DoorLeafTexture(const cv::Vec3f& rgb, uint64_t seed, int w, int h);
cv::Mat SignTexture(const std::string& text, const cv::Vec3f& bg, const cv::Vec3f& fg,
                    int w, int h);

// ---- Ground truth (ground_truth_io.cpp). ----
// Reads places/edges/props/doors/lights/ambient from a ground-truth YAML file into
// `world` (keeps meshes and materials). Mesh metadata is not part of this file.
// `y_up` (optional) receives the sidecar's `up_axis: y` for foreign meshes.
void ReadGroundTruthYaml(const std::string& path, World* world, bool* y_up = nullptr);

// ---- glTF (gltf_io.cpp). Coordinates: W is +z up, glTF +y up. ----
void WriteGltf(const World& world, const std::string& gltf_path, const std::string& bin_name);
void ReadGltf(const std::string& path, const WorldLoadLimits& limits, World* world);

// ---- assimp (assimp_io.cpp): any other mesh format, assumed +z up unless the
// sidecar says `up_axis: y`. ----
void ReadAssimp(const std::string& path, bool y_up, const WorldLoadLimits& limits, World* world);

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

}  // namespace sim::internal
