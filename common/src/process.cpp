#include "common/process.h"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <thread>

#include <malloc.h>

#include "common/errors.h"

extern char** environ;

namespace common {
namespace {

// argv and envp as the C arrays execve wants, built before fork (the child of a threaded
// process may only call async-signal-safe functions).
struct ExecArgs {
  std::string path;                 // resolved program
  std::vector<std::string> args, envs;
  std::vector<char*> argv, envp;

  ExecArgs(const std::vector<std::string>& a, const std::vector<std::string>& env) : args(a) {
    path = args.empty() ? "" : FindExecutable(args[0]);
    // The environment: ours, with `env`'s names replaced.
    for (char** e = environ; e && *e; ++e) {
      const std::string entry = *e;
      const std::string name = entry.substr(0, entry.find('='));
      bool replaced = false;
      for (const std::string& x : env) replaced = replaced || x.substr(0, x.find('=')) == name;
      if (!replaced) envs.push_back(entry);
    }
    for (const std::string& x : env) envs.push_back(x);
    for (std::string& s : args) argv.push_back(s.data());
    argv.push_back(nullptr);
    for (std::string& s : envs) envp.push_back(s.data());
    envp.push_back(nullptr);
  }
};

// In the child: exec, or report errno through `err_fd` (close-on-exec) and exit 127.
[[noreturn]] void ExecOrReport(const ExecArgs& x, int err_fd) {
  ::execve(x.path.c_str(), x.argv.data(), x.envp.data());
  const int e = errno;
  ssize_t ignored = ::write(err_fd, &e, sizeof e);
  (void)ignored;
  ::_exit(127);
}

// Reads the exec error a child reported (0 when it exec'd), closing `fd`.
int ReadExecError(int fd) {
  int e = 0;
  ssize_t n;
  do {
    n = ::read(fd, &e, sizeof e);
  } while (n < 0 && errno == EINTR);
  ::close(fd);
  return n == static_cast<ssize_t>(sizeof e) ? e : 0;
}

}  // namespace

int ExitCodeOf(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

std::string FindExecutable(const std::string& name) {
  if (name.empty()) return "";
  if (name.find('/') != std::string::npos) return ::access(name.c_str(), X_OK) == 0 ? name : "";
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/local/bin:/usr/bin:/bin";
  size_t start = 0;
  while (start <= dirs.size()) {
    const size_t colon = dirs.find(':', start);
    std::string dir = dirs.substr(start, colon == std::string::npos ? std::string::npos : colon - start);
    if (dir.empty()) dir = ".";
    const std::string candidate = dir + "/" + name;
    struct stat st {};
    if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(candidate.c_str(), X_OK) == 0) {
      return candidate;
    }
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  return "";
}

std::string SelfExecutable() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : p.string();
}

ProcessResult RunProcess(const std::vector<std::string>& argv, const std::vector<std::string>& env) {
  ProcessResult r;
  const ExecArgs x(argv, env);
  if (x.path.empty()) {
    r.error = (argv.empty() ? std::string("(empty command)") : argv[0]) + ": not found";
    return r;
  }
  int out[2], err[2];
  if (::pipe2(out, O_CLOEXEC) != 0) {
    r.error = std::string("pipe: ") + std::strerror(errno);
    return r;
  }
  if (::pipe2(err, O_CLOEXEC) != 0) {
    r.error = std::string("pipe: ") + std::strerror(errno);
    ::close(out[0]);
    ::close(out[1]);
    return r;
  }
  const pid_t pid = ::fork();
  if (pid < 0) {
    r.error = std::string("fork: ") + std::strerror(errno);
    for (int fd : {out[0], out[1], err[0], err[1]}) ::close(fd);
    return r;
  }
  if (pid == 0) {
    // Child: stdin from /dev/null, stdout and stderr into the pipe.
    const int devnull = ::open("/dev/null", O_RDONLY);
    if (devnull >= 0) ::dup2(devnull, 0);
    ::dup2(out[1], 1);
    ::dup2(out[1], 2);
    ExecOrReport(x, err[1]);
  }
  ::close(out[1]);
  ::close(err[1]);
  // Read everything the child writes, then its status.
  char buf[4096];
  while (true) {
    const ssize_t n = ::read(out[0], buf, sizeof buf);
    if (n > 0) {
      r.output.append(buf, static_cast<size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      break;
    }
  }
  ::close(out[0]);
  const int exec_error = ReadExecError(err[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (exec_error != 0) {
    r.error = argv[0] + ": " + std::strerror(exec_error);
    return r;
  }
  r.started = true;
  r.exit_code = ExitCodeOf(status);
  return r;
}

pid_t SpawnLogged(const std::vector<std::string>& argv, const std::string& log_path,
                  const std::vector<std::string>& env) {
  const ExecArgs x(argv, env);
  if (x.path.empty()) {
    throw InputError(argv.empty() ? "" : argv[0], "", "", "program not found");
  }
  const int log = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (log < 0) throw InputError(log_path, "", "", std::string("cannot open the log: ") + std::strerror(errno));
  int err[2];
  if (::pipe2(err, O_CLOEXEC) != 0) {
    ::close(log);
    throw InputError(log_path, "", "", std::string("pipe: ") + std::strerror(errno));
  }
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int e = errno;
    for (int fd : {log, err[0], err[1]}) ::close(fd);
    throw InputError(argv[0], "", "", std::string("fork: ") + std::strerror(e));
  }
  if (pid == 0) {
    // Child: dies with the parent; stdin /dev/null; stdout and stderr appended to the log.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(137);  // the parent died before prctl took effect
    const int devnull = ::open("/dev/null", O_RDONLY);
    if (devnull >= 0) ::dup2(devnull, 0);
    ::dup2(log, 1);
    ::dup2(log, 2);
    ExecOrReport(x, err[1]);
  }
  ::close(log);
  ::close(err[1]);
  const int exec_error = ReadExecError(err[0]);
  if (exec_error != 0) {
    int status = 0;
    ::waitpid(pid, &status, 0);
    throw InputError(x.path, "", "", std::string("cannot execute: ") + std::strerror(exec_error));
  }
  return pid;
}

std::string TailOfFile(const std::string& path, int lines) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  std::deque<std::string> tail;
  std::string line;
  while (std::getline(in, line)) {
    tail.push_back(line);
    if (static_cast<int>(tail.size()) > lines) tail.pop_front();
  }
  std::string out;
  for (const std::string& l : tail) out += l + "\n";
  return out;
}

void TuneAllocator() {
#ifdef __GLIBC__
  // A user's own malloc settings win.
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if ((tunables && std::strstr(tunables, "glibc.malloc.")) || std::getenv("MALLOC_ARENA_MAX") ||
      std::getenv("MALLOC_MMAP_THRESHOLD_") || std::getenv("MALLOC_TRIM_THRESHOLD_"))
    return;
  // Setting either threshold disables glibc's dynamic one, so the trim threshold is set only
  // once the mmap threshold took (alone it would leave every block over 128 KB mmapped: 41 s of
  // system time on the default scenario).
  if (mallopt(M_MMAP_THRESHOLD, 32 << 20) == 1) {  // the largest glibc accepts (HEAP_MAX_SIZE / 2)
    // Free memory kept at the heap's top: a step's images and SIFT pyramid (about 200 MB) come
    // back each step; more than this goes back to the system.
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
  }
  // One arena per core (glibc's default is eight per core): a thread arena grows in 64 MB
  // heaps and unmaps a heap as soon as it is free, whatever the trim threshold, so SIFT's
  // 140 MB pyramid in a ridge thread faulted its pages in afresh every step (page faults
  // 549k -> 221k, system time 4.6 -> 2.7 s on the default scenario).
  const unsigned cores = std::thread::hardware_concurrency();
  if (cores > 0) mallopt(M_ARENA_MAX, static_cast<int>(cores));
#endif
}

}  // namespace common
