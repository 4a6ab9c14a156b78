// Furniture props (plan kind `model`): Sweet Home 3D catalog models (sh3f.h) scaled to their
// catalog size, stood on the floor against a wall or free in the corridor, and copied into
// the world as labelled meshes, an invisible convex collision prism, a ground-truth prop and
// an attribution entry.
#pragma once

#include <map>
#include <memory>
#include <string>

#include <glm/glm.hpp>

#include "sh3f.h"
#include "sim/world/world.h"

namespace sim::internal {

// Where Debian's sweethome3d-furniture (1.8) installs its catalogs.
constexpr const char* kFurnitureDir = "/usr/share/sweethome3d/furniture";

// Textures of models are copied at most this many pixels on their longer side (INTER_AREA):
// 512 px over a 1.9 m bookcase is 3.7 px/cm, finer than the webcam's ≈ 1.3 px/cm at 1 m.
constexpr int kModelTextureMaxPx = 512;

// Materials more transparent than this (MTL d) are left out: the renderer draws opaque only,
// and an opaque pane would hide what a glass door shows.
constexpr float kMinOpacity = 0.5f;

// The catalogs a build opens, each once, and the models it loads, each once. Nothing is read
// until a plan asks for a model.
class FurnitureLibrary {
 public:
  explicit FurnitureLibrary(std::string dir = kFurnitureDir) : dir_(std::move(dir)) {}

  // Resolves a plan's catalog, model (a name, case-insensitive, or an id) and variant (the
  // k-th model of that name in catalog order; -1 = drawn with `seed`). "" when found, with
  // *catalog and *model set; else a Validate()-style message "key = value: problem" (key
  // catalog, model or variant).
  std::string Resolve(const std::string& catalog, const std::string& model, int variant, uint64_t seed,
                      const Catalog** catalog_out, const CatalogModel** model_out);
  // The geometry of a resolved model (loaded on first use). Throws std::runtime_error.
  const LoadedModel& Geometry(const Catalog& catalog, const CatalogModel& model);

 private:
  struct Open {
    std::unique_ptr<ZipArchive> zip;
    Catalog catalog;
  };
  std::string dir_;
  std::map<std::string, Open> catalogs_;                    // by stem
  std::map<std::string, LoadedModel> models_;               // by stem + "\n" + id
};

// How a model stands in the corridor: a point on the wall line, the wall's inward normal,
// the gap between the wall and the model's footprint, a turn about the vertical and a scale.
struct FurniturePlacement {
  glm::vec2 wall_point{0.0f};     // on the wall line, W, m
  glm::vec2 inward{0.0f, 1.0f};   // unit wall normal into the corridor
  float offset = 0.01f;           // wall to footprint, m
  float yaw = 0.0f;               // turn about +z from "back to the wall", rad
  float scale = 1.0f;             // uniform, on the catalog size
  float elevation = -1.0f;        // base above the floor, m; < 0 = the catalog's
  std::string prop_name;          // Prop::name
};

struct PlacedFurniture {
  int label = 0;                  // the prop's label
  float reach = 0.0f;             // wall to the far side of the footprint, m
  size_t triangles = 0;           // visible triangles added
};

// Adds the model to `world`: one mesh per kept material (labelled, not colliding), the convex
// prism of its footprint from base to top (collides, invisible), the prop (kind "model",
// centre of its box, facing, width x height, depth, catalog id) and its attribution. Only
// within a build (`world` reserved as internal::PushBuildMesh requires).
PlacedFurniture AddFurniture(const Catalog& catalog, const CatalogModel& model, const LoadedModel& geometry,
                             const FurniturePlacement& placement, World* world);

// Adds `entry` to world->attributions, or only its used_by to an entry of the same kind and
// title.
void Attribute(World* world, Attribution entry);

}  // namespace sim::internal
