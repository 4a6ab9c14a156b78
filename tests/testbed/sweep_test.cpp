// Sweeps (issue 16) without running a scenario: sweep files and their errors, the expansion
// into tasks (grid product, stable ids), the task list, what "finished" means, the Slurm job
// script, and the Slurm backend's submit/follow/retry logic against fake Slurm tools.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "../support/input_error.h"
#include "../support/temp_dir.h"
#include "common/errors.h"
#include "common/file.h"
#include "common/json.h"
#include "common/process.h"
#include "testbed/scenario.h"
#include "testbed/scorer.h"
#include "testbed/sweep.h"

namespace testbed {
namespace {

namespace fs = std::filesystem;
using splintr::testing::TempDir;

// A scenario that loads (its route is only read by a run).
constexpr const char* kScenario = "route: r.yaml\nseed: 1\nprofiles: [thesis]\nbaselines: []\n";

// The InputError of loading `yaml` as a sweep file (beside a loadable scenario s.yaml).
common::InputError SweepError(const TempDir& dir, const std::string& yaml) {
  dir.Write("s.yaml", kScenario);
  const std::string path = dir.Write("sweep.yaml", yaml);
  return splintr::testing::InputErrorOf([&] { LoadSweep(path); }, yaml);
}

// Writes a score.json for task `t` of sweep dir `dir` (a default Score with `recall_at_100p`)
// and, as a backend does when the run has ended, its exit status (none when `status` < 0).
void WriteScore(const std::string& dir, const SweepTask& t, double recall_at_100p = 0.5, int status = 0) {
  fs::create_directories(TaskDir(dir, t));
  Score s;
  s.recall_at_100p = recall_at_100p;
  common::WriteJsonFile(TaskScorePath(dir, t), nlohmann::json(s));
  if (status >= 0) WriteTaskStatus(dir, t, status);
}

TEST_CASE("a sweep file expands into the Cartesian product of scenarios, grid values and seeds", "[sweep]") {
  TempDir dir;
  dir.Write("a.yaml", kScenario);
  dir.Write("b.yaml", std::string(kScenario) + "max_stops: 3\n");
  const std::string path = dir.Write("sweep.yaml", R"(
scenarios: [a.yaml, b.yaml]
seeds: {from: 3, to: 5}
grid:
  splintr.compare.threshold: [0.6, 0.7]
  profiles: [[thesis], [thesis, verified]]
local: {jobs: 3}
slurm: {partition: short, retries: 2, max_parallel: 4}
)");
  const SweepSpec spec = LoadSweep(path);
  CHECK(spec.seeds == std::vector<int>{3, 4, 5});
  REQUIRE(spec.grid.size() == 2);
  CHECK(spec.grid[0].key == "splintr.compare.threshold");
  CHECK(spec.grid[1].values == std::vector<std::string>{"[thesis]", "[thesis, verified]"});
  CHECK(spec.local.jobs == 3);
  CHECK(spec.slurm.partition == "short");
  CHECK(spec.slurm.retries == 2);
  CHECK(spec.slurm.cpus_per_task == SlurmBackendOptions{}.cpus_per_task);  // default kept

  const std::vector<SweepTask> tasks = ExpandSweep(spec);
  REQUIRE(tasks.size() == 2u * 2u * 2u * 3u);
  // Nesting: scenario, then the grid (first axis slowest), then the seed.
  CHECK(tasks[0].scenario_entry == "a.yaml");
  CHECK(tasks[0].seed == 3);
  CHECK(tasks[1].seed == 4);
  CHECK(tasks[0].overrides == std::vector<std::string>{"splintr.compare.threshold=0.6", "profiles=[thesis]"});
  CHECK(tasks[3].overrides == std::vector<std::string>{"splintr.compare.threshold=0.6", "profiles=[thesis, verified]"});
  CHECK(tasks[6].overrides[0] == "splintr.compare.threshold=0.7");
  CHECK(tasks[12].scenario_entry == "b.yaml");
  CHECK(tasks[12].scenario == (fs::path(dir.path()) / "b.yaml").string());
  // Every (scenario, overrides, seed) once; ids unique; one config per (scenario, overrides).
  std::set<std::string> ids, combos;
  std::map<std::string, std::set<int>> seeds_of_config;
  for (const SweepTask& t : tasks) {
    ids.insert(t.id);
    std::string combo = t.scenario_entry + "|" + std::to_string(t.seed);
    for (const std::string& o : t.overrides) combo += "|" + o;
    combos.insert(combo);
    seeds_of_config[t.config].insert(t.seed);
    CHECK(t.id.rfind(fs::path(t.scenario).stem().string() + "-s" + std::to_string(t.seed) + "-", 0) == 0);
  }
  CHECK(ids.size() == tasks.size());
  CHECK(combos.size() == tasks.size());
  CHECK(seeds_of_config.size() == 2u * 2u * 2u);
  for (const auto& [config, seeds] : seeds_of_config) CHECK(seeds == std::set<int>{3, 4, 5});
  // Each grid value reaches the scenario through --set as it was written.
  const Scenario s = LoadScenario(tasks[3].scenario, tasks[3].overrides);
  CHECK(s.splintr.core.compare.threshold == Approx(0.6));
  CHECK(s.profiles == std::vector<std::string>{"thesis", "verified"});
}

TEST_CASE("task ids are stable across expansions and change with the task's content", "[sweep]") {
  TempDir dir;
  dir.Write("a.yaml", kScenario);
  const std::string p1 = dir.Write("one.yaml", "scenarios: [a.yaml]\nseeds: [1, 2]\ngrid: {max_stops: [2, 3]}\n");
  const std::vector<SweepTask> first = ExpandSweep(LoadSweep(p1));
  const std::vector<SweepTask> again = ExpandSweep(LoadSweep(p1));
  REQUIRE(first.size() == 4);
  for (size_t i = 0; i < first.size(); ++i) CHECK(first[i].id == again[i].id);
  // A wider sweep keeps the ids of the tasks it shares (so a grown sweep finds them finished)...
  const std::string p2 = dir.Write("two.yaml", "scenarios: [a.yaml]\nseeds: [1, 2, 3]\ngrid: {max_stops: [2, 3, 4]}\n");
  std::set<std::string> wider;
  for (const SweepTask& t : ExpandSweep(LoadSweep(p2))) wider.insert(t.id);
  CHECK(wider.size() == 9);
  for (const SweepTask& t : first) CHECK(wider.count(t.id) == 1);
  // ... and an edited scenario gives new ids (its old results are not taken for new ones).
  dir.Write("a.yaml", std::string(kScenario) + "light_level: 0.9\n");
  const std::vector<SweepTask> edited = ExpandSweep(LoadSweep(p1));
  for (size_t i = 0; i < first.size(); ++i) {
    CHECK(edited[i].id != first[i].id);
    CHECK(edited[i].config != first[i].config);
  }
  // The hash spreads: ids of neighbouring seeds share no 8-digit suffix.
  CHECK(first[0].id.substr(first[0].id.size() - 8) != first[1].id.substr(first[1].id.size() - 8));
  CHECK(HashHex("a") != HashHex("b"));
  CHECK(HashHex("a").size() == 16);

  // A scenario file name a task id cannot hold: its other characters become '_', and the task
  // list reads back (TaskFromJson checks the id).
  dir.Write("my corridor+1.yaml", kScenario);
  const std::vector<SweepTask> spaced =
      ExpandSweep(LoadSweep(dir.Write("spaced.yaml", "scenarios: [\"my corridor+1.yaml\"]\n")));
  REQUIRE(spaced.size() == 1);
  CHECK(spaced[0].id.rfind("my_corridor+1-s1-", 0) == 0);
  CHECK(TaskFromJson(TaskToJson(spaced[0]), "tasks.jsonl", 1).id == spaced[0].id);
}

TEST_CASE("generated entries: no two share a building, and their tasks count toward the limit", "[sweep][hostile]") {
  TempDir dir;
  dir.Write("g.yaml", kScenario);
  // Seed 3 is an office in both entries (the k-th seed takes styles[k mod n]).
  const std::string twice = dir.Write("twice.yaml",
                                      "generated:\n  - {seeds: [3, 4], styles: [office, lab], scenario: g.yaml}\n"
                                      "  - {seeds: [3], world: {size: medium}, scenario: g.yaml}\n");
  const common::InputError e = splintr::testing::InputErrorOf([&] { ExpandSweep(LoadSweep(twice), dir / "out"); }, twice);
  CHECK_THAT(std::string(e.what()), Catch::Contains("generated[1].seeds") && Catch::Contains("gen_office_3") &&
                                        Catch::Contains("generated[0]"));
  // Different styles for the same seed are different buildings: allowed.
  const std::string apart = dir.Write("apart.yaml",
                                      "generated:\n  - {seeds: [3], styles: [office], scenario: g.yaml}\n"
                                      "  - {seeds: [3], styles: [lab], scenario: g.yaml}\n");
  CHECK(ExpandSweep(LoadSweep(apart), dir / "out").size() == 2);
  // 1000 buildings x 101 grid values is over 10^5 tasks: refused while the grid is expanded.
  std::string big = "generated: {seeds: {from: 1, to: 1000}, scenario: g.yaml}\ngrid:\n  max_stops: [";
  for (int i = 1; i <= 101; ++i) big += (i > 1 ? ", " : "") + std::to_string(i);
  big += "]\n";
  const std::string many = dir.Write("many.yaml", big);
  const common::InputError m = splintr::testing::InputErrorOf([&] { ExpandSweep(LoadSweep(many), dir / "out"); }, many);
  CHECK_THAT(std::string(m.what()), Catch::Contains("100000"));
}

TEST_CASE("bad sweep files are one InputError naming file:line, key and value", "[sweep][hostile]") {
  TempDir dir;
  struct Case {
    std::string yaml, where, field, value;
  };
  for (const Case& c : std::vector<Case>{
           {"scenarios: [s.yaml]\nsedes: [1]\n", "sweep.yaml:2", "sedes", ""},
           {"scenarios: [s.yaml]\nseeds: [1, x]\n", "sweep.yaml:2", "seeds[1]", "x"},
           {"scenarios: [s.yaml]\nseeds: [1, -4]\n", "sweep.yaml:2", "seeds[1]", "-4"},
           {"scenarios: [s.yaml]\nseeds: [1, 1]\n", "sweep.yaml:2", "seeds", "1"},
           {"scenarios: [s.yaml]\nseeds: {from: 5, to: 2}\n", "sweep.yaml:2", "seeds.to", "2"},
           {"scenarios: [s.yaml]\nseeds: {from: 1, upto: 2}\n", "sweep.yaml:2", "seeds.upto", ""},
           {"scenarios: [s.yaml]\nseeds: {from: 0, to: 1000000000}\n", "sweep.yaml:2", "seeds.to", "1000000000"},
           {"scenarios: [s.yaml]\nseeds: 3\n", "sweep.yaml:2", "seeds", "3"},
           {"scenarios: [s.yaml]\ngrid: {splintr.compare.threshold: 0.6}\n", "sweep.yaml:2",
            "grid.splintr.compare.threshold", "0.6"},
           {"scenarios: [s.yaml]\ngrid: {splintr.compare.threshold: []}\n", "sweep.yaml:2",
            "grid.splintr.compare.threshold", ""},
           {"scenarios: [s.yaml]\ngrid:\n  splintr.compare.threshold: [0.6, 0.6]\n", "sweep.yaml:3",
            "grid.splintr.compare.threshold", "0.6"},
           {"scenarios: [s.yaml]\ngrid:\n  seed: [1, 2]\n", "sweep.yaml:3", "grid.seed", ""},
           {"scenarios: [s.yaml]\ngrid:\n  splintr.compare.thresold: [0.6]\n", "sweep.yaml:3",
            "grid.splintr.compare.thresold", "0.6"},
           {"scenarios: [s.yaml]\ngrid:\n  splintr.compare.threshold: [7]\n", "sweep.yaml:3",
            "grid.splintr.compare.threshold", "7"},
           {"scenarios: [s.yaml]\ngrid:\n  max_stops: [two]\n", "sweep.yaml:3", "grid.max_stops", "two"},
           {"scenarios: [missing.yaml]\n", "sweep.yaml:1", "scenarios[0]", "missing.yaml"},
           {"scenarios: [s.yaml, ./s.yaml]\n", "sweep.yaml:1", "scenarios[1]", "./s.yaml"},
           {"scenarios: []\n", "sweep.yaml:1", "scenarios", ""},
           {"seeds: [1]\n", "sweep.yaml", "scenarios", ""},
           {"scenarios: [s.yaml]\nlocal: {jobs: -1}\n", "sweep.yaml:2", "local.jobs", ""},
           {"scenarios: [s.yaml]\nlocal: {jobs: 2.5}\n", "sweep.yaml:2", "local.jobs", "2.5"},
           {"scenarios: [s.yaml]\nslurm:\n  cpus_per_task: 0\n", "sweep.yaml:3", "slurm.cpus_per_task", ""},
           {"scenarios: [s.yaml]\nslurm:\n  time_limit: soon\n", "sweep.yaml:3", "slurm.time_limit", "soon"},
           {"scenarios: [s.yaml]\nslurm:\n  partition: \"a b\"\n", "sweep.yaml:3", "slurm.partition", "a b"},
           {"scenarios: [s.yaml]\nslurm:\n  extra_sbatch_lines: [\"--exclusive\"]\n", "sweep.yaml:3",
            "slurm.extra_sbatch_lines", "--exclusive"},
           {"scenarios: [s.yaml]\nslurm:\n  poll_interval_s: 0\n", "sweep.yaml:3", "slurm.poll_interval_s", ""},
           {"scenarios: [s.yaml]\nslurm:\n  retries: 101\n", "sweep.yaml:3", "slurm.retries", ""},
           {"scenarios: [s.yaml]\nslurm:\n  qos: high\n", "sweep.yaml:3", "slurm.qos", ""},
       }) {
    INFO(c.yaml);
    const common::InputError e = SweepError(dir, c.yaml);
    INFO(e.what());
    const std::string file = e.file();
    // The file (and the line, when the case names one) ...
    CHECK(file.rfind(dir / c.where, 0) == 0);
    if (c.where.find(':') != std::string::npos) {
      CHECK(file == dir / c.where);
    }
    // ... the dotted key and the value.
    CHECK(std::string(e.what()).find(c.field) != std::string::npos);
    if (!c.value.empty()) CHECK(std::string(e.what()).find(c.value) != std::string::npos);
  }
}

TEST_CASE("tasks.jsonl round-trips and a task is finished only with a score.json that parses", "[sweep]") {
  TempDir dir;
  dir.Write("a.yaml", kScenario);
  const std::vector<SweepTask> tasks =
      ExpandSweep(LoadSweep(dir.Write("sw.yaml", "scenarios: [a.yaml]\nseeds: [1, 2, 3, 4]\n")));
  const std::string out = dir / "out";
  fs::create_directories(out);
  WriteTasks(out, tasks);
  const std::vector<SweepTask> back = ReadTasks(out);
  REQUIRE(back.size() == tasks.size());
  for (size_t i = 0; i < tasks.size(); ++i) {
    CHECK(nlohmann::json(TaskToJson(back[i])) == TaskToJson(tasks[i]));
  }
  // No files: every task pending.
  CHECK(PendingTasks(out, tasks).size() == 4);
  // Task 0: a score; task 1: a truncated score (a killed writer); task 2: a directory with a
  // log only (a killed run); task 3: JSON that is no score.
  WriteScore(out, tasks[0]);
  fs::create_directories(TaskDir(out, tasks[1]));
  const std::string whole = common::ReadFile(TaskScorePath(out, tasks[0]));
  std::ofstream(TaskScorePath(out, tasks[1])) << whole.substr(0, whole.size() / 2);
  fs::create_directories(TaskDir(out, tasks[2]));
  std::ofstream(TaskLogPath(out, tasks[2])) << "step 3/4\n";
  fs::create_directories(TaskDir(out, tasks[3]));
  std::ofstream(TaskScorePath(out, tasks[3])) << "{\"steps\": \"many\"}\n";
  for (int i : {1, 2, 3}) WriteTaskStatus(out, tasks[i], 0);
  CHECK(TaskFinished(out, tasks[0]));
  CHECK_FALSE(TaskFinished(out, tasks[1]));
  CHECK_FALSE(TaskFinished(out, tasks[2]));
  CHECK_FALSE(TaskFinished(out, tasks[3]));
  const std::vector<SweepTask> pending = PendingTasks(out, tasks);
  REQUIRE(pending.size() == 3);
  // The exit status decides with the score: 1 (expectations not met, every output written) is
  // finished; 2 (an error after score.json, e.g. in a baseline), a signal or no status (the
  // run still going, or killed with its backend) is not.
  {
    TempDir d2;
    const std::string o2 = d2 / "out";
    WriteScore(o2, tasks[0], 0.5, 1);
    WriteScore(o2, tasks[1], 0.5, 2);
    WriteScore(o2, tasks[2], 0.5, 137);
    WriteScore(o2, tasks[3], 0.5, -1);
    CHECK(TaskFinished(o2, tasks[0]));
    CHECK_FALSE(TaskFinished(o2, tasks[1]));
    CHECK_FALSE(TaskFinished(o2, tasks[2]));
    CHECK_FALSE(TaskFinished(o2, tasks[3]));
    CHECK(splintr::testing::Slurp(TaskStatusPath(o2, tasks[1])) == "2\n");
    std::ofstream(TaskStatusPath(o2, tasks[0])) << "0";  // no newline: not what a backend writes
    CHECK_FALSE(TaskFinished(o2, tasks[0]));
  }
  CHECK(pending[0].id == tasks[1].id);
  // A corrupt tasks.jsonl names its file and line.
  std::ofstream(out + "/tasks.jsonl", std::ios::app) << "{\"id\": \"../x\", \"scenario\": \"a\", \"scenario_entry\": "
                                                        "\"a\", \"seed\": 1, \"overrides\": [], \"config\": \"c\"}\n";
  try {
    ReadTasks(out);
    FAIL("read a task with id ../x");
  } catch (const common::InputError& e) {
    CHECK(e.file() == out + "/tasks.jsonl:5");
  }
}

TEST_CASE("a task's command runs the scenario into its directory with its seed and overrides", "[sweep]") {
  SweepTask t;
  t.id = "tiny-s4-0123abcd";
  t.scenario = "/x/tiny.yaml";
  t.seed = 4;
  t.overrides = {"splintr.compare.threshold=0.6", "profiles=[thesis, verified]"};
  CHECK(TaskCommand("/bin/sim", "/d", t) ==
        std::vector<std::string>{"/bin/sim", "run", "/x/tiny.yaml", "--out", "/d/tasks/tiny-s4-0123abcd", "--set",
                                 "seed=4", "--set", "splintr.compare.threshold=0.6", "--set",
                                 "profiles=[thesis, verified]", "--quiet", "--no-frames"});
}

TEST_CASE("the job-array script asks for what the options say and runs line i + 1 of the list", "[sweep][slurm]") {
  SlurmBackendOptions o;
  o.partition = "short";
  o.account = "lab42";
  o.cpus_per_task = 2;
  o.mem_per_cpu_mb = 3000;
  o.time_limit = "1-02:00:00";
  o.max_parallel = 5;
  o.extra_sbatch_lines = {"#SBATCH --qos=low"};
  o.setup_lines = {"module load gcc/12"};
  const std::string s = SbatchScript(o, "/shared/sw", "/shared/sw/slurm/pending-0.txt", 12);
  auto has = [&s](const std::string& line) { return s.find("\n" + line + "\n") != std::string::npos; };
  CHECK(s.rfind("#!/bin/bash\n", 0) == 0);
  CHECK(has("#SBATCH --array=0-11%5"));
  CHECK(has("#SBATCH --cpus-per-task=2"));
  CHECK(has("#SBATCH --mem-per-cpu=3000"));
  CHECK(has("#SBATCH --time=1-02:00:00"));
  CHECK(has("#SBATCH --partition=short"));
  CHECK(has("#SBATCH --account=lab42"));
  CHECK(has("#SBATCH --output=/shared/sw/slurm/%A_%a.out"));
  CHECK(has("#SBATCH --qos=low"));
  CHECK(s.find("{ module load gcc/12\n}") != std::string::npos);  // in the job's shell, after the log is known
  CHECK(has("export OMP_THREAD_LIMIT=1"));
  // Every #SBATCH line comes before the first command (sbatch stops reading them there).
  CHECK(s.rfind("#SBATCH") < s.find("set -euo pipefail"));
  // The defaults: no partition or account line, no %P.
  const std::string d = SbatchScript(SlurmBackendOptions{}, "/d", "/d/slurm/pending-0.txt", 1);
  CHECK(d.find("--partition") == std::string::npos);
  CHECK(d.find("--account") == std::string::npos);
  CHECK(d.find("\n#SBATCH --array=0-0\n") != std::string::npos);

  // The script body run by bash on a fake array task: it picks its line, logs and runs it.
  TempDir dir;
  const std::string list = dir / "list.txt";
  std::ofstream(list) << "first\t" << ShellQuote("/bin/echo") << " " << ShellQuote("ran first") << "\n"
                      << "second\t" << ShellQuote("/bin/sh") << " -c " << ShellQuote("echo \"it's $0\"; exit 3")
                      << " " << ShellQuote("second's") << "\n";
  const std::string script = dir.Write("job.sh", SbatchScript(SlurmBackendOptions{}, dir.path(), list, 2));
  const common::ProcessResult r0 = common::RunProcess({"bash", script}, {"SLURM_ARRAY_TASK_ID=0", "SLURM_ARRAY_JOB_ID=9"});
  CHECK(r0.exit_code == 0);
  const std::string log0 = splintr::testing::Slurp(dir / "tasks/first/log.txt");
  CHECK(log0.find("=== splintr-sim sweep: slurm job 9_0") != std::string::npos);
  CHECK(log0.find("ran first\n") != std::string::npos);
  CHECK(splintr::testing::Slurp(dir / "tasks/first/exit_status") == "0\n");
  const common::ProcessResult r1 = common::RunProcess({"bash", script}, {"SLURM_ARRAY_TASK_ID=1", "SLURM_ARRAY_JOB_ID=9"});
  CHECK(r1.exit_code == 3);  // the task's exit status is the array task's
  CHECK(splintr::testing::Slurp(dir / "tasks/second/log.txt").find("it's second's\n") != std::string::npos);
  CHECK(splintr::testing::Slurp(dir / "tasks/second/exit_status") == "3\n");  // recorded even when it fails
  const common::ProcessResult r2 = common::RunProcess({"bash", script}, {"SLURM_ARRAY_TASK_ID=2", "SLURM_ARRAY_JOB_ID=9"});
  CHECK(r2.exit_code == 2);

  // Setup lines run in the job's shell with `set -u` off (module scripts read unset
  // variables), what they export reaches the task, their output goes to its log; a failing
  // one skips the rest and the run, and the status is 2 (never 1, "finished").
  SlurmBackendOptions with_setup;
  with_setup.setup_lines = {"echo \"setup sees '${UNSET_IN_SETUP}'\"", "export FROM_SETUP=42  # a comment"};
  std::ofstream(list) << "env\t" << ShellQuote("/bin/sh") << " -c " << ShellQuote("echo \"task sees $FROM_SETUP\"") << "\n";
  const std::string ok_script = dir.Write("job_setup.sh", SbatchScript(with_setup, dir.path(), list, 1));
  CHECK(common::RunProcess({"bash", ok_script}, {"SLURM_ARRAY_TASK_ID=0", "SLURM_ARRAY_JOB_ID=9"}).exit_code == 0);
  const std::string log_env = splintr::testing::Slurp(dir / "tasks/env/log.txt");
  CHECK(log_env.find("setup sees ''\n") != std::string::npos);
  CHECK(log_env.find("task sees 42\n") != std::string::npos);
  CHECK(splintr::testing::Slurp(dir / "tasks/env/exit_status") == "0\n");
  with_setup.setup_lines = {"false", "echo never"};
  const std::string bad_script = dir.Write("job_bad_setup.sh", SbatchScript(with_setup, dir.path(), list, 1));
  CHECK(common::RunProcess({"bash", bad_script}, {"SLURM_ARRAY_TASK_ID=0", "SLURM_ARRAY_JOB_ID=9"}).exit_code == 2);
  const std::string log_bad = splintr::testing::Slurp(dir / "tasks/env/log.txt");
  CHECK(log_bad.find("=== setup line failed (exit 1): false") != std::string::npos);
  CHECK(log_bad.find("never") == std::string::npos);
  CHECK(log_bad.rfind("task sees") == log_env.rfind("task sees"));  // the run did not run again
  CHECK(splintr::testing::Slurp(dir / "tasks/env/exit_status") == "2\n");

  // A directory sbatch's #SBATCH --output line cannot carry is refused, naming it.
  for (const std::string bad_dir : {"/shared/my sweep", "/shared/%u", "/shared/it's"}) {
    CHECK_THROWS_WITH(SbatchScript(o, bad_dir, bad_dir + "/slurm/pending-0.txt", 1),
                      Catch::Contains(bad_dir) && Catch::Contains("--output"));
  }
}

TEST_CASE("sbatch --parsable output gives the job id", "[sweep][slurm]") {
  CHECK(ParseSbatchJobId("123\n") == "123");
  CHECK(ParseSbatchJobId("4567;cluster1\n") == "4567");
  CHECK(ParseSbatchJobId("sbatch: warning: x\n89\n") == "89");
  CHECK(ParseSbatchJobId("sbatch: error: Batch job submission failed\n") == "");
}

// Fake Slurm tools: sbatch "runs" the array at once by writing a score for each listed task
// except those in `fail_once` (the first time they are submitted); squeue reports an empty
// queue; sacct fails (no accounting, as on slurm-local).
struct FakeSlurm {
  std::string dir;
  std::set<std::string> fail_once, fail_always;
  std::vector<std::vector<std::string>> calls;
  std::vector<int> submitted_counts;
  int next_job = 100;

