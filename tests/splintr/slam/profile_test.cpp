// The verified profile (assets/profiles/verified.yaml) and the thesis defaults it departs from.
#include <catch2/catch.hpp>
#include <yaml-cpp/yaml.h>

#include "common/options.h"
#include "splintr/keypoint_ridge.h"
#include "splintr/slam/slam_config.h"
#include "splintr/text_ridge.h"

namespace splintr::slam {
namespace {

const KeypointRidgeOptions& Keypoints(const SlamConfig& c) {
  return static_cast<const KeypointRidge&>(*c.core.FindRidge("keypoint")).options();
}
const TextRidgeOptions& Text(const SlamConfig& c) {
  return static_cast<const TextRidge&>(*c.core.FindRidge("text")).options();
}

TEST_CASE("The thesis defaults keep every option of the verified profile off") {
  const SlamConfig c = SlamConfig::FromYaml(YAML::Node(), "<defaults>");
  CHECK(c.core.compare.view_arrangements == ViewArrangements::kStored);
  CHECK(c.core.compare.conflicts == ConflictRule::kIgnore);
  CHECK(c.core.compare.weights_file.empty());
  CHECK_FALSE(c.core.compare.learned);
  CHECK(Keypoints(c).similarity == KeypointSimilarity::kGoodRatio);
  CHECK_FALSE(Text(c).identifiers_exact);
  CHECK_FALSE(Text(c).idf);
  CHECK(c.slam.closure_consistency_steps == 0);
}

TEST_CASE("The verified profile loads as an overlay and turns its options on") {
  const std::string file = std::string(SPLINTR_SOURCE_DIR) + "/assets/profiles/verified.yaml";
  const YAML::Node overlay = common::ReadYamlFile(file);
  // Comparison options only: nothing that changes what a fingerprint holds.
  for (const auto& kv : overlay) {
    const std::string key = kv.first.as<std::string>();
    CHECK((key == "compare" || key == "ridges" || key == "slam"));
  }
  const SlamConfig c = SlamConfig::FromFile(file);
  CHECK(c.core.compare.view_arrangements == ViewArrangements::kSwappedToo);
  CHECK(c.core.compare.conflicts == ConflictRule::kVeto);
  CHECK(c.core.compare.threshold == 0.7);  // the thesis's
  CHECK(Keypoints(c).similarity == KeypointSimilarity::kVerified);
  CHECK(Text(c).identifiers_exact);
  CHECK(Text(c).idf);
  CHECK(c.slam.closure_consistency_steps == 3);
  // The expanded dump reloads to itself.
  CHECK(SlamConfig::FromYaml(YAML::Load(c.ToYaml()), "dump").ToYaml() == c.ToYaml());
}

}  // namespace
}  // namespace splintr::slam
