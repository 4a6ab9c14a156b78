#include "testbed/scenario.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <tuple>

#include <yaml-cpp/yaml.h>

#include "common/errors.h"
#include "common/format.h"
#include "common/options.h"

namespace testbed {
namespace {

using common::YamlWhere;

// Pose bounds of a start, kidnap or prop move: 10 km (far beyond any building; a world's
// plan extent is limited to 1 km) and 100 rad (any heading, written unwrapped).
constexpr double kMaxPoseXY = 1e4;   // m
constexpr double kMaxPoseYaw = 100;  // rad

std::string Scalar(const YAML::Node& n) { return n.IsScalar() ? n.Scalar() : std::string("<") + (n.IsMap() ? "map" : "list") + ">"; }

double Number(const YAML::Node& n, const std::string& file, const std::string& key) {
  try {
    if (!n.IsScalar()) throw YAML::Exception(n.Mark(), "not a number");
    return n.as<double>();
  } catch (const YAML::Exception&) {
    throw common::InputError(common::YamlWhere(file, n), key, Scalar(n), "must be a number");
  }
}

int Integer(const YAML::Node& n, const std::string& file, const std::string& key) {
  try {
    if (!n.IsScalar()) throw YAML::Exception(n.Mark(), "not an integer");
    return n.as<int>();
  } catch (const YAML::Exception&) {
    throw common::InputError(common::YamlWhere(file, n), key, Scalar(n), "must be an integer");
  }
}

std::string Text(const YAML::Node& n, const std::string& file, const std::string& key) {
  if (!n.IsScalar()) throw common::InputError(common::YamlWhere(file, n), key, Scalar(n), "must be a string");
  return n.Scalar();
}


Pose2D PoseOf(const YAML::Node& n, const std::string& file, const std::string& key) {
  common::CheckYamlKeys(n, file, key, {"x", "y", "yaw"});
  if (!n["x"] || !n["y"]) throw common::InputError(common::YamlWhere(file, n), key, "", "needs x and y (metres, W)");
  Pose2D p;
  p.x = Number(n["x"], file, key + ".x");
  p.y = Number(n["y"], file, key + ".y");
  if (n["yaw"]) p.yaw = Number(n["yaw"], file, key + ".yaw");
  // Each coordinate finite and in range (a NaN fails every comparison, so test for "inside").
  for (const auto& [k, value, limit] : {std::tuple{"x", p.x, kMaxPoseXY}, {"y", p.y, kMaxPoseXY}, {"yaw", p.yaw, kMaxPoseYaw}}) {
    if (!(std::abs(value) <= limit)) {
      throw common::InputError(common::YamlWhere(file, n[k]), key + "." + k, Scalar(n[k]),
                               "must be finite, |x|, |y| <= 1e4 m and |yaw| <= 100 rad");
    }
  }
  return p;
}

std::string PoseYaml(const Pose2D& p) {
  return "{x: " + common::FormatShortest(p.x) + ", y: " + common::FormatShortest(p.y) +
         ", yaw: " + common::FormatShortest(p.yaw) + "}";
}

ScenarioEvent EventOf(const YAML::Node& n, const std::string& file, int index) {
  const std::string key = "events[" + std::to_string(index) + "]";
  common::CheckYamlKeys(n, file, key, {"step", "kidnap", "light", "door", "state", "prop", "remove", "move"});
  ScenarioEvent e;
  e.line = n.Mark().line + 1;
  if (!n["step"]) throw common::InputError(YamlWhere(file, n), key + ".step", "", "every event needs a step");
  e.step = Integer(n["step"], file, key + ".step");
  if (e.step < 0) throw common::InputError(YamlWhere(file, n["step"]), key + ".step", std::to_string(e.step), "must be >= 0");
  const int kinds = (n["kidnap"] ? 1 : 0) + (n["light"] ? 1 : 0) + (n["door"] ? 1 : 0) + (n["prop"] ? 1 : 0);
  if (kinds != 1) {
    throw common::InputError(YamlWhere(file, n), key, "", "needs exactly one of kidnap, light, door, prop");
  }
  auto only_with = [&](const char* k, bool allowed) {
    if (n[k] && !allowed) throw common::InputError(YamlWhere(file, n[k]), key + "." + k, Scalar(n[k]), "not allowed here");
  };
  only_with("state", static_cast<bool>(n["door"]));
  only_with("remove", static_cast<bool>(n["prop"]));
  only_with("move", static_cast<bool>(n["prop"]));
  if (n["kidnap"]) {
    e.action = KidnapEvent{PoseOf(n["kidnap"], file, key + ".kidnap")};
  } else if (n["light"]) {
    const double level = Number(n["light"], file, key + ".light");
    if (!(level >= 0 && level <= 4)) {
      throw common::InputError(YamlWhere(file, n["light"]), key + ".light", Scalar(n["light"]), "must be in [0, 4]");
    }
    e.action = LightEvent{level};
  } else if (n["door"]) {
    DoorEvent door{Text(n["door"], file, key + ".door")};
    if (!n["state"]) throw common::InputError(YamlWhere(file, n), key + ".state", "", "a door event needs a state");
    const std::string state = Text(n["state"], file, key + ".state");
    const std::optional<sim::DoorState> parsed = sim::DoorStateFromName(state);
    if (!parsed) {
      throw common::InputError(YamlWhere(file, n["state"]), key + ".state", state, "must be closed, ajar or open");
    }
    door.state = *parsed;
    e.action = door;
  } else {
    const std::string prop = Text(n["prop"], file, key + ".prop");
    const bool remove = n["remove"] && n["remove"].IsScalar() && n["remove"].Scalar() == "true";
    if (n["remove"] && !remove) {
      throw common::InputError(YamlWhere(file, n["remove"]), key + ".remove", Scalar(n["remove"]), "write remove: true");
    }
    if (remove == static_cast<bool>(n["move"])) {
      throw common::InputError(YamlWhere(file, n), key, prop, "a prop event needs either remove: true or move: {x, y, yaw}");
    }
    if (remove) {
      e.action = PropRemoveEvent{prop};
    } else {
      e.action = PropMoveEvent{prop, PoseOf(n["move"], file, key + ".move")};
    }
  }
  return e;
}

// One event as a flow mapping ("{step: 3, kidnap: {...}}").
std::string EventYaml(const ScenarioEvent& e) {
  struct Text {
    std::string operator()(const KidnapEvent& k) const { return "kidnap: " + PoseYaml(k.pose); }
    std::string operator()(const LightEvent& l) const { return "light: " + common::FormatShortest(l.level); }
    std::string operator()(const DoorEvent& d) const {
      return "door: " + common::Quoted(d.door) + ", state: " + sim::ToString(d.state);
    }
    std::string operator()(const PropRemoveEvent& p) const { return "prop: " + common::Quoted(p.prop) + ", remove: true"; }
    std::string operator()(const PropMoveEvent& p) const {
      return "prop: " + common::Quoted(p.prop) + ", move: " + PoseYaml(p.pose);
    }
  };
  return "{step: " + std::to_string(e.step) + ", " + std::visit(Text{}, e.action) + "}";
}


// Applies "a.b.c=value" to the document (value parsed as YAML).
void ApplySet(YAML::Node root, const std::string& set) {
  const size_t eq = set.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw common::InputError("--set", "", set, "expected dotted.key=value");
  }
  const std::string key = set.substr(0, eq), text = set.substr(eq + 1);
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw common::InputError("--set", key, text, "malformed YAML value: " + e.msg);
  }
  std::vector<std::string> parts;
  size_t start = 0;
  while (true) {
    const size_t dot = key.find('.', start);
    parts.push_back(key.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  YAML::Node node = root;
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    if (parts[i].empty()) throw common::InputError("--set", key, text, "empty key part");
    if (node[parts[i]] && !node[parts[i]].IsMap()) {
      throw common::InputError("--set", key, text, "'" + parts[i] + "' is not a section");
    }
    if (!node[parts[i]]) node[parts[i]] = YAML::Node(YAML::NodeType::Map);
    YAML::Node next = node[parts[i]];
    node.reset(next);
  }
  node[parts.back()] = value;
}

}  // namespace

