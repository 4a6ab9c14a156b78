// Scripted routes: a start pose and a list of waypoints (and kidnaps) from YAML.
//
//   start: {x: 1.0, y: 0.0, yaw: 0.0}    # metres, radians, W
//   step_m: 1.0                          # capture stops every step_m along each leg
//   waypoints:
//     - {x: 6.0, y: 0.0}                 # drive there (closed loop on odometry)
//     - kidnap: {x: 2.0, y: 0.0, yaw: 3.14159}   # teleport; odometry is not told
#pragma once

#include <string>
#include <vector>

#include "sim/robot_create/create.h"

namespace YAML { class Node; }

namespace sim {

struct RouteItem {
  enum class Kind { kWaypoint, kKidnap };
  Kind kind = Kind::kWaypoint;
  Pose2 pose;                 // waypoint: x, y (yaw unused); kidnap: full pose, W
  int line = 0;               // 1-based line in the route file
};

struct Route {
  std::string source;         // file it came from
  Pose2 start;                // start pose in W
  double step_m = 1.0;        // distance between capture stops, m, (0.05, 20] (thesis ≈ 1 m)
  std::vector<RouteItem> items;
};

// Parses YAML text; `source` names the file in errors. Throws std::runtime_error
// "<source>:<line>: <key>: <problem>" on a malformed route.
Route ParseRoute(const std::string& yaml_text, const std::string& source);
// Reads and parses a route file (missing/unreadable file → std::runtime_error).
Route LoadRoute(const std::string& path);

// The route in the same schema (saved beside a run's results).
YAML::Node ToYaml(const Route& route);

}  // namespace sim
