// What the scorer is told (ScoreOptions) and what a run's score must meet (Expectations): plain
// options structs, sim-free, so the scoring library (splintr_scoring: the scorer, the report,
// `splintr score`) and the scenarios (testbed/scenario.h) share one definition.
#pragma once

#include <string>
#include <vector>

#include "common/options.h"

namespace testbed {

struct ScoreOptions {
  double tolerance_m = 1.5;  // a match is correct when the input step's pose and the matched
                             // node's creation pose are this close (ground truth), m, (0, 20];
                             // issue 6's default
  int exclude_recent_steps = 5;  // the threshold sweep leaves out nodes created in the last
                                 // this many steps (temporal neighbours), [0, 1000]; ours
  bool image_level = true;       // also score the image-level protocol (every step against
                                 // every older step: steps²/2 comparisons per profile)
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

// What one ground-truth corridor's scores must meet (score.json "corridors"); a negative
// value switches a check off.
struct CorridorExpectation {
  std::string corridor;              // sim::Place::corridor, e.g. "inner"
  double max_places_per_node = -1;   // mean places per node of the nodes created there, >= 1
  double min_places_per_node = -1;   // at least this aliased (e.g. the thesis's outer coil), >= 1
  int max_false_loop_closures = -1;  // loop closures from its steps beyond tolerance, >= 0
  int min_correct_loop_closures = -1;  // loop closures from its steps within tolerance, >= 0
  double min_recall_at_100p = -1;    // R@100P of its queries, [0, 1]
  double min_edge_precision = -1;    // of the edges leaving its nodes, [0, 1]
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

// What one profile's run must meet; a negative value switches an expectation off.
struct Expectations {
  std::string profile = "thesis";    // the profile (Scenario::profiles) it applies to
  double min_recall_at_100p = -1;    // R@100P of the threshold sweep, [0, 1]
  double min_image_recall_at_100p = -1;  // R@100P of the image-level protocol, [0, 1]
  double min_precision = -1;         // match precision, [0, 1]
  double min_edge_precision = -1;    // [0, 1]
  double min_edge_recall = -1;       // [0, 1]
  int max_false_closures = -1;       // false matches (absorbed visits beyond tolerance), >= 0
  int min_correct_loop_closures = -1;  // loop closures (loop detection or SLL closing onto an
                                       // older node) within tolerance, >= 0
  int max_false_loop_closures = -1;  // loop closures beyond tolerance, >= 0
  int relocalize_within_steps = -1;  // every kidnap relocalized within this many steps, >= 0
  double max_places_per_node = -1;   // mean places per node (aliasing), >= 1
  double min_recall_at_100p_over_keypoint_only = -1;  // SPLINTR's R@100P at least this many
                                     // times the keypoint_only baseline's (which must run),
                                     // > 0 (issue 6 on aliasing_corridor: 2)
  std::vector<CorridorExpectation> corridors;  // per ground-truth corridor
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

}  // namespace testbed
