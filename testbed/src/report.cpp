#include "testbed/report.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <yaml-cpp/yaml.h>

#include "common/errors.h"
#include "common/file.h"
#include "common/json.h"
#include "common/options.h"
#include "report_template.h"
#include "splintr/slam/slam_config.h"
#include "splintr/slam/store.h"

namespace testbed {
namespace internal {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// ---------------------------------------------------------------------------------------
// Frames: JPEG thumbnails as data: URIs.

// RFC 4648 base64.
std::string Base64(const std::vector<uchar>& bytes) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const size_t n = std::min<size_t>(3, bytes.size() - i);
    unsigned v = bytes[i] << 16;
    if (n > 1) v |= bytes[i + 1] << 8;
    if (n > 2) v |= bytes[i + 2];
    for (size_t k = 0; k < 4; ++k) out += k <= n ? kAlphabet[(v >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

// Frames: step -> [(view, path)], views in the scenario's order.
std::map<int, std::vector<std::pair<std::string, fs::path>>> ListFrames(const fs::path& dir,
                                                                        const std::vector<std::string>& views) {
  std::map<int, std::vector<std::pair<std::string, fs::path>>> out;
  std::error_code ec;
  if (!fs::is_directory(dir / "frames", ec)) return out;
  std::vector<fs::path> files;
  for (const fs::directory_entry& e : fs::directory_iterator(dir / "frames", ec)) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const fs::path& p : files) {
    // step_NNN_VIEW.png
    const std::string name = p.filename().string();
    if (name.rfind("step_", 0) != 0 || p.extension() != ".png") continue;
    const size_t us = name.find('_', 5);
    if (us == std::string::npos || us == 5) continue;
    const std::string digits = name.substr(5, us - 5);
    if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9) continue;
    const std::string view = name.substr(us + 1, name.size() - us - 1 - 4);
    if (view.size() > 8 && view.compare(view.size() - 8, 8, "_surface") == 0) continue;  // surface classes
    out[std::stoi(digits)].emplace_back(view, p);
  }
  auto rank = [&](const std::string& v) { return std::find(views.begin(), views.end(), v) - views.begin(); };
  for (auto& [step, list] : out) {
    std::stable_sort(list.begin(), list.end(), [&](const auto& a, const auto& b) { return rank(a.first) < rank(b.first); });
  }
  return out;
}

// ---------------------------------------------------------------------------------------
// Reading the run's files. A file that is present but unreadable or corrupt is bad input.

bool Exists(const fs::path& p) {
  std::error_code ec;
  return fs::exists(p, ec);
}

// `j` as a T (from_json), errors naming `file` and the field.
template <typename T>
T Decode(const json& j, const std::string& file) {
  try {
    return j.get<T>();
  } catch (const common::InputError& e) {
    throw common::InputError(file, e.field(), e.value(), e.problem());
  } catch (const json::exception& e) {
    throw common::InputError(file, "", "", e.what());
  }
}

template <typename T>
T ReadJsonAs(const fs::path& path) {
  return Decode<T>(common::ReadJsonFile(path.string()), path.string());
}

// expectations.json: [{kind: expect | goal, name, wanted, measured, passed, text}].
void ReadExpectations(const fs::path& path, ReportData* d) {
  const json list = common::ReadJsonFile(path.string());
  if (!list.is_array()) throw common::InputError(path.string(), "", "", "expected a list");
  for (const json& e : list) {
    const ExpectationResult r = Decode<ExpectationResult>(e, path.string());
    (e.is_object() && e.value("kind", "expect") == "goal" ? d->goals : d->expectations).push_back(r);
  }
}

// timing.json: {seconds_per_step: {stage: s}, steps, resumed_steps, wall_seconds}.
ReportTiming ReadTiming(const fs::path& path) {
  const std::string file = path.string();
  const json j = common::ReadJsonFile(file);
  ReportTiming t;
  const json& stages = common::JsonAt(j, "seconds_per_step", file);
  if (!stages.is_object()) throw common::InputError(file, "seconds_per_step", stages.dump(), "expected an object");
  for (auto it = stages.begin(); it != stages.end(); ++it) {
    t.seconds_per_step.emplace_back(it.key(), common::JsonNumber(stages, it.key(), file, "seconds_per_step."));
  }
  t.steps = common::JsonInt(j, "steps", file);
  t.resumed_steps = common::JsonInt(j, "resumed_steps", file);
  t.wall_seconds = common::JsonNumber(j, "wall_seconds", file);
  return t;
}

// The ridges of a fingerprint as the page shows them: the configured ones in order (those
// not extracted with a null description), then any others it holds.
ReportFingerprint DescribeFingerprint(int step, const splintr::Fingerprint& fp, const splintr::Config& config) {
  ReportFingerprint out;
  out.step = step;
  auto add = [&](const std::string& name, const splintr::RidgeData* data) {
    ReportRidge r;
    r.name = name;
    if (data) {
      r.count = data->FeatureCount();
      data->Describe(&r.description);
    }
    out.ridges.push_back(std::move(r));
  };
  std::set<std::string> shown;
  for (const splintr::RidgeSlot& slot : config.ridges) {
    if (!slot.enabled) continue;
    shown.insert(slot.name);
    add(slot.name, fp.Find(slot.name));
  }
  for (const auto& [name, data] : fp.ridges) {
    if (!shown.count(name)) add(name, data.get());
  }
  return out;
}

}  // namespace
}  // namespace internal

