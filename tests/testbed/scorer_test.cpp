// The scorer's types through JSON (to_json / from_json) and its per-node verdicts.
#include <algorithm>
#include <set>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "../support/temp_dir.h"
#include "common/errors.h"
#include "testbed/scorer.h"

namespace testbed {
namespace {

using nlohmann::json;

// A Score with every member set to its own value.
Score Filled() {
  Score s;
  s.steps = 45, s.nodes = 22, s.edges = 33, s.matches = 18, s.correct = 5, s.precision = 5.0 / 18;
  s.revisits = 28, s.revisits_matched = 5, s.recall = 5.0 / 28;
  s.false_matches = {{7, 2, 3.25, 4.5, -1.0, 1.25, 0.5}, {9, 0, 2.0, 2.0, 0.0, 0.0, 0.0}};
  s.loop_closures = 7, s.loop_closures_correct = 1;
  s.false_loop_closures = {{11, 3, 6.5, 8.0, 1.0, 1.5, 1.0}};
  s.places_per_node = 1.8181818181818181, s.max_places_per_node = 5, s.nodes_per_place = 1.0;
  s.queries_with_revisit = 7;
  s.pr_curve = {{0.91, 1.0, 0.142857}, {0.8, 0.5, 0.285714}};
  s.pr_auc = 0.189, s.recall_at_100p = 0.142857;
  s.edges_scored = 28, s.edges_correct = 26, s.edge_precision = 26.0 / 28;
  s.wrong_edges = {{3, 4, 10, 20}, {4, 3, 20, 10}};
  s.adjacencies_driven = 40, s.adjacencies_mapped = 29, s.edge_recall = 29.0 / 40;
  s.kidnaps = {{12, true, 0, false, true}, {30, false, -1, true, false}};
  return s;
}

TEST_CASE("A Score's JSON has score.json's keys and reads back to the same Score") {
  const Score s = Filled();
  const json j = s;
  std::set<std::string> keys;
  for (auto it = j.begin(); it != j.end(); ++it) keys.insert(it.key());
  CHECK(keys == std::set<std::string>{
                    "adjacencies_driven", "adjacencies_mapped", "correct_matches", "corridors", "edge_precision", "edge_recall",
                    "edges", "edges_scored", "false_loop_closures", "false_matches", "image", "kidnaps", "loop_closures",
                    "loop_closures_correct", "matches", "max_places_per_node", "nodes", "nodes_per_place",
                    "places_per_node", "pr_auc", "pr_curve", "precision", "queries_with_revisit", "recall",
                    "recall_at_100p", "revisits", "revisits_matched", "steps", "wrong_edges"});
  CHECK(j["correct_matches"] == 5);
  CHECK(j["false_matches"][0] == json{{"step", 7}, {"node", 2}, {"distance_m", 3.25}, {"step_xy", {4.5, -1.0}},
                                      {"node_xy", {1.25, 0.5}}});
  CHECK(j["kidnaps"][1] == json{{"step", 30}, {"relocalized", false}, {"steps_to_relocalize", -1},
                                {"wrong_node_first", true}, {"onto_mapped", false}});
  // Back, member by member (edges_correct, not in score.json, follows from the wrong edges).
  const Score b = j.get<Score>();
  CHECK(json(b) == j);
  CHECK(b.correct == 5);
  CHECK(b.edges_correct == 26);
  CHECK(b.false_matches[0].node_y == 0.5);
  CHECK(b.kidnaps[0].relocalized);
  CHECK(b.Summary() == s.Summary());
}

TEST_CASE("A run's score.json reads and writes back byte for byte") {
  // The kidnapped scenario's score.json as the scorer wrote it (`splintr-sim run
  // scenarios/kidnapped.yaml`, with per-corridor scores, issue 12).
  const std::string text = splintr::testing::Slurp(std::string(SPLINTR_SOURCE_DIR) + "/tests/testbed/data/kidnapped_score.json");
  REQUIRE(!text.empty());
  const Score s = json::parse(text).get<Score>();
  CHECK(s.steps == 13);
  CHECK(json(s).dump(2) + "\n" == text);
}

TEST_CASE("A bad score.json names the field") {
  json j = Filled();
  auto field_of = [](const json& bad) {
    try {
      bad.get<Score>();
    } catch (const common::InputError& e) {
      return e.field();
    }
    return std::string("no error");
  };
  json missing = j;
  missing.erase("nodes");
  CHECK(field_of(missing) == "nodes");
  json fractional = j;
  fractional["nodes"] = 2.5;
  CHECK(field_of(fractional) == "nodes");
  json record = j;
  record["false_matches"][1].erase("step");
  CHECK(field_of(record) == "false_matches[1].step");
  json position = j;
  position["false_matches"][0]["node_xy"] = {1.0};
  CHECK(field_of(position) == "false_matches[0].node_xy");
  json list = j;
  list["kidnaps"] = "none";
  CHECK(field_of(list) == "kidnaps");
}

TEST_CASE("The scorer's per-node verdicts: creation place, places, every visit's distance") {
  splintr::slam::SlamState st;
  // Node 0 (step 0, x = 0) absorbs step 2 (x = 0.5, correct) and step 3 (x = 9, false);
  // node 1 (step 1) absorbs step 4, which has no ground truth.
  st.map.AddNode({}, 0);
  st.map.AddNode({}, 1);
  st.map.MarkAbsorbed(0, 2);
  st.map.MarkAbsorbed(0, 3);
  st.map.MarkAbsorbed(1, 4);
  const std::vector<StepTruth> truth = {
      {0, 0, 0.0, 0, 0, 10, false}, {1, 1, 1.0, 0, 0, 11, false}, {2, 2, 0.5, 0, 0, 10, false}, {3, 3, 9.0, 0, 0, 19, false}};
  std::vector<ScoredNode> nodes;
  const Score s = ScoreRun(st, truth, ScoreOptions{}, {}, {}, {}, &nodes);
  REQUIRE(nodes.size() == 2);
  CHECK(nodes[0].node == 0);
  CHECK(nodes[0].place == 10);
  CHECK(nodes[0].places == std::vector<int>{10, 19});
  REQUIRE(nodes[0].visits.size() == 2);
  CHECK(nodes[0].visits[0].correct);
  CHECK(nodes[0].visits[0].distance_m == 0.5);
  CHECK_FALSE(nodes[0].visits[1].correct);
  CHECK(nodes[0].visits[1].distance_m == 9.0);
  CHECK(nodes[0].visits[1].place == 19);
  CHECK(nodes[1].places == std::vector<int>{11});
  CHECK(nodes[1].visits.empty());
  // The Score is their sum.
  CHECK(s.matches == 2);
  CHECK(s.false_matches.size() == 1);
  CHECK(s.max_places_per_node == 2);
  // Through JSON and back.
  const json j = nodes;
  CHECK(j[0] == json{{"node", 0}, {"created_step", 0}, {"place", 10}, {"places", {10, 19}},
                     {"visits", {{{"step", 2}, {"place", 10}, {"distance_m", 0.5}, {"correct", true}},
                                 {{"step", 3}, {"place", 19}, {"distance_m", 9.0}, {"correct", false}}}}});
  CHECK(json(j.get<std::vector<ScoredNode>>()) == j);
}

TEST_CASE("Ground truth, retrievals and expectation results through JSON") {
  const StepTruth t{3, 4, 1.5, -2.25, 0.5, 17, true};
  const json jt = t;
  CHECK(jt == json{{"step", 3}, {"stop", 4}, {"x", 1.5}, {"y", -2.25}, {"yaw", 0.5}, {"place", 17}, {"kidnapped", true}, {"corridor", ""}});
  CHECK(json(jt.get<StepTruth>()) == jt);
  const Retrieval r{5, -1, -1.0};
  CHECK(json(r) == json{{"step", 5}, {"node", -1}, {"score", -1.0}});
  CHECK(json(json(r).get<Retrieval>()) == json(r));
  const ExpectationResult e{"min_edge_recall", 0.5, 0.725, true, "edge recall 0.725 >= 0.500: ok"};
  CHECK(json(json(e).get<ExpectationResult>()) == json(e));
  CHECK_THROWS_AS(json({{"step", 1}}).get<StepTruth>(), common::InputError);
}

}  // namespace
}  // namespace testbed

