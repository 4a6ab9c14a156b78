#include "testbed/scorer.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <type_traits>

#include <nlohmann/json.hpp>

#include "common/errors.h"
#include "common/json.h"

namespace testbed {

namespace {

using splintr::slam::Decision;

double Distance(const StepTruth& a, const StepTruth& b) { return std::hypot(a.x - b.x, a.y - b.y); }

// What every scoring stage looks things up in: the ground truth by step, the map's nodes with
// their creation truth, and the ground-truth adjacency.
class RunTruth {
 public:
  // `scope`: a corridor name, or empty for the whole run.
  RunTruth(const splintr::slam::SlamState& state, const std::vector<StepTruth>& truth,
           const std::vector<std::pair<int, int>>& place_edges, const ScoreOptions& options,
           std::string scope = "")
      : state_(state), truth_(truth), options_(options), scope_(std::move(scope)) {
    for (const StepTruth& t : truth) by_step_[t.step] = &t;
    for (const auto& [a, b] : place_edges) {
      adjacent_.insert({a, b});
      adjacent_.insert({b, a});
    }
  }
  const splintr::slam::SlamState& state() const { return state_; }
  const std::vector<splintr::slam::MapNode>& nodes() const { return state_.map.nodes(); }
  const std::vector<StepTruth>& truth() const { return truth_; }
  const ScoreOptions& options() const { return options_; }
  // A step counts in this scope: the whole run, or its true place lies in the corridor.
  bool InScope(const StepTruth& t) const { return scope_.empty() || t.corridor == scope_; }
  bool Scoped() const { return !scope_.empty(); }

  // The ground truth of a step, or null.
  const StepTruth* At(int step) const {
    const auto it = by_step_.find(step);
    return it == by_step_.end() ? nullptr : it->second;
  }
  // The ground truth of the step that created `node`, or null.
  const StepTruth* CreatedOf(int node) const {
    return node >= 0 && node < static_cast<int>(nodes().size()) ? At(nodes()[node].created_step) : nullptr;
  }
  bool Near(const StepTruth& a, const StepTruth& b) const { return Distance(a, b) <= options_.tolerance_m; }
  // A node created at step `newest` or before lies within tolerance of `q`.
  bool HasRevisit(const StepTruth& q, int newest) const {
    for (const splintr::slam::MapNode& n : nodes()) {
      const StepTruth* c = At(n.created_step);
      if (c && n.created_step <= newest && Near(q, *c)) return true;
    }
    return false;
  }
  bool Adjacent(int place_a, int place_b) const { return adjacent_.count({place_a, place_b}) > 0; }
  // The node each step was put at (created or absorbed).
  std::map<int, int> NodeOfStep(bool with_created) const {
    std::map<int, int> out;
    for (const splintr::slam::MapNode& n : nodes()) {
      if (with_created) out[n.created_step] = n.id;
      for (int a : n.absorbed_steps) out[a] = n.id;
    }
    return out;
  }

