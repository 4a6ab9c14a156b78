// Foreign meshes (OBJ, DAE, FBX, ...) through assimp, flattened into W.
#include <filesystem>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <glm/gtc/matrix_transform.hpp>
#include <opencv2/imgcodecs.hpp>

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

void ReadAssimp(const std::string& path, bool y_up, World* world) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_GenSmoothNormals | aiProcess_PreTransformVertices |
                aiProcess_ValidateDataStructure);
  if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
    Fail(path, "", std::string("assimp: ") + importer.GetErrorString());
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
      const fs::path tp = fs::path(path).parent_path() / info.texture;
      m.texture_bgr = cv::imread(tp.string(), cv::IMREAD_COLOR);
      if (m.texture_bgr.empty()) Fail(path, "materials[" + std::to_string(i) + "].texture", "cannot read", tp.string());
      m.texture_path = info.texture;
    }
    world->materials.push_back(std::move(m));
  }
  // Meshes, already in the scene frame (PreTransformVertices).
  const glm::mat4 X_WS = y_up ? glm::rotate(glm::mat4(1.0f), glm::half_pi<float>(), {1, 0, 0}) : glm::mat4(1.0f);
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    const aiMesh* am = scene->mMeshes[i];
    Mesh m;
    m.name = am->mName.length ? am->mName.C_Str() : "mesh " + std::to_string(i);
    m.X_WM = X_WS;
    m.material = static_cast<int>(mat_base + am->mMaterialIndex);
    CopyAiMesh(*am, glm::vec3(0, 0, 1), &m.positions, &m.normals, &m.uvs, &m.indices);
    world->meshes.push_back(std::move(m));
  }
}

}  // namespace sim::internal
