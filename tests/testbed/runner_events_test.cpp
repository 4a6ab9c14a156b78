// Scenario events, exploration, baselines, expectations and --resume, end to end on the real
// simulator and SPLINTR (short runs on boyd_floor1).
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <thread>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "../support/temp_dir.h"
#include "splintr/slam/store.h"
#include "testbed/runner.h"

namespace testbed {
namespace {

using splintr::testing::Slurp;

std::string Route() { return std::string(SPLINTR_SOURCE_DIR) + "/assets/routes/boyd_floor1_loop.yaml"; }

double MeanGrey(const std::string& png) {
  const cv::Mat m = cv::imread(png, cv::IMREAD_GRAYSCALE);
  REQUIRE_FALSE(m.empty());
  return cv::mean(m)[0];
}

nlohmann::json Line(const std::string& jsonl, int n) {
  size_t at = 0;
  for (int k = 0; k < n; ++k) at = jsonl.find('\n', at) + 1;
  return nlohmann::json::parse(jsonl.substr(at, jsonl.find('\n', at) - at));
}

TEST_CASE("Events: a door opens, the light dims and the robot is kidnapped where the scenario says") {
  splintr::testing::TempDir dir;
  const std::string base = "seed: 2\nworld: boyd_floor1\nroute: " + Route() + "\nmax_stops: 4\nsim: {webcam: {color: {high_res: false}}}\n" +
                           "splintr: {ridges: {text: {enabled: false}}}\n";
  RunOptions o;
  o.out_dir = dir / "plain";
  RunScenario(LoadScenario(dir.Write("plain.yaml", base)), o);
  o.out_dir = dir / "events";
  const RunResult r = RunScenario(LoadScenario(dir.Write("events.yaml", base +
                                                                             "events:\n"
                                                                             "  - {step: 0, door: door 1101, state: open}\n"
                                                                             "  - {step: 2, light: 0.4}\n"
                                                                             "  - {step: 3, kidnap: {x: 6.0, y: 0.0, yaw: 3.14159}}\n")),
                                  o);
  // Step 0 sees no door of 1101 from the start; step 1 (x = 2) looks left at it, open now.
  CHECK(Slurp(dir / "plain/frames/step_000_right.png") == Slurp(dir / "events/frames/step_000_right.png"));
  CHECK(Slurp(dir / "plain/frames/step_001_left.png") != Slurp(dir / "events/frames/step_001_left.png"));
  // From step 2 on the hallway is darker.
  CHECK(MeanGrey(dir / "events/frames/step_002_right.png") < 0.8 * MeanGrey(dir / "plain/frames/step_002_right.png"));
  // The kidnap: stop 3 is at the kidnap pose, marked, and the scorer sees a kidnap.
  REQUIRE(r.truth.size() == 4);
  CHECK(r.truth[3].kidnapped);
  CHECK(r.truth[3].x == Approx(6.0).margin(1e-3));
  CHECK(r.truth[3].y == Approx(0.0).margin(1e-3));
  CHECK_FALSE(r.truth[2].kidnapped);
  REQUIRE(r.score.kidnaps.size() == 1);
  CHECK(r.score.kidnaps[0].step == 3);
}

TEST_CASE("A bad door name in an event is one clear error before anything runs") {
  splintr::testing::TempDir dir;
  const std::string path = dir.Write("s.yaml", "world: boyd_floor1\nroute: " + Route() +
                                                   "\nevents:\n  - {step: 1, door: door 9999, state: open}\n");
  RunOptions o;
  o.out_dir = dir / "out";
  CHECK_THROWS_WITH(RunScenario(LoadScenario(path), o),
                    Catch::Contains("s.yaml:4") && Catch::Contains("door 9999") && Catch::Contains("no such door"));
  CHECK_FALSE(std::filesystem::exists(dir / "out/map.db"));
}

TEST_CASE("Explore mode drives toward depth for its step budget and stays in the hallway") {
  splintr::testing::TempDir dir;
  const std::string path = dir.Write("e.yaml",
                                     "world: boyd_floor1\nstart: {x: 1.0, y: 0.0, yaw: 0.0}\nexplore: {steps: 4}\n"
                                     "sim: {webcam: {color: {high_res: false}}}\nframes: false\n"
                                     "splintr: {ridges: {text: {enabled: false}}}\n");
  RunOptions o;
  o.out_dir = dir / "out";
  const RunResult r = RunScenario(LoadScenario(path), o);
  REQUIRE(r.truth.size() == 4);
  for (size_t k = 1; k < r.truth.size(); ++k) {
    const double step = std::hypot(r.truth[k].x - r.truth[k - 1].x, r.truth[k].y - r.truth[k - 1].y);
    CHECK(step > 0.5);   // it moved on about a metre
    CHECK(step < 1.3);
    CHECK(std::abs(r.truth[k].y) < 0.8);  // inside the 2 m wide south leg
  }
  CHECK(r.truth.back().x > r.truth.front().x + 2.0);  // down the hallway, the deep direction
}

TEST_CASE("Baselines run on the same steps and write their own results") {
  splintr::testing::TempDir dir;
  const std::string path = dir.Write("b.yaml", "seed: 2\nworld: boyd_floor1\nroute: " + Route() +
                                                   "\nmax_stops: 3\nsim: {webcam: {color: {high_res: false}}}\n"
                                                   "baselines: [keypoint_only, keypoint_count, colour_only]\n"
                                                   "splintr: {ridges: {text: {enabled: false}}}\n");
  RunOptions o;
  o.out_dir = dir / "out";
  const RunResult r = RunScenario(LoadScenario(path), o);
  REQUIRE(r.baselines.size() == 3);
  for (const BaselineResult& b : r.baselines) {
    INFO(b.name);
    CHECK(b.score.steps == 3);
    CHECK(b.score.nodes + b.score.matches == 3);
    const nlohmann::json j = nlohmann::json::parse(Slurp(dir / ("out/baselines/" + b.name + "/score.json")));
    CHECK(j["steps"] == 3);
    const std::string events = Slurp(dir / ("out/baselines/" + b.name + "/events.jsonl"));
    CHECK(std::count(events.begin(), events.end(), '\n') == 3);
  }
  // The keypoint-only baseline compares with the keypoint ridge alone; so does the count
  // baseline, whose keypoint similarity is its raw match count over 100 (capped at 1).
  const std::string kp = Slurp(dir / "out/baselines/keypoint_only/events.jsonl");
  const nlohmann::json e1 = Line(kp, 1);
  REQUIRE_FALSE(e1["scores"].empty());
  CHECK(e1["scores"][0]["ridges"].size() == 1);
  CHECK(e1["scores"][0]["ridges"].contains("keypoint"));
  const nlohmann::json c1 = Line(Slurp(dir / "out/baselines/keypoint_count/events.jsonl"), 1);
  REQUIRE_FALSE(c1["scores"].empty());
  REQUIRE(c1["scores"][0]["ridges"].size() == 1);
  const double matches = c1["scores"][0]["ridges"]["keypoint"].get<double>() * 100;
  CHECK(matches >= 1);
  CHECK((matches == 100 || std::abs(matches - std::round(matches)) < 1e-9));
  CHECK(c1["scores"][0]["total"] == c1["scores"][0]["ridges"]["keypoint"]);  // the only ridge, weight 1
}

TEST_CASE("splintr-sim run exits 1 listing a failed expectation, 0 when all are met") {
  splintr::testing::TempDir dir;
  const std::string base = "seed: 2\nworld: boyd_floor1\nroute: " + Route() +
                           "\nmax_stops: 2\nsim: {webcam: {color: {high_res: false}}}\nframes: false\n"
                           "splintr: {ridges: {text: {enabled: false}}}\n";
  const std::string fail = dir.Write("fail.yaml", base + "expect: {min_recall_at_100p: 0.9, max_false_loop_closures: 5}\n"
                                                         "goals: {min_edge_precision: 0.95}\n");
  const std::string pass = dir.Write("pass.yaml", base + "expect: {max_false_loop_closures: 5}\n");
  auto run = [&](const std::string& scenario, const std::string& out) {
    const std::string cmd = std::string(SPLINTR_BIN_DIR) + "/splintr-sim run " + scenario + " --out " + dir / out +
                            " >" + dir / (out + ".out") + " 2>" + dir / (out + ".err");
    return WEXITSTATUS(std::system(cmd.c_str()));
  };
  CHECK(run(fail, "f") == 1);
  const std::string err = Slurp(dir / "f.err");
  CHECK(err.find("expectations failed") != std::string::npos);
  CHECK(err.find("R@100P") != std::string::npos);
  CHECK(err.find("false loop closures") == std::string::npos);  // the met one is not listed
  CHECK(Slurp(dir / "f.out").find("goal:") != std::string::npos);
  const nlohmann::json ex = nlohmann::json::parse(Slurp(dir / "f/expectations.json"));
  REQUIRE(ex.size() == 3);
  CHECK(run(pass, "p") == 0);
}

// Exhaustive mode, and index mode (issue 15: the candidate index rebuilt from map.db's BoW
// vectors on --resume; K = 2, so the index decides which nodes are compared).
TEST_CASE("A run killed mid-way resumes with --resume to the same map and score as a whole run") {
  const std::string slam = GENERATE(std::string(""), std::string(", slam: {candidates: index, index: {top_k: 2}}"));
  INFO("splintr.slam: " << slam);
  splintr::testing::TempDir dir;
  const std::string path = dir.Write("r.yaml", "seed: 2\nworld: boyd_floor1\nroute: " + Route() +
                                                   "\nmax_stops: 6\nsim: {webcam: {color: {high_res: false}}}\nframes: false\n"
                                                   "baselines: [colour_only]\n"
                                                   "splintr: {ridges: {text: {enabled: false}}" + slam + "}\n");
  RunOptions o;
  o.out_dir = dir / "whole";
  RunScenario(LoadScenario(path), o);
  // The same run in a child process, killed (SIGKILL) once two steps are committed.
  const std::string out = dir / "killed";
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    const std::string exe = std::string(SPLINTR_BIN_DIR) + "/splintr-sim";
    execl(exe.c_str(), exe.c_str(), "run", path.c_str(), "--out", out.c_str(), "--quiet", static_cast<char*>(nullptr));
    _exit(127);
  }
  int committed = 0;
  const splintr::Config config = splintr::Config::Defaults();
  for (int i = 0; i < 1200 && committed < 2; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (!std::filesystem::exists(out + "/map.db")) continue;
    try {
      splintr::slam::MapStore store(out + "/map.db", splintr::slam::MapStore::Mode::kReadOnly, config);
      committed = store.StepCount();
    } catch (const std::exception&) {
      // not created yet
    }
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  REQUIRE(committed >= 2);
  REQUIRE(WIFSIGNALED(status));  // killed before the end
  o.out_dir = out;
  o.resume = true;
  const RunResult r = RunScenario(LoadScenario(path), o);
  CHECK(r.resumed_steps >= 2);
  CHECK(r.resumed_steps < 6);
  // views.jsonl too: the replayed steps' views are recorded as the whole run's (issue 19).
  for (const char* f : {"score.json", "map.dot", "events.jsonl", "truth.jsonl", "retrieval.jsonl", "views.jsonl",
                        "baselines/colour_only/score.json"}) {
    INFO(f);
    CHECK(Slurp(dir / ("whole/" + std::string(f))) == Slurp(out + "/" + f));
  }
  // A resume of another scenario into this directory is refused.
  o.out_dir = out;
  CHECK_THROWS_WITH(RunScenario(LoadScenario(path, {"seed=3"}), o), Catch::Contains("different scenario"));
}

}  // namespace
}  // namespace testbed
