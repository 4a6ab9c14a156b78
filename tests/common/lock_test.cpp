// common/lock.h: output directories a user could mean, and the exclusive lock a run holds on
// one (a second lock on the same directory fails at once, naming the holder's pid).
#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "common/errors.h"
#include "common/lock.h"
#include "../support/temp_dir.h"

namespace fs = std::filesystem;
using splintr::testing::TempDir;

TEST_CASE("CheckOutputDir refuses the root, an existing file and an empty name", "[lock]") {
  TempDir dir;
  const std::string file = dir.Write("a_file", "user data");
  for (const std::string& bad : {std::string("/"), std::string("//"), std::string("/tmp/.."), file, std::string()}) {
    INFO(bad);
    try {
      common::CheckOutputDir(bad, "--out");
      FAIL("accepted");
    } catch (const common::InputError& e) {
      CHECK(e.field() == "--out");
      CHECK(e.value() == bad);
    }
  }
  CHECK_NOTHROW(common::CheckOutputDir(dir.path(), "--out"));
  CHECK_NOTHROW(common::CheckOutputDir(dir / "not/yet/made", "--out"));
  CHECK(std::ifstream(file).good());  // nothing touched
}

TEST_CASE("OutputDirLock: a second lock fails at once naming the holder's pid; released on destruction",
          "[lock]") {
  TempDir dir;
  const std::string out = dir / "run";
  {
    const common::OutputDirLock first(out);
    CHECK(fs::is_directory(out));
    CHECK(fs::exists(first.path()));
    try {
      const common::OutputDirLock second(out);
      FAIL("two locks on one directory");
    } catch (const common::InputError& e) {
      CHECK(e.field() == "--out");
      CHECK(e.value() == out);
      CHECK_THAT(e.problem(), Catch::Contains("locked by pid " + std::to_string(::getpid())));
    }
    // The same directory written another way is the same lock.
    CHECK_THROWS_AS(common::OutputDirLock(out + "/."), common::InputError);
  }
  CHECK_FALSE(fs::exists(fs::path(out) / ".lock"));  // removed on release
  CHECK_NOTHROW(common::OutputDirLock(out));          // and free again
  // A stale lock file (a killed holder) does not lock.
  std::ofstream(fs::path(out) / ".lock") << "999999\n";
  CHECK_NOTHROW(common::OutputDirLock(out));
}
