// `splintr score` (issue 19) as a child process: bad input is one line naming the file, field
// and value with exit 2; steps off the trajectory are one warning line; the files written.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "../support/run_tool.h"
#include "../support/slam_run.h"
#include "../support/temp_dir.h"

namespace {

namespace fs = std::filesystem;
using splintr::testing::RunTool;
using splintr::testing::ToolResult;

const std::string kSplintr = std::string(SPLINTR_BIN_DIR) + "/splintr";

// Exit 2 and exactly one line on stderr, naming what it must.
void CheckOneLineError(const ToolResult& r, const std::vector<std::string>& names) {
  INFO(r.err);
  CHECK(r.code == 2);
  CHECK(r.err.rfind("splintr: error: ", 0) == 0);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  for (const std::string& n : names) CHECK(r.err.find(n) != std::string::npos);
}

}  // namespace

TEST_CASE("splintr score: a run against a TUM trajectory writes its three files, steps off it are one warning line") {
  splintr::testing::TempDir dir;
  const splintr::testing::StoredSlamRun run = splintr::testing::MakeStoredSlamRun(dir / "run");
  const std::string traj = dir.Write("gt.txt", splintr::testing::TumTrajectoryOf(run));
  ToolResult r = RunTool(kSplintr + " score --run " + run.dir + " --truth " + traj, dir);
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(r.err.empty());
  for (const char* f : {"score.json", "score_nodes.json", "report.html"}) CHECK(fs::exists(fs::path(run.dir) / f));
  CHECK_FALSE(fs::exists(fs::path(run.dir) / ".lock"));
  // The trajectory starting after step 1: steps 0 and 1 unscored, said once.
  const std::string late = dir.Write("late.txt", splintr::testing::TumTrajectoryOf(run, 100.6));
  r = RunTool(kSplintr + " score --run " + run.dir + " --truth " + late + " --out " + (dir / "late"), dir);
  INFO(r.err);
  CHECK(r.code == 0);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK(r.err.find("2 of 9 steps have no ground truth") != std::string::npos);
  CHECK(r.err.find("steps 0, 1") != std::string::npos);
  CHECK(fs::exists(dir / "late/score.json"));
}

TEST_CASE("splintr score: bad input is one line naming the file, field and value, exit 2") {
  splintr::testing::TempDir dir;
  const splintr::testing::StoredSlamRun run = splintr::testing::MakeStoredSlamRun(dir / "run");
  const std::string traj = dir.Write("gt.txt", splintr::testing::TumTrajectoryOf(run));
  const std::string head = "# ground truth trajectory\n# timestamp tx ty tz qx qy qz qw\n";
  auto score = [&](const std::string& truth, const std::string& extra = "") {
    return RunTool(kSplintr + " score --run " + run.dir + " --truth " + truth + " --out " + (dir / "out") + extra, dir);
  };
  // Not a run folder; a missing truth file.
  fs::create_directories(dir / "empty");
  CheckOneLineError(RunTool(kSplintr + " score --run " + (dir / "empty") + " --truth " + traj + " --out " + (dir / "o"), dir),
                    {dir / "empty/config.yaml", "splintr slam"});
  CheckOneLineError(score(dir / "nope.txt"), {dir / "nope.txt"});
  // Unsorted timestamps, a non-unit quaternion, a wrong column count.
  CheckOneLineError(score(dir.Write("unsorted.txt", head + "100.5 0 0 0 0 0 0 1\n100.2 1 0 0 0 0 0 1\n")),
                    {dir / "unsorted.txt:4", "timestamp", "100.2"});
  CheckOneLineError(score(dir.Write("quat.txt", head + "100.0 0 0 0 0 0 0 1\n101.0 0 0 0 0.1 0 0 1\n")),
                    {dir / "quat.txt:4", "qx qy qz qw", "0.1 0 0 1", "unit quaternion"});
  CheckOneLineError(score(dir.Write("cols.txt", head + "100.0 0 0 0 0 0 1\n")), {dir / "cols.txt:3", "columns", "7"});
  // No step on the trajectory.
  CheckOneLineError(score(dir.Write("elsewhen.txt", head + "5.0 0 0 0 0 0 0 1\n6.0 1 0 0 0 0 0 1\n")),
                    {dir / "elsewhen.txt", "no step of the run"});
  // A truth.json whose steps are not the run's.
  CheckOneLineError(score(dir.Write("truth.json", R"({"format": "splintr-truth/1", "views_per_step": 1,
      "score": {"tolerance_m": 1.5, "exclude_recent_steps": 5, "image_level": true}, "place_edges": [],
      "steps": [{"step": 0, "timestamps": [7.0], "stop": 0, "x": 0, "y": 0, "yaw": 0, "place": 0,
                 "kidnapped": false, "corridor": ""}]})")),
                    {dir / "truth.json", "steps", "100.000000", "do not match"});
  // Options out of range, from a flag and from --set.
  CheckOneLineError(score(traj, " --tolerance-m -1"), {"score.tolerance_m", "-1"});
  CheckOneLineError(score(traj, " --set trajectory.place_spacing_m=0"), {"trajectory.place_spacing_m", "0"});
  CheckOneLineError(score(traj, " --set score.nope=1"), {"score.nope"});
  CHECK_FALSE(fs::exists(dir / "out/score.json"));
}
