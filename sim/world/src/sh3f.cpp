// Sweet Home 3D furniture catalogs: the zip archive (minizip), the catalog's properties and
// each model's OBJ through assimp over an in-memory IOSystem.
#include "sh3f.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <deque>
#include <sstream>
#include <stdexcept>

#include <assimp/IOSystem.hpp>
#include <assimp/config.h>
#include <assimp/Importer.hpp>
#include <assimp/MemoryIOWrapper.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <opencv2/imgcodecs.hpp>
#include <unzip.h>

#include "common/stderr_capture.h"

#include "internal.h"

namespace sim::internal {
namespace {

// Crease angle of generated normals, degrees (ours: facets of 16-sided cylinders, 22.5°, blend;
// a box's 90° edges stay sharp).
constexpr float kCreaseAngleDeg = 45.0f;

// "a/./b\\c/../d" -> "a/b/d"; a leading '/' is dropped (catalog paths are archive-absolute).
std::string NormalizeEntry(const std::string& path) {
  std::string p = path;
  std::replace(p.begin(), p.end(), '\\', '/');
  std::vector<std::string> parts;
  std::stringstream ss(p);
  for (std::string part; std::getline(ss, part, '/');) {
    if (part.empty() || part == ".") continue;
    if (part == "..") {
      if (!parts.empty()) parts.pop_back();
      continue;
    }
    parts.push_back(part);
  }
  std::string out;
  for (const auto& part : parts) out += (out.empty() ? "" : "/") + part;
  return out;
}

std::string DirOf(const std::string& entry) {
  const size_t slash = entry.find_last_of('/');
  return slash == std::string::npos ? "" : entry.substr(0, slash);
}

void AppendUtf8(std::string& out, uint32_t cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

// Java properties unescaping of one key or value: \uXXXX (with surrogate pairs), \t \n \r \f,
// "\x" -> x; other bytes are ISO-8859-1.
std::string Unescape(const std::string& s) {
  std::string out;
  uint32_t high = 0;  // a pending high surrogate
  for (size_t i = 0; i < s.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c != '\\' || i + 1 == s.size()) {
      AppendUtf8(out, c);
      continue;
    }
    const char e = s[++i];
    if (e == 'u') {
      // Four hex digits after "\u"; anything else keeps the 'u'.
      uint32_t cp = 0;
      bool ok = i + 4 < s.size();
      for (size_t k = i + 1; ok && k <= i + 4; ++k) {
        const int d = std::isxdigit(static_cast<unsigned char>(s[k])) ? std::stoi(std::string(1, s[k]), nullptr, 16) : -1;
        ok = d >= 0;
        cp = cp * 16 + static_cast<uint32_t>(std::max(d, 0));
      }
      if (!ok) {
        out += 'u';
        continue;
      }
      i += 4;
      if (cp >= 0xD800 && cp < 0xDC00) {
        high = cp;
        continue;
      }
      if (cp >= 0xDC00 && cp < 0xE000 && high) cp = 0x10000 + ((high - 0xD800) << 10) + (cp - 0xDC00);
      high = 0;
      AppendUtf8(out, cp);
      continue;
    }
    switch (e) {
      case 't': out += '\t'; break;
      case 'n': out += '\n'; break;
      case 'r': out += '\r'; break;
      case 'f': out += '\f'; break;
      default: AppendUtf8(out, static_cast<unsigned char>(e));
    }
  }
  return out;
}

double Number(const std::map<std::string, std::string>& props, const std::string& key, double fallback) {
  auto it = props.find(key);
  if (it == props.end()) return fallback;
  try {
    size_t used = 0;
    const double v = std::stod(it->second, &used);
    return v;
  } catch (const std::exception&) {
    throw std::runtime_error(key + " = " + it->second + ": not a number");
  }
}

std::string Get(const std::map<std::string, std::string>& props, const std::string& key) {
  auto it = props.find(key);
  return it == props.end() ? "" : it->second;
}

// Assimp reads the OBJ, its MTL and anything else it asks for from the archive.
class ZipIOSystem : public Assimp::IOSystem {
 public:
  explicit ZipIOSystem(const ZipArchive& zip) : zip_(zip) {}
  bool Exists(const char* file) const override { return zip_.Has(NormalizeEntry(file)); }
  char getOsSeparator() const override { return '/'; }
  Assimp::IOStream* Open(const char* file, const char* mode) override {
    if (std::strchr(mode, 'w')) return nullptr;
    auto bytes = zip_.Read(NormalizeEntry(file));
    if (!bytes) return nullptr;
    buffers_.push_back(std::move(*bytes));
    const std::string& b = buffers_.back();
    return new Assimp::MemoryIOStream(reinterpret_cast<const uint8_t*>(b.data()), b.size(), false);
  }
  void Close(Assimp::IOStream* stream) override { delete stream; }