 private:
  const splintr::slam::SlamState& state_;
  const std::vector<StepTruth>& truth_;
  const ScoreOptions& options_;
  const std::string scope_;
  std::map<int, const StepTruth*> by_step_;
  std::set<std::pair<int, int>> adjacent_;
};

// Every absorbed visit against its node's creation pose (precision, false matches), places
// per node (aliasing) and nodes per place (fragmentation); each node's verdicts kept.
void ScoreMatches(const RunTruth& rt, Score* s, std::vector<ScoredNode>* scored_nodes) {
  std::map<int, std::set<int>> nodes_of_place;
  double places_sum = 0;
  int scoped_nodes = 0;
  for (const splintr::slam::MapNode& n : rt.nodes()) {
    ScoredNode sn;
    sn.node = n.id;
    sn.created_step = n.created_step;
    const StepTruth* created = rt.At(n.created_step);
    if (rt.Scoped() && (!created || !rt.InScope(*created))) continue;
    ++scoped_nodes;
    std::set<int> places;
    if (created) {
      sn.place = created->place;
      places.insert(created->place);
      nodes_of_place[created->place].insert(n.id);
    }
    for (int step : n.absorbed_steps) {
      const StepTruth* visit = rt.At(step);
      if (!created || !visit) continue;
      ++s->matches;
      const double d = Distance(*visit, *created);
      const bool correct = rt.Near(*visit, *created);
      if (correct) {
        ++s->correct;
      } else {
        s->false_matches.push_back({step, n.id, d, visit->x, visit->y, created->x, created->y});
      }
      sn.visits.push_back({step, visit->place, d, correct});
      places.insert(visit->place);
      nodes_of_place[visit->place].insert(n.id);
    }
    places_sum += static_cast<double>(places.size());
    s->max_places_per_node = std::max(s->max_places_per_node, static_cast<int>(places.size()));
    sn.places.assign(places.begin(), places.end());
    if (scored_nodes) scored_nodes->push_back(std::move(sn));
  }
  s->precision = s->matches > 0 ? static_cast<double>(s->correct) / s->matches : 1.0;
  if (rt.Scoped()) s->nodes = scoped_nodes;
  s->places_per_node = s->nodes > 0 ? places_sum / s->nodes : 0;
  double nodes_sum = 0;
  for (const auto& [place, nodes] : nodes_of_place) nodes_sum += static_cast<double>(nodes.size());
  s->nodes_per_place = nodes_of_place.empty() ? 0 : nodes_sum / static_cast<double>(nodes_of_place.size());
}

// Match recall: steps with any earlier node within tolerance, and whether SLAM put the step
// at a node within tolerance (its creation pose).
void ScoreRecall(const RunTruth& rt, Score* s) {
  const std::map<int, int> node_of_step = rt.NodeOfStep(false);
  for (const StepTruth& t : rt.truth()) {
    if (!rt.InScope(t) || !rt.HasRevisit(t, t.step - 1)) continue;
    ++s->revisits;
    const auto it = node_of_step.find(t.step);
    const StepTruth* c = it == node_of_step.end() ? nullptr : rt.CreatedOf(it->second);
    if (c && rt.Near(t, *c)) ++s->revisits_matched;
  }
  s->recall = s->revisits ? static_cast<double>(s->revisits_matched) / s->revisits : 0.0;
}

// One retrieval query of the sweep: its best score and whether that node is correct.
struct Query {
  double best = -1;
  bool correct = false;
};

// The queries of the threshold sweep: each step against the nodes older than the exclusion
// window, from the recorded retrievals (every old-enough node compared) or, without them,
// from the similarities SLAM computed. Counts the queries that have a revisit.
std::vector<Query> SweepQueries(const RunTruth& rt, const std::vector<splintr::slam::Event>& events,
                                const std::vector<Retrieval>& retrievals, Score* s) {
  const int window = rt.options().exclude_recent_steps;
  std::vector<Query> queries;
  if (!retrievals.empty()) {
    for (const Retrieval& r : retrievals) {
      const StepTruth* q = rt.At(r.step);
      if (!q || !rt.InScope(*q)) continue;
      s->queries_with_revisit += rt.HasRevisit(*q, r.step - 1 - window) ? 1 : 0;
      const StepTruth* c = rt.CreatedOf(r.node);
      if (c) queries.push_back({r.score, rt.Near(*q, *c)});
    }
    return queries;
  }
  for (const splintr::slam::Event& e : events) {
    const StepTruth* q = rt.At(e.step);
    if (!q || !rt.InScope(*q)) continue;
    const int newest = e.step - 1 - window;  // youngest creation step allowed
    s->queries_with_revisit += rt.HasRevisit(*q, newest) ? 1 : 0;
    for (const splintr::slam::NodeScore& ns : e.scores) {  // best first
      const StepTruth* c = rt.CreatedOf(ns.node);
      if (!c || rt.nodes()[ns.node].created_step > newest) continue;
      queries.push_back({ns.total, rt.Near(*q, *c)});
      break;
    }
  }
  return queries;
}

// The PR curve over every distinct threshold (decreasing), R@100P and the area under the
// curve (trapezoids over recall, from recall 0 at the first point's precision); recall is
// over the `with_revisit` queries that have a right answer.
template <typename S>
void SweepInto(const std::vector<Query>& queries, int with_revisit, S* s) {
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
              with_revisit ? static_cast<double>(tp) / with_revisit : 0.0};
    if (p.precision == 1.0) s->recall_at_100p = std::max(s->recall_at_100p, p.recall);
    s->pr_curve.push_back(p);
  }
  double prev_r = 0, prev_p = s->pr_curve.empty() ? 1.0 : s->pr_curve.front().precision;
  for (const PrPoint& p : s->pr_curve) {
    s->pr_auc += (p.recall - prev_r) * (p.precision + prev_p) / 2;
    prev_r = p.recall;
    prev_p = p.precision;
  }
}

