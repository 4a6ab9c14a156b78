// Hostile scenario input (issue 14): NaN or infinite poses in a start, a kidnap or a prop
// move, corrupt event rows and non-scalar keys are refused at load with file:line and the
// dotted key, as a common::InputError (the apps' exit 2), never anything else.
#include <catch2/catch.hpp>

#include "../support/input_error.h"
#include "../support/temp_dir.h"
#include "common/errors.h"
#include "testbed/scenario.h"

namespace testbed {
namespace {

// The InputError of loading `yaml` as a scenario; fails the test on any other outcome.
common::InputError LoadError(const splintr::testing::TempDir& dir, const std::string& yaml) {
  const std::string path = dir.Write("s.yaml", yaml);
  return splintr::testing::InputErrorOf([&] { LoadScenario(path); }, yaml);
}

TEST_CASE("NaN and infinity in a start pose, a kidnap or a prop move are refused at load", "[scenario][hostile]") {
  splintr::testing::TempDir dir;
  struct Case { std::string yaml, file, field; };
  for (const Case& c : std::vector<Case>{
           {"route: r.yaml\nstart: {x: .nan, y: 0}\n", "s.yaml:2", "start.x"},
           {"route: r.yaml\nstart: {x: 1, y: .inf}\n", "s.yaml:2", "start.y"},
           {"route: r.yaml\nstart: {x: 1, y: 0, yaw: -.inf}\n", "s.yaml:2", "start.yaw"},
           {"route: r.yaml\nstart: {x: 1e300, y: 0}\n", "s.yaml:2", "start.x"},
           {"route: r.yaml\nevents:\n  - {step: 3, kidnap: {x: 2, y: .NaN}}\n", "s.yaml:3", "events[0].kidnap.y"},
           {"route: r.yaml\nevents:\n  - {step: 3, kidnap: {x: 2, y: 1, yaw: .nan}}\n", "s.yaml:3", "events[0].kidnap.yaw"},
           {"route: r.yaml\nevents:\n  - step: 1\n    prop: IAI logo\n    move: {x: .inf, y: 1}\n", "s.yaml:5",
            "events[0].move.x"},
       }) {
    INFO(c.yaml);
    const common::InputError e = LoadError(dir, c.yaml);
    CHECK(e.file() == dir / c.file);
    CHECK(e.field() == c.field);
    CHECK_THAT(e.problem(), Catch::Contains("finite"));
  }
}

TEST_CASE("Corrupt event rows and a YAML list as a key are input errors naming the file", "[scenario][hostile]") {
  splintr::testing::TempDir dir;
  for (const std::string& yaml : {
           std::string("route: r.yaml\nevents:\n  - 3\n"),
           std::string("route: r.yaml\nevents:\n  - [step, 3]\n"),
           std::string("route: r.yaml\nevents:\n  - {step: [3], light: 1}\n"),
           std::string("route: r.yaml\nevents:\n  - {step: 99999999999999999999, light: 1}\n"),
           std::string("route: r.yaml\nevents:\n  - {step: 1, kidnap: 5}\n"),
           std::string("route: r.yaml\nevents:\n  - {step: 1, kidnap: {x: 1, y: 2, [a, b]: 3}}\n"),
           std::string("route: r.yaml\nevents:\n  - {step: 1, light: 1, [x]: 2}\n"),
           std::string("route: r.yaml\nevents:\n  - {step: 1, prop: [p], remove: true}\n"),
           std::string("route: r.yaml\nevents:\n  - {step: 1, door: {d: 1}, state: open}\n"),
           std::string("route: r.yaml\nevents:\n  -\n"),
           std::string("route: r.yaml\nevents: {step: 1}\n"),
           std::string("route: r.yaml\n[a, b]: 1\n"),
           std::string("route: r.yaml\n? {a: 1}\n: 2\n"),
           std::string("route: r.yaml\nstart: [1, 2]\n"),
           std::string("route: r.yaml\nstart: {x: 1, y: 2, [z]: 0}\n"),
       }) {
    INFO(yaml);
    const common::InputError e = LoadError(dir, yaml);
    CHECK_THAT(e.file(), Catch::StartsWith(dir / "s.yaml"));
  }
}

TEST_CASE("A scenario that is a scalar, a list or has a duplicate key is refused naming the file", "[scenario][hostile]") {
  splintr::testing::TempDir dir;
  for (const std::string& yaml : {std::string("42\n"), std::string("just words\n"), std::string("- a\n- b\n"),
                                  std::string("route: r.yaml\nseed: 1\nseed: 2\n")}) {
    INFO(yaml);
    const common::InputError e = LoadError(dir, yaml);
    CHECK_THAT(e.file(), Catch::StartsWith(dir / "s.yaml"));
  }
  const common::InputError dup = LoadError(dir, "route: r.yaml\nseed: 1\nseed: 2\n");
  CHECK_THAT(dup.problem(), Catch::Contains("duplicate"));
}

}  // namespace
}  // namespace testbed
