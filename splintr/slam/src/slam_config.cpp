#include "splintr/slam/slam_config.h"

#include <yaml-cpp/yaml.h>

namespace splintr::slam {

SlamConfig SlamConfig::FromYaml(const YAML::Node& root, const std::string& file) {
  SlamConfig c{Config::FromYaml(root, file, {"slam"}), {}};
  const YAML::Node section = root && root.IsMap() ? root["slam"] : YAML::Node();
  common::ApplyYaml(section, file, "slam", [&c](common::OptionsVisitor& v) { c.slam.Visit(v); });
  common::ThrowIfInvalid(c.slam.Validate(), file, "slam");
  return c;
}

SlamConfig SlamConfig::FromFile(const std::string& path) { return FromYaml(common::ReadYamlMapping(path), path); }

std::string SlamConfig::ToYaml() const {
  SlamOptions copy = slam;
  return core.ToYaml() + "slam:  # topological SLAM engine (thesis ch. 5)\n" +
         common::DumpYaml([&copy](common::OptionsVisitor& v) { copy.Visit(v); }, 2);
}

}  // namespace splintr::slam
