// `splintr slam --tum DIR` and `--images DIR [--poses FILE]` (issue 19): the hand-made TUM
// fixture (tests/data/tum/loop8), the step selection, the files a run writes for scoring, and
// bad or inconsistent datasets as one line and exit 2.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "../support/run_tool.h"
#include "../support/temp_dir.h"
#include "common/errors.h"
#include "common/tum.h"

namespace {

namespace fs = std::filesystem;
using Result = splintr::testing::ToolResult;
using splintr::testing::Slurp;
using splintr::testing::TempDir;

Result Splintr(const std::string& args, const TempDir& dir) {
  return splintr::testing::RunTool(std::string(SPLINTR_BIN_DIR) + "/splintr " + args, dir);
}

int Lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

std::vector<nlohmann::json> JsonLines(const std::string& path) {
  std::vector<nlohmann::json> out;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) out.push_back(nlohmann::json::parse(line));
  }
  return out;
}

const std::string kFixture = std::string(SPLINTR_SOURCE_DIR) + "/tests/data/tum/loop8";

// A copy of the fixture in `dir`/name with its 16 frames written; returns its path.
std::string CopyFixture(const TempDir& dir, const std::string& name, bool with_groundtruth = true) {
  const fs::path out = dir / name;
  fs::create_directories(out / "rgb");
  for (const char* f : {"rgb.txt", "depth.txt", "groundtruth.txt"}) {
    if (!with_groundtruth && std::string(f) == "groundtruth.txt") continue;
    fs::copy_file(kFixture + "/" + f, out / f);
  }
  // Its frames as `splintr-demo-images --tum-frames` draws them (the README's worked example).
  const auto r = splintr::testing::RunTool(std::string(SPLINTR_BIN_DIR) + "/splintr-demo-images --tum-frames " +
                                               out.string(), dir);
  REQUIRE(r.code == 0);
  return out.string();
}

// Replaces line `number` (1-based) of `path` with `text`.
void ReplaceLine(const std::string& path, int number, const std::string& text) {
  std::ifstream in(path);
  std::string all, line;
  for (int n = 1; std::getline(in, line); ++n) all += (n == number ? text : line) + "\n";
  in.close();
  std::ofstream(path) << all;
}

}  // namespace

TEST_CASE("TUM reader: the fixture's lists and trajectory, interpolation and the optical heading") {
  const auto rgb = common::tum::ReadList(kFixture + "/rgb.txt");
  REQUIRE(rgb.size() == 16);
  CHECK(rgb.front().file == "rgb/1305031102.175304.png");
  CHECK(rgb.front().line == 4);  // after TUM's three header lines
  CHECK(rgb[1].timestamp - rgb[0].timestamp == Approx(0.5));
  const auto gt = common::tum::ReadTrajectory(kFixture + "/groundtruth.txt");
  REQUIRE(gt.size() == 80);
  common::tum::Pose p;
  // Frame 3 lies between two 10 Hz poses, 0.75 m along the first leg (x east).
  REQUIRE(common::tum::Interpolate(gt, rgb[3].timestamp, 0.15, &p));
  CHECK(p.t[0] == Approx(1.8).margin(1e-3));
  CHECK(p.t[1] == Approx(0.0).margin(1e-9));
  CHECK(p.t[2] == Approx(1.0));
  CHECK(common::tum::OpticalHeading(p) == Approx(0.0).margin(1e-6));  // looking east
  // From stop 2 (frame 4) the camera heads north (+y), from stop 4 (frame 8) west.
  REQUIRE(common::tum::Interpolate(gt, rgb[4].timestamp + 0.1, 0.15, &p));
  CHECK(common::tum::OpticalHeading(p) == Approx(M_PI / 2).margin(1e-3));
  REQUIRE(common::tum::Interpolate(gt, rgb[8].timestamp + 0.1, 0.15, &p));
  CHECK(std::fabs(common::tum::OpticalHeading(p)) == Approx(M_PI).margin(1e-3));
  // Outside the trajectory, or across a gap wider than allowed: no pose.
  CHECK_FALSE(common::tum::Interpolate(gt, gt.front().timestamp - 0.01, 0.1, &p));
  CHECK_FALSE(common::tum::Interpolate(gt, gt.back().timestamp + 0.01, 0.1, &p));
  CHECK_FALSE(common::tum::Interpolate(gt, rgb[3].timestamp, 0.05, &p));
  CHECK(common::tum::FormatTimestamp(rgb[0].timestamp) == rgb[0].stamp);
}

