// The text files of the TUM RGB-D benchmark (Sturm et al., IROS 2012; the layout of
// cvg.cit.tum.de/data/datasets/rgbd-dataset/file_formats), read strictly:
// - lists (rgb.txt, depth.txt): `timestamp filename` per line;
// - trajectories (groundtruth.txt, any TUM-format pose file): `timestamp tx ty tz qx qy qz qw`,
//   the pose of the sensor in the world, metres, unit quaternion (x y z w).
// Lines starting with '#' and blank lines are comments. Timestamps are seconds; they must
// increase strictly down the file. Every problem is a common::InputError naming the file and
// line ("rgb.txt:7"), the field and the value. One implementation for the importer
// (`splintr slam --tum`), the scorer of real runs (`splintr score --truth`) and the tests.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace common::tum {

struct ListEntry {
  double timestamp = 0;
  std::string stamp;          // the timestamp as written (pairs lists exactly)
  std::string file;           // as written, relative to the list's folder
  int line = 0;
};

struct Pose {
  double timestamp = 0;
  std::array<double, 3> t{};  // tx ty tz, m
  std::array<double, 4> q{0, 0, 0, 1};  // qx qy qz qw, unit
  int line = 0;
};

// What a reader accepts (documented defaults).
struct ReadOptions {
  double unit_tolerance = 1e-3;  // | |q| - 1 | allowed before a quaternion is refused (TUM's
                                 // files are normalised to about 1e-4; ours)
};

// Reads a list. Throws InputError: missing file, a line without exactly two columns, a
// timestamp that is no finite number or does not increase, no entries.
std::vector<ListEntry> ReadList(const std::string& path);

// Reads a trajectory. Throws InputError: missing file, a line without exactly eight columns,
// a field that is no finite number, a non-unit quaternion, a timestamp that does not increase,
// no poses. Quaternions are returned normalised.
std::vector<Pose> ReadTrajectory(const std::string& path, const ReadOptions& options = {});

// The pose at time `t`: position linear and orientation spherical-linear between the two
// poses around `t`; false when `t` lies outside the trajectory or the poses around it are
// more than `max_gap_s` apart (`t` within 1e-9 s of a pose gives that pose).
bool Interpolate(const std::vector<Pose>& trajectory, double t, double max_gap_s, Pose* out);

// The heading in the world's x-y plane (rad, from +x towards +y) of the sensor's viewing axis:
// the optical frame's +z (TUM's camera convention, REP-103 `_optical`: z forward, x right,
// y down).
double OpticalHeading(const Pose& pose);

// A timestamp as TUM writes them: fixed, 6 decimals.
std::string FormatTimestamp(double t);

}  // namespace common::tum
