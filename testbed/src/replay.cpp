#include "testbed/replay.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "common/errors.h"
#include "common/file.h"
#include "common/json.h"
#include "pipeline.h"
#include "splintr/fingerprint.h"
#include "splintr/slam/store.h"

namespace testbed {

void RunScoreOptions::Visit(common::OptionsVisitor& v) {
  v.Section("score", "the scorer (as a scenario's score: section; a truth.json's own are the defaults)",
            [this](common::OptionsVisitor& s) { score.Visit(s); });
  v.Section("trajectory", "a TUM trajectory as ground truth: interpolation and places",
            [this](common::OptionsVisitor& s) { trajectory.Visit(s); });
}

std::string RunScoreOptions::Validate() const {
  return common::FirstError(
      {common::Prefixed("score", score.Validate()), common::Prefixed("trajectory", trajectory.Validate())});
}

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

bool Exists(const fs::path& p) {
  std::error_code ec;
  return fs::exists(p, ec);
}

// A step's key in truth.json and steps.jsonl: its first frame's timestamp in microseconds (both
// files write 6 decimals).
long long Microseconds(double t) { return std::llround(t * 1e6); }

// The page's places of a truth.json: each place at the mean position of its steps.
std::vector<FloorPlan::Place> PlacesOfSteps(const std::vector<StepTruth>& steps) {
  std::map<int, std::pair<std::pair<double, double>, int>> sum;
  std::map<int, std::string> corridor;
  for (const StepTruth& t : steps) {
    if (t.place < 0) continue;
    auto& [xy, n] = sum[t.place];
    xy.first += t.x;
    xy.second += t.y;
    ++n;
    corridor.emplace(t.place, t.corridor);
  }
  std::vector<FloorPlan::Place> out;
  for (const auto& [id, s] : sum) out.push_back({id, s.first.first / s.second, s.first.second / s.second, corridor[id]});
  return out;
}

// The trajectory for the page: positions at least 5 cm apart (a 100 Hz trajectory stays a few
// thousand points), the last one kept.
std::vector<FloorPlan::Point> PagePolyline(const std::vector<FloorPlan::Point>& points) {
  constexpr double kMinStepM = 0.05;  // 5 cm: under a pixel at the page's largest scale (80 px/m)
  std::vector<FloorPlan::Point> out;
  for (size_t i = 0; i < points.size(); ++i) {
    if (out.empty() || i + 1 == points.size() ||
        std::hypot(points[i].x - out.back().x, points[i].y - out.back().y) >= kMinStepM) {
      out.push_back(points[i]);
    }
  }
  return out;
}

}  // namespace

std::vector<RunStep> ReadRunSteps(const std::string& path) {
  const std::vector<json> lines = common::ReadJsonLines(path, /*required=*/true);
  if (lines.empty()) throw common::InputError(path, "", "", "no steps");
  std::vector<RunStep> out;
  for (size_t i = 0; i < lines.size(); ++i) {
    const json& j = lines[i];
    const std::string where = "line " + std::to_string(i + 1) + ".";
    RunStep s;
    s.step = common::JsonInt(j, "step", path, where);
    if (s.step != static_cast<int>(i)) {
      throw common::InputError(path, where + "step", std::to_string(s.step), "expected " + std::to_string(i) + " (steps in order)");
    }
    const json& t = common::JsonAt(j, "timestamp", path, where);
    if (t.is_number()) {
      s.timestamp = t.get<double>();
    } else if (!t.is_null()) {
      throw common::InputError(path, where + "timestamp", t.dump(), "expected a number or null");
    }
    const json& images = common::JsonAt(j, "images", path, where);
    if (!images.is_array()) throw common::InputError(path, where + "images", images.dump(), "expected a list of paths");
    for (const json& im : images) {
      if (!im.is_string()) throw common::InputError(path, where + "images", im.dump(), "expected a path");
      s.images.push_back(im.get<std::string>());
    }
    out.push_back(std::move(s));
  }
  return out;
}

