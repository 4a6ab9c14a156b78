// The sweep's backends: local child processes and Slurm job arrays.
#include <algorithm>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cctype>
#include <chrono>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "common/errors.h"
#include "common/file.h"
#include "testbed/sweep.h"

namespace testbed {
namespace fs = std::filesystem;
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::string Now() {
  char buf[64];
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  ::localtime_r(&t, &tm);
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S%z", &tm);
  return buf;
}

void Say(const SweepLog& log, const std::string& line) {
  if (log) log(line);
}

// Appends one line to a file (the task's log header).
void AppendLine(const std::string& path, const std::string& line) {
  std::ofstream out(path, std::ios::app | std::ios::binary);
  out << line << "\n";
}

constexpr int kLogTailLines = 15;  // lines of a failed task's log shown in the report

// The first line of a command's output (for one-line errors).
std::string FirstLine(const std::string& s) {
  const size_t nl = s.find('\n');
  return nl == std::string::npos ? s : s.substr(0, nl);
}

}  // namespace

// ---------------------------------------------------------------------------------------
// Local

SweepOutcome RunSweepLocal(const std::string& dir, const std::vector<SweepTask>& tasks, const std::string& binary,
                           int jobs, const SweepLog& log) {
  const Clock::time_point start = Clock::now();
  SweepOutcome out;
  out.tasks = static_cast<int>(tasks.size());
  const std::vector<SweepTask> pending = PendingTasks(dir, tasks);
  out.skipped = out.tasks - static_cast<int>(pending.size());
  if (jobs <= 0) jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  Say(log, std::to_string(out.tasks) + " tasks, " + std::to_string(out.skipped) + " finished before, " +
               std::to_string(pending.size()) + " to run, " + std::to_string(jobs) + " at a time");

  struct Running {
    SweepTask task;
    Clock::time_point started;
  };
  std::map<pid_t, Running> running;
  int done = 0;
  // Waits for one child and records what it left.
  auto reap = [&] {
    int status = 0;
    pid_t pid;
    do {
      pid = ::waitpid(-1, &status, 0);
    } while (pid < 0 && errno == EINTR);
    if (pid < 0) throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
    const auto it = running.find(pid);
    if (it == running.end()) return;  // not one of ours
    const SweepTask t = it->second.task;
    const double secs = SecondsSince(it->second.started);
    running.erase(it);
    ++done;
    const int code = common::ExitCodeOf(status);
    WriteTaskStatus(dir, t, code);
    const std::string progress = " (" + std::to_string(done) + "/" + std::to_string(pending.size()) + ")";
    if (TaskFinished(dir, t)) {
      // A run whose expectations fail exits 1 with every output written: finished, noted.
      Say(log, "task " + t.id + " finished in " + std::to_string(static_cast<int>(secs + 0.5)) + " s" +
                   (code != 0 ? ", exit " + std::to_string(code) + " (expectations not met)" : "") + progress);
      return;
    }
    std::string why = "exit " + std::to_string(code);
    if (code == 0 || code == 1) why += ", no complete score.json";
    why += "; the log ends:\n";
    why += common::TailOfFile(TaskLogPath(dir, t), kLogTailLines);
    FailedTask f{t.id, TaskLogPath(dir, t), why};
    Say(log, "task " + t.id + " FAILED: exit " + std::to_string(code) + ", log " + f.log + progress);
    out.failed.push_back(std::move(f));
  };

  for (const SweepTask& t : pending) {
    while (static_cast<int>(running.size()) >= jobs) reap();
    fs::create_directories(TaskDir(dir, t));
    const std::string log_path = TaskLogPath(dir, t);
    AppendLine(log_path, "=== splintr-sim sweep: local, started " + Now());
    std::error_code ec;
    fs::remove(TaskStatusPath(dir, t), ec);  // a stale status of an earlier attempt
    const pid_t pid = common::SpawnLogged(TaskCommand(binary, dir, t), log_path, {"OMP_THREAD_LIMIT=1"});
    running.emplace(pid, Running{t, Clock::now()});
    ++out.ran;
  }
  while (!running.empty()) reap();
  out.finished = out.tasks - static_cast<int>(out.failed.size());
  out.wall_seconds = SecondsSince(start);
  return out;
}

// ---------------------------------------------------------------------------------------
// Slurm

std::string ShellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

std::string ParseSbatchJobId(const std::string& output) {
  // `sbatch --parsable` prints "jobid" or "jobid;cluster"; other lines may come before.
  std::istringstream in(output);
  std::string line, id;
  while (std::getline(in, line)) {
    const std::string first = line.substr(0, line.find(';'));
    if (!first.empty() && first.find_first_not_of("0123456789") == std::string::npos) id = first;
  }
  return id;
}

