// libFuzzer harness: the configuration loader (common::ParseYaml, common::ApplyYaml and every
// option set's Validate, through splintr::slam::SlamConfig, which holds the core's compare and
// ridge options and the engine's) on arbitrary YAML text, then the fully expanded dump read
// back. Only common::InputError may leave the loader.
#include <cstddef>
#include <cstdint>
#include <string>

#include <yaml-cpp/yaml.h>

#include "common/errors.h"
#include "common/options.h"
#include "splintr/slam/slam_config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const YAML::Node root = common::ParseYaml(text, "<fuzz>");
    const splintr::slam::SlamConfig config = splintr::slam::SlamConfig::FromYaml(root, "<fuzz>");
    (void)splintr::slam::SlamConfig::FromYaml(common::ParseYaml(config.ToYaml(), "<dump>"), "<dump>");
  } catch (const common::InputError&) {
  }
  return 0;
}
