// Scoring a stored SLAM run (testbed/replay.h, `splintr score`): the replay against the
// scorer called directly, truth.json matching, a map made with another configuration, and the
// exact path: a `splintr-sim run` turned into a stored run + truth.json scores to the runner's
// own score.json byte for byte (through the library and through the `splintr` CLI).
#include "testbed/replay.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "../support/input_error.h"
#include "../support/run_tool.h"
#include "../support/slam_run.h"
#include "../support/temp_dir.h"
#include "common/json.h"
#include "sim/world/load.h"
#include "splintr/compare.h"
#include "testbed/runner.h"
#include "testbed/scenario.h"

namespace testbed {
namespace {

namespace fs = std::filesystem;
using splintr::testing::Slurp;

// The retrieval queries and the image-level protocol of a run, computed here from the
// definitions (scorer.h: each step against every node / step older than the window, compared
// in full with the running keypoint mean; ties to the older), independently of the pipeline.
struct Queries {
  std::vector<Retrieval> retrievals;
  std::vector<ImageRetrieval> images;
};
Queries QueriesOf(const splintr::testing::StoredSlamRun& run, int window) {
  Queries q;
  const splintr::slam::FingerprintSimilarity similarity(run.config.core);
  splintr::slam::SlamState state;
  double keypoints = 0;
  for (size_t k = 0; k < run.inputs.size(); ++k) {
    const int step = static_cast<int>(k);
    splintr::CompareContext cc;
    if (k > 0) cc.average_keypoint_count = keypoints / static_cast<double>(k);
    // Against the map's old-enough nodes (each node's best fingerprint).
    Retrieval r;
    r.step = step;
    for (const splintr::slam::MapNode& n : state.map.nodes()) {
      if (n.created_step > step - 1 - window) continue;
      for (const splintr::Fingerprint& fp : n.fingerprints) {
        const double s = splintr::Compare(run.config.core, run.inputs[k], fp, cc).total;
        if (s > r.score) {
          r.score = s;
          r.node = n.id;
        }
      }
    }
    q.retrievals.push_back(r);
    // Against the old-enough steps.
    ImageRetrieval im;
    im.step = step;
    for (int j = 0; j <= step - 1 - window; ++j) {
      const double s = splintr::Compare(run.config.core, run.inputs[k], run.inputs[j], cc).total;
      if (s > im.score) {
        im.score = s;
        im.match_step = j;
      }
    }
    q.images.push_back(im);
    splintr::slam::Step(run.config.slam, similarity, &state, run.inputs[k]);
    const splintr::RidgeData* kp = run.inputs[k].Find("keypoint");
    keypoints += kp ? kp->FeatureCount() : 0;
  }
  return q;
}

// A truth.json (docs/datasets.md §2) of the stored run: its true positions, places 2 m apart along x.
std::string TruthJsonOf(const splintr::testing::StoredSlamRun& run, double tolerance_m, double time_offset = 0) {
  nlohmann::json steps = nlohmann::json::array();
  for (size_t k = 0; k < run.times.size(); ++k) {
    StepTruth t;
    t.step = static_cast<int>(k);
    t.stop = t.step;
    t.x = run.xy[k].first;
    t.y = run.xy[k].second;
    t.place = static_cast<int>(std::lround(t.x / 2));
    t.corridor = "hall";
    nlohmann::json j = t;
    char ts[32];
    std::snprintf(ts, sizeof(ts), "%.6f", run.times[k] + time_offset);
    j["timestamps"] = {nlohmann::json::parse(ts)};
    steps.push_back(j);
  }
  return nlohmann::json{{"format", "splintr-truth/1"},
                        {"views_per_step", 1},
                        {"score", {{"tolerance_m", tolerance_m}, {"exclude_recent_steps", 2}, {"image_level", true}}},
                        {"place_edges", {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 5}}},
                        {"steps", steps}}
      .dump();
}

}  // namespace

