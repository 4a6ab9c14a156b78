// The TUM trajectory reader, interpolation at step timestamps, and places made from a
// trajectory (testbed/trajectory.h).
#include "testbed/trajectory.h"

#include <cmath>
#include <string>

#include <catch2/catch.hpp>

#include "../support/input_error.h"
#include "../support/temp_dir.h"
#include "common/errors.h"

namespace {

using testbed::TrajectoryPose;

const std::string kLTurn = std::string(SPLINTR_SOURCE_DIR) + "/tests/data/tum/l_turn_groundtruth.txt";
constexpr double kPi = 3.14159265358979323846;
// The fixture's quaternions have 4 decimals: headings from them are good to ~1e-4 rad.
constexpr double kHeadingTolerance = 2e-4;
constexpr double kExact = 1e-9;  // positions interpolated from 4-decimal inputs, m

}  // namespace

TEST_CASE("TUM trajectory: the hand-written fixture reads with its header skipped") {
  const std::vector<TrajectoryPose> t = testbed::ReadTumTrajectory(kLTurn);
  REQUIRE(t.size() == 8);
  CHECK(t[0].t == Approx(1000.0));
  CHECK(t[3].x == Approx(1.5));
  CHECK(t[3].y == Approx(0.5));
  CHECK(t[3].z == Approx(1.2));
  CHECK(t[3].qx == Approx(-0.6533).margin(1e-4));  // as written, normalised (the file rounds to 4 decimals)
  CHECK(t[7].t == Approx(1004.5));
  // The optical axis' heading: +x, 45 degrees, +y.
  CHECK(testbed::OpticalHeading(t[0]) == Approx(0.0).margin(kHeadingTolerance));
  CHECK(testbed::OpticalHeading(t[3]) == Approx(kPi / 4).margin(kHeadingTolerance));
  CHECK(testbed::OpticalHeading(t[4]) == Approx(kPi / 2).margin(kHeadingTolerance));
}

TEST_CASE("TUM trajectory: poses interpolated between the bracketing poses, none outside or across a gap") {
  const std::vector<TrajectoryPose> t = testbed::ReadTumTrajectory(kLTurn);
  constexpr double kGap = 0.5;
  // Linear position, slerped heading.
  auto p = testbed::InterpolatePose(t, 1000.25, kGap);
  REQUIRE(p);
  CHECK(p->x == Approx(0.25).margin(kExact));
  CHECK(p->y == Approx(0.0).margin(kExact));
  CHECK(testbed::OpticalHeading(*p) == Approx(0.0).margin(kHeadingTolerance));
  p = testbed::InterpolatePose(t, 1001.25, kGap);
  REQUIRE(p);
  CHECK(p->x == Approx(1.25).margin(kExact));
  CHECK(p->y == Approx(0.25).margin(kExact));
  CHECK(testbed::OpticalHeading(*p) == Approx(kPi / 8).margin(kHeadingTolerance));
  CHECK(std::hypot(std::hypot(p->qx, p->qy), std::hypot(p->qz, p->qw)) == Approx(1.0).margin(1e-12));
  p = testbed::InterpolatePose(t, 1001.75, kGap);
  REQUIRE(p);
  CHECK(testbed::OpticalHeading(*p) == Approx(3 * kPi / 8).margin(kHeadingTolerance));
  // A pose exactly at the time, the first and the last included.
  p = testbed::InterpolatePose(t, 1000.0, kGap);
  REQUIRE(p);
  CHECK(p->x == 0.0);
  p = testbed::InterpolatePose(t, 1004.5, kGap);
  REQUIRE(p);
  CHECK(p->y == Approx(3.5));
  // Outside the trajectory.
  CHECK_FALSE(testbed::InterpolatePose(t, 999.999, kGap));
  CHECK_FALSE(testbed::InterpolatePose(t, 1004.501, kGap));
  // The 1.5 s gap: no pose with max_gap_s 0.5, interpolated with 2.
  CHECK_FALSE(testbed::InterpolatePose(t, 1003.0, kGap));
  p = testbed::InterpolatePose(t, 1003.0, 2.0);
  REQUIRE(p);
  CHECK(p->x == Approx(1.5).margin(kExact));
  CHECK(p->y == Approx(2.0 + 1.0 / 3.0).margin(kExact));
}

