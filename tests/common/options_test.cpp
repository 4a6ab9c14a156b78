#include <catch2/catch.hpp>
#include <yaml-cpp/yaml.h>

#include "common/errors.h"
#include "common/options.h"

namespace common {
namespace {

struct Inner {
  int n = 3;
  void Visit(common::OptionsVisitor& v) { v.Field("n", &n, "a count"); }
};

struct Sample {
  double x = 0.5;
  bool flag = true;
  std::string name = "a";
  std::vector<std::string> list = {"p"};
  common::NamedPaths paths;
  Inner inner;
  void Visit(common::OptionsVisitor& v) {
    v.Field("x", &x, "a number");
    v.Field("flag", &flag, "a switch");
    v.Field("name", &name, "a name");
    v.Field("list", &list, "some strings");
    v.Field("paths", &paths, "named paths");
    v.Section("inner", "nested", [this](common::OptionsVisitor& s) { inner.Visit(s); });
  }
};

common::VisitFn Of(Sample* s) {
  return [s](common::OptionsVisitor& v) { s->Visit(v); };
}

TEST_CASE("YAML keys override defaults and untouched members keep them") {
  Sample s;
  common::ApplyYaml(YAML::Load("x: 0.25\ninner: {n: 7}\npaths: {logo: l.png, sign: s.png}"), "f.yaml", "", Of(&s));
  CHECK(s.x == 0.25);
  CHECK(s.inner.n == 7);
  CHECK(s.flag);
  CHECK(s.name == "a");
  REQUIRE(s.paths.size() == 2);
  CHECK(s.paths[0] == std::make_pair(std::string("logo"), std::string("l.png")));
  CHECK(s.paths[1].first == "sign");
}

TEST_CASE("An unknown key names the file, line and dotted key") {
  Sample s;
  try {
    common::ApplyYaml(YAML::Load("x: 1.0\ninner:\n  m: 2\n"), "cfg.yaml", "top", Of(&s));
    FAIL("no error");
  } catch (const common::InputError& e) {
    CHECK(e.file() == "cfg.yaml:3");
    CHECK(e.field() == "top.inner.m");
    CHECK(std::string(e.what()).find("unknown key") != std::string::npos);
  }
}

TEST_CASE("A wrong type names the key and the value") {
  Sample s;
  try {
    common::ApplyYaml(YAML::Load("x: abc"), "cfg.yaml", "", Of(&s));
    FAIL("no error");
  } catch (const common::InputError& e) {
    CHECK(e.field() == "x");
    CHECK(e.value() == "abc");
    CHECK(e.file() == "cfg.yaml:1");
  }
  CHECK_THROWS_AS(common::ApplyYaml(YAML::Load("list: notalist"), "f", "", Of(&s)), common::InputError);
  CHECK_THROWS_AS(common::ApplyYaml(YAML::Load("flag: maybe"), "f", "", Of(&s)), common::InputError);
  CHECK_THROWS_AS(common::ApplyYaml(YAML::Load("x: .nan"), "f", "", Of(&s)), common::InputError);
  CHECK_THROWS_AS(common::ApplyYaml(YAML::Load("[1, 2]"), "f", "", Of(&s)), common::InputError);
}

TEST_CASE("A dump reloads to the same values") {
  Sample s;
  s.x = 0.1 + 0.2;  // not exactly representable: the dump must round-trip it
  s.name = "quote \" and backslash \\";
  s.paths = {{"exit sign", "a b.png"}};
  s.inner.n = -4;
  const std::string text = common::DumpYaml(Of(&s));
  Sample t;
  t.x = 9;
  t.name = "";
  t.inner.n = 0;
  common::ApplyYaml(YAML::Load(text), "dump", "", Of(&t));
  CHECK(t.x == s.x);
  CHECK(t.name == s.name);
  CHECK(t.paths == s.paths);
  CHECK(t.inner.n == -4);
  CHECK(text.find("# a number") != std::string::npos);
}

TEST_CASE("Range checks report the key and value") {
  CHECK(common::CheckRange("t", 0.5, 0, 1).empty());
  CHECK(common::CheckRange("t", 1.5, 0, 1) == "t = 1.5: must be in [0, 1]");
  CHECK(common::CheckPositive("s", 0) == "s = 0: must be > 0");
  CHECK(common::CheckMin("n", 3, 4) == "n = 3: must be >= 4");
}

}  // namespace
}  // namespace common

