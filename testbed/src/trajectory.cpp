#include "testbed/trajectory.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

#include "common/errors.h"
#include "common/tum.h"

namespace testbed {

void TrajectoryOptions::Visit(common::OptionsVisitor& v) {
  v.Field("max_gap_s", &max_gap_s,
          "interpolate a step's pose only between trajectory poses at most this far apart (else no truth), s, "
          "(0, 3600]");
  v.Field("place_spacing_m", &place_spacing_m,
          "a new place wherever the trajectory is this far from every place so far, m, [0.05, 100]");
}

std::string TrajectoryOptions::Validate() const {
  return common::FirstError({common::CheckRange("max_gap_s", max_gap_s, 1e-9, 3600),
                             common::CheckRange("place_spacing_m", place_spacing_m, 0.05, 100)});
}

// The TUM files are read by common/tum.h, the one reader of the importer, this scorer and the
// tests.
namespace {

TrajectoryPose FromTum(const common::tum::Pose& p) {
  TrajectoryPose out;
  out.t = p.timestamp;
  out.x = p.t[0];
  out.y = p.t[1];
  out.z = p.t[2];
  out.qx = p.q[0];
  out.qy = p.q[1];
  out.qz = p.q[2];
  out.qw = p.q[3];
  return out;
}

common::tum::Pose ToTum(const TrajectoryPose& p) {
  common::tum::Pose out;
  out.timestamp = p.t;
  out.t = {p.x, p.y, p.z};
  out.q = {p.qx, p.qy, p.qz, p.qw};
  return out;
}

}  // namespace

std::vector<TrajectoryPose> ReadTumTrajectory(const std::string& path) {
  common::tum::ReadOptions o;
  o.unit_tolerance = kQuaternionNormTolerance;
  std::vector<TrajectoryPose> out;
  for (const common::tum::Pose& p : common::tum::ReadTrajectory(path, o)) out.push_back(FromTum(p));
  return out;
}

std::optional<TrajectoryPose> InterpolatePose(const std::vector<TrajectoryPose>& trajectory, double t,
                                              double max_gap_s) {
  std::vector<common::tum::Pose> tum;
  tum.reserve(trajectory.size());
  for (const TrajectoryPose& p : trajectory) tum.push_back(ToTum(p));
  common::tum::Pose p;
  if (!common::tum::Interpolate(tum, t, max_gap_s, &p)) return std::nullopt;
  return FromTum(p);
}

double OpticalHeading(const TrajectoryPose& p) { return common::tum::OpticalHeading(ToTum(p)); }

int TrajectoryPlaces::Nearest(double x, double y) const {
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (const Place& p : places) {
    const double d = std::hypot(p.x - x, p.y - y);
    if (d < best_d) {
      best_d = d;
      best = p.id;
    }
  }
  return best;
}

void TrajectoryPlaces::AddEdge(int a, int b) {
  if (a == b || a < 0 || b < 0) return;
  const std::pair<int, int> e = std::minmax(a, b);
  const auto at = std::lower_bound(edges.begin(), edges.end(), e);
  if (at == edges.end() || *at != e) edges.insert(at, e);
}

TrajectoryPlaces PlacesOf(const std::vector<TrajectoryPose>& trajectory, double spacing_m) {
  TrajectoryPlaces out;
  int previous = -1;
  auto visit = [&](double x, double y) {
    int nearest = out.Nearest(x, y);
    if (nearest < 0 || std::hypot(out.places[nearest].x - x, out.places[nearest].y - y) >= spacing_m) {
      nearest = static_cast<int>(out.places.size());
      out.places.push_back({nearest, x, y});
    }
    if (previous >= 0) out.AddEdge(previous, nearest);
    previous = nearest;
  };
  const double piece = spacing_m / 4;
  for (size_t i = 0; i < trajectory.size(); ++i) {
    const TrajectoryPose& b = trajectory[i];
    if (i == 0) {
      visit(b.x, b.y);
      continue;
    }
    const TrajectoryPose& a = trajectory[i - 1];
    const int n = std::max(1, static_cast<int>(std::ceil(std::hypot(b.x - a.x, b.y - a.y) / piece)));
    for (int k = 1; k <= n; ++k) {
      const double u = static_cast<double>(k) / n;
      visit(a.x + u * (b.x - a.x), a.y + u * (b.y - a.y));
    }
  }
  return out;
}

std::vector<StepTruth> TruthFromTrajectory(const std::vector<TrajectoryPose>& trajectory,
                                           const std::vector<std::optional<double>>& step_times,
                                           const TrajectoryOptions& options, TrajectoryPlaces* places,
                                           std::vector<int>* unmatched) {
  std::vector<StepTruth> out;
  std::vector<common::tum::Pose> tum;  // converted once for every step's interpolation
  tum.reserve(trajectory.size());
  for (const TrajectoryPose& p : trajectory) tum.push_back(ToTum(p));
  for (size_t k = 0; k < step_times.size(); ++k) {
    common::tum::Pose at;
    std::optional<TrajectoryPose> p;
    if (step_times[k] && common::tum::Interpolate(tum, *step_times[k], options.max_gap_s, &at)) p = FromTum(at);
    if (!p) {
      if (unmatched) unmatched->push_back(static_cast<int>(k));
      continue;
    }
    StepTruth t;
    t.step = static_cast<int>(k);
    t.stop = t.step;
    t.x = p->x;
    t.y = p->y;
    t.yaw = OpticalHeading(*p);
    t.place = places->Nearest(t.x, t.y);
    out.push_back(t);
  }
  // Consecutive matched steps' places are neighbours (the robot drove from one to the other).
  for (size_t i = 1; i < out.size(); ++i) places->AddEdge(out[i - 1].place, out[i].place);
  return out;
}

}  // namespace testbed
