// `splintr-sim` render, drive and config end to end, as child processes: one pose function
// (render --place and render --pose of its pose; a drive's front view and render --pose of
// the ground truth it recorded give the same bytes), the configuration dump reloads, and bad
// configuration is one line naming the file, line and key, with exit 2.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "common/format.h"
#include "common/lock.h"
#include "sim/world/load.h"
#include "../support/run_tool.h"

namespace {

using splintr::testing::RunTool;
using splintr::testing::Slurp;
using splintr::testing::TempDir;

const std::string kSim = std::string(SPLINTR_BIN_DIR) + "/splintr-sim";

std::string PoseArg(double x, double y, double yaw) {
  return common::FormatShortest(x) + "," + common::FormatShortest(y) + "," + common::FormatShortest(yaw);
}

size_t Lines(const std::string& s) { return static_cast<size_t>(std::count(s.begin(), s.end(), '\n')); }

// `render --world aliasing_corridor --seed 1000003` (a run's front view of stop 0, scenario
// seed 1) at the pose of a run's truth.jsonl line, with `extra` arguments, into `out`.
int RenderAtTruth(const TempDir& dir, const nlohmann::json& truth, const std::string& extra, const std::string& out) {
  return RunTool(kSim + " render --world aliasing_corridor --seed 1000003 " + extra + " --pose " +
                     PoseArg(truth["x"].get<double>(), truth["y"].get<double>(), truth["yaw"].get<double>()) +
                     " --out " + out,
                 dir)
      .code;
}

}  // namespace

TEST_CASE("render --place N and render --pose of that place's pose write byte-identical images") {
  TempDir dir;
  const sim::World world = sim::LoadWorld("boyd_floor1");
  const sim::Place& place = world.truth.places.at(35);
  REQUIRE(place.yaw != 0.0);  // a turned pose: the rotation's float math matters
  auto r = RunTool(kSim + " render --world boyd_floor1 --place 35 --seed 5 --out " + (dir / "place"), dir);
  REQUIRE(r.code == 0);
  r = RunTool(kSim + " render --world boyd_floor1 --pose " + PoseArg(place.x, place.y, place.yaw) + " --seed 5 --out " +
                  (dir / "pose"),
              dir);
  REQUIRE(r.code == 0);
  for (const char* f : {"rgb.png", "rgb_hi.png", "depth.png", "labels.png"}) {
    INFO(f);
    const std::string a = Slurp(dir / ("place/" + std::string(f)));
    CHECK(a.size() > 1000);
    CHECK(a == Slurp(dir / ("pose/" + std::string(f))));
  }
}

TEST_CASE("render --pose of the ground-truth pose a drive recorded gives the drive's frame byte for byte") {
  TempDir dir;
  // One stop: the start, turned, so the robot's settled pose is not a round number.
  const std::string route = dir.Write("route.yaml", "start: {x: 4.3, y: 0.2, yaw: 0.7}\nwaypoints: []\n");
  auto r = RunTool(kSim + " drive --world aliasing_corridor --route " + route + " --seed 0 --out " + (dir / "drive"), dir);
  REQUIRE(r.code == 0);
  const nlohmann::json poses = nlohmann::json::parse(Slurp(dir / "drive/poses.json"));
  REQUIRE(poses["views"].size() == 4);
  const nlohmann::json& front = poses["views"][0];
  REQUIRE(front["view"] == "front");
  REQUIRE(front["stop"] == 0);
  const nlohmann::json& gt = front["ground_truth"];
  // The front view of stop 0 was rendered with noise seed 0 * 1000003 + 0 * 4 + 0 = 0.
  r = RunTool(kSim + " render --world aliasing_corridor --seed 0 --pose " +
                  PoseArg(gt["x"].get<double>(), gt["y"].get<double>(), gt["yaw"].get<double>()) + " --out " +
                  (dir / "render"),
              dir);
  REQUIRE(r.code == 0);
  CHECK(Slurp(dir / "drive/stop_000/front.png") == Slurp(dir / "render/rgb.png"));
  CHECK(Slurp(dir / "drive/stop_000/front_hi.png") == Slurp(dir / "render/rgb_hi.png"));
  CHECK(Slurp(dir / "drive/stop_000/front_depth.png") == Slurp(dir / "render/depth.png"));
  // The saved drive.yaml is a configuration too: a drive with it repeats the run.
  r = RunTool(kSim + " drive --world aliasing_corridor --route " + route + " --config " + (dir / "drive/drive.yaml") +
                  " --seed 0 --out " + (dir / "again"),
              dir);
  REQUIRE(r.code == 0);
  CHECK(Slurp(dir / "again/stop_000/left.png") == Slurp(dir / "drive/stop_000/left.png"));
}