TEST_CASE("TUM reader: bad files name the file, line and field") {
  TempDir dir;
  struct Case {
    std::string text, expect;
  } lists[] = {
      {"# only comments\n", "no entries"},
      {"1.0 rgb/a.png\n0.5 rgb/b.png\n", "list.txt:2: field 'timestamp' = '0.5'"},
      {"1.0 rgb/a.png\n1.0 rgb/b.png\n", "must increase"},
      {"1.0 rgb/a.png extra\n", "field 'columns' = '3'"},
      {"nan rgb/a.png\n", "not a finite number"},
  };
  for (const Case& c : lists) {
    INFO(c.text);
    try {
      common::tum::ReadList(dir.Write("list.txt", c.text));
      FAIL("accepted");
    } catch (const common::InputError& e) {
      CHECK(std::string(e.what()).find(c.expect) != std::string::npos);
    }
  }
  Case trajectories[] = {
      {"1.0 0 0 0 0 0 0 1\n2.0 0 0 0 0 0 0.5 0.5\n", "traj.txt:2: field 'qx qy qz qw'"},
      {"1.0 0 0 0 0 0 0 1\n0.9 0 0 0 0 0 0 1\n", "must increase"},
      {"1.0 0 0 0 0 0 1\n", "field 'columns' = '7'"},
      {"1.0 0 0 x 0 0 0 1\n", "field 'tz' = 'x'"},
  };
  for (const Case& c : trajectories) {
    INFO(c.text);
    try {
      common::tum::ReadTrajectory(dir.Write("traj.txt", c.text));
      FAIL("accepted");
    } catch (const common::InputError& e) {
      CHECK(std::string(e.what()).find(c.expect) != std::string::npos);
    }
  }
}

TEST_CASE("slam --tum maps the fixture: steps picked every metre along its ground truth, the loop closed") {
  TempDir dir;
  const std::string seq = CopyFixture(dir, "loop8");
  const Result r = Splintr("slam --tum " + seq + " --out " + dir / "run", dir);
  INFO(r.err);
  REQUIRE(r.code == 0);
  // Distance selection (auto, with groundtruth.txt): the 8 stops, not the frames between them.
  const auto steps = JsonLines(dir / "run/steps.jsonl");
  REQUIRE(steps.size() == 8);
  const auto rgb = common::tum::ReadList(seq + "/rgb.txt");
  for (size_t i = 0; i < steps.size(); ++i) {
    INFO(i);
    CHECK(steps[i]["step"] == i);
    CHECK(steps[i]["source"] == "tum");
    CHECK(steps[i]["written"] == nlohmann::json::array({rgb[2 * i].file}));
    CHECK(steps[i]["images"][0] == (fs::path(seq) / rgb[2 * i].file).string());  // absolute
    CHECK(steps[i]["timestamp"].get<double>() == Approx(rgb[2 * i].timestamp).epsilon(1e-12));
  }
  CHECK(r.err.find("distance") != std::string::npos);
  CHECK(Slurp(dir / "run/import.yaml").find("select: auto") != std::string::npos);
  // Six places, the last two steps back at the first two.
  CHECK(r.out.find("nodes: 6") != std::string::npos);
  CHECK(r.out.find("loop closures: 1") != std::string::npos);
  // The same images as a steps file give the same map and events, byte for byte.
  std::string lines;
  for (const auto& s : steps) lines += s["images"][0].get<std::string>() + "\n";
  REQUIRE(Splintr("slam --steps " + dir.Write("steps.txt", lines) + " --out " + dir / "plain", dir).code == 0);
  CHECK(Slurp(dir / "plain/events.jsonl") == Slurp(dir / "run/events.jsonl"));
  CHECK(Slurp(dir / "plain/map.dot") == Slurp(dir / "run/map.dot"));
  // And so does the TUM import again (determinism).
  REQUIRE(Splintr("slam --tum " + seq + " --out " + dir / "again", dir).code == 0);
  CHECK(Slurp(dir / "again/events.jsonl") == Slurp(dir / "run/events.jsonl"));
  CHECK(Slurp(dir / "again/steps.jsonl") == Slurp(dir / "run/steps.jsonl"));
}