 private:
  const ZipArchive& zip_;             // not owned
  std::deque<std::string> buffers_;   // the bytes of every open stream (stable addresses)
};

// "Thank you for downloading "TITLE" by AUTHOR" and "Downloaded from URL" of a Blend Swap
// licence file.
void ReadBlendSwapLicence(const std::string& text, LoadedModel* m) {
  std::stringstream ss(text);
  for (std::string line; std::getline(ss, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string thanks = "Thank you for downloading \"";
    if (line.rfind(thanks, 0) == 0) {
      const size_t end = line.find("\" by ", thanks.size());
      if (end != std::string::npos) {
        m->original_title = line.substr(thanks.size(), end - thanks.size());
        m->original_author = line.substr(end + 5);
      }
    }
    const std::string from = "Downloaded from ";
    if (line.rfind(from, 0) == 0) m->original_url = line.substr(from.size());
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------
// The zip archive

ZipArchive::ZipArchive(const std::string& path) : path_(path) {
  zip_ = unzOpen64(path.c_str());
  if (!zip_) throw std::runtime_error(path + ": not a readable zip archive");
  unzFile z = static_cast<unzFile>(zip_);
  for (int r = unzGoToFirstFile(z); r == UNZ_OK; r = unzGoToNextFile(z)) {
    unz_file_info64 info;
    char name[1024];
    if (unzGetCurrentFileInfo64(z, &info, name, sizeof name, nullptr, 0, nullptr, 0) != UNZ_OK) continue;
    names_.emplace_back(name);
  }
}

ZipArchive::~ZipArchive() {
  if (zip_) unzClose(static_cast<unzFile>(zip_));
}

bool ZipArchive::Has(const std::string& name) const {
  return std::find(names_.begin(), names_.end(), name) != names_.end();
}

std::optional<std::string> ZipArchive::Read(const std::string& name) const {
  if (!Has(name)) return std::nullopt;
  unzFile z = static_cast<unzFile>(zip_);
  if (unzLocateFile(z, name.c_str(), 1) != UNZ_OK) return std::nullopt;
  unz_file_info64 info;
  if (unzGetCurrentFileInfo64(z, &info, nullptr, 0, nullptr, 0, nullptr, 0) != UNZ_OK) return std::nullopt;
  if (unzOpenCurrentFile(z) != UNZ_OK) return std::nullopt;
  std::string bytes(static_cast<size_t>(info.uncompressed_size), '\0');
  size_t got = 0;
  while (got < bytes.size()) {
    const int n = unzReadCurrentFile(z, bytes.data() + got, static_cast<unsigned>(std::min<size_t>(bytes.size() - got, 1 << 20)));
    if (n <= 0) break;
    got += static_cast<size_t>(n);
  }
  const bool crc_ok = unzCloseCurrentFile(z) == UNZ_OK;
  if (got != bytes.size() || !crc_ok) return std::nullopt;
  return bytes;
}

// ---------------------------------------------------------------------------------------
// Properties and the catalog

std::map<std::string, std::string> ParseProperties(const std::string& text) {
  std::vector<std::string> natural;
  {
    std::stringstream ss(text);
    for (std::string line; std::getline(ss, line);) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      natural.push_back(line);
    }
  }
  auto trim_left = [](const std::string& s) {
    size_t k = 0;
    while (k < s.size() && (s[k] == ' ' || s[k] == '\t' || s[k] == '\f')) ++k;
    return s.substr(k);
  };
  auto continues = [](const std::string& s) {
    size_t n = 0;
    for (size_t k = s.size(); k > 0 && s[k - 1] == '\\'; --k) ++n;
    return n % 2 == 1;
  };
  std::map<std::string, std::string> out;
  for (size_t i = 0; i < natural.size(); ++i) {
    std::string line = trim_left(natural[i]);
    if (line.empty() || line[0] == '#' || line[0] == '!') continue;
    while (continues(line) && i + 1 < natural.size()) {
      line.pop_back();
      line += trim_left(natural[++i]);
    }
    if (continues(line)) line.pop_back();
    // The key ends at the first unescaped '=', ':' or blank.
    size_t k = 0;
    while (k < line.size() && line[k] != '=' && line[k] != ':' && line[k] != ' ' && line[k] != '\t') k += line[k] == '\\' ? 2 : 1;
    k = std::min(k, line.size());
    const std::string key = line.substr(0, k);
    while (k < line.size() && (line[k] == ' ' || line[k] == '\t')) ++k;
    if (k < line.size() && (line[k] == '=' || line[k] == ':')) ++k;
    while (k < line.size() && (line[k] == ' ' || line[k] == '\t')) ++k;
    out[Unescape(key)] = Unescape(line.substr(k));
  }
  return out;
}

Catalog ReadCatalog(const ZipArchive& zip, const std::string& stem) {
  const auto text = zip.Read("PluginFurnitureCatalog.properties");
  if (!text) throw std::runtime_error(zip.path() + ": no PluginFurnitureCatalog.properties");
  const auto props = ParseProperties(*text);
  Catalog c;
  c.stem = stem;
  c.path = zip.path();
  c.id = Get(props, "id");
  c.name = Get(props, "name");
  c.version = Get(props, "version");
  c.provider = Get(props, "provider");
  c.licence = Get(props, "license");
  // "... license  Copyright ..." -> single spaces.
  for (size_t at; (at = c.licence.find("  ")) != std::string::npos;) c.licence.erase(at, 1);
  if (const auto lic = zip.Read("LICENSE.TXT")) {
    for (const char* prefix : {"http://creativecommons.org/", "https://creativecommons.org/"}) {
      const size_t at = lic->find(prefix);
      if (at == std::string::npos || !c.licence_url.empty()) continue;
      size_t end = at;
      while (end < lic->size() && !std::isspace(static_cast<unsigned char>((*lic)[end]))) ++end;
      c.licence_url = lic->substr(at, end - at);
    }
  }
  // Entries by their number n ("id#n"), ascending.
  std::vector<int> numbers;
  for (const auto& [key, value] : props) {
    if (key.rfind("id#", 0) != 0) continue;
    try {
      numbers.push_back(std::stoi(key.substr(3)));
    } catch (const std::exception&) {
    }
  }
  std::sort(numbers.begin(), numbers.end());
  for (const int n : numbers) {
    const std::string s = "#" + std::to_string(n);
    CatalogModel m;
    m.number = n;
    m.id = Get(props, "id" + s);
    m.name = Get(props, "name" + s);
    m.category = Get(props, "category" + s);
    m.creator = Get(props, "creator" + s);
    m.model = NormalizeEntry(Get(props, "model" + s));
    m.width_cm = Number(props, "width" + s, 0);
    m.depth_cm = Number(props, "depth" + s, 0);
    m.height_cm = Number(props, "height" + s, 0);
    m.elevation_cm = Number(props, "elevation" + s, 0);
    const std::string rot = Get(props, "modelRotation" + s);
    if (!rot.empty()) {
      std::stringstream rs(rot);
      std::array<float, 9> r{};
      for (float& x : r)
        if (!(rs >> x)) throw std::runtime_error(zip.path() + ": modelRotation" + s + " = " + rot + ": expected 9 numbers");
      m.rotation = r;
    }
    m.licence = props.count("license" + s) ? Get(props, "license" + s) : c.licence;
    if (m.name.empty() || m.model.empty()) continue;  // not a model entry
    c.models.push_back(m);
  }
  return c;
}

// ---------------------------------------------------------------------------------------
// Models

LoadedModel LoadCatalogModel(const ZipArchive& zip, const CatalogModel& model) {
  Assimp::Importer importer;
  importer.SetIOHandler(new ZipIOSystem(zip));  // the importer owns it
  // OBJs without normals get smooth normals within a crease angle, so a box's faces stay flat
  // and a cylinder's facets blend (assimp's default, 175°, rounds every edge).
  importer.SetPropertyFloat(AI_CONFIG_PP_GSN_MAX_SMOOTHING_ANGLE, kCreaseAngleDeg);
  const aiScene* scene = importer.ReadFile(
      model.model, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_GenSmoothNormals |
                       aiProcess_PreTransformVertices | aiProcess_ValidateDataStructure);
  if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || scene->mNumMeshes == 0)
    throw std::runtime_error(zip.path() + ": " + model.model + ": assimp: " + importer.GetErrorString());
  LoadedModel out;
  const std::string dir = DirOf(model.model);
  // Materials: Kd, d, map_Kd (decoded from the archive; a missing texture leaves Kd).
  for (unsigned i = 0; i < scene->mNumMaterials; ++i) {
    const aiMaterial* am = scene->mMaterials[i];
    const AiMaterial info = ReadAiMaterial(*am);
    ModelMaterial m;
    m.name = info.name;
    m.color = info.color;
    float opacity = 1.0f;
    if (am->Get(AI_MATKEY_OPACITY, opacity) == AI_SUCCESS) m.opacity = opacity;
    if (!info.texture.empty()) {
      const std::string entry = NormalizeEntry(dir + "/" + info.texture);
      if (const auto bytes = zip.Read(entry)) {
        common::StderrCapture capture;  // libpng/libjpeg warnings of the catalogue's textures stay off stderr
        m.texture_bgr = cv::imdecode(cv::Mat(1, static_cast<int>(bytes->size()), CV_8U, const_cast<char*>(bytes->data())),
                                     cv::IMREAD_COLOR);
        if (!m.texture_bgr.empty()) m.texture_entry = entry;
      }
    }
    out.materials.push_back(std::move(m));
  }
  // Meshes (already in the model frame): triangles only.
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    const aiMesh* am = scene->mMeshes[i];
    ModelMesh m;
    m.material = static_cast<int>(am->mMaterialIndex);
    CopyAiMesh(*am, glm::vec3(0, 1, 0), &m.positions, &m.normals, &m.uvs, &m.indices);
    if (!m.indices.empty()) out.meshes.push_back(std::move(m));
  }
  if (const auto lic = zip.Read(dir + "/BLENDSWAP_LICENSE.txt")) ReadBlendSwapLicence(*lic, &out);
  return out;
}

}  // namespace sim::internal