void ExploreSettings::Visit(common::OptionsVisitor& v) {
  v.Field("steps", &steps, "capture stops of exploration (the step budget); 0 = follow the route, [0, 100000]");
  v.Field("step_m", &step_m, "odometry distance between stops, m, (0.05, 20] (thesis 5.2.6: about 1 m)");
  v.Field("timeout_s", &timeout_s, "simulated seconds allowed per step, (0, 3600]");
  v.Section("controller", "the depth-seeking controller (sim/robot_create/explore.h)",
            [this](common::OptionsVisitor& s) { controller.Visit(s); });
}

std::string ExploreSettings::Validate() const {
  std::string e = common::CheckRange("steps", steps, 0, 100000);
  if (e.empty()) e = common::CheckRange("step_m", step_m, 0.05, 20);
  if (e.empty()) e = common::CheckRange("timeout_s", timeout_s, 1e-3, 3600);
  if (e.empty()) e = common::Prefixed("controller", controller.Validate());
  return e;
}

std::string ProfileFile(const std::string& name, const std::string& scenario_dir, const std::string& where) {
  namespace fs = std::filesystem;
  if (name == "thesis") return "";
  std::error_code ec;
  const bool is_path = ProfileLabel(name) != name;
  const fs::path p = is_path ? (fs::path(name).is_absolute() ? fs::path(name) : fs::path(scenario_dir) / name)
                             : fs::path(SPLINTR_SOURCE_DIR) / "assets" / "profiles" / (name + ".yaml");
  if (!fs::is_regular_file(p, ec)) {
    throw common::InputError(where, "profiles", name, "no such profile (" + p.lexically_normal().string() + ")");
  }
  return p.lexically_normal().string();
}

