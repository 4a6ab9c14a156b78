// glTF 2.0 reading and writing through tinygltf. W is REP-103 (+z up); glTF is +y up, so
// written scenes hang under a root node rotating W into glTF (-90° about x), and read
// scenes are rotated back (+90° about x). Mesh metadata (prop label, door index,
// collision) rides in node extras; material colour and emissive in material extras.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <opencv2/imgcodecs.hpp>
#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include "common/stderr_capture.h"

#include "internal.h"

namespace fs = std::filesystem;

namespace sim::internal {
namespace {

// glTF (+y up) -> W (+z up): +90° about x.
glm::mat4 GltfToW() { return glm::rotate(glm::mat4(1.0f), glm::half_pi<float>(), {1, 0, 0}); }

bool IsIdentity(const glm::mat4& m) { return m == glm::mat4(1.0f); }

// Appends raw bytes to the buffer and returns a new bufferView index.
int AddView(tinygltf::Model& model, const void* data, size_t bytes, int target) {
  auto& buf = model.buffers[0].data;
  const size_t offset = buf.size();
  buf.resize(offset + bytes);
  std::memcpy(buf.data() + offset, data, bytes);
  tinygltf::BufferView v;
  v.buffer = 0;
  v.byteOffset = offset;
  v.byteLength = bytes;
  v.target = target;
  model.bufferViews.push_back(v);
  return static_cast<int>(model.bufferViews.size()) - 1;
}

int AddAccessor(tinygltf::Model& model, int view, int component, int type, size_t count) {
  tinygltf::Accessor a;
  a.bufferView = view;
  a.componentType = component;
  a.type = type;
  a.count = count;
  model.accessors.push_back(a);
  return static_cast<int>(model.accessors.size()) - 1;
}

// Image loader callback: decode with OpenCV into 8-bit BGR (3 components).
// `user` is the WorldLoadLimits; a PNG's header size is checked before decoding, any
// image's decoded size after.
bool LoadImageCv(tinygltf::Image* image, const int index, std::string* err, std::string*, int,
                 int, const unsigned char* bytes, int size, void* user) {
  const auto* limits = static_cast<const WorldLoadLimits*>(user);
  const auto too_big = [&](uint64_t w, uint64_t h) {
    if (w * h <= static_cast<uint64_t>(limits->max_texture_pixels)) return false;
    if (err) *err += "image " + std::to_string(index) + " is " + std::to_string(w) + " x " + std::to_string(h) +
                     " pixels, more than max_texture_pixels";
    return true;
  };
  static const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (size >= 24 && std::memcmp(bytes, kPng, 8) == 0) {
    const auto be32 = [&](int at) {
      return (uint64_t{bytes[at]} << 24) | (uint64_t{bytes[at + 1]} << 16) | (uint64_t{bytes[at + 2]} << 8) | bytes[at + 3];
    };
    if (too_big(be32(16), be32(20))) return false;
  }
  cv::Mat img;
  std::string printed;
  try {
    common::StderrCapture capture;  // the decoder's warnings go into our message, not before it
    img = cv::imdecode(cv::Mat(1, size, CV_8U, const_cast<unsigned char*>(bytes)), cv::IMREAD_COLOR);
    printed = capture.Finish();
  } catch (const cv::Exception&) {
    img.release();  // reported below as undecodable
  }
  if (img.empty()) {
    if (err) {
      *err += "image " + std::to_string(index) + " (" + image->uri + ") cannot be decoded" +
              (printed.empty() ? std::string() : " (decoder: " + printed + ")");
    }
    return false;
  }
  if (too_big(static_cast<uint64_t>(img.cols), static_cast<uint64_t>(img.rows))) return false;
  image->width = img.cols;
  image->height = img.rows;
  image->component = 3;
  image->bits = 8;
  image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
  image->image.assign(img.data, img.data + img.total() * 3);
  return true;
}

// Image writer callback: PNGs are written by WriteWorld; keep the uri as is.
bool NoImageWrite(const std::string*, const std::string*, const tinygltf::Image*, bool,
                  std::string*, void*) {
  return false;
}

// The bytes of an accessor's `count` elements of `elem` bytes each, every offset checked
// without overflow against its buffer view and the view against its buffer; the first
// element's address and the stride.
struct AccessorBytes {
  const unsigned char* first = nullptr;
  size_t stride = 0, count = 0;
};

AccessorBytes CheckedAccessor(const tinygltf::Model& model, int accessor_index, size_t elem, size_t max_count,
                              const std::string& path) {
  const std::string f = "accessors[" + std::to_string(accessor_index) + "]";
  if (accessor_index < 0 || static_cast<size_t>(accessor_index) >= model.accessors.size())
    Fail(path, f, "no such accessor");
  const auto& acc = model.accessors[accessor_index];
  if (acc.bufferView < 0 || static_cast<size_t>(acc.bufferView) >= model.bufferViews.size())
    Fail(path, f + ".bufferView", "no such buffer view", std::to_string(acc.bufferView));
  if (acc.sparse.isSparse) Fail(path, f + ".sparse", "sparse accessors are not supported");
  const auto& view = model.bufferViews[acc.bufferView];
  const std::string vf = "bufferViews[" + std::to_string(acc.bufferView) + "]";
  if (view.buffer < 0 || static_cast<size_t>(view.buffer) >= model.buffers.size())
    Fail(path, vf + ".buffer", "no such buffer", std::to_string(view.buffer));
  const auto& buf = model.buffers[view.buffer].data;
  // The view inside its buffer: offset <= size, length <= size - offset (no sum that can wrap).
  if (view.byteOffset > buf.size() || view.byteLength > buf.size() - view.byteOffset)
    Fail(path, vf, "runs past its buffer",
         "offset " + std::to_string(view.byteOffset) + " + length " + std::to_string(view.byteLength) + " > " +
             std::to_string(buf.size()));
  if (acc.count > max_count)
    Fail(path, f + ".count", "more elements than the vertex limit (" + std::to_string(max_count) + ")",
         std::to_string(acc.count));
  const size_t stride = view.byteStride ? view.byteStride : elem;
  if (stride < elem) Fail(path, vf + ".byteStride", "smaller than an element", std::to_string(view.byteStride));
  AccessorBytes out;
  out.stride = stride;
  out.count = acc.count;
  if (acc.count == 0) return out;
  // The accessor inside its view: byteOffset + stride * (count - 1) + elem <= byteLength,
  // each step checked by subtraction from what is left.
  size_t left = view.byteLength;
  if (acc.byteOffset > left) Fail(path, f + ".byteOffset", "past the end of its buffer view", std::to_string(acc.byteOffset));
  left -= acc.byteOffset;
  if (elem > left || (acc.count - 1) > (left - elem) / stride)
    Fail(path, f, "runs past its buffer view", std::to_string(acc.count) + " elements");
  out.first = buf.data() + view.byteOffset + acc.byteOffset;
  return out;
}

// Reads `count` elements of an accessor as floats (VEC2/VEC3/VEC4) into `out`.
template <int N>
std::vector<glm::vec<N, float>> ReadFloats(const tinygltf::Model& model, int accessor_index, size_t max_count,
                                           const std::string& path) {
  if (accessor_index < 0 || static_cast<size_t>(accessor_index) >= model.accessors.size())
    Fail(path, "accessors[" + std::to_string(accessor_index) + "]", "no such accessor");
  const auto& acc = model.accessors[accessor_index];
  const int want = N == 2 ? TINYGLTF_TYPE_VEC2 : N == 3 ? TINYGLTF_TYPE_VEC3 : TINYGLTF_TYPE_VEC4;
  if (acc.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT || acc.type != want)
    Fail(path, "accessors[" + std::to_string(accessor_index) + "]", "expected float VEC" + std::to_string(N) + " data");
  const AccessorBytes a = CheckedAccessor(model, accessor_index, sizeof(float) * N, max_count, path);
  std::vector<glm::vec<N, float>> out(a.count);
  for (size_t i = 0; i < a.count; ++i) std::memcpy(&out[i], a.first + i * a.stride, sizeof(float) * N);
  return out;
}

// COLOR_0 as linear RGB: float VEC3 or VEC4 (alpha dropped); other encodings are ignored.
std::vector<glm::vec3> ReadColors(const tinygltf::Model& model, int accessor_index, size_t max_count,
                                  const std::string& path) {
  if (accessor_index < 0 || static_cast<size_t>(accessor_index) >= model.accessors.size())
    Fail(path, "accessors[" + std::to_string(accessor_index) + "]", "no such accessor");
  const auto& acc = model.accessors[accessor_index];
  if (acc.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) return {};
  if (acc.type == TINYGLTF_TYPE_VEC3) return ReadFloats<3>(model, accessor_index, max_count, path);
  if (acc.type != TINYGLTF_TYPE_VEC4) return {};
  std::vector<glm::vec3> out;
  for (const glm::vec4& c : ReadFloats<4>(model, accessor_index, max_count, path)) out.emplace_back(c);
  return out;
}

std::vector<uint32_t> ReadIndices(const tinygltf::Model& model, int accessor_index, size_t max_count,
                                  const std::string& path) {
  if (accessor_index < 0 || static_cast<size_t>(accessor_index) >= model.accessors.size())
    Fail(path, "accessors[" + std::to_string(accessor_index) + "]", "no such accessor");
  const auto& acc = model.accessors[accessor_index];
  const int size = tinygltf::GetComponentSizeInBytes(acc.componentType);
  if ((size != 1 && size != 2 && size != 4) || acc.type != TINYGLTF_TYPE_SCALAR ||
      acc.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT)
    Fail(path, "accessors[" + std::to_string(accessor_index) + "]", "bad index type");
  // Indices: three per triangle of at most max_count vertices each... bounded like vertices x 3.
  const AccessorBytes a = CheckedAccessor(model, accessor_index, static_cast<size_t>(size), max_count * 3, path);
  std::vector<uint32_t> out(a.count);
  for (size_t i = 0; i < a.count; ++i) {
    const unsigned char* p = a.first + i * a.stride;
    if (size == 1) out[i] = *p;
    else if (size == 2) { uint16_t v; std::memcpy(&v, p, 2); out[i] = v; }
    else std::memcpy(&out[i], p, 4);
  }
  return out;
}

template <typename V>
bool AllFinite(const std::vector<V>& values) {
  for (const V& v : values)
    for (int k = 0; k < V::length(); ++k)
      if (!std::isfinite(v[k])) return false;
  return true;
}

// File access for tinygltf confined to the world directory: a buffer or image URI that
// resolves outside is refused before it is opened (and remembered for the message).
struct Confined {
  std::string dir;      // the world directory
  std::string refused;  // the first refused path, with why
};

bool ConfinedExists(const std::string& file, void* user) {
  auto* c = static_cast<Confined*>(user);
  if (!tinygltf::FileExists(file, nullptr)) return false;
  std::string uri = fs::path(file).lexically_relative(c->dir).string();
  if (uri.empty()) uri = file;
  const std::string why = OutsideDirectory(c->dir, file, uri);
  if (why.empty()) return true;
  if (c->refused.empty()) c->refused = uri + "\t" + why;
  return false;
}

bool ConfinedRead(std::vector<unsigned char>* out, std::string* err, const std::string& file, void* user) {
  if (!ConfinedExists(file, user)) {
    if (err) *err += "refused: outside the world directory\n";
    return false;
  }
  return tinygltf::ReadWholeFile(out, err, file, nullptr);
}

glm::mat4 NodeMatrix(const tinygltf::Node& n) {
  if (n.matrix.size() == 16) {
    glm::mat4 m;
    for (int i = 0; i < 16; ++i) glm::value_ptr(m)[i] = static_cast<float>(n.matrix[i]);
    return m;
  }
  glm::mat4 m(1.0f);
  if (n.translation.size() == 3)
    m = glm::translate(m, glm::vec3(n.translation[0], n.translation[1], n.translation[2]));
  if (n.rotation.size() == 4)
    m = m * glm::mat4_cast(glm::quat(static_cast<float>(n.rotation[3]), static_cast<float>(n.rotation[0]),
                                     static_cast<float>(n.rotation[1]), static_cast<float>(n.rotation[2])));
  if (n.scale.size() == 3) m = glm::scale(m, glm::vec3(n.scale[0], n.scale[1], n.scale[2]));
  return m;
}

}  // namespace

void WriteGltf(const World& world, const std::string& gltf_path, const std::string& bin_name) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = kGenerator;
  model.buffers.resize(1);
  model.buffers[0].uri = bin_name;
  // One sampler: repeat, trilinear mipmaps.
  tinygltf::Sampler sampler;
  sampler.magFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
  sampler.minFilter = TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR;
  sampler.wrapS = sampler.wrapT = TINYGLTF_TEXTURE_WRAP_REPEAT;
  model.samplers.push_back(sampler);
  // Materials (+ images and textures).
  for (const Material& m : world.materials) {
    tinygltf::Material gm;
    gm.name = m.name;
    gm.pbrMetallicRoughness.metallicFactor = 0.0;
    gm.pbrMetallicRoughness.roughnessFactor = 1.0;
    if (!m.texture_bgr.empty()) {
      tinygltf::Image img;
      img.uri = m.texture_path;
      const bool jpeg = m.texture_path.size() > 4 && m.texture_path.compare(m.texture_path.size() - 4, 4, ".jpg") == 0;
      img.mimeType = jpeg ? "image/jpeg" : "image/png";
      model.images.push_back(img);
      tinygltf::Texture tex;
      tex.sampler = 0;
      tex.source = static_cast<int>(model.images.size()) - 1;
      model.textures.push_back(tex);
      gm.pbrMetallicRoughness.baseColorTexture.index = static_cast<int>(model.textures.size()) - 1;
      gm.pbrMetallicRoughness.baseColorFactor = {1, 1, 1, 1};
      if (m.emissive > 0) gm.emissiveTexture.index = gm.pbrMetallicRoughness.baseColorTexture.index;
    } else {
      gm.pbrMetallicRoughness.baseColorFactor = {m.color.x, m.color.y, m.color.z, 1.0};
    }
    gm.emissiveFactor = {m.emissive, m.emissive, m.emissive};
    gm.doubleSided = true;
    tinygltf::Value::Object ex;
    ex["color"] = tinygltf::Value(tinygltf::Value::Array{tinygltf::Value(double(m.color.x)),
                                                         tinygltf::Value(double(m.color.y)),
                                                         tinygltf::Value(double(m.color.z))});
    ex["emissive"] = tinygltf::Value(double(m.emissive));
    // Shading beyond glTF's core, stored only when set (older worlds keep their bytes).
    if (m.specular > 0) {
      ex["specular"] = tinygltf::Value(double(m.specular));
      ex["shininess"] = tinygltf::Value(double(m.shininess));
    }
    if (m.blend == Material::Blend::kMultiply) ex["blend"] = tinygltf::Value(std::string("multiply"));
    gm.extras = tinygltf::Value(ex);
    model.materials.push_back(gm);
  }
  // Root node: W (+z up) into glTF (+y up).
  tinygltf::Node root;
  root.name = "W_z_up";
  const glm::quat q = glm::angleAxis(-glm::half_pi<float>(), glm::vec3(1, 0, 0));
  root.rotation = {q.x, q.y, q.z, q.w};
  model.nodes.push_back(root);
  // One glTF mesh + node per sim::Mesh.
  for (const Mesh& m : world.meshes) {
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    prim.material = m.material;
    const int pv = AddView(model, m.positions.data(), m.positions.size() * 12, TINYGLTF_TARGET_ARRAY_BUFFER);
    const int pa = AddAccessor(model, pv, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, m.positions.size());
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const auto& p : m.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
    model.accessors[pa].minValues = {lo.x, lo.y, lo.z};
    model.accessors[pa].maxValues = {hi.x, hi.y, hi.z};
    prim.attributes["POSITION"] = pa;
    if (m.normals.size() == m.positions.size()) {
      const int nv = AddView(model, m.normals.data(), m.normals.size() * 12, TINYGLTF_TARGET_ARRAY_BUFFER);
      prim.attributes["NORMAL"] =
          AddAccessor(model, nv, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, m.normals.size());
    }
    if (m.uvs.size() == m.positions.size()) {
      const int uv = AddView(model, m.uvs.data(), m.uvs.size() * 8, TINYGLTF_TARGET_ARRAY_BUFFER);
      prim.attributes["TEXCOORD_0"] =
          AddAccessor(model, uv, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, m.uvs.size());
    }
    if (!m.colors.empty() && m.colors.size() == m.positions.size()) {
      const int cv = AddView(model, m.colors.data(), m.colors.size() * 12, TINYGLTF_TARGET_ARRAY_BUFFER);
      prim.attributes["COLOR_0"] =
          AddAccessor(model, cv, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, m.colors.size());
    }
    const int iv = AddView(model, m.indices.data(), m.indices.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    prim.indices = AddAccessor(model, iv, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR,
                               m.indices.size());
    tinygltf::Mesh gmesh;
    gmesh.name = m.name;
    gmesh.primitives.push_back(prim);
    model.meshes.push_back(gmesh);
    tinygltf::Node node;
    node.name = m.name;
    node.mesh = static_cast<int>(model.meshes.size()) - 1;
    if (!IsIdentity(m.X_WM)) {
      node.matrix.resize(16);
      for (int i = 0; i < 16; ++i) node.matrix[i] = glm::value_ptr(m.X_WM)[i];
    }
    tinygltf::Value::Object ex;
    ex["label"] = tinygltf::Value(m.label);
    ex["door"] = tinygltf::Value(m.door);
    ex["collides"] = tinygltf::Value(m.collides);
    if (!m.visible) ex["visible"] = tinygltf::Value(false);  // only when false: older worlds keep their bytes
    // The surface class only where the loader would infer another one (InferSurfaceClass).
    if (m.surface != InferSurfaceClass(m, world.materials)) ex["surface"] = tinygltf::Value(std::string(ToString(m.surface)));
    node.extras = tinygltf::Value(ex);
    model.nodes.push_back(node);
    model.nodes[0].children.push_back(static_cast<int>(model.nodes.size()) - 1);
  }
  model.buffers[0].data.resize((model.buffers[0].data.size() + 3) / 4 * 4);
  tinygltf::Scene scene;
  scene.name = world.name;
  scene.nodes = {0};
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  tinygltf::TinyGLTF gltf;
  gltf.SetImageWriter(&NoImageWrite, nullptr);
  if (!gltf.WriteGltfSceneToFile(&model, gltf_path, false, false, true, false))
    Fail(gltf_path, "", "tinygltf could not write");
}

namespace {

// The glTF JSON of a .gltf file or of a .glb's first chunk (glTF 2.0 §4.4.3), or "" when
// there is none (tinygltf then reports the file).
std::string GltfJsonText(const std::vector<unsigned char>& bytes, bool binary) {
  if (!binary) return std::string(bytes.begin(), bytes.end());
  if (bytes.size() < 20 || std::memcmp(bytes.data(), "glTF", 4) != 0) return "";
  const auto le32 = [&](size_t at) {
    return uint64_t{bytes[at]} | (uint64_t{bytes[at + 1]} << 8) | (uint64_t{bytes[at + 2]} << 16) |
           (uint64_t{bytes[at + 3]} << 24);
  };
  const uint64_t length = le32(12);
  if (length > bytes.size() - 20) return "";
  return std::string(bytes.begin() + 20, bytes.begin() + 20 + static_cast<std::ptrdiff_t>(length));
}

// Before tinygltf sees the file: every external buffer and image URI names a file inside the
// world directory (tinygltf joins an absolute URI to the directory, so its own message would
// be "file not found"), and the offsets, lengths, strides and counts are non-negative integers
// (tinygltf takes a negative byteOffset as 0 without a word).
void PrescanGltf(const std::string& path, const std::string& dir, const std::vector<unsigned char>& bytes, bool binary) {
  const nlohmann::json j = nlohmann::json::parse(GltfJsonText(bytes, binary), nullptr, false);
  if (j.is_discarded() || !j.is_object()) return;  // tinygltf names the parse error
  for (const char* list : {"buffers", "images"}) {
    const auto it = j.find(list);
    if (it == j.end() || !it->is_array()) continue;
    for (size_t i = 0; i < it->size(); ++i) {
      const nlohmann::json& e = (*it)[i];
      if (!e.is_object() || !e.contains("uri") || !e["uri"].is_string()) continue;
      const std::string uri = e["uri"].get<std::string>();
      if (uri.rfind("data:", 0) == 0) continue;  // embedded
      std::string decoded;  // as tinygltf reads it (percent-decoded)
      for (size_t k = 0; k < uri.size(); ++k) {
        if (uri[k] == '%' && k + 2 < uri.size() && std::isxdigit(static_cast<unsigned char>(uri[k + 1])) &&
            std::isxdigit(static_cast<unsigned char>(uri[k + 2]))) {
          decoded += static_cast<char>(std::stoi(uri.substr(k + 1, 2), nullptr, 16));
          k += 2;
        } else {
          decoded += uri[k];
        }
      }
      const fs::path file = fs::path(decoded).is_absolute() ? fs::path(decoded) : fs::path(dir) / decoded;
      const std::string why = OutsideDirectory(dir, file.string(), decoded);
      if (!why.empty()) Fail(path, std::string(list) + "[" + std::to_string(i) + "].uri", why, Printable(uri));
    }
  }
  const std::pair<const char*, std::vector<const char*>> counted[] = {
      {"accessors", {"byteOffset", "count", "bufferView"}},
      {"bufferViews", {"byteOffset", "byteLength", "byteStride", "buffer"}},
      {"buffers", {"byteLength"}}};
  for (const auto& [list, keys] : counted) {
    const auto it = j.find(list);
    if (it == j.end() || !it->is_array()) continue;
    for (size_t i = 0; i < it->size(); ++i) {
      const nlohmann::json& e = (*it)[i];
      if (!e.is_object()) continue;
      for (const char* key : keys) {
        if (!e.contains(key)) continue;
        const nlohmann::json& v = e[key];
        if (!v.is_number_unsigned()) {
          Fail(path, std::string(list) + "[" + std::to_string(i) + "]." + key, "must be a non-negative integer",
               Printable(v.dump()));
        }
      }
    }
  }
}

}  // namespace

void ReadGltf(const std::string& path, const WorldLoadLimits& limits, World* world) {
  tinygltf::Model model;
  tinygltf::TinyGLTF gltf;
  gltf.SetImageLoader(&LoadImageCv, const_cast<WorldLoadLimits*>(&limits));
  Confined confined{fs::path(path).parent_path().empty() ? "." : fs::path(path).parent_path().string(), ""};
  gltf.SetFsCallbacks(tinygltf::FsCallbacks{&ConfinedExists, &tinygltf::ExpandFilePath, &ConfinedRead,
                                            &tinygltf::WriteWholeFile, &confined});
  std::string err, warn;
  const bool binary = fs::path(path).extension() == ".glb";
  // The file itself is read here (it may be a symlink anywhere: the user named it).
  std::vector<unsigned char> bytes;
  std::string read_err;
  if (!tinygltf::ReadWholeFile(&bytes, &read_err, path, nullptr)) Fail(path, "", "cannot read");
  const std::string base = confined.dir;
  PrescanGltf(path, base, bytes, binary);
  const bool ok =
      binary ? gltf.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), static_cast<unsigned>(bytes.size()), base)
             : gltf.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(bytes.data()),
                                        static_cast<unsigned>(bytes.size()), base);
  if (!confined.refused.empty()) {
    const size_t tab = confined.refused.find('\t');
    Fail(path, "uri", confined.refused.substr(tab + 1), Printable(confined.refused.substr(0, tab)));
  }
  if (!ok) Fail(path, "", "tinygltf: " + Printable(err.empty() ? std::string("cannot load") : err));
  try {
    // Materials: base colour texture as BGR, colour/emissive from extras or PBR factors.
    const size_t mat_base = world->materials.size();
    for (const auto& gm : model.materials) {
      Material m;
      m.name = gm.name;
      const auto& f = gm.pbrMetallicRoughness.baseColorFactor;
      if (f.size() >= 3) m.color = {f[0], f[1], f[2]};
      if (gm.emissiveFactor.size() == 3) m.emissive = static_cast<float>(gm.emissiveFactor[0]);
      if (gm.extras.Has("color")) {
        const auto& c = gm.extras.Get("color");
        if (c.IsArray() && c.ArrayLen() == 3)
          m.color = {c.Get(0).GetNumberAsDouble(), c.Get(1).GetNumberAsDouble(), c.Get(2).GetNumberAsDouble()};
      }
      if (gm.extras.Has("specular")) m.specular = static_cast<float>(gm.extras.Get("specular").GetNumberAsDouble());
      if (gm.extras.Has("shininess")) m.shininess = static_cast<float>(gm.extras.Get("shininess").GetNumberAsDouble());
      if (gm.extras.Has("blend")) {
        const tinygltf::Value& b = gm.extras.Get("blend");
        if (!b.IsString() || (b.Get<std::string>() != "multiply" && b.Get<std::string>() != "opaque"))
          Fail(path, "materials[" + std::to_string(world->materials.size() - mat_base) + "].extras.blend",
               "expected \"opaque\" or \"multiply\"");
        if (b.Get<std::string>() == "multiply") m.blend = Material::Blend::kMultiply;
      }
      const int ti = gm.pbrMetallicRoughness.baseColorTexture.index;
      if (ti >= 0) {
        const auto& tex = model.textures.at(ti);
        const auto& img = model.images.at(tex.source);
        if (img.width <= 0 || img.height <= 0 ||
            img.image.size() != static_cast<size_t>(img.width) * static_cast<size_t>(img.height) * 3)
          Fail(path, "images[" + std::to_string(tex.source) + "]", "decoded size does not match", img.uri);
        if (img.image.empty() || img.component != 3)
          Fail(path, "images[" + std::to_string(tex.source) + "]", "no decoded image data", img.uri);
        m.texture_bgr = cv::Mat(img.height, img.width, CV_8UC3, const_cast<unsigned char*>(img.image.data())).clone();
        m.texture_path = img.uri;
      }
      world->materials.push_back(std::move(m));
    }
    // Nodes, depth-first from the scene roots, accumulating transforms. glTF nodes form a
    // forest: a node reached twice (listing itself or an ancestor as a child, or two
    // parents) is refused, and so is nesting deeper than the limit.
    const int scene = model.defaultScene >= 0 ? model.defaultScene : 0;
    if (model.scenes.empty()) Fail(path, "scenes", "no scene");
    struct Visit { int node, depth; glm::mat4 parent; };
    std::vector<Visit> stack;
    std::vector<char> reached(model.nodes.size(), 0);
    size_t vertices = 0;
    for (int n : model.scenes.at(scene).nodes) stack.push_back({n, 1, GltfToW()});
    while (!stack.empty()) {
      const Visit v = stack.back();
      stack.pop_back();
      const int ni = v.node;
      const std::string nf = "nodes[" + std::to_string(ni) + "]";
      if (ni < 0 || static_cast<size_t>(ni) >= model.nodes.size()) Fail(path, nf, "no such node");
      if (reached[ni]) Fail(path, nf, "reached twice: a node is its own ancestor or has two parents (a cycle)");
      reached[ni] = 1;
      if (v.depth > limits.max_node_depth)
        Fail(path, nf, "nested deeper than the limit (max_node_depth " + std::to_string(limits.max_node_depth) + ")",
             std::to_string(v.depth));
      const auto& node = model.nodes[ni];
      const glm::mat4 X = v.parent * NodeMatrix(node);
      for (auto it = node.children.rbegin(); it != node.children.rend(); ++it) stack.push_back({*it, v.depth + 1, X});
      if (node.mesh < 0) continue;
      const auto& gmesh = model.meshes.at(node.mesh);
      for (size_t pi = 0; pi < gmesh.primitives.size(); ++pi) {
        const auto& prim = gmesh.primitives[pi];
        if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1) continue;
        const std::string f = "meshes[" + std::to_string(node.mesh) + "]";
        Mesh m;
        m.name = node.name.empty() ? gmesh.name : node.name;
        m.X_WM = X;
        if (!prim.attributes.count("POSITION")) Fail(path, f, "primitive without POSITION");
        const size_t budget = static_cast<size_t>(limits.max_vertices) - vertices;
        m.positions = ReadFloats<3>(model, prim.attributes.at("POSITION"), budget, path);
        vertices += m.positions.size();
        if (prim.attributes.count("NORMAL")) m.normals = ReadFloats<3>(model, prim.attributes.at("NORMAL"), budget, path);
        if (prim.attributes.count("TEXCOORD_0")) m.uvs = ReadFloats<2>(model, prim.attributes.at("TEXCOORD_0"), budget, path);
        if (prim.attributes.count("COLOR_0")) m.colors = ReadColors(model, prim.attributes.at("COLOR_0"), budget, path);
        if (prim.indices >= 0) {
          m.indices = ReadIndices(model, prim.indices, budget, path);
        } else {
          for (uint32_t i = 0; i < m.positions.size(); ++i) m.indices.push_back(i);
        }
        for (uint32_t i : m.indices)
          if (i >= m.positions.size()) Fail(path, f, "index out of range", std::to_string(i));
        if (!AllFinite(m.positions) || !AllFinite(m.normals) || !AllFinite(m.uvs))
          Fail(path, f, "a vertex attribute is not finite (NaN or infinity)");
        for (int k = 0; k < 16; ++k)
          if (!std::isfinite(glm::value_ptr(m.X_WM)[k])) Fail(path, nf, "its transform is not finite");
        if (m.indices.size() % 3) Fail(path, f, "index count not a multiple of 3");
        if (m.normals.size() != m.positions.size()) m.normals.assign(m.positions.size(), glm::vec3(0, 0, 1));
        if (m.uvs.size() != m.positions.size()) m.uvs.assign(m.positions.size(), glm::vec2(0));
        m.material = prim.material >= 0 ? static_cast<int>(mat_base) + prim.material : -1;
        if (prim.material >= static_cast<int>(model.materials.size()))
          Fail(path, f, "material index out of range", std::to_string(prim.material));
        if (node.extras.Has("label")) m.label = node.extras.Get("label").GetNumberAsInt();
        if (node.extras.Has("door")) m.door = node.extras.Get("door").GetNumberAsInt();
        if (node.extras.Has("collides")) {
          const auto& c = node.extras.Get("collides");
          if (!c.IsBool()) Fail(path, nf + ".extras.collides", "must be true or false");
          m.collides = c.Get<bool>();
        }
        if (node.extras.Has("visible")) {
          const auto& c = node.extras.Get("visible");
          if (!c.IsBool()) Fail(path, nf + ".extras.visible", "must be true or false");
          m.visible = c.Get<bool>();
        }
        if (m.colors.size() != m.positions.size()) m.colors.clear();
        m.surface = InferSurfaceClass(m, world->materials);
        if (node.extras.Has("surface")) {
          const tinygltf::Value& sv = node.extras.Get("surface");
          const std::string name = sv.IsString() ? sv.Get<std::string>() : "";
          const auto& names = SurfaceClassNames();
          const auto it = std::find(names.begin(), names.end(), name);
          if (it == names.end())
            Fail(path, nf + ".extras.surface", "must be one of other, floor, wall, ceiling, door, fixture, prop",
                 Printable(name));
          m.surface = static_cast<SurfaceClass>(it - names.begin());
        }
        if (m.door >= static_cast<int>(world->doors.size()))
          Fail(path, "nodes[" + std::to_string(ni) + "].extras.door", "no such door in the ground truth",
               std::to_string(m.door));
        world->meshes.push_back(std::move(m));
      }
    }
  } catch (const std::out_of_range& e) {
    Fail(path, "", std::string("index out of range: ") + e.what());
  }
}

}  // namespace sim::internal
