// Comparing two fingerprints (thesis §4.1.6, §4.1.7, §4.2): per-ridge similarities, the
// fallback procedure, the dynamic keypoint weight, the weighted total (eq. 4.5) and the
// warning rules, all in one report (the thesis's fngReport). Options beyond the thesis, off
// by default: the input under re-arranged views (the best arrangement counts), ridge
// conflicts (veto or penalty) and learned weights (a logistic model instead of eq. 4.5).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "splintr/compare_context.h"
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
  std::string conflict;         // the ridge's evidence against a match ("" = none)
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
  // The arrangement of the input's views this report is for (the best total of those
  // compared; ties keep the earlier, so the stored one wins them), and how many were compared.
  ViewOrder view_order = {0};
  int arrangements = 1;
  // Ridges' conflicts ("text: room numbers 1101 / 1103"), recorded unless compare.conflicts
  // is ignore; `total` is after the penalty, `match` after the veto.
  std::vector<std::string> conflicts;
  // Learned weights (compare.weights_file): total = 1 / (1 + exp(-z)), z = bias + the weighted
  // similarities + the excluded ridges' terms; threshold = the file's. nullopt: eq. 4.5.
  std::optional<double> bias;

  const RidgeReport* Find(const std::string& name) const;
  // The thesis's format: "wt_key: [0.062449]" … then "sim_key: [0.833333]" … "sim_TOTAL: […]";
  // then, only when in use, the view arrangement, the learned bias and the conflicts.
  std::string ToText() const;
  // {"total", "match", "threshold", "warnings", "view_order", "view_rotation" (-1: not a
  //  rotation), "arrangements", "conflicts", "bias" (null: eq. 4.5), "ridges": {name:
  //  {"similarity" (null when excluded), "weight", "parts", "input_count", "map_count"}}}
  void ToJson(nlohmann::json* out) const;
};

// Weights and total from per-ridge outcomes (§4.1.6, §4.1.7, §4.1.1) and the §4.2 rules.
CompareReport Combine(const CompareOptions& options, std::vector<RidgeOutcome> outcomes, int input_keypoints,
                      const CompareContext& context);

// The arrangements of the input's views `options` asks for, identity first: only the identity
// unless both sides have the same known view count.
std::vector<ViewOrder> ViewArrangementsFor(const CompareOptions& options, const ViewLayout& input, const ViewLayout& map);

// Compares the input fingerprint with a map fingerprint over the configured ridges, under each
// arrangement of the input's views that compare.view_arrangements asks for; the best counts.
CompareReport Compare(const Config& config, const Fingerprint& input, const Fingerprint& map,
                      const CompareContext& context = {});

}  // namespace splintr