namespace testbed {
namespace {

TEST_CASE("Per-corridor scores: each corridor's nodes, loop closures and edges, and their expectations") {
  using splintr::slam::Decision;
  using splintr::slam::EdgeKind;
  splintr::slam::SlamState st;
  // Corridor "inner": node 0 (step 0, x = 0) absorbs step 3 (x = 0.2, correct).
  // Corridor "outer": node 1 (step 1, x = 20) absorbs steps 2 (x = 25) and 4 (x = 30): a coil
  // of three places, and step 4's closure onto node 1 is false (10 m away).
  st.map.AddNode({}, 0);
  st.map.AddNode({}, 1);
  st.map.MarkAbsorbed(0, 3);
  st.map.MarkAbsorbed(1, 2);
  st.map.MarkAbsorbed(1, 4);
  st.map.AddEdge(0, 1, EdgeKind::kTravel, 1);
  auto at = [](int step, double x, int place, const char* corridor) {
    StepTruth t{step, step, x, 0, 0, place, false};
    t.corridor = corridor;
    return t;
  };
  const std::vector<StepTruth> truth = {at(0, 0.0, 1, "inner"), at(1, 20.0, 20, "outer"), at(2, 25.0, 25, "outer"),
                                        at(3, 0.2, 1, "inner"), at(4, 30.0, 30, "outer")};
  std::vector<splintr::slam::Event> events(5);
  for (int k = 0; k < 5; ++k) events[k].step = k;
  events[3].decision = Decision::kLoopClosed;
  events[3].node = 0;
  events[4].decision = Decision::kLoopClosed;
  events[4].node = 1;
  const Score s = ScoreRun(st, truth, ScoreOptions{}, events, {{1, 20}});
  REQUIRE(s.corridors.size() == 2);
  const CorridorScore& inner = s.corridors[0];
  const CorridorScore& outer = s.corridors[1];
  CHECK(inner.corridor == "inner");
  CHECK(inner.steps == 2);
  CHECK(inner.nodes == 1);
  CHECK(inner.places_per_node == 1.0);
  CHECK(inner.loop_closures == 1);
  CHECK(inner.loop_closures_correct == 1);
  CHECK(inner.false_loop_closures == 0);
  CHECK(inner.edges_scored == 1);  // 0 -> 1 leaves an inner node; places 1 and 20 are neighbours
  CHECK(inner.edge_precision == 1.0);
  CHECK(outer.corridor == "outer");
  CHECK(outer.steps == 3);
  CHECK(outer.nodes == 1);
  CHECK(outer.places_per_node == 3.0);
  CHECK(outer.false_loop_closures == 1);
  CHECK(outer.edges_scored == 0);
  // The whole run counts both.
  CHECK(s.loop_closures == 2);
  CHECK(s.places_per_node == 2.0);
  // Through JSON and back.
  CHECK(json(json(s).get<Score>()) == json(s));

  Expectations x;
  x.corridors.push_back({.corridor = "inner", .max_places_per_node = 1.3, .max_false_loop_closures = 0});
  x.corridors.push_back({.corridor = "outer", .min_places_per_node = 2, .max_false_loop_closures = 0});
  x.corridors.push_back({.corridor = "connector", .max_places_per_node = 2});
  const std::vector<ExpectationResult> r = CheckExpectations(x, s);
  REQUIRE(r.size() == 5);
  CHECK(r[0].name == "corridors.inner.max_places_per_node");
  CHECK(r[0].passed);
  CHECK(r[1].passed);
  CHECK(r[2].name == "corridors.outer.min_places_per_node");
  CHECK(r[2].passed);
  CHECK_FALSE(r[3].passed);  // the outer hallway's false closure
  CHECK(r[3].text.find("[outer]") != std::string::npos);
  CHECK_FALSE(r[4].passed);  // never visited
  CHECK(r[4].text.find("connector") != std::string::npos);
}

}  // namespace
}  // namespace testbed

