// Sweet Home 3D furniture catalogs (.sh3f, Debian's sweethome3d-furniture): a zip archive of
// OBJ + MTL + texture files and a PluginFurnitureCatalog.properties listing every model (id,
// name, category, model path, size in cm, creator, licence). Read at build time only: a built
// world holds its own copy of each model's triangles and textures.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <opencv2/core.hpp>

namespace sim::internal {

// Read-only access to the entries of a zip file (minizip, zlib's contrib/minizip).
class ZipArchive {
 public:
  // Throws std::runtime_error naming the path when it is not a readable zip file.
  explicit ZipArchive(const std::string& path);
  ~ZipArchive();
  ZipArchive(const ZipArchive&) = delete;
  ZipArchive& operator=(const ZipArchive&) = delete;

  const std::string& path() const { return path_; }
  // Entry names as stored ("dir/file.obj"), in archive order.
  const std::vector<std::string>& names() const { return names_; }
  bool Has(const std::string& name) const;
  // The bytes of entry `name`, or nullopt when there is none (or it cannot be inflated).
  std::optional<std::string> Read(const std::string& name) const;

 private:
  std::string path_;
  void* zip_ = nullptr;  // unzFile
  std::vector<std::string> names_;
};

// A Java .properties text (ISO-8859-1, \uXXXX escapes, '\' continuation lines) as UTF-8
// key -> value.
std::map<std::string, std::string> ParseProperties(const std::string& latin1_text);

// One catalog entry (keys "<key>#<n>" of PluginFurnitureCatalog.properties).
struct CatalogModel {
  int number = 0;                 // n of the "#n" keys
  std::string id;                 // e.g. "Blend Swap CC-0#plasticChair"
  std::string name;               // e.g. "Chair"
  std::string category;           // e.g. "Living room"
  std::string creator;            // e.g. "exL"
  std::string model;              // entry of the OBJ in the archive, e.g. "blendswap-cc-0/plasticChair/plasticChair.obj"
  double width_cm = 0, depth_cm = 0, height_cm = 0;  // the model's box, x, z, y of the OBJ after modelRotation
  double elevation_cm = 0;        // base above the floor (wall-mounted models), cm
  std::optional<std::array<float, 9>> rotation;  // modelRotation, row-major, applied to the OBJ first
  std::string licence;            // the entry's own licence, else the catalog's
};

struct Catalog {
  std::string stem;               // the file's stem, e.g. "BlendSwap-CC-0"
  std::string path;               // the .sh3f file
  std::string id, name, version, provider;  // catalog-level keys
  std::string licence;            // catalog-level licence (may be empty)
  std::string licence_url;        // the first creativecommons.org address in LICENSE.TXT, if any
  std::vector<CatalogModel> models;  // in catalog order
};

// Reads the catalog of an open archive. Throws std::runtime_error when it has no
// PluginFurnitureCatalog.properties.
Catalog ReadCatalog(const ZipArchive& zip, const std::string& stem);

// A model's geometry as loaded (OBJ units and axes, y up), one mesh per material.
struct ModelMaterial {
  std::string name;               // the MTL's material name
  glm::vec3 color{0.8f};          // Kd, linear RGB in [0, 1]
  float opacity = 1.0f;           // d (1 = opaque)
  cv::Mat texture_bgr;            // map_Kd decoded, may be empty
  std::string texture_entry;      // its archive entry
};
struct ModelMesh {
  std::vector<glm::vec3> positions, normals;
  std::vector<glm::vec2> uvs;     // v down (image rows), like sim::Mesh
  std::vector<uint32_t> indices;  // 3 per triangle
  int material = 0;               // into LoadedModel::materials
};
struct LoadedModel {
  std::vector<ModelMaterial> materials;
  std::vector<ModelMesh> meshes;
  std::string original_title;     // from a BLENDSWAP_LICENSE.txt beside the OBJ, if any
  std::string original_author;
  std::string original_url;
};

// Loads a catalog model's OBJ, MTL and textures from the archive through assimp (an
// in-memory IOSystem over the zip). Throws std::runtime_error naming the entry on failure.
LoadedModel LoadCatalogModel(const ZipArchive& zip, const CatalogModel& model);

}  // namespace sim::internal
