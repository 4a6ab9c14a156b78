#include "common/tum.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "common/errors.h"
#include "common/format.h"

namespace common::tum {
namespace {

std::string Where(const std::string& path, int line) { return path + ":" + std::to_string(line); }

double Number(const std::string& word, const std::string& where, const std::string& field) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(word.c_str(), &end);
  if (end == word.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(v)) {
    throw InputError(where, field, word, "not a finite number");
  }
  return v;
}

// Each data line of the file split into words ('#' lines and blank lines skipped).
template <typename F>
void ForEachLine(const std::string& path, const char* what, F&& f) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "", std::string("cannot open the ") + what);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream s(line);
    std::vector<std::string> words;
    for (std::string w; s >> w;) words.push_back(w);
    f(number, words);
  }
}

void CheckIncreasing(double previous, double t, bool first, const std::string& where, const std::string& stamp) {
  if (!first && !(t > previous)) {
    throw InputError(where, "timestamp", stamp, "timestamps must increase down the file (previous " +
                                                    FormatTimestamp(previous) + ")");
  }
}

}  // namespace

std::vector<ListEntry> ReadList(const std::string& path) {
  std::vector<ListEntry> out;
  ForEachLine(path, "list", [&](int number, const std::vector<std::string>& w) {
    const std::string where = Where(path, number);
    if (w.size() != 2) {
      throw InputError(where, "columns", std::to_string(w.size()), "a list line is 'timestamp filename' (2 columns)");
    }
    ListEntry e;
    e.timestamp = Number(w[0], where, "timestamp");
    e.stamp = w[0];
    e.file = w[1];
    e.line = number;
    CheckIncreasing(out.empty() ? 0 : out.back().timestamp, e.timestamp, out.empty(), where, w[0]);
    out.push_back(std::move(e));
  });
  if (out.empty()) throw InputError(path, "", "", "no entries (lines 'timestamp filename')");
  return out;
}

std::vector<Pose> ReadTrajectory(const std::string& path, const ReadOptions& options) {
  static const char* kFields[] = {"timestamp", "tx", "ty", "tz", "qx", "qy", "qz", "qw"};
  std::vector<Pose> out;
  ForEachLine(path, "trajectory", [&](int number, const std::vector<std::string>& w) {
    const std::string where = Where(path, number);
    if (w.size() != 8) {
      throw InputError(where, "columns", std::to_string(w.size()),
                       "a trajectory line is 'timestamp tx ty tz qx qy qz qw' (8 columns)");
    }
    double v[8];
    for (int i = 0; i < 8; ++i) v[i] = Number(w[i], where, kFields[i]);
    Pose p;
    p.timestamp = v[0];
    p.t = {v[1], v[2], v[3]};
    const double n = std::sqrt(v[4] * v[4] + v[5] * v[5] + v[6] * v[6] + v[7] * v[7]);
    if (std::fabs(n - 1.0) > options.unit_tolerance) {
      char norm[32];
      std::snprintf(norm, sizeof norm, "%.6g", n);
      throw InputError(where, "qx qy qz qw", w[4] + " " + w[5] + " " + w[6] + " " + w[7],
                       std::string("not a unit quaternion (|q| = ") + norm + ", tolerance " +
                           FormatShortest(options.unit_tolerance) + ")");
    }
    p.q = {v[4] / n, v[5] / n, v[6] / n, v[7] / n};
    p.line = number;
    CheckIncreasing(out.empty() ? 0 : out.back().timestamp, p.timestamp, out.empty(), where, w[0]);
    out.push_back(p);
  });
  if (out.empty()) throw InputError(path, "", "", "no poses (lines 'timestamp tx ty tz qx qy qz qw')");
  return out;
}

bool Interpolate(const std::vector<Pose>& trajectory, double t, double max_gap_s, Pose* out) {
  if (trajectory.empty()) return false;
  constexpr double kSame = 1e-9;
  if (t < trajectory.front().timestamp - kSame || t > trajectory.back().timestamp + kSame) return false;
  // The first pose at or after t.
  const auto it = std::lower_bound(trajectory.begin(), trajectory.end(), t,
                                   [](const Pose& p, double v) { return p.timestamp < v; });
  const size_t hi = static_cast<size_t>(it - trajectory.begin());
  for (size_t k : {hi, hi - 1}) {
    if (k < trajectory.size() && std::fabs(trajectory[k].timestamp - t) <= kSame) {
      *out = trajectory[k];
      out->timestamp = t;
      return true;
    }
  }
  if (hi == 0 || hi >= trajectory.size()) return false;
  const size_t lo = hi - 1;
  const Pose& a = trajectory[lo];
  const Pose& b = trajectory[hi];
  if (b.timestamp - a.timestamp > max_gap_s) return false;
  const double s = (t - a.timestamp) / (b.timestamp - a.timestamp);
  Pose p;
  p.timestamp = t;
  p.line = a.line;
  for (int i = 0; i < 3; ++i) p.t[i] = a.t[i] + s * (b.t[i] - a.t[i]);
  // Slerp along the shorter arc.
  std::array<double, 4> qb = b.q;
  double dot = a.q[0] * qb[0] + a.q[1] * qb[1] + a.q[2] * qb[2] + a.q[3] * qb[3];
  if (dot < 0) {
    for (double& c : qb) c = -c;
    dot = -dot;
  }
  double wa = 1 - s, wb = s;
  if (dot < 0.9995) {
    const double theta = std::acos(std::min(1.0, dot));
    wa = std::sin((1 - s) * theta) / std::sin(theta);
    wb = std::sin(s * theta) / std::sin(theta);
  }
  double n = 0;
  for (int i = 0; i < 4; ++i) {
    p.q[i] = wa * a.q[i] + wb * qb[i];
    n += p.q[i] * p.q[i];
  }
  n = std::sqrt(n);
  for (double& c : p.q) c /= n;
  *out = p;
  return true;
}

double OpticalHeading(const Pose& pose) {
  const double x = pose.q[0], y = pose.q[1], z = pose.q[2], w = pose.q[3];
  // The third column of the rotation matrix: R · (0, 0, 1).
  const double zx = 2 * (x * z + w * y);
  const double zy = 2 * (y * z - w * x);
  return std::atan2(zy, zx);
}

std::string FormatTimestamp(double t) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6f", t);
  return buf;
}

}  // namespace common::tum
