// Comparing two fingerprints (thesis §4.1.6, §4.1.7, §4.2): per-ridge similarities, the
// fallback procedure, the dynamic keypoint weight, the weighted total (eq. 4.5) and the
// warning rules, all in one report (the thesis's fngReport).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "splintr/config.h"
#include "splintr/fingerprint.h"

namespace splintr {

// What a ridge comparison produced before weighting. Built by Compare() from fingerprints,
// or by hand (tests, replays) from recorded similarities.
struct RidgeOutcome {
  std::string name;           // "keypoint", "object", "lines", "color", "text"
  std::string report_name;    // "key", "obj", "lines", "colorhist", "text"
  bool included = true;       // false: both sides had no features (§4.1.7)
  double similarity = 0.0;    // in [0, 1]; 0 when exactly one side had no features
  std::vector<std::pair<std::string, double>> parts;  // sub-similarities (lines: ori, color)
  bool dynamic_weight = false;  // the keypoint ridge
  int input_count = 0, map_count = 0;
};

// Running statistics the caller keeps (the SLAM engine keeps the running average).
struct CompareContext {
  std::optional<double> average_keypoint_count;  // mean keypoints per scene seen so far, > 0, finite
  // "" or "average_keypoint_count = v: ..." (a caller's value, e.g. `compare --average-keypoints`).
  std::string Validate() const;
};

struct RidgeReport {
  RidgeOutcome outcome;
  double weight = 0.0;        // 0 when excluded
};

enum class Warning { kSimilarTextureDissimilarText, kKeypointsAgreeColorDisagrees };
const char* WarningText(Warning w);
const char* WarningKey(Warning w);  // "similar_texture_dissimilar_text", "keypoints_agree_color_disagrees"

struct CompareReport {
  std::vector<RidgeReport> ridges;   // configuration order
  double total = 0.0;                // eq. 4.5
  double threshold = 0.7;
  bool match = false;                // total > threshold
  int input_keypoints = 0;
  std::optional<double> average_keypoints;
  double keypoint_weight_factor = 1.0;  // applied input / average factor (after the cap)
  std::vector<Warning> warnings;

  const RidgeReport* Find(const std::string& name) const;
  // The thesis's format: "wt_key: [0.062449]" … then "sim_key: [0.833333]" … "sim_TOTAL: […]".
  std::string ToText() const;
  // {"total", "match", "threshold", "warnings", "ridges": {name: {"similarity" (null when
  //  excluded), "weight", "parts", "input_count", "map_count"}}}
  void ToJson(nlohmann::json* out) const;
};

// Weights and total from per-ridge outcomes (§4.1.6, §4.1.7, §4.1.1) and the §4.2 rules.
CompareReport Combine(const CompareOptions& options, std::vector<RidgeOutcome> outcomes, int input_keypoints,
                      const CompareContext& context);

// Compares the input fingerprint with a map fingerprint over the configured ridges.
CompareReport Compare(const Config& config, const Fingerprint& input, const Fingerprint& map,
                      const CompareContext& context = {});

}  // namespace splintr
