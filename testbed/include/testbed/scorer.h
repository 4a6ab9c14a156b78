// Ground-truth scoring of a SPLINTR map (issue 6):
// - matches: every visit a node absorbed is a match, correct when the visit's ground-truth
//   position is within tolerance_m of the node's creation position;
// - a precision–recall curve from sweeping the threshold over the similarities each event
//   recorded (VPR-Bench style: each step is a query against the nodes that existed before
//   it, nodes created in the last exclude_recent_steps steps left out), its AUC and the
//   recall at 100% precision (R@100P);
// - map structure: places per node (aliasing), nodes per place (fragmentation), edge
//   precision (an edge is wrong when its nodes' places are neither equal nor neighbours)
//   and edge recall (ground-truth adjacencies the robot drove along that the map joined);
// - kidnaps: relocalized or not, steps until it was, and whether a wrong node came first.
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
  double step_x = 0, step_y = 0;  // the input step's ground-truth position, W, m
  double node_x = 0, node_y = 0;  // the node's creation position, W, m
};

struct WrongEdge {
  int from = 0, to = 0;       // map nodes whose creation places are neither equal nor neighbours
  int from_place = -1, to_place = -1;
};

// Place recognition of one step as a retrieval query (VPR-Bench style): the best of every
// node old enough to count (created more than exclude_recent_steps before), compared in full.
struct Retrieval {
  int step = 0;
  int node = -1;              // best node, -1 = none old enough
  double score = -1;          // its similarity
};

struct PrPoint {
  double threshold = 0, precision = 1, recall = 0;
};

struct KidnapScore {
  int step = 0;                 // the first step after the kidnap
  bool relocalized = false;     // a later step matched a node mapped before the kidnap,
                                // within tolerance
  int steps_to_relocalize = -1; // 0 = the first step after the kidnap matched correctly
  bool wrong_node_first = false;
  bool onto_mapped = true;      // a node mapped before the kidnap lies within tolerance of
                                // the kidnap pose; false: carried into unmapped territory,
                                // where the right answer is new nodes (not scored as a
                                // relocalization; a match there is a wrong node)
};

struct Score {
  int steps = 0, nodes = 0, edges = 0;
  int matches = 0;            // visits absorbed into existing nodes
  int correct = 0;            // of those, within tolerance
  double precision = 1.0;     // correct / matches (1 when there is no match)
  int revisits = 0;           // steps where a node created earlier lies within tolerance
  int revisits_matched = 0;   // of those, steps SLAM put at a node within tolerance
  double recall = 0;          // revisits_matched / revisits (0 when there is no revisit)
  std::vector<FalseMatch> false_matches;
  // Loop closures: steps where loop detection or SLL moved the robot onto an older node
  // (closing, resolved or consensus SLL, relocalization), correct within tolerance.
  int loop_closures = 0, loop_closures_correct = 0;
  std::vector<FalseMatch> false_loop_closures;
  double places_per_node = 0;     // mean distinct ground-truth places per node (aliasing, the "coil")
  int max_places_per_node = 0;
  double nodes_per_place = 0;     // mean distinct nodes per visited place (fragmentation)
  // Threshold sweep over the recorded similarities.
  int queries_with_revisit = 0;   // steps for which an old-enough node lies within tolerance
  std::vector<PrPoint> pr_curve;  // by decreasing threshold
  double pr_auc = 0;              // area under the curve (trapezoids over recall)
  double recall_at_100p = 0;      // best recall with no false prediction (R@100P)
  // Map edges (self-loops left out).
  int edges_scored = 0, edges_correct = 0;
  double edge_precision = 1.0;
  std::vector<WrongEdge> wrong_edges;
  int adjacencies_driven = 0, adjacencies_mapped = 0;
  double edge_recall = 1.0;
  std::vector<KidnapScore> kidnaps;
  void ToJson(nlohmann::json* out) const;
  std::string Summary() const;    // a few human-readable lines
};

// `events` (one per step, as Step returned them) score kidnaps and, when `retrievals` is
// empty, feed the threshold sweep with the similarities SLAM computed; `retrievals` (one per
// step, every old-enough node compared) feed the sweep when given. `place_edges` is the
// world's ground-truth adjacency (undirected place-id pairs). Any may be empty.
Score ScoreRun(const splintr::slam::SlamState& state, const std::vector<StepTruth>& truth, const ScoreOptions& options,
               const std::vector<splintr::slam::Event>& events = {},
               const std::vector<std::pair<int, int>>& place_edges = {},
               const std::vector<Retrieval>& retrievals = {});

// One expectation of a scenario against a score.
struct ExpectationResult {
  std::string name;           // e.g. "min_recall_at_100p"
  double wanted = 0, measured = 0;
  bool passed = false;
  std::string text;           // "R@100P 0.000 >= 0.900: FAILED"
};
// Every expectation the scenario switched on (a negative value is off).
// `keypoint_only` is that baseline's score (for the ratio expectation), or null.
std::vector<ExpectationResult> CheckExpectations(const Expectations& expect, const Score& score,
                                                 const Score* keypoint_only = nullptr);

}  // namespace testbed
