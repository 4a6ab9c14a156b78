#include "testbed/trajectory.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

#include "common/errors.h"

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

namespace {

constexpr const char* kColumns[] = {"timestamp", "tx", "ty", "tz", "qx", "qy", "qz", "qw"};

// One word as a finite double, or an InputError naming file:line and the column.
double Number(const std::string& word, const std::string& where, const char* column) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(word.c_str(), &end);
  if (end == word.c_str() || *end != '\0') throw common::InputError(where, column, word, "not a number");
  if (!std::isfinite(v) || errno == ERANGE) throw common::InputError(where, column, word, "must be a finite number");
  return v;
}

}  // namespace

std::vector<TrajectoryPose> ReadTumTrajectory(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw common::InputError(path, "", "", "cannot open trajectory file");
  std::vector<TrajectoryPose> out;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    const std::string where = path + ":" + std::to_string(number);
    // Exactly the eight columns.
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string s; words >> s;) w.push_back(s);
    if (w.size() != 8) {
      throw common::InputError(where, "columns", std::to_string(w.size()),
                               "expected 8 (timestamp tx ty tz qx qy qz qw)");
    }
    double v[8];
    for (int k = 0; k < 8; ++k) v[k] = Number(w[k], where, kColumns[k]);
    const TrajectoryPose p{v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]};
    // Time order, unit quaternions.
    if (!out.empty() && !(p.t > out.back().t)) {
      throw common::InputError(where, "timestamp", w[0],
                               "not after the previous pose's (" + std::to_string(out.back().t) +
                                   "): timestamps must be strictly increasing");
    }
    const double norm = std::sqrt(p.qx * p.qx + p.qy * p.qy + p.qz * p.qz + p.qw * p.qw);
    if (std::abs(norm - 1.0) > kQuaternionNormTolerance) {
      throw common::InputError(where, "qx qy qz qw", w[4] + " " + w[5] + " " + w[6] + " " + w[7],
                               "not a unit quaternion (norm " + std::to_string(norm) + ")");
    }
    out.push_back(p);
  }
  if (out.empty()) throw common::InputError(path, "", "", "no pose (expected lines 'timestamp tx ty tz qx qy qz qw')");
  return out;
}

std::optional<TrajectoryPose> InterpolatePose(const std::vector<TrajectoryPose>& trajectory, double t,
                                              double max_gap_s) {
  if (trajectory.empty() || !std::isfinite(t) || t < trajectory.front().t || t > trajectory.back().t) return std::nullopt;
  // The first pose after t (or the last pose, when t is its time).
  const auto after = std::upper_bound(trajectory.begin(), trajectory.end(), t,
                                      [](double time, const TrajectoryPose& p) { return time < p.t; });
  if (after == trajectory.begin()) return std::nullopt;
  const TrajectoryPose& a = *(after - 1);
  if (a.t == t) return a;
  const TrajectoryPose& b = *after;  // exists: t < back().t here
  if (b.t - a.t > max_gap_s) return std::nullopt;
  const double u = (t - a.t) / (b.t - a.t);
  TrajectoryPose p;
  p.t = t;
  p.x = a.x + u * (b.x - a.x);
  p.y = a.y + u * (b.y - a.y);
  p.z = a.z + u * (b.z - a.z);
  // Slerp on the shorter arc (Shoemake 1985); nearly equal quaternions: normalised lerp.
  double bx = b.qx, by = b.qy, bz = b.qz, bw = b.qw;
  double dot = a.qx * bx + a.qy * by + a.qz * bz + a.qw * bw;
  if (dot < 0) {
    bx = -bx, by = -by, bz = -bz, bw = -bw;
    dot = -dot;
  }
  double wa = 1 - u, wb = u;
  if (dot < 0.9995) {
    const double theta = std::acos(std::min(1.0, dot));
    wa = std::sin((1 - u) * theta) / std::sin(theta);
    wb = std::sin(u * theta) / std::sin(theta);
  }
  p.qx = wa * a.qx + wb * bx;
  p.qy = wa * a.qy + wb * by;
  p.qz = wa * a.qz + wb * bz;
  p.qw = wa * a.qw + wb * bw;
  const double n = std::sqrt(p.qx * p.qx + p.qy * p.qy + p.qz * p.qz + p.qw * p.qw);
  p.qx /= n, p.qy /= n, p.qz /= n, p.qw /= n;
  return p;
}

double OpticalHeading(const TrajectoryPose& p) {
  // The rotation's third column: C_opt's z axis in W.
  const double zx = 2 * (p.qx * p.qz + p.qw * p.qy);
  const double zy = 2 * (p.qy * p.qz - p.qw * p.qx);
  return std::atan2(zy, zx);
}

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
  for (size_t k = 0; k < step_times.size(); ++k) {
    const std::optional<TrajectoryPose> p =
        step_times[k] ? InterpolatePose(trajectory, *step_times[k], options.max_gap_s) : std::nullopt;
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