bool IsTruthJson(const std::string& path) {
  const std::string text = common::ReadFile(path);
  const size_t first = text.find_first_not_of(" \t\r\n");
  return first != std::string::npos && text[first] == '{';
}

ScoreOptions ReadTruthJsonScore(const std::string& path) {
  const json j = common::ReadJsonFile(path);
  const json& s = common::JsonAt(j, "score", path);
  if (!s.is_object()) throw common::InputError(path, "score", s.dump(), "expected an object");
  ScoreOptions o;
  common::LoadValidated(
      YAML::Load(s.dump()), path, "score", [&](common::OptionsVisitor& v) { o.Visit(v); },
      [&] { return o.Validate(); });
  return o;
}

ScoringTruth ReadTruthJson(const std::string& path, const std::vector<RunStep>& steps) {
  const json j = common::ReadJsonFile(path);
  const json& format = common::JsonAt(j, "format", path);
  if (format != "splintr-truth/1") throw common::InputError(path, "format", format.dump(), "expected \"splintr-truth/1\"");
  ScoringTruth out;
  // The place edges.
  const json& edges = common::JsonAt(j, "place_edges", path);
  if (!edges.is_array()) throw common::InputError(path, "place_edges", edges.dump(), "expected a list of [a, b]");
  for (size_t i = 0; i < edges.size(); ++i) {
    const json& e = edges[i];
    if (!e.is_array() || e.size() != 2 || !e[0].is_number_integer() || !e[1].is_number_integer()) {
      throw common::InputError(path, "place_edges[" + std::to_string(i) + "]", e.dump(), "expected [a, b] place ids");
    }
    out.place_edges.emplace_back(e[0].get<int>(), e[1].get<int>());
  }
  // The entries by their first timestamp and by step.
  const json& entries = common::JsonAt(j, "steps", path);
  if (!entries.is_array()) throw common::InputError(path, "steps", entries.dump(), "expected a list");
  std::map<long long, size_t> by_time;
  std::map<int, size_t> by_step;
  std::vector<StepTruth> truth(entries.size());
  for (size_t i = 0; i < entries.size(); ++i) {
    const std::string where = "steps[" + std::to_string(i) + "]";
    try {
      truth[i] = entries[i].get<StepTruth>();
    } catch (const common::InputError& e) {
      throw common::InputError(path, where + "." + e.field(), e.value(), e.problem());
    }
    by_step[truth[i].step] = i;
    const json& ts = common::JsonAt(entries[i], "timestamps", path, where + ".");
    if (!ts.is_array() || ts.empty() || !ts[0].is_number()) {
      throw common::InputError(path, where + ".timestamps", ts.dump(), "expected a list of numbers");
    }
    by_time[Microseconds(ts[0].get<double>())] = i;
  }
  // Each run step's entry.
  for (const RunStep& s : steps) {
    size_t at = entries.size();
    if (s.timestamp) {
      const auto it = by_time.find(Microseconds(*s.timestamp));
      if (it != by_time.end()) at = it->second;
    } else if (const auto it = by_step.find(s.step); it != by_step.end()) {
      at = it->second;
    }
    if (at == entries.size()) {
      char value[64];
      if (s.timestamp) {
        std::snprintf(value, sizeof(value), "%.6f", *s.timestamp);
      } else {
        std::snprintf(value, sizeof(value), "step %d", s.step);
      }
      throw common::InputError(path, "steps", value,
                               "no entry for the run's step " + std::to_string(s.step) +
                                   (s.timestamp ? " (by timestamps[0])" : " (by step; the run has no timestamp)") +
                                   ": the truth file's steps do not match the run's");
    }
    StepTruth t = truth[at];
    t.step = s.step;
    out.steps.push_back(t);
  }
  // The page: places at their steps' mean, the steps' positions as the trajectory.
  out.plan.world = "ground truth " + fs::path(path).filename().string();
  out.plan.places = PlacesOfSteps(truth);
  out.plan.place_edges = out.place_edges;
  std::vector<FloorPlan::Point> points;
  for (const StepTruth& t : out.steps) points.push_back({t.x, t.y});
  out.plan.trajectory = PagePolyline(points);
  return out;
}

