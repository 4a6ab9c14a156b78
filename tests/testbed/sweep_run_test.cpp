// `splintr-sim sweep` and `aggregate` end to end (issue 16): a real 4-task local sweep of the
// tiny scenario (tests/data/sweep/tiny.yaml: 4 stops, seconds per task), a sweep killed with
// SIGKILL and run again, a failing task, and bad input (one stderr line, exit 2).
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include <nlohmann/json.hpp>

#include "../support/run_tool.h"
#include "../support/temp_dir.h"
#include "common/json.h"
#include "common/process.h"
#include "testbed/sweep.h"
#include "testbed/sweep_aggregate.h"

namespace testbed {
namespace {

namespace fs = std::filesystem;
using splintr::testing::RunTool;
using splintr::testing::Slurp;
using splintr::testing::TempDir;

const std::string kSim = std::string(SPLINTR_BIN_DIR) + "/splintr-sim";
const std::string kSweep = std::string(SPLINTR_SOURCE_DIR) + "/tests/data/sweep/tiny_sweep.yaml";

// How often `needle` occurs in `text`.
int Count(const std::string& text, const std::string& needle) {
  int n = 0;
  for (size_t p = text.find(needle); p != std::string::npos; p = text.find(needle, p + 1)) ++n;
  return n;
}

// The line a finished `splintr-sim run` prints last (a run that printed it ran to completion).
constexpr const char* kRunCompleted = "report: ";

TEST_CASE("a local sweep runs every task once, skips them when run again, and aggregates", "[sweep][integration]") {
  TempDir dir;
  const std::string out = dir / "sweep";
  const auto r = RunTool(kSim + " sweep " + kSweep + " --out " + out + " --backend local --jobs 2", dir);
  INFO(r.out << r.err);
  REQUIRE(r.code == 0);
  const std::vector<SweepTask> tasks = ReadTasks(out);
  REQUIRE(tasks.size() == 4);
  for (const SweepTask& t : tasks) {
    INFO(t.id);
    CHECK(TaskFinished(out, t));
    const std::string log = Slurp(TaskLogPath(out, t));
    CHECK(Count(log, "=== splintr-sim sweep: local") == 1);
    CHECK(Count(log, kRunCompleted) == 1);
    // The task ran with its seed and override: the expanded scenario says so.
    const std::string expanded = Slurp(TaskDir(out, t) + "/scenario.yaml");
    CHECK(expanded.find("seed: " + std::to_string(t.seed)) != std::string::npos);
    CHECK(!fs::exists(TaskDir(out, t) + "/frames"));  // --no-frames
  }
  CHECK(r.out.find("4 tasks, 4 finished (0 before this run), 4 runs started, 0 failed") != std::string::npos);

  // Again: nothing runs.
  const auto again = RunTool(kSim + " sweep " + kSweep + " --out " + out + " --backend local", dir);
  CHECK(again.code == 0);
  CHECK(again.out.find("4 tasks, 4 finished (4 before this run), 0 runs started") != std::string::npos);
  for (const SweepTask& t : tasks) CHECK(Count(Slurp(TaskLogPath(out, t)), kRunCompleted) == 1);

  // Aggregate: two configurations of two seeds each, the values those scores hold.
  const auto agg = RunTool(kSim + " aggregate " + out, dir);
  INFO(agg.err);
  REQUIRE(agg.code == 0);
  const nlohmann::json j = common::ReadJsonFile(out + "/sweep.json");
  CHECK(j["tasks"] == 4);
  CHECK(j["finished"] == 4);
  REQUIRE(j["configs"].size() == 2);
  for (const nlohmann::json& c : j["configs"]) {
    CHECK(c["finished"] == 2);
    std::vector<double> values;
    for (const SweepTask& t : tasks) {
      if (t.config == c["config"]) values.push_back(common::ReadJsonFile(TaskScorePath(out, t))["places_per_node"]);
    }
    REQUIRE(values.size() == 2);
    const nlohmann::json& m = c["methods"][0]["measures"];
    for (const nlohmann::json& x : m) {
      if (x["name"] == "places_per_node") {
        CHECK(x["mean"].get<double>() == Approx((values[0] + values[1]) / 2));
        CHECK(x["worst"].get<double>() == Approx(std::max(values[0], values[1])));
      }
    }
  }
  CHECK(agg.out.find("splintr.compare.threshold=0.6") != std::string::npos);
  CHECK(agg.out.find("splintr.compare.threshold=0.7") != std::string::npos);
}

TEST_CASE("a sweep killed with SIGKILL resumes by running the same command again", "[sweep][integration]") {
  TempDir dir;
  const std::string out = dir / "sweep";
  fs::create_directories(out);
  // One task at a time, so the kill after the first run ended leaves three to do.
  const pid_t pid = common::SpawnLogged({kSim, "sweep", kSweep, "--out", out, "--backend", "local", "--jobs", "1"},
                                        dir / "first.log");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  auto finished = [&] {
    int n = 0;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(out + "/tasks", ec)) n += fs::exists(e.path() / "exit_status");
    return n;
  };
  while (finished() == 0 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  REQUIRE(finished() >= 1);
  REQUIRE(::kill(pid, SIGKILL) == 0);
  int status = 0;
  ::waitpid(pid, &status, 0);
  CHECK(WIFSIGNALED(status));
  // Its child dies with it (PR_SET_PDEATHSIG); give the kernel a moment to release its lock.
  std::this_thread::sleep_for(std::chrono::seconds(2));
  const std::vector<SweepTask> tasks = ReadTasks(out);
  REQUIRE(tasks.size() == 4);
  std::vector<std::string> done_before;
  for (const SweepTask& t : tasks) {
    if (TaskFinished(out, t)) done_before.push_back(t.id);
  }
  REQUIRE(done_before.size() < tasks.size());  // the kill came mid-way

  const auto r = RunTool(kSim + " sweep " + kSweep + " --out " + out + " --backend local --jobs 2", dir);
  INFO(r.out << r.err);
  REQUIRE(r.code == 0);
  CHECK(r.out.find("(" + std::to_string(done_before.size()) + " before this run)") != std::string::npos);
  for (const SweepTask& t : tasks) {
    INFO(t.id);
    CHECK(TaskFinished(out, t));
    const std::string log = Slurp(TaskLogPath(out, t));
    // No task ran twice to completion; the ones finished before the kill were not started again.
    CHECK(Count(log, kRunCompleted) <= 1);
    if (std::find(done_before.begin(), done_before.end(), t.id) != done_before.end()) {
      CHECK(Count(log, "=== splintr-sim sweep: local") == 1);
    }
  }
}

TEST_CASE("a failing task is reported with its log and the sweep exits 1", "[sweep][integration]") {
  TempDir dir;
  const std::string sweep =
      dir.Write("bad_world.yaml", "scenarios: [" + std::string(SPLINTR_SOURCE_DIR) +
                                      "/tests/data/sweep/tiny.yaml]\nseeds: [1]\ngrid: {world: [no_such_world_x]}\n");
  const auto r = RunTool(kSim + " sweep " + sweep + " --out " + dir / "out" + " --backend local", dir);
  CHECK(r.code == 1);
  CHECK(r.err.find("sweep task tiny-s1-") != std::string::npos);
  CHECK(r.err.find("no_such_world_x") != std::string::npos);  // the log's tail, shown
  CHECK(r.out.find("1 failed") != std::string::npos);
}

TEST_CASE("generated buildings: made once in DIR/worlds, each run as a task, one configuration across them",
          "[sweep][integration]") {
  TempDir dir;
  const std::string sweep = std::string(SPLINTR_SOURCE_DIR) + "/tests/data/sweep/tiny_generated_sweep.yaml";
  const std::string out = dir / "sweep";
  const auto r = RunTool(kSim + " sweep " + sweep + " --out " + out + " --backend local --jobs 2", dir);
  INFO(r.out << r.err);
  REQUIRE(r.code == 0);
  const std::vector<SweepTask> tasks = ReadTasks(out);
  REQUIRE(tasks.size() == 2);
  CHECK(tasks[0].id.rfind("gen_office_5-", 0) == 0);
  CHECK(tasks[1].id.rfind("gen_lab_6-", 0) == 0);
  CHECK(tasks[0].seed == 5);
  CHECK(tasks[0].config == tasks[1].config);  // the buildings are the samples of one configuration
  for (const SweepTask& t : tasks) {
    INFO(t.id);
    CHECK(TaskFinished(out, t));
    CHECK(t.scenario == GeneratedScenarioPath(out, t.id.substr(0, t.id.rfind('-'))));
    // The run drove the generated building, on its generated route.
    const std::string expanded = Slurp(TaskDir(out, t) + "/scenario.yaml");
    CHECK(expanded.find("world: \"" + out + "/worlds/" + t.id.substr(0, t.id.rfind('-')) + "\"") != std::string::npos);
  }
  // The plan is the generator's for that seed and style (the command's bytes).
  const auto g = RunTool(kSim + " generate-world --seed 6 --style lab --size small --name gen_lab_6 --plan-only -o " +
                             dir / "lab6",
                         dir);
  REQUIRE(g.code == 0);
  CHECK(Slurp(dir / "lab6/plan.yaml") == Slurp(out + "/worlds/gen_lab_6/plan.yaml"));
  const auto route = RunTool(kSim + " generate-route --world " + out + "/worlds/gen_lab_6 --seed 6 --kidnaps 1 -o " +
                                 dir / "lab6_route.yaml",
                             dir);
  REQUIRE(route.code == 0);
  CHECK(Slurp(dir / "lab6_route.yaml") == Slurp(out + "/worlds/gen_lab_6/route.yaml"));
  CHECK(Count(r.err, "generated gen_") == 2);
  // Run again: the buildings are kept and the tasks skipped; aggregation gives one row set.
  const auto again = RunTool(kSim + " sweep " + sweep + " --out " + out + " --backend local", dir);
  REQUIRE(again.code == 0);
  CHECK(Count(again.err, "generated gen_") == 0);
  CHECK(again.out.find("2 finished (2 before this run)") != std::string::npos);
  const SweepAggregate a = AggregateSweep(out);
  REQUIRE(a.configs.size() == 1);
  CHECK(a.configs[0].finished == 2);
  CHECK(a.configs[0].seeds == std::vector<int>{5, 6});
  // An edited route option makes the buildings again (same plan, another route), once.
  std::string edited = Slurp(sweep);
  const std::string from = "kidnaps: 1}", to = "kidnaps: 0}";
  REQUIRE(edited.find(from) != std::string::npos);
  edited.replace(edited.find(from), from.size(), to);
  edited.replace(edited.find("scenario: tiny_generated.yaml"), std::string("scenario: tiny_generated.yaml").size(),
                 "scenario: " + std::string(SPLINTR_SOURCE_DIR) + "/tests/data/sweep/tiny_generated.yaml");
  const SweepSpec no_kidnaps = LoadSweep(dir.Write("no_kidnaps.yaml", edited));
  const std::string route_before = Slurp(out + "/worlds/gen_lab_6/route.yaml");
  CHECK(GenerateSweepWorlds(no_kidnaps, out) == 2);
  CHECK(Slurp(out + "/worlds/gen_lab_6/route.yaml") != route_before);
  CHECK(GenerateSweepWorlds(no_kidnaps, out) == 0);
}

TEST_CASE("bad sweep input is one stderr line and exit 2", "[sweep][integration]") {
  TempDir dir;
  const std::string bad = dir.Write("bad.yaml", "scenarios: [" + std::string(SPLINTR_SOURCE_DIR) +
                                                    "/tests/data/sweep/tiny.yaml]\nseeds: [1, 1]\n");
  const auto r = RunTool(kSim + " sweep " + bad + " --out " + dir / "out", dir);
  CHECK(r.code == 2);
  CHECK(Count(r.err, "\n") == 1);
  CHECK(r.err.find("bad.yaml:2") != std::string::npos);
  CHECK(r.err.find("seeds") != std::string::npos);
  // The Slurm backend without sbatch on PATH.
  const auto s = RunTool("env PATH=/nonexistent " + kSim + " sweep " + kSweep + " --out " + dir / "s" + " --backend slurm",
                         dir);
  CHECK(s.code == 2);
  CHECK(Count(s.err, "\n") == 1);
  CHECK(s.err.find("sbatch") != std::string::npos);
  // A generated entry with a style the generator does not know.
  const std::string bad_gen = dir.Write("bad_gen.yaml", "generated:\n  seeds: [1]\n  styles: [office, castle]\n  scenario: " +
                                                            std::string(SPLINTR_SOURCE_DIR) + "/tests/data/sweep/tiny_generated.yaml\n");
  const auto g = RunTool(kSim + " sweep " + bad_gen + " --out " + dir / "g", dir);
  CHECK(g.code == 2);
  CHECK(Count(g.err, "\n") == 1);
  CHECK(g.err.find("generated.styles[1]") != std::string::npos);
  CHECK(g.err.find("castle") != std::string::npos);
  // Two generated entries sharing a building (same style and seed).
  const std::string shared = dir.Write("shared.yaml", "generated:\n  - {seeds: [1], scenario: " + std::string(SPLINTR_SOURCE_DIR) +
                                                          "/tests/data/sweep/tiny_generated.yaml}\n  - {seeds: [1, 2], scenario: " +
                                                          std::string(SPLINTR_SOURCE_DIR) + "/tests/data/sweep/tiny_generated.yaml}\n");
  const auto sh = RunTool(kSim + " sweep " + shared + " --out " + dir / "sh", dir);
  CHECK(sh.code == 2);
  CHECK(Count(sh.err, "\n") == 1);
  CHECK(sh.err.find("gen_office_1") != std::string::npos);
  // aggregate --relocalize-within out of range (also -1, which once meant "the default").
  for (const char* n : {"-1", "1001"}) {
    const auto w = RunTool(kSim + " aggregate " + dir / "nothing" + " --relocalize-within " + n, dir);
    CHECK(w.code == 2);
    CHECK(w.err.find("relocalize") != std::string::npos);
  }
  // aggregate of a directory that is no sweep.
  const auto a = RunTool(kSim + " aggregate " + dir / "nothing", dir);
  CHECK(a.code == 2);
  CHECK(a.err.find("tasks.jsonl") != std::string::npos);
}

}  // namespace
}  // namespace testbed
