// The SPLINTR core's configuration: comparison options and the configured ridges, each
// loaded from YAML over the thesis's defaults and dumpable fully expanded.
//
//   compare: {threshold: 0.7, ...}
//   images: {max_pixels: 16777216, max_side: 16384, max_fused_width: 16384}
//   ridges:
//     keypoint: {enabled: true, sift: {...}, ratio: 0.7, ...}
//     object:   {enabled: true, objects: {"exit sign": exit.png}, cascades: {...}, ...}
//     lines: {...}   color: {...}   text: {...}
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "splintr/fingerprint.h"
#include "common/options.h"
#include "splintr/ridge.h"
#include "splintr/scene.h"

namespace YAML { class Node; }

namespace splintr {

struct Scene;
struct LearnedWeights;

// Which arrangements of the input's views a comparison tries (the best total counts).
enum class ViewArrangements {
  kStored,        // as stored (the thesis)
  kSwappedToo,    // also the half turn: views rotated by n/2 for an even count n (two views:
                  // left <-> right, the robot driving the other way)
  kAllRotations,  // every rotation of the n views (four views around the robot: each turn)
};

// What a ridge's conflict (RidgeSimilarity::conflict, e.g. two different room numbers) does.
enum class ConflictRule {
  kIgnore,   // nothing (the thesis has no conflicts)
  kVeto,     // no match, whatever the total (the total is kept)
  kPenalty,  // the total loses conflict_penalty (not below 0)
};

struct CompareOptions {
  double threshold = 0.7;                   // §4.2: a match when the total exceeds this, (0, 1)
  bool dynamic_keypoint_weight = true;      // §4.1.1: keypoint weight follows input / average count
  double max_keypoint_weight_factor = 2.0;  // §4.1.1 caps the factor "in experimentation" without a
                                            // number; ours: at most twice the base weight, [1, 10]
  bool warnings = true;                     // §4.2 warning rules in the report
  bool warnings_veto = false;               // ours (off = the thesis, which only reports them):
                                            // a match with a §4.2 warning is not a match
  // The verified profile's techniques (issue 13), each off by default (= the thesis):
  ViewArrangements view_arrangements = ViewArrangements::kStored;  // travel-direction invariance
  ConflictRule conflicts = ConflictRule::kIgnore;  // what a ridge's conflict does
  double conflict_penalty = 0.2;            // kPenalty: subtracted from the total, [0, 1]; ours:
                                            // at threshold 0.7 a conflicted pair needs > 0.9
  std::string weights_file;                 // learned ridge weights (splintr fit-weights); "" =
                                            // the thesis's equal weights (§4.1.6). Relative paths
                                            // resolve beside the YAML naming it.
  // Loaded from weights_file by Config::FromYaml (not an option itself); null = thesis weights.
  std::shared_ptr<const LearnedWeights> learned;
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

// One configured ridge.
struct RidgeSlot {
  std::string name;               // "keypoint", "object", "lines", "color", "text"
  bool enabled = true;
  std::unique_ptr<Ridge> ridge;   // null when disabled
  std::string expanded_yaml;      // its options, fully expanded (for dumps)
};

class Config {
 public:
  CompareOptions compare;
  ImageLimits images;             // `images:` limits on image files and fused scenes
  std::vector<RidgeSlot> ridges;  // registry order: keypoint, object, lines, color, text

  // All defaults (thesis values).
  static Config Defaults();
  // From a YAML mapping (null = defaults); `file` names the source in errors. Top-level keys
  // other than compare/ridges are rejected unless listed in `other_sections` (sections a
  // larger configuration, e.g. the SLAM engine's, parses itself).
  static Config FromYaml(const YAML::Node& root, const std::string& file,
                         const std::vector<std::string>& other_sections = {});
  static Config FromFile(const std::string& path);

  // The enabled ridge called `name`, or null.
  const Ridge* FindRidge(const std::string& name) const;
  // Fully expanded YAML with comments.
  std::string ToYaml() const;

  // Extracts every enabled ridge of a scene (fused first, thesis §4.2.1). When `timings_ms`
  // is given it receives the wall-clock milliseconds of fusing ("fuse") and of each ridge.
  Fingerprint Extract(const Scene& scene, std::vector<std::pair<std::string, double>>* timings_ms = nullptr) const;
};

}  // namespace splintr
