// Internals of sim/world shared between its source files.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "common/errors.h"
#include "sim/world/world.h"

namespace YAML { class Node; }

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
// An RGB colour as an 8-bit BGR scalar (0..255), scaled and clamped.
cv::Scalar Bgr(const cv::Vec3f& rgb, float scale = 1.0f);
// A float BGR image in [0, 1] as 8-bit; a w x h float BGR image of one colour.
cv::Mat ToU8(const cv::Mat& img32);
cv::Mat Filled(int w, int h, const cv::Vec3f& rgb);
// Text in a DejaVu font (`font` a file name) centred horizontally at `cx` with its cap line
// at `top`, shrunk until it fits `max_w`.
void CenteredText(cv::Mat& img, const std::string& text, const std::string& font, int height, int cx, int top,
                  const cv::Scalar& color, int max_w);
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

// ---- glTF (gltf_io.cpp). Coordinates: W is +z up, glTF +y up. ----
void WriteGltf(const World& world, const std::string& gltf_path, const std::string& bin_name);
void ReadGltf(const std::string& path, World* world);

// ---- assimp (assimp_io.cpp): any other mesh format, assumed +z up unless the
// sidecar says `up_axis: y`. ----
void ReadAssimp(const std::string& path, bool y_up, World* world);

}  // namespace sim::internal
