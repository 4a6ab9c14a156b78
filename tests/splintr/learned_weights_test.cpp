#include <catch2/catch.hpp>
#include <yaml-cpp/yaml.h>

#include <cmath>

#include "../support/temp_dir.h"
#include "common/errors.h"
#include "common/rng.h"
#include "splintr/compare.h"
#include "splintr/config.h"
#include "splintr/learned_weights.h"

namespace splintr {
namespace {

// Pairs drawn from a known logistic model: z = -6 + 5 key + 3 lines + 2 text, text excluded
// (a term of -1) in a third of the pairs; the similarities uniform in [0, 1].
PairTable Synthetic(int n, uint64_t seed) {
  PairTable t;
  t.ridges = {"keypoint", "lines", "text"};
  common::SplitMix64 rng(seed);
  auto uniform = [&rng] { return rng.Uniform(); };
  for (int i = 0; i < n; ++i) {
    const double key = uniform(), lines = uniform(), text = uniform();
    const bool excluded = uniform() < 1.0 / 3;
    const double z = -6 + 5 * key + 3 * lines + (excluded ? -1.0 : 2 * text);
    const double p = 1 / (1 + std::exp(-z));
    t.labels.push_back(uniform() < p ? 1 : 0);
    t.values.push_back({key, lines, excluded ? std::nullopt : std::optional<double>(text)});
  }
  return t;
}

TEST_CASE("The logistic fit recovers known weights from synthetic pairs") {
  FitOptions o;
  o.lambda = 0;  // maximum likelihood: the estimates are consistent
  const FitResult r = FitLogistic(Synthetic(20000, 7), o);
  const LearnedWeights& w = r.weights;
  CHECK(w.converged);
  CHECK(w.pairs == 20000);
  // Within about three standard errors (each about 0.1-0.15 at 20000 pairs).
  CHECK(w.bias == Approx(-6).margin(0.45));
  CHECK(w.Weight("keypoint") == Approx(5).margin(0.45));
  CHECK(w.Weight("lines") == Approx(3).margin(0.35));
  CHECK(w.Weight("text") == Approx(2).margin(0.35));
  CHECK(w.Excluded("text") == Approx(-1).margin(0.35));
  // Ridges never excluded keep a zero excluded term; the standard errors are reported.
  CHECK(w.Excluded("keypoint") == 0.0);
  REQUIRE(r.names.size() == 7);
  CHECK(r.names[1] == "keypoint");
  CHECK(r.names[4] == "keypoint excluded");
  for (int j : {0, 1, 2, 3, 6}) CHECK(r.standard_errors[j] > 0.0);
  CHECK(r.standard_errors[1] < 0.3);
  // Deterministic.
  CHECK(FitLogistic(Synthetic(20000, 7), o).weights.bias == w.bias);
  // The L2 penalty shrinks the coefficients towards 0.
  FitOptions strong;
  strong.lambda = 1000;
  CHECK(std::abs(FitLogistic(Synthetic(2000, 7), strong).weights.Weight("keypoint")) < 2.0);
}

TEST_CASE("The fit needs both labels and valid options") {
  PairTable t;
  t.ridges = {"keypoint"};
  t.labels = {1, 1};
  t.values = {{0.5}, {0.7}};
  CHECK_THROWS_WITH(FitLogistic(t, {}, "p.csv"), Catch::Contains("p.csv") && Catch::Contains("different-place"));
  t.labels = {1, 0};
  FitOptions bad;
  bad.lambda = -1;
  CHECK_THROWS_WITH(FitLogistic(t, bad, "p.csv"), Catch::Contains("lambda"));
}

TEST_CASE("PAIRS files: header, empty fields for excluded ridges, errors with file and line") {
  testing::TempDir dir;
  const std::string ok = dir.Write("pairs.csv",
                                   "# from training worlds\n"
                                   "label,keypoint,object,lines,color,text\n"
                                   "1,0.833333,,0.686460,0.952214,\n"
                                   "\n"
                                   "0,0.412,0.5,0.357245,0.225892,0.835294\n");
  const PairTable t = ReadPairs(ok);
  CHECK(t.ridges == std::vector<std::string>{"keypoint", "object", "lines", "color", "text"});
  CHECK(t.labels == std::vector<int>{1, 0});
  REQUIRE(t.values.size() == 2);
  CHECK(*t.values[0][0] == 0.833333);
  CHECK_FALSE(t.values[0][1].has_value());
  CHECK_FALSE(t.values[0][4].has_value());
  CHECK(*t.values[1][4] == 0.835294);
  CHECK(PairsHeader(t.ridges) == "label,keypoint,object,lines,color,text");

  CHECK_THROWS_WITH(ReadPairs(dir.Write("a.csv", "lbl,keypoint\n")), Catch::Contains("a.csv:1") && Catch::Contains("label"));
  CHECK_THROWS_WITH(ReadPairs(dir.Write("b.csv", "label,sound\n")), Catch::Contains("b.csv:1") && Catch::Contains("sound"));
  CHECK_THROWS_WITH(ReadPairs(dir.Write("c.csv", "label,keypoint\n1,1.5\n")),
                    Catch::Contains("c.csv:2") && Catch::Contains("keypoint") && Catch::Contains("1.5"));
  CHECK_THROWS_WITH(ReadPairs(dir.Write("d.csv", "label,keypoint\n2,0.5\n")), Catch::Contains("d.csv:2") && Catch::Contains("label"));
  CHECK_THROWS_WITH(ReadPairs(dir.Write("e.csv", "label,keypoint\n1,0.5,0.2\n")), Catch::Contains("e.csv:2"));
  CHECK_THROWS_WITH(ReadPairs(dir.Write("f.csv", "label,keypoint,keypoint\n")), Catch::Contains("repeated"));
}

TEST_CASE("A PAIRS row holds each included ridge's similarity and nothing for an excluded one") {
  const CompareReport r = Combine(CompareOptions{},
                                  {{"keypoint", "key", true, 0.25, {}, true}, {"text", "text", false, 0, {}, false}}, 0, {});
  CHECK(PairsRow(1, r, {"keypoint", "text"}) == "1,0.25,");
  CHECK(PairsRow(0, r, {"text", "keypoint"}) == "0,,0.25");
}

TEST_CASE("Learned weights round-trip through YAML and replace eq. 4.5 in the comparison") {
  LearnedWeights w;
  w.bias = -4;
  w.weights = {{"keypoint", 6}, {"text", 2}};
  w.excluded = {{"text", -0.5}};
  w.threshold = 0.6;
  testing::TempDir dir;
  const std::string path = dir.Write("weights.yaml", w.ToYaml());
  const LearnedWeights back = LearnedWeights::FromFile(path);
  CHECK(back.bias == -4);
  CHECK(back.Weight("keypoint") == 6);
  CHECK(back.Excluded("text") == -0.5);
  CHECK(back.threshold == 0.6);

  // compare.weights_file resolves beside the configuration that names it.
  dir.Write("config.yaml", "compare: {weights_file: weights.yaml}\n");
  const Config c = Config::FromFile(dir / "config.yaml");
  REQUIRE(c.compare.learned);
  CHECK(c.compare.weights_file == dir / "weights.yaml");
  // z = -4 + 6 x 0.8 - 0.5 (text excluded) = 0.3.
  const CompareReport r = Combine(c.compare,
                                  {{"keypoint", "key", true, 0.8, {}, true}, {"text", "text", false, 0, {}, false}}, 0, {});
  CHECK(r.total == Approx(1 / (1 + std::exp(-0.3))));
  CHECK(r.threshold == 0.6);
  CHECK(r.match == (r.total > 0.6));
  REQUIRE(r.bias);
  CHECK(r.ToText().find("learned_bias") != std::string::npos);
  // The thesis's configuration has none.
  CHECK_FALSE(Config::Defaults().compare.learned);

  // A bad weights file names itself, the line and the key.
  dir.Write("bad.yaml", "bias: 0\nthreshold: 1.5\n");
  dir.Write("config2.yaml", "compare: {weights_file: bad.yaml}\n");
  CHECK_THROWS_WITH(Config::FromFile(dir / "config2.yaml"), Catch::Contains("bad.yaml") && Catch::Contains("threshold"));
  dir.Write("config3.yaml", "compare: {weights_file: none.yaml}\n");
  CHECK_THROWS_WITH(Config::FromFile(dir / "config3.yaml"), Catch::Contains("none.yaml"));
}

}  // namespace
}  // namespace splintr