TEST_CASE("splintr score library: a stored run against a TUM trajectory scores as ScoreRun on the run itself") {
  splintr::testing::TempDir dir;
  const splintr::testing::StoredSlamRun run = splintr::testing::MakeStoredSlamRun(dir / "run");
  const std::string trajectory = dir.Write("groundtruth.txt", splintr::testing::TumTrajectoryOf(run));
  RunScoreOptions options;
  options.score.exclude_recent_steps = 2;
  ScoringTruth used;
  const ScoredReplay r = ScoreStoredRun(run.dir, trajectory, dir / "out", options, &used);

  // The replay is the run: its events (checked by the replay itself), belief and map (the
  // replay keeps no thumbnails).
  REQUIRE(r.event_lines.size() == run.events.size());
  CHECK(r.state.belief == run.state.belief);
  REQUIRE(r.state.map.size() == run.state.map.size());
  for (int n = 0; n < run.state.map.size(); ++n) {
    CHECK(r.state.map.node(n).created_step == run.state.map.node(n).created_step);
    CHECK(r.state.map.node(n).absorbed_steps == run.state.map.node(n).absorbed_steps);
  }
  CHECK(r.state.map.edges().size() == run.state.map.edges().size());
  CHECK(used.unmatched.empty());
  // The same score from the scorer called directly on the run's own events and state, with
  // the queries computed from their definitions.
  TrajectoryPlaces places = PlacesOf(ReadTumTrajectory(trajectory), options.trajectory.place_spacing_m);
  std::vector<std::optional<double>> times(run.times.begin(), run.times.end());
  const std::vector<StepTruth> truth = TruthFromTrajectory(ReadTumTrajectory(trajectory), times, options.trajectory, &places);
  REQUIRE(truth.size() == run.times.size());
  CHECK(truth[8].x == Approx(4.2));
  CHECK(truth[8].place == 4);  // places 1 m apart: the one at x = 4
  const Queries q = QueriesOf(run, options.score.exclude_recent_steps);
  std::vector<ScoredNode> nodes;
  const Score direct = ScoreRun(run.state, truth, options.score, run.events, places.edges, q.retrievals, &nodes, q.images);
  CHECK(Slurp(dir / "out/score.json") == nlohmann::json(direct).dump(2) + "\n");
  CHECK(Slurp(dir / "out/score_nodes.json") == nlohmann::json(nodes).dump(2) + "\n");
  // A score with something in it: the way back (x 8.2, 6.2, 4.2) revisits three places; with
  // the window of 2, steps 3-8 are image-level queries, and steps 7 and 8 have an old-enough
  // step within 1.5 m (step 6's nearest old-enough step, x = 6, is 2.2 m away).
  CHECK(direct.steps == 9);
  CHECK(direct.revisits == 3);
  CHECK(direct.image.queries == 6);
  CHECK(direct.image.queries_with_revisit == 2);
  // The page: the trajectory and its places in the data, the map's nodes on them.
  const std::string page = Slurp(dir / "out/report.html");
  CHECK(page.find("\"trajectory\":[[0.0,0.0]") != std::string::npos);
  CHECK(page.find("data:image/jpeg;base64,") != std::string::npos);  // the steps' images
}

TEST_CASE("splintr score library: steps off the trajectory are unscored, none on it is an error") {
  splintr::testing::TempDir dir;
  const splintr::testing::StoredSlamRun run = splintr::testing::MakeStoredSlamRun(dir / "run");
  // The trajectory starts after step 1.
  const std::string late = dir.Write("late.txt", splintr::testing::TumTrajectoryOf(run, 100.6));
  ScoringTruth used;
  const ScoredReplay r = ScoreStoredRun(run.dir, late, dir / "out", RunScoreOptions{}, &used);
  CHECK(used.unmatched == std::vector<int>{0, 1});
  CHECK(used.steps.size() == 7);
  CHECK(r.score.steps == 7);  // the truthless steps are not scored
  CHECK(r.state.belief.step == 8);  // but replayed
  // A trajectory of another time: nothing matches.
  const std::string other = dir.Write("other.txt", "# ground truth trajectory\n5.0 0 0 0 0 0 0 1\n6.0 1 0 0 0 0 0 1\n");
  const common::InputError e =
      splintr::testing::InputErrorOf([&] { ScoreStoredRun(run.dir, other, dir / "out2", RunScoreOptions{}); }, "other");
  CHECK(e.file() == other);
  CHECK(e.problem().find("no step of the run lies on the trajectory") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "out2/score.json"));
}

