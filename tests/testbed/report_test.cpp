// report.html: the page of hand-made report data (no run), of a real short run (splintr-sim
// run) and of small hand-written run directories (optional files absent, corrupt files).
// The page draws itself in the browser (report_browser_test.py checks the drawing); here we
// check the page's frame and the data it carries.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "../support/temp_dir.h"
#include "common/errors.h"
#include "report_fixture.h"
#include "sim/world/load.h"
#include "testbed/report.h"

namespace testbed {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using splintr::testing::Slurp;

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + what.size())) ++n;
  return n;
}

bool Contains(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

// No src/href/url() that leaves the page (http:, https: or protocol-relative //).
bool SelfContained(const std::string& html) {
  static const std::regex external(R"((src|href)\s*=\s*["']?\s*(https?:)?//|url\(\s*["']?\s*(https?:)?//)",
                                   std::regex::icase);
  return !std::regex_search(html, external);
}

const char* kDataOpen = "<script type=\"application/json\" id=\"report-data\">";

// The data the page carries: the JSON of its report-data element.
json PageData(const std::string& html) {
  const size_t begin = html.find(kDataOpen);
  REQUIRE(begin != std::string::npos);
  const size_t from = begin + std::string(kDataOpen).size();
  const size_t end = html.find("</script>", from);
  REQUIRE(end != std::string::npos);
  return json::parse(html.substr(from, end - from));
}

std::string Template(const std::string& name) {
  return Slurp(std::string(SPLINTR_SOURCE_DIR) + "/testbed/report/" + name);
}

const sim::World& Boyd() {
  static const sim::World world = sim::LoadWorld("boyd_floor1");
  return world;
}

TEST_CASE("The template files fill three slots and cannot end their elements early") {
  const std::string html = Template("report.html"), css = Template("report.css"), js = Template("report.js");
  REQUIRE(!html.empty());
  REQUIRE(!css.empty());
  REQUIRE(!js.empty());
  for (const char* slot : {"@@REPORT_CSS@@", "@@REPORT_JS@@", "@@REPORT_DATA@@"}) CHECK(Count(html, slot) == 1);
  CHECK(Contains(html, std::string(kDataOpen) + "@@REPORT_DATA@@</script>"));
  // The style and the script are inlined whole: neither may hold its element's end tag.
  CHECK_FALSE(Contains(css, "</style"));
  CHECK_FALSE(Contains(js, "</script"));
  CHECK_FALSE(Contains(js, "<!--"));
  CHECK(SelfContained(html + css + js));
}

TEST_CASE("A report rendered from hand-made data carries that data, escaped, and repeats") {
  const ReportData data = testing::HandMadeReport();
  const std::string html = RenderReportHtml(data);
  REQUIRE(html.rfind("<!DOCTYPE html>", 0) == 0);
  CHECK(SelfContained(html));
  // The template's frame with the style and the script inlined, every slot filled.
  CHECK(Contains(html, Template("report.css")));
  CHECK(Contains(html, Template("report.js")));
  CHECK_FALSE(Contains(html, "@@REPORT_"));
  // The data is the data: the same JSON back, though names hold "</script>" and "<script>".
  CHECK(PageData(html) == json(data));
  CHECK(Count(html, "<script") == 2);
  CHECK(Count(html, "</script>") == 2);
  CHECK_FALSE(Contains(html, "alert(1)</"));
  // Its parts: three nodes with their fingerprints' ridge descriptions, frames as data URIs,
  // SPLINTR and a baseline, the floor plan.
  const json d = PageData(html);
  CHECK(d["scenario_name"] == "hand </script> made");
  REQUIRE(d["nodes"].size() == 3);
  CHECK(d["nodes"][0]["fingerprints"][0]["ridges"][0]["description"]["summary"] == "120 SIFT keypoints");
  CHECK(d["nodes"][0]["fingerprints"][0]["ridges"][4]["description"].is_null());
  CHECK(Count(html, "\"image\":\"data:image/jpeg;base64,") == 8);
  REQUIRE(d["methods"].size() == 2);
  CHECK(d["methods"][0]["name"] == "SPLINTR");
  CHECK(d["methods"][0]["score"]["wrong_edges"][0] == json{{"from", 0}, {"to", 2}, {"from_place", 0}, {"to_place", 8}});
  CHECK(d["scored_nodes"][0]["places"] == std::vector<int>{0, 7});
  CHECK(d["plan"]["walls"][0] == std::vector<double>{0, -1, 10, -1});
  CHECK(d["timing"]["seconds_per_step"][1] == json{"keypoint", 0.12});
  // The same data, the same bytes; written atomically to a path.
  CHECK(RenderReportHtml(data) == html);
  splintr::testing::TempDir dir;
  RenderReport(data, dir / "r.html");
  CHECK(Slurp(dir / "r.html") == html);
}