  common::ProcessResult operator()(const std::vector<std::string>& argv) {
    calls.push_back(argv);
    common::ProcessResult r;
    r.started = true;
    r.exit_code = 0;
    if (argv[0] == "sbatch") {
      const std::string script = splintr::testing::Slurp(argv.back());
      const size_t q = script.find("list='") + 6;
      const std::string list = script.substr(q, script.find('\'', q) - q);
      std::ifstream in(list);
      std::string line;
      int n = 0;
      while (std::getline(in, line)) {
        ++n;
        const std::string id = line.substr(0, line.find('\t'));
        SweepTask t;
        t.id = id;
        if (fail_always.count(id) || fail_once.erase(id)) continue;
        WriteScore(dir, t);
      }
      submitted_counts.push_back(n);
      r.output = std::to_string(next_job++) + "\n";
    } else if (argv[0] == "sacct") {
      r.exit_code = 1;
      r.output = "Slurm accounting storage is disabled\n";
    }
    return r;
  }
};

TEST_CASE("the Slurm backend submits the pending tasks, resubmits the failed ones, reports the rest", "[sweep][slurm]") {
  TempDir dir;
  dir.Write("a.yaml", kScenario);
  const std::vector<SweepTask> tasks =
      ExpandSweep(LoadSweep(dir.Write("sw.yaml", "scenarios: [a.yaml]\nseeds: {from: 1, to: 5}\n")));
  const std::string out = dir / "out";
  WriteScore(out, tasks[0]);  // finished before: never submitted
  FakeSlurm fake;
  fake.dir = out;
  fake.fail_once = {tasks[1].id};
  fake.fail_always = {tasks[4].id};
  SlurmBackendOptions o;
  o.retries = 2;
  o.poll_interval_s = 0.01;
  std::vector<std::string> messages;
  const SweepOutcome r = RunSweepSlurm(
      out, tasks, "/bin/sim", o, [&](const std::string& m) { messages.push_back(m); },
      [&](const std::vector<std::string>& argv) { return fake(argv); });
  // 4 pending; task 1 fails once and task 4 always: 4, then 2, then 1 (retries = 2).
  CHECK(fake.submitted_counts == std::vector<int>{4, 2, 1});
  CHECK(r.tasks == 5);
  CHECK(r.skipped == 1);
  CHECK(r.ran == 7);
  CHECK(r.finished == 4);
  REQUIRE(r.failed.size() == 1);
  CHECK(r.failed[0].id == tasks[4].id);
  CHECK(r.failed[0].log == TaskLogPath(out, tasks[4]));
  CHECK(r.failed[0].detail.find("slurm/102_0.out") != std::string::npos);  // its last array task
  // Every job id recorded for a resumed sweep; the pending list of the last attempt names task 4 only.
  CHECK(splintr::testing::Slurp(out + "/slurm/jobs.txt") == "100\n101\n102\n");
  CHECK(splintr::testing::Slurp(out + "/slurm/pending-2.txt").rfind(tasks[4].id + "\t", 0) == 0);
  CHECK(fs::exists(out + "/slurm/sweep.sbatch"));

  // Run again: the finished tasks are skipped; the earlier jobs are asked about first.
  FakeSlurm again;
  again.dir = out;
  again.next_job = 200;
  const SweepOutcome r2 = RunSweepSlurm(out, tasks, "/bin/sim", o, {},
                                        [&](const std::vector<std::string>& argv) { return again(argv); });
  CHECK(r2.skipped == 4);
  CHECK(again.submitted_counts == std::vector<int>{1});
  CHECK(r2.failed.empty());
  int squeue_of_old = 0;
  for (const auto& c : again.calls) squeue_of_old += c[0] == "squeue" && c.size() > 4 && c[4] == "100";
  CHECK(squeue_of_old == 1);
}

TEST_CASE("earlier jobs are waited for, also while squeue fails; 30 failures in a row are an error", "[sweep][slurm]") {
  TempDir dir;
  const std::string out = dir / "out";
  fs::create_directories(out + "/slurm");
  std::ofstream(out + "/slurm/jobs.txt") << "77\n";
  SlurmBackendOptions o;
  o.poll_interval_s = 0.001;
  // squeue fails twice (a busy controller), then shows the job running once, then not at all.
  int calls = 0;
  auto flaky = [&calls](const std::vector<std::string>& argv) {
    common::ProcessResult r;
    r.started = true;
    REQUIRE(argv[0] == "squeue");
    ++calls;
    if (calls <= 2) {
      r.exit_code = 1;
      r.output = "slurm_load_jobs error: Socket timed out on send/recv operation\n";
    } else if (calls == 3) {
      r.output = "77_1 PENDING ReqNodeNotAvail, UnavailableNodes:n1\n77_2 PENDING None\n";
    } else if (calls == 4) {
      r.output = "77_0 RUNNING None\n";
    }  // 5 and on: the job has left the queue
    return r;
  };
  std::vector<std::string> said;
  WaitForEarlierSlurmJobs(out, o, [&](const std::string& m) { said.push_back(m); }, flaky);
  CHECK(calls == 5);  // kept asking until the queue held none of job 77
  REQUIRE(!said.empty());
  CHECK_THAT(said[0], Catch::Contains("77") && Catch::Contains("squeue failed"));
  // The progress lines give a pending task's reason (squeue's %r), none for "None".
  bool reason = false, running = false;
  for (const std::string& m : said) {
    reason = reason || m.find(": 1 PENDING, 1 PENDING (ReqNodeNotAvail, UnavailableNodes:n1), earlier job") !=
                                  std::string::npos;
    running = running || m.find("1 RUNNING") != std::string::npos;
  }
  CHECK(reason);
  CHECK(running);
  // A controller that never answers: an error naming squeue and the job, not a hang.
  auto down = [](const std::vector<std::string>&) {
    common::ProcessResult r;
    r.started = true;
    r.exit_code = 1;
    r.output = "slurm_load_jobs error: Unable to contact slurm controller\n";
    return r;
  };
  CHECK_THROWS_WITH(WaitForEarlierSlurmJobs(out, o, {}, down), Catch::Contains("squeue") && Catch::Contains("77"));
}

TEST_CASE("more pending tasks than the cluster's MaxArraySize go in several arrays", "[sweep][slurm]") {
  TempDir dir;
  dir.Write("a.yaml", kScenario);
  const std::vector<SweepTask> tasks =
      ExpandSweep(LoadSweep(dir.Write("sw.yaml", "scenarios: [a.yaml]\nseeds: {from: 1, to: 5}\n")));
  const std::string out = dir / "out";
  FakeSlurm fake;
  fake.dir = out;
  fake.fail_once = {tasks[4].id};  // in the last array: resubmitted alone
  SlurmBackendOptions o;
  o.max_array_size = 2;
  o.poll_interval_s = 0.01;
  const SweepOutcome r = RunSweepSlurm(out, tasks, "/bin/sim", o, {},
                                       [&](const std::vector<std::string>& argv) { return fake(argv); });
  CHECK(fake.submitted_counts == std::vector<int>{2, 2, 1, 1});
  CHECK(r.finished == 5);
  CHECK(r.failed.empty());
  CHECK(splintr::testing::Slurp(out + "/slurm/jobs.txt") == "100\n101\n102\n103\n");
  // Each array its own list and script, its indices from 0.
  const std::string first = splintr::testing::Slurp(out + "/slurm/sweep.sbatch");
  CHECK(first.find("#SBATCH --array=0-0") != std::string::npos);  // overwritten by the retry
  CHECK(splintr::testing::Slurp(out + "/slurm/sweep-1.sbatch").find("#SBATCH --array=0-1") != std::string::npos);
  CHECK(splintr::testing::Slurp(out + "/slurm/sweep-2.sbatch").find("#SBATCH --array=0-0") != std::string::npos);
  CHECK(splintr::testing::Slurp(out + "/slurm/pending-0.1.txt").rfind(tasks[2].id + "\t", 0) == 0);
  CHECK(splintr::testing::Slurp(out + "/slurm/pending-0.2.txt").rfind(tasks[4].id + "\t", 0) == 0);
  CHECK(splintr::testing::Slurp(out + "/slurm/pending-1.txt").rfind(tasks[4].id + "\t", 0) == 0);
  // Out of range: an InputError naming the key.
  SlurmBackendOptions bad;
  bad.max_array_size = 0;
  CHECK(bad.Validate().find("max_array_size") != std::string::npos);
}

TEST_CASE("a refused submission is an InputError naming the job script", "[sweep][slurm]") {
  TempDir dir;
  SweepTask t;
  t.id = "x-s1-00000000";
  t.scenario = dir / "a.yaml";
  auto refuse = [](const std::vector<std::string>& argv) {
    common::ProcessResult r;
    r.started = true;
    r.exit_code = argv[0] == "sbatch" ? 1 : 0;
    r.output = argv[0] == "sbatch" ? "sbatch: error: invalid partition specified: nope\n" : "";
    return r;
  };
  try {
    RunSweepSlurm(dir / "out", {t}, "/bin/sim", SlurmBackendOptions{}, {}, refuse);
    FAIL("no error");
  } catch (const common::InputError& e) {
    CHECK(e.file() == dir / "out/slurm/sweep.sbatch");
    CHECK(std::string(e.what()).find("invalid partition specified: nope") != std::string::npos);
  }
}

}  // namespace
}  // namespace testbed
