#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "splintr/color_ridge.h"
#include "splintr/compare.h"
#include "splintr/keypoint_ridge.h"
#include "splintr/line_ridge.h"
#include "splintr/object_ridge.h"
#include "splintr/text_ridge.h"
#include "splintr/config.h"
#include "splintr/scene.h"
#include "splintr/synthetic.h"

namespace splintr {
namespace {

// The thesis prints six decimals; its tables reproduce to 1e-5.
constexpr double kThesisTolerance = 1e-5;

RidgeOutcome Key(double s) { return {"keypoint", "key", true, s, {}, true}; }
RidgeOutcome Obj() { return {"object", "obj", false, 0, {}, false}; }
RidgeOutcome Lines(double s, double ori, double color) {
  return {"lines", "lines", true, s, {{"ori", ori}, {"color", color}}, false};
}
RidgeOutcome Color(double s) { return {"color", "colorhist", true, s, {}, false}; }
RidgeOutcome Text(double s) { return {"text", "text", true, s, {}, false}; }
RidgeOutcome NoText() { return {"text", "text", false, 0, {}, false}; }

bool Has(const CompareReport& r, Warning w) {
  return std::find(r.warnings.begin(), r.warnings.end(), w) != r.warnings.end();
}

TEST_CASE("thesis table (a): location 38 vs node 25, dynamic keypoint weight (ch. 5.2.6)") {
  const CompareReport r = Combine(CompareOptions{}, {Key(0.833333), Obj(), Lines(0.686460, 0.422548, 0.950373),
                                                     Color(0.952214), NoText()},
                                  166, CompareContext{886.05});
  CHECK(r.Find("keypoint")->weight == Approx(0.062449).margin(kThesisTolerance));
  CHECK(r.Find("lines")->weight == Approx(0.468775).margin(kThesisTolerance));
  CHECK(r.Find("color")->weight == Approx(0.468775).margin(kThesisTolerance));
  CHECK(r.Find("object")->weight == 0.0);
  CHECK(r.Find("text")->weight == 0.0);
  CHECK(r.total == Approx(0.820212).margin(kThesisTolerance));
  CHECK(r.match);
  // The thesis's printed report.
  const std::string text = r.ToText();
  CHECK(text.find("wt_key: [0.062449]") != std::string::npos);
  CHECK(text.find("wt_obj: [excl]") != std::string::npos);
  CHECK(text.find("sim_<lines:ori>: [0.422548]") != std::string::npos);
  CHECK(text.find("sim_text: [excl]") != std::string::npos);
  CHECK(text.find("numKeypointFeaturesDetected: [166]") != std::string::npos);
  CHECK(text.find("averageKeypointCount: [886.05]") != std::string::npos);
  CHECK(text.find("sim_TOTAL: [0.82021") != std::string::npos);
}

TEST_CASE("thesis table (b): the two parking spots warn 'similar texture, dissimilar text' (4.2)") {
  const CompareReport r = Combine(CompareOptions{}, {Key(0.791667), Obj(), Lines(0.984120, 0.977138, 0.991102),
                                                     Color(0.981295), Text(0.277778)},
                                  0, CompareContext{});
  for (const char* name : {"keypoint", "lines", "color", "text"}) CHECK(r.Find(name)->weight == Approx(0.25));
  CHECK(r.total == Approx(0.758715).margin(kThesisTolerance));
  CHECK(Has(r, Warning::kSimilarTextureDissimilarText));
  CHECK_FALSE(Has(r, Warning::kKeypointsAgreeColorDisagrees));
  CHECK(r.ToText().find("Failed \"similar texture, dissimilar text\" check.") != std::string::npos);
}

TEST_CASE("compare.warnings_veto turns a warned match into no match (off by default, as in the thesis)") {
  const std::vector<RidgeOutcome> parking = {Key(0.791667), Obj(), Lines(0.984120, 0.977138, 0.991102),
                                             Color(0.981295), Text(0.277778)};
  CHECK(Combine(CompareOptions{}, parking, 0, CompareContext{}).match);
  CompareOptions veto;
  veto.warnings_veto = true;
  const CompareReport r = Combine(veto, parking, 0, CompareContext{});
  CHECK(r.total == Approx(0.758715).margin(kThesisTolerance));  // the total is unchanged
  CHECK(Has(r, Warning::kSimilarTextureDissimilarText));
  CHECK_FALSE(r.match);
  // No warning, no veto.
  CHECK(Combine(veto, {Key(0.9), Obj(), Lines(0.9, 0.9, 0.9), Color(0.9), Text(0.9)}, 0, CompareContext{}).match);
}

TEST_CASE("thesis table (c): the two elevator lobbies (4.2)") {
  const CompareReport r = Combine(CompareOptions{}, {Key(0.931035), Obj(), Lines(0.357245, 0.480306, 0.234185),
                                                     Color(0.225892), Text(0.835294)},
                                  0, CompareContext{});
  CHECK(r.total == Approx(0.587366).margin(kThesisTolerance));
  CHECK_FALSE(r.match);
  // Keypoints agree, colour does not: the second rule of 4.2 fires; text agrees, so the first does not.
  CHECK(Has(r, Warning::kKeypointsAgreeColorDisagrees));
  CHECK_FALSE(Has(r, Warning::kSimilarTextureDissimilarText));
}

TEST_CASE("The dynamic keypoint weight is capped and pulls equally from the others") {
  CompareOptions o;
  o.max_keypoint_weight_factor = 1.5;
  // 4x the average keypoints, capped at 1.5x the base weight of 1/3.
  const CompareReport r = Combine(o, {Key(1.0), Obj(), Lines(0, 0, 0), Color(0), NoText()}, 400, CompareContext{100});
  CHECK(r.Find("keypoint")->weight == Approx(0.5));
  CHECK(r.Find("lines")->weight == Approx(0.25));
  CHECK(r.Find("color")->weight == Approx(0.25));
  CHECK(r.keypoint_weight_factor == Approx(1.5));
  CHECK(r.total == Approx(0.5));
  // Off: equal weights whatever the counts.
  o.dynamic_keypoint_weight = false;
  CHECK(Combine(o, {Key(1.0), Obj(), Lines(0, 0, 0), Color(0), NoText()}, 400, CompareContext{100})
            .Find("keypoint")
            ->weight == Approx(1.0 / 3));
}

// Hand-made fingerprints for the fallback procedure (§4.1.7).
Fingerprint Made(int keypoints, const std::string& objects, std::vector<std::string> text, bool lines) {
  Fingerprint fp;
  std::vector<cv::KeyPoint> kps;
  cv::Mat desc(0, 128, CV_32F);
  for (int i = 0; i < keypoints; ++i) {
    kps.emplace_back(cv::Point2f(float(i), 0.f), 3.f, 0.f);
    cv::Mat d = cv::Mat::zeros(1, 128, CV_32F);
    d.at<float>(0, i % 128) = 1.f + i / 128;
    desc.push_back(d);
  }
  fp.ridges.emplace_back("keypoint", std::make_shared<KeypointRidgeData>(kps, desc, KdTreeOptions{}));
  std::vector<ObjectDetection> objs;
  for (size_t i = 0; i < objects.size(); ++i) objs.push_back({std::string(1, objects[i]), {float(i * 50), 0, 10, 10}});
  fp.ridges.emplace_back("object", std::make_shared<ObjectRidgeData>(objs));
  cv::Mat ori = cv::Mat::zeros(1, 30, CV_32F), len = cv::Mat::zeros(1, 115, CV_32F), col = cv::Mat::zeros(30, 32, CV_32F);
  std::vector<cv::Vec4i> l;
  if (lines) {
    l.push_back({0, 0, 10, 0});
    ori.at<float>(0, 0) = 1;
    len.at<float>(0, 4) = 1;
    col.at<float>(0, 0) = 1;
  }
  fp.ridges.emplace_back("lines", std::make_shared<LineRidgeData>(l, ori, len, col, lines ? 11 : 0));
  cv::Mat hist = cv::Mat::zeros(30, 32, CV_32F);
  hist.at<float>(3, 4) = 1;
  fp.ridges.emplace_back("color", std::make_shared<ColorRidgeData>(hist, 100));
  fp.ridges.emplace_back("text", std::make_shared<TextRidgeData>(std::move(text)));
  return fp;
}

TEST_CASE("Fallback: both sides empty excludes a ridge and spreads its weight") {
  const Config config = Config::Defaults();
  const CompareReport r = Compare(config, Made(5, "", {}, true), Made(5, "", {}, true));
  CHECK_FALSE(r.Find("object")->outcome.included);
  CHECK_FALSE(r.Find("text")->outcome.included);
  CHECK(r.Find("keypoint")->weight == Approx(1.0 / 3));
  CHECK(r.Find("lines")->weight == Approx(1.0 / 3));
  CHECK(r.Find("color")->weight == Approx(1.0 / 3));
  // Identical hand-made fingerprints agree in every included ridge.
  CHECK(r.total == Approx(1.0));
  nlohmann::json j;
  r.ToJson(&j);
  CHECK(j["ridges"]["object"]["similarity"].is_null());
  CHECK(j["ridges"]["keypoint"]["similarity"].get<double>() == Approx(1.0));
}

TEST_CASE("Fallback: exactly one side empty scores that ridge 0") {
  const Config config = Config::Defaults();
  const CompareReport r = Compare(config, Made(5, "we", {"515"}, true), Made(0, "", {"515"}, false));
  for (const char* name : {"keypoint", "object", "lines"}) {
    INFO(name);
    CHECK(r.Find(name)->outcome.included);
    CHECK(r.Find(name)->outcome.similarity == 0.0);
    CHECK(r.Find(name)->weight == Approx(0.2));
  }
  CHECK(r.Find("text")->outcome.similarity == 1.0);
  CHECK(r.total == Approx(0.4));  // text 1 and colour 1, each 1/5
}

TEST_CASE("Fallback: the colour ridge always takes part") {
  const Config config = Config::Defaults();
  const CompareReport r = Compare(config, Made(0, "", {}, false), Made(0, "", {}, false));
  int included = 0;
  for (const RidgeReport& rr : r.ridges) included += rr.outcome.included ? 1 : 0;
  CHECK(included == 1);
  CHECK(r.Find("color")->weight == 1.0);
  CHECK(r.total == Approx(1.0));
}

TEST_CASE("compare.conflicts: a ridge's conflict vetoes a match or costs the total (ignored by default)") {
  RidgeOutcome text = Text(0.75);
  text.conflict = "identifiers 1101 / 1103";
  const std::vector<RidgeOutcome> doors = {Key(0.9), Obj(), Lines(0.9, 0.9, 0.9), Color(0.9), text};
  const CompareReport thesis = Combine(CompareOptions{}, doors, 0, CompareContext{});
  CHECK(thesis.total == Approx(0.8625));
  CHECK(thesis.match);
  CHECK(thesis.conflicts.empty());
  CompareOptions veto;
  veto.conflicts = ConflictRule::kVeto;
  const CompareReport v = Combine(veto, doors, 0, CompareContext{});
  CHECK(v.total == Approx(0.8625));  // kept
  CHECK_FALSE(v.match);
  CHECK(v.conflicts == std::vector<std::string>{"text: identifiers 1101 / 1103"});
  CHECK(v.ToText().find("CONFLICT: text: identifiers 1101 / 1103") != std::string::npos);
  CompareOptions penalty;
  penalty.conflicts = ConflictRule::kPenalty;
  const CompareReport p = Combine(penalty, doors, 0, CompareContext{});
  CHECK(p.total == Approx(0.6625));
  CHECK_FALSE(p.match);
  // No conflict, no change.
  CHECK(Combine(veto, {Key(0.9), Obj(), Lines(0.9, 0.9, 0.9), Color(0.9), Text(0.75)}, 0, CompareContext{}).match);
  CompareOptions bad;
  bad.conflict_penalty = 2;
  CHECK(bad.Validate().find("conflict_penalty") != std::string::npos);
}

TEST_CASE("Travel-direction invariance: the swapped views win and the report says so") {
  // Only the keypoint ridge, verified: the scene's total is its similarity.
  auto only_keypoints = [](const std::string& arrangements) {
    return Config::FromYaml(
        YAML::Load("compare: {view_arrangements: " + arrangements + "}\n"
                   "ridges: {keypoint: {similarity: verified}, object: {enabled: false}, lines: {enabled: false},\n"
                   "         color: {enabled: false}, text: {enabled: false}}"),
        "x");
  };
  const Config config = only_keypoints("swapped_too");
  const cv::Mat left = synthetic::Place({640, 480}, 31), right = synthetic::Place({640, 480}, 32);
  Scene there, back;
  there.views = {{left, cv::Mat()}, {right, cv::Mat()}};
  // Walked back the other way: the left camera sees what the right one saw, and vice versa.
  back.views = {{synthetic::Revisit(right, 8, -4, 2.0, 1.02, 2.0, 5), cv::Mat()},
                {synthetic::Revisit(left, -6, 3, -2.0, 0.98, 2.0, 6), cv::Mat()}};
  const Fingerprint map = config.Extract(there), input = config.Extract(back);
  CHECK(map.views.widths == std::vector<int>{640, 640});
  const CompareReport r = Compare(config, input, map);
  CHECK(r.arrangements == 2);
  CHECK(r.view_order == ViewOrder{1, 0});
  CHECK(r.total > 0.9);
  nlohmann::json j;
  r.ToJson(&j);
  CHECK(j["view_rotation"] == 1);
  CHECK(j["arrangements"] == 2);
  CHECK(r.ToText().find("view_order: [1 0] (best of 2 arrangements)") != std::string::npos);
  // As stored, the homographies pair the wrong views: far lower.
  const Config stored = only_keypoints("stored");
  const CompareReport s = Compare(stored, input, map);
  CHECK(s.arrangements == 1);
  CHECK(s.view_order == ViewOrder{0, 1});
  CHECK(s.total < 0.5 * r.total);
  // The same direction: the stored arrangement wins (ties keep it).
  Scene again;
  again.views = {{synthetic::Revisit(left, 8, -4, 2.0, 1.02, 2.0, 7), cv::Mat()},
                 {synthetic::Revisit(right, -6, 3, -2.0, 0.98, 2.0, 8), cv::Mat()}};
  CHECK(Compare(config, config.Extract(again), map).view_order == ViewOrder{0, 1});
}

}  // namespace
}  // namespace splintr