TEST_CASE("splintr score library: truth.json is exact, its score options the defaults, mismatched steps are errors") {
  splintr::testing::TempDir dir;
  const splintr::testing::StoredSlamRun run = splintr::testing::MakeStoredSlamRun(dir / "run");
  const std::string truth_file = dir.Write("truth.json", TruthJsonOf(run, 1.0));
  // The file's score options, then a flag's.
  RunScoreOptions o = LoadRunScoreOptions(truth_file, YAML::Node(), "<arguments>");
  CHECK(o.score.tolerance_m == 1.0);
  CHECK(o.score.exclude_recent_steps == 2);
  o = LoadRunScoreOptions(truth_file, YAML::Load("score: {tolerance_m: 2}"), "<arguments>");
  CHECK(o.score.tolerance_m == 2.0);
  CHECK(o.score.exclude_recent_steps == 2);
  const common::InputError bad = splintr::testing::InputErrorOf(
      [&] { LoadRunScoreOptions(truth_file, YAML::Load("score: {tolerance_m: -1}"), "<arguments>"); }, "tolerance");
  CHECK(bad.problem().find("score.tolerance_m = -1") != std::string::npos);

  // Every field of the file reaches the scorer (the corridor, the places, the edges).
  o = LoadRunScoreOptions(truth_file, YAML::Node(), "<arguments>");
  ScoringTruth used;
  ScoreStoredRun(run.dir, truth_file, dir / "out", o, &used);
  REQUIRE(used.steps.size() == 9);
  CHECK(used.steps[6].place == 4);
  CHECK(used.steps[6].corridor == "hall");
  CHECK(used.place_edges.size() == 5);
  const Queries q = QueriesOf(run, 2);
  std::vector<ScoredNode> nodes;
  const Score direct = ScoreRun(run.state, used.steps, o.score, run.events, used.place_edges, q.retrievals, &nodes, q.images);
  CHECK(Slurp(dir / "out/score.json") == nlohmann::json(direct).dump(2) + "\n");
  CHECK(direct.corridors.size() == 1);

  // Steps that are not the run's (timestamps shifted by 1 ms).
  const std::string shifted = dir.Write("shifted.json", TruthJsonOf(run, 1.0, 0.001));
  const common::InputError e =
      splintr::testing::InputErrorOf([&] { ScoreStoredRun(run.dir, shifted, dir / "out2", o); }, "shifted");
  CHECK(e.file() == shifted);
  CHECK(e.field() == "steps");
  CHECK(e.value() == "100.000000");
  // A malformed entry names its index and field.
  nlohmann::json j = nlohmann::json::parse(TruthJsonOf(run, 1.0));
  j["steps"][3]["x"] = "far";
  const std::string malformed = dir.Write("malformed.json", j.dump());
  const common::InputError m =
      splintr::testing::InputErrorOf([&] { ScoreStoredRun(run.dir, malformed, dir / "out2", o); }, "malformed");
  CHECK(m.file() == malformed);
  CHECK(m.field() == "steps[3].x");
}

TEST_CASE("splintr score library: a map made with another configuration is refused") {
  splintr::testing::TempDir dir;
  const splintr::testing::StoredSlamRun run = splintr::testing::MakeStoredSlamRun(dir / "run");
  const std::string trajectory = dir.Write("groundtruth.txt", splintr::testing::TumTrajectoryOf(run));
  // Another comparison threshold: the replayed events' match flags differ.
  splintr::slam::SlamConfig other = splintr::slam::SlamConfig::FromYaml(
      YAML::Load("compare: {threshold: 0.99}\n"
                 "ridges: {object: {enabled: false}, lines: {enabled: false}, text: {enabled: false}}"),
      "test");
  std::ofstream(dir / "run/config.yaml") << other.ToYaml();
  const common::InputError e =
      splintr::testing::InputErrorOf([&] { ScoreStoredRun(run.dir, trajectory, dir / "out", RunScoreOptions{}); }, "config");
  CHECK(e.file() == dir / "run/map.db");
  CHECK(e.field().rfind("events[", 0) == 0);
  CHECK(e.problem().find("another configuration") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "out/score.json"));
}