TEST_CASE("slam --tum: stride, all, views per step, and no ground truth") {
  TempDir dir;
  const std::string seq = CopyFixture(dir, "loop8");
  auto steps_of = [&](const std::string& args, const std::string& out) {
    const Result r = Splintr("slam --tum " + seq + " --out " + dir / out + " " + args, dir);
    INFO(args << "\n" << r.err);
    REQUIRE(r.code == 0);
    return JsonLines(dir / (out + "/steps.jsonl"));
  };
  CHECK(steps_of("--select all", "all").size() == 16);
  CHECK(steps_of("--select stride --stride 5", "stride").size() == 4);  // frames 0, 5, 10, 15
  const auto pairs = steps_of("--select all --views-per-step 2", "pairs");
  REQUIRE(pairs.size() == 8);
  CHECK(pairs[1]["written"].size() == 2);
  CHECK(pairs[1]["written"][1] == "rgb/1305031103.675304.png");
  // A longer minimum distance: frames 0, 4 and 9, at (0, 0), (2.4, 0) and (0.6, 1.2) m, each at
  // least 2 m from the one before; no later frame is 2 m from (0.6, 1.2).
  const auto far = steps_of("--min-distance-m 2.0", "far");
  REQUIRE(far.size() == 3);
  CHECK(far[1]["written"][0] == "rgb/1305031104.175304.png");
  CHECK(far[2]["written"][0] == "rgb/1305031106.675304.png");
  // Without groundtruth.txt, auto selection is by stride (default 30: one a second at 30 Hz).
  const std::string bare = CopyFixture(dir, "bare", false);
  const Result r = Splintr("slam --tum " + bare + " --out " + dir / "bare_run", dir);
  REQUIRE(r.code == 0);
  CHECK(JsonLines(dir / "bare_run/steps.jsonl").size() == 1);
  CHECK(r.err.find("stride") != std::string::npos);
  // The `import:` section of --config sets the same options.
  const std::string cfg = dir.Write("import.yaml", "import: {select: stride, stride: 4}\n");
  const Result c = Splintr("slam --tum " + seq + " --out " + dir / "cfg --config " + cfg, dir);
  REQUIRE(c.code == 0);
  CHECK(JsonLines(dir / "cfg/steps.jsonl").size() == 4);
  // Every commit carries its input fingerprint (for `splintr score`'s replay).
  const std::string db = Slurp(dir / "cfg/map.db");
  CHECK(db.find("fingerprint") != std::string::npos);
}

TEST_CASE("slam --images: a folder in timestamp order, with a TUM-format trajectory") {
  TempDir dir;
  const std::string seq = CopyFixture(dir, "loop8");
  // The frames alone, named by timestamp; the fixture's ground truth as --poses.
  const std::string folder = dir / "frames";
  fs::create_directories(folder);
  for (const auto& e : fs::directory_iterator(seq + "/rgb")) fs::copy_file(e.path(), folder + "/" + e.path().filename().string());
  const Result r = Splintr("slam --images " + folder + " --poses " + seq + "/groundtruth.txt --out " + dir / "run", dir);
  INFO(r.err);
  REQUIRE(r.code == 0);
  const auto steps = JsonLines(dir / "run/steps.jsonl");
  REQUIRE(steps.size() == 8);
  CHECK(steps[0]["written"][0] == "1305031102.175304.png");
  CHECK(steps[0]["source"] == "images");
  REQUIRE(Splintr("slam --tum " + seq + " --out " + dir / "tum", dir).code == 0);
  CHECK(Slurp(dir / "run/events.jsonl") == Slurp(dir / "tum/events.jsonl"));
  // Names that are no timestamps: sorted by name, stride selection, no timestamps.
  const std::string named = dir / "named";
  fs::create_directories(named);
  const auto rgb = common::tum::ReadList(seq + "/rgb.txt");
  for (int k = 0; k < 3; ++k) fs::copy_file(seq + "/" + rgb[2 * k].file, named + "/img_" + std::to_string(k) + ".png");
  const Result n = Splintr("slam --images " + named + " --select all --out " + dir / "named_run", dir);
  REQUIRE(n.code == 0);
  const auto named_steps = JsonLines(dir / "named_run/steps.jsonl");
  REQUIRE(named_steps.size() == 3);
  CHECK(named_steps[2]["written"][0] == "img_2.png");
  CHECK(named_steps[2]["timestamp"].is_null());
}

