#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "scripted.h"
#include "common/errors.h"
#include "splintr/slam/engine.h"

namespace splintr::slam {
namespace {

using testing::RunTo;
using testing::Scripted;

bool Has(const SlamMap& m, int from, int to, EdgeKind kind) {
  for (const MapEdge& e : m.edges()) {
    if (e.from == from && e.to == to && e.kind == kind) return true;
  }
  return false;
}

TEST_CASE("Loop detection without matches maps a chain of new nodes") {
  Scripted s;
  SlamState st;
  const auto events = RunTo(4, SlamOptions{}, s, &st);
  CHECK(events[0].decision == Decision::kFirstNode);
  for (int i = 1; i <= 4; ++i) {
    CHECK(events[i].decision == Decision::kNewNode);
    CHECK(Has(st.map, i - 1, i, EdgeKind::kTravel));
    CHECK(events[i].compared == i);  // every node is compared (5.2.2)
  }
  CHECK(st.belief.current == 4);
  CHECK(st.belief.previous == 3);
  CHECK(st.belief.behaviour == Behaviour::kLoopDetection);
}

TEST_CASE("Fig. 5.1: input 61 matches node 3, the loop closes, path following starts") {
  Scripted s;
  s.Set(61, 3, 0.9);
  s.Set(62, 4, 0.85);
  SlamState st;
  RunTo(60, SlamOptions{}, s, &st);
  REQUIRE(st.map.size() == 61);
  const Event e = Step(SlamOptions{}, s, &st, Fingerprint{});
  CHECK(e.decision == Decision::kLoopClosed);
  CHECK(e.node == 3);
  CHECK(st.map.size() == 61);  // node 61 is not saved
  CHECK(Has(st.map, 60, 3, EdgeKind::kLoopClosure));
  CHECK(st.belief.current == 3);
  CHECK(st.belief.previous == 60);
  CHECK(st.belief.behaviour == Behaviour::kPathFollowing);
  CHECK(st.map.node(3).absorbed_steps == std::vector<int>{61});
  // Path following: the look-ahead set of node 3 is {2, 3, 4, 60} (Fig. 5.2), 4 matches.
  CHECK(st.map.LookAhead(3) == std::vector<int>{2, 3, 4, 60});
  const Event f = Step(SlamOptions{}, s, &st, Fingerprint{});
  CHECK(f.decision == Decision::kPathFollowed);
  CHECK(f.node == 4);
  CHECK(f.compared == 4);  // only the look-ahead set
}

TEST_CASE("Self-loop special case: the best of several matches is currentActiveLocation") {
  Scripted s;
  s.Set(6, 5, 0.9);
  s.Set(6, 2, 0.8);
  SlamState st;
  RunTo(5, SlamOptions{}, s, &st);
  const Event e = Step(SlamOptions{}, s, &st, Fingerprint{});
  CHECK(e.decision == Decision::kSelfLoop);
  CHECK(Has(st.map, 5, 5, EdgeKind::kSelfLoop));
  CHECK(st.belief.behaviour == Behaviour::kPathFollowing);
  CHECK(st.belief.candidates.empty());  // precedence over SLL
  CHECK(st.map.size() == 6);
}

TEST_CASE("Fig. 5.3: 19 and 20 look like 16 and 17, 21 matches neither line, the inputs go onto 18") {
  Scripted s;
  s.Set(19, 16, 0.8);
  s.Set(19, 17, 0.75);
  s.Set(20, 17, 0.8);
  s.Set(20, 18, 0.72);
  SlamState st;
  RunTo(18, SlamOptions{}, s, &st);
  const Event e19 = Step(SlamOptions{}, s, &st, Fingerprint{});
  CHECK(e19.decision == Decision::kSllStarted);
  CHECK(e19.candidates == std::vector<int>{16, 17});
  CHECK(st.belief.sll_anchor == 18);
  CHECK(st.belief.behaviour == Behaviour::kSequenceLocalization);
  const Event e20 = Step(SlamOptions{}, s, &st, Fingerprint{});
  CHECK(e20.decision == Decision::kSllContinued);
  CHECK(st.belief.candidates.size() == 2);
  CHECK(st.map.size() == 19);
  const Event e21 = Step(SlamOptions{}, s, &st, Fingerprint{});
  CHECK(e21.decision == Decision::kSllEliminated);
  CHECK(e21.created == std::vector<int>{19, 20, 21});
  CHECK(Has(st.map, 18, 19, EdgeKind::kTravel));
  CHECK(Has(st.map, 19, 20, EdgeKind::kTravel));
  CHECK(Has(st.map, 20, 21, EdgeKind::kTravel));
  CHECK(st.map.node(19).created_step == 19);
  CHECK(st.map.node(21).created_step == 21);
  CHECK(st.belief.current == 21);
  CHECK(st.belief.behaviour == Behaviour::kLoopDetection);
  CHECK(st.belief.accumulated.empty());
}

TEST_CASE("SLL resolves to the one candidate whose line keeps matching") {
  Scripted s;
  s.Set(11, 3, 0.8);
  s.Set(11, 7, 0.85);
  s.Set(12, 4, 0.8);  // in 3's line {2,3,4}, not in 7's {6,7,8}
  SlamState st;
  RunTo(11, SlamOptions{}, s, &st);
  const Event e = Step(SlamOptions{}, s, &st, Fingerprint{});
  CHECK(e.decision == Decision::kSllResolved);
  CHECK(Has(st.map, 10, 3, EdgeKind::kLoopClosure));
  CHECK_FALSE(Has(st.map, 10, 7, EdgeKind::kLoopClosure));
  CHECK(st.belief.current == 4);
  CHECK(st.belief.behaviour == Behaviour::kPathFollowing);
  CHECK(st.map.node(3).absorbed_steps == std::vector<int>{11});
  CHECK(st.map.node(4).absorbed_steps == std::vector<int>{12});
  CHECK(st.map.size() == 11);
}

TEST_CASE("SLL consensus: candidates agree on the present node; the loop closes at the most likely") {
  Scripted s;
  s.Set(11, 3, 0.8);
  s.Set(11, 5, 0.9);
  s.Set(12, 4, 0.8);  // 4 is in both lines: {2,3,4} and {4,5,6}
  SlamState st;
  RunTo(11, SlamOptions{}, s, &st);
  const Event e = Step(SlamOptions{}, s, &st, Fingerprint{});
  CHECK(e.decision == Decision::kSllConsensus);
  CHECK(st.belief.current == 4);
  CHECK(Has(st.map, 10, 5, EdgeKind::kLoopClosure));
  CHECK_FALSE(Has(st.map, 10, 3, EdgeKind::kLoopClosure));
}

TEST_CASE("SLL that never decides ends as a false alarm after max_sll_steps") {
  Scripted s;
  s.Set(11, 2, 0.8);
  s.Set(11, 8, 0.8);
  for (int step = 12; step <= 20; ++step) {
    s.Set(step, 2, 0.8);
    s.Set(step, 8, 0.8);
  }
  SlamOptions o;
  o.max_sll_steps = 3;
  SlamState st;
  const auto events = RunTo(14, o, s, &st);
  CHECK(events[11].decision == Decision::kSllStarted);
  CHECK(events[12].decision == Decision::kSllContinued);
  CHECK(events[13].decision == Decision::kSllContinued);
  CHECK(events[14].decision == Decision::kSllTimedOut);
  CHECK(events[14].created == std::vector<int>{11, 12, 13, 14});
}

TEST_CASE("Ambiguous path: union look-ahead, most likely kept, then resolved") {
  Scripted s;
  s.Set(11, 5, 0.9);
  s.Set(12, 4, 0.8);
  s.Set(12, 6, 0.9);
  s.Set(13, 7, 0.8);
  SlamState st;
  RunTo(11, SlamOptions{}, s, &st);
  REQUIRE(st.belief.current == 5);
  const Event e = Step(SlamOptions{}, s, &st, Fingerprint{});
  CHECK(e.decision == Decision::kAmbiguousPath);
  CHECK(e.candidates == std::vector<int>{6, 4});
  CHECK(st.belief.most_likely == 6);
  CHECK(st.belief.look_ahead == std::vector<int>{3, 4, 5, 6, 7});
  const Event f = Step(SlamOptions{}, s, &st, Fingerprint{});
  CHECK(f.decision == Decision::kPathFollowed);
  CHECK(f.node == 7);
  CHECK(st.belief.behaviour == Behaviour::kPathFollowing);
}

TEST_CASE("Stepping off an ambiguous path links the new node to the most likely node") {
  Scripted s;
  s.Set(11, 5, 0.9);
  s.Set(12, 4, 0.8);
  s.Set(12, 6, 0.9);
  SlamState st;
  RunTo(12, SlamOptions{}, s, &st);
  const Event e = Step(SlamOptions{}, s, &st, Fingerprint{});
  CHECK(e.decision == Decision::kSteppedOffPath);
  CHECK(e.node == 11);
  CHECK(Has(st.map, 6, 11, EdgeKind::kTravel));
  CHECK(st.belief.behaviour == Behaviour::kLoopDetection);
}

TEST_CASE("Kidnapped robot: relocalized with the search on, a new node with it off") {
  Scripted s;
  s.Set(11, 5, 0.9);  // on the path at 5
  s.Set(12, 9, 0.9);  // then suddenly looks like 9, outside 5's look-ahead {4, 5, 6, 10}
  SlamState on, off;
  RunTo(12, SlamOptions{}, s, &on);
  CHECK(on.belief.current == 9);
  CHECK(on.map.size() == 11);
  CHECK_FALSE(on.map.HasEdge(5, 9));  // no edge for a teleport
  SlamOptions no_kidnap;
  no_kidnap.kidnap_search = false;
  const auto events = RunTo(12, no_kidnap, s, &off);
  CHECK(events.back().decision == Decision::kSteppedOffPath);
  CHECK(off.map.size() == 12);
  CHECK(off.map.HasEdge(5, 11));
  // The search found it: the decision says so.
  SlamState again;
  CHECK(RunTo(12, SlamOptions{}, s, &again).back().decision == Decision::kRelocalized);
}

TEST_CASE("Kidnapped into an aliased place: SLL over the whole map, no loop edge") {
  Scripted s;
  s.Set(11, 5, 0.9);
  s.Set(12, 1, 0.8);
  s.Set(12, 8, 0.85);
  s.Set(13, 2, 0.8);  // 1's line
  SlamState st;
  const auto events = RunTo(13, SlamOptions{}, s, &st);
  CHECK(events[12].decision == Decision::kSllStarted);
  CHECK(events[13].decision == Decision::kRelocalized);
  CHECK(st.belief.current == 2);
  CHECK_FALSE(st.map.HasEdge(5, 1));
}

TEST_CASE("Fingerprint sets keep each matched visit's fingerprint") {
  Scripted s;
  s.Set(6, 2, 0.9);
  SlamOptions o;
  o.fingerprint_sets = true;
  SlamState st;
  RunTo(6, o, s, &st);
  CHECK(st.map.node(2).fingerprints.size() == 2);
  CHECK(st.map.node(2).fingerprint_steps == std::vector<int>{2, 6});
  SlamState plain;
  RunTo(6, SlamOptions{}, s, &plain);
  CHECK(plain.map.node(2).fingerprints.size() == 1);
}

TEST_CASE("Localize-only never changes the map") {
  Scripted s;
  s.Set(6, 2, 0.9);
  SlamState st;
  RunTo(4, SlamOptions{}, s, &st);
  const SlamMap before = st.map;
  SlamOptions o;
  o.localize_only = true;
  const auto events = RunTo(7, o, s, &st);
  CHECK(events[0].decision == Decision::kUnknownPlace);  // step 5 matches nothing
  CHECK(events[1].decision == Decision::kLoopClosed);    // step 6 finds node 2
  CHECK(events[1].node == 2);
  CHECK(events[2].decision == Decision::kUnknownPlace);  // step 7: lost again, nothing added
  CHECK(st.belief.current == -1);
  CHECK(st.map == before);
}

TEST_CASE("The state is one value: printable, round-trips through JSON, equal on replay") {
  Scripted s;
  s.Set(11, 3, 0.8);
  s.Set(11, 7, 0.85);
  SlamState a, b;
  RunTo(11, SlamOptions{}, s, &a);  // mid-SLL: candidates and an accumulated input
  RunTo(11, SlamOptions{}, s, &b);
  CHECK(a == b);
  nlohmann::json j;
  BeliefToJson(a.belief, &j);
  Belief back = BeliefFromJson(j, "test");
  back.accumulated = a.belief.accumulated;  // fingerprints travel separately
  CHECK(back == a.belief);
  CHECK(a.ToString().find("sequence_localization") != std::string::npos);
  b.belief.current = 0;
  CHECK_FALSE(a == b);
  CHECK_THROWS_AS(BeliefFromJson(nlohmann::json::parse("{\"step\": 1}"), "x"), common::InputError);
}

TEST_CASE("Events record every match and the top scores, best first") {
  Scripted s;
  for (int n = 0; n < 15; ++n) s.Set(15, n, 0.2 + 0.01 * n);
  s.Set(15, 4, 0.95);
  SlamState st;
  const auto events = RunTo(15, SlamOptions{}, s, &st);
  const Event& e = events.back();
  REQUIRE(e.scores.size() == 10);
  CHECK(e.scores[0].node == 4);
  CHECK(e.scores[0].match);
  for (size_t i = 1; i < e.scores.size(); ++i) CHECK(e.scores[i - 1].total >= e.scores[i].total);
  nlohmann::json j;
  e.ToJson(&j);
  CHECK(j["decision"] == "loop_closed");
  CHECK(j["before"] == "loop_detection");
  CHECK(j["after"] == "path_following");
  CHECK(j["scores"][0]["node"] == 4);
}

TEST_CASE("Temporal consistency: an isolated single-candidate closure is rejected and counted") {
  Scripted s;
  s.Set(21, 3, 0.9);  // one step looks like node 3, the next looks like nothing
  SlamOptions o;
  o.closure_consistency_steps = 3;
  SlamState st;
  RunTo(20, o, s, &st);
  const Event pend = Step(o, s, &st, Fingerprint{});
  CHECK(pend.decision == Decision::kClosurePending);
  CHECK(pend.node == 21);  // mapped as a new node meanwhile
  CHECK(Has(st.map, 20, 21, EdgeKind::kTravel));
  CHECK(st.belief.pending_closure.chain == std::vector<int>{3});
  CHECK(st.belief.behaviour == Behaviour::kLoopDetection);
  const Event next = Step(o, s, &st, Fingerprint{});
  CHECK(next.rejected_closure == std::vector<int>{3});
  CHECK(next.decision == Decision::kNewNode);
  CHECK(st.belief.closures_rejected == 1);
  CHECK(st.belief.pending_closure.chain.empty());
  for (const MapEdge& e : st.map.edges()) CHECK(e.kind != EdgeKind::kLoopClosure);
  nlohmann::json j;
  next.ToJson(&j);
  CHECK(j["rejected_closure"] == std::vector<int>{3});
  nlohmann::json b;
  BeliefToJson(st.belief, &b);
  CHECK(b["closures_rejected"] == 1);
  CHECK(BeliefFromJson(b, "state.json") == st.belief);
  // The thesis (off) closes the same loop at once.
  SlamState thesis;
  RunTo(20, SlamOptions{}, s, &thesis);
  CHECK(Step(SlamOptions{}, s, &thesis, Fingerprint{}).decision == Decision::kLoopClosed);
}

TEST_CASE("Temporal consistency: k consecutive steps along a chain of neighbours close the loop") {
  Scripted s;
  s.Set(21, 3, 0.9);
  s.Set(22, 4, 0.85);  // a neighbour of 3
  s.Set(23, 5, 0.8);   // a neighbour of 4: the third agreeing step
  s.Set(24, 6, 0.9);   // path following from 5
  SlamOptions o;
  o.closure_consistency_steps = 3;
  SlamState st;
  RunTo(20, o, s, &st);
  CHECK(Step(o, s, &st, Fingerprint{}).decision == Decision::kClosurePending);
  const Event second = Step(o, s, &st, Fingerprint{});
  CHECK(second.decision == Decision::kClosurePending);
  CHECK(st.belief.pending_closure.chain == std::vector<int>{3, 4});
  CHECK(st.belief.pending_closure.trail == std::vector<int>{21, 22});
  const Event closed = Step(o, s, &st, Fingerprint{});
  CHECK(closed.decision == Decision::kLoopClosed);
  CHECK(closed.node == 5);
  CHECK(closed.candidates == std::vector<int>{3, 4, 5});
  CHECK(Has(st.map, 22, 5, EdgeKind::kLoopClosure));
  CHECK(st.belief.current == 5);
  CHECK(st.belief.behaviour == Behaviour::kPathFollowing);
  CHECK(st.belief.closures_rejected == 0);
  CHECK(Step(o, s, &st, Fingerprint{}).decision == Decision::kPathFollowed);
}

TEST_CASE("Temporal consistency: a jump to a node off the chain rejects it and starts anew") {
  Scripted s;
  s.Set(21, 3, 0.9);
  s.Set(22, 12, 0.9);  // not a neighbour of 3
  SlamOptions o;
  o.closure_consistency_steps = 3;
  SlamState st;
  RunTo(21, o, s, &st);
  const Event e = Step(o, s, &st, Fingerprint{});
  CHECK(e.rejected_closure == std::vector<int>{3});
  CHECK(e.decision == Decision::kClosurePending);
  CHECK(st.belief.pending_closure.chain == std::vector<int>{12});
  CHECK(st.belief.closures_rejected == 1);
  CHECK(SlamOptions{.closure_consistency_steps = 101}.Validate().find("closure_consistency_steps") != std::string::npos);
}

}  // namespace
}  // namespace splintr::slam