TEST_CASE("TUM trajectory: bad files are errors naming the file, line, field and value") {
  splintr::testing::TempDir dir;
  const std::string header = "# ground truth trajectory\n# timestamp tx ty tz qx qy qz qw\n";
  const std::string ok = "1.0 0 0 0 0 0 0 1\n";
  auto error_of = [&](const std::string& name, const std::string& text) {
    const std::string path = dir.Write(name, text);
    return splintr::testing::InputErrorOf([&] { testbed::ReadTumTrajectory(path); }, name);
  };
  // Unsorted (and repeated) timestamps.
  common::InputError e = error_of("unsorted.txt", header + ok + "0.5 1 0 0 0 0 0 1\n");
  CHECK(e.file() == dir / "unsorted.txt:4");
  CHECK(e.field() == "timestamp");
  CHECK(e.value() == "0.5");
  e = error_of("repeated.txt", header + ok + "1.0 1 0 0 0 0 0 1\n");
  CHECK(e.field() == "timestamp");
  // A quaternion off unit by more than 1e-3 (and one just inside).
  e = error_of("norm.txt", header + ok + "2.0 0 0 0 0 0 0 1.002\n");
  CHECK(e.file() == dir / "norm.txt:4");
  CHECK(e.field() == "qx qy qz qw");
  CHECK(e.value() == "0 0 0 1.002");
  CHECK_NOTHROW(testbed::ReadTumTrajectory(dir.Write("near.txt", header + ok + "2.0 0 0 0 0 0 0 1.0009\n")));
  // Wrong column counts, a word that is not a number, a non-finite value.
  e = error_of("seven.txt", header + "1.0 0 0 0 0 0 1\n");
  CHECK(e.file() == dir / "seven.txt:3");
  CHECK(e.field() == "columns");
  CHECK(e.value() == "7");
  e = error_of("nine.txt", header + ok + "2.0 0 0 0 0 0 0 1 5\n");
  CHECK(e.value() == "9");
  e = error_of("word.txt", header + "1.0 0 zero 0 0 0 0 1\n");
  CHECK(e.field() == "ty");
  CHECK(e.value() == "zero");
  e = error_of("nan.txt", header + "1.0 nan 0 0 0 0 0 1\n");
  CHECK(e.field() == "tx");
  // No pose; no file.
  e = error_of("empty.txt", header);
  CHECK(e.file() == dir / "empty.txt");
  e = splintr::testing::InputErrorOf([&] { testbed::ReadTumTrajectory(dir / "missing.txt"); }, "missing.txt");
  CHECK(e.file() == dir / "missing.txt");
}

TEST_CASE("trajectory places: a new place every spacing, revisits reuse places, adjacency along the walk") {
  const std::vector<TrajectoryPose> t = testbed::ReadTumTrajectory(kLTurn);
  const testbed::TrajectoryPlaces p = testbed::PlacesOf(t, 1.0);
  // Worked by hand (trajectory.h: walk points a quarter spacing apart, a new place at the
  // first point 1 m from every place).
  REQUIRE(p.places.size() == 5);
  const double want[5][2] = {{0, 0}, {1, 0}, {1.5, 1}, {1.5, 2}, {1.5, 3}};
  for (int i = 0; i < 5; ++i) {
    CHECK(p.places[i].id == i);
    CHECK(p.places[i].x == Approx(want[i][0]).margin(kExact));
    CHECK(p.places[i].y == Approx(want[i][1]).margin(kExact));
  }
  CHECK(p.edges == std::vector<std::pair<int, int>>{{0, 1}, {1, 2}, {2, 3}, {3, 4}});
  CHECK(p.Nearest(1.4, 2.4) == 3);
  CHECK(p.Nearest(-5, -5) == 0);
  // Half the spacing: more places.
  CHECK(testbed::PlacesOf(t, 0.5).places.size() > 8);
  // Out and back along a line: the way back makes no new place.
  std::vector<TrajectoryPose> there_and_back;
  for (int k = 0; k <= 8; ++k) there_and_back.push_back({static_cast<double>(k), k <= 4 ? k * 1.0 : 8.0 - k, 0, 0, 0, 0, 0, 1});
  const testbed::TrajectoryPlaces b = testbed::PlacesOf(there_and_back, 1.0);
  CHECK(b.places.size() == 5);
  CHECK(b.edges == std::vector<std::pair<int, int>>{{0, 1}, {1, 2}, {2, 3}, {3, 4}});
}

TEST_CASE("trajectory truth: each step at its interpolated pose and nearest place, steps off it unmatched") {
  const std::vector<TrajectoryPose> t = testbed::ReadTumTrajectory(kLTurn);
  testbed::TrajectoryPlaces places = testbed::PlacesOf(t, 1.0);
  const testbed::TrajectoryOptions options;  // max_gap_s 0.5
  std::vector<int> unmatched;
  // Steps at 999 (before), 1000.25, 1002.0, 1003.0 (in the gap), 1004.5, none (no timestamp).
  const std::vector<testbed::StepTruth> truth = testbed::TruthFromTrajectory(
      t, {999.0, 1000.25, 1002.0, 1003.0, 1004.5, std::nullopt}, options, &places, &unmatched);
  CHECK(unmatched == std::vector<int>{0, 3, 5});
  REQUIRE(truth.size() == 3);
  CHECK(truth[0].step == 1);
  CHECK(truth[0].stop == 1);
  CHECK(truth[0].x == Approx(0.25));
  CHECK(truth[0].place == 0);
  CHECK(truth[1].step == 2);
  CHECK(truth[1].place == 2);
  CHECK(truth[1].yaw == Approx(kPi / 2).margin(kHeadingTolerance));
  CHECK(truth[2].step == 4);
  CHECK(truth[2].place == 4);
  CHECK_FALSE(truth[2].kidnapped);
  CHECK(truth[2].corridor.empty());
  // Consecutive matched steps' places joined: 0-2 and 2-4 besides the walk's edges.
  CHECK(places.edges == std::vector<std::pair<int, int>>{{0, 1}, {0, 2}, {1, 2}, {2, 3}, {2, 4}, {3, 4}});
}

TEST_CASE("trajectory options: defaults, ranges") {
  const testbed::TrajectoryOptions o;
  CHECK(o.max_gap_s == 0.5);
  CHECK(o.place_spacing_m == 1.0);
  CHECK(o.Validate().empty());
  CHECK_FALSE(testbed::TrajectoryOptions{.place_spacing_m = 0.0}.Validate().empty());
  CHECK_FALSE(testbed::TrajectoryOptions{.max_gap_s = -1}.Validate().empty());
}
