// testbed_sweep_fixture DIR: a hand-made finished sweep for the sweep page's browser test
// (sweep_browser_test.py): 2 configurations (splintr.compare.threshold 0.6 and 0.7) x 3 seeds,
// each task with the thesis profile's score and one baseline's, every score with a 3-point PR
// curve. Values are arbitrary but distinct; the test counts what the page draws of them.
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "common/json.h"
#include "testbed/sweep.h"
#include "testbed/scorer.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: testbed_sweep_fixture DIR\n");
    return 2;
  }
  const std::string out = argv[1];
  std::filesystem::create_directories(out);
  std::vector<testbed::SweepTask> tasks;
  for (int c = 0; c < 2; ++c)
    for (int seed = 1; seed <= 3; ++seed) {
      testbed::SweepTask t;
      t.id = "tiny-s" + std::to_string(seed) + "-c" + std::to_string(c);
      t.scenario = "/s/tiny.yaml";
      t.scenario_entry = "tiny.yaml";
      t.seed = seed;
      t.overrides = {std::string("splintr.compare.threshold=") + (c == 0 ? "0.6" : "0.7")};
      t.config = "config" + std::to_string(c);
      tasks.push_back(t);
    }
  testbed::WriteTasks(out, tasks);
  for (size_t i = 0; i < tasks.size(); ++i) {
    const std::string td = testbed::TaskDir(out, tasks[i]);
    std::filesystem::create_directories(td + "/baselines/keypoint_only");
    for (int method = 0; method < 2; ++method) {
      testbed::Score s;
      s.recall_at_100p = 0.1 * static_cast<double>(i) + 0.05 * method;
      s.pr_auc = 0.5 + 0.05 * static_cast<double>(i);
      s.edge_precision = 0.9 - 0.1 * method;
      s.places_per_node = 1.0 + 0.2 * static_cast<double>(i);
      s.pr_curve = {{0.9, 1.0, 0.1 + 0.05 * method}, {0.7, 0.8, 0.4}, {0.5, 0.5, 0.9}};
      const std::string file = method == 0 ? td + "/score.json" : td + "/baselines/keypoint_only/score.json";
      common::WriteJsonFile(file, nlohmann::json(s));
    }
    common::WriteJsonFile(td + "/timing.json", nlohmann::json{{"wall_seconds", 10.0 + static_cast<double>(i)}, {"steps", 4}});
    testbed::WriteTaskStatus(out, tasks[i], 0);
  }
  std::printf("%s\n", out.c_str());
  return 0;
}