namespace common {
namespace {

enum class Shade { kLight, kDark };

struct Item {
  std::string name;
  std::vector<std::vector<double>> points;
  void Visit(OptionsVisitor& v) {
    v.Field("name", &name, "item name");
    v.Field("points", &points, "polyline [[x, y], ...]");
  }
};

struct Rich {
  float gain = 1.5f;
  std::vector<double> xyz = {0, 0, 1};
  Shade shade = Shade::kLight;
  std::vector<Item> items;
  int width = 640;
  void Visit(OptionsVisitor& v) {
    v.Field("gain", &gain, "a float");
    v.Field("xyz", &xyz, "a position");
    VisitEnum(v, "shade", &shade, {"light", "dark"}, "a shade");
    VisitList(v, "items", &items, "a list");
    v.Field("width", &width, "px");
  }
  std::string Validate() const {
    std::string e = CheckRange("width", width, 16, 4096);
    for (size_t i = 0; i < items.size() && e.empty(); ++i) {
      if (items[i].points.size() < 2) e = "items[" + std::to_string(i) + "].points = <list>: needs two points";
    }
    return e;
  }
};

VisitFn Of(Rich* r) {
  return [r](OptionsVisitor& v) { r->Visit(v); };
}

TEST_CASE("Floats, number lists, enums and lists of mappings load from YAML") {
  Rich r;
  ApplyYaml(YAML::Load("gain: 0.25\nxyz: [1, 2, 3.5]\nshade: dark\nitems:\n  - {name: a, points: [[0, 0], [1, 2]]}\n"
                       "  - name: b\n"),
            "r.yaml", "", Of(&r));
  CHECK(r.gain == 0.25f);
  CHECK(r.xyz == std::vector<double>{1, 2, 3.5});
  CHECK(r.shade == Shade::kDark);
  REQUIRE(r.items.size() == 2);
  CHECK(r.items[0].points == std::vector<std::vector<double>>{{0, 0}, {1, 2}});
  CHECK(r.items[1].name == "b");
  CHECK(r.items[1].points.empty());
}

TEST_CASE("A bad enum name, a bad list item key and a non-mapping item name file, line and key") {
  Rich r;
  try {
    ApplyYaml(YAML::Load("width: 5\nshade: grey\n"), "r.yaml", "cam", Of(&r));
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.file() == "r.yaml:2");
    CHECK(e.field() == "cam.shade");
    CHECK(e.value() == "grey");
    CHECK(e.problem() == "must be one of light, dark");
  }
  try {
    ApplyYaml(YAML::Load("items:\n  - {name: a}\n  - {name: b, colour: red}\n"), "r.yaml", "", Of(&r));
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.file() == "r.yaml:3");
    CHECK(e.field() == "items[1].colour");
  }
  try {
    ApplyYaml(YAML::Load("items:\n  - 3\n"), "r.yaml", "", Of(&r));
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.file() == "r.yaml:2");
    CHECK(e.field() == "items[0]");
  }
  CHECK_THROWS_AS(ApplyYaml(YAML::Load("xyz: [1, a]"), "f", "", Of(&r)), InputError);
  CHECK_THROWS_AS(ApplyYaml(YAML::Load("gain: 1e300"), "f", "", Of(&r)), InputError);
}

TEST_CASE("A range error found after loading names the line of its key") {
  Rich r;
  const VisitFn visit = Of(&r);
  try {
    LoadValidated(YAML::Load("gain: 1\n\nwidth: 5\n"), "cam.yaml", "webcam", visit, [&] { return r.Validate(); });
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.file() == "cam.yaml:3");
    CHECK(std::string(e.what()).find("width = 5: must be in [16, 4096]") != std::string::npos);
  }
  Rich q;
  try {
    LoadValidated(YAML::Load("items:\n  - {name: a, points: [[0, 0], [1, 1]]}\n  - {name: b, points: [[0, 0]]}\n"),
                  "plan.yaml", "", Of(&q), [&] { return q.Validate(); });
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.file() == "plan.yaml:3");
  }
}

