// A small stored SLAM run as `splintr slam` writes it for scoring (issue 19, docs/datasets.md §3), built
// directly: synthetic hallway images, cheap ridges (keypoint and colour), each step mapped by
// the engine and committed with its "fingerprint" attachment, config.yaml, steps.jsonl and the
// images beside them. The robot drives a straight hallway out and part of the way back, so
// the way back revisits places; its true positions and timestamps come with the run.
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <yaml-cpp/yaml.h>

#include "common/file.h"
#include "splintr/fingerprint.h"
#include "splintr/scene.h"
#include "splintr/slam/slam_config.h"
#include "splintr/slam/store.h"
#include "splintr/synthetic.h"

namespace splintr::testing {

struct StoredSlamRun {
  std::string dir;                             // map.db, config.yaml, steps.jsonl, images/
  slam::SlamConfig config{Config::Defaults(), {}};
  std::vector<Fingerprint> inputs;             // per step
  std::vector<slam::Event> events;             // per step
  slam::SlamState state;                       // after the last step
  std::vector<double> times;                   // per step, s (the first frame's)
  std::vector<std::pair<double, double>> xy;   // per step, the true position in W, m
};

// The run into `dir` (created). Places every 2 m along x; steps 0-5 drive out (x 0..10),
// steps 6-8 come back past places 4, 3, 2 (revisits: the same scenes slightly shifted).
inline StoredSlamRun MakeStoredSlamRun(const std::string& dir) {
  namespace fs = std::filesystem;
  StoredSlamRun r;
  r.dir = dir;
  fs::create_directories(fs::path(dir) / "images");
  r.config = slam::SlamConfig::FromYaml(
      YAML::Load("ridges: {object: {enabled: false}, lines: {enabled: false}, text: {enabled: false}}"), "test");
  common::WriteFileAtomic((fs::path(dir) / "config.yaml").string(), r.config.ToYaml());
  const std::vector<int> tour = {0, 1, 2, 3, 4, 5, 4, 3, 2};
  const slam::FingerprintSimilarity similarity(r.config.core);
  std::string steps;
  {
    slam::MapStore store((fs::path(dir) / "map.db").string(), slam::MapStore::Mode::kReadWrite, r.config.core);
    for (size_t k = 0; k < tour.size(); ++k) {
      const cv::Mat place = synthetic::Place({320, 240}, 700 + tour[k]);
      const bool back = k >= 6;
      const cv::Mat image = back ? synthetic::Revisit(place, 6, 3, 1.0, 1.0, 1.0, 50 + k) : place;
      char name[64];
      std::snprintf(name, sizeof(name), "images/step_%03zu.png", k);
      cv::imwrite((fs::path(dir) / name).string(), image);
      Scene scene;
      scene.views.push_back({image, cv::Mat()});
      const Fingerprint fp = r.config.core.Extract(scene);
      const slam::Event e = slam::Step(r.config.slam, similarity, &r.state, fp, name);
      store.Commit(r.state, e, {{"fingerprint", EncodeFingerprint(fp)}});
      r.inputs.push_back(fp);
      r.events.push_back(e);
      r.times.push_back(100.0 + 0.5 * static_cast<double>(k));
      r.xy.emplace_back(2.0 * tour[k] + (back ? 0.2 : 0.0), back ? 0.1 : 0.0);
      char ts[32];
      std::snprintf(ts, sizeof(ts), "%.6f", r.times.back());
      steps += nlohmann::json{{"step", k}, {"timestamp", nlohmann::json::parse(ts)}, {"images", {name}},
                              {"hi_images", nlohmann::json::array()}, {"source", "steps"}}
                   .dump() +
               "\n";
    }
  }
  common::WriteFileAtomic((fs::path(dir) / "steps.jsonl").string(), steps);
  return r;
}

// A TUM trajectory through the run's true positions: a pose at every step's time and four
// between consecutive steps (linear), heading along +x out and -x back (the optical axis
// horizontal: C_opt's z along the heading). `skip_before` drops the poses before that time.
inline std::string TumTrajectoryOf(const StoredSlamRun& r, double skip_before = -1) {
  std::string out = "# ground truth trajectory\n# file: 'synthetic'\n# timestamp tx ty tz qx qy qz qw\n";
  for (size_t k = 0; k < r.times.size(); ++k) {
    const int pieces = k + 1 < r.times.size() ? 5 : 1;
    for (int i = 0; i < pieces; ++i) {
      const double u = i / 5.0;
      const size_t n = k + 1 < r.times.size() ? k + 1 : k;
      const double t = r.times[k] + u * (r.times[n] - r.times[k]);
      if (t < skip_before) continue;
      const double x = r.xy[k].first + u * (r.xy[n].first - r.xy[k].first);
      const double y = r.xy[k].second + u * (r.xy[n].second - r.xy[k].second);
      // C_opt looking along +x (z forward, x right = -y of W, y down): rows of R_WC are
      // x_C = (0,-1,0), y_C = (0,0,-1), z_C = (1,0,0) as columns; q = (-0.5, 0.5, -0.5, 0.5).
      // Back along -x: that rotated 180 degrees about W's z.
      const bool back = k >= 5 && !(k == 5 && i == 0);
      char line[160];
      if (!back) {
        std::snprintf(line, sizeof(line), "%.6f %.4f %.4f 1.2000 -0.5000 0.5000 -0.5000 0.5000\n", t, x, y);
      } else {
        std::snprintf(line, sizeof(line), "%.6f %.4f %.4f 1.2000 -0.5000 -0.5000 0.5000 0.5000\n", t, x, y);
      }
      out += line;
    }
  }
  return out;
}

}  // namespace splintr::testing