ScoringTruth TruthFromTum(const std::string& path, const std::vector<RunStep>& steps, const TrajectoryOptions& options) {
  const std::vector<TrajectoryPose> trajectory = ReadTumTrajectory(path);
  TrajectoryPlaces places = PlacesOf(trajectory, options.place_spacing_m);
  std::vector<std::optional<double>> times;
  for (const RunStep& s : steps) times.push_back(s.timestamp);
  ScoringTruth out;
  out.steps = TruthFromTrajectory(trajectory, times, options, &places, &out.unmatched);
  if (out.steps.empty()) {
    throw common::InputError(path, "timestamp", "",
                             "no step of the run lies on the trajectory (" + std::to_string(steps.size()) +
                                 " steps; each needs a timestamp between two poses at most max_gap_s = " +
                                 std::to_string(options.max_gap_s) + " s apart)");
  }
  out.place_edges = places.edges;
  out.plan.world = "trajectory " + fs::path(path).filename().string();
  for (const TrajectoryPlaces::Place& p : places.places) out.plan.places.push_back({p.id, p.x, p.y, ""});
  out.plan.place_edges = places.edges;
  std::vector<FloorPlan::Point> points;
  for (const TrajectoryPose& p : trajectory) points.push_back({p.x, p.y});
  out.plan.trajectory = PagePolyline(points);
  return out;
}

ScoredReplay ReplayAndScore(const std::string& map_db, const splintr::slam::SlamConfig& config,
                            const std::vector<StepTruth>& truth, const std::vector<std::pair<int, int>>& place_edges,
                            const ScoreOptions& options) {
  splintr::slam::MapStore store(map_db, splintr::slam::MapStore::Mode::kReadOnly, config.core);
  ScoredReplay out;
  out.event_lines = store.EventLines();
  const auto fingerprints = store.Attached("fingerprint");
  if (out.event_lines.empty()) throw common::InputError(map_db, "events", "0", "the map holds no steps");
  if (fingerprints.size() != out.event_lines.size()) {
    throw common::InputError(map_db, "attachments.fingerprint", std::to_string(fingerprints.size()),
                             "expected one per step (" + std::to_string(out.event_lines.size()) +
                                 "): the map was not written with its fingerprints, so it cannot be replayed");
  }
  // Every step as the runner maps it: the retrieval query, then the SLAM step.
  internal::Pipeline p = internal::MakeSplintrPipeline(config.core);
  internal::AttachIndex(&p, config.slam);
  std::vector<splintr::Fingerprint> inputs;
  for (size_t k = 0; k < fingerprints.size(); ++k) {
    const int step = static_cast<int>(k);
    const std::string source = map_db + " (step " + std::to_string(step) + ")";
    if (fingerprints[k].first != step) {
      throw common::InputError(map_db, "attachments.fingerprint", std::to_string(fingerprints[k].first),
                               "expected step " + std::to_string(step));
    }
    inputs.push_back(splintr::DecodeFingerprint(config.core, fingerprints[k].second, source));
    internal::StepPipeline(&p, config.slam, inputs.back(), step, options.exclude_recent_steps);
    json j;
    p.events.back().ToJson(&j);
    if (j.dump() != out.event_lines[k]) {
      throw common::InputError(map_db, "events[" + std::to_string(step) + "]", splintr::slam::DecisionName(p.events.back().decision),
                               "the replayed step differs from the stored one: the map was made with another "
                               "configuration than config.yaml (or another build)");
    }
  }
  // The image-level protocol, then the scorer.
  if (options.image_level) out.images = internal::RetrieveImages(*p.config, inputs, options.exclude_recent_steps);
  out.score = internal::ScorePipeline(p, truth, options, place_edges, out.images, &out.nodes);
  out.retrievals = p.retrievals;
  out.state = p.state;
  return out;
}

