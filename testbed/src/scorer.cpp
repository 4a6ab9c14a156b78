#include "testbed/scorer.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <functional>
#include <limits>
#include <set>

#include <nlohmann/json.hpp>

namespace testbed {

namespace {

using splintr::slam::Decision;

// Decisions that put the robot at an existing node.
bool MovesToExistingNode(Decision d) {
  return d == Decision::kLoopClosed || d == Decision::kSelfLoop || d == Decision::kPathFollowed ||
         d == Decision::kAmbiguousPath || d == Decision::kRelocalized || d == Decision::kSllResolved ||
         d == Decision::kSllConsensus;
}

double Distance(const StepTruth& a, const StepTruth& b) { return std::hypot(a.x - b.x, a.y - b.y); }

}  // namespace

Score ScoreRun(const splintr::slam::SlamState& state, const std::vector<StepTruth>& truth, const ScoreOptions& options,
               const std::vector<splintr::slam::Event>& events, const std::vector<std::pair<int, int>>& place_edges,
               const std::vector<Retrieval>& retrievals) {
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
        s.false_matches.push_back({step, n.id, d, visit->x, visit->y, created->x, created->y});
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

  const auto& nodes = state.map.nodes();
  auto created_of = [&](int node) -> const StepTruth* {
    return node >= 0 && node < static_cast<int>(nodes.size()) ? at(nodes[node].created_step) : nullptr;
  };

  // Threshold sweep: each step a query against the nodes older than the exclusion window.
  struct Query {
    double best = -1;
    bool correct = false;
  };
  std::vector<Query> queries;
  auto has_revisit = [&](const StepTruth& q, int newest) {
    for (const splintr::slam::MapNode& n : nodes) {
      const StepTruth* c = at(n.created_step);
      if (c && n.created_step <= newest && Distance(q, *c) <= options.tolerance_m) return true;
    }
    return false;
  };
  if (!retrievals.empty()) {
    for (const Retrieval& r : retrievals) {
      const StepTruth* q = at(r.step);
      if (!q) continue;
      s.queries_with_revisit += has_revisit(*q, r.step - 1 - options.exclude_recent_steps) ? 1 : 0;
      const StepTruth* c = created_of(r.node);
      if (!c) continue;
      queries.push_back({r.score, Distance(*q, *c) <= options.tolerance_m});
    }
  } else {
    for (const splintr::slam::Event& e : events) {
      const StepTruth* q = at(e.step);
      if (!q) continue;
      const int newest = e.step - 1 - options.exclude_recent_steps;  // youngest creation step allowed
      s.queries_with_revisit += has_revisit(*q, newest) ? 1 : 0;
      Query query;
      for (const splintr::slam::NodeScore& ns : e.scores) {  // best first
        const StepTruth* c = created_of(ns.node);
        if (!c || nodes[ns.node].created_step > newest) continue;
        query.best = ns.total;
        query.correct = Distance(*q, *c) <= options.tolerance_m;
        break;
      }
      if (query.best >= 0) queries.push_back(query);
    }
  }
  // Match recall: steps with any earlier node within tolerance, and whether SLAM put the step
  // at a node within tolerance (its creation pose).
  {
    std::map<int, int> node_of_step;
    for (const splintr::slam::MapNode& n : nodes) {
      for (int a : n.absorbed_steps) node_of_step[a] = n.id;
    }
    for (const StepTruth& t : truth) {
      if (!has_revisit(t, t.step - 1)) continue;
      ++s.revisits;
      const auto it = node_of_step.find(t.step);
      const StepTruth* c = it == node_of_step.end() ? nullptr : created_of(it->second);
      if (c && Distance(t, *c) <= options.tolerance_m) ++s.revisits_matched;
    }
    s.recall = s.revisits ? static_cast<double>(s.revisits_matched) / s.revisits : 0.0;
  }
  std::set<double, std::greater<double>> thresholds;
  for (const Query& q : queries) thresholds.insert(q.best);
  for (double t : thresholds) {
    int predicted = 0, tp = 0;
    for (const Query& q : queries) {
      if (q.best < t) continue;
      ++predicted;
      tp += q.correct ? 1 : 0;
    }
    PrPoint p{t, predicted ? static_cast<double>(tp) / predicted : 1.0,
              s.queries_with_revisit ? static_cast<double>(tp) / s.queries_with_revisit : 0.0};
    if (p.precision == 1.0) s.recall_at_100p = std::max(s.recall_at_100p, p.recall);
    s.pr_curve.push_back(p);
  }
  // Area under the curve: trapezoids over recall, from recall 0 at the first point's precision.
  double prev_r = 0, prev_p = s.pr_curve.empty() ? 1.0 : s.pr_curve.front().precision;
  for (const PrPoint& p : s.pr_curve) {
    s.pr_auc += (p.recall - prev_r) * (p.precision + prev_p) / 2;
    prev_r = p.recall;
    prev_p = p.precision;
  }

  // Edges: correct when their nodes' places are equal or neighbours.
  std::set<std::pair<int, int>> adjacent;
  for (const auto& [a, b] : place_edges) {
    adjacent.insert({a, b});
    adjacent.insert({b, a});
  }
  for (const splintr::slam::MapEdge& e : state.map.edges()) {
    if (e.kind == splintr::slam::EdgeKind::kSelfLoop) continue;
    const StepTruth *a = created_of(e.from), *b = created_of(e.to);
    if (!a || !b) continue;
    ++s.edges_scored;
    if (a->place == b->place || adjacent.count({a->place, b->place})) {
      ++s.edges_correct;
    } else {
      s.wrong_edges.push_back({e.from, e.to, a->place, b->place});
    }
  }
  s.edge_precision = s.edges_scored ? static_cast<double>(s.edges_correct) / s.edges_scored : 1.0;

  // Edge recall: adjacencies driven from one step to the next, joined by a map edge.
  std::map<int, int> node_of_step;
  for (const splintr::slam::MapNode& n : nodes) {
    node_of_step[n.created_step] = n.id;
    for (int a : n.absorbed_steps) node_of_step[a] = n.id;
  }
  std::map<std::pair<int, int>, bool> driven;
  for (size_t i = 1; i < truth.size(); ++i) {
    const StepTruth &p = truth[i - 1], &q = truth[i];
    if (q.kidnapped || p.place == q.place || !adjacent.count({p.place, q.place})) continue;
    const auto key = std::make_pair(std::min(p.place, q.place), std::max(p.place, q.place));
    bool mapped = false;
    if (node_of_step.count(p.step) && node_of_step.count(q.step)) {
      const int a = node_of_step[p.step], b = node_of_step[q.step];
      mapped = a != b && (state.map.HasEdge(a, b) || state.map.HasEdge(b, a));
    }
    driven[key] = driven[key] || mapped;
  }
  s.adjacencies_driven = static_cast<int>(driven.size());
  for (const auto& [key, mapped] : driven) s.adjacencies_mapped += mapped ? 1 : 0;
  s.edge_recall = s.adjacencies_driven ? static_cast<double>(s.adjacencies_mapped) / s.adjacencies_driven : 1.0;

  // Loop closures.
  for (const splintr::slam::Event& e : events) {
    if (e.decision != Decision::kLoopClosed && e.decision != Decision::kSllResolved &&
        e.decision != Decision::kSllConsensus && e.decision != Decision::kRelocalized) {
      continue;
    }
    const StepTruth *q = at(e.step), *c = created_of(e.node);
    if (!q || !c) continue;
    ++s.loop_closures;
    const double d = Distance(*q, *c);
    if (d <= options.tolerance_m) {
      ++s.loop_closures_correct;
    } else {
      s.false_loop_closures.push_back({e.step, e.node, d, q->x, q->y, c->x, c->y});
    }
  }

  // Kidnaps: the first correct match after each, and whether a wrong one came first.
  for (size_t i = 0; i < truth.size(); ++i) {
    if (!truth[i].kidnapped) continue;
    KidnapScore k;
    k.step = truth[i].step;
    k.onto_mapped = false;
    for (const splintr::slam::MapNode& n : nodes) {
      const StepTruth* c = at(n.created_step);
      if (c && n.created_step < k.step && Distance(truth[i], *c) <= options.tolerance_m) k.onto_mapped = true;
    }
    const int until = [&] {
      for (size_t j = i + 1; j < truth.size(); ++j) {
        if (truth[j].kidnapped) return truth[j].step;
      }
      return std::numeric_limits<int>::max();
    }();
    for (const splintr::slam::Event& e : events) {
      if (e.step < k.step || e.step >= until || !MovesToExistingNode(e.decision)) continue;
      // Only nodes mapped before the kidnap count: those mapped since are new territory.
      const StepTruth *q = at(e.step), *c = created_of(e.node);
      if (!q || !c || nodes[e.node].created_step >= k.step) continue;
      if (Distance(*q, *c) <= options.tolerance_m) {
        k.relocalized = true;
        k.steps_to_relocalize = e.step - k.step;
        break;
      }
      k.wrong_node_first = true;
    }
    s.kidnaps.push_back(k);
  }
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
  j["revisits"] = revisits;
  j["revisits_matched"] = revisits_matched;
  j["recall"] = recall;
  j["false_matches"] = nlohmann::json::array();
  for (const FalseMatch& f : false_matches) {
    j["false_matches"].push_back({{"step", f.step}, {"node", f.node}, {"distance_m", f.distance_m},
                                  {"step_xy", {f.step_x, f.step_y}}, {"node_xy", {f.node_x, f.node_y}}});
  }
  j["loop_closures"] = loop_closures;
  j["loop_closures_correct"] = loop_closures_correct;
  j["false_loop_closures"] = nlohmann::json::array();
  for (const FalseMatch& f : false_loop_closures) {
    j["false_loop_closures"].push_back({{"step", f.step}, {"node", f.node}, {"distance_m", f.distance_m},
                                        {"step_xy", {f.step_x, f.step_y}}, {"node_xy", {f.node_x, f.node_y}}});
  }
  j["places_per_node"] = places_per_node;
  j["max_places_per_node"] = max_places_per_node;
  j["nodes_per_place"] = nodes_per_place;
  j["queries_with_revisit"] = queries_with_revisit;
  j["pr_auc"] = pr_auc;
  j["recall_at_100p"] = recall_at_100p;
  j["pr_curve"] = nlohmann::json::array();
  for (const PrPoint& p : pr_curve) j["pr_curve"].push_back({{"threshold", p.threshold}, {"precision", p.precision}, {"recall", p.recall}});
  j["edges_scored"] = edges_scored;
  j["edge_precision"] = edge_precision;
  j["wrong_edges"] = nlohmann::json::array();
  for (const WrongEdge& w : wrong_edges) {
    j["wrong_edges"].push_back({{"from", w.from}, {"to", w.to}, {"from_place", w.from_place}, {"to_place", w.to_place}});
  }
  j["adjacencies_driven"] = adjacencies_driven;
  j["adjacencies_mapped"] = adjacencies_mapped;
  j["edge_recall"] = edge_recall;
  j["kidnaps"] = nlohmann::json::array();
  for (const KidnapScore& k : kidnaps) {
    j["kidnaps"].push_back({{"step", k.step}, {"relocalized", k.relocalized}, {"steps_to_relocalize", k.steps_to_relocalize},
                            {"wrong_node_first", k.wrong_node_first}, {"onto_mapped", k.onto_mapped}});
  }
}

std::string Score::Summary() const {
  char buf[1024];
  std::snprintf(buf, sizeof(buf),
                "steps %d, nodes %d, edges %d\n"
                "matches %d: %d correct, %zu false -> precision %.3f; recall %.3f (%d of %d revisits)\n"
                "loop closures %d: %d correct\n"
                "places per node %.2f (max %d), nodes per place %.2f\n"
                "threshold sweep: R@100P %.3f, PR AUC %.3f over %d queries with a revisit\n"
                "edge precision %.3f (%d edges), edge recall %.3f (%d of %d driven adjacencies)\n",
                steps, nodes, edges, matches, correct, false_matches.size(), precision, recall, revisits_matched,
                revisits, loop_closures, loop_closures_correct, places_per_node,
                max_places_per_node, nodes_per_place, recall_at_100p, pr_auc, queries_with_revisit, edge_precision,
                edges_scored, edge_recall, adjacencies_mapped, adjacencies_driven);
  std::string out = buf;
  for (const KidnapScore& k : kidnaps) {
    std::snprintf(buf, sizeof(buf), "kidnap at step %d%s: %s%s\n", k.step,
                  k.onto_mapped ? "" : " (into unmapped territory)",
                  k.relocalized ? ("relocalized after " + std::to_string(k.steps_to_relocalize) + " steps").c_str()
                  : k.onto_mapped ? "not relocalized" : "no relocalization expected",
                  k.wrong_node_first ? (k.onto_mapped ? " (a wrong node first)" : " (matched a wrong node)") : "");
    out += buf;
  }
  return out;
}

std::vector<ExpectationResult> CheckExpectations(const Expectations& x, const Score& s, const Score* keypoint_only) {
  std::vector<ExpectationResult> out;
  auto check = [&out](const char* name, const char* what, double wanted, double measured, bool at_least) {
    ExpectationResult r;
    r.name = name;
    r.wanted = wanted;
    r.measured = measured;
    r.passed = at_least ? measured >= wanted - 1e-12 : measured <= wanted + 1e-12;
    char buf[256];
    std::snprintf(buf, sizeof(buf), "%s %.3f %s %.3f: %s", what, measured, at_least ? ">=" : "<=", wanted,
                  r.passed ? "ok" : "FAILED");
    r.text = buf;
    out.push_back(r);
  };
  if (x.min_recall_at_100p >= 0) check("min_recall_at_100p", "R@100P", x.min_recall_at_100p, s.recall_at_100p, true);
  if (x.min_precision >= 0) check("min_precision", "match precision", x.min_precision, s.precision, true);
  if (x.min_edge_precision >= 0) check("min_edge_precision", "edge precision", x.min_edge_precision, s.edge_precision, true);
  if (x.min_edge_recall >= 0) check("min_edge_recall", "edge recall", x.min_edge_recall, s.edge_recall, true);
  if (x.max_false_closures >= 0) {
    check("max_false_closures", "false closures", x.max_false_closures, static_cast<double>(s.false_matches.size()), false);
  }
  if (x.min_correct_loop_closures >= 0) {
    check("min_correct_loop_closures", "correct loop closures", x.min_correct_loop_closures, s.loop_closures_correct, true);
  }
  if (x.max_false_loop_closures >= 0) {
    check("max_false_loop_closures", "false loop closures", x.max_false_loop_closures,
          static_cast<double>(s.false_loop_closures.size()), false);
  }
  if (x.max_places_per_node >= 0) check("max_places_per_node", "places per node", x.max_places_per_node, s.places_per_node, false);
  if (x.min_recall_at_100p_over_keypoint_only >= 0) {
    ExpectationResult r;
    r.name = "min_recall_at_100p_over_keypoint_only";
    r.wanted = x.min_recall_at_100p_over_keypoint_only;
    char buf[256];
    if (!keypoint_only) {
      r.measured = -1;
      std::snprintf(buf, sizeof(buf), "R@100P over keypoint_only: the baseline did not run: FAILED");
    } else {
      const double base = keypoint_only->recall_at_100p;
      r.measured = base > 0 ? s.recall_at_100p / base : (s.recall_at_100p > 0 ? 1e9 : 0);
      // Both at zero is no evidence of being better: it fails.
      r.passed = s.recall_at_100p > 0 && s.recall_at_100p >= r.wanted * base - 1e-12;
      std::snprintf(buf, sizeof(buf), "R@100P %.3f vs keypoint_only %.3f (wanted x%.2f): %s", s.recall_at_100p, base,
                    r.wanted, r.passed ? "ok" : "FAILED");
    }
    r.text = buf;
    out.push_back(r);
  }
  if (x.relocalize_within_steps >= 0) {
    bool any = false;
    for (const KidnapScore& k : s.kidnaps) any = any || k.onto_mapped;
    if (!any) {
      ExpectationResult r{"relocalize_within_steps", static_cast<double>(x.relocalize_within_steps), -1, false,
                          "relocalized within steps: the run has no kidnap onto mapped ground: FAILED"};
      out.push_back(r);
    }
    for (const KidnapScore& k : s.kidnaps) {
      if (!k.onto_mapped) continue;  // nothing to relocalize to
      const double measured = k.relocalized ? k.steps_to_relocalize : std::numeric_limits<double>::infinity();
      ExpectationResult r;
      r.name = "relocalize_within_steps";
      r.wanted = x.relocalize_within_steps;
      r.measured = k.relocalized ? k.steps_to_relocalize : -1;
      r.passed = measured <= x.relocalize_within_steps;
      char buf[256];
      if (k.relocalized) {
        std::snprintf(buf, sizeof(buf), "kidnap at step %d relocalized after %d steps <= %d: %s", k.step,
                      k.steps_to_relocalize, x.relocalize_within_steps, r.passed ? "ok" : "FAILED");
      } else {
        std::snprintf(buf, sizeof(buf), "kidnap at step %d not relocalized (wanted within %d steps): FAILED", k.step,
                      x.relocalize_within_steps);
      }
      r.text = buf;
      out.push_back(r);
    }
  }
  return out;
}

}  // namespace testbed