TEST_CASE("slam --tum / --images: bad or inconsistent datasets give one line and exit 2") {
  TempDir dir;
  struct Case {
    std::string name;                      // a copy of the fixture, broken by `edit`
    std::function<void(const std::string&)> edit;
    std::string args, expect;
  };
  const std::vector<Case> cases = {
      {"missing_frame", [](const std::string& d) { fs::remove(d + "/rgb/1305031103.175304.png"); }, "",
       "rgb.txt:6: field 'filename' = 'rgb/1305031103.175304.png': missing frame"},
      {"unsorted", [](const std::string& d) { ReplaceLine(d + "/rgb.txt", 6, "1305031102.000000 rgb/1305031103.175304.png"); },
       "", "rgb.txt:6: field 'timestamp'"},
      {"columns", [](const std::string& d) { ReplaceLine(d + "/rgb.txt", 5, "1305031102.675304"); }, "",
       "rgb.txt:5: field 'columns' = '1'"},
      {"quaternion",
       [](const std::string& d) { ReplaceLine(d + "/groundtruth.txt", 10, "1305031102.6753 0.6 0 1 0.5 0.5 0.5 0.9"); },
       "", "groundtruth.txt:10: field 'qx qy qz qw'"},
      {"gt_unsorted",
       [](const std::string& d) { ReplaceLine(d + "/groundtruth.txt", 10, "1305031101.0000 0.6 0 1 -0.5 0.5 -0.5 0.5"); },
       "", "groundtruth.txt:10: field 'timestamp'"},
      {"hi_count",
       [](const std::string& d) {
         std::ofstream(d + "/rgb_hi.txt") << "# companions\n1305031102.175304 rgb/1305031102.175304.png\n";
       },
       "", "rgb_hi.txt: field 'entries' = '1'"},
      {"grouping", [](const std::string&) {}, "--views-per-step 3", "field 'frames' = '16'"},
      {"no_rgb", [](const std::string& d) { fs::remove(d + "/rgb.txt"); }, "", "rgb.txt: missing"},
      {"bad_stride", [](const std::string&) {}, "--select stride --stride 0", "stride"},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    const std::string seq = CopyFixture(dir, c.name);
    c.edit(seq);
    const Result r = Splintr("slam --tum " + seq + " --out " + dir / (c.name + "_out") + " " + c.args, dir);
    CHECK(r.code == 2);
    CHECK(Lines(r.err) == 1);
    CHECK(r.err.find(c.expect) != std::string::npos);
    INFO(r.err);
  }
  // Image folders.
  const std::string seq = CopyFixture(dir, "folder_src", false);
  const std::string named = dir / "named";
  fs::create_directories(named);
  fs::copy_file(seq + "/" + common::tum::ReadList(seq + "/rgb.txt").front().file, named + "/a.png");
  const std::string empty = dir / "empty";
  fs::create_directories(empty);
  const std::string traj = dir.Write("traj.txt", "1.0 0 0 0 0 0 0 1\n");
  struct Simple {
    std::string args, expect;
  } simple[] = {
      {"--images " + named + " --poses " + traj, "names are not timestamps"},
      {"--images " + empty, "no image files"},
      {"--images " + dir / "absent", "no such directory"},
      {"--tum " + seq + " --select distance", "needs a trajectory"},
      {"--images " + seq + "/rgb --poses " + traj, "no step selected"},
      {"", "give the input"},
  };
  for (const Simple& s : simple) {
    INFO(s.args);
    const Result r = Splintr("slam " + s.args + " --out " + dir / "o", dir);
    CHECK(r.code == 2);
    CHECK(Lines(r.err) == 1);
    CHECK(r.err.find(s.expect) != std::string::npos);
    INFO(r.err);
  }
}
