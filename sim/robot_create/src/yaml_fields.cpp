// Flat YAML map -> numeric struct fields, with file/line/key/value in every error.
#include "yaml_fields.h"

#include <charconv>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

namespace sim::internal {

void LoadFields(const YAML::Node& node, const std::string& context,
                const std::vector<Field>& fields) {
  if (!node || node.IsNull()) return;  // absent section: all defaults
  auto where = [&](const YAML::Node& n) {
    return context + ":" + std::to_string(n.Mark().line + 1);
  };
  if (!node.IsMap()) throw std::runtime_error(where(node) + ": expected a map of numbers");
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    double* target = nullptr;
    for (const Field& f : fields)
      if (key == f.key) target = f.value;
    if (!target) throw std::runtime_error(where(kv.first) + ": unknown key '" + key + "'");
    if (!kv.second.IsScalar())
      throw std::runtime_error(where(kv.second) + ": " + key + ": expected a number");
    try {
      const std::string& v = kv.second.Scalar();
      if (v == "true" || v == "false")
        *target = v == "true" ? 1.0 : 0.0;  // booleans (e.g. stop_on_bump) as 1/0
      else
        *target = kv.second.as<double>();
    } catch (const YAML::Exception&) {
      throw std::runtime_error(where(kv.second) + ": " + key + ": expected a number, got '" +
                               kv.second.Scalar() + "'");
    }
  }
}

std::string Shortest(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

YAML::Node SaveFields(const std::vector<Field>& fields) {
  YAML::Node node(YAML::NodeType::Map);
  for (const Field& f : fields) node[f.key] = Shortest(*f.value);
  return node;
}

}  // namespace sim::internal