std::string ProfileLabel(const std::string& entry) {
  const bool is_path = entry.find('/') != std::string::npos ||
                       (entry.size() > 5 && entry.compare(entry.size() - 5, 5, ".yaml") == 0);
  return is_path ? std::filesystem::path(entry).stem().string() : entry;
}

namespace {

// A profile's overlay with its `base:` chain resolved: the base profile's overlay (a name in
// assets/profiles/ or a path relative to this file), then this file's keys over it. A chain
// longer than kMaxDepth (or a cycle) is bad input.
YAML::Node ResolvedOverlay(const std::string& file, int depth = 0) {
  constexpr int kMaxDepth = 8;
  const YAML::Node overlay = common::ReadYamlFile(file);
  if (!overlay || overlay.IsNull()) return YAML::Node(YAML::NodeType::Map);
  if (!overlay.IsMap()) throw common::InputError(file, "", "", "a profile is a YAML mapping of splintr options");
  YAML::Node own = YAML::Clone(overlay);
  own.remove("base");
  splintr::slam::SlamConfig::FromYaml(own, file);  // its own keys checked, with their lines
  // A weights file is relative to the profile naming it, wherever the overlay ends up.
  if (own["compare"] && own["compare"]["weights_file"] && own["compare"]["weights_file"].IsScalar()) {
    own["compare"]["weights_file"] = common::ResolveBeside(file, own["compare"]["weights_file"].as<std::string>());
  }
  // So is a vocabulary (slam.index.vocabulary).
  if (own["slam"] && own["slam"]["index"] && own["slam"]["index"]["vocabulary"] &&
      own["slam"]["index"]["vocabulary"].IsScalar() && !own["slam"]["index"]["vocabulary"].as<std::string>().empty()) {
    own["slam"]["index"]["vocabulary"] =
        common::ResolveBeside(file, own["slam"]["index"]["vocabulary"].as<std::string>());
  }
  if (!overlay["base"]) return own;
  const YAML::Node b = overlay["base"];
  if (!b.IsScalar() || b.as<std::string>() == "thesis") {
    if (b.IsScalar()) return own;
    throw common::InputError(file, "base", "", "the base profile is a name or a YAML path");
  }
  if (depth >= kMaxDepth) {
    throw common::InputError(file, "base", b.as<std::string>(), "profiles based on each other more than 8 deep (a cycle?)");
  }
  const std::string base_file =
      ProfileFile(b.as<std::string>(), std::filesystem::path(file).parent_path().string(), file);
  YAML::Node merged = ResolvedOverlay(base_file, depth + 1);
  common::MergeYaml(merged, own);
  return merged;
}

}  // namespace

