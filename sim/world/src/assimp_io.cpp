// Foreign meshes (OBJ, DAE, FBX, ...) through assimp, flattened into W.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <assimp/DefaultIOSystem.h>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <glm/gtc/matrix_transform.hpp>
#include <opencv2/imgcodecs.hpp>

#include "common/stderr_capture.h"

#include "internal.h"

namespace fs = std::filesystem;

namespace sim::internal {

AiMaterial ReadAiMaterial(const aiMaterial& am) {
  AiMaterial out;
  aiString name;
  if (am.Get(AI_MATKEY_NAME, name) == AI_SUCCESS) out.name = name.C_Str();
  aiColor3D c(0.8f, 0.8f, 0.8f);
  if (am.Get(AI_MATKEY_COLOR_DIFFUSE, c) == AI_SUCCESS) out.color = {c.r, c.g, c.b};
  aiString tex;
  if (am.GetTexture(aiTextureType_DIFFUSE, 0, &tex) == AI_SUCCESS) out.texture = tex.C_Str();
  return out;
}

void CopyAiMesh(const aiMesh& am, glm::vec3 default_normal, std::vector<glm::vec3>* positions,
                std::vector<glm::vec3>* normals, std::vector<glm::vec2>* uvs, std::vector<uint32_t>* indices) {
  for (unsigned v = 0; v < am.mNumVertices; ++v) {
    positions->emplace_back(am.mVertices[v].x, am.mVertices[v].y, am.mVertices[v].z);
    normals->push_back(am.HasNormals() ? glm::vec3(am.mNormals[v].x, am.mNormals[v].y, am.mNormals[v].z)
                                       : default_normal);
    uvs->push_back(am.HasTextureCoords(0) ? glm::vec2(am.mTextureCoords[0][v].x, 1.0f - am.mTextureCoords[0][v].y)
                                          : glm::vec2(0));
  }
  for (unsigned f = 0; f < am.mNumFaces; ++f) {
    if (am.mFaces[f].mNumIndices != 3) continue;  // points and lines are not drawn
    for (int k = 0; k < 3; ++k) indices->push_back(am.mFaces[f].mIndices[k]);
  }
}

namespace {

// Assimp's file access confined to the mesh's directory: a material library (OBJ mtllib) or
// any other file the importer asks for outside it is refused before it is opened.
class ConfinedIOSystem : public Assimp::DefaultIOSystem {
 public:
  ConfinedIOSystem(std::string main, std::string dir) : main_(std::move(main)), dir_(std::move(dir)) {}
  bool Exists(const char* file) const override { return Allowed(file) && Regular(file); }
  Assimp::IOStream* Open(const char* file, const char* mode) override {
    // Only regular files: fopen succeeds on a directory, and assimp's OBJ importer then
    // throws while reading the "material library" without closing the stream (a leak found
    // by fuzz_world with `mtllib world://.`).
    if (!Allowed(file) || !Regular(file)) return nullptr;
    return DefaultIOSystem::Open(file, mode);
  }
  const std::string& refused() const { return refused_; }

 private:
  bool Allowed(const char* file) const {
    if (file == main_) return true;  // the mesh the user named
    std::string uri = fs::path(file).lexically_relative(dir_).string();
    if (uri.empty()) uri = file;
    const std::string why = OutsideDirectory(dir_, file, uri);
    if (!why.empty() && refused_.empty() && DefaultIOSystem::Exists(file)) refused_ = uri + "\t" + why;
    return why.empty();
  }
  static bool Regular(const char* file) {
    std::error_code ec;
    return fs::is_regular_file(file, ec);
  }
  std::string main_, dir_;
  mutable std::string refused_;  // the first refused file that exists, with why
};

// An OBJ's face, line and point elements (`f`, `l`, `p`) checked before assimp reads it:
// every index a non-zero integer naming a vertex, texture coordinate or normal defined above
// it (OBJ indices count from 1; negative ones count back from the latest). assimp throws on an
// index out of range halfway through building its mesh and leaks what it built (found by
// fuzz_world, LeakSanitizer), and its message names no line.
//
// And each material library (`mtllib`) must be a regular file inside the mesh's directory:
// assimp mangles some names on its own (a URL-like "wor://" made it erase a negative length,
// found by fuzz_world), and a world without its materials is not the world the plan meant.
void CheckObjText(const std::string& path, const std::string& dir) {
  std::ifstream in(path, std::ios::binary);
  long counts[3] = {0, 0, 0};  // v, vt, vn
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    std::istringstream words(line);
    std::string kind;
    words >> kind;
    if (kind == "mtllib") {
      std::string name;
      std::getline(words, name);
      const size_t a = name.find_first_not_of(" \t"), b = name.find_last_not_of(" \t\r");
      name = a == std::string::npos ? "" : name.substr(a, b - a + 1);
      const fs::path file = fs::path(dir) / name;
      std::string why = name.empty() ? "names no file" : OutsideDirectory(dir, file.string(), name);
      std::error_code ec;
      if (why.empty() && !fs::is_regular_file(file, ec)) why = "no such material library in the mesh's directory";
      if (!why.empty()) Fail(path + ":" + std::to_string(number), "mtllib", why, Printable(name));
      continue;
    }
    if (kind == "v") ++counts[0];
    if (kind == "vt") ++counts[1];
    if (kind == "vn") ++counts[2];
    if (kind != "f" && kind != "l" && kind != "p") continue;
    for (std::string token; words >> token;) {
      if (token[0] == '#') break;
      size_t start = 0;
      for (int slot = 0; slot < 3 && start <= token.size(); ++slot) {
        const size_t slash = token.find('/', start);
        const std::string part = token.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
        start = slash == std::string::npos ? token.size() + 1 : slash + 1;
        if (part.empty() && slot > 0) continue;  // "1//3": no texture coordinate
        char* end = nullptr;
        const long index = std::strtol(part.c_str(), &end, 10);
        const bool integer = !part.empty() && end && *end == '\0';
        if (!integer || index == 0 || index > counts[slot] || -index > counts[slot]) {
          static const char* kWhat[3] = {"vertex", "texture coordinate", "normal"};
          Fail(path + ":" + std::to_string(number), kind,
               std::string("not a ") + kWhat[slot] + " index of the " + std::to_string(counts[slot]) +
                   " defined above",
               Printable(token));
        }
      }
    }
  }
}

}  // namespace

