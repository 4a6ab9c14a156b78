#include <catch2/catch.hpp>
#include <yaml-cpp/yaml.h>

#include "splintr/errors.h"
#include "splintr/options.h"

namespace splintr {
namespace {

struct Inner {
  int n = 3;
  void Visit(OptionsVisitor& v) { v.Field("n", &n, "a count"); }
};

struct Sample {
  double x = 0.5;
  bool flag = true;
  std::string name = "a";
  std::vector<std::string> list = {"p"};
  NamedPaths paths;
  Inner inner;
  void Visit(OptionsVisitor& v) {
    v.Field("x", &x, "a number");
    v.Field("flag", &flag, "a switch");
    v.Field("name", &name, "a name");
    v.Field("list", &list, "some strings");
    v.Field("paths", &paths, "named paths");
    v.Section("inner", "nested", [this](OptionsVisitor& s) { inner.Visit(s); });
  }
};

VisitFn Of(Sample* s) {
  return [s](OptionsVisitor& v) { s->Visit(v); };
}

TEST_CASE("YAML keys override defaults and untouched members keep them") {
  Sample s;
  ApplyYaml(YAML::Load("x: 0.25\ninner: {n: 7}\npaths: {logo: l.png, sign: s.png}"), "f.yaml", "", Of(&s));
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
    ApplyYaml(YAML::Load("x: 1.0\ninner:\n  m: 2\n"), "cfg.yaml", "top", Of(&s));
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.file() == "cfg.yaml:3");
    CHECK(e.field() == "top.inner.m");
    CHECK(std::string(e.what()).find("unknown key") != std::string::npos);
  }
}

TEST_CASE("A wrong type names the key and the value") {
  Sample s;
  try {
    ApplyYaml(YAML::Load("x: abc"), "cfg.yaml", "", Of(&s));
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.field() == "x");
    CHECK(e.value() == "abc");
    CHECK(e.file() == "cfg.yaml:1");
  }
  CHECK_THROWS_AS(ApplyYaml(YAML::Load("list: notalist"), "f", "", Of(&s)), InputError);
  CHECK_THROWS_AS(ApplyYaml(YAML::Load("flag: maybe"), "f", "", Of(&s)), InputError);
  CHECK_THROWS_AS(ApplyYaml(YAML::Load("x: .nan"), "f", "", Of(&s)), InputError);
  CHECK_THROWS_AS(ApplyYaml(YAML::Load("[1, 2]"), "f", "", Of(&s)), InputError);
}

TEST_CASE("A dump reloads to the same values") {
  Sample s;
  s.x = 0.1 + 0.2;  // not exactly representable: the dump must round-trip it
  s.name = "quote \" and backslash \\";
  s.paths = {{"exit sign", "a b.png"}};
  s.inner.n = -4;
  const std::string text = DumpYaml(Of(&s));
  Sample t;
  t.x = 9;
  t.name = "";
  t.inner.n = 0;
  ApplyYaml(YAML::Load(text), "dump", "", Of(&t));
  CHECK(t.x == s.x);
  CHECK(t.name == s.name);
  CHECK(t.paths == s.paths);
  CHECK(t.inner.n == -4);
  CHECK(text.find("# a number") != std::string::npos);
}

TEST_CASE("Range checks report the key and value") {
  CHECK(CheckRange("t", 0.5, 0, 1).empty());
  CHECK(CheckRange("t", 1.5, 0, 1) == "t = 1.5: must be in [0, 1]");
  CHECK(CheckPositive("s", 0) == "s = 0: must be > 0");
  CHECK(CheckMin("n", 3, 4) == "n = 3: must be >= 4");
}

}  // namespace
}  // namespace splintr