splintr::slam::SlamConfig ProfileConfig(const Scenario& s, size_t index) {
  const std::string& file = index < s.profile_files.size() ? s.profile_files[index] : std::string();
  if (file.empty()) return splintr::slam::SlamConfig::FromYaml(YAML::Load(s.splintr.ToYaml()), s.source);
  YAML::Node root = YAML::Load(s.splintr.ToYaml());
  common::MergeYaml(root, ResolvedOverlay(file));
  return splintr::slam::SlamConfig::FromYaml(root, file);
}

const std::vector<std::string>& BaselineNames() {
  static const std::vector<std::string> names = {"keypoint_only", "keypoint_count", "colour_only", "bow"};
  return names;
}

void Scenario::Visit(common::OptionsVisitor& v) {
  v.Field("name", &name, "scenario name");
  v.Field("seed", &seed, "seed of every random draw, >= 0");
  v.Field("world", &world, "world name (assets/hallways/NAME) or directory");
  v.Field("route", &route, "route YAML, relative to this file (not needed when exploring)");
  v.Section("explore", "exploration toward depth instead of the route (on when steps > 0)",
            [this](common::OptionsVisitor& s) { explore.Visit(s); });
  v.Field("max_stops", &max_stops, "stop after this many capture stops, 0 = the whole route");
  v.Field("views", &views, "views fused left to right: front, left, back, right (thesis 4.2.1: left, right)");
  v.Field("frames", &frames, "write each step's views into frames/");
  v.Field("export_frames", &export_frames,
          "with frames: also each view's 1600x1200 companion (_hi.png, when sim.webcam.color.high_res) and "
          "depth image (_depth.png, 16-bit mm, the depth camera's own) into frames/, for splintr-sim export");
  v.Field("light_level", &light_level, "light level at the start, [0, 4] (1 = as built)");
  v.Section("sim", "the simulated robot and its sensors: the schema of splintr-sim drive --config "
                   "(splintr-sim config --dump); sim.webcam.color.high_res also gives the ridges the "
                   "1600x1200 companions",
            [this](common::OptionsVisitor& s) { sim.Visit(s); });
  v.Section("score", "ground-truth scoring", [this](common::OptionsVisitor& s) { score.Visit(s); });
  v.Field("profiles", &profiles, "SPLINTR profiles on the same fingerprints: thesis first, then "
                                 "assets/profiles/NAME.yaml overlays (or YAML paths)");
  common::VisitList(v, "expect", &expect, "expectations per profile; a failed one makes the run exit 1");
  common::VisitList(v, "goals", &goals, "targets per profile (same keys as expect); reported, never fail the run");
  v.Field("baselines", &baselines, "baselines run on the same steps: keypoint_only, keypoint_count, colour_only, bow");
}

std::string Scenario::Validate() const {
  if (seed < 0) return common::CheckMin("seed", seed, 0);
  if (max_stops < 0) return common::CheckMin("max_stops", max_stops, 0);
  if (explore.steps == 0 && route.empty()) return "route: a route file is required (or explore.steps > 0)";
  if (explore.steps > 0 && !start) return "start: exploration needs a start pose";
  if (views.empty()) return "views: at least one view";
  for (const std::string& view : views) {
    if (view != "front" && view != "left" && view != "back" && view != "right") {
      return "views: '" + view + "' is not one of front, left, back, right";
    }
  }
  for (const std::string& b : baselines) {
    const auto& names = BaselineNames();
    if (std::find(names.begin(), names.end(), b) == names.end()) {
      return "baselines: '" + b + "' is not one of keypoint_only, keypoint_count, colour_only, bow";
    }
  }
  if (profiles.empty() || profiles.front() != "thesis") {
    return "profiles = [" + (profiles.empty() ? std::string() : profiles.front()) +
           ", ...]: the first profile is thesis (its map is the run's main one)";
  }
  for (size_t i = 0; i < profiles.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      if (ProfileLabel(profiles[i]) == ProfileLabel(profiles[j])) {
        return "profiles = " + profiles[i] + ": named twice (as " + ProfileLabel(profiles[i]) + ")";
      }
    }
  }
  for (const auto* list : {&expect, &goals}) {
    const std::string section = list == &expect ? "expect" : "goals";
    for (size_t i = 0; i < list->size(); ++i) {
      const Expectations& x = (*list)[i];
      const std::string item = section + "[" + std::to_string(i) + "]";
      if (std::find(profiles.begin(), profiles.end(), x.profile) == profiles.end()) {
        return item + ".profile = " + x.profile + ": not one of the scenario's profiles";
      }
      if (x.min_recall_at_100p_over_keypoint_only >= 0 &&
          std::find(baselines.begin(), baselines.end(), "keypoint_only") == baselines.end()) {
        return item + ".min_recall_at_100p_over_keypoint_only = " +
               common::FormatShortest(x.min_recall_at_100p_over_keypoint_only) + ": needs keypoint_only in baselines";
      }
      const std::string e = common::Prefixed(item, x.Validate());
      if (!e.empty()) return e;
    }
  }
  return common::FirstError({common::CheckRange("light_level", light_level, 0, 4),
                             common::Prefixed("explore", explore.Validate()), common::Prefixed("sim", sim.Validate()),
                             common::Prefixed("score", score.Validate())});
}

