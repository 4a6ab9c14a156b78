// A SPLINTR fingerprint (thesis §3.7): one value per ridge, each with its feature count.
// Copying is cheap: ridge data is immutable and shared. The file format is versioned and
// checksummed; a round trip is exact.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "splintr/ridge.h"

namespace splintr {

class Config;

struct Fingerprint {
  // Ridge name -> data, in the configuration's ridge order. A missing ridge counts as empty.
  std::vector<std::pair<std::string, std::shared_ptr<const RidgeData>>> ridges;
  // The fused scene's views (count and widths), so a comparison can re-arrange them
  // (compare.view_arrangements). Empty for hand-made fingerprints.
  ViewLayout views;

  const RidgeData* Find(const std::string& name) const;
  // FeatureCount() of a ridge, 0 when absent.
  int Count(const std::string& name) const;
  // Summary for the CLI: keypoint_count, objects, object_names, line_count, line_pixel_count, text.
  void ToJson(nlohmann::json* out) const;
};

// Current fingerprint file version.
// Version 3: as version 2; the keypoint ridge's descriptors are stored as 8-bit integers
//   (CV_8U) when every value is a whole number in [0, 255], as SIFT's are (OpenCV rounds
//   them), a quarter of the bytes; others as before. Issue 15.
// Version 2 (read, no longer written): magic "SPLINTRF", u32 version, u32 view count, i32
//   width of each view (px in the fused low-resolution image, left to right; no views =
//   unknown), u32 ridge count, per ridge (name, payload) as length-prefixed strings, then
//   CRC-32 of all before it; keypoint descriptors as CV_32F.
// Version 1 (read, never written): the same without the views. Every version-1 file came
//   from the robot's or the simulator's fused left|right pair of 640x480 views, so it reads
//   as two views of 640 px (kVersion1Views).
constexpr uint32_t kFingerprintVersion = 3;
inline const ViewLayout kVersion1Views{{640, 640}};

std::string EncodeFingerprint(const Fingerprint& fp);
// Decodes with the configured ridges (ridges not configured are skipped). `source` names the
// file or record in errors. Throws common::InputError on a wrong magic, a newer version, a bad
// checksum, an unknown ridge or a truncated record.
Fingerprint DecodeFingerprint(const Config& config, const std::string& bytes, const std::string& source);

void SaveFingerprint(const Fingerprint& fp, const std::string& path);  // temp file + rename
Fingerprint LoadFingerprint(const Config& config, const std::string& path);
// True when the file starts with the fingerprint magic.
bool IsFingerprintFile(const std::string& path);

}  // namespace splintr