void ScoreSweep(const std::vector<Query>& queries, Score* s) { SweepInto(queries, s->queries_with_revisit, s); }

// Edge precision: an edge (self-loops left out) is correct when its nodes' creation places
// are equal or ground-truth neighbours.
void ScoreEdges(const RunTruth& rt, Score* s) {
  for (const splintr::slam::MapEdge& e : rt.state().map.edges()) {
    if (e.kind == splintr::slam::EdgeKind::kSelfLoop) continue;
    const StepTruth *a = rt.CreatedOf(e.from), *b = rt.CreatedOf(e.to);
    if (!a || !b || !rt.InScope(*a)) continue;
    ++s->edges_scored;
    if (a->place == b->place || rt.Adjacent(a->place, b->place)) {
      ++s->edges_correct;
    } else {
      s->wrong_edges.push_back({e.from, e.to, a->place, b->place});
    }
  }
  s->edge_precision = s->edges_scored ? static_cast<double>(s->edges_correct) / s->edges_scored : 1.0;
}

// Edge recall: ground-truth adjacencies driven from one step to the next, joined by a map edge.
void ScoreEdgeRecall(const RunTruth& rt, Score* s) {
  const std::map<int, int> node_of_step = rt.NodeOfStep(true);
  const std::vector<StepTruth>& truth = rt.truth();
  std::map<std::pair<int, int>, bool> driven;
  for (size_t i = 1; i < truth.size(); ++i) {
    const StepTruth &p = truth[i - 1], &q = truth[i];
    if (!rt.InScope(p) || q.kidnapped || p.place == q.place || !rt.Adjacent(p.place, q.place)) continue;
    const auto key = std::make_pair(std::min(p.place, q.place), std::max(p.place, q.place));
    bool mapped = false;
    if (node_of_step.count(p.step) && node_of_step.count(q.step)) {
      const int a = node_of_step.at(p.step), b = node_of_step.at(q.step);
      mapped = a != b && (rt.state().map.HasEdge(a, b) || rt.state().map.HasEdge(b, a));
    }
    driven[key] = driven[key] || mapped;
  }
  s->adjacencies_driven = static_cast<int>(driven.size());
  for (const auto& [key, mapped] : driven) s->adjacencies_mapped += mapped ? 1 : 0;
  s->edge_recall = s->adjacencies_driven ? static_cast<double>(s->adjacencies_mapped) / s->adjacencies_driven : 1.0;
}

// Loop closures: loop detection or SLL moving the robot onto an older node.
void ScoreLoopClosures(const RunTruth& rt, const std::vector<splintr::slam::Event>& events, Score* s) {
  for (const splintr::slam::Event& e : events) {
    if (e.decision != Decision::kLoopClosed && e.decision != Decision::kSllResolved &&
        e.decision != Decision::kSllConsensus && e.decision != Decision::kRelocalized) {
      continue;
    }
    const StepTruth *q = rt.At(e.step), *c = rt.CreatedOf(e.node);
    if (!q || !c || !rt.InScope(*q)) continue;
    ++s->loop_closures;
    if (rt.Near(*q, *c)) {
      ++s->loop_closures_correct;
    } else {
      s->false_loop_closures.push_back({e.step, e.node, Distance(*q, *c), q->x, q->y, c->x, c->y});
    }
  }
}

