#include "testbed/scenario.h"

#include <filesystem>

#include <yaml-cpp/yaml.h>

#include "splintr/errors.h"

namespace testbed {

void ScoreOptions::Visit(splintr::OptionsVisitor& v) {
  v.Field("tolerance_m", &tolerance_m, "a match is correct within this ground-truth distance, m, (0, 20]");
  v.Field("exclude_recent_steps", &exclude_recent_steps,
          "threshold sweep: nodes created in the last N steps are temporal neighbours, left out, [0, 1000]");
}

std::string ScoreOptions::Validate() const {
  const std::string t = splintr::CheckRange("tolerance_m", tolerance_m, 1e-6, 20);
  return t.empty() ? splintr::CheckRange("exclude_recent_steps", exclude_recent_steps, 0, 1000) : t;
}

void Scenario::Visit(splintr::OptionsVisitor& v) {
  v.Field("name", &name, "scenario name");
  v.Field("seed", &seed, "seed of every random draw, >= 0");
  v.Field("world", &world, "world name (assets/hallways/NAME) or directory");
  v.Field("route", &route, "route YAML, relative to this file");
  v.Field("max_stops", &max_stops, "stop after this many capture stops, 0 = the whole route");
  v.Field("views", &views, "views fused left to right: front, left, back, right (thesis 4.2.1: left, right)");
  v.Field("high_resolution", &high_resolution, "give the ridges the 1600x1200 companions");
  v.Section("score", "ground-truth scoring", [this](splintr::OptionsVisitor& s) { score.Visit(s); });
}

std::string Scenario::Validate() const {
  if (seed < 0) return splintr::CheckMin("seed", seed, 0);
  if (max_stops < 0) return splintr::CheckMin("max_stops", max_stops, 0);
  if (route.empty()) return "route: a route file is required";
  if (views.empty()) return "views: at least one view";
  for (const std::string& view : views) {
    if (view != "front" && view != "left" && view != "back" && view != "right") {
      return "views: '" + view + "' is not one of front, left, back, right";
    }
  }
  const std::string s = score.Validate();
  return s.empty() ? "" : "score." + s;
}

std::string Scenario::ToYaml() const {
  // The dump visitor only reads the members (Visit is non-const because loading writes them).
  Scenario* self = const_cast<Scenario*>(this);
  const std::string body = splintr::DumpYaml([self](splintr::OptionsVisitor& v) { self->Visit(v); });
  std::string nested;
  const std::string core = splintr.ToYaml();
  // The splintr section, indented under its key.
  size_t start = 0;
  while (start < core.size()) {
    const size_t end = core.find('\n', start);
    nested += "  " + core.substr(start, end - start) + "\n";
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return body + "splintr:  # SPLINTR core and SLAM options (see splintr config --dump)\n" + nested;
}

Scenario LoadScenario(const std::string& path) {
  const YAML::Node root = splintr::ReadYamlFile(path);
  if (!root.IsMap()) throw splintr::InputError(path, "", "", "a scenario is a YAML mapping");
  Scenario s;
  s.source = path;
  s.name = std::filesystem::path(path).stem().string();
  // Every key but `splintr` is a scenario member; `splintr` is the core's configuration.
  splintr::ApplyYaml(root, path, "", [&s](splintr::OptionsVisitor& v) { s.Visit(v); }, {"splintr"});
  splintr::ThrowIfInvalid(s.Validate(), path, "");
  s.splintr = splintr::slam::SlamConfig::FromYaml(root["splintr"] ? root["splintr"] : YAML::Node(), path);
  // Paths relative to the scenario file.
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  if (!std::filesystem::path(s.route).is_absolute()) s.route = (base / s.route).lexically_normal().string();
  return s;
}

}  // namespace testbed
