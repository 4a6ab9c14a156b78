// Child processes: run a command and capture its output and exit code (RunProcess), or start
// one in the background with its output appended to a log file (SpawnLogged). fork + exec,
// never a shell: arguments are passed as they are. The sweep backends run through these.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace common {

struct ProcessResult {
  bool started = false;   // false: the program could not be executed (see `error`)
  int exit_code = -1;     // the exit status; 128 + N when killed by signal N; -1 when not started
  std::string output;     // stdout and stderr, interleaved as written
  std::string error;      // why it did not start ("sbatch: No such file or directory")
};

// Runs `argv` (argv[0] looked up on PATH when it has no '/') with `env` ("NAME=value")
// added to this process's environment, waits for it and returns its merged output.
ProcessResult RunProcess(const std::vector<std::string>& argv, const std::vector<std::string>& env = {});

// Starts `argv` in the background, its stdin /dev/null and its stdout and stderr appended to
// `log_path` (created if needed), `env` added to the environment. The child is killed
// (SIGKILL) when this process dies (PR_SET_PDEATHSIG), so a killed parent leaves no
// orphan writing into its files. Returns the child's pid; throws InputError naming the log
// or the program when the log cannot be opened or the program cannot be executed.
pid_t SpawnLogged(const std::vector<std::string>& argv, const std::string& log_path,
                  const std::vector<std::string>& env = {});

// The exit status of a waitpid() status word: the exit code, or 128 + the signal.
int ExitCodeOf(int wait_status);

// The full path of `name` on PATH (or `name` itself when it contains '/' and is executable);
// "" when there is none.
std::string FindExecutable(const std::string& name);

// Sets glibc malloc's thresholds for a process that allocates and frees large images every
// frame (called first thing in main): blocks up to 32 MB (a 1600x1200 RGBA float render is
// 30.7 MB) come from the heap instead of a fresh mmap each, the heap keeps up to 256 MB free at
// its top, and there is one arena per core. Each fresh mapping is paid again in page faults
// and zeroed pages: on the default scenario this took 47 -> 41 s wall, 10 -> 4 s system time,
// and the arenas page faults 549k -> 221k (docs/performance.md). Results are unchanged; only
// where memory comes from. Does nothing when the user set malloc's own tunables (GLIBC_TUNABLES
// glibc.malloc.*, MALLOC_ARENA_MAX, MALLOC_MMAP_THRESHOLD_, MALLOC_TRIM_THRESHOLD_) and on
// other C libraries.
void TuneAllocator();

// This process's executable (/proc/self/exe resolved).
std::string SelfExecutable();

// The last `lines` lines of a file ("" when it cannot be read), for error reports.
std::string TailOfFile(const std::string& path, int lines);

}  // namespace common