// Kidnaps: the first correct match after each (onto a node mapped before it), and whether a
// wrong one came first.
void ScoreKidnaps(const RunTruth& rt, const std::vector<splintr::slam::Event>& events, Score* s) {
  const std::vector<StepTruth>& truth = rt.truth();
  for (size_t i = 0; i < truth.size(); ++i) {
    if (!truth[i].kidnapped) continue;
    KidnapScore k;
    k.step = truth[i].step;
    k.onto_mapped = rt.HasRevisit(truth[i], k.step - 1);
    int until = std::numeric_limits<int>::max();  // the next kidnap
    for (size_t j = i + 1; j < truth.size() && until == std::numeric_limits<int>::max(); ++j) {
      if (truth[j].kidnapped) until = truth[j].step;
    }
    for (const splintr::slam::Event& e : events) {
      if (e.step < k.step || e.step >= until || !splintr::slam::MovesToExistingNode(e.decision)) continue;
      // Only nodes mapped before the kidnap count: those mapped since are new territory.
      const StepTruth *q = rt.At(e.step), *c = rt.CreatedOf(e.node);
      if (!q || !c || rt.nodes()[e.node].created_step >= k.step) continue;
      if (rt.Near(*q, *c)) {
        k.relocalized = true;
        k.steps_to_relocalize = e.step - k.step;
        break;
      }
      k.wrong_node_first = true;
    }
    s->kidnaps.push_back(k);
  }
}

}  // namespace

std::vector<int> KidnapsOntoVisitedGround(const std::vector<StepTruth>& truth, const ScoreOptions& options) {
  std::vector<int> out;
  for (size_t k = 0; k < truth.size(); ++k) {
    if (!truth[k].kidnapped) continue;
    for (const StepTruth& earlier : truth) {
      if (earlier.step < truth[k].step && Distance(earlier, truth[k]) <= options.tolerance_m) {
        out.push_back(truth[k].step);
        break;
      }
    }
  }
  return out;
}

ImageScore ScoreImageLevel(const std::vector<StepTruth>& truth, const ScoreOptions& options,
                           const std::vector<ImageRetrieval>& retrievals) {
  std::map<int, const StepTruth*> by_step;
  for (const StepTruth& t : truth) by_step[t.step] = &t;
  ImageScore s;
  std::vector<Query> queries;
  int top1 = 0;
  for (const ImageRetrieval& r : retrievals) {
    const auto q = by_step.find(r.step);
    if (q == by_step.end() || r.match_step < 0) continue;
    ++s.queries;
    bool revisit = false;  // an old-enough step within tolerance: the query has a right answer
    for (const StepTruth& t : truth) {
      revisit = revisit || (t.step <= r.step - 1 - options.exclude_recent_steps &&
                            Distance(t, *q->second) <= options.tolerance_m);
    }
    s.queries_with_revisit += revisit ? 1 : 0;
    const auto m = by_step.find(r.match_step);
    const bool correct = m != by_step.end() && Distance(*m->second, *q->second) <= options.tolerance_m;
    top1 += revisit && correct ? 1 : 0;
    queries.push_back({r.score, correct});
  }
  s.top1_correct = s.queries_with_revisit ? static_cast<double>(top1) / s.queries_with_revisit : 0.0;
  SweepInto(queries, s.queries_with_revisit, &s);
  return s;
}

