// Generated buildings (sim/world/generate.h): every style and size builds, the same options
// give the same plan text and another seed another building, the place graph is connected
// and has loops, the style's features appear, and bad options name the key.
#include <catch2/catch.hpp>

#include <functional>
#include <map>
#include <set>
#include <string>

#include "sim/world/build.h"
#include "sim/world/generate.h"

namespace {

using sim::GenerateOptions;

// Connected components and independent cycles (edges - places + components) of the place graph.
std::pair<int, int> Graph(const sim::World& w) {
  std::map<int, int> parent;
  for (const sim::Place& p : w.truth.places) parent[p.id] = p.id;
  std::function<int(int)> find = [&](int x) { return parent[x] == x ? x : parent[x] = find(parent[x]); };
  for (const auto& [a, b] : w.truth.edges) parent[find(a)] = find(b);
  std::set<int> roots;
  for (const sim::Place& p : w.truth.places) roots.insert(find(p.id));
  const int components = static_cast<int>(roots.size());
  return {components, static_cast<int>(w.truth.edges.size()) - static_cast<int>(w.truth.places.size()) + components};
}

}  // namespace

TEST_CASE("generate-world: every style builds a connected building with loops, doors and its features",
          "[world][generate]") {
  for (int style = 0; style < 4; ++style) {
    GenerateOptions o;
    o.seed = 7;
    o.style = static_cast<GenerateOptions::Style>(style);
    o.size = GenerateOptions::Size::kMedium;
    const std::string yaml = sim::GeneratePlanYaml(o);
    INFO(GenerateOptions::StyleNames()[static_cast<size_t>(style)] << "\n" << yaml);
    const sim::World w = sim::BuildWorldFromPlanText(yaml, "generated.yaml");
    const auto [components, cycles] = Graph(w);
    CHECK(components == 1);
    CHECK(cycles >= 1);  // at least the ring
    CHECK(w.doors.size() >= 6);
    CHECK(w.truth.places.size() >= 60);  // a medium building: at least 60 m of corridor
    std::map<std::string, int> props, fixtures;
    for (const sim::Prop& p : w.truth.props) ++props[p.kind];
    for (const sim::Fixture& f : w.truth.fixtures) ++fixtures[f.kind];
    CHECK(props["fire_extinguisher"] >= 2);  // NFPA 10: one within 75 ft
    CHECK(fixtures["sprinkler"] > 0);         // dressed
    if (o.style == GenerateOptions::Style::kHospital) {
      CHECK(props["fire_door"] == 1);  // the smoke barrier
      CHECK(fixtures["fire_door_holder"] == 2);
      CHECK(fixtures["handrail"] > 0);
    } else {
      CHECK(props["fire_door"] == 0);
    }
  }
}

TEST_CASE("generate-world: the benchmark's twenty buildings build (sweeps/benchmark.yaml: seeds 1001-1020, small)",
          "[world][generate]") {
  // The build of three of them (hospitals 1004, 1012, 1016) once read a freed mesh (a Mesh&
  // held across the mesh list's growth); in the sanitizer build of scripts/test that is a
  // failure wherever the heap puts it.
  for (int seed = 1001; seed <= 1020; ++seed) {
    GenerateOptions o;
    o.seed = seed;
    o.style = static_cast<GenerateOptions::Style>((seed - 1001) % 4);  // the sweep's styles, cycled
    o.size = GenerateOptions::Size::kSmall;
    INFO("seed " << seed << ", " << GenerateOptions::StyleNames()[static_cast<size_t>(o.style)]);
    const sim::World w = sim::BuildWorldFromPlanText(sim::GeneratePlanYaml(o), "generated.yaml");
    CHECK(Graph(w).first == 1);
    CHECK(w.meshes.size() > 50);
    CHECK(w.meshes.size() == w.meshes.capacity());  // the build's reservation given back
  }
}

TEST_CASE("generate-world: the same options give the same plan; another seed, size or repetitiveness another",
          "[world][generate]") {
  GenerateOptions o;
  o.seed = 11;
  const std::string a = sim::GeneratePlanYaml(o);
  CHECK(sim::GeneratePlanYaml(o) == a);
  GenerateOptions other = o;
  other.seed = 12;
  CHECK(sim::GeneratePlanYaml(other) != a);
  // Repetitiveness 1: every corridor but a lobby is cinder block, its doors one colour, no
  // posters; 0: no cinder block at all.
  o.repetitiveness = 1.0;
  o.lobby = 0;
  const std::string same = sim::GeneratePlanYaml(o);
  CHECK(same.find("kind: poster") == std::string::npos);
  CHECK(same.find("left: paint_") == std::string::npos);
  o.repetitiveness = 0.0;
  const std::string varied = sim::GeneratePlanYaml(o);
  CHECK(varied.find("left: cinder") == std::string::npos);
  CHECK(varied.find("kind: poster") != std::string::npos);
}

TEST_CASE("generate-world: sizes set the number of room blocks", "[world][generate]") {
  GenerateOptions o;
  o.seed = 5;
  o.spurs = 0;
  o.lobby = 0;
  size_t last = 0;
  for (const auto size : {GenerateOptions::Size::kSmall, GenerateOptions::Size::kLarge}) {
    o.size = size;
    const sim::World w = sim::BuildWorldFromPlanText(sim::GeneratePlanYaml(o), "generated.yaml");
    CHECK(w.truth.places.size() > last);
    last = w.truth.places.size();
  }
}

TEST_CASE("generate-world: out-of-range options name the key", "[world][generate]") {
  GenerateOptions o;
  o.repetitiveness = 1.5;
  CHECK_THROWS_WITH(sim::GeneratePlanYaml(o), Catch::Contains("repetitiveness = 1.5"));
  o = GenerateOptions{};
  o.spurs = 9;
  CHECK_THROWS_WITH(sim::GeneratePlanYaml(o), Catch::Contains("spurs = 9"));
}