std::string SbatchScript(const SlurmBackendOptions& o, const std::string& dir, const std::string& list_file,
                         int count) {
  const std::string slurm_dir = (fs::path(dir) / "slurm").string();
  // sbatch splits an #SBATCH line at whitespace, and expands '%' in --output as a pattern.
  if (slurm_dir.find_first_of(" \t\n'\"%\\") != std::string::npos) {
    throw common::InputError("--out", "", dir,
                             "the slurm backend needs a sweep directory without whitespace, quotes, '\\' or '%' "
                             "(the job script's #SBATCH --output line)");
  }
  std::ostringstream s;
  s << "#!/bin/bash\n";
  s << "# A splintr-sim sweep's job array (written by `splintr-sim sweep`; array task i runs line\n";
  s << "# i + 1 of the pending list: a task id, a tab, the task's shell-quoted command).\n";
  s << "#SBATCH --job-name=splintr-sweep\n";
  s << "#SBATCH --array=0-" << (count - 1);
  if (o.max_parallel > 0) s << "%" << o.max_parallel;
  s << "\n";
  s << "#SBATCH --cpus-per-task=" << o.cpus_per_task << "\n";
  s << "#SBATCH --mem-per-cpu=" << o.mem_per_cpu_mb << "\n";
  s << "#SBATCH --time=" << o.time_limit << "\n";
  if (!o.partition.empty()) s << "#SBATCH --partition=" << o.partition << "\n";
  if (!o.account.empty()) s << "#SBATCH --account=" << o.account << "\n";
  s << "#SBATCH --output=" << slurm_dir << "/%A_%a.out\n";
  for (const std::string& l : o.extra_sbatch_lines) s << l << "\n";
  s << "set -euo pipefail\n";
  s << "export OMP_THREAD_LIMIT=1\n";
  s << "list=" << ShellQuote(list_file) << "\n";
  s << "line=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" \"$list\")\n";
  s << "if [ -z \"$line\" ]; then echo \"no task on line $((SLURM_ARRAY_TASK_ID + 1)) of $list\" >&2; exit 2; fi\n";
  s << "id=${line%%$'\\t'*}\n";
  s << "cmd=${line#*$'\\t'}\n";
  s << "log=" << ShellQuote((fs::path(dir) / "tasks").string()) << "/\"$id\"/log.txt\n";
  s << "mkdir -p \"$(dirname \"$log\")\"\n";
  s << "rm -f \"${log%/log.txt}/exit_status\"\n";
  s << "echo \"=== splintr-sim sweep: slurm job ${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID} on $(hostname), "
       "started $(date +%Y-%m-%dT%H:%M:%S%z)\" >>\"$log\"\n";
  // The run's exit status beside its log (TaskFinished reads it), written even when it fails.
  s << "status=0\n";
  // The setup lines (module loads, ...) in this shell, so what they export reaches the run;
  // `set -u` off for them (module scripts use unset variables), their output into the log.
  // A failing line stops the rest: the task's status is then 2 (an error), never 1.
  if (!o.setup_lines.empty()) {
    s << "set +u\n";
    for (const std::string& l : o.setup_lines) {
      s << "if [ \"$status\" -eq 0 ]; then { " << l << "\n} >>\"$log\" 2>&1 || { echo \"=== setup line failed "
           "(exit $?): \"" << ShellQuote(l) << " >>\"$log\"; status=2; }; fi\n";
    }
    s << "set -u\n";
  }
  s << "if [ \"$status\" -eq 0 ]; then eval \"$cmd\" >>\"$log\" 2>&1 || status=$?; fi\n";
  s << "echo \"$status\" >\"${log%/log.txt}/exit_status.tmp\" && mv -f \"${log%/log.txt}/exit_status.tmp\" "
       "\"${log%/log.txt}/exit_status\"\n";
  s << "exit \"$status\"\n";
  return s.str();
}