TEST_CASE("render --pose of the ground-truth pose of a run's step gives that step's frame byte for byte") {
  TempDir dir;
  // One stop of a scenario, its front view only; truth.jsonl records the stop's pose (the
  // front view's) at round-trip precision.
  const std::string route = dir.Write("route.yaml", "start: {x: 2.6, y: -0.3, yaw: 0.4}\nwaypoints: []\n");
  const std::string scenario = dir.Write("s.yaml", "world: aliasing_corridor\nroute: " + route +
                                                       "\nviews: [front]\nmax_stops: 1\nbaselines: []\n"
                                                       "splintr: {ridges: {text: {enabled: false}}}\n");
  auto r = RunTool(kSim + " run " + scenario + " --quiet --out " + (dir / "run"), dir);
  REQUIRE(r.code == 0);
  const nlohmann::json truth = nlohmann::json::parse(Slurp(dir / "run/truth.jsonl"));
  REQUIRE(truth["step"] == 0);
  // The run's front view of stop 0 had noise seed 1 * 1000003 + 0 * 4 + 0 (scenario seed 1).
  REQUIRE(RenderAtTruth(dir, truth, "", dir / "render") == 0);
  const std::string frame = Slurp(dir / "run/frames/step_000_front.png");
  REQUIRE(frame.size() > 1000);
  CHECK(frame == Slurp(dir / "render/rgb.png"));
}

TEST_CASE("with auto exposure on, a run's first frame and render --pose of its pose are byte-identical too") {
  TempDir dir;
  // The run's camera settles its auto exposure on its first view, as a fresh render does.
  const std::string route = dir.Write("route.yaml", "start: {x: 2.6, y: -0.3, yaw: 0.4}\nwaypoints: []\n");
  const std::string ae = "webcam: {color: {sensor_model: {auto_exposure: {enabled: true}}}}";
  const std::string scenario = dir.Write("s.yaml", "world: aliasing_corridor\nroute: " + route +
                                                       "\nviews: [front]\nmax_stops: 1\nbaselines: []\n"
                                                       "splintr: {ridges: {text: {enabled: false}}}\nsim: {" + ae + "}\n");
  auto r = RunTool(kSim + " run " + scenario + " --quiet --out " + (dir / "run"), dir);
  REQUIRE(r.code == 0);
  const nlohmann::json truth = nlohmann::json::parse(Slurp(dir / "run/truth.jsonl"));
  const std::string config = dir.Write("ae.yaml", ae + "\n");
  REQUIRE(RenderAtTruth(dir, truth, "--config " + config, dir / "render") == 0);
  const std::string frame = Slurp(dir / "run/frames/step_000_front.png");
  REQUIRE(frame.size() > 1000);
  CHECK(frame == Slurp(dir / "render/rgb.png"));
  // Without the config the frame differs: the exposure is another.
  REQUIRE(RenderAtTruth(dir, truth, "", dir / "manual") == 0);
  CHECK(frame != Slurp(dir / "manual/rgb.png"));
}

TEST_CASE("config --dump prints every section, and its output reloads to the same configuration") {
  TempDir dir;
  auto r = RunTool(kSim + " config --dump", dir);
  REQUIRE(r.code == 0);
  for (const char* section : {"\nrobot:", "\nodometry:", "\nmotion:", "\ncapture:", "\nwebcam:", "\ndepth:", "\nrenderer:"}) {
    CHECK(r.out.find(section) != std::string::npos);
  }
  CHECK_THAT(r.out, Catch::Contains("z_m: 0.992") && Catch::Contains("# "));
  // Edited and reloaded, through config --dump and through render.
  std::string edited = r.out;
  edited.replace(edited.find("z_m: 0.992"), 10, "z_m: 1.25");
  const std::string file = dir.Write("robot.yaml", edited);
  auto again = RunTool(kSim + " config --dump --config " + file, dir);
  REQUIRE(again.code == 0);
  CHECK(again.out.substr(again.out.find('\n')) == edited.substr(edited.find('\n')));
  CHECK(RunTool(kSim + " render --world aliasing_corridor --place 2 --config " + file + " --out " + (dir / "o"), dir).code == 0);
}

