// The configuration of a SLAM run: the core's (compare, ridges) plus the engine's (slam).
#pragma once

#include <string>

#include "splintr/config.h"
#include "splintr/slam/engine.h"

namespace YAML { class Node; }

namespace splintr::slam {

struct SlamConfig {
  Config core;
  SlamOptions slam;
  static SlamConfig FromYaml(const YAML::Node& root, const std::string& file);
  static SlamConfig FromFile(const std::string& path);
  std::string ToYaml() const;  // fully expanded, commented
};

}  // namespace splintr::slam
