// Hostile YAML (issue 14): what yaml-cpp accepts silently is an InputError naming the file,
// the line and the dotted key, for every loader (they all parse through ParseYaml or
// ReadYamlFile, and apply through ApplyYaml).
#include <catch2/catch.hpp>
#include <yaml-cpp/yaml.h>

#include "../support/temp_dir.h"
#include "common/errors.h"
#include "common/options.h"

namespace common {
namespace {

struct Opts {
  double x = 0.5;
  int n = 3;
  void Visit(OptionsVisitor& v) {
    v.Field("x", &x, "a number");
    v.Section("inner", "nested", [this](OptionsVisitor& s) { s.Field("n", &n, "a count"); });
  }
};

TEST_CASE("A duplicate key names its second line and the dotted key") {
  CHECK_THROWS_WITH(ParseYaml("x: 1\ninner:\n  n: 2\n  n: 5\n", "c.yaml"),
                    Catch::Equals("c.yaml:4: field 'inner.n': duplicate key"));
  CHECK_THROWS_WITH(ParseYaml("x: 1\nx: 2\n", "c.yaml"), Catch::Equals("c.yaml:2: field 'x': duplicate key"));
  // In a list item too.
  CHECK_THROWS_WITH(ParseYaml("items:\n  - {a: 1, a: 2}\n", "c.yaml"),
                    Catch::Contains("c.yaml:2") && Catch::Contains("items[0].a") && Catch::Contains("duplicate key"));
  // yaml-cpp alone keeps the first silently: the reason for the check.
  CHECK(YAML::Load("x: 1\nx: 2\n")["x"].as<int>() == 1);
}

TEST_CASE("A list or a mapping used as a key is an InputError, not an internal error") {
  CHECK_THROWS_AS(ParseYaml("? [a, b]\n: 1\n", "c.yaml"), InputError);
  CHECK_THROWS_WITH(ParseYaml("x: 1\n? {a: 1}\n: 2\n", "c.yaml"),
                    Catch::Contains("c.yaml:2") && Catch::Contains("<mapping>") && Catch::Contains("not a list or a mapping"));
  CHECK_THROWS_WITH(ParseYaml("inner:\n  ? [1, 2]\n  : 3\n", "c.yaml"),
                    Catch::Contains("c.yaml:2") && Catch::Contains("'inner'") && Catch::Contains("<list>"));
}

TEST_CASE("A document that is a scalar or a list where a mapping is expected is refused") {
  ::splintr::testing::TempDir dir;
  for (const char* text : {"42\n", "just words\n", "- a\n- b\n"}) {
    const std::string path = dir.Write("c.yaml", text);
    CHECK_THROWS_WITH(ReadYamlMapping(path), Catch::Contains(path + ":1") && Catch::Contains("expected a mapping"));
    Opts o;
    CHECK_THROWS_WITH(ApplyYaml(ReadYamlFile(path), path, "", [&o](OptionsVisitor& v) { o.Visit(v); }),
                      Catch::Contains("expected a mapping"));
  }
  // An empty file is the empty mapping (all defaults).
  CHECK(ReadYamlMapping(dir.Write("e.yaml", "")).IsMap());
  CHECK(ReadYamlMapping(dir.Write("e.yaml", "# only a comment\n")).size() == 0);
}

TEST_CASE("Files with duplicate keys are refused by ReadYamlFile with the file's name") {
  ::splintr::testing::TempDir dir;
  const std::string path = dir.Write("dup.yaml", "compare:\n  threshold: 0.9\n  threshold: 0.1\n");
  CHECK_THROWS_WITH(ReadYamlFile(path), Catch::Equals(path + ":3: field 'compare.threshold': duplicate key"));
}

TEST_CASE("An alias bomb is refused, not expanded") {
  std::string text = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 9; ++i) {
    text += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) text += std::string(k ? ", " : "") + "*a" + std::to_string(i - 1);
    text += "]\n";
  }
  CHECK_THROWS_WITH(ParseYaml(text, "bomb.yaml"), Catch::Contains("bomb.yaml") && Catch::Contains("YAML nodes"));
  // Ordinary aliases are fine.
  CHECK(ParseYaml("a: &v 1\nb: *v\n", "ok.yaml")["b"].as<int>() == 1);
}

TEST_CASE("CheckFinite refuses NaN and infinities") {
  CHECK(CheckFinite("k", 1.5).empty());
  CHECK(CheckFinite("k", std::numeric_limits<double>::quiet_NaN()) == "k = nan: must be a finite number");
  CHECK(CheckFinite("k", -std::numeric_limits<double>::infinity()) == "k = -inf: must be a finite number");
}

}  // namespace
}  // namespace common