namespace {

// `runner`, or common::RunProcess when it is empty (the real Slurm tools).
CommandRunner OrRunProcess(const CommandRunner& runner) {
  if (runner) return runner;
  return [](const std::vector<std::string>& argv) { return common::RunProcess(argv); };
}

// Array tasks of `job` still queued or running, by state ("PENDING (Priority)" 3,
// "RUNNING" 2: a pending task's reason, as squeue's %r gives it, so a user sees why a job
// does not start, e.g. "ReqNodeNotAvail" or "AssocGrpCpuLimit");
// nullopt-like: `ok` false when squeue failed for another reason than a finished job.
struct QueueState {
  bool ok = false;
  int queued = 0;
  std::map<std::string, int> by_state;
};

QueueState Squeue(const CommandRunner& run, const std::string& job) {
  QueueState q;
  const common::ProcessResult r = run({"squeue", "-h", "-r", "-j", job, "-o", "%i %T %r"});
  if (!r.started) throw common::InputError("squeue", "", "", r.error + ": install the Slurm clients");
  if (r.exit_code != 0) {
    // A job that left the queue long ago: "Invalid job id specified".
    q.ok = r.output.find("Invalid job id") != std::string::npos;
    return q;
  }
  q.ok = true;
  std::istringstream in(r.output);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string id, state, reason;
    if (!(fields >> id >> state)) continue;
    std::getline(fields >> std::ws, reason);
    while (!reason.empty() && std::isspace(static_cast<unsigned char>(reason.back()))) reason.pop_back();
    ++q.queued;
    ++q.by_state[state == "PENDING" && !reason.empty() && reason != "None" ? state + " (" + reason + ")" : state];
  }
  return q;
}

// Waits until `job` has no array task queued or running; reports progress when it changes.
void FollowJob(const CommandRunner& run, const std::string& job, const SlurmBackendOptions& o, const SweepLog& log,
               const std::function<std::string()>& progress) {
  std::string last;
  int failures = 0;
  constexpr int kMaxSqueueFailures = 30;  // consecutive squeue errors tolerated (a busy controller)
  while (true) {
    const QueueState q = Squeue(run, job);
    if (!q.ok) {
      if (++failures > kMaxSqueueFailures) {
        throw common::InputError("squeue", "job", job, "failed " + std::to_string(failures) + " times in a row");
      }
    } else {
      failures = 0;
      if (q.queued == 0) return;
      std::string line = "job " + job + ":";
      for (const auto& [state, n] : q.by_state) line += " " + std::to_string(n) + " " + state + ",";
      line += " " + progress();
      if (line != last) Say(log, line);
      last = line;
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(o.poll_interval_s));
  }
}

// Array index -> "STATE exit X:Y" from sacct, when accounting is available (empty otherwise).
std::map<int, std::string> SacctStates(const CommandRunner& run, const std::string& job) {
  std::map<int, std::string> states;
  const common::ProcessResult r = run({"sacct", "-n", "-P", "-X", "-j", job, "-o", "JobID,State,ExitCode"});
  if (!r.started || r.exit_code != 0) return states;
  std::istringstream in(r.output);
  std::string line;
  while (std::getline(in, line)) {
    const size_t a = line.find('|'), b = line.find('|', a == std::string::npos ? a : a + 1);
    if (a == std::string::npos || b == std::string::npos) continue;
    const std::string id = line.substr(0, a);
    const size_t us = id.find('_');
    if (us == std::string::npos) continue;
    try {
      states[std::stoi(id.substr(us + 1))] = line.substr(a + 1, b - a - 1) + " exit " + line.substr(b + 1);
    } catch (const std::exception&) {
    }
  }
  return states;
}

}  // namespace

void WaitForEarlierSlurmJobs(const std::string& dir, const SlurmBackendOptions& o, const SweepLog& log,
                             const CommandRunner& runner) {
  const CommandRunner run = OrRunProcess(runner);
  std::ifstream in((fs::path(dir) / "slurm" / "jobs.txt").string());
  std::string job;
  while (std::getline(in, job)) {
    if (job.empty()) continue;
    // Not only when squeue answers: an unanswered query may hide a queued job (FollowJob keeps
    // polling through failures, and gives up with an error after kMaxSqueueFailures).
    const QueueState q = Squeue(run, job);
    if (!q.ok || q.queued > 0) {
      Say(log, "job " + job + " of an earlier invocation " + (q.ok ? "is still queued" : "may still be queued (squeue failed)") +
                   ": waiting for it");
      FollowJob(run, job, o, log, [] { return std::string("earlier job"); });
    }
  }
}

