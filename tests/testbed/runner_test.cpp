// The runner end to end on the default world: Bullet drives, OSMesa renders, SPLINTR maps.
#include "testbed/runner.h"

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "../support/temp_dir.h"
#include "splintr/page_cache.h"
#include "splintr/slam/store.h"

namespace testbed {
namespace {

using splintr::testing::Slurp;

std::string ShortScenario(const splintr::testing::TempDir& dir) {
  return dir.Write("short.yaml", std::string("seed: 2\nworld: boyd_floor1\nroute: ") + SPLINTR_SOURCE_DIR +
                                     "/assets/routes/boyd_floor1_loop.yaml\nmax_stops: 4\n");
}

TEST_CASE("A short boyd_floor1 run writes its results and repeats byte for byte") {
  splintr::testing::TempDir dir;
  const Scenario s = LoadScenario(ShortScenario(dir));
  RunOptions o;
  o.out_dir = dir / "a";
  const RunResult r = RunScenario(s, o);
  REQUIRE(r.truth.size() == 4);
  // Stops 1 m apart along the outer hallway's south leg, starting at (1, 0).
  CHECK(r.truth[0].x == Approx(1.0).margin(0.05));
  CHECK(r.truth[3].x == Approx(4.0).margin(0.1));
  CHECK(r.truth[3].y == Approx(0.0).margin(0.1));
  // Every stage was timed: rendering, fusing, the five ridges, SLAM, the image-level protocol
  // and the second profile (profiles: [thesis, verified] by default).
  std::vector<std::string> stages;
  for (const StageTiming& t : r.timing) stages.push_back(t.stage);
  CHECK(stages == std::vector<std::string>{"render", "fuse", "keypoint", "object", "lines", "color", "text", "retrieval",
                                           "slam", "image-level protocol", "profile verified"});
  for (const StageTiming& t : r.timing) CHECK(t.seconds_per_step >= 0);
  for (const char* f : {"scenario.yaml", "map.db", "map.dot", "map.svg", "events.jsonl", "truth.jsonl", "score.json",
                        "timing.json",
                        "frames/step_000_left.png", "frames/step_003_right.png"}) {
    INFO(f);
    CHECK(std::filesystem::exists(dir / ("a/" + std::string(f))));
  }
  // The contact sheet: 4 stops side by side, each its left and right view (160x120 tiles, a
  // 4 px gap), one row with its 16 px captions.
  const cv::Mat sheet = cv::imread(dir / "a/contact_sheet.jpg");
  CHECK(sheet.cols == 4 * (2 * 160 + 4));
  CHECK(sheet.rows == 120 + 16 + 4);
  const nlohmann::json score = nlohmann::json::parse(Slurp(dir / "a/score.json"));
  CHECK(score["steps"] == 4);
  CHECK(score["nodes"].get<int>() >= 1);
  CHECK(score["nodes"].get<int>() + score["matches"].get<int>() == 4);  // every step is a node or a visit
  // The expanded scenario replays to the same events and score, with the per-step cost hook
  // (bench_step's) on: called once per step, in order, with the step's two views.
  o.out_dir = dir / "b";
  std::vector<int> steps;
  std::vector<size_t> views;
  std::vector<std::vector<std::string>> extract_stages;
  double render_ms = 0;
  o.on_step = [&](const StepCost& c) {
    steps.push_back(c.step);
    views.push_back(c.scene ? c.scene->views.size() : 0);
    std::vector<std::string> names;
    for (const auto& [stage, ms] : c.extract_stages_ms) names.push_back(stage);
    extract_stages.push_back(names);
    render_ms += c.render_ms;
    CHECK(c.extract_ms >= 0);
    CHECK(c.slam_ms >= 0);
  };
  RunScenario(LoadScenario(dir / "a/scenario.yaml"), o);
  CHECK(steps == std::vector<int>{0, 1, 2, 3});
  CHECK(views == std::vector<size_t>{2, 2, 2, 2});
  for (const auto& names : extract_stages)
    CHECK(names == std::vector<std::string>{"fuse", "keypoint", "object", "lines", "color", "text"});
  CHECK(render_ms > 0);
  CHECK(Slurp(dir / "b/events.jsonl") == Slurp(dir / "a/events.jsonl"));
  CHECK(Slurp(dir / "b/score.json") == Slurp(dir / "a/score.json"));
  CHECK(Slurp(dir / "b/truth.jsonl") == Slurp(dir / "a/truth.jsonl"));
}

TEST_CASE("index mode (slam.candidates: index) maps a short run as exhaustive mode does; recall measured") {
  // The loop route's first stops, with a revisit of the start (kidnap_revisit is longer);
  // index mode with K = 3 and the recall measured, the bow baseline beside it.
  splintr::testing::TempDir dir;
  const std::string common = std::string("seed: 2\nworld: boyd_floor1\nroute: ") + SPLINTR_SOURCE_DIR +
                             "/assets/routes/boyd_floor1_loop.yaml\nmax_stops: 6\nprofiles: [thesis]\n"
                             "score: {image_level: false}\n";
  const std::string ex = dir.Write("ex.yaml", common);
  const std::string ix = dir.Write(
      "ix.yaml", common + "baselines: [bow]\nsplintr: {slam: {candidates: index, index: {top_k: 3, measure_recall: true}}}\n");
  RunOptions o;
  o.out_dir = dir / "ex";
  RunScenario(LoadScenario(ex), o);
  o.out_dir = dir / "ix";
  const RunResult r = RunScenario(LoadScenario(ix), o);
  nlohmann::json a = nlohmann::json::parse(Slurp(dir / "ex/score.json"));
  nlohmann::json b = nlohmann::json::parse(Slurp(dir / "ix/score.json"));
  // Exhaustive mode's score has no candidate key; index mode's counts its searches.
  CHECK_FALSE(a.contains("candidate_recall"));
  REQUIRE(b.contains("candidate_recall"));
  const nlohmann::json recall = b["candidate_recall"];
  CHECK(recall["searches"].get<int>() >= 1);
  CHECK(recall["measured"] == recall["searches"]);
  CHECK(recall["recall"].get<double>() >= 0.0);
  b.erase("candidate_recall");
  // The same map and score: every step's decision and node alike.
  CHECK(a == b);
  std::ifstream ea(dir / "ex/events.jsonl"), eb(dir / "ix/events.jsonl");
  std::string la, lb;
  int steps = 0;
  while (std::getline(ea, la) && std::getline(eb, lb)) {
    const nlohmann::json x = nlohmann::json::parse(la), y = nlohmann::json::parse(lb);
    INFO("step " << steps);
    CHECK(x["decision"] == y["decision"]);
    CHECK(x["node"] == y["node"]);
    ++steps;
  }
  CHECK(steps == 6);
  // The bow baseline ran and was scored like the others.
  REQUIRE(r.baselines.size() == 1);
  CHECK(r.baselines[0].name == "bow");
  CHECK(std::filesystem::exists(dir / "ix/baselines/bow/score.json"));
  // The store holds every node's BoW vector.
  splintr::slam::MapStore store(dir / "ix/map.db", splintr::slam::MapStore::Mode::kReadOnly, LoadScenario(ix).splintr.core);
  CHECK(static_cast<int>(store.BowRecords().size()) == r.score.nodes);

  // Descriptors on disk (issue 15) with an empty page cache, so every comparison reads its
  // nodes' keypoints back from map.db: the same events and score, byte for byte.
  const std::string ixd = dir.Write(
      "ixd.yaml", common +
                      "baselines: [bow]\nsplintr: {slam: {candidates: index, index: {top_k: 3, measure_recall: true}, "
                      "store: {descriptors_on_disk: true, descriptor_cache_mb: 0}}}\n");
  o.out_dir = dir / "ixd";
  const splintr::PageCacheStats before = splintr::GetPageCacheStats();
  RunScenario(LoadScenario(ixd), o);
  CHECK(splintr::GetPageCacheStats().misses > before.misses);
  CHECK(Slurp(dir / "ixd/score.json") == Slurp(dir / "ix/score.json"));
  CHECK(Slurp(dir / "ixd/events.jsonl") == Slurp(dir / "ix/events.jsonl"));
  CHECK(Slurp(dir / "ixd/baselines/bow/score.json") == Slurp(dir / "ix/baselines/bow/score.json"));
  splintr::SetPageCacheBudget(splintr::kDefaultPageCacheBytes);
}

TEST_CASE("splintr-sim run: a bad scenario is one line and exit 2") {
  splintr::testing::TempDir dir;
  const std::string bad = dir.Write("bad.yaml", "route: r.yaml\nwordl: boyd_floor1\n");
  const std::string cmd = std::string(SPLINTR_BIN_DIR) + "/splintr-sim run " + bad + " --out " + dir / "o" + " 2>" +
                          dir / "err.txt";
  const int status = std::system(cmd.c_str());
  CHECK(WEXITSTATUS(status) == 2);
  const std::string err = Slurp(dir / "err.txt");
  CHECK(err.find("bad.yaml:2") != std::string::npos);
  CHECK(err.find("wordl") != std::string::npos);
  CHECK(std::count(err.begin(), err.end(), '\n') == 1);
}

}  // namespace
}  // namespace testbed
