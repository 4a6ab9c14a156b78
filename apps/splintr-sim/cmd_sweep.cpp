// `splintr-sim sweep SWEEP.yaml --out DIR --backend local|slurm`: expand a sweep into tasks
// (DIR/tasks.jsonl) and run the unfinished ones, locally or as Slurm job arrays; exit 1 when a
// task ends without a score. `splintr-sim aggregate DIR`: mean, std and worst per
// configuration into DIR/sweep.json and a table on stdout.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "common/errors.h"
#include "common/file.h"
#include "common/json.h"
#include "common/lock.h"
#include "common/options.h"
#include "common/process.h"
#include "testbed/sweep.h"
#include "testbed/sweep_aggregate.h"

namespace {

void PrintLine(const std::string& line) {
  std::fprintf(stderr, "sweep: %s\n", line.c_str());
  std::fflush(stderr);
}

}  // namespace

void AddSweepCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("sweep", "run a sweep of scenarios x seeds x a grid of overrides, locally or on Slurm");
  struct Args {
    std::string sweep, out, backend = "local";
    int jobs = -1, retries = -1;
    double poll = -1;
    bool resume_only = false, dry_run = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("sweep", a->sweep, "sweep YAML (scenarios, seeds, grid, local, slurm)");
  cmd->add_option("--out", a->out, "the sweep's directory (tasks.jsonl, tasks/ID/, slurm/)")->required();
  cmd->add_option("--backend", a->backend, "local (child processes) or slurm (job arrays through sbatch)")
      ->check(CLI::IsMember({"local", "slurm"}));
  cmd->add_option("--jobs", a->jobs, "local: tasks at a time (default: the sweep's local.jobs, 0 = core count)")
      ->check(CLI::Range(0, 1024));
  cmd->add_option("--retries", a->retries, "slurm: resubmissions of failed tasks (default: slurm.retries)")
      ->check(CLI::Range(0, 100));
  cmd->add_option("--poll-interval", a->poll, "slurm: seconds between squeue polls (default: slurm.poll_interval_s)")
      ->check(CLI::Range(0.01, 3600.0));
  cmd->add_flag("--resume-only", a->resume_only,
                "run the unfinished tasks of DIR/tasks.jsonl as they are, without expanding SWEEP again "
                "(SWEEP, if given, only supplies the backend options)");
  cmd->add_flag("--dry-run", a->dry_run, "write DIR/tasks.jsonl and print the tasks, run nothing");
  cmd->callback([a] {
    namespace fs = std::filesystem;
    if (a->sweep.empty() && !a->resume_only) {
      throw common::InputError("<arguments>", "sweep", "", "a sweep file is needed (or --resume-only)");
    }
    const std::string dir = fs::absolute(a->out).lexically_normal().string();
    // The sweep's directory is this invocation's: a second sweep into it fails at once.
    const common::OutputDirLock lock(dir, "--out");
    testbed::SweepSpec spec;
    if (!a->sweep.empty()) spec = testbed::LoadSweep(a->sweep);
    std::vector<testbed::SweepTask> tasks;
    if (a->resume_only) {
      tasks = testbed::ReadTasks(dir);
    } else {
      tasks = testbed::ExpandSweep(spec, dir);
      // Generated buildings first (DIR/worlds/NAME/), so every task finds its scenario; on
      // Slurm only once no earlier invocation's job can still be reading them.
      if (!a->dry_run && a->backend == "slurm" && !spec.generated.empty()) {
        testbed::WaitForEarlierSlurmJobs(dir, spec.slurm, PrintLine);
      }
      if (!a->dry_run) testbed::GenerateSweepWorlds(spec, dir, PrintLine);
      testbed::WriteTasks(dir, tasks);
      common::WriteFileAtomic(dir + "/sweep.yaml", common::ReadFile(a->sweep));
    }
    if (a->dry_run) {
      for (const testbed::SweepTask& t : tasks) {
        std::printf("%s %s%s\n", t.id.c_str(), testbed::TaskFinished(dir, t) ? "finished " : "pending  ",
                    t.scenario_entry.c_str());
      }
      std::printf("%zu tasks in %s/tasks.jsonl\n", tasks.size(), dir.c_str());
      return;
    }
    const std::string binary = common::SelfExecutable();
    testbed::SweepOutcome r;
    if (a->backend == "local") {
      r = testbed::RunSweepLocal(dir, tasks, binary, a->jobs >= 0 ? a->jobs : spec.local.jobs, PrintLine);
    } else {
      testbed::SlurmBackendOptions o = spec.slurm;
      if (a->retries >= 0) o.retries = a->retries;
      if (a->poll > 0) o.poll_interval_s = a->poll;
      r = testbed::RunSweepSlurm(dir, tasks, binary, o, PrintLine);
    }
    std::printf("sweep %s: %d tasks, %d finished (%d before this run), %d runs started, %d failed, %.1f s\n",
                dir.c_str(), r.tasks, r.finished, r.skipped, r.ran, static_cast<int>(r.failed.size()), r.wall_seconds);
    for (const testbed::FailedTask& f : r.failed) {
      std::fprintf(stderr, "splintr-sim: sweep task %s failed: %s (log %s)\n", f.id.c_str(), f.detail.c_str(),
                   f.log.c_str());
    }
    if (!r.failed.empty()) {
      g_command_status = 1;
    } else {
      std::printf("aggregate: splintr-sim aggregate %s\n", dir.c_str());
    }
  });
}

void AddAggregateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("aggregate", "summarise a sweep's finished tasks per configuration (DIR/sweep.json)");
  auto dir = std::make_shared<std::string>();
  cmd->add_option("dir", *dir, "the sweep's directory (splintr-sim sweep --out)")->required();
  auto within = std::make_shared<std::optional<int>>();
  cmd->add_option("--relocalize-within", *within,
                  "a kidnap counts as relocalized in time within this many steps of its landing, [0, 1000] "
                  "(default: the sweep file's aggregate.relocalize_within_steps, else 3)");
  cmd->callback([dir, within] {
    testbed::AggregateOptions options = testbed::AggregateOptionsOf(*dir);
    if (within->has_value()) {
      options.relocalize_within_steps = **within;
      common::ThrowIfInvalid(options.Validate(), "aggregate --relocalize-within", "");
    }
    const testbed::SweepAggregate a = testbed::AggregateSweep(*dir, options);
    common::WriteJsonFile(*dir + "/sweep.json", nlohmann::json(a));
    common::WriteFileAtomic(*dir + "/sweep.html", testbed::SweepHtml(a));
    std::printf("%s", testbed::AggregateTable(a).c_str());
    std::printf("\nwritten: %s/sweep.json, %s/sweep.html\n", dir->c_str(), dir->c_str());
  });
}
