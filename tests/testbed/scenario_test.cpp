#include <catch2/catch.hpp>

#include "../support/temp_dir.h"
#include "splintr/errors.h"
#include "testbed/scenario.h"
#include "testbed/scorer.h"

namespace testbed {
namespace {

TEST_CASE("A scenario loads over defaults and dumps fully expanded") {
  splintr::testing::TempDir dir;
  const std::string path = dir.Write("s.yaml",
                                     "seed: 3\nworld: aliasing_corridor\nroute: r.yaml\nmax_stops: 5\n"
                                     "splintr:\n  compare: {threshold: 0.75}\n  slam: {kidnap_search: false}\n");
  const Scenario s = LoadScenario(path);
  CHECK(s.name == "s");
  CHECK(s.seed == 3);
  CHECK(s.route == dir / "r.yaml");
  CHECK(s.views == std::vector<std::string>{"left", "right"});
  CHECK(s.splintr.core.compare.threshold == 0.75);
  CHECK_FALSE(s.splintr.slam.kidnap_search);
  const std::string yaml = s.ToYaml();
  CHECK(yaml.find("max_stops: 5") != std::string::npos);
  CHECK(yaml.find("    threshold: 0.75") != std::string::npos);
  // The dump reloads to the same dump.
  const std::string again = dir.Write("again.yaml", yaml);
  CHECK(LoadScenario(again).ToYaml() == yaml);
}

TEST_CASE("Bad scenarios name the file, line and key") {
  splintr::testing::TempDir dir;
  CHECK_THROWS_WITH(LoadScenario(dir.Write("a.yaml", "route: r.yaml\nsede: 3\n")),
                    Catch::Contains("a.yaml:2") && Catch::Contains("sede") && Catch::Contains("unknown key"));
  CHECK_THROWS_WITH(LoadScenario(dir.Write("b.yaml", "route: r.yaml\nseed: many\n")),
                    Catch::Contains("b.yaml:2") && Catch::Contains("seed") && Catch::Contains("many"));
  CHECK_THROWS_WITH(LoadScenario(dir.Write("c.yaml", "route: r.yaml\nscore: {tolerance_m: -1}\n")),
                    Catch::Contains("c.yaml") && Catch::Contains("tolerance_m"));
  CHECK_THROWS_WITH(LoadScenario(dir.Write("d.yaml", "route: r.yaml\nviews: [up]\n")), Catch::Contains("up"));
  CHECK_THROWS_WITH(LoadScenario(dir.Write("e.yaml", "route: r.yaml\nsplintr: {slam: {top_k: 0}}\n")),
                    Catch::Contains("top_k"));
  CHECK_THROWS_WITH(LoadScenario(dir.Write("f.yaml", "world: boyd_floor1\n")), Catch::Contains("route"));
}

TEST_CASE("Scoring: absorbed visits are correct within the tolerance; aliasing is counted") {
  splintr::slam::SlamState st;
  // Node 0 created at step 0 (x = 0), node 1 at step 1 (x = 1); node 0 absorbs step 2 (x = 0.5,
  // correct) and step 3 (x = 9, a false match from another place).
  st.map.AddNode({}, 0);
  st.map.AddNode({}, 1);
  st.map.AddEdge(0, 1, splintr::slam::EdgeKind::kTravel, 1);
  st.map.MarkAbsorbed(0, 2);
  st.map.MarkAbsorbed(0, 3);
  const std::vector<StepTruth> truth = {
      {0, 0, 0.0, 0, 0, 10, false}, {1, 1, 1.0, 0, 0, 11, false}, {2, 2, 0.5, 0, 0, 10, false}, {3, 3, 9.0, 0, 0, 19, false}};
  const Score s = ScoreRun(st, truth, ScoreOptions{});
  CHECK(s.matches == 2);
  CHECK(s.correct == 1);
  CHECK(s.precision == Approx(0.5));
  REQUIRE(s.false_matches.size() == 1);
  CHECK(s.false_matches[0].step == 3);
  CHECK(s.false_matches[0].distance_m == Approx(9.0));
  CHECK(s.max_places_per_node == 2);         // node 0 holds places 10 and 19
  CHECK(s.places_per_node == Approx(1.5));   // (2 + 1) / 2
  CHECK(s.nodes_per_place == Approx(1.0));
}

}  // namespace
}  // namespace testbed
