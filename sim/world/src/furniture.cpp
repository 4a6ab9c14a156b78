// Furniture props: catalog lookup, placement (OBJ y-up, front +z -> W z-up against a wall),
// materials and textures copied into the world, the convex collision prism, ground truth
// and attribution.
#include "furniture.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "common/rng.h"
#include "internal.h"

namespace fs = std::filesystem;

namespace sim::internal {
namespace {

std::string Lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Lower-case letters, digits and '_' only (material and texture file names).
std::string Slug(const std::string& s) {
  std::string out;
  for (unsigned char c : s) out += std::isalnum(c) ? static_cast<char>(std::tolower(c)) : '_';
  return out;
}

std::string Join(const std::vector<std::string>& items, size_t max_items) {
  std::string out;
  for (size_t i = 0; i < items.size() && i < max_items; ++i) out += (i ? ", " : "") + items[i];
  if (items.size() > max_items) out += ", ...";
  return out;
}

// Andrew's monotone chain: the convex hull of `p`, counter-clockwise, no repeated point.
std::vector<glm::vec2> ConvexHull(std::vector<glm::vec2> p) {
  std::sort(p.begin(), p.end(), [](glm::vec2 a, glm::vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  auto cross = [](glm::vec2 o, glm::vec2 a, glm::vec2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); };
  std::vector<glm::vec2> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

// A vertical prism over the convex polygon `hull` (CCW) from z0 to z1, faces outward.
void AddPrism(Mesh& m, const std::vector<glm::vec2>& hull, float z0, float z1) {
  const size_t n = hull.size();
  if (n < 3) return;
  for (size_t i = 0; i < n; ++i) {
    const glm::vec2 a = hull[i], b = hull[(i + 1) % n];
    const glm::vec2 d = glm::normalize(b - a);
    const glm::vec3 nrm(d.y, -d.x, 0.0f);  // outward for a CCW polygon
    const uint32_t base = static_cast<uint32_t>(m.positions.size());
    m.positions.insert(m.positions.end(), {glm::vec3(a, z0), glm::vec3(b, z0), glm::vec3(b, z1), glm::vec3(a, z1)});
    m.normals.insert(m.normals.end(), 4, nrm);
    m.uvs.insert(m.uvs.end(), 4, glm::vec2(0.0f));
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  for (const float z : {z0, z1}) {
    const uint32_t base = static_cast<uint32_t>(m.positions.size());
    for (const glm::vec2 p : hull) {
      m.positions.emplace_back(p, z);
      m.normals.emplace_back(0.0f, 0.0f, z == z1 ? 1.0f : -1.0f);
      m.uvs.emplace_back(0.0f);
    }
    for (uint32_t i = 1; i + 1 < n; ++i) {
      if (z == z1) m.indices.insert(m.indices.end(), {base, base + i, base + i + 1});
      else m.indices.insert(m.indices.end(), {base, base + i + 1, base + i});
    }
  }
}

// The material of a model's MTL material k in `world` (added on first use; shared by every
// instance of the model). Textures are copied as JPEG, at most kModelTextureMaxPx.
int ModelMaterialIndex(const Catalog& catalog, const CatalogModel& model, const ModelMaterial& mm, size_t k,
                       World* world) {
  const std::string name = "furniture_" + Slug(catalog.stem) + "_" + std::to_string(model.number) + "_" +
                           std::to_string(k) + "_" + Slug(mm.name);
  for (size_t i = 0; i < world->materials.size(); ++i)
    if (world->materials[i].name == name) return static_cast<int>(i);
  Material m;
  m.name = name;
  m.color = glm::clamp(mm.color, glm::vec3(0.0f), glm::vec3(1.0f));
  if (!mm.texture_bgr.empty()) {
    const int longer = std::max(mm.texture_bgr.cols, mm.texture_bgr.rows);
    if (longer > kModelTextureMaxPx) {
      const double f = static_cast<double>(kModelTextureMaxPx) / longer;
      cv::resize(mm.texture_bgr, m.texture_bgr,
                 cv::Size(std::max(1, cvRound(mm.texture_bgr.cols * f)), std::max(1, cvRound(mm.texture_bgr.rows * f))),
                 0, 0, cv::INTER_AREA);
    } else {
      m.texture_bgr = mm.texture_bgr.clone();
    }
    m.texture_path = "textures/" + name + ".jpg";
  }
  world->materials.push_back(std::move(m));
  return static_cast<int>(world->materials.size()) - 1;
}

}  // namespace

// ---------------------------------------------------------------------------------------
// The library

std::string FurnitureLibrary::Resolve(const std::string& catalog, const std::string& model, int variant,
                                      uint64_t seed, const Catalog** catalog_out, const CatalogModel** model_out) {
  // The catalog: a file stem in dir_ (no path: the plan names a catalog, not a file).
  auto it = catalogs_.find(catalog);
  if (it == catalogs_.end()) {
    const bool plain = !catalog.empty() && catalog[0] != '.' &&
                       std::all_of(catalog.begin(), catalog.end(), [](unsigned char c) { return std::isalnum(c) || c == '-' || c == '_' || c == '.'; });
    const fs::path path = fs::path(dir_) / (catalog + ".sh3f");
    if (!plain || !fs::is_regular_file(path)) {
      std::vector<std::string> have;
      std::error_code ec;
      for (const auto& e : fs::directory_iterator(dir_, ec))
        if (e.path().extension() == ".sh3f") have.push_back(e.path().stem().string());
      std::sort(have.begin(), have.end());
      return "catalog = " + catalog + ": no such furniture catalog in " + dir_ + " (have: " +
             (have.empty() ? std::string("none; install sweethome3d-furniture") : Join(have, 20)) + ")";
    }
    try {
      Open open;
      open.zip = std::make_unique<ZipArchive>(path.string());
      open.catalog = ReadCatalog(*open.zip, catalog);
      it = catalogs_.emplace(catalog, std::move(open)).first;
    } catch (const std::exception& e) {
      return "catalog = " + catalog + ": " + e.what();
    }
  }
  const Catalog& cat = it->second.catalog;
  // The model: an exact id, else every entry of that name (case-insensitive), in catalog order.
  std::vector<const CatalogModel*> matches;
  for (const CatalogModel& m : cat.models)
    if (m.id == model) matches.push_back(&m);
  if (matches.empty())
    for (const CatalogModel& m : cat.models)
      if (Lower(m.name) == Lower(model)) matches.push_back(&m);
  if (matches.empty()) {
    std::vector<std::string> like;
    for (const CatalogModel& m : cat.models) {
      const std::string a = Lower(m.name), b = Lower(model);
      if ((a.find(b) != std::string::npos || b.find(a) != std::string::npos) &&
          std::find(like.begin(), like.end(), m.name) == like.end())
        like.push_back(m.name);
    }
    return "model = " + model + ": no model of that name or id in catalog " + catalog +
           (like.empty() ? std::string(" (names and ids: its PluginFurnitureCatalog.properties)") : " (similar: " + Join(like, 8) + ")");
  }
  if (variant >= static_cast<int>(matches.size()))
    return "variant = " + std::to_string(variant) + ": catalog " + catalog + " has " + std::to_string(matches.size()) +
           " model(s) called " + model + " (variant 0 to " + std::to_string(matches.size() - 1) + ")";
  const size_t pick = variant >= 0 ? static_cast<size_t>(variant) : static_cast<size_t>(common::Mix(seed) % matches.size());
  *catalog_out = &cat;
  *model_out = matches[pick];
  return "";
}

const LoadedModel& FurnitureLibrary::Geometry(const Catalog& catalog, const CatalogModel& model) {
  const std::string key = catalog.stem + "\n" + model.id;
  auto it = models_.find(key);
  if (it != models_.end()) return it->second;
  return models_.emplace(key, LoadCatalogModel(*catalogs_.at(catalog.stem).zip, model)).first->second;
}

// ---------------------------------------------------------------------------------------
// Placement

PlacedFurniture AddFurniture(const Catalog& catalog, const CatalogModel& model, const LoadedModel& geometry,
                             const FurniturePlacement& pl, World* world) {
  // Model frame S: the OBJ after modelRotation (Sweet Home 3D: y up, front toward +z), its
  // box [lo, hi] over every vertex, scaled per axis to the catalog's width (x), height (y)
  // and depth (z) times `scale`, as Sweet Home 3D sizes a piece.
  auto rotate = [&](glm::vec3 p) {
    if (!model.rotation) return p;
    const auto& r = *model.rotation;
    return glm::vec3(r[0] * p.x + r[1] * p.y + r[2] * p.z, r[3] * p.x + r[4] * p.y + r[5] * p.z,
                     r[6] * p.x + r[7] * p.y + r[8] * p.z);
  };
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const ModelMesh& mm : geometry.meshes)
    for (const glm::vec3& p : mm.positions) lo = glm::min(lo, rotate(p)), hi = glm::max(hi, rotate(p));
  const glm::vec3 size = glm::vec3(model.width_cm, model.height_cm, model.depth_cm) * (0.01f * pl.scale);
  const glm::vec3 extent = hi - lo;
  glm::vec3 factor(1.0f);
  for (int a = 0; a < 3; ++a)
    if (extent[a] > 1e-9f) factor[a] = size[a] / extent[a];
  const glm::vec3 origin_S(0.5f * (lo.x + hi.x), lo.y, 0.5f * (lo.z + hi.z));  // footprint centre, floor
  // Prop frame F: x_F = x_S, y_F = -z_S (toward the model's back), z_F = y_S (up). In W, y_F
  // points into the wall (-inward) at yaw 0, both turned by yaw about +z; the footprint's
  // reach along the inward normal starts `offset` from the wall.
  const glm::vec2 n = pl.inward;
  auto turn = [&](glm::vec2 v) {
    const float c = std::cos(pl.yaw), s = std::sin(pl.yaw);
    return glm::vec2(c * v.x - s * v.y, s * v.x + c * v.y);
  };
  const glm::vec2 x_W = turn(glm::vec2(-n.y, n.x)), y_W = turn(-n);
  const float half_reach = 0.5f * (std::fabs(glm::dot(x_W, n)) * size.x + std::fabs(glm::dot(y_W, n)) * size.z);
  const glm::vec2 centre = pl.wall_point + n * (pl.offset + half_reach);
  const float z0 = pl.elevation >= 0 ? pl.elevation : static_cast<float>(model.elevation_cm * 0.01);
  auto to_W = [&](glm::vec3 p_S) {
    const glm::vec3 q = (rotate(p_S) - origin_S) * factor;
    return glm::vec3(centre + x_W * q.x - y_W * q.z, z0 + q.y);
  };
  auto normal_W = [&](glm::vec3 n_S) {
    const glm::vec3 q = rotate(n_S) / factor;  // normals transform by the inverse scale
    const glm::vec3 w(x_W * q.x - y_W * q.z, q.y);
    const float len = glm::length(w);
    return len > 1e-12f ? w / len : glm::vec3(0, 0, 1);
  };

  // Visible meshes, one per kept material, all with the prop's label.
  const int label = static_cast<int>(world->truth.props.size()) + 1;
  PlacedFurniture out;
  out.label = label;
  std::vector<glm::vec2> footprint;
  std::map<int, size_t> mesh_of_material;  // model material -> index in world->meshes
  for (const ModelMesh& mm : geometry.meshes) {
    const ModelMaterial& mat = geometry.materials.at(static_cast<size_t>(mm.material));
    if (mat.opacity < kMinOpacity) continue;
    auto found = mesh_of_material.find(mm.material);
    if (found == mesh_of_material.end()) {
      Mesh m;
      m.name = pl.prop_name;
      m.material = ModelMaterialIndex(catalog, model, mat, static_cast<size_t>(mm.material), world);
      m.label = label;
      m.collides = false;
      PushBuildMesh(world, std::move(m), pl.prop_name);
      found = mesh_of_material.emplace(mm.material, world->meshes.size() - 1).first;
    }
    Mesh& m = world->meshes[found->second];
    const uint32_t base = static_cast<uint32_t>(m.positions.size());
    for (size_t v = 0; v < mm.positions.size(); ++v) {
      const glm::vec3 p = to_W(mm.positions[v]);
      m.positions.push_back(p);
      m.normals.push_back(normal_W(mm.normals[v]));
      m.uvs.push_back(mm.uvs[v]);
      footprint.emplace_back(p.x, p.y);
    }
    for (const uint32_t i : mm.indices) m.indices.push_back(base + i);
    out.triangles += mm.indices.size() / 3;
  }
  // Collision: the convex prism over the footprint from base to top (the robot cannot pass
  // under a chair either: its tripod mast reaches 0.99 m).
  {
    Mesh hull;
    hull.name = pl.prop_name + " hull";
    hull.label = label;
    hull.collides = true;
    hull.visible = false;
    AddPrism(hull, ConvexHull(footprint), z0, z0 + size.y);
    PushBuildMesh(world, std::move(hull), pl.prop_name);
  }
  // Ground truth.
  Prop p;
  p.label = label;
  p.name = pl.prop_name;
  p.kind = "model";
  p.p_W = glm::vec3(centre, z0 + 0.5f * size.y);
  const glm::vec2 front = -y_W;
  p.yaw = std::atan2(front.y, front.x);
  p.size = {size.x, size.y};
  p.depth = size.z;
  p.model = model.id;
  world->truth.props.push_back(p);
  // Attribution.
  Attribution a;
  a.kind = "model";
  a.title = model.name + " (" + model.id + ")";
  if (!geometry.original_title.empty()) a.title += ", originally \"" + geometry.original_title + "\"";
  a.author = model.creator;
  a.licence = model.licence.empty() ? "as stated in the catalog's LICENSE.TXT" : model.licence;
  if (!catalog.licence_url.empty()) a.licence += " <" + catalog.licence_url + ">";
  a.source = "Sweet Home 3D furniture catalog \"" + catalog.name + "\" " + catalog.version +
             (catalog.provider.empty() ? "" : " from " + catalog.provider) +
             " (Debian package sweethome3d-furniture): " + catalog.path + ", " + model.model;
  if (!geometry.original_url.empty()) a.source += "; first published at " + geometry.original_url;
  a.used_by = {pl.prop_name};
  Attribute(world, a);
  out.reach = pl.offset + 2.0f * half_reach;
  return out;
}

void Attribute(World* world, Attribution entry) {
  for (Attribution& a : world->attributions) {
    if (a.kind != entry.kind || a.title != entry.title) continue;
    for (const std::string& u : entry.used_by)
      if (std::find(a.used_by.begin(), a.used_by.end(), u) == a.used_by.end()) a.used_by.push_back(u);
    return;
  }
  world->attributions.push_back(std::move(entry));
}

}  // namespace sim::internal
