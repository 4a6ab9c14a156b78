// How a run's world looks to SPLINTR (issue 12's fidelity table), measured from what a run
// wrote (map.db's per-step fingerprints and ground truth, frames/, scenario.yaml):
// - keypoints per fused scene (the thesis reports 886 on average over its Boyd run up to
//   location 38, §5.2.6);
// - the share of those keypoints that lie on the ceiling (the frames' surface-class images,
//   frames/step_NNN_VIEW_surface.png, when the run wrote them);
// - the distribution of each ridge's similarity, and of the total, between SAME-place pairs
//   (two steps of the run within the scenario's tolerance of each other, more than its
//   exclusion window apart: revisits) and DIFFERENT-place pairs (more than twice the
//   tolerance apart), per ground-truth corridor (both steps in it) and for the whole run.
// Nothing here changes the run; the comparisons use the run's own SPLINTR configuration.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace testbed {

// Median and 90th percentile of a set of similarities (an excluded ridge — both sides
// empty, §4.1.7 — adds no value).
struct SimilarityStats {
  int count = 0;
  double median = 0, p90 = 0;
};

struct RidgeFidelity {
  std::string ridge;                 // "keypoint", ..., or "total"
  SimilarityStats same, different;
};

struct CorridorFidelity {
  std::string corridor;              // "" = the whole run
  int steps = 0;
  double keypoints_mean = 0;         // keypoints per fused scene (the keypoint ridge's count)
  double keypoints_median = 0;
  std::optional<double> ceiling_share;  // of the keypoints on ceiling pixels; none without
                                        // surface images
  int same_pairs = 0, different_pairs = 0;
  std::vector<RidgeFidelity> ridges;  // the configured ridges, then "total"
};

struct Fidelity {
  std::string scenario, world;
  std::vector<CorridorFidelity> corridors;  // the whole run first, then by corridor name
  std::string Table() const;                // markdown tables
};

void to_json(nlohmann::json& j, const Fidelity& f);

// Measures a run directory. Throws common::InputError naming the file when the run's
// scenario.yaml or map.db is missing or not the testbed's.
Fidelity MeasureFidelity(const std::string& run_dir);

// Labelled pairs of steps for `splintr fit-weights` (the PAIRS format of
// splintr/learned_weights.h): every same-place and different-place pair of each run (as
// above), compared under `profile` ("thesis", a name in assets/profiles/ or a YAML path) on
// the run's own fingerprints. The runs must come from training worlds, never from a world that
// is scored with the fitted weights. Written atomically to `out`.
struct PairsSummary {
  int runs = 0, same = 0, different = 0;
};
PairsSummary WritePairs(const std::vector<std::string>& run_dirs, const std::string& profile, const std::string& out);

}  // namespace testbed