void AddMapFromStore(const std::string& map_db, const splintr::Config& config, ReportData* d) {
  splintr::slam::MapStore store(map_db, splintr::slam::MapStore::Mode::kReadOnly, config);
  const splintr::slam::SlamState state = store.Load();
  for (const splintr::slam::MapNode& n : state.map.nodes()) {
    ReportNode node{n.id, n.created_step, n.absorbed_steps, {}};
    for (size_t k = 0; k < n.fingerprints.size(); ++k) {
      const int step = k < n.fingerprint_steps.size() ? n.fingerprint_steps[k] : n.created_step;
      node.fingerprints.push_back(internal::DescribeFingerprint(step, n.fingerprints[k], config));
    }
    d->nodes.push_back(std::move(node));
  }
  for (const splintr::slam::MapEdge& e : state.map.edges()) {
    d->edges.push_back({e.from, e.to, e.step, splintr::slam::EdgeKindName(e.kind)});
  }
  d->map_source = "map.db";
}

namespace internal {
namespace {

// The map's structure from the events (nodes created, visits, edges added), without
// fingerprints.
void ReadMapEvents(const std::string& file, const std::vector<json>& events, ReportData* d) {
  for (const json& e : events) {
    const int step = common::JsonInt(e, "step", file);
    for (const json& c : e.value("created", json::array())) {
      if (!c.is_number_integer() || c.get<int>() != static_cast<int>(d->nodes.size())) {
        throw common::InputError(file, "created", c.dump(), "expected node ids in order");
      }
      d->nodes.push_back({c.get<int>(), step, {}, {}});
    }
    const auto decision = splintr::slam::DecisionFromName(e.value("decision", ""));
    const int node = e.contains("node") && e["node"].is_number_integer() ? e["node"].get<int>() : -1;
    if (decision && splintr::slam::MovesToExistingNode(*decision) && node >= 0 &&
        node < static_cast<int>(d->nodes.size())) {
      d->nodes[node].absorbed_steps.push_back(step);
    }
    for (const json& ed : e.value("edges", json::array())) {
      d->edges.push_back({common::JsonInt(ed, "from", file, "edges."), common::JsonInt(ed, "to", file, "edges."), step,
                          ed.value("kind", "travel")});
    }
  }
  d->map_source = "events.jsonl";
}

// Width of one view's thumbnail, px: 200 up to 100 frames, then shrinking to 96 (the page
// stays a few MB).
int ThumbnailWidth(size_t frames) {
  if (frames <= 100) return 200;
  return std::max(96, static_cast<int>(200 * std::sqrt(100.0 / static_cast<double>(frames))) / 8 * 8);
}

// ---------------------------------------------------------------------------------------
// The page: the template with its three slots filled.

// The JSON for a <script type="application/json"> element: every '<' (only ever inside a
// string) as \u003c, so "</script>" or "<!--" in a name cannot end or change the element.
std::string ScriptSafeJson(const json& j) {
  const std::string text = j.dump(-1, ' ', false, json::error_handler_t::replace);
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (c == '<') {
      out += "\\u003c";
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace
}  // namespace internal

std::string FrameDataUri(const cv::Mat& bgr, int width) {
  if (bgr.empty() || width <= 0) return "";
  cv::Mat small;
  const int height = std::max(1, static_cast<int>(std::lround(static_cast<double>(bgr.rows) * width / bgr.cols)));
  cv::resize(bgr, small, cv::Size(width, height), 0, 0, cv::INTER_AREA);
  std::vector<uchar> jpeg;
  if (!cv::imencode(".jpg", small, jpeg, {cv::IMWRITE_JPEG_QUALITY, 80})) return "";
  return "data:image/jpeg;base64," + internal::Base64(jpeg);
}

// ---- JSON of the report's data ----------------------------------------------------------

void to_json(nlohmann::json& j, const FloorPlan::Segment& s) { j = {s.x0, s.y0, s.x1, s.y1}; }
void to_json(nlohmann::json& j, const FloorPlan::Triangle& t) { j = {t.x0, t.y0, t.x1, t.y1, t.x2, t.y2}; }
void to_json(nlohmann::json& j, const FloorPlan::Place& p) {
  j = {{"id", p.id}, {"x", p.x}, {"y", p.y}, {"corridor", p.corridor}};
}
void to_json(nlohmann::json& j, const FloorPlan::Prop& p) {
  j = {{"name", p.name}, {"kind", p.kind}, {"text", p.text}, {"x", p.x}, {"y", p.y}};
}
void to_json(nlohmann::json& j, const FloorPlan::Point& p) { j = {p.x, p.y}; }
void to_json(nlohmann::json& j, const FloorPlan& p) {
  j = {{"world", p.world}, {"walls", p.walls}, {"doors", p.doors}, {"floor", p.floor}, {"places", p.places},
       {"place_edges", p.place_edges}, {"props", p.props}};
  if (!p.trajectory.empty()) j["trajectory"] = p.trajectory;  // a simulated world's page stays as it was
}
void to_json(nlohmann::json& j, const ReportMethod& m) { j = {{"name", m.name}, {"score", m.score}}; }
void to_json(nlohmann::json& j, const ReportRidge& r) {
  j = {{"name", r.name}, {"count", r.count}, {"description", r.description}};
}
void to_json(nlohmann::json& j, const ReportFingerprint& f) { j = {{"step", f.step}, {"ridges", f.ridges}}; }
void to_json(nlohmann::json& j, const ReportNode& n) {
  j = {{"id", n.id}, {"created_step", n.created_step}, {"absorbed_steps", n.absorbed_steps},
       {"fingerprints", n.fingerprints}};
}
void to_json(nlohmann::json& j, const ReportEdge& e) {
  j = {{"from", e.from}, {"to", e.to}, {"step", e.step}, {"kind", e.kind}};
}
void to_json(nlohmann::json& j, const ReportFrame& f) { j = {{"view", f.view}, {"image", f.image}}; }
void to_json(nlohmann::json& j, const ReportStep& s) {
  j = {{"step", s.step}, {"event", s.event}, {"frames", s.frames}};
}
void to_json(nlohmann::json& j, const ReportTiming& t) {
  j = {{"seconds_per_step", t.seconds_per_step}, {"steps", t.steps}, {"resumed_steps", t.resumed_steps},
       {"wall_seconds", t.wall_seconds}};
}
void to_json(nlohmann::json& j, const ReportData& d) {
  j = {{"scenario_name", d.scenario_name}, {"scenario_yaml", d.scenario_yaml}, {"plan", d.plan},
       {"methods", d.methods}, {"truth", d.truth}, {"scored_nodes", d.scored_nodes},
       {"map_source", d.map_source}, {"nodes", d.nodes}, {"edges", d.edges}, {"steps", d.steps},
       {"expectations", d.expectations}, {"goals", d.goals},
       {"timing", d.timing ? nlohmann::json(*d.timing) : nlohmann::json(nullptr)}, {"contact_sheet", d.contact_sheet}, {"notes", d.notes}};
}

// ---- Gathering a run's files ------------------------------------------------------------

std::vector<ReportStep> ReportStepsOf(const std::vector<nlohmann::json>& events, const std::string& events_file,
                                      const std::vector<StepTruth>& truth,
                                      const std::map<int, ReportFrameFiles>& frames) {
  size_t frame_count = 0;
  for (const auto& [step, list] : frames) frame_count += list.size();
  const int thumb_w = internal::ThumbnailWidth(frame_count);
  std::map<int, ReportStep> steps;
  for (const nlohmann::json& e : events) {
    const int step = common::JsonInt(e, "step", events_file);
    steps[step].step = step;
    steps[step].event = e;
  }
  for (const StepTruth& t : truth) steps[t.step].step = t.step;
  for (const auto& [step, list] : frames) {
    steps[step].step = step;
    for (const auto& [view, path] : list) {
      const std::string uri = FrameDataUri(cv::imread(path, cv::IMREAD_COLOR), thumb_w);
      if (!uri.empty()) steps[step].frames.push_back({view, uri});
    }
  }
  std::vector<ReportStep> out;
  for (auto& [step, s] : steps) out.push_back(std::move(s));
  return out;
}

ReportData GatherReport(const std::string& run_dir, const FloorPlan& plan) {
  using namespace internal;
  const fs::path dir(run_dir);
  ReportData d;
  d.plan = plan;

  // The scores: SPLINTR's (the thesis profile), each other profile's, then each baseline's
  // (by name).
  d.methods.push_back({"SPLINTR", ReadJsonAs<Score>(dir / "score.json")});
  std::error_code ec;
  for (const char* kind : {"profiles", "baselines"}) {
    if (!fs::is_directory(dir / kind, ec)) continue;
    std::vector<fs::path> names;
    for (const fs::directory_entry& e : fs::directory_iterator(dir / kind, ec)) {
      if (e.is_directory() && Exists(e.path() / "score.json")) names.push_back(e.path());
    }
    std::sort(names.begin(), names.end());
    const std::string prefix = std::string(kind) == "profiles" ? "SPLINTR " : "";
    for (const fs::path& b : names) d.methods.push_back({prefix + b.filename().string(), ReadJsonAs<Score>(b / "score.json")});
  }
  if (Exists(dir / "score_nodes.json")) {
    d.scored_nodes = ReadJsonAs<std::vector<ScoredNode>>(dir / "score_nodes.json");
  } else {
    d.notes.push_back("score_nodes.json is missing: no per-node places or visit distances.");
  }

  // Ground truth and events, by step.
  const std::string truth_file = (dir / "truth.jsonl").string();
  std::map<int, StepTruth> truth;
  for (const json& j : common::ReadJsonLines(truth_file)) {
    const StepTruth t = Decode<StepTruth>(j, truth_file);
    truth[t.step] = t;
  }
  for (const auto& [step, t] : truth) d.truth.push_back(t);
  if (truth.empty()) d.notes.push_back("truth.jsonl is missing or empty: nodes cannot be placed at their ground-truth poses.");
  const std::string events_file = (dir / "events.jsonl").string();
  const std::vector<json> events = common::ReadJsonLines(events_file);
  if (!Exists(events_file)) d.notes.push_back("events.jsonl is missing: no per-step similarities.");

  // The scenario: its name, views and the SPLINTR configuration that decodes map.db.
  d.scenario_name = dir.filename().string();
  std::vector<std::string> views = {"left", "right"};
  splintr::slam::SlamConfig config{splintr::Config::Defaults(), {}};
  if (Exists(dir / "scenario.yaml")) {
    const std::string path = (dir / "scenario.yaml").string();
    d.scenario_yaml = common::ReadFile(path);
    const YAML::Node root = common::ReadYamlFile(path);
    try {
      if (root["name"]) d.scenario_name = root["name"].as<std::string>();
      if (root["views"]) views = root["views"].as<std::vector<std::string>>();
    } catch (const YAML::Exception& e) {
      throw common::InputError(path, "name/views", "", std::string("bad value: ") + e.what());
    }
    config = splintr::slam::SlamConfig::FromYaml(root["splintr"], path);
  } else {
    d.notes.push_back("scenario.yaml is missing: map.db decoded with the default configuration.");
  }

  // The map.
  if (Exists(dir / "map.db")) {
    AddMapFromStore((dir / "map.db").string(), config.core, &d);
  } else if (!events.empty()) {
    ReadMapEvents(events_file, events, &d);
    d.notes.push_back("map.db is missing: the map's structure comes from events.jsonl, without fingerprints.");
  } else {
    d.notes.push_back("map.db and events.jsonl are missing: no map to draw.");
  }
  if (!d.map_source.empty() && static_cast<int>(d.nodes.size()) != d.methods[0].score.nodes) {
    d.notes.push_back("The map (" + d.map_source + ") has " + std::to_string(d.nodes.size()) +
                      " nodes but score.json says " + std::to_string(d.methods[0].score.nodes) + ".");
  }

  // Steps: every step with an event, a ground truth or frames.
  std::map<int, ReportFrameFiles> frames;
  for (const auto& [step, list] : ListFrames(dir, views)) {
    for (const auto& [view, path] : list) frames[step].emplace_back(view, path.string());
  }
  if (frames.empty()) d.notes.push_back("No frames were recorded (frames/ is missing or empty).");
  d.steps = ReportStepsOf(events, events_file, d.truth, frames);

  // Expectations, goals and timing.
  if (Exists(dir / "expectations.json")) ReadExpectations(dir / "expectations.json", &d);
  if (Exists(dir / "timing.json")) d.timing = ReadTiming(dir / "timing.json");
  // The route's contact sheet, as the runner wrote it.
  if (Exists(dir / "contact_sheet.jpg")) {
    const std::string jpeg = common::ReadFile((dir / "contact_sheet.jpg").string());
    d.contact_sheet = "data:image/jpeg;base64," + internal::Base64(std::vector<uchar>(jpeg.begin(), jpeg.end()));
  }
  return d;
}

// ---- Rendering --------------------------------------------------------------------------

std::string RenderReportHtml(const ReportData& data) {
  // The template's slots, each exactly once (tests/testbed/report_test.cpp checks the files).
  const std::string_view page = internal::ReportHtml();
  const std::pair<std::string_view, std::string> slots[] = {
      {"@@REPORT_CSS@@", std::string(internal::ReportCss())},
      {"@@REPORT_JS@@", std::string(internal::ReportJs())},
      {"@@REPORT_DATA@@", internal::ScriptSafeJson(data)},
  };
  std::string out;
  size_t from = 0;
  while (true) {
    // The next slot in the template (the inserted text is never searched).
    size_t at = std::string_view::npos;
    const std::string* fill = nullptr;
    size_t length = 0;
    for (const auto& [marker, text] : slots) {
      const size_t p = page.find(marker, from);
      if (p < at) {
        at = p;
        fill = &text;
        length = marker.size();
      }
    }
    if (!fill) break;
    out.append(page.substr(from, at - from));
    out += *fill;
    from = at + length;
  }
  out.append(page.substr(from));
  return out;
}

void RenderReport(const ReportData& data, const std::string& path) {
  common::WriteFileAtomic(path, RenderReportHtml(data));
}

}  // namespace testbed
