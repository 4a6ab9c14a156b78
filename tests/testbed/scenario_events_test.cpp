// Scenario events, --set overrides, expectations and goals (parsing and checking; the runs
// that apply them are in runner_events_test.cpp).
#include <catch2/catch.hpp>

#include "../support/temp_dir.h"
#include "common/errors.h"
#include "testbed/scenario.h"
#include "testbed/scorer.h"

namespace testbed {
namespace {

TEST_CASE("Scenario events parse, sort by step and dump back the same") {
  splintr::testing::TempDir dir;
  const std::string path = dir.Write("s.yaml",
                                     "route: r.yaml\n"
                                     "events:\n"
                                     "  - {step: 9, light: 0.4}\n"
                                     "  - {step: 3, kidnap: {x: 2, y: 0.5, yaw: 3.14}}\n"
                                     "  - {step: 5, door: door 1101, state: open}\n"
                                     "  - {step: 6, prop: IAI logo, remove: true}\n"
                                     "  - {step: 7, prop: poster vision, move: {x: 4, y: 1, yaw: -1.57}}\n");
  const Scenario s = LoadScenario(path);
  REQUIRE(s.events.size() == 5);
  const auto* kidnap = std::get_if<KidnapEvent>(&s.events[0].action);
  REQUIRE(kidnap);
  CHECK(s.events[0].step == 3);
  CHECK(kidnap->pose.y == 0.5);
  CHECK(s.events[0].line == 4);
  const auto* door = std::get_if<DoorEvent>(&s.events[1].action);
  REQUIRE(door);
  CHECK(door->door == "door 1101");
  CHECK(door->state == sim::DoorState::kOpen);
  CHECK(std::holds_alternative<PropRemoveEvent>(s.events[2].action));
  const auto* move = std::get_if<PropMoveEvent>(&s.events[3].action);
  REQUIRE(move);
  CHECK(move->pose.yaw == -1.57);
  const auto* light = std::get_if<LightEvent>(&s.events[4].action);
  REQUIRE(light);
  CHECK(light->level == 0.4);
  const std::string again = dir.Write("again.yaml", s.ToYaml());
  const Scenario t = LoadScenario(again);
  CHECK(t.ToYaml() == s.ToYaml());
  REQUIRE(t.events.size() == 5);
  REQUIRE(std::holds_alternative<PropMoveEvent>(t.events[3].action));
  CHECK(std::get<PropMoveEvent>(t.events[3].action).prop == "poster vision");
}

TEST_CASE("Bad events name the file, line and key") {
  splintr::testing::TempDir dir;
  auto load = [&](const std::string& name, const std::string& events) {
    return LoadScenario(dir.Write(name, "route: r.yaml\nevents:\n" + events));
  };
  CHECK_THROWS_WITH(load("a.yaml", "  - {light: 0.5}\n"), Catch::Contains("a.yaml:3") && Catch::Contains("step"));
  CHECK_THROWS_WITH(load("b.yaml", "  - {step: 2, light: 7}\n"),
                    Catch::Contains("b.yaml:3") && Catch::Contains("light") && Catch::Contains("7"));
  CHECK_THROWS_WITH(load("c.yaml", "  - {step: 2, door: d1, state: wide}\n"),
                    Catch::Contains("c.yaml:3") && Catch::Contains("state") && Catch::Contains("wide"));
  CHECK_THROWS_WITH(load("d.yaml", "  - {step: 2, light: 1, door: d1}\n"), Catch::Contains("exactly one"));
  CHECK_THROWS_WITH(load("e.yaml", "  - {step: 2, prop: p}\n"), Catch::Contains("remove: true or move"));
  CHECK_THROWS_WITH(load("f.yaml", "  - {step: 2, kidnap: {x: 1}}\n"), Catch::Contains("needs x and y"));
  CHECK_THROWS_WITH(load("g.yaml", "  - {step: -1, light: 1}\n"), Catch::Contains("g.yaml:3") && Catch::Contains("-1"));
  CHECK_THROWS_WITH(load("h.yaml", "  - {step: 1, light: 1, colour: red}\n"),
                    Catch::Contains("h.yaml:3") && Catch::Contains("colour") && Catch::Contains("unknown key"));
  CHECK_THROWS_WITH(LoadScenario(dir.Write("i.yaml", "route: r.yaml\nevents: {step: 1}\n")),
                    Catch::Contains("i.yaml:2") && Catch::Contains("must be a list"));
  CHECK_THROWS_AS(load("j.yaml", "  - {step: 1, light: 1}\n  - {step: 2, kidnap: {x: 1, y: one}}\n"),
                  common::InputError);
}

TEST_CASE("Overrides given with --set reach scenario members and the core's options") {
  splintr::testing::TempDir dir;
  const std::string path = dir.Write("s.yaml", "route: r.yaml\nseed: 1\nsplintr:\n  compare: {threshold: 0.7}\n");
  const Scenario s = LoadScenario(path, {"seed=9", "splintr.compare.threshold=0.55", "expect.max_false_closures=0",
                                         "baselines=[keypoint_only, colour_only]", "explore.step_m=0.5"});
  CHECK(s.seed == 9);
  CHECK(s.splintr.core.compare.threshold == 0.55);
  REQUIRE(s.expect.size() == 1);  // one mapping: the thesis profile's
  CHECK(s.expect[0].profile == "thesis");
  CHECK(s.expect[0].max_false_closures == 0);
  CHECK(s.baselines == std::vector<std::string>{"keypoint_only", "colour_only"});
  CHECK(s.explore.step_m == 0.5);
  CHECK_THROWS_WITH(LoadScenario(path, {"sede=3"}), Catch::Contains("sede") && Catch::Contains("unknown key"));
  CHECK_THROWS_WITH(LoadScenario(path, {"seed"}), Catch::Contains("--set") && Catch::Contains("key=value"));
  CHECK_THROWS_WITH(LoadScenario(path, {"seed.x=1"}), Catch::Contains("not a section"));
  CHECK_THROWS_WITH(LoadScenario(path, {"baselines=[sift_only]"}), Catch::Contains("sift_only"));
  CHECK_THROWS_WITH(LoadScenario(path, {"explore.steps=5"}), Catch::Contains("start"));  // exploring needs a start
}

TEST_CASE("Profiles: thesis first; expectations and goals name theirs; a profile is an overlay") {
  splintr::testing::TempDir dir;
  dir.Write("loose.yaml", "compare: {threshold: 0.5}\nslam: {max_sll_steps: 7}\n");
  const std::string path =
      dir.Write("s.yaml", "route: r.yaml\nprofiles: [thesis, loose.yaml]\nsplintr: {compare: {threshold: 0.7}}\n"
                          "goals:\n  - {profile: thesis, min_recall_at_100p: 0.5}\n"
                          "  - {profile: loose.yaml, max_false_loop_closures: 0}\n");
  const Scenario s = LoadScenario(path);
  REQUIRE(s.goals.size() == 2);
  CHECK(s.goals[1].profile == "loose.yaml");
  CHECK(s.goals[1].max_false_loop_closures == 0);
  REQUIRE(s.profile_files.size() == 2);
  CHECK(s.profile_files[0].empty());
  const splintr::slam::SlamConfig loose = ProfileConfig(s, 1);
  CHECK(loose.core.compare.threshold == 0.5);     // the overlay's
  CHECK(loose.slam.max_sll_steps == 7);
  CHECK(ProfileConfig(s, 0).core.compare.threshold == 0.7);  // thesis: the scenario's own
  // The expanded scenario reloads to the same.
  const Scenario t = LoadScenario(dir.Write("again.yaml", s.ToYaml()));
  CHECK(t.ToYaml() == s.ToYaml());
  // Bad input: thesis not first, a goal of a profile the scenario does not map, no such profile.
  CHECK_THROWS_WITH(LoadScenario(dir.Write("a.yaml", "route: r.yaml\nprofiles: [loose.yaml]\n")),
                    Catch::Contains("thesis"));
  CHECK_THROWS_WITH(LoadScenario(dir.Write("b.yaml", "route: r.yaml\ngoals: [{profile: other, min_precision: 1}]\n")),
                    Catch::Contains("b.yaml") && Catch::Contains("other") && Catch::Contains("not one of"));
  CHECK_THROWS_WITH(LoadScenario(dir.Write("c.yaml", "route: r.yaml\nprofiles: [thesis, no_such_profile]\n")),
                    Catch::Contains("c.yaml") && Catch::Contains("no_such_profile") && Catch::Contains("no such profile"));
  CHECK_THROWS_WITH(LoadScenario(dir.Write("d.yaml", "route: r.yaml\nprofiles: [thesis, bad.yaml]\n") + ""),
                    Catch::Contains("bad.yaml"));
  dir.Write("typo.yaml", "compare: {treshold: 0.5}\n");
  CHECK_THROWS_WITH(LoadScenario(dir.Write("e.yaml", "route: r.yaml\nprofiles: [thesis, typo.yaml]\n")),
                    Catch::Contains("typo.yaml:1") && Catch::Contains("treshold") && Catch::Contains("unknown key"));
}

TEST_CASE("Expectations and goals check a score, each on or off") {
  Score s;
  s.recall_at_100p = 0.5;
  s.precision = 0.9;
  s.edge_precision = 1.0;
  s.false_matches.resize(2);
  s.loop_closures = 3;
  s.loop_closures_correct = 2;
  s.false_loop_closures.resize(1);
  s.kidnaps.push_back({10, true, 2, false});
  s.kidnaps.push_back({20, false, -1, true});
  s.kidnaps.push_back({30, false, -1, false, /*onto_mapped=*/false});  // nothing to relocalize to: not checked
  Expectations x;
  CHECK(CheckExpectations(x, s).empty());  // all off by default
  x.min_recall_at_100p = 0.5;
  x.min_precision = 0.95;
  x.max_false_closures = 2;
  x.min_correct_loop_closures = 3;
  x.max_false_loop_closures = 1;
  x.relocalize_within_steps = 3;
  const std::vector<ExpectationResult> r = CheckExpectations(x, s);
  REQUIRE(r.size() == 7);
  CHECK(r[0].passed);        // R@100P 0.5 >= 0.5
  CHECK_FALSE(r[1].passed);  // precision 0.9 < 0.95
  CHECK(r[2].passed);        // 2 false matches <= 2
  CHECK_FALSE(r[3].passed);  // 2 correct loop closures < 3
  CHECK(r[4].passed);        // 1 false loop closure <= 1
  CHECK(r[5].passed);        // first kidnap: 2 steps <= 3
  CHECK_FALSE(r[6].passed);  // second kidnap: never relocalized
  CHECK(r[6].text.find("not relocalized") != std::string::npos);
  CHECK(r[1].text.find("FAILED") != std::string::npos);
  // A relocalization expectation on a run without a kidnap fails rather than passing vacuously.
  Expectations k;
  k.relocalize_within_steps = 3;
  const auto none = CheckExpectations(k, Score{});
  REQUIRE(none.size() == 1);
  CHECK_FALSE(none[0].passed);
}

}  // namespace
}  // namespace testbed
