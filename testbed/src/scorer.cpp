#include "testbed/scorer.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

namespace testbed {

Score ScoreRun(const splintr::slam::SlamState& state, const std::vector<StepTruth>& truth, const ScoreOptions& options) {
  Score s;
  s.steps = static_cast<int>(truth.size());
  s.nodes = state.map.size();
  s.edges = static_cast<int>(state.map.edges().size());
  std::map<int, const StepTruth*> by_step;
  for (const StepTruth& t : truth) by_step[t.step] = &t;
  auto at = [&](int step) { return by_step.count(step) ? by_step.at(step) : nullptr; };

  // Every absorbed visit against its node's creation pose.
  std::map<int, std::set<int>> nodes_of_place;
  double places_sum = 0;
  for (const splintr::slam::MapNode& n : state.map.nodes()) {
    const StepTruth* created = at(n.created_step);
    std::set<int> places;
    if (created) {
      places.insert(created->place);
      nodes_of_place[created->place].insert(n.id);
    }
    for (int step : n.absorbed_steps) {
      const StepTruth* visit = at(step);
      if (!created || !visit) continue;
      ++s.matches;
      const double d = std::hypot(visit->x - created->x, visit->y - created->y);
      if (d <= options.tolerance_m) {
        ++s.correct;
      } else {
        s.false_matches.push_back({step, n.id, d});
      }
      places.insert(visit->place);
      nodes_of_place[visit->place].insert(n.id);
    }
    places_sum += static_cast<double>(places.size());
    s.max_places_per_node = std::max(s.max_places_per_node, static_cast<int>(places.size()));
  }
  s.precision = s.matches > 0 ? static_cast<double>(s.correct) / s.matches : 1.0;
  s.places_per_node = s.nodes > 0 ? places_sum / s.nodes : 0;
  double nodes_sum = 0;
  for (const auto& [place, nodes] : nodes_of_place) nodes_sum += static_cast<double>(nodes.size());
  s.nodes_per_place = nodes_of_place.empty() ? 0 : nodes_sum / static_cast<double>(nodes_of_place.size());
  return s;
}

void Score::ToJson(nlohmann::json* out) const {
  nlohmann::json& j = *out;
  j["steps"] = steps;
  j["nodes"] = nodes;
  j["edges"] = edges;
  j["matches"] = matches;
  j["correct_matches"] = correct;
  j["precision"] = precision;
  j["false_matches"] = nlohmann::json::array();
  for (const FalseMatch& f : false_matches) j["false_matches"].push_back({{"step", f.step}, {"node", f.node}, {"distance_m", f.distance_m}});
  j["places_per_node"] = places_per_node;
  j["max_places_per_node"] = max_places_per_node;
  j["nodes_per_place"] = nodes_per_place;
}

std::string Score::Summary() const {
  char buf[512];
  std::snprintf(buf, sizeof(buf),
                "steps %d, nodes %d, edges %d\n"
                "matches %d: %d correct, %zu false -> precision %.3f\n"
                "places per node %.2f (max %d), nodes per place %.2f\n",
                steps, nodes, edges, matches, correct, false_matches.size(), precision, places_per_node,
                max_places_per_node, nodes_per_place);
  return buf;
}

}  // namespace testbed
