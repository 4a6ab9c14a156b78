#include "testbed/score_options.h"

#include <string>
#include <utility>

namespace testbed {

void ScoreOptions::Visit(common::OptionsVisitor& v) {
  v.Field("tolerance_m", &tolerance_m, "a match is correct within this ground-truth distance, m, (0, 20]");
  v.Field("exclude_recent_steps", &exclude_recent_steps,
          "threshold sweep: nodes created in the last N steps are temporal neighbours, left out, [0, 1000]");
  v.Field("image_level", &image_level,
          "also score the image-level protocol: each step against every older step outside the window");
}

std::string ScoreOptions::Validate() const {
  const std::string t = common::CheckRange("tolerance_m", tolerance_m, 1e-6, 20);
  return t.empty() ? common::CheckRange("exclude_recent_steps", exclude_recent_steps, 0, 1000) : t;
}

void Expectations::Visit(common::OptionsVisitor& v) {
  v.Field("profile", &profile, "the profile these apply to (one of profiles)");
  v.Field("min_recall_at_100p", &min_recall_at_100p, "R@100P at least this, [0, 1]; < 0 = off");
  v.Field("min_image_recall_at_100p", &min_image_recall_at_100p,
          "R@100P of the image-level protocol at least this, [0, 1]; < 0 = off");
  v.Field("min_precision", &min_precision, "match precision at least this, [0, 1]; < 0 = off");
  v.Field("min_edge_precision", &min_edge_precision, "edge precision at least this, [0, 1]; < 0 = off");
  v.Field("min_edge_recall", &min_edge_recall, "edge recall at least this, [0, 1]; < 0 = off");
  v.Field("max_false_closures", &max_false_closures, "at most this many false matches; < 0 = off");
  v.Field("min_correct_loop_closures", &min_correct_loop_closures,
          "at least this many loop closures within tolerance; < 0 = off");
  v.Field("max_false_loop_closures", &max_false_loop_closures, "at most this many loop closures beyond tolerance; < 0 = off");
  v.Field("relocalize_within_steps", &relocalize_within_steps,
          "every kidnap relocalized within this many steps; < 0 = off");
  v.Field("max_places_per_node", &max_places_per_node, "mean places per node at most this, >= 1; < 0 = off");
  v.Field("min_recall_at_100p_over_keypoint_only", &min_recall_at_100p_over_keypoint_only,
          "R@100P at least this many times the keypoint_only baseline's (runs it); < 0 = off");
  common::VisitList(v, "corridors", &corridors, "per ground-truth corridor: [{corridor, max_places_per_node, ...}]");
}

void CorridorExpectation::Visit(common::OptionsVisitor& v) {
  v.Field("corridor", &corridor, "ground-truth corridor name (the world's places)");
  v.Field("max_places_per_node", &max_places_per_node, "mean places per node of its nodes at most this, >= 1; < 0 = off");
  v.Field("min_places_per_node", &min_places_per_node, "mean places per node of its nodes at least this, >= 1; < 0 = off");
  v.Field("max_false_loop_closures", &max_false_loop_closures, "loop closures from its steps beyond tolerance; < 0 = off");
  v.Field("min_correct_loop_closures", &min_correct_loop_closures,
          "loop closures from its steps within tolerance at least; < 0 = off");
  v.Field("min_recall_at_100p", &min_recall_at_100p, "R@100P of its queries, [0, 1]; < 0 = off");
  v.Field("min_edge_precision", &min_edge_precision, "edge precision of its nodes' edges, [0, 1]; < 0 = off");
}

std::string CorridorExpectation::Validate() const {
  if (corridor.empty()) return "corridor = \"\": names the corridor";
  for (auto [key, value] : {std::pair{"min_recall_at_100p", min_recall_at_100p}, {"min_edge_precision", min_edge_precision}}) {
    if (value > 1) return common::CheckRange(key, value, 0, 1);
  }
  for (auto [key, value] : {std::pair{"max_places_per_node", max_places_per_node}, {"min_places_per_node", min_places_per_node}}) {
    if (value >= 0 && value < 1) return common::CheckRange(key, value, 1, 1e9);
  }
  return "";
}

std::string Expectations::Validate() const {
  for (auto [key, value] : {std::pair{"min_recall_at_100p", min_recall_at_100p},
                            {"min_image_recall_at_100p", min_image_recall_at_100p}, {"min_precision", min_precision},
                            {"min_edge_precision", min_edge_precision}, {"min_edge_recall", min_edge_recall}}) {
    if (value >= 0 && value > 1) return common::CheckRange(key, value, 0, 1);
  }
  if (max_places_per_node >= 0 && max_places_per_node < 1) {
    return common::CheckRange("max_places_per_node", max_places_per_node, 1, 1e9);
  }
  for (size_t i = 0; i < corridors.size(); ++i) {
    const std::string e = common::Prefixed("corridors[" + std::to_string(i) + "]", corridors[i].Validate());
    if (!e.empty()) return e;
  }
  return "";
}

}  // namespace testbed
