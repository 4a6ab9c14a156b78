// Route YAML: start pose, step_m, waypoints and kidnaps; every error names file, line and key.
#include "sim/robot_create/route.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "yaml_fields.h"

namespace sim {

namespace {

[[noreturn]] void Fail(const std::string& source, const YAML::Node& at, const std::string& key,
                       const std::string& problem) {
  throw std::runtime_error(source + ":" + std::to_string(at.Mark().line + 1) + ": " + key +
                           ": " + problem);
}

// A finite number under `key` of map `node`; `required` or else `fallback`.
double Number(const std::string& source, const YAML::Node& node, const std::string& key,
              bool required, double fallback) {
  const YAML::Node v = node[key];
  if (!v) {
    if (required) Fail(source, node, key, "missing");
    return fallback;
  }
  if (!v.IsScalar()) Fail(source, v, key, "expected a number");
  double x = 0.0;
  try {
    x = v.as<double>();
  } catch (const YAML::Exception&) {
    Fail(source, v, key, "expected a number, got '" + v.Scalar() + "'");
  }
  if (!std::isfinite(x)) Fail(source, v, key, "expected a finite number, got '" + v.Scalar() + "'");
  return x;
}

// Rejects keys other than `allowed` in map `node`.
void OnlyKeys(const std::string& source, const YAML::Node& node,
              std::initializer_list<const char*> allowed, const std::string& where) {
  for (const auto& kv : node) {
    const std::string k = kv.first.as<std::string>();
    bool ok = false;
    for (const char* a : allowed) ok = ok || k == a;
    if (!ok) Fail(source, kv.first, where.empty() ? k : where + "." + k, "unknown key");
  }
}

// {x, y[, yaw]} map.
Pose2 ParsePose(const std::string& source, const YAML::Node& node, const std::string& key,
                bool with_yaw) {
  if (!node.IsMap()) Fail(source, node, key, "expected a map {x, y" + std::string(with_yaw ? ", yaw}" : "}"));
  if (with_yaw)
    OnlyKeys(source, node, {"x", "y", "yaw"}, key);
  else
    OnlyKeys(source, node, {"x", "y"}, key);
  Pose2 p;
  p.x = Number(source, node, "x", true, 0.0);
  p.y = Number(source, node, "y", true, 0.0);
  p.yaw = with_yaw ? Number(source, node, "yaw", false, 0.0) : 0.0;
  return p;
}

}  // namespace

Route ParseRoute(const std::string& text, const std::string& source) {
  YAML::Node loaded;
  try {
    loaded = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw std::runtime_error(source + ":" + std::to_string(e.mark.line + 1) + ": yaml: " + e.msg);
  }
  const YAML::Node root = loaded;
  if (!root.IsMap()) throw std::runtime_error(source + ":1: route: expected a map");
  OnlyKeys(source, root, {"start", "step_m", "waypoints"}, "");

  Route route;
  route.source = source;
  if (!root["start"]) Fail(source, root, "start", "missing");
  route.start = ParsePose(source, root["start"], "start", true);
  route.step_m = Number(source, root, "step_m", false, route.step_m);
  if (!(route.step_m > 0.05 && route.step_m <= 20.0))
    Fail(source, root["step_m"], "step_m", "= " + root["step_m"].Scalar() + " is outside (0.05, 20]");

  const YAML::Node wps = root["waypoints"];
  if (!wps) Fail(source, root, "waypoints", "missing");
  if (!wps.IsSequence()) Fail(source, wps, "waypoints", "expected a list");
  for (size_t i = 0; i < wps.size(); ++i) {
    const YAML::Node w = wps[i];
    const std::string key = "waypoints[" + std::to_string(i) + "]";
    RouteItem item;
    item.line = w.Mark().line + 1;
    if (w.IsMap() && w["kidnap"]) {
      OnlyKeys(source, w, {"kidnap"}, key);
      item.kind = RouteItem::Kind::kKidnap;
      item.pose = ParsePose(source, w["kidnap"], key + ".kidnap", true);
    } else {
      item.pose = ParsePose(source, w, key, false);
    }
    route.items.push_back(item);
  }
  return route;
}

Route LoadRoute(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open route file");
  std::ostringstream s;
  s << in.rdbuf();
  return ParseRoute(s.str(), path);
}

YAML::Node ToYaml(const Route& route) {
  YAML::Node root(YAML::NodeType::Map);
  auto pose = [](const Pose2& p, bool with_yaw) {
    YAML::Node n(YAML::NodeType::Map);
    n["x"] = internal::Shortest(p.x);
    n["y"] = internal::Shortest(p.y);
    if (with_yaw) n["yaw"] = internal::Shortest(p.yaw);
    return n;
  };
  root["start"] = pose(route.start, true);
  root["step_m"] = internal::Shortest(route.step_m);
  YAML::Node items(YAML::NodeType::Sequence);
  for (const RouteItem& item : route.items) {
    if (item.kind == RouteItem::Kind::kKidnap) {
      YAML::Node k(YAML::NodeType::Map);
      k["kidnap"] = pose(item.pose, true);
      items.push_back(k);
    } else {
      items.push_back(pose(item.pose, false));
    }
  }
  root["waypoints"] = items;
  return root;
}

}  // namespace sim