void ReadAssimp(const std::string& path, bool y_up, const WorldLoadLimits& limits, World* world) {
  const std::string dir = fs::path(path).parent_path().empty() ? "." : fs::path(path).parent_path().string();
  if (fs::path(path).extension() == ".obj" || fs::path(path).extension() == ".OBJ") CheckObjText(path, dir);
  Assimp::Importer importer;
  auto* io = new ConfinedIOSystem(path, dir);  // owned by the importer
  importer.SetIOHandler(io);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_GenSmoothNormals | aiProcess_PreTransformVertices |
                aiProcess_ValidateDataStructure);
  if (!io->refused().empty()) {
    const size_t tab = io->refused().find('\t');
    Fail(path, "mtllib", io->refused().substr(tab + 1), Printable(io->refused().substr(0, tab)));
  }
  if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
    Fail(path, "", std::string("assimp: ") + Printable(importer.GetErrorString()));
  if (scene->mNumMeshes == 0) Fail(path, "", "no meshes");
  // Materials: diffuse colour and texture (read relative to the mesh's directory).
  const size_t mat_base = world->materials.size();
  for (unsigned i = 0; i < scene->mNumMaterials; ++i) {
    const aiMaterial* am = scene->mMaterials[i];
    const AiMaterial info = ReadAiMaterial(*am);
    Material m;
    m.name = info.name;
    m.color = info.color;
    aiColor3D e(0, 0, 0);
    if (am->Get(AI_MATKEY_COLOR_EMISSIVE, e) == AI_SUCCESS) m.emissive = std::max({e.r, e.g, e.b});
    if (!info.texture.empty()) {
      const std::string field = "materials[" + std::to_string(i) + "].texture";
      const fs::path tp = fs::path(dir) / info.texture;
      const std::string why = OutsideDirectory(dir, tp.string(), info.texture);
      if (!why.empty()) Fail(path, field, why, Printable(info.texture));
      std::string printed;
      {
        common::StderrCapture capture;  // the decoder's warnings go into our line, not before it
        m.texture_bgr = cv::imread(tp.string(), cv::IMREAD_COLOR);
        printed = capture.Finish();
      }
      if (m.texture_bgr.empty()) {
        Fail(path, field, printed.empty() ? "cannot read" : "cannot read (decoder: " + printed + ")",
             Printable(info.texture));
      }
      m.texture_path = info.texture;
    }
    world->materials.push_back(std::move(m));
  }
  // Meshes, already in the scene frame (PreTransformVertices).
  const glm::mat4 X_WS = y_up ? glm::rotate(glm::mat4(1.0f), glm::half_pi<float>(), {1, 0, 0}) : glm::mat4(1.0f);
  size_t vertices = 0;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    const aiMesh* am = scene->mMeshes[i];
    vertices += am->mNumVertices;
    if (vertices > static_cast<size_t>(limits.max_vertices))
      Fail(path, "meshes[" + std::to_string(i) + "]",
           "more vertices than the limit (max_vertices " + std::to_string(limits.max_vertices) + ")",
           std::to_string(vertices));
    Mesh m;
    m.name = am->mName.length ? am->mName.C_Str() : "mesh " + std::to_string(i);
    m.X_WM = X_WS;
    m.material = static_cast<int>(mat_base + am->mMaterialIndex);
    CopyAiMesh(*am, glm::vec3(0, 0, 1), &m.positions, &m.normals, &m.uvs, &m.indices);
    for (const glm::vec3& q : m.positions) {
      if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z))
        Fail(path, "meshes[" + std::to_string(i) + "]", "a vertex is not finite (NaN or infinity)");
    }
    world->meshes.push_back(std::move(m));
  }
}

}  // namespace sim::internal
