// `splintr train-cascade` and `splintr eval-cascade` end to end as child processes, and their
// one-line errors with exit code 2 on bad input.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "../../support/run_tool.h"
#include "../../support/temp_dir.h"
#include "synth.h"

namespace {

using splintr::testing::Slurp;
using splintr::testing::TempDir;

using Result = splintr::testing::ToolResult;

Result Splintr(const std::string& args, const TempDir& dir) {
  return splintr::testing::RunTool(std::string(SPLINTR_BIN_DIR) + "/splintr " + args, dir);
}

int Lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

// Exit 2 with one line on stderr that contains every one of `parts`.
void ExpectInputError(const Result& r, const std::vector<std::string>& parts) {
  INFO("stderr: " << r.err);
  CHECK(r.code == 2);
  CHECK(Lines(r.err) == 1);
  for (const std::string& p : parts) CHECK(r.err.find(p) != std::string::npos);
}

}  // namespace

TEST_CASE("splintr train-cascade and eval-cascade run end to end", "[cascade][cli]") {
  const TempDir dir;
  splintr::cascade::testing::WriteTrainingSet(dir.path(), {16, 16}, 120, 15, {120, 90}, 55);
  const std::string xml = dir / "c.xml";
  const Result t = Splintr("train-cascade --vec " + dir / "pos.vec" + " --bg " + dir / "bg.txt" +
                               " --window 16x16 --stages 2 --num-pos 100 --num-neg 100 --seed 1 --out " + xml,
                           dir);
  INFO("stderr: " << t.err);
  REQUIRE(t.code == 0);
  CHECK(t.err.find("stage 1/2") != std::string::npos);
  CHECK(t.out.find("wrote " + xml) != std::string::npos);
  REQUIRE(std::filesystem::exists(xml));

  // Held-out frames with ground truth.
  const TempDir frames;
  cv::RNG rng(77);
  std::string info;
  for (int i = 0; i < 4; ++i) {
    cv::Rect box;
    cv::imwrite(frames / ("f" + std::to_string(i) + ".png"),
                splintr::cascade::testing::FrameWithObject({120, 90}, 16, 28, rng, &box));
    info += "f" + std::to_string(i) + ".png 1 " + std::to_string(box.x) + " " + std::to_string(box.y) + " " +
            std::to_string(box.width) + " " + std::to_string(box.height) + "\n";
  }
  frames.Write("info.dat", info);
  const std::string json = dir / "eval.json";
  const Result e = Splintr("eval-cascade --cascade " + xml + " --frames " + frames.path() + " --object cross --json " + json, dir);
  INFO("stderr: " << e.err);
  REQUIRE(e.code == 0);
  CHECK(e.out.find("recall") != std::string::npos);
  CHECK(e.out.find("cross") != std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(Slurp(json));
  CHECK(j["frames"] == 4);
  CHECK(j["objects"] == 4);
  CHECK(j.contains("recall"));
  CHECK(j.contains("precision"));
  CHECK(j.contains("fp_per_frame"));

  // The same frames with every object moved to ignore.dat: a detection on an ignored
  // instance is neither a true nor a false positive.
  std::string none, ignored;
  for (int i = 0; i < 4; ++i) none += "f" + std::to_string(i) + ".png 0\n";
  frames.Write("info.dat", none);
  frames.Write("ignore.dat", info);
  const Result g = Splintr("eval-cascade --cascade " + xml + " --frames " + frames.path() + " --json " + json, dir);
  REQUIRE(g.code == 0);
  const nlohmann::json k = nlohmann::json::parse(Slurp(json));
  CHECK(k["objects"] == 0);
  CHECK(k["true_positives"] == 0);
  CHECK(k["ignored_detections"].get<int>() >= j["true_positives"].get<int>());
  CHECK(k["detections"].get<int>() == j["detections"].get<int>() - k["ignored_detections"].get<int>());
  CHECK(k["fp_per_frame"].get<double>() <= j["fp_per_frame"].get<double>() + 1e-12);
}

TEST_CASE("splintr train-cascade and eval-cascade exit 2 with one line on bad input", "[cascade][cli]") {
  const TempDir dir;
  splintr::cascade::testing::WriteTrainingSet(dir.path(), {16, 16}, 20, 2, {60, 60}, 56);
  const std::string base = "train-cascade --vec " + dir / "pos.vec" + " --bg " + dir / "bg.txt" + " --out " + dir / "o.xml";

  ExpectInputError(Splintr(base + " --window 16by16", dir), {"--window", "16by16"});
  ExpectInputError(Splintr(base + " --window 16x16 --min-hit-rate 1.5", dir), {"min_hit_rate", "1.5"});
  ExpectInputError(Splintr(base + " --window 16x16 --mode diagonal", dir), {"mode", "diagonal"});
  ExpectInputError(Splintr(base + " --window 16x16 --max-depth 3", dir), {"max_depth"});
  // The .vec holds 16x16 samples: another window does not match its vecsize.
  ExpectInputError(Splintr(base + " --window 20x20", dir), {"pos.vec", "vecsize", "256"});
  ExpectInputError(Splintr("train-cascade --vec " + dir / "none.vec" + " --bg " + dir / "bg.txt" + " --window 16x16 --out " +
                               dir / "o.xml",
                           dir),
                   {"none.vec"});
  const std::string vec = Slurp(dir / "pos.vec");
  dir.Write("short.vec", vec.substr(0, vec.size() / 2));
  ExpectInputError(Splintr("train-cascade --vec " + dir / "short.vec" + " --bg " + dir / "bg.txt" +
                               " --window 16x16 --out " + dir / "o.xml",
                           dir),
                   {"short.vec", "size"});
  dir.Write("bad_bg.txt", "bg/0.png\nbg/missing.png\n");
  ExpectInputError(Splintr("train-cascade --vec " + dir / "pos.vec" + " --bg " + dir / "bad_bg.txt" +
                               " --window 16x16 --out " + dir / "o.xml",
                           dir),
                   {"bad_bg.txt:2", "missing.png"});
  dir.Write("t.yaml", "num_neg: -4\n");
  ExpectInputError(Splintr(base + " --window 16x16 --config " + dir / "t.yaml", dir), {"t.yaml", "num_neg"});
  CHECK_FALSE(std::filesystem::exists(dir / "o.xml"));

  // eval-cascade: malformed XML, a folder without info.dat.
  cv::imwrite(dir / "a.png", cv::Mat(30, 30, CV_8UC1, cv::Scalar(1)));
  dir.Write("info.dat", "a.png 0\n");
  const std::string bad_xml = dir.Write("bad.xml", "<?xml version=\"1.0\"?>\n<opencv_storage><cascade><stageType>");
  ExpectInputError(Splintr("eval-cascade --cascade " + bad_xml + " --frames " + dir.path(), dir), {"bad.xml"});
  const TempDir empty;
  dir.Write("ok.xml", "<?xml version=\"1.0\"?>\n<opencv_storage></opencv_storage>\n");
  ExpectInputError(Splintr("eval-cascade --cascade " + dir / "ok.xml" + " --frames " + empty.path(), dir), {"ok.xml"});
}
