// Child processes (common/process.h): output and exit codes captured, a missing program
// reported, a logged background child appending to its log with the environment it was given
// and dying with its parent.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "../support/temp_dir.h"
#include "common/errors.h"
#include "common/process.h"

namespace common {
namespace {

using splintr::testing::Slurp;
using splintr::testing::TempDir;

TEST_CASE("RunProcess captures stdout and stderr and the exit code", "[process]") {
  const ProcessResult r = RunProcess({"sh", "-c", "echo out; echo err >&2; exit 7"});
  CHECK(r.started);
  CHECK(r.exit_code == 7);
  CHECK(r.output.find("out\n") != std::string::npos);
  CHECK(r.output.find("err\n") != std::string::npos);
  // Arguments pass as they are: no shell splits or expands them.
  const ProcessResult e = RunProcess({"printf", "%s|", "a b", "$HOME", "'q'"});
  CHECK(e.output == "a b|$HOME|'q'|");
  // The environment additions replace ours.
  const ProcessResult v = RunProcess({"sh", "-c", "echo $OMP_THREAD_LIMIT"}, {"OMP_THREAD_LIMIT=1"});
  CHECK(v.output == "1\n");
  // A signal is 128 + its number.
  CHECK(RunProcess({"sh", "-c", "kill -9 $$"}).exit_code == 128 + 9);
}

TEST_CASE("RunProcess reports a program that does not exist without running anything", "[process]") {
  const ProcessResult r = RunProcess({"splintr-no-such-program-x"});
  CHECK_FALSE(r.started);
  CHECK(r.exit_code == -1);
  CHECK(r.error.find("splintr-no-such-program-x") != std::string::npos);
  CHECK(FindExecutable("splintr-no-such-program-x").empty());
  CHECK(FindExecutable("sh").find("/sh") != std::string::npos);
}

TEST_CASE("SpawnLogged appends the child's output to its log", "[process]") {
  TempDir dir;
  const std::string log = dir.Write("log.txt", "header\n");
  const pid_t pid = SpawnLogged({"sh", "-c", "echo one; echo two >&2; exit 4"}, log, {"X=5"});
  int status = 0;
  REQUIRE(::waitpid(pid, &status, 0) == pid);
  CHECK(ExitCodeOf(status) == 4);
  CHECK(Slurp(log) == "header\none\ntwo\n");
  CHECK(TailOfFile(log, 2) == "one\ntwo\n");
  CHECK_THROWS_AS(SpawnLogged({"splintr-no-such-program-x"}, log), InputError);
  CHECK_THROWS_AS(SpawnLogged({"sh", "-c", "true"}, dir / "no/such/dir/log.txt"), InputError);
}

TEST_CASE("a SpawnLogged child dies with its parent", "[process]") {
  TempDir dir;
  // An intermediate process spawns a long sleeper, reports its pid, and is killed (SIGKILL).
  int fds[2];
  REQUIRE(::pipe(fds) == 0);
  const pid_t middle = ::fork();
  REQUIRE(middle >= 0);
  if (middle == 0) {
    ::close(fds[0]);
    const pid_t sleeper = SpawnLogged({"sleep", "60"}, dir / "sleep.log");
    ssize_t n = ::write(fds[1], &sleeper, sizeof sleeper);
    (void)n;
    ::pause();
    ::_exit(0);
  }
  ::close(fds[1]);
  pid_t sleeper = 0;
  REQUIRE(::read(fds[0], &sleeper, sizeof sleeper) == static_cast<ssize_t>(sizeof sleeper));
  ::close(fds[0]);
  CHECK(::kill(sleeper, 0) == 0);  // alive
  ::kill(middle, SIGKILL);
  ::waitpid(middle, nullptr, 0);
  // The sleeper is reparented and killed by PR_SET_PDEATHSIG: it is gone within a few seconds.
  bool gone = false;
  for (int i = 0; i < 100 && !gone; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const std::string stat = Slurp("/proc/" + std::to_string(sleeper) + "/stat");
    // Gone, or a zombie waiting for its new parent to reap it.
    gone = stat.empty() || stat.find(") Z ") != std::string::npos;
  }
  CHECK(gone);
}

}  // namespace
}  // namespace common