TEST_CASE("The report of a short run carries every node, frame, score and expectation, and repeats") {
  splintr::testing::TempDir dir;
  // Six stops of the boyd_floor1 loop: its first metres alias (false matches are likely).
  const std::string scenario = dir.Write("short.yaml", std::string("seed: 1\nworld: boyd_floor1\nroute: ") +
                                                           SPLINTR_SOURCE_DIR +
                                                           "/assets/routes/boyd_floor1_loop.yaml\nmax_stops: 6\n");
  const std::string run = dir / "run";
  const std::string cmd = std::string(SPLINTR_BIN_DIR) + "/splintr-sim run " + scenario + " --out " + run +
                          " >" + dir / "out.txt" + " 2>&1";
  const int status = std::system(cmd.c_str());
  INFO(Slurp(dir / "out.txt"));
  REQUIRE(WEXITSTATUS(status) == 0);
  CHECK(fs::exists(run + "/score_nodes.json"));

  // A false match beside the run's own (so the check below cannot pass vacuously), a
  // baseline and an expectation whose name must be escaped.
  json score = json::parse(Slurp(run + "/score.json"));
  score["false_matches"].push_back(
      {{"step", 5}, {"node", 0}, {"distance_m", 4.25}, {"step_xy", {5.25, 0.0}}, {"node_xy", {1.0, 0.0}}});
  std::ofstream(run + "/score.json") << score.dump(2);
  fs::create_directories(run + "/baselines/keypoint_only");
  json baseline = score;
  baseline["recall_at_100p"] = 0.125;
  std::ofstream(run + "/baselines/keypoint_only/score.json") << baseline.dump(2);
  std::ofstream(run + "/expectations.json")
      << R"([{"kind": "expect", "name": "R@100P >= 0.9 <script>", "wanted": 0.9, "measured": 0.0, "passed": false,)"
      << R"( "text": "R@100P 0.000 >= 0.900: FAILED"}, {"kind": "goal", "name": "min_edge_precision", "wanted": 0.95,)"
      << R"( "measured": 0.5, "passed": false, "text": "edge precision 0.500 >= 0.950: FAILED"}])";

  WriteReport(run, Boyd());
  const std::string html = Slurp(run + "/report.html");
  REQUIRE(html.rfind("<!DOCTYPE html>", 0) == 0);
  CHECK(SelfContained(html));
  CHECK(html.size() < 5u * 1024 * 1024);
  const json d = PageData(html);

  // The scores are score.json's: SPLINTR's with the extra false match, the run's second
  // profile (profiles: [thesis, verified] by default), then the baseline.
  REQUIRE(d["methods"].size() == 3);
  CHECK(d["methods"][0]["score"] == score);
  CHECK(d["methods"][1]["name"] == "SPLINTR verified");
  CHECK(d["methods"][1]["score"] == json::parse(Slurp(run + "/profiles/verified/score.json")));
  CHECK(d["methods"][2]["name"] == "keypoint_only");
  CHECK(d["methods"][2]["score"]["recall_at_100p"] == 0.125);
  // One map node per node of score.json, each with its scored view and its fingerprint's
  // five ridge descriptions.
  const int nodes = score["nodes"].get<int>();
  REQUIRE(nodes >= 1);
  REQUIRE(d["nodes"].size() == static_cast<size_t>(nodes));
  CHECK(d["scored_nodes"].size() == static_cast<size_t>(nodes));
  CHECK(d["map_source"] == "map.db");
  for (const json& n : d["nodes"]) {
    REQUIRE(n["fingerprints"].size() >= 1);
    CHECK(n["fingerprints"][0]["ridges"].size() == 5);
  }
  CHECK(Contains(html, "SIFT keypoints"));
  CHECK(Contains(html, "hue–saturation bins"));
  CHECK(Contains(html, "line pixels"));
  // Six steps, each with its truth, event and two views as JPEG data URIs.
  REQUIRE(d["steps"].size() == 6);
  CHECK(d["truth"].size() == 6);
  for (const json& s : d["steps"]) {
    CHECK(s["event"].is_object());
    CHECK(s["frames"].size() == 2);
  }
  CHECK(Count(html, "\"image\":\"data:image/jpeg;base64,") == 12);
  // The floor plan of boyd_floor1.
  CHECK(d["plan"]["world"] == "boyd_floor1");
  CHECK(d["plan"]["places"].size() == Boyd().truth.places.size());
  CHECK(d["plan"]["walls"].size() > 10);
  // Expectations and goals apart; the name with "<script>" cannot end the data's element.
  REQUIRE(d["expectations"].size() == 1);
  CHECK(d["expectations"][0]["name"] == "R@100P >= 0.9 <script>");
  REQUIRE(d["goals"].size() == 1);
  CHECK(d["goals"][0]["name"] == "min_edge_precision");
  CHECK(Count(html, "<script") == 2);
  CHECK(d["timing"].is_object());
  CHECK(Contains(d["scenario_yaml"].get<std::string>(), "max_stops: 6"));

  // Same run directory, same bytes.
  WriteReport(run, Boyd());
  CHECK(Slurp(run + "/report.html") == html);
}

