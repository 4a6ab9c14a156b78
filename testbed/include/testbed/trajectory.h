// A real sequence's ground-truth trajectory (the TUM RGB-D benchmark's format) and the ground
// truth the scorer makes of it for `splintr score` (issue 19, docs/datasets.md §4): each input
// step's pose interpolated at the step's timestamp, and places made from the trajectory.
//
// TUM's format (https://cvg.cit.tum.de/data/datasets/rgbd-dataset/file_formats): text lines
// `timestamp tx ty tz qx qy qz qw` (seconds; the pose of the camera's optical frame in the
// world, X_W,C_opt: position in metres, orientation a unit quaternion); lines starting with
// '#' are comments. Sim-free (splintr_scoring).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/options.h"
#include "testbed/scorer.h"

namespace testbed {

// One line of a TUM trajectory: X_W,C_opt at time t.
struct TrajectoryPose {
  double t = 0;                            // timestamp, s
  double x = 0, y = 0, z = 0;              // position of C_opt in W, m
  double qx = 0, qy = 0, qz = 0, qw = 1;   // orientation of C_opt in W, unit quaternion
};

// How a trajectory becomes per-step ground truth.
struct TrajectoryOptions {
  double max_gap_s = 0.5;        // a step's pose is interpolated between the two poses
                                 // bracketing its timestamp only when they are at most this
                                 // far apart (a longer gap is a tracking dropout: the step
                                 // gets no ground truth), s, (0, 3600]; ours: TUM's motion
                                 // capture runs at 100 Hz
  double place_spacing_m = 1.0;  // a new place wherever the trajectory is at least this far
                                 // from every place so far (a revisit reuses the first pass's
                                 // places), m, [0.05, 100]; docs/datasets.md §4
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

// Most unit-quaternion error a TUM line may have: ||q| - 1| <= 1e-3 (the files' 4-decimal
// rounding stays far inside it).
constexpr double kQuaternionNormTolerance = 1e-3;

// Reads a TUM trajectory file. '#' lines and blank lines are skipped; every other line holds
// exactly 8 finite numbers. Throws common::InputError naming file:line, the field and the
// value for: an unreadable file, a wrong number of columns, a word that is not a number, a
// non-finite value, a timestamp not after the previous line's, a quaternion whose norm is off
// 1 by more than kQuaternionNormTolerance, or a file with no pose.
std::vector<TrajectoryPose> ReadTumTrajectory(const std::string& path);

// The pose at time `t`: position linear and orientation slerped between the bracketing poses
// (a pose exactly at `t` as it is). None before the first pose, after the last, or when the
// bracketing poses are more than `max_gap_s` apart. `trajectory` is in time order.
std::optional<TrajectoryPose> InterpolatePose(const std::vector<TrajectoryPose>& trajectory, double t,
                                              double max_gap_s);

// The heading in W of the pose's optical axis (z of C_opt): atan2 of its y and x components,
// radians in (-pi, pi].
double OpticalHeading(const TrajectoryPose& p);

// Places made from a trajectory, in W (x, y; z is not used: the scorer is planar).
struct TrajectoryPlaces {
  struct Place {
    int id = 0;
    double x = 0, y = 0;
  };
  std::vector<Place> places;                 // id = index, in the order the walk made them
  std::vector<std::pair<int, int>> edges;    // undirected adjacency (a < b), ascending, unique
  // The nearest place to (x, y) (the lower id on a tie), -1 when there is none.
  int Nearest(double x, double y) const;
  // Adds the edge {a, b} (a != b, both >= 0) if it is not there yet (kept ascending).
  void AddEdge(int a, int b);
};

// Walks the trajectory's positions in time order, each segment cut into pieces of at most a
// quarter of `spacing_m`: a new place at a walk point at least `spacing_m` from every place so
// far; an edge between the nearest places of consecutive walk points when they differ (the
// trajectory's own adjacency).
TrajectoryPlaces PlacesOf(const std::vector<TrajectoryPose>& trajectory, double spacing_m);

// The ground truth of a run's steps from a trajectory: step k's timestamp (nullopt: the step
// has none) interpolated (InterpolatePose), x, y the position, yaw the optical heading, place
// the nearest of `places`, stop = k, not kidnapped, no corridor. Steps without a pose get no
// truth; their indices go to `unmatched` when given. Then the edges between consecutive
// matched steps' places are added to `places` (docs/datasets.md §4: the trajectory's adjacency).
std::vector<StepTruth> TruthFromTrajectory(const std::vector<TrajectoryPose>& trajectory,
                                           const std::vector<std::optional<double>>& step_times,
                                           const TrajectoryOptions& options, TrajectoryPlaces* places,
                                           std::vector<int>* unmatched = nullptr);

}  // namespace testbed
