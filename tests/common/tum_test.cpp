// common/tum.h on hostile files (issue 19; run under the sanitizers with the rest of
// common_tests): binary garbage, a line of a million characters, CRLF endings, numbers out of
// range, a trajectory that doubles back in time — each an InputError naming file:line, or
// read as TUM means it.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "../support/input_error.h"
#include "../support/temp_dir.h"
#include "common/errors.h"
#include "common/tum.h"

namespace {

using splintr::testing::TempDir;

std::string ListError(const TempDir& dir, const std::string& text) {
  const std::string path = dir.Write("rgb.txt", text);
  return splintr::testing::InputErrorOf([&] { common::tum::ReadList(path); }, text).what();
}

std::string TrajectoryError(const TempDir& dir, const std::string& text) {
  const std::string path = dir.Write("groundtruth.txt", text);
  return splintr::testing::InputErrorOf([&] { common::tum::ReadTrajectory(path); }, text).what();
}

}  // namespace

TEST_CASE("tum: lists read TUM's comments, CRLF and exact stamps", "[tum]") {
  TempDir dir;
  const auto l = common::tum::ReadList(dir.Write("rgb.txt", "# color images\r\n\r\n1305031102.175304 rgb/a.png\r\n"
                                                            "  1305031102.211214\trgb/b.png  \r\n"));
  REQUIRE(l.size() == 2);
  CHECK(l[0].stamp == "1305031102.175304");
  CHECK(l[0].line == 3);
  CHECK(l[1].file == "rgb/b.png");
  CHECK(l[1].timestamp == Approx(1305031102.211214).epsilon(1e-15));
}

TEST_CASE("tum: hostile lists and trajectories are one InputError naming file:line", "[tum][hostile]") {
  TempDir dir;
  CHECK(ListError(dir, std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16)).find("rgb.txt:1") != std::string::npos);
  CHECK(ListError(dir, "1.0 " + std::string(1000000, 'a') + " b\n").find("field 'columns' = '3'") != std::string::npos);
  CHECK(ListError(dir, "1e999 rgb/a.png\n").find("not a finite number") != std::string::npos);
  CHECK(ListError(dir, "1 rgb/a.png\n2 rgb/b.png\n1.5 rgb/c.png\n").find("rgb.txt:3") != std::string::npos);
  CHECK(ListError(dir, "").find("no entries") != std::string::npos);
  CHECK(TrajectoryError(dir, "1 0 0 0 0 0 0 0\n").find("not a unit quaternion") != std::string::npos);
  CHECK(TrajectoryError(dir, "1 0 0 0 0 0 0 1\n2 0 0 0 0 0 0 1\n1.5 0 0 0 0 0 0 1\n").find("groundtruth.txt:3") !=
        std::string::npos);
  CHECK(TrajectoryError(dir, "1 0 0 0 0 0 0 1 9\n").find("'columns' = '9'") != std::string::npos);
  CHECK(TrajectoryError(dir, "1 0 0 inf 0 0 0 1\n").find("field 'tz' = 'inf'") != std::string::npos);
  CHECK(TrajectoryError(dir, "# only a header\n").find("no poses") != std::string::npos);
  const std::string missing = dir / "absent.txt";
  CHECK(splintr::testing::InputErrorOf([&] { common::tum::ReadList(missing); }, "").file() == missing);
}

TEST_CASE("tum: interpolation is linear in position and spherical in orientation", "[tum]") {
  TempDir dir;
  // A quarter turn about z over one second, moving 2 m along x; quaternions written with the
  // sign flipped at the end (q and -q are one rotation).
  const double h = std::sqrt(0.5);
  const auto t = common::tum::ReadTrajectory(
      dir.Write("g.txt", "10 0 0 1 0 0 0 1\n11 2 0 1 0 0 " + std::to_string(-h) + " " + std::to_string(-h) + "\n"));
  common::tum::Pose p;
  REQUIRE(common::tum::Interpolate(t, 10.5, 1.0, &p));
  CHECK(p.t[0] == Approx(1.0));
  // Half of the quarter turn: 45 degrees about z, the shorter way.
  CHECK(std::fabs(p.q[3]) == Approx(std::cos(M_PI / 8)).epsilon(1e-5));
  CHECK(std::fabs(p.q[2]) == Approx(std::sin(M_PI / 8)).epsilon(1e-5));
  CHECK(common::tum::Interpolate(t, 10.0, 0.1, &p));  // on a pose: no gap needed
  CHECK_FALSE(common::tum::Interpolate(t, 10.5, 0.5, &p));  // poses 1 s apart
  CHECK_FALSE(common::tum::Interpolate(t, 9.99, 1.0, &p));
}
