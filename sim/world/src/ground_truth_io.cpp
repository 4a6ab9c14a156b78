// ground_truth.yaml: places, edges, props, fixtures, doors, lights and ambient of a world. Also the
// sidecar format for a foreign mesh (with `up_axis: y|z`).
#include <cmath>
#include <set>
#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "common/file.h"
#include "common/options.h"
#include "internal.h"
#include "sim/world/build.h"

namespace sim {
namespace {

void Vec(YAML::Emitter& e, std::initializer_list<double> v) {
  e << YAML::Flow << YAML::BeginSeq;
  for (double x : v) e << x;
  e << YAML::EndSeq;
}

}  // namespace

void WriteGroundTruthYaml(const World& world, const std::string& path) {
  YAML::Emitter e;
  e.SetDoublePrecision(7);
  e.SetFloatPrecision(7);
  e << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << world.name;
  e << YAML::Key << "ambient" << YAML::Value << world.ambient;
  e << YAML::Key << "lights" << YAML::Value << YAML::BeginSeq;
  for (const auto& l : world.lights) {
    e << YAML::Flow << YAML::BeginMap << YAML::Key << "p" << YAML::Value;
    Vec(e, {l.p_W.x, l.p_W.y, l.p_W.z});
    e << YAML::Key << "color" << YAML::Value;
    Vec(e, {l.color.x, l.color.y, l.color.z});
    e << YAML::Key << "intensity" << YAML::Value << l.intensity;
    if (l.size.x > 0) {  // panels only (worlds with point lights keep their bytes)
      e << YAML::Key << "size" << YAML::Value;
      Vec(e, {l.size.x, l.size.y});
      e << YAML::Key << "yaw" << YAML::Value << l.yaw << YAML::Key << "panel_z" << YAML::Value << l.panel_z;
    }
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "doors" << YAML::Value << YAML::BeginSeq;
  for (const auto& d : world.doors) {
    e << YAML::Flow << YAML::BeginMap << YAML::Key << "id" << YAML::Value << d.id;
    e << YAML::Key << "room_number" << YAML::Value << d.room_number;
    e << YAML::Key << "hinge" << YAML::Value;
    Vec(e, {d.hinge_W.x, d.hinge_W.y, d.hinge_W.z});
    e << YAML::Key << "open_sign" << YAML::Value << d.open_sign;
    e << YAML::Key << "state" << YAML::Value << ToString(d.state) << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "props" << YAML::Value << YAML::BeginSeq;
  for (const auto& p : world.truth.props) {
    e << YAML::Flow << YAML::BeginMap << YAML::Key << "label" << YAML::Value << p.label;
    e << YAML::Key << "name" << YAML::Value << p.name;
    e << YAML::Key << "kind" << YAML::Value << p.kind;
    e << YAML::Key << "p" << YAML::Value;
    Vec(e, {p.p_W.x, p.p_W.y, p.p_W.z});
    e << YAML::Key << "yaw" << YAML::Value << p.yaw;
    e << YAML::Key << "size" << YAML::Value;
    Vec(e, {p.size.x, p.size.y});
    e << YAML::Key << "text" << YAML::Value << YAML::DoubleQuoted << p.text;
    // Furniture only (older worlds keep their bytes): depth and the catalog id.
    if (p.depth != 0) e << YAML::Key << "depth" << YAML::Value << p.depth;
    if (!p.model.empty()) e << YAML::Key << "model" << YAML::Value << YAML::DoubleQuoted << p.model;
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
  // Fixtures only when there are any (worlds without dressing keep their bytes).
  if (!world.truth.fixtures.empty()) {
    e << YAML::Key << "fixtures" << YAML::Value << YAML::BeginSeq;
    for (const auto& f : world.truth.fixtures) {
      e << YAML::Flow << YAML::BeginMap << YAML::Key << "kind" << YAML::Value << f.kind;
      e << YAML::Key << "p" << YAML::Value;
      Vec(e, {f.p_W.x, f.p_W.y, f.p_W.z});
      e << YAML::Key << "yaw" << YAML::Value << f.yaw;
      e << YAML::Key << "size" << YAML::Value;
      Vec(e, {f.size.x, f.size.y, f.size.z});
      e << YAML::Key << "corridor" << YAML::Value << f.corridor << YAML::EndMap;
    }
    e << YAML::EndSeq;
  }
  e << YAML::Key << "places" << YAML::Value << YAML::BeginSeq;
  for (const auto& p : world.truth.places) {
    e << YAML::Flow << YAML::BeginMap << YAML::Key << "id" << YAML::Value << p.id;
    e << YAML::Key << "x" << YAML::Value << p.x << YAML::Key << "y" << YAML::Value << p.y;
    e << YAML::Key << "yaw" << YAML::Value << p.yaw;
    e << YAML::Key << "corridor" << YAML::Value << p.corridor << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "edges" << YAML::Value << YAML::BeginSeq;
  for (const auto& [a, b] : world.truth.edges) Vec(e, {double(a), double(b)});
  e << YAML::EndSeq << YAML::EndMap;
  common::WriteFileAtomic(path, std::string(e.c_str()) + "\n");
}

namespace internal {
namespace {

// Typed access naming file:line and the dotted key ("doors[3].state"; root keys bare).
struct GtReader {
  std::string path;
  static std::string Key(const std::string& field, const std::string& key) {
    return field.empty() ? key : field + "." + key;
  }
  template <typename T>
  T Get(const YAML::Node& n, const std::string& key, const std::string& field, T def) const {
    if (!n[key]) return def;
    try {
      return n[key].as<T>();
    } catch (const YAML::Exception&) {
      YAML::Emitter e;
      e << YAML::Flow << n[key];
      Fail(common::YamlWhere(path, n[key]), Key(field, key), "wrong type", e.c_str());
    }
  }
  // The list under `key` (absent = empty); each item a mapping of `item_keys` only.
  std::vector<YAML::Node> List(const YAML::Node& root, const char* key, const std::vector<std::string>& item_keys) const {
    std::vector<YAML::Node> items;
    const YAML::Node list = root[key];
    if (!list || list.IsNull()) return items;
    if (!list.IsSequence()) Fail(common::YamlWhere(path, list), key, "expected a list");
    for (size_t i = 0; i < list.size(); ++i) {
      if (!item_keys.empty()) common::CheckYamlKeys(list[i], path, std::string(key) + "[" + std::to_string(i) + "]", item_keys);
      items.push_back(list[i]);
    }
    return items;
  }
  glm::vec3 Vec3(const YAML::Node& n, const std::string& key, const std::string& field) const {
    const auto v = Get<std::vector<double>>(n, key, field, {0, 0, 0});
    if (v.size() != 3) Fail(common::YamlWhere(path, n[key]), Key(field, key), "expected [x, y, z]");
    for (const double x : v) Finite(n, key, field, x);
    return {v[0], v[1], v[2]};
  }
  // A number read from `n[key]` must be finite (NaN and infinity reach the renderer and Bullet).
  double Finite(const YAML::Node& n, const std::string& key, const std::string& field, double x) const {
    if (!std::isfinite(x)) Fail(common::YamlWhere(path, n[key]), Key(field, key), "must be finite", std::to_string(x));
    return x;
  }
};

}  // namespace

void ReadGroundTruthYaml(const std::string& path, World* world, bool* y_up) {
  YAML::Node root = common::ReadYamlFile(path);  // not const: a missing list reads as empty
  if (!root.IsMap()) Fail(path, "", "expected a mapping (ground truth: places, edges, props, doors, lights)");
  common::CheckYamlKeys(root, path, "", {"name", "ambient", "up_axis", "lights", "doors", "props", "fixtures", "places", "edges"});
  const GtReader r{path};
  if (root["name"]) world->name = r.Get<std::string>(root, "name", "", world->name);
  world->ambient = static_cast<float>(r.Finite(root, "ambient", "", r.Get<float>(root, "ambient", "", world->ambient)));
  if (y_up) {
    const std::string up = r.Get<std::string>(root, "up_axis", "", "z");
    if (up != "y" && up != "z") Fail(common::YamlWhere(path, root["up_axis"]), "up_axis", "expected y or z", up);
    *y_up = up == "y";
  }
  // Lights.
  const auto lights = r.List(root, "lights", {"p", "color", "intensity", "size", "yaw", "panel_z"});
  for (size_t i = 0; i < lights.size(); ++i) {
    const auto& n = lights[i];
    const std::string f = "lights[" + std::to_string(i) + "]";
    Light l;
    l.p_W = r.Vec3(n, "p", f);
    if (n["color"]) l.color = r.Vec3(n, "color", f);
    l.intensity = static_cast<float>(r.Finite(n, "intensity", f, r.Get<float>(n, "intensity", f, 1.0f)));
    const auto size = r.Get<std::vector<float>>(n, "size", f, {0, 0});
    if (size.size() != 2 || size[0] < 0 || size[1] < 0)
      Fail(common::YamlWhere(path, n["size"]), f + ".size", "expected [length, width] >= 0");
    l.size = {size[0], size[1]};
    l.yaw = static_cast<float>(r.Finite(n, "yaw", f, r.Get<float>(n, "yaw", f, 0.0f)));
    l.panel_z = static_cast<float>(r.Finite(n, "panel_z", f, r.Get<float>(n, "panel_z", f, 0.0f)));
    world->lights.push_back(l);
  }
  // Doors.
  const auto doors = r.List(root, "doors", {"id", "room_number", "hinge", "open_sign", "state"});
  for (size_t i = 0; i < doors.size(); ++i) {
    const auto& n = doors[i];
    const std::string f = "doors[" + std::to_string(i) + "]";
    Door d;
    d.id = r.Get<std::string>(n, "id", f, "");
    d.room_number = r.Get<std::string>(n, "room_number", f, "");
    d.hinge_W = r.Vec3(n, "hinge", f);
    d.open_sign = static_cast<float>(r.Finite(n, "open_sign", f, r.Get<float>(n, "open_sign", f, 1.0f)));
    const std::string s = r.Get<std::string>(n, "state", f, "closed");
    const std::optional<DoorState> state = DoorStateFromName(s);
    if (!state) Fail(common::YamlWhere(path, n["state"]), f + ".state", "must be one of closed, ajar, open", s);
    d.state = *state;
    world->doors.push_back(d);
  }
  // Props.
  const auto props = r.List(root, "props", {"label", "name", "kind", "p", "yaw", "size", "text", "depth", "model"});
  for (size_t i = 0; i < props.size(); ++i) {
    const auto& n = props[i];
    const std::string f = "props[" + std::to_string(i) + "]";
    Prop p;
    p.label = r.Get<int>(n, "label", f, 0);
    if (p.label <= 0 || p.label > 65535) {
      Fail(common::YamlWhere(path, n), f + ".label", "must be in [1, 65535]", std::to_string(p.label));
    }
    p.name = r.Get<std::string>(n, "name", f, "");
    p.kind = r.Get<std::string>(n, "kind", f, "");
    p.p_W = r.Vec3(n, "p", f);
    p.yaw = static_cast<float>(r.Finite(n, "yaw", f, r.Get<float>(n, "yaw", f, 0.0f)));
    const auto sz = r.Get<std::vector<float>>(n, "size", f, {0, 0});
    if (sz.size() != 2) Fail(path, f + ".size", "expected [width, height]");
    for (const float x : sz) r.Finite(n, "size", f, x);
    p.size = {sz[0], sz[1]};
    p.text = r.Get<std::string>(n, "text", f, "");
    p.depth = r.Get<float>(n, "depth", f, 0.0f);
    p.model = r.Get<std::string>(n, "model", f, "");
    world->truth.props.push_back(p);
  }
  // Fixtures.
  const auto fixtures = r.List(root, "fixtures", {"kind", "p", "yaw", "size", "corridor"});
  for (size_t i = 0; i < fixtures.size(); ++i) {
    const auto& n = fixtures[i];
    const std::string f = "fixtures[" + std::to_string(i) + "]";
    Fixture x;
    x.kind = r.Get<std::string>(n, "kind", f, "");
    x.p_W = r.Vec3(n, "p", f);
    x.yaw = r.Get<float>(n, "yaw", f, 0.0f);
    x.size = r.Vec3(n, "size", f);
    x.corridor = r.Get<std::string>(n, "corridor", f, "");
    world->truth.fixtures.push_back(x);
  }
  // Places and edges.
  const auto places = r.List(root, "places", {"id", "x", "y", "yaw", "corridor"});
  for (size_t i = 0; i < places.size(); ++i) {
    const auto& n = places[i];
    const std::string f = "places[" + std::to_string(i) + "]";
    Place p;
    p.id = r.Get<int>(n, "id", f, static_cast<int>(i));
    p.x = r.Finite(n, "x", f, r.Get<double>(n, "x", f, 0.0));
    p.y = r.Finite(n, "y", f, r.Get<double>(n, "y", f, 0.0));
    p.yaw = r.Finite(n, "yaw", f, r.Get<double>(n, "yaw", f, 0.0));
    p.corridor = r.Get<std::string>(n, "corridor", f, "");
    world->truth.places.push_back(p);
  }
  std::set<int> place_ids;
  for (const Place& p : world->truth.places) place_ids.insert(p.id);
  const auto edges = r.List(root, "edges", {});
  for (size_t i = 0; i < edges.size(); ++i) {
    const auto& n = edges[i];
    const std::string f = "edges[" + std::to_string(i) + "]";
    std::vector<int> e;
    try {
      e = n.as<std::vector<int>>();
    } catch (const YAML::Exception&) {
      Fail(common::YamlWhere(path, n), f, "expected [a, b]");
    }
    if (e.size() != 2) Fail(common::YamlWhere(path, n), f, "expected [a, b]");
    for (const int id : e) {
      if (!place_ids.count(id)) Fail(common::YamlWhere(path, n), f, "no place with this id", std::to_string(id));
    }
    world->truth.edges.emplace_back(e[0], e[1]);
  }
}

}  // namespace internal
}  // namespace sim