namespace {

// The same stages restricted to each corridor the run visited, in name order.
std::vector<CorridorScore> ScoreCorridors(const splintr::slam::SlamState& state, const std::vector<StepTruth>& truth,
                                          const ScoreOptions& options, const std::vector<splintr::slam::Event>& events,
                                          const std::vector<std::pair<int, int>>& place_edges,
                                          const std::vector<Retrieval>& retrievals) {
  std::set<std::string> names;
  for (const StepTruth& t : truth) {
    if (!t.corridor.empty()) names.insert(t.corridor);
  }
  std::vector<CorridorScore> out;
  for (const std::string& name : names) {
    const RunTruth rt(state, truth, place_edges, options, name);
    Score s;
    for (const StepTruth& t : truth) s.steps += rt.InScope(t) ? 1 : 0;
    ScoreMatches(rt, &s, nullptr);
    ScoreSweep(SweepQueries(rt, events, retrievals, &s), &s);
    ScoreEdges(rt, &s);
    ScoreEdgeRecall(rt, &s);
    ScoreLoopClosures(rt, events, &s);
    CorridorScore c;
    c.corridor = name;
    c.steps = s.steps;
    c.nodes = s.nodes;
    c.matches = s.matches;
    c.precision = s.precision;
    c.places_per_node = s.places_per_node;
    c.max_places_per_node = s.max_places_per_node;
    c.loop_closures = s.loop_closures;
    c.loop_closures_correct = s.loop_closures_correct;
    c.false_loop_closures = static_cast<int>(s.false_loop_closures.size());
    c.queries_with_revisit = s.queries_with_revisit;
    c.recall_at_100p = s.recall_at_100p;
    c.pr_auc = s.pr_auc;
    c.edges_scored = s.edges_scored;
    c.edge_precision = s.edge_precision;
    c.adjacencies_driven = s.adjacencies_driven;
    c.edge_recall = s.edge_recall;
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace

Score ScoreRun(const splintr::slam::SlamState& state, const std::vector<StepTruth>& truth, const ScoreOptions& options,
               const std::vector<splintr::slam::Event>& events, const std::vector<std::pair<int, int>>& place_edges,
               const std::vector<Retrieval>& retrievals, std::vector<ScoredNode>* scored_nodes,
               const std::vector<ImageRetrieval>& image_retrievals) {
  const RunTruth rt(state, truth, place_edges, options);
  Score s;
  s.steps = static_cast<int>(truth.size());
  s.nodes = state.map.size();
  s.edges = static_cast<int>(state.map.edges().size());
  if (scored_nodes) scored_nodes->clear();
  ScoreMatches(rt, &s, scored_nodes);
  ScoreSweep(SweepQueries(rt, events, retrievals, &s), &s);
  ScoreRecall(rt, &s);
  ScoreEdges(rt, &s);
  ScoreEdgeRecall(rt, &s);
  ScoreLoopClosures(rt, events, &s);
  ScoreKidnaps(rt, events, &s);
  s.corridors = ScoreCorridors(state, truth, options, events, place_edges, retrievals);
  s.image = ScoreImageLevel(truth, options, image_retrievals);
  s.candidates = ScoreCandidates(events);
  return s;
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
  for (const CorridorScore& c : corridors) {
    std::snprintf(buf, sizeof(buf),
                  "corridor %s: %d steps, %d nodes, places per node %.2f, loop closures %d (%d correct), "
                  "R@100P %.3f, edge precision %.3f\n",
                  c.corridor.c_str(), c.steps, c.nodes, c.places_per_node, c.loop_closures, c.loop_closures_correct,
                  c.recall_at_100p, c.edge_precision);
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
  if (x.min_image_recall_at_100p >= 0) {
    check("min_image_recall_at_100p", "image-level R@100P", x.min_image_recall_at_100p, s.image.recall_at_100p, true);
  }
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
  for (const CorridorExpectation& c : x.corridors) {
    const CorridorScore* cs = nullptr;
    for (const CorridorScore& k : s.corridors) cs = k.corridor == c.corridor ? &k : cs;
    if (!cs) {
      out.push_back({"corridors", 0, -1, false, "corridor " + c.corridor + ": not visited by the run: FAILED"});
      continue;
    }
    const std::string in = "[" + c.corridor + "] ";
    auto corridor_check = [&](const char* name, const char* what, double wanted, double measured, bool at_least) {
      check(name, (in + what).c_str(), wanted, measured, at_least);
      out.back().name = "corridors." + c.corridor + "." + name;
    };
    if (c.max_places_per_node >= 0) {
      corridor_check("max_places_per_node", "places per node", c.max_places_per_node, cs->places_per_node, false);
    }
    if (c.min_places_per_node >= 0) {
      corridor_check("min_places_per_node", "places per node", c.min_places_per_node, cs->places_per_node, true);
    }
    if (c.max_false_loop_closures >= 0) {
      corridor_check("max_false_loop_closures", "false loop closures", c.max_false_loop_closures,
                     cs->false_loop_closures, false);
    }
    if (c.min_correct_loop_closures >= 0) {
      corridor_check("min_correct_loop_closures", "correct loop closures", c.min_correct_loop_closures,
                     cs->loop_closures_correct, true);
    }
    if (c.min_recall_at_100p >= 0) corridor_check("min_recall_at_100p", "R@100P", c.min_recall_at_100p, cs->recall_at_100p, true);
    if (c.min_edge_precision >= 0) {
      corridor_check("min_edge_precision", "edge precision", c.min_edge_precision, cs->edge_precision, true);
    }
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

// ---- JSON ------------------------------------------------------------------------------

namespace {

using nlohmann::json;

// Writes the fields a Fields() overload names into a JSON object.
struct JsonWriter {
  json& j;
  template <typename T>
  void operator()(const char* key, const T& value) {
    j[key] = value;
  }
  // A position as [x, y].
  void operator()(const char* key, const double& x, const double& y) { j[key] = {x, y}; }
};

// Reads them back, each present and of the right type; errors name the field, with a list
// record's index ("false_matches[2].step").
struct JsonReader {
  const json& j;
  template <typename T>
  void operator()(const char* key, T& out) {
    out = As<T>(common::JsonAt(j, key, ""), key);
  }
  template <typename T>
  void operator()(const char* key, std::vector<T>& out) {
    const json& v = common::JsonAt(j, key, "");
    if (!v.is_array()) throw common::InputError("", key, v.dump(), "expected a list");
    out.clear();
    for (size_t i = 0; i < v.size(); ++i) {
      const std::string item = std::string(key) + "[" + std::to_string(i) + "]";
      try {
        out.push_back(As<T>(v[i], item));
      } catch (const common::InputError& e) {
        throw common::InputError("", e.field() == item ? item : item + "." + e.field(), e.value(), e.problem());
      }
    }
  }
  void operator()(const char* key, double& x, double& y) {
    const json& v = common::JsonAt(j, key, "");
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) {
      throw common::InputError("", key, v.dump(), "expected [x, y]");
    }
    x = v[0].get<double>();
    y = v[1].get<double>();
  }
  // `v` as a T: a number, flag or string of that type, or a record (its from_json).
  template <typename T>
  static T As(const json& v, const std::string& field) {
    bool ok = true;
    if constexpr (std::is_same_v<T, bool>) {
      ok = v.is_boolean();
    } else if constexpr (std::is_integral_v<T>) {
      ok = v.is_number_integer();
    } else if constexpr (std::is_floating_point_v<T>) {
      ok = v.is_number();
    } else if constexpr (std::is_same_v<T, std::string>) {
      ok = v.is_string();
    }
    if (!ok) throw common::InputError("", field, v.dump(), "wrong type");
    return v.get<T>();
  }
};

// Each type's fields, once for writing and reading (`S` is the type, const or not).
template <typename F, typename S>
void StepTruthFields(F&& f, S& t) {
  f("step", t.step); f("stop", t.stop); f("x", t.x); f("y", t.y); f("yaw", t.yaw); f("place", t.place);
  f("corridor", t.corridor); f("kidnapped", t.kidnapped);
}
template <typename F, typename S>
void ImageRetrievalFields(F&& f, S& r) {
  f("step", r.step); f("match_step", r.match_step); f("score", r.score);
}
template <typename F, typename S>
void ImageScoreFields(F&& f, S& s) {
  f("queries", s.queries); f("queries_with_revisit", s.queries_with_revisit); f("top1_correct", s.top1_correct);
  f("pr_curve", s.pr_curve); f("pr_auc", s.pr_auc); f("recall_at_100p", s.recall_at_100p);
}
template <typename F, typename S>
void CorridorFields(F&& f, S& c) {
  f("corridor", c.corridor); f("steps", c.steps); f("nodes", c.nodes); f("matches", c.matches);
  f("precision", c.precision); f("places_per_node", c.places_per_node); f("max_places_per_node", c.max_places_per_node);
  f("loop_closures", c.loop_closures); f("loop_closures_correct", c.loop_closures_correct);
  f("false_loop_closures", c.false_loop_closures); f("queries_with_revisit", c.queries_with_revisit);
  f("recall_at_100p", c.recall_at_100p); f("pr_auc", c.pr_auc); f("edges_scored", c.edges_scored);
  f("edge_precision", c.edge_precision); f("adjacencies_driven", c.adjacencies_driven); f("edge_recall", c.edge_recall);
}
template <typename F, typename S>
void FalseMatchFields(F&& f, S& m) {
  f("step", m.step); f("node", m.node); f("distance_m", m.distance_m);
  f("step_xy", m.step_x, m.step_y); f("node_xy", m.node_x, m.node_y);
}
template <typename F, typename S>
void WrongEdgeFields(F&& f, S& w) {
  f("from", w.from); f("to", w.to); f("from_place", w.from_place); f("to_place", w.to_place);
}
template <typename F, typename S>
void RetrievalFields(F&& f, S& r) {
  f("step", r.step); f("node", r.node); f("score", r.score);
}
template <typename F, typename S>
void PrPointFields(F&& f, S& p) {
  f("threshold", p.threshold); f("precision", p.precision); f("recall", p.recall);
}
template <typename F, typename S>
void KidnapFields(F&& f, S& k) {
  f("step", k.step); f("relocalized", k.relocalized); f("steps_to_relocalize", k.steps_to_relocalize);
  f("wrong_node_first", k.wrong_node_first); f("onto_mapped", k.onto_mapped);
}
// score.json's keys: the members' names, `correct` as "correct_matches"; edges_correct is
// left out (every scored edge is correct or listed in wrong_edges).
template <typename F, typename S>
void ScoreFields(F&& f, S& s) {
  f("steps", s.steps); f("nodes", s.nodes); f("edges", s.edges); f("matches", s.matches);
  f("correct_matches", s.correct); f("precision", s.precision); f("revisits", s.revisits);
  f("revisits_matched", s.revisits_matched); f("recall", s.recall); f("false_matches", s.false_matches);
  f("loop_closures", s.loop_closures); f("loop_closures_correct", s.loop_closures_correct);
  f("false_loop_closures", s.false_loop_closures); f("places_per_node", s.places_per_node);
  f("max_places_per_node", s.max_places_per_node); f("nodes_per_place", s.nodes_per_place);
  f("queries_with_revisit", s.queries_with_revisit); f("pr_auc", s.pr_auc); f("recall_at_100p", s.recall_at_100p);
  f("pr_curve", s.pr_curve); f("edges_scored", s.edges_scored); f("edge_precision", s.edge_precision);
  f("wrong_edges", s.wrong_edges); f("adjacencies_driven", s.adjacencies_driven);
  f("adjacencies_mapped", s.adjacencies_mapped); f("edge_recall", s.edge_recall); f("kidnaps", s.kidnaps);
  f("corridors", s.corridors); f("image", s.image);
}
template <typename F, typename S>
void CandidateRecallFields(F&& f, S& r) {
  f("searches", r.searches); f("mean_candidates", r.mean_candidates); f("measured", r.measured);
  f("complete", r.complete); f("recall", r.recall); f("with_matches", r.with_matches);
  f("complete_with_matches", r.complete_with_matches); f("recall_with_matches", r.recall_with_matches);
  f("incomplete_steps", r.incomplete_steps);
}
template <typename F, typename S>
void ScoredVisitFields(F&& f, S& v) {
  f("step", v.step); f("place", v.place); f("distance_m", v.distance_m); f("correct", v.correct);
}
template <typename F, typename S>
void ScoredNodeFields(F&& f, S& n) {
  f("node", n.node); f("created_step", n.created_step); f("place", n.place); f("places", n.places);
  f("visits", n.visits);
}
template <typename F, typename S>
void ExpectationFields(F&& f, S& e) {
  f("name", e.name); f("wanted", e.wanted); f("measured", e.measured); f("passed", e.passed); f("text", e.text);
}

}  // namespace

CandidateRecall ScoreCandidates(const std::vector<splintr::slam::Event>& events) {
  CandidateRecall r;
  double candidates = 0;
  for (const splintr::slam::Event& e : events) {
    for (const splintr::slam::IndexSearch& s : e.index_searches) {
      r.present = true;
      r.searches += 1;
      candidates += s.candidates;
      if (!s.measured) continue;
      r.measured += 1;
      const bool complete = s.missed.empty();
      r.complete += complete;
      if (!s.exhaustive.empty()) {
        r.with_matches += 1;
        r.complete_with_matches += complete;
      }
      if (!complete) r.incomplete_steps.push_back(e.step);
    }
  }
  if (r.searches > 0) r.mean_candidates = candidates / r.searches;
  if (r.measured > 0) r.recall = static_cast<double>(r.complete) / r.measured;
  if (r.with_matches > 0) r.recall_with_matches = static_cast<double>(r.complete_with_matches) / r.with_matches;
  return r;
}

void to_json(json& j, const StepTruth& t) { StepTruthFields(JsonWriter{j = json::object()}, t); }
void from_json(const json& j, StepTruth& t) { StepTruthFields(JsonReader{j}, t); }
void to_json(json& j, const FalseMatch& f) { FalseMatchFields(JsonWriter{j = json::object()}, f); }
void from_json(const json& j, FalseMatch& f) { FalseMatchFields(JsonReader{j}, f); }
void to_json(json& j, const WrongEdge& w) { WrongEdgeFields(JsonWriter{j = json::object()}, w); }
void from_json(const json& j, WrongEdge& w) { WrongEdgeFields(JsonReader{j}, w); }
void to_json(json& j, const Retrieval& r) { RetrievalFields(JsonWriter{j = json::object()}, r); }
void from_json(const json& j, Retrieval& r) { RetrievalFields(JsonReader{j}, r); }
void to_json(json& j, const PrPoint& p) { PrPointFields(JsonWriter{j = json::object()}, p); }
void from_json(const json& j, PrPoint& p) { PrPointFields(JsonReader{j}, p); }
void to_json(json& j, const KidnapScore& k) { KidnapFields(JsonWriter{j = json::object()}, k); }
void from_json(const json& j, KidnapScore& k) { KidnapFields(JsonReader{j}, k); }
void to_json(json& j, const ImageRetrieval& r) { ImageRetrievalFields(JsonWriter{j = json::object()}, r); }
void from_json(const json& j, ImageRetrieval& r) { ImageRetrievalFields(JsonReader{j}, r); }
void to_json(json& j, const ImageScore& s) { ImageScoreFields(JsonWriter{j = json::object()}, s); }
void from_json(const json& j, ImageScore& s) { ImageScoreFields(JsonReader{j}, s); }
void to_json(json& j, const CorridorScore& c) { CorridorFields(JsonWriter{j = json::object()}, c); }
void from_json(const json& j, CorridorScore& c) { CorridorFields(JsonReader{j}, c); }
void to_json(json& j, const CandidateRecall& r) { CandidateRecallFields(JsonWriter{j = json::object()}, r); }
void from_json(const json& j, CandidateRecall& r) {
  CandidateRecallFields(JsonReader{j}, r);
  r.present = true;
}
// "candidate_recall" only in index mode, after the other keys (exhaustive runs' score.json as before).
void to_json(json& j, const Score& s) {
  ScoreFields(JsonWriter{j = json::object()}, s);
  if (s.candidates.present) j["candidate_recall"] = s.candidates;
}
void from_json(const json& j, Score& s) {
  ScoreFields(JsonReader{j}, s);
  if (j.contains("candidate_recall")) s.candidates = j.at("candidate_recall").get<CandidateRecall>();
  s.edges_correct = s.edges_scored - static_cast<int>(s.wrong_edges.size());
}
void to_json(json& j, const ScoredVisit& v) { ScoredVisitFields(JsonWriter{j = json::object()}, v); }
void from_json(const json& j, ScoredVisit& v) { ScoredVisitFields(JsonReader{j}, v); }
void to_json(json& j, const ScoredNode& n) { ScoredNodeFields(JsonWriter{j = json::object()}, n); }
void from_json(const json& j, ScoredNode& n) { ScoredNodeFields(JsonReader{j}, n); }
void to_json(json& j, const ExpectationResult& e) { ExpectationFields(JsonWriter{j = json::object()}, e); }
void from_json(const json& j, ExpectationResult& e) { ExpectationFields(JsonReader{j}, e); }

}  // namespace testbed
