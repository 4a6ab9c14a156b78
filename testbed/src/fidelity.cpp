#include "testbed/fidelity.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <set>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "common/errors.h"
#include "common/file.h"
#include "common/format.h"
#include "sim/world/world.h"
#include "splintr/compare.h"
#include "splintr/fingerprint.h"
#include "splintr/keypoint_ridge.h"
#include "splintr/learned_weights.h"
#include "splintr/scene.h"
#include "splintr/slam/store.h"
#include "testbed/scenario.h"
#include "testbed/scorer.h"

namespace testbed {
namespace {

namespace fs = std::filesystem;

SimilarityStats Stats(std::vector<double> v) {
  SimilarityStats s;
  s.count = static_cast<int>(v.size());
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  // Nearest-rank quantiles: the value at rank ceil(q * n).
  auto q = [&](double p) { return v[std::max<size_t>(1, static_cast<size_t>(std::ceil(p * v.size()))) - 1]; };
  s.median = q(0.5);
  s.p90 = q(0.9);
  return s;
}

// The frame of a step's view, or empty.
cv::Mat Frame(const fs::path& run, int step, const std::string& view, const char* suffix, int flags) {
  char name[96];
  std::snprintf(name, sizeof(name), "frames/step_%03d_%s%s.png", step, view.c_str(), suffix);
  const fs::path p = run / name;
  return fs::exists(p) ? cv::imread(p.string(), flags) : cv::Mat();
}

// Of the SIFT keypoints of a step's fused low-resolution views (the keypoint ridge's own
// detection), those on pixels whose surface class is `ceiling`: (on ceiling, all); (0, 0)
// when a view's frame or surface image is missing.
std::pair<int, int> CeilingKeypoints(const fs::path& run, int step, const std::vector<std::string>& views,
                                     const splintr::SiftOptions& sift, int ceiling) {
  splintr::Scene scene;
  std::vector<cv::Mat> surfaces;
  for (const std::string& v : views) {
    const cv::Mat rgb = Frame(run, step, v, "", cv::IMREAD_COLOR);
    const cv::Mat surface = Frame(run, step, v, "_surface", cv::IMREAD_UNCHANGED);
    if (rgb.empty() || surface.empty() || surface.size() != rgb.size()) return {0, 0};
    scene.views.push_back({rgb, cv::Mat()});
    surfaces.push_back(surface);
  }
  const splintr::FusedScene fused = splintr::Fuse(scene);
  const auto features = splintr::KeypointRidge::SceneSift(fused, sift);
  int on = 0;
  for (const cv::KeyPoint& k : features->keypoints) {
    for (size_t v = 0; v < fused.views.size(); ++v) {
      const cv::Rect& r = fused.views[v];
      const cv::Point p(static_cast<int>(k.pt.x), static_cast<int>(k.pt.y));
      if (!r.contains(p)) continue;
      on += surfaces[v].at<uchar>(p.y - r.y, p.x - r.x) == ceiling ? 1 : 0;
    }
  }
  return {on, static_cast<int>(features->keypoints.size())};
}

// A run's per-step fingerprints and ground truth, as map.db holds them.
struct RunSteps {
  Scenario scenario;
  std::vector<splintr::Fingerprint> fp;
  std::vector<StepTruth> truth;
};

RunSteps LoadRunSteps(const fs::path& run) {
  const std::string scenario_path = (run / "scenario.yaml").string();
  if (!fs::exists(scenario_path)) throw common::InputError(scenario_path, "", "", "not a run directory (no scenario.yaml)");
  RunSteps r{LoadScenario(scenario_path), {}, {}};
  const std::string db = (run / "map.db").string();
  if (!fs::exists(db)) throw common::InputError(db, "", "", "not a run directory (no map.db)");
  splintr::slam::MapStore store(db, splintr::slam::MapStore::Mode::kReadOnly, r.scenario.splintr.core);
  const auto fps = store.Attached("fingerprint");
  const auto truths = store.Attached("truth");
  if (fps.size() != truths.size() || fps.empty()) {
    throw common::InputError(db, "attachments", std::to_string(fps.size()), "no per-step fingerprints and ground truth");
  }
  for (size_t k = 0; k < fps.size(); ++k) {
    r.fp.push_back(splintr::DecodeFingerprint(r.scenario.splintr.core, fps[k].second, db));
    r.truth.push_back(nlohmann::json::parse(truths[k].second).get<StepTruth>());
  }
  return r;
}

// Every labelled pair of steps (i older than j): same place = within the scenario's tolerance
// of each other and more than its exclusion window apart (a revisit); different places = more
// than twice the tolerance apart; pairs in between are ambiguous and skipped.
template <typename Fn>
void ForEachLabelledPair(const RunSteps& r, Fn&& fn) {
  const double tol = r.scenario.score.tolerance_m;
  for (size_t i = 0; i < r.fp.size(); ++i) {
    for (size_t j = i + 1; j < r.fp.size(); ++j) {
      const double d = std::hypot(r.truth[i].x - r.truth[j].x, r.truth[i].y - r.truth[j].y);
      const bool same = d <= tol && r.truth[j].step - r.truth[i].step > r.scenario.score.exclude_recent_steps;
      const bool different = d > 2 * tol;
      if (same || different) fn(i, j, same);
    }
  }
}

}  // namespace

Fidelity MeasureFidelity(const std::string& run_dir) {
  const fs::path run(run_dir);
  const RunSteps r = LoadRunSteps(run);
  const Scenario& s = r.scenario;
  const std::vector<splintr::Fingerprint>& fp = r.fp;
  const std::vector<StepTruth>& truth = r.truth;

  // The ridges compared, in configuration order, then the total.
  std::vector<std::string> ridges;
  for (const splintr::RidgeSlot& slot : s.splintr.core.ridges) {
    if (slot.ridge) ridges.push_back(slot.name);
  }
  ridges.push_back("total");
  struct Samples {
    std::map<std::string, std::vector<double>> same, different;
    int same_pairs = 0, different_pairs = 0;
  };
  std::map<std::string, Samples> by_corridor;  // "" = the whole run
  ForEachLabelledPair(r, [&](size_t i, size_t j, bool same) {
    const splintr::CompareReport rep = splintr::Compare(s.splintr.core, fp[j], fp[i]);
    std::vector<std::string> scopes = {""};
    if (!truth[i].corridor.empty() && truth[i].corridor == truth[j].corridor) scopes.push_back(truth[i].corridor);
    for (const std::string& scope : scopes) {
      Samples& smp = by_corridor[scope];
      auto& into = same ? smp.same : smp.different;
      (same ? smp.same_pairs : smp.different_pairs) += 1;
      for (const splintr::RidgeReport& rr : rep.ridges) {
        if (rr.outcome.included) into[rr.outcome.name].push_back(rr.outcome.similarity);
      }
      into["total"].push_back(rep.total);
    }
  });

  // Keypoints per scene, and the ceiling's share, per corridor.
  const splintr::Ridge* keypoint = s.splintr.core.FindRidge("keypoint");
  std::map<std::string, std::vector<double>> keypoints;
  std::map<std::string, std::pair<int, int>> ceiling;  // (on ceiling, all) with surfaces
  std::map<std::string, bool> ceiling_complete;
  for (size_t k = 0; k < fp.size(); ++k) {
    const splintr::RidgeData* kp = fp[k].Find("keypoint");
    const int surface_ceiling = static_cast<int>(sim::SurfaceClass::kCeiling);
    const std::pair<int, int> c =
        keypoint ? CeilingKeypoints(run, truth[k].step, s.views, splintr::SiftOptions{}, surface_ceiling)
                 : std::pair<int, int>{0, 0};
    std::vector<std::string> scopes = {""};
    if (!truth[k].corridor.empty()) scopes.push_back(truth[k].corridor);
    for (const std::string& scope : scopes) {
      keypoints[scope].push_back(kp ? kp->FeatureCount() : 0);
      if (!ceiling_complete.count(scope)) ceiling_complete[scope] = true;
      if (c.second == 0) ceiling_complete[scope] = false;
      ceiling[scope].first += c.first;
      ceiling[scope].second += c.second;
    }
  }

  Fidelity f;
  f.scenario = s.name;
  f.world = s.world;
  for (const auto& [scope, values] : keypoints) {
    CorridorFidelity c;
    c.corridor = scope;
    c.steps = static_cast<int>(values.size());
    double sum = 0;
    for (double v : values) sum += v;
    c.keypoints_mean = sum / std::max<size_t>(1, values.size());
    c.keypoints_median = Stats(values).median;
    if (ceiling_complete[scope] && ceiling[scope].second > 0) {
      c.ceiling_share = static_cast<double>(ceiling[scope].first) / ceiling[scope].second;
    }
    const Samples& smp = by_corridor[scope];
    c.same_pairs = smp.same_pairs;
    c.different_pairs = smp.different_pairs;
    for (const std::string& r : ridges) {
      RidgeFidelity rf;
      rf.ridge = r;
      rf.same = Stats(smp.same.count(r) ? smp.same.at(r) : std::vector<double>{});
      rf.different = Stats(smp.different.count(r) ? smp.different.at(r) : std::vector<double>{});
      c.ridges.push_back(rf);
    }
    f.corridors.push_back(std::move(c));
  }
  return f;
}

PairsSummary WritePairs(const std::vector<std::string>& run_dirs, const std::string& profile, const std::string& out) {
  PairsSummary summary;
  std::string text;
  std::vector<std::string> header;
  for (const std::string& dir : run_dirs) {
    RunSteps r = LoadRunSteps(dir);
    std::optional<splintr::slam::SlamConfig> profiled;
    if (profile != "thesis") {
      r.scenario.profiles = {"thesis", profile};
      r.scenario.profile_files = {"", ProfileFile(profile, fs::current_path().string(), "--profile")};
      profiled.emplace(ProfileConfig(r.scenario, 1));
    }
    const splintr::Config& core = profiled ? profiled->core : r.scenario.splintr.core;
    std::vector<std::string> ridges;
    for (const splintr::RidgeSlot& slot : core.ridges) {
      if (slot.ridge) ridges.push_back(slot.name);
    }
    if (header.empty()) {
      header = ridges;
      text = "# labelled same/different-place pairs for `splintr fit-weights` (profile " + profile + ")\n";
      text += splintr::PairsHeader(ridges) + "\n";
    } else if (ridges != header) {
      throw common::InputError(dir + "/scenario.yaml", "splintr.ridges", splintr::PairsHeader(ridges),
                               "not the ridges of the first run (" + splintr::PairsHeader(header) + ")");
    }
    text += "# run " + dir + " (scenario " + r.scenario.name + ", world " + r.scenario.world + ")\n";
    ++summary.runs;
    ForEachLabelledPair(r, [&](size_t i, size_t j, bool same) {
      const splintr::CompareReport rep = splintr::Compare(core, r.fp[j], r.fp[i]);
      text += splintr::PairsRow(same ? 1 : 0, rep, ridges) + "\n";
      ++(same ? summary.same : summary.different);
    });
  }
  common::WriteFileAtomic(out, text);
  return summary;
}

std::string Fidelity::Table() const {
  std::string out = "fidelity of " + scenario + " (world " + world + ")\n\n";
  out += "| corridor | steps | keypoints / fused scene (mean, median) | on the ceiling | same-place pairs | different-place pairs |\n";
  out += "|---|---:|---:|---:|---:|---:|\n";
  for (const CorridorFidelity& c : corridors) {
    out += "| " + (c.corridor.empty() ? std::string("(all)") : c.corridor) + " | " + std::to_string(c.steps) + " | " +
           common::FormatFixed(c.keypoints_mean, 0) + ", " + common::FormatFixed(c.keypoints_median, 0) + " | " +
           (c.ceiling_share ? common::FormatFixed(100 * *c.ceiling_share, 0) + "%" : std::string("—")) + " | " +
           std::to_string(c.same_pairs) + " | " + std::to_string(c.different_pairs) + " |\n";
  }
  out += "\nsimilarity, median / 90th percentile (same place | different place)\n\n| ridge |";
  std::string rule = "|---|";
  for (const CorridorFidelity& c : corridors) {
    out += " " + (c.corridor.empty() ? std::string("(all)") : c.corridor) + " |";
    rule += "---|";
  }
  out += "\n" + rule + "\n";
  if (corridors.empty()) return out;
  for (size_t r = 0; r < corridors.front().ridges.size(); ++r) {
    out += "| " + corridors.front().ridges[r].ridge + " |";
    for (const CorridorFidelity& c : corridors) {
      const RidgeFidelity& rf = c.ridges[r];
      auto cell = [](const SimilarityStats& st) {
        return st.count ? common::FormatFixed(st.median, 2) + " / " + common::FormatFixed(st.p90, 2) : std::string("—");
      };
      out += " " + cell(rf.same) + " \\| " + cell(rf.different) + " |";
    }
    out += "\n";
  }
  return out;
}

void to_json(nlohmann::json& j, const Fidelity& f) {
  j = nlohmann::json{{"scenario", f.scenario}, {"world", f.world}, {"corridors", nlohmann::json::array()}};
  for (const CorridorFidelity& c : f.corridors) {
    nlohmann::json cj{{"corridor", c.corridor},
                      {"steps", c.steps},
                      {"keypoints_mean", c.keypoints_mean},
                      {"keypoints_median", c.keypoints_median},
                      {"ceiling_share", c.ceiling_share ? nlohmann::json(*c.ceiling_share) : nlohmann::json(nullptr)},
                      {"same_pairs", c.same_pairs},
                      {"different_pairs", c.different_pairs},
                      {"ridges", nlohmann::json::array()}};
    for (const RidgeFidelity& r : c.ridges) {
      auto st = [](const SimilarityStats& s) {
        return nlohmann::json{{"count", s.count}, {"median", s.median}, {"p90", s.p90}};
      };
      cj["ridges"].push_back({{"ridge", r.ridge}, {"same", st(r.same)}, {"different", st(r.different)}});
    }
    j["corridors"].push_back(std::move(cj));
  }
}

}  // namespace testbed
