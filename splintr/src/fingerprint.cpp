#include "splintr/fingerprint.h"

#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include "splintr/bytes.h"
#include "splintr/config.h"
#include "common/errors.h"
#include "common/file.h"

namespace splintr {
namespace {
constexpr char kMagic[] = "SPLINTRF";  // 8 bytes, no terminator written
constexpr size_t kMagicSize = 8;
}  // namespace

const RidgeData* Fingerprint::Find(const std::string& name) const {
  for (const auto& [n, d] : ridges) {
    if (n == name) return d.get();
  }
  return nullptr;
}

int Fingerprint::Count(const std::string& name) const {
  const RidgeData* d = Find(name);
  return d ? d->FeatureCount() : 0;
}

void Fingerprint::ToJson(nlohmann::json* out) const {
  nlohmann::json& j = *out;
  // The documented keys are always present, whether or not their ridge is enabled.
  j["keypoint_count"] = 0;
  j["objects"] = "";
  j["object_names"] = nlohmann::json::array();
  j["line_count"] = 0;
  j["line_pixel_count"] = 0;
  j["text"] = nlohmann::json::array();
  for (const auto& [name, data] : ridges) data->ToJson(out);
}

std::string EncodeFingerprint(const Fingerprint& fp) {
  ByteWriter w;
  w.Raw(std::string_view(kMagic, kMagicSize));
  w.U32(kFingerprintVersion);
  w.U32(static_cast<uint32_t>(fp.views.widths.size()));
  for (int width : fp.views.widths) w.I32(width);
  w.U32(static_cast<uint32_t>(fp.ridges.size()));
  for (const auto& [name, data] : fp.ridges) {
    ByteWriter payload;
    data->Serialize(payload);
    w.Str(name);
    w.Str(payload.bytes());
  }
  const uint32_t crc = Crc32(w.bytes());
  w.U32(crc);
  return w.bytes();
}

Fingerprint DecodeFingerprint(const Config& config, const std::string& bytes, const std::string& source) {
  // Header, version and checksum first, so corruption never reaches a ridge decoder.
  if (bytes.size() < kMagicSize + 12 || bytes.compare(0, kMagicSize, kMagic, kMagicSize) != 0) {
    throw common::InputError(source, "", "", "not a SPLINTR fingerprint (bad magic or too short)");
  }
  ByteReader header(std::string_view(bytes).substr(kMagicSize));
  const uint32_t version = header.U32();
  if (version == 0 || version > kFingerprintVersion) {
    throw common::InputError(source, "version", std::to_string(version),
                     "unsupported fingerprint version (this build reads 1.." + std::to_string(kFingerprintVersion) + ")");
  }
  const std::string_view body(bytes.data(), bytes.size() - 4);
  ByteReader tail(std::string_view(bytes).substr(bytes.size() - 4));
  if (Crc32(body) != tail.U32()) throw common::InputError(source, "", "", "corrupt fingerprint (checksum mismatch)");

  Fingerprint fp;
  ByteReader r(body.substr(kMagicSize + 4));
  try {
    // The views (version 2 on); version 1 is the fused 640 px pair.
    if (version >= 2) {
      const uint32_t views = r.U32();
      if (views > 64) throw FormatError("view count out of range");
      for (uint32_t v = 0; v < views; ++v) {
        const int32_t width = r.I32();
        if (width <= 0 || width > 1 << 20) throw FormatError("view width out of range");
        fp.views.widths.push_back(width);
      }
    } else {
      fp.views = kVersion1Views;
    }
    const uint32_t count = r.U32();
    if (count > 64) throw FormatError("ridge count out of range");
    // Extract always writes every enabled ridge; a fingerprint without one compares as nothing.
    if (count == 0) throw common::InputError(source, "ridges", "0", "a fingerprint holds at least one ridge");
    std::set<std::string> seen;
    for (uint32_t i = 0; i < count; ++i) {
      const std::string name = r.Str();
      const std::string_view payload = r.StrView();  // a view into `bytes`
      if (!seen.insert(name).second) throw common::InputError(source, "ridge", name, "ridge stored twice");
      bool known = false;
      for (const RidgeSlot& s : config.ridges) {
        if (s.name != name) continue;
        known = true;
        if (!s.ridge) break;  // configured but disabled: skipped
        ByteReader pr(payload);
        try {
          fp.ridges.emplace_back(name, s.ridge->Deserialize(pr));
        } catch (const FormatError& e) {
          throw common::InputError(source, "ridge " + name, "", std::string("corrupt ridge data: ") + e.what());
        }
        if (!pr.done()) throw common::InputError(source, "ridge " + name, "", "corrupt ridge data: trailing bytes");
      }
      if (!known) throw common::InputError(source, "ridge", name, "unknown ridge in fingerprint");
    }
    if (!r.done()) throw FormatError("trailing bytes");
  } catch (const FormatError& e) {
    throw common::InputError(source, "", "", std::string("corrupt fingerprint: ") + e.what());
  }
  // Keep the configuration's ridge order.
  Fingerprint ordered;
  ordered.views = fp.views;
  for (const RidgeSlot& s : config.ridges) {
    for (auto& p : fp.ridges) {
      if (p.first == s.name) ordered.ridges.push_back(p);
    }
  }
  return ordered;
}

void SaveFingerprint(const Fingerprint& fp, const std::string& path) { common::WriteFileAtomic(path, EncodeFingerprint(fp)); }

Fingerprint LoadFingerprint(const Config& config, const std::string& path) {
  return DecodeFingerprint(config, common::ReadFile(path), path);
}

bool IsFingerprintFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char buf[kMagicSize] = {};
  in.read(buf, kMagicSize);
  return in.gcount() == static_cast<std::streamsize>(kMagicSize) && std::string_view(buf, kMagicSize) == std::string_view(kMagic, kMagicSize);
}

}  // namespace splintr