TEST_CASE("A dump of floats, lists, enums and items reloads to the same values") {
  Rich r;
  r.gain = 0.05f;
  r.xyz = {0.1 + 0.2, -1, 2};
  r.shade = Shade::kDark;
  r.items = {{"one", {{0, 0}, {2.5, 1}}}, {"two \"quoted\"", {}}};
  const std::string text = DumpYaml(Of(&r));
  CHECK(text.find("gain: 0.05") != std::string::npos);  // the float's own shortest text
  CHECK(text.find("shade: dark") != std::string::npos);
  Rich t;
  ApplyYaml(YAML::Load(text), "dump", "", Of(&t));
  CHECK(t.gain == r.gain);
  CHECK(t.xyz == r.xyz);
  CHECK(t.shade == Shade::kDark);
  REQUIRE(t.items.size() == 2);
  CHECK(t.items[0].points == r.items[0].points);
  CHECK(t.items[1].name == r.items[1].name);
}

TEST_CASE("ReadYamlFile names the file, and the line of a syntax error") {
  CHECK_THROWS_WITH(ReadYamlFile("/no/such/file.yaml"), Catch::Contains("/no/such/file.yaml") && Catch::Contains("cannot open"));
  try {
    ParseYaml("a: 1\nb: [1, 2\n", "bad.yaml");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.file().rfind("bad.yaml:", 0) == 0);
    CHECK(e.problem().find("malformed YAML") == 0);
  }
}

}  // namespace
}  // namespace common

namespace common {
namespace {

struct Reserved {
  void Visit(OptionsVisitor&) {}
};

struct WithEmpty {
  int n = 1;
  Reserved reserved;
  void Visit(OptionsVisitor& v) {
    v.Field("n", &n, "a count");
    v.Section("reserved", "for later", [this](OptionsVisitor& s) { reserved.Visit(s); });
  }
};

TEST_CASE("An empty section dumps as {} before its comment and reloads") {
  WithEmpty w;
  const std::string text = DumpYaml([&w](OptionsVisitor& v) { w.Visit(v); });
  CHECK(text.find("reserved: {}  # for later\n") != std::string::npos);
  CHECK(YAML::Load(text)["reserved"].IsMap());
  WithEmpty back;
  CHECK_NOTHROW(ApplyYaml(YAML::Load(text), "dump", "", [&back](OptionsVisitor& v) { back.Visit(v); }));
  CHECK_THROWS_AS(ApplyYaml(YAML::Load("reserved: {x: 1}"), "f", "", [&back](OptionsVisitor& v) { back.Visit(v); }),
                  InputError);
}

TEST_CASE("RequireKeys names the first missing key with the line of its mapping") {
  Rich r;
  YamlLines lines;
  ApplyYaml(YAML::Load("gain: 1\nitems:\n  - {name: a}\n  - {points: [[0, 0]]}\n"), "r.yaml", "",
            [&r](OptionsVisitor& v) { r.Visit(v); }, {}, &lines);
  CHECK_NOTHROW(RequireKeys(lines, "r.yaml", "", {"gain", "items"}));
  CHECK_NOTHROW(RequireKeys(lines, "r.yaml", "items[0]", {"name"}));
  try {
    RequireKeys(lines, "r.yaml", "items[1]", {"name"});
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.file() == "r.yaml:4");
    CHECK(e.field() == "items[1].name");
    CHECK(e.problem() == "missing");
  }
  try {
    RequireKeys(lines, "r.yaml", "", {"gain", "width"});
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.file() == "r.yaml");  // the root mapping has no line of its own
    CHECK(e.field() == "width");
  }
}

}  // namespace
}  // namespace common

TEST_CASE("MergeYaml: an overlay's values win, mappings merge key by key") {
  YAML::Node base = YAML::Load("{a: 1, m: {x: 1, y: {p: 1, q: 2}}, s: [1, 2], t: {k: 1}}");
  const YAML::Node overlay = YAML::Load("{a: 2, m: {y: {q: 3}, z: 4}, s: [3], t: 5, n: {k: 6}}");
  common::MergeYaml(base, overlay);
  CHECK(base["a"].as<int>() == 2);
  CHECK(base["m"]["x"].as<int>() == 1);       // kept
  CHECK(base["m"]["y"]["p"].as<int>() == 1);  // kept, one level deeper
  CHECK(base["m"]["y"]["q"].as<int>() == 3);  // replaced
  CHECK(base["m"]["z"].as<int>() == 4);       // added
  REQUIRE(base["s"].IsSequence());
  CHECK(base["s"].size() == 1);     // a sequence is replaced, not merged
  CHECK(base["t"].as<int>() == 5);  // a mapping replaced by a scalar
  CHECK(base["n"]["k"].as<int>() == 6);
}