namespace testbed {
namespace {

TEST_CASE("The image-level protocol: each step's best older step, top-1 and the threshold sweep") {
  // Steps at x = 0, 10, 20, 0.5, 10.4, 30 (window 1: a step's query sees steps older than the
  // one before it). Step 3 (x = 0.5) matches step 0 (correct, 0.9); step 4 (x = 10.4) matches
  // step 0 (wrong, 0.8; step 1 was right); step 5 (x = 30) has no revisit and matches step 2
  // at 0.5 (wrong).
  std::vector<StepTruth> truth;
  for (double x : {0.0, 10.0, 20.0, 0.5, 10.4, 30.0}) truth.push_back({static_cast<int>(truth.size()), 0, x, 0, 0, 0, false});
  const std::vector<ImageRetrieval> r = {{0, -1, -1}, {1, -1, -1}, {2, 0, 0.3}, {3, 0, 0.9}, {4, 0, 0.8}, {5, 2, 0.5}};
  ScoreOptions o;
  o.exclude_recent_steps = 1;
  const ImageScore s = ScoreImageLevel(truth, o, r);
  CHECK(s.queries == 4);               // steps 2..5 had an old-enough step
  CHECK(s.queries_with_revisit == 2);  // steps 3 and 4
  CHECK(s.top1_correct == 0.5);        // step 3 right, step 4 wrong
  REQUIRE(s.pr_curve.size() == 4);     // thresholds 0.9, 0.8, 0.5, 0.3
  CHECK(s.pr_curve[0].precision == 1.0);
  CHECK(s.pr_curve[0].recall == 0.5);
  CHECK(s.recall_at_100p == 0.5);
  CHECK(s.pr_curve[1].precision == 0.5);
  // The whole Score carries it, and it round-trips through JSON.
  splintr::slam::SlamState st;
  const Score all = ScoreRun(st, truth, o, {}, {}, {}, nullptr, r);
  CHECK(all.image.top1_correct == 0.5);
  CHECK(json(json(all).get<Score>()) == json(all));
}

TEST_CASE("Kidnaps onto visited ground: the route's own earlier steps within tolerance, no map needed") {
  // Steps at x = 0, 5, 10, then kidnaps landing at 0.4 (passed at step 0), at 30 (never
  // passed) and at 31 (passed only at step 4, the kidnap before: that counts, it is earlier).
  std::vector<StepTruth> truth;
  for (double x : {0.0, 5.0, 10.0, 0.4, 30.0, 31.0}) truth.push_back({static_cast<int>(truth.size()), 0, x, 0, 0, 0, false});
  truth[3].kidnapped = truth[4].kidnapped = truth[5].kidnapped = true;
  ScoreOptions o;  // tolerance 1.5 m
  CHECK(KidnapsOntoVisitedGround(truth, o) == std::vector<int>{3, 5});
  o.tolerance_m = 0.3;  // 0.4 m and 1 m are now too far
  CHECK(KidnapsOntoVisitedGround(truth, o).empty());
  // Order of the lines does not matter: earlier means an earlier step.
  std::reverse(truth.begin(), truth.end());
  o.tolerance_m = 1.5;
  CHECK(KidnapsOntoVisitedGround(truth, o) == std::vector<int>{5, 3});
}

}  // namespace
}  // namespace testbed