RunScoreOptions LoadRunScoreOptions(const std::string& truth_file, const YAML::Node& overrides,
                                    const std::string& source) {
  RunScoreOptions o;
  if (IsTruthJson(truth_file)) o.score = ReadTruthJsonScore(truth_file);
  common::LoadValidated(
      overrides, source, "", [&](common::OptionsVisitor& v) { o.Visit(v); }, [&] { return o.Validate(); });
  return o;
}

ScoredReplay ScoreStoredRun(const std::string& run_dir, const std::string& truth_file, const std::string& out_dir,
                            const RunScoreOptions& options, ScoringTruth* truth_out) {
  const fs::path run(run_dir);
  // The run's files.
  for (const char* name : {"config.yaml", "steps.jsonl", "map.db"}) {
    if (!Exists(run / name)) {
      throw common::InputError((run / name).string(), "", "", "missing: --run must be a `splintr slam` output folder");
    }
  }
  const std::string config_file = (run / "config.yaml").string();
  const splintr::slam::SlamConfig config = splintr::slam::SlamConfig::FromFile(config_file);
  const std::vector<RunStep> steps = ReadRunSteps((run / "steps.jsonl").string());
  const ScoringTruth truth =
      IsTruthJson(truth_file) ? ReadTruthJson(truth_file, steps) : TruthFromTum(truth_file, steps, options.trajectory);

  // The replay and the score.
  const std::string map_db = (run / "map.db").string();
  ScoredReplay r = ReplayAndScore(map_db, config, truth.steps, truth.place_edges, options.score);
  if (r.event_lines.size() != steps.size()) {
    throw common::InputError((run / "steps.jsonl").string(), "steps", std::to_string(steps.size()),
                             "the map " + map_db + " holds " + std::to_string(r.event_lines.size()) + " steps");
  }

  // The page: the map over the trajectory, each step's images.
  ReportData d;
  d.scenario_name = run.filename().empty() ? run.parent_path().filename().string() : run.filename().string();
  d.scenario_yaml = common::ReadFile(config_file);
  d.plan = truth.plan;
  d.methods.push_back({"SPLINTR", r.score});
  d.truth = truth.steps;
  d.scored_nodes = r.nodes;
  AddMapFromStore(map_db, config.core, &d);
  std::vector<json> events;
  for (const std::string& line : r.event_lines) events.push_back(common::ParseJson(line, map_db + " (events)"));
  std::map<int, ReportFrameFiles> frames;
  for (const RunStep& s : steps) {
    for (size_t k = 0; k < s.images.size(); ++k) {
      const fs::path p = fs::path(s.images[k]).is_absolute() ? fs::path(s.images[k]) : run / s.images[k];
      if (Exists(p)) frames[s.step].emplace_back("view " + std::to_string(k + 1), p.string());
    }
  }
  if (frames.empty()) d.notes.push_back("No images found for the steps (steps.jsonl's paths, relative to the run folder).");
  d.steps = ReportStepsOf(events, map_db + " (events)", d.truth, frames);
  if (!truth.unmatched.empty()) {
    d.notes.push_back(std::to_string(truth.unmatched.size()) + " of " + std::to_string(steps.size()) +
                      " steps have no ground truth (outside the trajectory or across a gap): they are not scored.");
  }

  // score.json, score_nodes.json and report.html, each written atomically.
  const fs::path out = out_dir.empty() ? run : fs::path(out_dir);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw common::InputError(out.string(), "", "", "cannot create output directory: " + ec.message());
  common::WriteJsonFile((out / "score_nodes.json").string(), r.nodes);
  RenderReport(d, (out / "report.html").string());
  common::WriteJsonFile((out / "score.json").string(), r.score);
  if (truth_out) *truth_out = truth;
  return r;
}

}  // namespace testbed