std::string Scenario::ToYaml() const {
  // The dump visitor only reads the members (Visit is non-const because loading writes them).
  Scenario* self = const_cast<Scenario*>(this);
  std::string out = common::DumpYaml([self](common::OptionsVisitor& v) { self->Visit(v); });
  if (start) out += "start: " + PoseYaml(*start) + "  # X_WR at the start (overrides the route's)\n";
  out += events.empty() ? "events: []  # before the stop of each step\n" : "events:  # before the stop of each step\n";
  for (const ScenarioEvent& e : events) out += "  - " + EventYaml(e) + "\n";
  std::string nested;
  const std::string core = splintr.ToYaml();
  // The splintr section, indented under its key.
  size_t pos = 0;
  while (pos < core.size()) {
    const size_t end = core.find('\n', pos);
    nested += "  " + core.substr(pos, end - pos) + "\n";
    if (end == std::string::npos) break;
    pos = end + 1;
  }
  return out + "splintr:  # SPLINTR core and SLAM options (see splintr config --dump)\n" + nested;
}

Scenario LoadScenario(const std::string& path, const std::vector<std::string>& sets) {
  YAML::Node root = common::ReadYamlFile(path);
  if (!root.IsMap()) throw common::InputError(path, "", "", "a scenario is a YAML mapping");
  for (const std::string& set : sets) ApplySet(root, set);
  // `expect` and `goals` as one mapping are the thesis profile's: a list of one.
  for (const char* key : {"expect", "goals"}) {
    if (root[key] && root[key].IsMap()) {
      const YAML::Node mapping = root[key];  // keeps its data (and lines) once unlinked
      root.remove(key);
      YAML::Node list(YAML::NodeType::Sequence);
      list.push_back(mapping);
      root[key] = list;
    }
  }
  Scenario s;
  s.source = path;
  s.name = std::filesystem::path(path).stem().string();
  // `start`, `events` and `splintr` are parsed here; every other key is a scenario member.
  common::YamlLines lines;
  common::ApplyYaml(root, path, "", [&s](common::OptionsVisitor& v) { s.Visit(v); }, {"splintr", "start", "events"},
                    &lines);
  if (root["start"]) s.start = PoseOf(root["start"], path, "start");
  if (root["events"]) {
    const YAML::Node events = root["events"];
    if (!events.IsSequence()) throw common::InputError(common::YamlWhere(path, events), "events", Scalar(events), "must be a list");
    for (size_t i = 0; i < events.size(); ++i) s.events.push_back(EventOf(events[i], path, static_cast<int>(i)));
    std::stable_sort(s.events.begin(), s.events.end(),
                     [](const ScenarioEvent& a, const ScenarioEvent& b) { return a.step < b.step; });
  }
  common::ThrowIfInvalid(s.Validate(), path, "", &lines);
  s.splintr = splintr::slam::SlamConfig::FromYaml(root["splintr"] ? root["splintr"] : YAML::Node(), path);
  // Paths relative to the scenario file; each profile's overlay found now (bad input at once).
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  for (const std::string& p : s.profiles) s.profile_files.push_back(ProfileFile(p, base.string(), path));
  for (size_t i = 1; i < s.profiles.size(); ++i) ProfileConfig(s, i);
  if (!s.route.empty() && !std::filesystem::path(s.route).is_absolute()) {
    s.route = (base / s.route).lexically_normal().string();
  }
  return s;
}

}  // namespace testbed
