// Scenario sweeps (issue 16): a sweep file lists scenarios, seeds and a grid of scenario
// overrides; it expands into tasks, each one `splintr-sim run SCENARIO --out DIR/tasks/ID
// --set seed=S --set KEY=VALUE... --quiet --no-frames`, run locally (N child processes) or
// as a Slurm job array. A task is finished when the backend recorded its run's exit status
// as 0 or 1 (DIR/tasks/ID/exit_status) and DIR/tasks/ID/score.json parses (TaskFinished);
// finished tasks are skipped, so a killed sweep resumes by running the same command again.
//
//   scenarios: [../scenarios/aliasing_corridor.yaml]    # relative to the sweep file
//   seeds: {from: 1, to: 5}                              # or a list: [1, 2, 7]
//   grid:                                                # Cartesian product, --set key=value
//     splintr.compare.threshold: [0.6, 0.7]
//     profiles: [[thesis], [thesis, verified]]
//   local: {jobs: 2}
//   slurm: {partition: debug, cpus_per_task: 1, time_limit: "00:30:00", retries: 1}
//
// DIR holds sweep.yaml (a copy of the sweep file), tasks.jsonl (one task per line: id,
// scenario, seed, overrides, config),
// tasks/ID/ (the run's files and log.txt), slurm/ (the job script, the pending lists, each
// array task's output) and, after `splintr-sim aggregate`, sweep.json.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "common/options.h"
#include "common/process.h"
#include "sim/robot_create/route_generate.h"
#include "sim/world/generate.h"

namespace testbed {

// The local backend.
struct LocalBackendOptions {
  int jobs = 0;               // tasks run at a time, 0 = the machine's core count, [0, 1024]
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

// How `splintr-sim aggregate` summarises the tasks (the sweep file's `aggregate:` section).
struct AggregateOptions {
  int relocalize_within_steps = 3;  // a kidnap onto mapped ground counts as relocalized in
                                    // time when its first correct match (a node within the
                                    // scorer's tolerance of the true pose) comes at most this
                                    // many steps after the landing step (0 = at the landing
                                    // step itself), [0, 1000] (issue 16: "within 3 steps")
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

// The Slurm backend: one job array per submission, one array task per sweep task.
struct SlurmBackendOptions {
  std::string partition;      // #SBATCH --partition, "" = the cluster's default
  std::string account;        // #SBATCH --account, "" = the user's default
  int cpus_per_task = 1;      // #SBATCH --cpus-per-task, [1, 1024] (a run uses about one core)
  int mem_per_cpu_mb = 4096;  // #SBATCH --mem-per-cpu in MB, [1, 10^7] (a short run peaks
                              // near 1 GB; boyd_floor1 with its 1600x1200 views near 3 GB)
  std::string time_limit = "02:00:00";  // #SBATCH --time: minutes, MM:SS, HH:MM:SS, D-HH,
                                        // D-HH:MM or D-HH:MM:SS
  int max_parallel = 0;       // array tasks running at once (--array=0-M%P), 0 = no limit,
                              // [0, 100000]
  int max_array_size = 1001;  // array tasks one submission may hold: the cluster's
                              // MaxArraySize (Slurm's default 1001: indices 0-1000); more
                              // pending tasks go in several arrays, [1, 4000001]
  int retries = 1;            // resubmissions of the tasks that ended without a complete
                              // score.json, [0, 100]
  double poll_interval_s = 10;  // seconds between squeue polls, (0, 3600]
  std::vector<std::string> extra_sbatch_lines;  // more "#SBATCH ..." lines, as written
  std::vector<std::string> setup_lines;         // shell lines run before the task in the job's
                                                // shell (set -u off, output into the task's
                                                // log; a failing line: status 2, no run), e.g.
                                                // "module load gcc" (one command each)
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

// One grid axis: a scenario key and the values it takes (each YAML text for --set).
struct GridAxis {
  std::string key;            // dotted scenario key, e.g. "splintr.compare.threshold"
  std::vector<std::string> values;  // flow YAML, e.g. "0.6", "[thesis, verified]"
  int line = 0;               // in the sweep file
};

// Generated buildings (issue 16): a seed range of the building and route generators
// (sim/world/generate.h, sim/robot_create/route_generate.h), each building run with one
// scenario whose world and route it replaces. `splintr-sim sweep` makes every building's files
// in DIR/worlds/NAME/ (plan.yaml, the built world, route.yaml, scenario.yaml) before any task
// runs (GenerateSweepWorlds; a building already there made from the same entry, scenario and
// plan is kept; two entries may not share a building, i.e. a style and seed). The
// buildings of one entry are ONE configuration, the building's seed being the task's seed, so
// aggregation summarises across buildings.
//
//   generated:
//     - seeds: {from: 101, to: 120}        # one building per seed (also the run's seed)
//       styles: [office, school, lab, hospital]   # the k-th seed takes styles[k mod n]
//       world: {size: small}               # sim::GenerateOptions (seed, style, name set per building)
//       route: {revisit_share: 0.3, kidnaps: 3}   # sim::RouteGenerateOptions (seed set per building)
//       scenario: benchmark_scenario.yaml  # relative to the sweep file
struct GeneratedWorlds {
  std::vector<int> seeds;     // one building per seed, no repeats
  std::vector<std::string> styles = {"office"};  // by seed, cycled; each a GenerateOptions style
  sim::GenerateOptions world;       // the generator's options (seed, style and name per building)
  sim::RouteGenerateOptions route;  // the route generator's (seed per building)
  std::string scenario;       // the scenario each building runs, as written
  std::string scenario_path;  // resolved (filled by LoadSweep)
  std::string text;           // the entry as flow YAML (part of the configuration's hash)
  // The k-th building: its style and world name ("gen_<style>_<seed>").
  std::string Style(size_t k) const { return styles[k % styles.size()]; }
  std::string Name(size_t k) const;
};

struct SweepSpec {
  std::vector<std::string> scenarios;  // as written in the sweep file (relative to it)
  std::vector<std::string> scenario_paths;  // the same, resolved (filled by LoadSweep)
  std::vector<int> seeds;     // each >= 0, no repeats; default: {1}
  std::vector<GridAxis> grid;  // in the file's order; the first axis varies slowest
  std::vector<GeneratedWorlds> generated;  // `generated:` (a mapping or a list of them)
  LocalBackendOptions local;
  SlurmBackendOptions slurm;
  AggregateOptions aggregate;
  std::string source;         // the sweep file

