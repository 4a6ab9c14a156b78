// Ground-truth scoring of a SPLINTR map (first slice of issue 6): every visit a node
// absorbed is a match, correct when the visit's ground-truth position is within
// tolerance_m of the node's creation position; aliasing (places per node) and
// fragmentation (nodes per place). Precision–recall sweeps, edge precision/recall and the
// kidnap metrics are still to come.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "splintr/slam/engine.h"
#include "testbed/scenario.h"

namespace testbed {

// Where the robot truly was at one input step (SPLINTR never sees this).
struct StepTruth {
  int step = 0;
  int stop = 0;               // capture stop of the route
  double x = 0, y = 0, yaw = 0;  // X_WR at the stop, metres / radians
  int place = -1;             // nearest ground-truth place
  bool kidnapped = false;     // the stop follows a kidnap
};

struct FalseMatch {
  int step = 0, node = 0;
  double distance_m = 0;      // between the step's pose and the node's creation pose
};

struct Score {
  int steps = 0, nodes = 0, edges = 0;
  int matches = 0;            // visits absorbed into existing nodes
  int correct = 0;            // of those, within tolerance
  double precision = 1.0;     // correct / matches (1 when there is no match)
  std::vector<FalseMatch> false_matches;
  double places_per_node = 0;     // mean distinct ground-truth places per node (aliasing, the "coil")
  int max_places_per_node = 0;
  double nodes_per_place = 0;     // mean distinct nodes per visited place (fragmentation)
  void ToJson(nlohmann::json* out) const;
  std::string Summary() const;    // a few human-readable lines
};

Score ScoreRun(const splintr::slam::SlamState& state, const std::vector<StepTruth>& truth, const ScoreOptions& options);

}  // namespace testbed