SweepOutcome RunSweepSlurm(const std::string& dir, const std::vector<SweepTask>& tasks, const std::string& binary,
                           const SlurmBackendOptions& o, const SweepLog& log, const CommandRunner& runner) {
  const Clock::time_point start = Clock::now();
  const CommandRunner run = OrRunProcess(runner);
  if (!runner) {
    for (const char* tool : {"sbatch", "squeue"}) {
      if (common::FindExecutable(tool).empty()) {
        throw common::InputError("--backend", "slurm", tool,
                                 "not found on PATH (install the Slurm clients, set SLURM_CONF, or use --backend local)");
      }
    }
  }
  const fs::path slurm_dir = fs::path(dir) / "slurm";
  fs::create_directories(slurm_dir);
  const std::string jobs_file = (slurm_dir / "jobs.txt").string();

  // Jobs an earlier invocation submitted may still run: wait for them before resubmitting.
  WaitForEarlierSlurmJobs(dir, o, log, run);

  SweepOutcome out;
  out.tasks = static_cast<int>(tasks.size());
  std::vector<SweepTask> pending = PendingTasks(dir, tasks);
  out.skipped = out.tasks - static_cast<int>(pending.size());
  Say(log, std::to_string(out.tasks) + " tasks, " + std::to_string(out.skipped) + " finished before, " +
               std::to_string(pending.size()) + " to run on Slurm");
  std::map<std::string, std::string> state_of;  // task id -> Slurm state of its last attempt
  std::map<std::string, std::string> out_of;    // task id -> its last array task's output file
  for (int attempt = 0; !pending.empty(); ++attempt) {
    // The pending tasks in arrays of at most max_array_size; per array its list and job
    // script (the first: pending-A.txt and sweep.sbatch, then pending-A.K.txt, sweep-K.sbatch),
    // then sbatch. Every array is submitted before any is followed.
    const size_t chunk = static_cast<size_t>(std::max(1, o.max_array_size));
    struct Array {
      std::string job;
      std::vector<SweepTask> tasks;
    };
    std::vector<Array> arrays;
    for (size_t first = 0, k = 0; first < pending.size(); first += chunk, ++k) {
      Array a;
      a.tasks.assign(pending.begin() + static_cast<long>(first),
                     pending.begin() + static_cast<long>(std::min(pending.size(), first + chunk)));
      const std::string suffix = k == 0 ? "" : "." + std::to_string(k);
      const std::string list =
          (slurm_dir / ("pending-" + std::to_string(attempt) + suffix + ".txt")).string();
      std::string text;
      for (const SweepTask& t : a.tasks) {
        std::string cmd;
        for (const std::string& arg : TaskCommand(binary, dir, t)) cmd += (cmd.empty() ? "" : " ") + ShellQuote(arg);
        text += t.id + "\t" + cmd + "\n";
      }
      common::WriteFileAtomic(list, text);
      const std::string script =
          (slurm_dir / (k == 0 ? std::string("sweep.sbatch") : "sweep-" + std::to_string(k) + ".sbatch")).string();
      common::WriteFileAtomic(script, SbatchScript(o, dir, list, static_cast<int>(a.tasks.size())));
      const common::ProcessResult r = run({"sbatch", "--parsable", script});
      if (!r.started) throw common::InputError("sbatch", "", "", r.error + ": install the Slurm clients");
      a.job = ParseSbatchJobId(r.output);
      if (r.exit_code != 0 || a.job.empty()) {
        throw common::InputError(script, "sbatch", "exit " + std::to_string(r.exit_code),
                                 "refused the job: " + FirstLine(r.output));
      }
      AppendLine(jobs_file, a.job);
      out.ran += static_cast<int>(a.tasks.size());
      Say(log, "submitted job " + a.job + ": " + std::to_string(a.tasks.size()) + " tasks (attempt " +
                   std::to_string(attempt + 1) + " of " + std::to_string(o.retries + 1) + ")");
      arrays.push_back(std::move(a));
    }
    const std::vector<SweepTask> submitted = pending;
    for (const Array& a : arrays) {
      FollowJob(run, a.job, o, log, [&] {
        int n = 0;
        std::error_code ec;
        for (const SweepTask& t : submitted) n += fs::exists(TaskScorePath(dir, t), ec) ? 1 : 0;
        return std::to_string(n) + "/" + std::to_string(submitted.size()) + " with score.json";
      });
      const std::map<int, std::string> states = SacctStates(run, a.job);
      for (size_t i = 0; i < a.tasks.size(); ++i) {
        const auto it = states.find(static_cast<int>(i));
        state_of[a.tasks[i].id] = it == states.end() ? "" : it->second;
        out_of[a.tasks[i].id] = (slurm_dir / (a.job + "_" + std::to_string(i) + ".out")).string();
      }
    }
    pending = PendingTasks(dir, submitted);
    if (pending.empty() || attempt >= o.retries) break;
    Say(log, std::to_string(pending.size()) + " tasks ended without a complete score.json: resubmitting");
  }
  for (const SweepTask& t : pending) {
    const std::string state = state_of[t.id].empty() ? "state unknown (no accounting)" : state_of[t.id];
    out.failed.push_back(FailedTask{t.id, TaskLogPath(dir, t),
                                    "Slurm: " + state + ", no complete score.json; array output " + out_of[t.id] +
                                        "; the log ends:\n" + common::TailOfFile(TaskLogPath(dir, t), kLogTailLines)});
  }
  out.finished = out.tasks - static_cast<int>(out.failed.size());
  out.wall_seconds = SecondsSince(start);
  return out;
}

}  // namespace testbed