// A hand-written run: four steps, three nodes, no map.db (structure from events.jsonl).
void WriteSmallRun(const splintr::testing::TempDir& dir) {
  const sim::World& w = Boyd();
  auto truth = [&](int step, double x, double y) {
    return json(StepTruth{step, step, x, y, 0.0, w.truth.NearestPlace(x, y), false}).dump();
  };
  // Node 1 is created 7 m from node 0: the scorer lists both edges between them as wrong;
  // node 2, 1 m from node 1, is joined to it by a correct edge.
  dir.Write("truth.jsonl", truth(0, 1, 0) + "\n" + truth(1, 8, 0) + "\n" + truth(2, 3, 0) + "\n" + truth(3, 9, 0) + "\n");
  dir.Write("events.jsonl",
            R"({"step":0,"decision":"first_node","node":0,"created":[0],"edges":[],"scores":[]})"
            "\n"
            R"({"step":1,"decision":"stepped_off_path","node":1,"created":[1],"edges":[{"from":0,"to":1,"kind":"travel"}],)"
            R"("scores":[{"node":0,"total":0.5,"match":false,"ridges":{"color":0.9,"text":null}}]})"
            "\n"
            R"({"step":2,"decision":"loop_closed","node":0,"created":[],"edges":[{"from":1,"to":0,"kind":"loop_closure"}],)"
            R"("scores":[{"node":0,"total":0.8,"match":true,"ridges":{"color":0.95,"text":null}}]})"
            "\n"
            R"({"step":3,"decision":"new_node","node":2,"created":[2],"edges":[{"from":1,"to":2,"kind":"travel"}],"scores":[]})"
            "\n");
  Score s;
  s.steps = 4, s.nodes = 3, s.edges = 3, s.matches = 1, s.correct = 0, s.precision = 0.0;
  s.false_matches = {{2, 0, 2.0, 3.0, 0.0, 1.0, 0.0}};
  s.pr_curve = {{0.8, 0.0, 0.0}};
  s.edges_scored = 3, s.edges_correct = 1, s.edge_precision = 1.0 / 3;
  s.wrong_edges = {{0, 1, w.truth.NearestPlace(1, 0), w.truth.NearestPlace(8, 0)},
                   {1, 0, w.truth.NearestPlace(8, 0), w.truth.NearestPlace(1, 0)}};
  dir.Write("score.json", json(s).dump(2));
}