TEST_CASE("splintr score: a splintr-sim run as a stored run + truth.json gives the runner's score.json byte for byte") {
  splintr::testing::TempDir dir;
  const std::string scenario_file = dir.Write(
      "short.yaml", std::string("seed: 3\nworld: boyd_floor1\nroute: ") + SPLINTR_SOURCE_DIR +
                        "/assets/routes/boyd_floor1_loop.yaml\nmax_stops: 5\nprofiles: [thesis]\n"
                        "score: {exclude_recent_steps: 1}\n");
  const Scenario s = LoadScenario(scenario_file);
  RunOptions ro;
  ro.out_dir = dir / "sim";
  RunScenario(s, ro);

  // The run as `splintr slam` would have written it (config.yaml, steps.jsonl beside map.db),
  // its truth.jsonl as truth.json (docs/datasets.md §2), each step keyed by a timestamp.
  const fs::path sim = dir / "sim";
  std::ofstream(sim / "config.yaml") << s.splintr.ToYaml();
  nlohmann::json truth = {{"format", "splintr-truth/1"},
                          {"views_per_step", 2},
                          {"score", {{"tolerance_m", s.score.tolerance_m},
                                     {"exclude_recent_steps", s.score.exclude_recent_steps},
                                     {"image_level", s.score.image_level}}},
                          {"place_edges", sim::LoadWorld(s.world).truth.edges},
                          {"steps", nlohmann::json::array()}};
  std::string steps;
  int k = 0;
  for (nlohmann::json t : common::ReadJsonLines((sim / "truth.jsonl").string(), true)) {
    char ts[32];
    std::snprintf(ts, sizeof(ts), "%.6f", 12.5 + 1.25 * k);
    t["timestamps"] = {nlohmann::json::parse(ts), nlohmann::json::parse(ts).get<double>() + 0.1};
    truth["steps"].push_back(t);
    char name[64];
    std::snprintf(name, sizeof(name), "frames/step_%03d_left.png", k);
    steps += nlohmann::json{{"step", k}, {"timestamp", nlohmann::json::parse(ts)}, {"images", {name}},
                            {"hi_images", nlohmann::json::array()}, {"source", "steps"}}
                 .dump() +
             "\n";
    ++k;
  }
  REQUIRE(k == 5);
  std::ofstream(sim / "steps.jsonl") << steps;
  const std::string truth_file = dir.Write("truth.json", truth.dump());

  // Through the library and through the CLI.
  const RunScoreOptions o = LoadRunScoreOptions(truth_file, YAML::Node(), "<arguments>");
  ScoreStoredRun(sim.string(), truth_file, dir / "lib", o);
  CHECK(Slurp(dir / "lib/score.json") == Slurp(sim / "score.json"));
  CHECK(Slurp(dir / "lib/score_nodes.json") == Slurp(sim / "score_nodes.json"));
  const splintr::testing::ToolResult cli = splintr::testing::RunTool(
      std::string(SPLINTR_BIN_DIR) + "/splintr score --run " + sim.string() + " --truth " + truth_file + " --out " +
          (dir / "cli"),
      dir);
  INFO(cli.err);
  REQUIRE(cli.code == 0);
  CHECK(Slurp(dir / "cli/score.json") == Slurp(sim / "score.json"));
  CHECK(Slurp(dir / "cli/score_nodes.json") == Slurp(sim / "score_nodes.json"));
  // A flag overrides the file's tolerance: another score.
  const splintr::testing::ToolResult tight = splintr::testing::RunTool(
      std::string(SPLINTR_BIN_DIR) + "/splintr score --run " + sim.string() + " --truth " + truth_file +
          " --tolerance-m 0.1 --out " + (dir / "tight"),
      dir);
  REQUIRE(tight.code == 0);
  CHECK(Slurp(dir / "tight/score.json") != Slurp(sim / "score.json"));
}

}  // namespace testbed
