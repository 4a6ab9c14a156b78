#include "splintr/slam/engine.h"

#include <algorithm>
#include <exception>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "common/errors.h"

namespace splintr::slam {

// ---- Options and names --------------------------------------------------------------------
void SlamOptions::Visit(common::OptionsVisitor& v) {
  v.Field("kidnap_search", &kidnap_search, "search the whole map when the look-ahead set fails (thesis 5.2.3)");
  v.Field("fingerprint_sets", &fingerprint_sets, "matched nodes keep each visit's fingerprint (thesis 6.2.1)");
  v.Field("max_set_size", &max_set_size, "fingerprints kept per node with sets on, [1, 1000]");
  v.Field("max_sll_steps", &max_sll_steps, "SLL steps before a forced false alarm, 0 = unlimited (thesis: none)");
  v.Field("top_k", &top_k, "similarities recorded per event besides the matches, [1, 100000]");
  v.Field("localize_only", &localize_only, "never add nodes or edges: localize in a fixed map");
  v.Field("closure_consistency_steps", &closure_consistency_steps,
          "ours (thesis: 0 = off): a single-candidate loop closure needs this many consecutive agreeing steps, "
          "[0, 100] (ORB-SLAM: 3)");
  common::VisitEnum(v, "candidates", &candidates, {"exhaustive", "index"},
                    "whole-map searches: exhaustive (thesis 5.2.2, every node) or index (issue 15: the candidate "
                    "index's top_k, then the full comparison)");
  v.Section("index", "the candidate index (slam.candidates: index)", [this](common::OptionsVisitor& s) { index.Visit(s); });
  v.Section("store", "the map store (map.db)", [this](common::OptionsVisitor& s) { store.Visit(s); });
}

std::string SlamOptions::Validate() const {
  for (const std::string& m : {common::CheckRange("max_set_size", max_set_size, 1, 1000),
                               common::CheckRange("max_sll_steps", max_sll_steps, 0, 100000),
                               common::CheckRange("top_k", top_k, 1, 100000),
                               common::CheckRange("closure_consistency_steps", closure_consistency_steps, 0, 100)}) {
    if (!m.empty()) return m;
  }
  if (const std::string m = index.Validate(); !m.empty()) return "index." + m;
  if (const std::string m = store.Validate(); !m.empty()) return "store." + m;
  return "";
}

const char* BehaviourName(Behaviour b) {
  switch (b) {
    case Behaviour::kLoopDetection: return "loop_detection";
    case Behaviour::kPathFollowing: return "path_following";
    case Behaviour::kAmbiguousPath: return "ambiguous_path";
    case Behaviour::kSequenceLocalization: return "sequence_localization";
  }
  return "?";
}

const char* DecisionName(Decision d) {
  switch (d) {
    case Decision::kFirstNode: return "first_node";
    case Decision::kNewNode: return "new_node";
    case Decision::kLoopClosed: return "loop_closed";
    case Decision::kSelfLoop: return "self_loop";
    case Decision::kPathFollowed: return "path_followed";
    case Decision::kAmbiguousPath: return "ambiguous_path";
    case Decision::kSteppedOffPath: return "stepped_off_path";
    case Decision::kRelocalized: return "relocalized";
    case Decision::kSllStarted: return "sll_started";
    case Decision::kSllContinued: return "sll_continued";
    case Decision::kSllResolved: return "sll_resolved";
    case Decision::kSllConsensus: return "sll_consensus";
    case Decision::kSllEliminated: return "sll_eliminated";
    case Decision::kSllTimedOut: return "sll_timed_out";
    case Decision::kUnknownPlace: return "unknown_place";
    case Decision::kClosurePending: return "closure_pending";
  }
  return "?";
}

std::optional<Decision> DecisionFromName(const std::string& name) {
  for (int d = static_cast<int>(Decision::kFirstNode); d <= static_cast<int>(Decision::kClosurePending); ++d) {
    if (name == DecisionName(static_cast<Decision>(d))) return static_cast<Decision>(d);
  }
  return std::nullopt;
}

bool MovesToExistingNode(Decision d) {
  return d == Decision::kLoopClosed || d == Decision::kSelfLoop || d == Decision::kPathFollowed ||
         d == Decision::kAmbiguousPath || d == Decision::kRelocalized || d == Decision::kSllResolved ||
         d == Decision::kSllConsensus;
}

bool Belief::operator==(const Belief& o) const {
  if (accumulated.size() != o.accumulated.size()) return false;
  for (size_t i = 0; i < accumulated.size(); ++i) {
    if (accumulated[i].step != o.accumulated[i].step || accumulated[i].thumbnail != o.accumulated[i].thumbnail ||
        EncodeFingerprint(accumulated[i].fingerprint) != EncodeFingerprint(o.accumulated[i].fingerprint)) {
      return false;
    }
  }
  return step == o.step && behaviour == o.behaviour && current == o.current && previous == o.previous &&
         look_ahead == o.look_ahead && most_likely == o.most_likely && candidates == o.candidates &&
         sll_anchor == o.sll_anchor && sll_from_kidnap == o.sll_from_kidnap && keypoint_sum == o.keypoint_sum &&
         inputs == o.inputs && pending_closure == o.pending_closure && closures_rejected == o.closures_rejected;
}

// ---- JSON --------------------------------------------------------------------------------
void Event::ToJson(nlohmann::json* out) const {
  nlohmann::json& j = *out;
  j["step"] = step;
  j["before"] = BehaviourName(before);
  j["after"] = BehaviourName(after);
  j["decision"] = DecisionName(decision);
  j["node"] = node >= 0 ? nlohmann::json(node) : nlohmann::json(nullptr);
  j["candidates"] = candidates;
  j["created"] = created;
  j["edges"] = nlohmann::json::array();
  for (const MapEdge& e : edges) j["edges"].push_back({{"from", e.from}, {"to", e.to}, {"kind", EdgeKindName(e.kind)}});
  j["compared"] = compared;
  j["warnings"] = warnings;
  if (!rejected_closure.empty()) j["rejected_closure"] = rejected_closure;
  if (!index_searches.empty()) {
    j["index_searches"] = nlohmann::json::array();
    for (const IndexSearch& s : index_searches) {
      nlohmann::json x = {{"candidates", s.candidates}};
      if (s.measured) {
        x["exhaustive"] = s.exhaustive;
        x["missed"] = s.missed;
        x["ranks"] = s.ranks;
      }
      j["index_searches"].push_back(std::move(x));
    }
  }
  j["scores"] = nlohmann::json::array();
  for (const NodeScore& s : scores) {
    nlohmann::json r = nlohmann::json::object();
    for (const auto& [name, v] : s.ridges) r[name] = v ? nlohmann::json(*v) : nlohmann::json(nullptr);
    nlohmann::json score = {{"node", s.node}, {"total", s.total}, {"match", s.match}, {"ridges", r}, {"warnings", s.warnings}};
    if (s.view_rotation != 0) score["view_rotation"] = s.view_rotation;
    j["scores"].push_back(std::move(score));
  }
}

void BeliefToJson(const Belief& b, nlohmann::json* out) {
  nlohmann::json& j = *out;
  j["step"] = b.step;
  j["behaviour"] = BehaviourName(b.behaviour);
  j["current"] = b.current;
  j["previous"] = b.previous;
  j["look_ahead"] = b.look_ahead;
  j["most_likely"] = b.most_likely;
  j["sll_anchor"] = b.sll_anchor;
  j["sll_from_kidnap"] = b.sll_from_kidnap;
  j["keypoint_sum"] = b.keypoint_sum;
  j["inputs"] = b.inputs;
  j["candidates"] = nlohmann::json::array();
  for (const SllCandidate& c : b.candidates) {
    j["candidates"].push_back({{"candidate", c.candidate}, {"similarity", c.similarity}, {"heads", c.heads}, {"line", c.line}});
  }
  std::vector<int> pending;
  for (const PendingInput& p : b.accumulated) pending.push_back(p.step);
  j["accumulated_steps"] = pending;
  j["pending_closure"] = {{"chain", b.pending_closure.chain}, {"trail", b.pending_closure.trail}};
  j["closures_rejected"] = b.closures_rejected;
}

Belief BeliefFromJson(const nlohmann::json& j, const std::string& source) {
  Belief b;
  try {
    b.step = j.at("step").get<int>();
    const std::string behaviour = j.at("behaviour").get<std::string>();
    bool known = false;
    for (Behaviour x : {Behaviour::kLoopDetection, Behaviour::kPathFollowing, Behaviour::kAmbiguousPath,
                        Behaviour::kSequenceLocalization}) {
      if (behaviour == BehaviourName(x)) {
        b.behaviour = x;
        known = true;
      }
    }
    if (!known) throw common::InputError(source, "behaviour", behaviour, "unknown behaviour");
    b.current = j.at("current").get<int>();
    b.previous = j.at("previous").get<int>();
    b.look_ahead = j.at("look_ahead").get<std::vector<int>>();
    b.most_likely = j.at("most_likely").get<int>();
    b.sll_anchor = j.at("sll_anchor").get<int>();
    b.sll_from_kidnap = j.at("sll_from_kidnap").get<bool>();
    b.keypoint_sum = j.at("keypoint_sum").get<double>();
    b.inputs = j.at("inputs").get<int>();
    for (const nlohmann::json& c : j.at("candidates")) {
      b.candidates.push_back({c.at("candidate").get<int>(), c.at("similarity").get<double>(),
                              c.at("heads").get<std::vector<int>>(), c.at("line").get<std::vector<std::vector<int>>>()});
    }
    // Keys a state saved before temporal consistency lacks: nothing pending, none rejected.
    if (j.contains("pending_closure")) {
      b.pending_closure.chain = j["pending_closure"].at("chain").get<std::vector<int>>();
      b.pending_closure.trail = j["pending_closure"].at("trail").get<std::vector<int>>();
    }
    if (j.contains("closures_rejected")) b.closures_rejected = j["closures_rejected"].get<int>();
  } catch (const nlohmann::json::exception& e) {
    throw common::InputError(source, "state", "", std::string("corrupt SLAM state: ") + e.what());
  }
  return b;
}

void SlamState::ToJson(nlohmann::json* out) const {
  nlohmann::json& j = *out;
  BeliefToJson(belief, out);
  j["nodes"] = map.size();
  j["edges"] = nlohmann::json::array();
  for (const MapEdge& e : map.edges()) j["edges"].push_back({e.from, e.to, EdgeKindName(e.kind), e.step});
}

std::string SlamState::ToString() const {
  nlohmann::json j;
  ToJson(&j);
  return j.dump();
}

// ---- Similarity over fingerprints -------------------------------------------------------------
FingerprintSimilarity::FingerprintSimilarity(const Config& config) : config_(config) {}

std::vector<NodeScore> FingerprintSimilarity::Score(const SlamMap& map, const std::vector<int>& nodes,
                                                    const Fingerprint& input, int, const CompareContext& context) const {
  std::vector<NodeScore> out(nodes.size());
  // An error inside the parallel loop (e.g. a paged fingerprint that cannot be read back) is
  // rethrown after it, the first failing node's, whichever thread saw it first.
  std::vector<std::exception_ptr> errors(nodes.size());
  cv::parallel_for_(cv::Range(0, static_cast<int>(nodes.size())), [&](const cv::Range& range) {
    for (int i = range.start; i < range.end; ++i) {
      try {
        ScoreOne(map, nodes[i], input, context, &out[i]);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  });
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  return out;
}

void FingerprintSimilarity::ScoreOne(const SlamMap& map, int id, const Fingerprint& input,
                                     const CompareContext& context, NodeScore* score) const {
  const MapNode& node = map.node(id);
  // The best over the node's fingerprint set (§6.2.1); a plain node has one.
  std::optional<CompareReport> best;
  for (const Fingerprint& fp : node.fingerprints) {
    CompareReport r = Compare(config_, input, fp, context);
    if (!best || r.total > best->total) best = std::move(r);
  }
  NodeScore& s = *score;
  s.node = id;
  s.total = best->total;
  s.match = best->match;
  for (const RidgeReport& rr : best->ridges) {
    s.ridges.emplace_back(rr.outcome.name,
                          rr.outcome.included ? std::optional<double>(rr.outcome.similarity) : std::nullopt);
  }
  for (Warning w : best->warnings) s.warnings.push_back(WarningKey(w));
  s.view_rotation = RotationOf(best->view_order);
}

// ---- The state machine ------------------------------------------------------------------------
namespace {

// One step's working data: the scores computed so far (each node scored at most once).
class StepContext {
 public:
  StepContext(const SlamOptions& o, const NodeSimilarity& sim, SlamState* s, const Fingerprint& input,
              const CompareContext& cc, Event* ev, CandidateIndex* index)
      : options(o), similarity(sim), state(s), index_(index), input_(input), compare_(cc), event(ev) {}

  // Scores of `nodes` (sorted, unique), computing only those not scored yet this step.
  std::vector<NodeScore> Scores(const std::vector<int>& nodes) {
    std::vector<int> todo;
    for (int n : nodes) {
      if (!scored_.count(n)) todo.push_back(n);
    }
    // Scores the recall measurement computed already are taken from there (the same scores).
    std::vector<int> compute;
    for (int n : todo) {
      const auto it = measured_.find(n);
      if (it != measured_.end()) {
        scored_[n] = it->second;
      } else {
        compute.push_back(n);
      }
    }
    if (!compute.empty()) {
      const std::vector<NodeScore> fresh = similarity.Score(state->map, compute, input_, state->belief.step, compare_);
      for (const NodeScore& s : fresh) scored_[s.node] = s;
    }
    event->compared += static_cast<int>(todo.size());
    std::vector<NodeScore> out;
    for (int n : nodes) out.push_back(scored_.at(n));
    return out;
  }
  // The matches among `nodes`, best first (ties by node id).
  std::vector<NodeScore> Matches(const std::vector<int>& nodes) {
    std::vector<NodeScore> m;
    for (const NodeScore& s : Scores(nodes)) {
      if (s.match) m.push_back(s);
    }
    SortBest(&m);
    return m;
  }
  static void SortBest(std::vector<NodeScore>* v) {
    std::stable_sort(v->begin(), v->end(), [](const NodeScore& a, const NodeScore& b) {
      return a.total != b.total ? a.total > b.total : a.node < b.node;
    });
  }
  // Every score computed this step, best first: all matches plus the top_k.
  void Record() {
    std::vector<NodeScore> all;
    for (const auto& [n, s] : scored_) all.push_back(s);
    SortBest(&all);
    std::set<std::string> warnings;
    for (size_t i = 0; i < all.size(); ++i) {
      if (all[i].match) warnings.insert(all[i].warnings.begin(), all[i].warnings.end());
      if (static_cast<int>(i) < options.top_k || all[i].match) event->scores.push_back(all[i]);
    }
    event->warnings.assign(warnings.begin(), warnings.end());
  }
  std::vector<int> AllNodes() const {
    std::vector<int> v(state->map.size());
    for (int i = 0; i < state->map.size(); ++i) v[i] = i;
    return v;
  }
  // The nodes a whole-map search compares: every node (exhaustive), or the candidate index's
  // top K and the current node's look-ahead set (index mode; recorded in the event, with the
  // exhaustive matches when measuring recall).
  std::vector<int> SearchNodes() {
    if (options.candidates == Candidates::kExhaustive) return AllNodes();
    std::set<int> nodes;
    const std::vector<RankedSource> ranked = index_->Rank(InputKeys());
    const std::vector<int> fused = FuseRanks(ranked, options.index.top_k, options.index.rrf_k);
    nodes.insert(fused.begin(), fused.end());
    std::set<int> look_ahead;
    if (state->belief.current >= 0) {
      for (int n : state->map.LookAhead(state->belief.current)) look_ahead.insert(n);
    }
    nodes.insert(look_ahead.begin(), look_ahead.end());
    IndexSearch search;
    search.candidates = static_cast<int>(nodes.size());
    if (options.index.measure_recall) {
      // Every node scored (kept apart: the event records what the decisions used).
      std::vector<int> rest;
      for (int n = 0; n < state->map.size(); ++n) {
        if (!scored_.count(n) && !measured_.count(n)) rest.push_back(n);
      }
      if (!rest.empty()) {
        for (NodeScore& s : similarity.Score(state->map, rest, input_, state->belief.step, compare_)) {
          measured_[s.node] = std::move(s);
        }
      }
      search.measured = true;
      const std::vector<int> all = FuseRanks(ranked, state->map.size(), options.index.rrf_k);
      for (int n = 0; n < state->map.size(); ++n) {
        const auto it = scored_.find(n);
        const NodeScore& s = it != scored_.end() ? it->second : measured_.at(n);
        if (!s.match) continue;
        search.exhaustive.push_back(n);
        if (!nodes.count(n)) search.missed.push_back(n);
        const auto r = std::find(all.begin(), all.end(), n);
        search.ranks.push_back(look_ahead.count(n) ? 0 : r == all.end() ? -1 : static_cast<int>(r - all.begin()) + 1);
      }
    }
    event->index_searches.push_back(std::move(search));
    return {nodes.begin(), nodes.end()};
  }
  // The input's index keys, computed once.
  const NodeKeys& InputKeys() {
    if (!input_keys_) input_keys_ = index_->KeysOf(input_);
    return *input_keys_;
  }

  // Map edits, suppressed in localize-only mode, recorded in the event.
  int NewNode(const Fingerprint& fp, int step, const std::string& thumb) {
    const int id = state->map.AddNode(fp, step, thumb);
    event->created.push_back(id);
    // The candidate index follows the map (the input's keys reused when it is the input).
    if (index_) index_->Add(id, &fp == &input_ ? InputKeys() : index_->KeysOf(fp));
    return id;
  }
  void EdgeOnce(int from, int to, EdgeKind kind) {
    if (options.localize_only || from < 0 || to < 0 || state->map.HasEdge(from, to)) return;
    state->map.AddEdge(from, to, kind, state->belief.step);
    event->edges.push_back({from, to, kind, state->belief.step});
  }
  // The input matched `node`: record the visit (and keep its fingerprint with sets on).
  void Absorb(int node, int step, const Fingerprint& fp) {
    if (options.localize_only) return;
    state->map.MarkAbsorbed(node, step);
    if (options.fingerprint_sets) state->map.AddToSet(node, fp, step, options.max_set_size);
  }
  void MoveTo(int node) {
    Belief& b = state->belief;
    if (b.current != node) b.previous = b.current;
    b.current = node;
  }

  const SlamOptions& options;
  const NodeSimilarity& similarity;
  SlamState* state;

 private:
  CandidateIndex* index_;  // not owned; null in exhaustive mode
  const Fingerprint& input_;
  const CompareContext& compare_;
  std::map<int, NodeScore> scored_;
  std::map<int, NodeScore> measured_;  // measure_recall: the scores only the recall needed
  std::optional<NodeKeys> input_keys_;

 public:
  Event* event;
};

std::vector<int> Union(const SlamMap& map, const std::vector<int>& heads) {
  std::set<int> u;
  for (int h : heads) {
    for (int n : map.LookAhead(h)) u.insert(n);
  }
  return {u.begin(), u.end()};
}

std::vector<int> NodesOf(const std::vector<NodeScore>& scores) {
  std::vector<int> v;
  for (const NodeScore& s : scores) v.push_back(s.node);
  return v;
}

void ClearSll(Belief* b) {
  b->candidates.clear();
  b->accumulated.clear();
  b->sll_anchor = -1;
  b->sll_from_kidnap = false;
}

// A new node for the input linked to `from` (or, localizing, no node at all).
void NewNodeFrom(StepContext& c, int from, const Fingerprint& input, const std::string& thumb, Decision decision) {
  Belief& b = c.state->belief;
  Event& e = *c.event;
  if (c.options.localize_only) {
    e.decision = Decision::kUnknownPlace;
    b.previous = b.current;
    b.current = -1;
  } else {
    const int id = c.NewNode(input, b.step, thumb);
    c.EdgeOnce(from, id, EdgeKind::kTravel);
    c.MoveTo(id);
    e.decision = decision;
    e.node = id;
  }
  b.behaviour = Behaviour::kLoopDetection;
}

// Starts SLL over several matches (§5.2.4).
void StartSll(StepContext& c, const std::vector<NodeScore>& matches, const Fingerprint& input, const std::string& thumb,
              bool from_kidnap) {
  Belief& b = c.state->belief;
  b.behaviour = Behaviour::kSequenceLocalization;
  b.sll_anchor = b.current;
  b.sll_from_kidnap = from_kidnap;
  b.candidates.clear();
  for (const NodeScore& m : matches) b.candidates.push_back({m.node, m.total, {m.node}, {{m.node}}});
  b.accumulated = {{b.step, input, thumb}};
  c.event->decision = Decision::kSllStarted;
  c.event->candidates = NodesOf(matches);
}

// Temporal consistency (SlamOptions::closure_consistency_steps): a single loop-closure
// candidate starts a pending closure. The input is mapped as if nothing had matched: a new
// node linked to currentActiveLocation (the trail). Each later loop-detection step takes its
// best match among the look-ahead set of the chain's last candidate, the trail aside (those
// nodes are the pending inputs themselves): one extends the chain and is mapped as a new node
// again, until the chain holds k candidates; then the loop closes at the last one (a loop
// edge from currentActiveLocation, the last trail node, and path following there) and the
// trail stays as mapped. No agreeing match rejects the closure (counted), and the step is
// decided as the thesis would, from every match.
bool ConsistencyOn(const SlamOptions& o) { return o.closure_consistency_steps > 1; }

void PendStep(StepContext& c, int candidate, const Fingerprint& input, const std::string& thumb) {
  Belief& b = c.state->belief;
  NewNodeFrom(c, b.current, input, thumb, Decision::kClosurePending);
  c.event->decision = Decision::kClosurePending;
  b.pending_closure.chain.push_back(candidate);
  if (c.event->node >= 0 && !c.options.localize_only) b.pending_closure.trail.push_back(c.event->node);
  c.event->candidates = b.pending_closure.chain;
}

// A loop closure at node m (§5.2.2, one match): a loop edge from currentActiveLocation, the
// input absorbed by m, and path following from there.
void CloseLoopAt(StepContext& c, int m, const Fingerprint& input) {
  Belief& b = c.state->belief;
  c.EdgeOnce(b.current, m, EdgeKind::kLoopClosure);
  c.Absorb(m, b.step, input);
  c.MoveTo(m);
  c.event->decision = Decision::kLoopClosed;
  c.event->node = m;
  b.behaviour = Behaviour::kPathFollowing;
}

// True when the step continued (or confirmed) the pending closure; false when it rejected it.
bool ContinuePendingClosure(StepContext& c, const std::vector<NodeScore>& matches, const Fingerprint& input,
                            const std::string& thumb) {
  Belief& b = c.state->belief;
  Event& e = *c.event;
  PendingClosure& p = b.pending_closure;
  const std::vector<int> near = c.state->map.LookAhead(p.chain.back());
  const NodeScore* agreeing = nullptr;  // matches are best first
  for (const NodeScore& m : matches) {
    const bool in_trail = std::find(p.trail.begin(), p.trail.end(), m.node) != p.trail.end();
    if (!in_trail && std::binary_search(near.begin(), near.end(), m.node)) {
      agreeing = &m;
      break;
    }
  }
  if (!agreeing) {
    b.closures_rejected += 1;
    e.rejected_closure = p.chain;
    p = PendingClosure{};
    return false;
  }
  if (static_cast<int>(p.chain.size()) + 1 < c.options.closure_consistency_steps) {
    PendStep(c, agreeing->node, input, thumb);
    return true;
  }
  // Confirmed: close the loop at the last candidate and follow the path from there.
  e.candidates = p.chain;
  e.candidates.push_back(agreeing->node);
  p = PendingClosure{};
  CloseLoopAt(c, agreeing->node, input);
  return true;
}

// Loop detection check (§5.2.2): compare against every node.
void LoopDetection(StepContext& c, const Fingerprint& input, const std::string& thumb) {
  Belief& b = c.state->belief;
  Event& e = *c.event;
  const std::vector<NodeScore> matches = c.Matches(c.SearchNodes());
  if (ConsistencyOn(c.options) && !b.pending_closure.chain.empty() && ContinuePendingClosure(c, matches, input, thumb)) {
    return;
  }
  if (matches.empty()) {
    NewNodeFrom(c, b.current, input, thumb, Decision::kNewNode);
  } else if (matches.front().node == b.current) {
    // Special case: most like the location we just left — a self-loop, then follow the path.
    c.EdgeOnce(b.current, b.current, EdgeKind::kSelfLoop);
    c.Absorb(b.current, b.step, input);
    e.decision = Decision::kSelfLoop;
    e.node = b.current;
    e.candidates = NodesOf(matches);
    b.behaviour = Behaviour::kPathFollowing;
  } else if (matches.size() == 1 && ConsistencyOn(c.options)) {
    // One match, to be confirmed by the next steps.
    PendStep(c, matches.front().node, input, thumb);
  } else if (matches.size() == 1) {
    // One match: close the loop there and follow the path.
    CloseLoopAt(c, matches.front().node, input);
  } else {
    StartSll(c, matches, input, thumb, false);
  }
}

// Navigating a topological path (§5.2.3), plain or ambiguous.
void FollowPath(StepContext& c, const Fingerprint& input, const std::string& thumb) {
  Belief& b = c.state->belief;
  Event& e = *c.event;
  const bool ambiguous = b.behaviour == Behaviour::kAmbiguousPath;
  const std::vector<int> look_ahead = ambiguous ? b.look_ahead : c.state->map.LookAhead(b.current);
  const std::vector<NodeScore> matches = c.Matches(look_ahead);
  if (matches.size() == 1) {
    const int m = matches.front().node;
    c.Absorb(m, b.step, input);
    c.MoveTo(m);
    e.decision = Decision::kPathFollowed;
    e.node = m;
    b.behaviour = Behaviour::kPathFollowing;
    b.look_ahead.clear();
    b.most_likely = -1;
    return;
  }
  if (matches.size() > 1) {
    // Ambiguous path: the union of the matches' look-ahead sets; the best is "most likely".
    std::vector<int> heads = NodesOf(matches);
    b.look_ahead = Union(c.state->map, heads);
    b.most_likely = matches.front().node;
    c.Absorb(b.most_likely, b.step, input);
    c.MoveTo(b.most_likely);
    e.decision = Decision::kAmbiguousPath;
    e.node = b.most_likely;
    e.candidates = heads;
    b.behaviour = Behaviour::kAmbiguousPath;
    return;
  }
  // Nothing in the look-ahead set: kidnapped, or stepped off the path.
  const int attach = ambiguous ? b.most_likely : b.current;
  b.look_ahead.clear();
  b.most_likely = -1;
  if (c.options.kidnap_search) {
    const std::vector<NodeScore> found = c.Matches(c.SearchNodes());
    if (found.size() == 1) {
      // Relocalized: the robot is at a mapped place reached by no known edge.
      c.Absorb(found.front().node, b.step, input);
      c.MoveTo(found.front().node);
      e.decision = Decision::kRelocalized;
      e.node = found.front().node;
      b.behaviour = Behaviour::kPathFollowing;
      return;
    }
    if (found.size() > 1) {
      b.current = attach;
      StartSll(c, found, input, thumb, true);
      return;
    }
  }
  NewNodeFrom(c, attach, input, thumb, Decision::kSteppedOffPath);
}

// The nodes each accumulated input matched along a candidate's line: the first input the
// candidate itself, later ones their step's best head.
void AbsorbLine(StepContext& c, const SllCandidate& cand) {
  const Belief& b = c.state->belief;
  for (size_t k = 0; k < b.accumulated.size() && k < cand.line.size(); ++k) {
    c.Absorb(cand.line[k].front(), b.accumulated[k].step, b.accumulated[k].fingerprint);
  }
}

// Ends SLL as a false alarm: the accumulated inputs become a chain on the anchor (§5.2.4, 2).
void FalseAlarm(StepContext& c, Decision decision) {
  Belief& b = c.state->belief;
  Event& e = *c.event;
  e.decision = decision;
  if (c.options.localize_only) {
    b.current = -1;
  } else {
    int prev = b.sll_anchor;
    for (const PendingInput& p : b.accumulated) {
      const int id = c.NewNode(p.fingerprint, p.step, p.thumbnail);
      c.EdgeOnce(prev, id, EdgeKind::kTravel);
      c.MoveTo(id);
      prev = id;
    }
    e.node = prev;
  }
  ClearSll(&b);
  b.behaviour = Behaviour::kLoopDetection;
}

// Sequence landmark localization (§5.2.4): keep the candidates whose lines match.
void Sequence(StepContext& c, const Fingerprint& input, const std::string& thumb) {
  Belief& b = c.state->belief;
  Event& e = *c.event;
  b.accumulated.push_back({b.step, input, thumb});
  // Score the union of every line's look-ahead once, then test each candidate.
  std::vector<std::vector<int>> look(b.candidates.size());
  std::set<int> all;
  for (size_t i = 0; i < b.candidates.size(); ++i) {
    look[i] = Union(c.state->map, b.candidates[i].heads);
    all.insert(look[i].begin(), look[i].end());
  }
  c.Scores({all.begin(), all.end()});
  std::vector<SllCandidate> survivors;
  for (size_t i = 0; i < b.candidates.size(); ++i) {
    const std::vector<NodeScore> m = c.Matches(look[i]);
    if (m.empty()) continue;
    SllCandidate cand = b.candidates[i];
    cand.heads = NodesOf(m);
    cand.line.push_back(cand.heads);
    survivors.push_back(std::move(cand));
  }
  b.candidates = survivors;
  e.candidates.clear();
  for (const SllCandidate& s : survivors) e.candidates.push_back(s.candidate);

  // Decision point 2: none left, a false alarm.
  if (survivors.empty()) {
    FalseAlarm(c, Decision::kSllEliminated);
    return;
  }
  // Decision point 1: one left, it closes the loop; path following from its line's head.
  // Decision point 3: several left but all lines agree on one present node: move there and
  // close the loop at the most likely candidate (highest similarity when SLL started).
  std::set<int> present;
  for (const SllCandidate& s : survivors) present.insert(s.heads.begin(), s.heads.end());
  const bool consensus = survivors.size() > 1 && present.size() == 1;
  if (survivors.size() == 1 || consensus) {
    const SllCandidate* closer = &survivors.front();
    for (const SllCandidate& s : survivors) {
      if (s.similarity > closer->similarity) closer = &s;
    }
    if (!b.sll_from_kidnap) c.EdgeOnce(b.sll_anchor, closer->candidate, EdgeKind::kLoopClosure);
    AbsorbLine(c, *closer);
    const int here = closer->heads.front();
    b.current = b.sll_anchor;
    c.MoveTo(here);
    e.decision = consensus ? Decision::kSllConsensus : (b.sll_from_kidnap ? Decision::kRelocalized : Decision::kSllResolved);
    e.node = here;
    ClearSll(&b);
    b.behaviour = Behaviour::kPathFollowing;
    return;
  }
  // No decision yet: go on, unless SLL has run too long.
  if (c.options.max_sll_steps > 0 && static_cast<int>(b.accumulated.size()) > c.options.max_sll_steps) {
    FalseAlarm(c, Decision::kSllTimedOut);
    return;
  }
  e.decision = Decision::kSllContinued;
}

}  // namespace

CompareContext CompareContextOf(const SlamState& state) {
  CompareContext cc;
  if (state.belief.inputs > 0) cc.average_keypoint_count = state.belief.keypoint_sum / state.belief.inputs;
  cc.word_frequencies = &state.map.word_frequencies();
  return cc;
}

std::unique_ptr<CandidateIndex> BuildCandidateIndex(const SlamOptions& options, const SlamMap& map,
                                                    const std::map<int, std::string>& bow_records,
                                                    const std::string& source) {
  auto index = std::make_unique<CandidateIndex>(options.index);
  std::vector<const Fingerprint*> creating;
  for (const MapNode& n : map.nodes()) creating.push_back(&n.fingerprints.front());
  index->Rebuild(creating, bow_records, source);
  return index;
}

Event Step(const SlamOptions& options, const NodeSimilarity& similarity, SlamState* state, Fingerprint input,
           std::string thumbnail, CandidateIndex* index) {
  if (options.candidates == Candidates::kIndex && !index) {
    throw std::invalid_argument("slam::Step: slam.candidates is index but no candidate index was given");
  }
  if (options.candidates == Candidates::kExhaustive) index = nullptr;
  if (index && index->size() != state->map.size()) {
    throw std::invalid_argument("slam::Step: the candidate index does not hold the map's nodes");
  }
  Belief& b = state->belief;
  Event e;
  b.step += 1;
  e.step = b.step;
  e.before = b.behaviour;

  // Running average keypoint count of the inputs before this one (§4.1.1), the map's words.
  const CompareContext cc = CompareContextOf(*state);

  StepContext c(options, similarity, state, input, cc, &e, index);
  if (state->map.empty()) {
    // The first location: the first node of the map (§5.2.1).
    if (options.localize_only) {
      e.decision = Decision::kUnknownPlace;
    } else {
      const int id = c.NewNode(input, b.step, thumbnail);
      c.MoveTo(id);
      e.decision = Decision::kFirstNode;
      e.node = id;
    }
    b.behaviour = Behaviour::kLoopDetection;
  } else if (b.behaviour == Behaviour::kSequenceLocalization) {
    Sequence(c, input, thumbnail);
  } else if (b.current < 0 || b.behaviour == Behaviour::kLoopDetection) {
    LoopDetection(c, input, thumbnail);
  } else {
    FollowPath(c, input, thumbnail);
  }
  c.Record();
  b.keypoint_sum += input.Count("keypoint");
  b.inputs += 1;
  e.after = b.behaviour;
  return e;
}

}  // namespace splintr::slam