TEST_CASE("bad configuration for config, render and drive: one line with file, line and key, exit 2") {
  TempDir dir;
  const std::string bad = dir.Write("bad.yaml", "webcam:\n  mount:\n    z_m: 7\n");
  const std::string route = dir.Write("route.yaml", "start: {x: 2, y: 0}\nwaypoints: []\n");
  for (const std::string& cmd :
       {kSim + " config --dump --config " + bad, kSim + " render --world aliasing_corridor --place 2 --config " + bad +
                                                     " --out " + (dir / "o"),
        kSim + " drive --world aliasing_corridor --route " + route + " --options " + bad + " --out " + (dir / "o")}) {
    INFO(cmd);
    const auto r = RunTool(cmd, dir);
    CHECK(r.code == 2);
    CHECK(Lines(r.err) == 1);
    CHECK_THAT(r.err, Catch::Contains("bad.yaml:3") && Catch::Contains("webcam.mount.z_m = 7"));
  }
  const auto typo = RunTool(kSim + " config --dump --config " + dir.Write("typo.yaml", "depth:\n  deph: {}\n"), dir);
  CHECK(typo.code == 2);
  CHECK_THAT(typo.err, Catch::Contains("typo.yaml:2") && Catch::Contains("depth.deph"));
  CHECK(RunTool(kSim + " config", dir).code == 2);  // nothing to do without --dump
}

// ---- Output directories (issue 14): locked for the run, never the root or a file, and a
// map.db that splintr-sim run did not make is not deleted.

TEST_CASE("run, build-world and cascade-data refuse --out of /, a file, or a directory another run holds") {
  TempDir dir;
  const std::string scenario = std::string(SPLINTR_SOURCE_DIR) + "/scenarios/boyd_floor1.yaml";
  const std::string plan = std::string(SPLINTR_SOURCE_DIR) + "/assets/hallways/elevator_lobbies/plan.yaml";
  const std::string file = dir.Write("a_file", "user data");
  const common::OutputDirLock held(dir / "busy");  // as a running command would hold it
  const std::string pid = "locked by pid " + std::to_string(::getpid());
  struct Case {
    std::string args, expect;
  } cases[] = {
      {"run " + scenario + " --out /", "file-system root"},
      {"run " + scenario + " --out " + file, "not a directory"},
      {"run " + scenario + " --out " + (dir / "busy"), pid},
      {"build-world " + plan + " -o /", "file-system root"},
      {"build-world " + plan + " -o " + file, "not a directory"},
      {"build-world " + plan + " -o " + (dir / "busy"), pid},
      {"cascade-data --world elevator_lobbies --object exit_sign --positives 1 --negatives 0 --out " + file,
       "not a directory"},
      {"cascade-data --world elevator_lobbies --object exit_sign --positives 1 --negatives 0 --out " + (dir / "busy"),
       pid},
  };
  for (const Case& c : cases) {
    INFO(c.args);
    const auto r = RunTool(kSim + " " + c.args, dir);
    CHECK(r.code == 2);
    CHECK(Lines(r.err) == 1);
    CHECK_THAT(r.err, Catch::Contains(c.expect));
  }
  CHECK(Slurp(file) == "user data");
  CHECK_FALSE(std::filesystem::exists(dir / "busy/map.db"));
  CHECK_FALSE(std::filesystem::exists(dir / "busy/world.gltf"));
}

TEST_CASE("run without --resume does not delete a map.db it did not make") {
  TempDir dir;
  const std::string scenario = std::string(SPLINTR_SOURCE_DIR) + "/scenarios/boyd_floor1.yaml";
  std::filesystem::create_directories(dir / "out");
  const std::string db = dir.Write("out/map.db", "somebody's map");
  const auto r = RunTool(kSim + " run " + scenario + " --out " + (dir / "out"), dir);
  CHECK(r.code == 2);
  CHECK(Lines(r.err) == 1);
  CHECK_THAT(r.err, Catch::Contains("map.db") && Catch::Contains("--resume") && Catch::Contains("empty directory"));
  CHECK(Slurp(db) == "somebody's map");
  CHECK_FALSE(std::filesystem::exists(dir / "out/.lock"));  // released at exit
}

TEST_CASE("a scenario with a NaN start or a corrupt event row: one line, exit 2") {
  TempDir dir;
  for (const std::string& yaml : {std::string("world: boyd_floor1\nroute: r.yaml\nstart: {x: .nan, y: 0}\n"),
                                 std::string("world: boyd_floor1\nroute: r.yaml\nevents:\n  - [1, 2]\n"),
                                 std::string("world: boyd_floor1\nroute: r.yaml\n[a, b]: 1\n")}) {
    INFO(yaml);
    const std::string path = dir.Write("s.yaml", yaml);
    const auto r = RunTool(kSim + " run " + path + " --out " + (dir / "out"), dir);
    CHECK(r.code == 2);
    CHECK(Lines(r.err) == 1);
    CHECK_THAT(r.err, Catch::Contains("s.yaml") && !Catch::Contains("internal error"));
  }
}
