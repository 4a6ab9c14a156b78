#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <yaml-cpp/yaml.h>

#include "../support/run_tool.h"
#include "../support/temp_dir.h"
#include "common/lock.h"
#include "splintr/synthetic.h"

namespace {

using Result = splintr::testing::ToolResult;

// Runs `splintr ARGS`, capturing stdout and stderr.
Result Splintr(const std::string& args, const splintr::testing::TempDir& dir) {
  return splintr::testing::RunTool(std::string(SPLINTR_BIN_DIR) + "/splintr " + args, dir);
}

int Lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

// Two images of one place and one of another, written into `dir`.
void WriteScenes(const splintr::testing::TempDir& dir) {
  namespace syn = splintr::synthetic;
  const cv::Mat a = syn::Place({640, 480}, 31);
  cv::imwrite(dir / "a.png", a);
  cv::imwrite(dir / "a2.png", syn::Revisit(a, 8, 4, 2.0, 1.0, 1.0, 3));
  cv::imwrite(dir / "b.png", syn::Place({640, 480}, 32));
  cv::imwrite(dir / "logo.png", syn::TexturedPatch({120, 100}, 5));
}

TEST_CASE("fingerprint --json holds the documented keys and -o saves a loadable file") {
  splintr::testing::TempDir dir;
  WriteScenes(dir);
  const Result r = Splintr("fingerprint " + dir / "a.png" + " " + dir / "b.png" + " --json -o " + dir / "ab.fng", dir);
  REQUIRE(r.code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key : {"keypoint_count", "objects", "object_names", "line_count", "line_pixel_count", "text"}) {
    CHECK(j.contains(key));
  }
  CHECK(j["keypoint_count"].get<int>() > 50);
  // The saved fingerprint compares with itself at 1 in every ridge that has features.
  const Result self = Splintr("compare " + dir / "ab.fng" + " " + dir / "ab.fng" + " --json", dir);
  REQUIRE(self.code == 0);
  CHECK(nlohmann::json::parse(self.out)["total"].get<double>() == Approx(1.0));
}

TEST_CASE("fingerprint --text-dump shows what the text ridge read, where, and from which sub-image") {
  splintr::testing::TempDir dir;
  // A plain wall with a dark plate reading "ROOM 214".
  cv::Mat wall(480, 640, CV_8UC3, cv::Scalar(190, 195, 200));
  cv::rectangle(wall, cv::Rect(220, 180, 250, 90), cv::Scalar(70, 40, 20), cv::FILLED);
  cv::putText(wall, "ROOM 214", {255, 240}, cv::FONT_HERSHEY_DUPLEX, 1.2, cv::Scalar(245, 245, 245), 2, cv::LINE_AA);
  cv::imwrite(dir / "sign.png", wall);
  const Result fp = Splintr("fingerprint " + dir / "sign.png" + " --json --text-dump " + dir / "dump", dir);
  REQUIRE(fp.code == 0);
  const nlohmann::json summary = nlohmann::json::parse(fp.out);
  std::ifstream in(dir / "dump/text.json");
  REQUIRE(in.good());
  const nlohmann::json dump = nlohmann::json::parse(in);
  // The same sentences as the fingerprint's text ridge.
  CHECK(dump["sentences"] == summary["text"]);
  REQUIRE(!dump["sentences"].empty());
  // The detection picture is the scene; every sub-image listed exists and was read.
  const cv::Mat detection = cv::imread(dir / "dump/detection.png");
  CHECK(detection.size() == wall.size());
  int with_sentence = 0;
  for (const nlohmann::json& b : dump["blobs"]) {
    if (b.contains("image")) {
      CHECK(b["characters_kept"].get<int>() > 0);
      CHECK(!cv::imread(dir / ("dump/" + b["image"].get<std::string>()), cv::IMREAD_GRAYSCALE).empty());
    }
    if (b["sentences"].get<int>() > 0) {
      ++with_sentence;
      // The reading it kept holds one of the sentences.
      const std::string used = b["rotated_kept"].get<bool>() ? b["raw_rotated"] : b["raw"];
      bool holds = false;
      for (const nlohmann::json& sentence : dump["sentences"]) {
        holds = holds || used.find(sentence.get<std::string>()) != std::string::npos;
      }
      CHECK(holds);
    }
  }
  CHECK(with_sentence >= 1);
  // A directory that holds files is refused: one line, exit 2, nothing overwritten.
  const Result again = Splintr("fingerprint " + dir / "sign.png" + " --text-dump " + dir / "dump", dir);
  CHECK(again.code == 2);
  CHECK(Lines(again.err) == 1);
  CHECK(again.err.find("--text-dump") != std::string::npos);
}

TEST_CASE("compare --json: a revisit matches, another place does not") {
  splintr::testing::TempDir dir;
  WriteScenes(dir);
  const Result same = Splintr("compare " + dir / "a2.png" + " " + dir / "a.png" + " --json", dir);
  const Result diff = Splintr("compare " + dir / "b.png" + " " + dir / "a.png" + " --json", dir);
  REQUIRE(same.code == 0);
  REQUIRE(diff.code == 0);
  const nlohmann::json js = nlohmann::json::parse(same.out), jd = nlohmann::json::parse(diff.out);
  for (const char* key : {"total", "match", "warnings", "ridges"}) CHECK(js.contains(key));
  for (const char* ridge : {"keypoint", "object", "text", "color", "lines"}) {
    INFO(ridge);
    CHECK(js["ridges"].contains(ridge));
    CHECK(js["ridges"][ridge].contains("similarity"));
    CHECK(js["ridges"][ridge].contains("weight"));
  }
  CHECK(js["ridges"]["object"]["similarity"].is_null());
  CHECK(js["match"].get<bool>());
  CHECK_FALSE(jd["match"].get<bool>());
  CHECK(js["total"].get<double>() > jd["total"].get<double>() + 0.2);
  // The thesis-style text report.
  const Result text = Splintr("compare " + dir / "a2.png" + " " + dir / "a.png" + " --threshold 0.99", dir);
  CHECK(text.out.find("sim_key: [") != std::string::npos);
  CHECK(text.out.find("NO MATCH (threshold 0.99)") != std::string::npos);
}

TEST_CASE("fingerprint --object puts a recognised object into the acronym") {
  splintr::testing::TempDir dir;
  WriteScenes(dir);
  cv::Mat scene = splintr::synthetic::Place({640, 480}, 31);
  splintr::synthetic::PasteWarped(scene, cv::imread(dir / "logo.png"), {300, 200}, 20, 0.8);
  cv::imwrite(dir / "with_logo.png", scene);
  const Result r = Splintr("fingerprint " + dir / "with_logo.png" + " --json --object 'IAI logo=" + dir / "logo.png" + "'", dir);
  REQUIRE(r.code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK(j["objects"] == "I");
  CHECK(j["object_names"] == nlohmann::json::array({"IAI logo"}));
}

TEST_CASE("config --dump prints the full defaults and reloads") {
  splintr::testing::TempDir dir;
  const Result r = Splintr("config --dump", dir);
  REQUIRE(r.code == 0);
  const YAML::Node y = YAML::Load(r.out);
  CHECK(y["compare"]["threshold"].as<double>() == 0.7);
  CHECK(y["ridges"]["color"]["hue_bins"].as<int>() == 30);
  const std::string cfg = dir.Write("c.yaml", r.out);
  const Result again = Splintr("config --dump --config " + cfg, dir);
  CHECK(again.out == r.out);
}

TEST_CASE("Bad input: one line naming the file or value, exit code 2") {
  splintr::testing::TempDir dir;
  WriteScenes(dir);
  struct Case {
    std::string args, expect;
  };
  const std::string bad_yaml = dir.Write("bad.yaml", "compare: {threshold: [\n");
  const std::string range_yaml = dir.Write("range.yaml", "ridges:\n  lines:\n    canny_low: -5\n");
  const std::string unknown_yaml = dir.Write("unknown.yaml", "ridges:\n  keypoint:\n    sigmaa: 1.6\n");
  const std::string corrupt = dir.Write("corrupt.fng", std::string("SPLINTRF\x01\0\0\0garbage-garbage", 23));
  const std::string not_image = dir.Write("notimage.png", "this is not a png");
  const Case cases[] = {
      {"compare " + dir / "missing.png" + " " + dir / "a.png", "missing.png"},
      {"compare " + not_image + " " + dir / "a.png", "notimage.png"},
      {"compare " + corrupt + " " + dir / "a.png", "corrupt.fng"},
      {"compare " + dir / "a.png" + " " + dir / "b.png" + " --config " + bad_yaml, "bad.yaml"},
      {"compare " + dir / "a.png" + " " + dir / "b.png" + " --config " + range_yaml, "canny_low"},
      {"compare " + dir / "a.png" + " " + dir / "b.png" + " --config " + unknown_yaml, "sigmaa"},
      {"compare " + dir / "a.png" + " " + dir / "b.png" + " --threshold 1.5", "1.5"},
      {"fingerprint " + dir / "a.png" + " --object nameonly", "nameonly"},
      {"fingerprint " + dir / "a.png" + " --object 'x=" + dir / "nothere.png" + "'", "nothere.png"},
      {"fingerprint " + dir / "a.png" + " --cascade 'x=" + not_image + "'", "notimage.png"},
      {"fingerprint " + dir / "a.png" + " --hi " + dir / "a.png" + " --hi " + dir / "b.png", "hi"},
      {"fingerprint " + dir / "a.png" + " -o /nonexistent-dir/x.fng", "/nonexistent-dir/x.fng"},
      {"frobnicate", "frobnicate"},
  };
  for (const Case& c : cases) {
    INFO(c.args);
    const Result r = Splintr(c.args, dir);
    CHECK(r.code == 2);
    // One line, ours: the libraries' own lines are folded into it (issue 14).
    INFO("stderr: " << r.err);
    CHECK(Lines(r.err) == 1);
    CHECK(r.err.rfind("splintr: ", 0) == 0);
    CHECK(r.err.find(c.expect) != std::string::npos);
  }
}

using splintr::testing::Slurp;

// Six distinct places, then the first two revisited: a steps file of `lines` lines.
std::string WriteSequence(const splintr::testing::TempDir& dir, int lines) {
  namespace syn = splintr::synthetic;
  std::string steps;
  for (int i = 0; i < 8; ++i) {
    const int place = i % 6;
    cv::Mat l = syn::Place({640, 480}, 400 + 2 * place), r = syn::Place({640, 480}, 401 + 2 * place);
    if (i >= 6) {
      l = syn::Revisit(l, 9, -5, 2.0, 1.02, 1.5, i);
      r = syn::Revisit(r, -7, 4, -1.5, 0.98, 1.5, 10 + i);
    }
    char ln[32], rn[32];
    std::snprintf(ln, sizeof(ln), "s%d_l.png", i);
    std::snprintf(rn, sizeof(rn), "s%d_r.png", i);
    cv::imwrite(dir / ln, l);
    cv::imwrite(dir / rn, r);
    if (i < lines) steps += std::string(ln) + " " + rn + "   # step " + std::to_string(i) + "\n";
  }
  return dir.Write("steps" + std::to_string(lines) + ".txt", steps);
}

TEST_CASE("slam maps an image sequence, closes the loop, and is deterministic") {
  splintr::testing::TempDir dir;
  const std::string steps = WriteSequence(dir, 8);
  const Result r = Splintr("slam --steps " + steps + " --out " + dir / "run1", dir);
  REQUIRE(r.code == 0);
  CHECK(r.out.find("nodes: 6") != std::string::npos);
  CHECK(r.out.find("loop closures: 1") != std::string::npos);
  for (const char* f : {"map.db", "map.dot", "map.svg", "events.jsonl", "config.yaml", "summary.json"}) {
    INFO(f);
    CHECK(std::filesystem::exists(dir / ("run1/" + std::string(f))));
  }
  const std::string events = Slurp(dir / "run1/events.jsonl");
  CHECK(Lines(events) == 8);
  CHECK(Slurp(dir / "run1/map.svg").find("<svg") != std::string::npos);
  const nlohmann::json last = nlohmann::json::parse(events.substr(events.rfind('\n', events.size() - 2) + 1));
  CHECK(last["decision"] == "path_followed");
  CHECK(last["node"] == 1);
  // The same input gives the same map and events, byte for byte.
  REQUIRE(Splintr("slam --steps " + steps + " --out " + dir / "run2", dir).code == 0);
  CHECK(Slurp(dir / "run2/events.jsonl") == events);
  CHECK(Slurp(dir / "run2/map.dot") == Slurp(dir / "run1/map.dot"));
  // A run cut short and resumed ends where the whole run ended.
  REQUIRE(Splintr("slam --steps " + WriteSequence(dir, 5) + " --out " + dir / "run3", dir).code == 0);
  REQUIRE(Splintr("slam --steps " + steps + " --out " + dir / "run3 --resume", dir).code == 0);
  CHECK(Slurp(dir / "run3/events.jsonl") == events);
  CHECK(Slurp(dir / "run3/map.dot") == Slurp(dir / "run1/map.dot"));
  // Localizing the revisits in the finished map: found at nodes 0 and 1, the map untouched.
  const std::string revisits = dir.Write("revisits.txt", "s6_l.png s6_r.png\ns7_l.png s7_r.png\n");
  const std::string map_before = Slurp(dir / "run1/map.db");
  const Result loc = Splintr("slam --localize --map " + dir / "run1/map.db" + " --steps " + revisits + " --out " + dir / "loc", dir);
  REQUIRE(loc.code == 0);
  const std::string loc_events = Slurp(dir / "loc/events.jsonl");
  REQUIRE(Lines(loc_events) == 2);
  const nlohmann::json first = nlohmann::json::parse(loc_events.substr(0, loc_events.find('\n')));
  CHECK(first["decision"] == "loop_closed");
  CHECK(first["node"] == 0);
  CHECK(first["step"] == 8);
  CHECK(Slurp(dir / "run1/map.db") == map_before);
}

TEST_CASE("slam: bad steps files and maps give one line and exit 2") {
  splintr::testing::TempDir dir;
  WriteScenes(dir);
  const std::string missing = dir.Write("missing.txt", "a.png b.png\nnothere.png\n");
  const std::string empty = dir.Write("empty.txt", "# nothing\n\n");
  const std::string ok = dir.Write("ok.txt", "a.png\n");
  const std::string junk = dir.Write("junk.db", std::string(3000, 'j'));
  const std::string bad_slam = dir.Write("bad_slam.yaml", "slam: {top_k: 0}\n");
  struct Case {
    std::string args, expect;
  } cases[] = {
      {"slam --steps " + missing + " --out " + dir / "o", "missing.txt:2"},
      {"slam --steps " + empty + " --out " + dir / "o", "no steps"},
      {"slam --steps " + dir / "absent.txt" + " --out " + dir / "o", "absent.txt"},
      {"slam --steps " + ok + " --out " + dir / "o --map " + junk, "junk.db"},
      {"slam --steps " + ok + " --out " + dir / "o --config " + bad_slam, "top_k"},
      {"slam --steps " + ok, "--out"},
  };
  for (const Case& c : cases) {
    INFO(c.args);
    const Result r = Splintr(c.args, dir);
    CHECK(r.code == 2);
    CHECK(Lines(r.err) == 1);
    CHECK(r.err.find(c.expect) != std::string::npos);
  }
}

TEST_CASE("slam --out: the root, an existing file and a directory another run holds are refused, exit 2") {
  splintr::testing::TempDir dir;
  WriteScenes(dir);
  const std::string ok = dir.Write("ok.txt", "a.png\n");
  const std::string file = dir.Write("a_file", "user data");
  const common::OutputDirLock held(dir / "busy");  // as a running `splintr slam` would hold it
  struct Case {
    std::string out, expect;
  } cases[] = {
      {"/", "file-system root"},
      {file, "not a directory"},
      {dir / "busy", "locked by pid " + std::to_string(::getpid())},
  };
  for (const Case& c : cases) {
    INFO(c.out);
    const Result r = Splintr("slam --steps " + ok + " --out " + c.out, dir);
    CHECK(r.code == 2);
    CHECK(Lines(r.err) == 1);
    CHECK(r.err.find(c.expect) != std::string::npos);
  }
  CHECK(Slurp(file) == "user data");
  CHECK_FALSE(std::filesystem::exists(dir / "busy/map.db"));
}

TEST_CASE("Every subcommand has --help") {
  splintr::testing::TempDir dir;
  for (const char* sub : {"", "fingerprint ", "compare ", "config ", "slam ", "fit-weights "}) {
    INFO(sub);
    const Result r = Splintr(std::string(sub) + "--help", dir);
    CHECK(r.code == 0);
    CHECK(r.out.find("--help") != std::string::npos);
  }
}

TEST_CASE("fit-weights fits a PAIRS file into a weights YAML that compare.weights_file loads") {
  splintr::testing::TempDir dir;
  // Same places score high in the keypoint ridge, different ones low, with some overlap.
  std::string pairs = "label,keypoint,object,lines,color,text\n";
  for (int i = 0; i < 40; ++i) {
    const double key = (i % 20) / 20.0;
    pairs += std::string(i < 20 ? (key > 0.2 ? "1" : "0") : (key > 0.8 ? "1" : "0")) + "," + std::to_string(key) +
             ",,0.5,0.5," + (i % 3 ? "0.7" : "") + "\n";
  }
  const std::string csv = dir.Write("pairs.csv", pairs);
  const Result r = Splintr("fit-weights " + csv + " --out " + dir / "weights.yaml", dir);
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(r.out.find("pairs: 40") != std::string::npos);
  CHECK(r.out.find("keypoint") != std::string::npos);
  const YAML::Node w = YAML::LoadFile(dir / "weights.yaml");
  CHECK(w["weights"]["keypoint"].as<double>() > 0);
  CHECK(w["fit"]["pairs"].as<int>() == 40);
  // The profile's comparison uses it.
  const std::string config = dir.Write("config.yaml", "compare: {weights_file: weights.yaml}\n");
  WriteScenes(dir);
  const Result c = Splintr("compare " + dir / "a.png" + " " + dir / "a2.png" + " --json --config " + config, dir);
  REQUIRE(c.code == 0);
  CHECK_FALSE(nlohmann::json::parse(c.out)["bias"].is_null());
  // A bad PAIRS line: one line naming the file and line, exit 2.
  const Result bad = Splintr("fit-weights " + dir.Write("bad.csv", "label,keypoint\n1,2.5\n") + " --out " + dir / "w.yaml", dir);
  CHECK(bad.code == 2);
  CHECK(bad.err.find("bad.csv:2") != std::string::npos);
  CHECK(Lines(bad.err) == 1);
}

}  // namespace
