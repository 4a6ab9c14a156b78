// Sweep aggregation (issue 16) on hand-made sweep directories: grouping by configuration,
// mean / sample standard deviation / worst per measure, methods from profiles/ and
// baselines/, run timing, unfinished tasks. Expectations are computed here from the values
// written, never copied from an output.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>

#include <nlohmann/json.hpp>

#include "../support/temp_dir.h"
#include "common/json.h"
#include "testbed/sweep_aggregate.h"

namespace testbed {
namespace {

namespace fs = std::filesystem;
using splintr::testing::TempDir;

double Mean(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / v.size(); }
double SampleStd(const std::vector<double>& v) {
  const double m = Mean(v);
  double ss = 0;
  for (double x : v) ss += (x - m) * (x - m);
  return std::sqrt(ss / (v.size() - 1));
}

const MeasureStats& Get(const std::vector<MeasureStats>& ms, const std::string& name) {
  for (const MeasureStats& m : ms) {
    if (m.name == name) return m;
  }
  FAIL("no measure " << name);
  return ms.front();
}

TEST_CASE("Summarize gives the mean, the sample standard deviation and the worst value", "[sweep][aggregate]") {
  const std::vector<double> v{0.2, 0.9, 0.5, 0.4};
  const MeasureStats up = Summarize("r", v, true);
  CHECK(up.n == 4);
  CHECK(up.mean == Approx(Mean(v)));
  CHECK(up.stddev == Approx(SampleStd(v)));
  CHECK(up.worst == Approx(0.2));
  const MeasureStats down = Summarize("p", v, false);
  CHECK(down.worst == Approx(0.9));
  const MeasureStats one = Summarize("x", {3.0}, true);
  CHECK(one.stddev == 0);
  CHECK(one.worst == 3.0);
  CHECK(Summarize("none", {}, true).n == 0);
}

TEST_CASE("a sweep's scores are grouped by configuration and summarised per method", "[sweep][aggregate]") {
  TempDir dir;
  const std::string out = dir.path();
  // Two configurations x three seeds; the second configuration's seed 3 never finished.
  std::vector<SweepTask> tasks;
  for (int c = 0; c < 2; ++c) {
    for (int seed = 1; seed <= 3; ++seed) {
      SweepTask t;
      t.id = "cfg" + std::to_string(c) + "-s" + std::to_string(seed);
      t.scenario = "/s/tiny.yaml";
      t.scenario_entry = "tiny.yaml";
      t.seed = seed;
      t.overrides = {"splintr.compare.threshold=" + std::string(c == 0 ? "0.6" : "0.7")};
      t.config = "config" + std::to_string(c);
      tasks.push_back(t);
    }
  }
  WriteTasks(out, tasks);
  // Hand-made values per task (index = 3 * config + seed - 1).
  const std::vector<double> r100 = {0.25, 0.5, 1.0, 0.125, 0.375, 0.0};
  const std::vector<double> ppn = {1.5, 1.0, 2.5, 3.0, 1.25, 0.0};
  const std::vector<int> false_loops = {0, 2, 1, 4, 0, 0};
  const std::vector<double> wall = {10, 14, 12, 30, 20, 0};
  const std::vector<int> steps = {4, 4, 4, 5, 5, 0};
  const std::vector<double> baseline_r100 = {0.0, 0.1, 0.2, 0.3, 0.4, 0.0};
  for (size_t i = 0; i < tasks.size(); ++i) {
    if (i == 5) continue;  // unfinished: no score
    const std::string td = TaskDir(out, tasks[i]);
    fs::create_directories(td + "/baselines/keypoint_only");
    Score s;
    s.recall_at_100p = r100[i];
    s.places_per_node = ppn[i];
    s.false_loop_closures.resize(false_loops[i]);
    if (i == 0) s.kidnaps.push_back(KidnapScore{.step = 3, .relocalized = true, .steps_to_relocalize = 2});
    if (i == 1) s.kidnaps.push_back(KidnapScore{.step = 3, .relocalized = false});
    common::WriteJsonFile(td + "/score.json", nlohmann::json(s));
    Score b;
    b.recall_at_100p = baseline_r100[i];
    common::WriteJsonFile(td + "/baselines/keypoint_only/score.json", nlohmann::json(b));
    common::WriteJsonFile(td + "/timing.json", nlohmann::json{{"wall_seconds", wall[i]}, {"steps", steps[i]}});
    WriteTaskStatus(out, tasks[i], 0);
  }
  // A partial score (a killed writer) in the unfinished task does not count.
  fs::create_directories(TaskDir(out, tasks[5]));
  std::ofstream(TaskScorePath(out, tasks[5])) << "{\"steps\": 4, \"nod";

  const SweepAggregate a = AggregateSweep(out);
  CHECK(a.tasks == 6);
  CHECK(a.finished == 5);
  REQUIRE(a.configs.size() == 2);
  const ConfigAggregate& c0 = a.configs[0];
  const ConfigAggregate& c1 = a.configs[1];
  CHECK(c0.config == "config0");
  CHECK(c0.overrides == tasks[0].overrides);
  CHECK(c0.tasks == 3);
  CHECK(c0.finished == 3);
  CHECK(c1.finished == 2);
  CHECK(c1.seeds == std::vector<int>{1, 2});
  CHECK(c1.unfinished == std::vector<std::string>{tasks[5].id});
  REQUIRE(c0.methods.size() == 2);
  CHECK(c0.methods[0].method == "splintr thesis");
  CHECK(c0.methods[1].method == "keypoint_only");

  // Config 0, the thesis profile: tasks 0..2.
  const std::vector<double> r0(r100.begin(), r100.begin() + 3), p0(ppn.begin(), ppn.begin() + 3);
  const MeasureStats& m_r = Get(c0.methods[0].measures, "recall_at_100p");
  CHECK(m_r.n == 3);
  CHECK(m_r.mean == Approx(Mean(r0)));
  CHECK(m_r.stddev == Approx(SampleStd(r0)));
  CHECK(m_r.worst == Approx(*std::min_element(r0.begin(), r0.end())));
  CHECK(m_r.values == r0);  // every task's value, in tasks.jsonl order (the page's dots)
  CHECK(c0.methods[0].pr_curves.size() == 3);  // one PR sweep per finished task
  const MeasureStats& m_p = Get(c0.methods[0].measures, "places_per_node");
  CHECK(m_p.mean == Approx(Mean(p0)));
  CHECK(m_p.worst == Approx(*std::max_element(p0.begin(), p0.end())));  // lower is better
  const MeasureStats& m_f = Get(c0.methods[0].measures, "false_loop_closures");
  CHECK(m_f.mean == Approx((false_loops[0] + false_loops[1] + false_loops[2]) / 3.0));
  CHECK(m_f.worst == *std::max_element(false_loops.begin(), false_loops.begin() + 3));
  // Relocalization only where there was a kidnap: tasks 0 (relocalized) and 1 (not).
  const MeasureStats& m_k = Get(c0.methods[0].measures, "kidnaps_relocalized");
  CHECK(m_k.n == 2);
  CHECK(m_k.mean == Approx(0.5));
  CHECK(m_k.worst == 0);
  CHECK(Get(c0.methods[0].measures, "steps_to_relocalize").n == 1);
  CHECK(Get(c0.methods[0].measures, "steps_to_relocalize").mean == 2);
  // No image-level protocol in these scores: no value.
  CHECK(Get(c0.methods[0].measures, "image.recall_at_100p").n == 0);
  // The baseline's own scores.
  const std::vector<double> b0(baseline_r100.begin(), baseline_r100.begin() + 3);
  CHECK(Get(c0.methods[1].measures, "recall_at_100p").mean == Approx(Mean(b0)));
  // Config 1 over its two finished tasks.
  const std::vector<double> r1(r100.begin() + 3, r100.begin() + 5);
  CHECK(Get(c1.methods[0].measures, "recall_at_100p").mean == Approx(Mean(r1)));
  CHECK(Get(c1.methods[0].measures, "recall_at_100p").stddev == Approx(SampleStd(r1)));
  // Run timing from timing.json.
  const std::vector<double> per_step0{wall[0] / steps[0], wall[1] / steps[1], wall[2] / steps[2]};
  CHECK(Get(c0.run, "seconds_per_step").mean == Approx(Mean(per_step0)));
  CHECK(Get(c0.run, "wall_seconds").worst == Approx(14));

  // sweep.json carries the same numbers; the table one row per configuration and method.
  const nlohmann::json j = a;
  CHECK(j["configs"][0]["methods"][0]["measures"][0]["name"] == "recall_at_100p");
  CHECK(j["configs"][0]["methods"][0]["measures"][0]["mean"].get<double>() == Approx(Mean(r0)));
  CHECK(j["configs"][1]["unfinished"].size() == 1);
  const std::string table = AggregateTable(a);
  int rows = 0;
  for (size_t p = table.find("| tiny.yaml |"); p != std::string::npos; p = table.find("| tiny.yaml |", p + 1)) ++rows;
  CHECK(rows == 4);
  char cell[64];
  std::snprintf(cell, sizeof cell, "%.3f ± %.3f (%.3f)", Mean(r0), SampleStd(r0), 0.25);
  CHECK(table.find(cell) != std::string::npos);
  CHECK(table.find("5 of 6 tasks finished") != std::string::npos);
  CHECK(table.find("| 2/3 |") != std::string::npos);
  // Relocalized within the default 3 steps, pooled: task 0's kidnap (2 steps) of two.
  CHECK(a.options.relocalize_within_steps == 3);
  CHECK(c0.methods[0].kidnaps_onto_mapped == 2);
  CHECK(c0.methods[0].relocalized_in_time == 1);
  CHECK(table.find("| 1/2 (0.50) |") != std::string::npos);
  CHECK(j["configs"][0]["methods"][0]["relocalized_in_time"] == 1);
  CHECK(j["options"]["relocalize_within_steps"] == 3);
}

TEST_CASE("kidnaps relocalized in time: the bound, pooled counts, the route's mapped ground", "[sweep][aggregate]") {
  TempDir dir;
  const std::string out = dir.path();
  std::vector<SweepTask> tasks;
  for (int seed = 1; seed <= 2; ++seed) {
    SweepTask t;
    t.id = "k-s" + std::to_string(seed);
    t.scenario = "/s/k.yaml";
    t.scenario_entry = "k.yaml";
    t.seed = seed;
    t.config = "k";
    tasks.push_back(t);
  }
  WriteTasks(out, tasks);
  // Task 1 (with its ground truth): steps 0..35 one metre apart along x; the kidnaps at steps
  // 10, 12, 14 and 30 land at x = 1 (passed at step 1), the one at 20 1 m beside step 5, the
  // one at 33 at x = 100 (never passed). Its score: relocalized after 0, 3 and 4 steps (10, 12, 14), not (20), at once but
  // marked off this method's map (30), not and marked onto it (33).
  Score s1;
  s1.kidnaps = {KidnapScore{.step = 10, .relocalized = true, .steps_to_relocalize = 0},
                KidnapScore{.step = 12, .relocalized = true, .steps_to_relocalize = 3},
                KidnapScore{.step = 14, .relocalized = true, .steps_to_relocalize = 4},
                KidnapScore{.step = 20, .relocalized = false},
                KidnapScore{.step = 30, .relocalized = true, .steps_to_relocalize = 0, .onto_mapped = false},
                KidnapScore{.step = 33, .relocalized = false}};
  std::vector<nlohmann::json> truth;
  for (int k = 0; k <= 35; ++k) {
    StepTruth t;
    t.step = t.stop = k;
    t.kidnapped = k == 10 || k == 12 || k == 14 || k == 20 || k == 30 || k == 33;
    t.x = k == 33 ? 100.0 : k == 20 ? 5.0 : t.kidnapped ? 1.0 : static_cast<double>(k);
    t.y = k == 20 ? 1.0 : 0.0;  // 1 m beside step 5
    truth.push_back(t);
  }
  // Task 2 (no truth.jsonl: the score's onto_mapped decides): relocalized after 1 step.
  Score s2;
  s2.kidnaps.push_back(KidnapScore{.step = 5, .relocalized = true, .steps_to_relocalize = 1});
  for (size_t i = 0; i < 2; ++i) {
    fs::create_directories(TaskDir(out, tasks[i]));
    common::WriteJsonFile(TaskScorePath(out, tasks[i]), nlohmann::json(i == 0 ? s1 : s2));
    WriteTaskStatus(out, tasks[i], 1);
  }
  common::WriteJsonLines(TaskDir(out, tasks[0]) + "/truth.jsonl", truth);
  const auto method = [&](const SweepAggregate& a) { return a.configs.at(0).methods.at(0); };
  const MethodAggregate m3 = method(AggregateSweep(out));  // default: within 3
  CHECK(m3.kidnaps_onto_mapped == 6);  // task 1: 10, 12, 14, 20, 30 (not 33); task 2: 5
  CHECK(m3.relocalized_in_time == 4);  // 10 (0 steps), 12 (3), 30 (0), task 2's (1)
  CHECK(Get(m3.measures, "kidnaps_relocalized_in_time").values == std::vector<double>{3.0 / 5.0, 1.0});
  // The method-relative share keeps its own denominator: task 1's 10, 12, 14, 20, 33.
  CHECK(Get(m3.measures, "kidnaps_relocalized").values == std::vector<double>{3.0 / 5.0, 1.0});
  CHECK(method(AggregateSweep(out, AggregateOptions{.relocalize_within_steps = 0})).relocalized_in_time == 2);
  // The tolerance is the run's own (its saved scenario.yaml): at 0.5 m the landing 1 m beside
  // step 5 (step 20's) is off the route; those at x = 1 stay on it (step 1 is exactly there).
  std::ofstream(TaskDir(out, tasks[0]) + "/scenario.yaml") << "score: {tolerance_m: 0.5}\n";
  CHECK(method(AggregateSweep(out)).kidnaps_onto_mapped == 5);
  CHECK(method(AggregateSweep(out)).relocalized_in_time == 4);
  // Read through ScoreOptions' own visitor: a value out of its range names the file and key.
  std::ofstream(TaskDir(out, tasks[0]) + "/scenario.yaml") << "score: {tolerance_m: 50}\n";
  CHECK_THROWS_WITH(AggregateSweep(out), Catch::Contains("scenario.yaml") && Catch::Contains("tolerance_m") &&
                                             Catch::Contains("50"));
  fs::remove(TaskDir(out, tasks[0]) + "/scenario.yaml");

  // The bound from the sweep file's copy; a bad value names the file and the key.
  CHECK(AggregateOptionsOf(out).relocalize_within_steps == 3);  // no sweep.yaml: the default
  std::ofstream(out + "/sweep.yaml") << "scenarios: [k.yaml]\naggregate: {relocalize_within_steps: 4}\n";
  CHECK(AggregateOptionsOf(out).relocalize_within_steps == 4);
  CHECK(method(AggregateSweep(out, AggregateOptionsOf(out))).relocalized_in_time == 5);
  std::ofstream(out + "/sweep.yaml") << "aggregate: {relocalize_within_steps: -1}\n";
  CHECK_THROWS_WITH(AggregateOptionsOf(out), Catch::Contains("sweep.yaml") && Catch::Contains("relocalize_within_steps") &&
                                                 Catch::Contains("-1"));
  std::ofstream(out + "/sweep.yaml") << "aggregate: {within: 3}\n";
  CHECK_THROWS_WITH(AggregateOptionsOf(out), Catch::Contains("aggregate.within"));
}

}  // namespace
}  // namespace testbed
