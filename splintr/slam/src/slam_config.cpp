#include "splintr/slam/slam_config.h"

#include <yaml-cpp/yaml.h>

#include "common/errors.h"

namespace splintr::slam {

SlamConfig SlamConfig::FromYaml(const YAML::Node& root, const std::string& file) {
  SlamConfig c{Config::FromYaml(root, file, {"slam"}), {}};
  const YAML::Node section = root && root.IsMap() ? root["slam"] : YAML::Node();
  common::ApplyYaml(section, file, "slam", [&c](common::OptionsVisitor& v) { c.slam.Visit(v); });
  common::ThrowIfInvalid(c.slam.Validate(), file, "slam");
  // The candidate index's vocabulary, beside the file naming it (as compare.weights_file),
  // loaded only when the index is used.
  if (!c.slam.index.vocabulary.empty()) c.slam.index.vocabulary = common::ResolveBeside(file, c.slam.index.vocabulary);
  if (c.slam.candidates == Candidates::kIndex) {
    const std::string path = c.slam.index.vocabulary.empty() ? DefaultVocabularyPath() : c.slam.index.vocabulary;
    try {
      c.slam.index.loaded = std::make_shared<const Vocabulary>(Vocabulary::Load(path));
    } catch (const common::InputError& e) {
      throw common::InputError(file, "slam.index.vocabulary", path, e.problem());
    }
  }
  return c;
}

SlamConfig SlamConfig::FromFile(const std::string& path) { return FromYaml(common::ReadYamlMapping(path), path); }

std::string SlamConfig::ToYaml() const {
  SlamOptions copy = slam;
  return core.ToYaml() + "slam:  # topological SLAM engine (thesis ch. 5)\n" +
         common::DumpYaml([&copy](common::OptionsVisitor& v) { copy.Visit(v); }, 2);
}

}  // namespace splintr::slam
