// The shipped object cascades (assets/cascades/, docs/cascades.md) load with
// cv::CascadeClassifier, and each detects its object in held-out frames rendered for real
// (OSMesa, 1600x1200 supersampled to 640x480 as the scenario runner renders) from the
// cascade_eval world, which the cascades were not trained on.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <memory>
#include <string>

#include <opencv2/objdetect.hpp>

#include "testbed/datagen/cascade_data.h"
#include "sim/render/renderer.h"
#include "sim/world/load.h"
#include "splintr/cascade/eval.h"

namespace fs = std::filesystem;

namespace {

struct Shipped {
  const char* xml;     // under assets/cascades/
  const char* object;  // cascade_eval prop name or kind
};
// Every detector scripts/train_cascades ships.
const Shipped kShipped[] = {
    {"iai_logo.xml", "IAI logo"},
    {"uga_cs_logo.xml", "UGA CS logo"},
    {"exit_sign.xml", "exit_sign"},
    {"emergency_light.xml", "emergency_light"},
};

fs::path Fresh(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("splintr_shipped_cascades_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  return p;
}

}  // namespace

TEST_CASE("every shipped cascade loads and detects its object in held-out cascade_eval frames", "[datagen][cascade]") {
  const sim::World world = sim::LoadWorld((fs::path(SPLINTR_SOURCE_DIR) / "assets/hallways/cascade_eval").string());
  sim::Renderer renderer(world, sim::CameraConfig::IdealWebcam(), sim::CameraConfig::Kinect());  // 1600x1200 -> 640x480
  for (const Shipped& s : kShipped) {
    const std::string xml = (fs::path(SPLINTR_SOURCE_DIR) / "assets/cascades" / s.xml).string();
    INFO("cascade " << xml);
    cv::CascadeClassifier classifier;
    REQUIRE(classifier.load(xml));
    CHECK_FALSE(classifier.empty());

    // Eight frames aimed at instances of the object (seed 7: not one of the training or
    // evaluation seeds of scripts/train_cascades).
    const fs::path dir = Fresh(s.xml);
    testbed::datagen::DatagenOptions o{.world = "cascade_eval", .object = s.object, .eval = true, .frames = 8,
                                   .seed = 7, .eval_aimed_fraction = 1.0};
    testbed::datagen::GenerateCascadeData(world, o, dir.string(), &renderer);
    const splintr::cascade::EvalReport r =
        splintr::cascade::EvaluateCascade(xml, (dir / "info.dat").string(), splintr::cascade::EvalOptions{});
    INFO(r.Table());
    REQUIRE(r.objects >= 1);
    CHECK(r.true_positives >= 1);  // at IoU >= 0.5
    fs::remove_all(dir);
  }
}