  // scenarios, local, slurm and aggregate (seeds and grid are read by LoadSweep).
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

// Loads a sweep file: unknown keys, wrong types, out-of-range values, a missing scenario, a
// grid key that is no scenario key or a value it refuses throw common::InputError naming
// the file, line, key and value. Every scenario is loaded with each grid combination once.
SweepSpec LoadSweep(const std::string& path);

// One run of a sweep.
struct SweepTask {
  std::string id;             // "<scenario stem>-s<seed>-<8 hex>": a hash of the content below,
                              // stable across expansions of the same sweep
  std::string scenario;       // the scenario file, resolved
  std::string scenario_entry; // as the sweep file wrote it
  int seed = 1;
  std::vector<std::string> overrides;  // "key=value" for --set, in grid order (seed not included)
  std::string config;         // hash of scenario + its content + overrides (everything but
                              // the seed): the tasks of one configuration share it
};

// Expands the sweep: scenarios x grid product x seeds, in that nesting, then each generated
// entry's buildings x grid product (their scenarios DIR/worlds/NAME/scenario.yaml, so `dir` is
// needed when the sweep has generated worlds). Throws common::InputError when two tasks come
// out the same (a scenario or seed listed twice).
std::vector<SweepTask> ExpandSweep(const SweepSpec& spec, const std::string& dir = "");

// DIR/worlds/NAME/scenario.yaml of a generated building.
std::string GeneratedScenarioPath(const std::string& dir, const std::string& name);
// Makes every generated building of the sweep in DIR/worlds/NAME/: the plan, the world built
// from it, the route, and the scenario (the entry's scenario with `world` and `route` set,
// `name` NAME), and source.txt last (hashes of the entry's text, its scenario file and the
// plan). Deterministic; a building whose source.txt is the same and whose scenario.yaml exists
// is kept (a resumed sweep); any other is made again. Each building is written into a
// temporary folder and renamed. Returns the buildings made (not kept).
int GenerateSweepWorlds(const SweepSpec& spec, const std::string& dir, const std::function<void(const std::string&)>& log = {});

// A 64-bit FNV-1a hash of `text`, mixed by SplitMix64's finaliser, as 16 hex digits (task ids
// and config hashes).
std::string HashHex(const std::string& text);

nlohmann::json TaskToJson(const SweepTask& t);
SweepTask TaskFromJson(const nlohmann::json& j, const std::string& file, int line);

// DIR/tasks.jsonl, written atomically / read back (InputError naming the file and line).
void WriteTasks(const std::string& dir, const std::vector<SweepTask>& tasks);
std::vector<SweepTask> ReadTasks(const std::string& dir);

// DIR/tasks/ID, DIR/tasks/ID/score.json, DIR/tasks/ID/log.txt, DIR/tasks/ID/exit_status.
std::string TaskDir(const std::string& dir, const SweepTask& t);
std::string TaskScorePath(const std::string& dir, const SweepTask& t);
std::string TaskLogPath(const std::string& dir, const SweepTask& t);
std::string TaskStatusPath(const std::string& dir, const SweepTask& t);
// The run's exit status, written (atomically) by the backend once the run has ended: "0\n"
// (passed) or "1\n" (its expectations failed, every output written); anything else is a run
// that stopped early (e.g. 2: an error after score.json was written, so its profiles' and
// baselines' scores are missing; 128 + N: killed by signal N).
void WriteTaskStatus(const std::string& dir, const SweepTask& t, int exit_code);
// Finished: the run ended with status 0 or 1 (TaskStatusPath) and its score.json parses as
// a score (testbed::Score). A score.json alone is not enough: the run writes it before its
// further profiles, baselines and report.
bool TaskFinished(const std::string& dir, const SweepTask& t);
// The tasks that are not finished, in order.
std::vector<SweepTask> PendingTasks(const std::string& dir, const std::vector<SweepTask>& tasks);

// The command of a task: `binary run SCENARIO --out DIR/tasks/ID --set seed=S --set ...
// --quiet --no-frames`.
std::vector<std::string> TaskCommand(const std::string& binary, const std::string& dir, const SweepTask& t);

// What a backend did.
struct FailedTask {
  std::string id;
  std::string log;            // the task's log.txt
  std::string detail;         // exit status / Slurm state and the log's tail
};
struct SweepOutcome {
  int tasks = 0;              // in the sweep
  int skipped = 0;            // finished before this invocation
  int ran = 0;                // runs started (retries counted)
  int finished = 0;           // finished at the end, skipped ones included
  std::vector<FailedTask> failed;  // not finished at the end
  double wall_seconds = 0;
};

// Messages for the user (one line each, no newline); may be empty.
using SweepLog = std::function<void(const std::string&)>;

// Runs the pending tasks `jobs` at a time (0: the core count) as child processes of `binary`
// (this process's own executable, normally), each with OMP_THREAD_LIMIT=1 and its output
// appended to its log.txt; waits for all.
SweepOutcome RunSweepLocal(const std::string& dir, const std::vector<SweepTask>& tasks, const std::string& binary,
                           int jobs, const SweepLog& log = {});

// A command runner (common::RunProcess by default; tests substitute fake Slurm tools).
using CommandRunner = std::function<common::ProcessResult(const std::vector<std::string>&)>;

// The job-array script for `count` pending tasks listed in `list_file` (one line per task:
// its id, a tab, its shell-quoted command). Array task i runs line i + 1, its output
// appended to the task's log.txt (the setup lines' output too: a failed setup line is exit
// status 2 in the task's folder). Throws common::InputError when `dir` holds whitespace, a
// quote or '%' (the script's #SBATCH --output line cannot carry them).
std::string SbatchScript(const SlurmBackendOptions& o, const std::string& dir, const std::string& list_file,
                         int count);
// `s` quoted for a POSIX shell ('...' with embedded quotes escaped).
std::string ShellQuote(const std::string& s);
// The job id of `sbatch --parsable` output ("123" or "123;cluster"), or "" when there is none.
std::string ParseSbatchJobId(const std::string& output);

// Waits until no job listed in DIR/slurm/jobs.txt (those of earlier invocations) is queued or
// running: their array tasks read pending lists and write task folders this invocation is
// about to rewrite. Also when squeue fails (a busy or unreachable controller): it keeps
// polling, and throws common::InputError after 30 failures in a row. `splintr-sim sweep`
// calls it before making generated buildings; RunSweepSlurm calls it again.
void WaitForEarlierSlurmJobs(const std::string& dir, const SlurmBackendOptions& o, const SweepLog& log = {},
                             const CommandRunner& run = {});

// Submits the pending tasks as job arrays through sbatch (at most `o.max_array_size` tasks an
// array: a larger sweep is submitted as several arrays, each its own pending list and script),
// follows them with squeue until
// none is queued or running, resubmits the ones without a complete score.json up to
// `o.retries` times. Job ids are kept in DIR/slurm/jobs.txt: a resumed sweep first waits for
// the jobs of an earlier invocation still in the queue. Throws common::InputError (exit 2)
// when sbatch or squeue is missing or sbatch refuses the job.
SweepOutcome RunSweepSlurm(const std::string& dir, const std::vector<SweepTask>& tasks, const std::string& binary,
                           const SlurmBackendOptions& o, const SweepLog& log = {},
                           const CommandRunner& run = {});

}  // namespace testbed
