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
// Besides the Score (score.json) it gives each node's verdicts (ScoredNode), which the report
// draws. Every type here converts to and from JSON (nlohmann's to_json / from_json; from_json
// throws common::InputError naming the field, e.g. "false_matches[2].step", with no file).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "splintr/slam/engine.h"
#include "testbed/score_options.h"

namespace testbed {

// Where the robot truly was at one input step (SPLINTR never sees this).
struct StepTruth {
  int step = 0;
  int stop = 0;               // capture stop of the route
  double x = 0, y = 0, yaw = 0;  // X_WR at the stop, metres / radians
  int place = -1;             // nearest ground-truth place
  bool kidnapped = false;     // the stop follows a kidnap
  std::string corridor;       // the place's corridor (sim::Place::corridor), "" = none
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

// Place recognition at the IMAGE level (the protocol of MEASUREMENTS.md, so any method can be
// scored on the same queries): each step a query against every older STEP outside the
// exclusion window — not against the map's nodes — and its best match.
struct ImageRetrieval {
  int step = 0;
  int match_step = -1;        // best older step, -1 = none old enough
  double score = -1;          // its similarity
};

struct ImageScore {
  int queries = 0;                // steps with at least one old-enough step
  int queries_with_revisit = 0;   // of those, steps with an old-enough step within tolerance
  double top1_correct = 0;        // of the queries with a revisit, the share whose best match
                                  // is within tolerance
  std::vector<PrPoint> pr_curve;  // by decreasing threshold
  double pr_auc = 0;
  double recall_at_100p = 0;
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

// The scores of one ground-truth corridor (issue 12: "the inner hallway is separable, the
// outer coils" as a measured statement): the steps whose true place lies in the corridor, the
// nodes created there, the queries made there, the edges leaving its nodes and the loop
// closures whose input step lies there.
struct CorridorScore {
  std::string corridor;
  int steps = 0, nodes = 0;
  int matches = 0;
  double precision = 1.0;
  double places_per_node = 0;
  int max_places_per_node = 0;
  int loop_closures = 0, loop_closures_correct = 0, false_loop_closures = 0;
  int queries_with_revisit = 0;
  double recall_at_100p = 0, pr_auc = 0;
  int edges_scored = 0;
  double edge_precision = 1.0;
  int adjacencies_driven = 0;
  double edge_recall = 1.0;
};

// Index mode (slam.candidates: index, issue 15): the candidate index's whole-map searches
// (loop detection, the kidnapped-robot search; at most one a step), and with
// slam.index.measure_recall the retrieval recall: the share of those searches whose every
// exhaustive match (every node scored above the threshold by the full measure) was among the
// candidates compared.
struct CandidateRecall {
  bool present = false;           // index mode: score.json has "candidate_recall"
  int searches = 0;
  double mean_candidates = 0;     // nodes compared in full per search
  int measured = 0;               // searches with the exhaustive scores (measure_recall)
  int complete = 0;               // measured searches with no exhaustive match missed
  double recall = 1;              // complete / measured (1 with none measured)
  int with_matches = 0;           // measured searches the exhaustive search matched a node in
  int complete_with_matches = 0;  // of those, complete
  double recall_with_matches = 1; // complete_with_matches / with_matches (1 with none)
  std::vector<int> incomplete_steps;  // the steps of the searches that missed a match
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
  std::vector<CorridorScore> corridors;  // one per corridor the run visited, by name
  ImageScore image;                      // the image-level protocol (zeros without image retrievals)
  CandidateRecall candidates;            // index mode only (score.json "candidate_recall")
  std::string Summary() const;    // a few human-readable lines
};

// One visit a node absorbed, against the node's creation pose.
struct ScoredVisit {
  int step = 0;
  int place = -1;             // the visit's nearest ground-truth place
  double distance_m = 0;      // from the node's creation position, m
  bool correct = false;       // within tolerance_m (else it is one of Score::false_matches)
};

// The scorer's view of one map node; Score's match counts, places per node and nodes per
// place are sums over these.
struct ScoredNode {
  int node = 0;
  int created_step = 0;
  int place = -1;             // place of the creation pose, -1 = the step has no ground truth
  std::vector<int> places;    // distinct places of the creation and the visits, ascending
  std::vector<ScoredVisit> visits;  // absorbed visits with ground truth, in order (none when
                                    // the creation has no ground truth)
};

// `events` (one per step, as Step returned them) score kidnaps and, when `retrievals` is
// empty, feed the threshold sweep with the similarities SLAM computed; `retrievals` (one per
// step, every old-enough node compared) feed the sweep when given. `place_edges` is the
// world's ground-truth adjacency (undirected place-id pairs). Any may be empty. `nodes`, when
// given, receives one ScoredNode per map node, in id order.
Score ScoreRun(const splintr::slam::SlamState& state, const std::vector<StepTruth>& truth, const ScoreOptions& options,
               const std::vector<splintr::slam::Event>& events = {},
               const std::vector<std::pair<int, int>>& place_edges = {},
               const std::vector<Retrieval>& retrievals = {}, std::vector<ScoredNode>* nodes = nullptr,
               const std::vector<ImageRetrieval>& image_retrievals = {});

// The image-level protocol alone: `retrievals` (one per step; a step without an old-enough
// step has match_step -1) against the ground truth.
ImageScore ScoreImageLevel(const std::vector<StepTruth>& truth, const ScoreOptions& options,
                           const std::vector<ImageRetrieval>& retrievals);

// The steps of the kidnaps in `truth` that landed on ground the route had already passed: an
// earlier step lies within options.tolerance_m of the landing. It depends on the route alone,
// not on any map, so every method of a run is counted over the same kidnaps (`aggregate`'s
// "within N"); a KidnapScore's onto_mapped asks instead for a node of that method's map there.
std::vector<int> KidnapsOntoVisitedGround(const std::vector<StepTruth>& truth, const ScoreOptions& options);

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

// JSON. Score's keys are score.json's: its members' names, except `correct` as
// "correct_matches"; a FalseMatch's positions as "step_xy" and "node_xy" pairs.
void to_json(nlohmann::json& j, const StepTruth& t);
void from_json(const nlohmann::json& j, StepTruth& t);
void to_json(nlohmann::json& j, const FalseMatch& f);
void from_json(const nlohmann::json& j, FalseMatch& f);
void to_json(nlohmann::json& j, const WrongEdge& w);
void from_json(const nlohmann::json& j, WrongEdge& w);
void to_json(nlohmann::json& j, const Retrieval& r);
void from_json(const nlohmann::json& j, Retrieval& r);
void to_json(nlohmann::json& j, const PrPoint& p);
void from_json(const nlohmann::json& j, PrPoint& p);
void to_json(nlohmann::json& j, const KidnapScore& k);
void from_json(const nlohmann::json& j, KidnapScore& k);
void to_json(nlohmann::json& j, const ImageRetrieval& r);
void from_json(const nlohmann::json& j, ImageRetrieval& r);
void to_json(nlohmann::json& j, const ImageScore& s);
void from_json(const nlohmann::json& j, ImageScore& s);
void to_json(nlohmann::json& j, const CorridorScore& c);
void from_json(const nlohmann::json& j, CorridorScore& c);
void to_json(nlohmann::json& j, const CandidateRecall& r);
void from_json(const nlohmann::json& j, CandidateRecall& r);
// The candidate index's searches of a run's events (present when any event has one).
CandidateRecall ScoreCandidates(const std::vector<splintr::slam::Event>& events);
void to_json(nlohmann::json& j, const Score& s);
void from_json(const nlohmann::json& j, Score& s);
void to_json(nlohmann::json& j, const ScoredVisit& v);
void from_json(const nlohmann::json& j, ScoredVisit& v);
void to_json(nlohmann::json& j, const ScoredNode& n);
void from_json(const nlohmann::json& j, ScoredNode& n);
void to_json(nlohmann::json& j, const ExpectationResult& e);
void from_json(const nlohmann::json& j, ExpectationResult& e);

}  // namespace testbed