// The common::InputError WriteReport throws for `dir` (the test fails when there is none).
common::InputError ReportError(const std::string& dir) {
  try {
    WriteReport(dir, Boyd());
  } catch (const common::InputError& e) {
    return e;
  }
  FAIL("no common::InputError");
  return common::InputError("", "", "", "");
}

TEST_CASE("The report survives missing optional files and names a corrupt one") {
  splintr::testing::TempDir dir;
  WriteSmallRun(dir);

  SECTION("no map.db, scenario.yaml, timing.json, score_nodes.json or frames: the map comes from the events") {
    WriteReport(dir.path(), Boyd());
    const std::string html = Slurp(dir / "report.html");
    CHECK(SelfContained(html));
    const json d = PageData(html);
    REQUIRE(d["nodes"].size() == 3);
    CHECK(d["map_source"] == "events.jsonl");
    // Step 2's loop closure put the robot at node 0: a visit of node 0.
    CHECK(d["nodes"][0]["absorbed_steps"] == std::vector<int>{2});
    CHECK(d["edges"].size() == 3);
    CHECK(d["methods"][0]["score"]["wrong_edges"].size() == 2);
    CHECK(d["nodes"][0]["fingerprints"].empty());
    CHECK(d["timing"].is_null());
    CHECK(d["steps"].size() == 4);
    CHECK(d["steps"][0]["frames"].empty());
    const std::string notes = d["notes"].dump();
    CHECK(Contains(notes, "map.db is missing"));
    CHECK(Contains(notes, "score_nodes.json is missing"));
    CHECK(Contains(notes, "No frames were recorded"));
  }
  SECTION("nothing but score.json") {
    for (const char* f : {"truth.jsonl", "events.jsonl"}) fs::remove(dir / f);
    WriteReport(dir.path(), Boyd());
    const json d = PageData(Slurp(dir / "report.html"));
    CHECK(d["nodes"].empty());
    CHECK(Contains(d["notes"].dump(), "no map to draw"));
  }
  SECTION("a corrupt score.json is an common::InputError naming it") {
    dir.Write("score.json", "{\"nodes\": 2, ");
    CHECK(ReportError(dir.path()).file() == dir / "score.json");
    CHECK_FALSE(fs::exists(dir / "report.html"));
  }
  SECTION("a score.json without its node count is an common::InputError naming the field") {
    dir.Write("score.json", "{\"steps\": 3}");
    const common::InputError e = ReportError(dir.path());
    CHECK(e.file() == dir / "score.json");
    CHECK(e.field() == "nodes");
  }
  SECTION("a baseline's bad score.json is an common::InputError naming it and the record") {
    fs::create_directories(dir / "baselines/colour_only");
    json bad = json::parse(Slurp(dir / "score.json"));
    bad["false_matches"][0].erase("node_xy");
    dir.Write("baselines/colour_only/score.json", bad.dump());
    const common::InputError e = ReportError(dir.path());
    CHECK(e.file() == dir / "baselines/colour_only/score.json");
    CHECK(e.field() == "false_matches[0].node_xy");
  }
  SECTION("a missing score.json is an common::InputError naming it") {
    fs::remove(dir / "score.json");
    CHECK_THROWS_AS(WriteReport(dir.path(), Boyd()), common::InputError);
  }
  SECTION("a corrupt line of events.jsonl is an common::InputError naming the file and line") {
    dir.Write("events.jsonl", "{\"step\":0}\n{\"step\":1,\n");
    CHECK(ReportError(dir.path()).file() == dir / "events.jsonl:2");
  }
}

}  // namespace
}  // namespace testbed
