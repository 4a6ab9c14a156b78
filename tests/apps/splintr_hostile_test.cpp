// Hostile input to `splintr` (issue 14), end to end: each case is exit 2 and exactly one line
// on stderr naming the file (or argument), the field and the value; no crash, no library's
// own lines before ours.
#include <sqlite3.h>

#include <fstream>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "../support/run_tool.h"
#include "../support/temp_dir.h"
#include "splintr/synthetic.h"

namespace {

using Result = splintr::testing::ToolResult;
using splintr::testing::TempDir;

Result Splintr(const std::string& args, const TempDir& dir) {
  return splintr::testing::RunTool(std::string(SPLINTR_BIN_DIR) + "/splintr " + args, dir);
}

// Exit 2 and one stderr line holding every one of `parts`.
void CheckOneLine(const Result& r, const std::vector<std::string>& parts) {
  INFO("stderr: " << r.err);
  CHECK(r.code == 2);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK(r.err.rfind("splintr: error: ", 0) == 0);
  for (const std::string& p : parts) CHECK(r.err.find(p) != std::string::npos);
}

TEST_CASE("compare --threshold and --average-keypoints out of range or not finite: exit 2") {
  TempDir dir;
  cv::imwrite(dir / "a.png", splintr::synthetic::Place({320, 240}, 3));
  const std::string a = dir / "a.png";
  for (const char* t : {"-0.5", "nan", "1.5", "inf"}) {
    INFO(t);
    CheckOneLine(Splintr("compare " + a + " " + a + " --threshold " + t, dir), {"<arguments>", "--threshold", "threshold = "});
  }
  for (const char* k : {"inf", "-3", "0", "nan"}) {
    INFO(k);
    CheckOneLine(Splintr("compare " + a + " " + a + " --average-keypoints " + k, dir),
                 {"<arguments>", "--average-keypoints", "average_keypoint_count = "});
  }
  // In range: accepted and used.
  const Result ok = Splintr("compare " + a + " " + a + " --threshold 0.5 --average-keypoints 100 --json", dir);
  REQUIRE(ok.code == 0);
  const nlohmann::json j = nlohmann::json::parse(ok.out);
  CHECK(j["threshold"].get<double>() == 0.5);
  CHECK(j["average_keypoints"].get<double>() == 100);
}

TEST_CASE("A config that is a scalar or a list, has a duplicate key or a list as a key: exit 2") {
  TempDir dir;
  const std::string scalar = dir.Write("scalar.yaml", "0.9\n");
  const std::string list = dir.Write("list.yaml", "- compare\n- ridges\n");
  const std::string dup = dir.Write("dup.yaml", "compare:\n  threshold: 0.9\n  threshold: 0.2\n");
  const std::string key = dir.Write("key.yaml", "compare:\n  ? [threshold]\n  : 0.9\n");
  CheckOneLine(Splintr("config --dump --config " + scalar, dir), {scalar + ":1", "'0.9'", "expected a mapping"});
  CheckOneLine(Splintr("config --dump --config " + list, dir), {list + ":1", "expected a mapping"});
  CheckOneLine(Splintr("config --dump --config " + dup, dir), {dup + ":3", "compare.threshold", "duplicate key"});
  CheckOneLine(Splintr("config --dump --config " + key, dir), {key + ":2", "<list>", "not a list or a mapping"});
}

TEST_CASE("Half a JPEG and a too-large image: one line naming the file, exit 2") {
  TempDir dir;
  std::vector<uchar> jpeg;
  REQUIRE(cv::imencode(".jpg", splintr::synthetic::Place({640, 480}, 4), jpeg));
  const std::string half = dir.Write("half.jpg", std::string(jpeg.begin(), jpeg.begin() + jpeg.size() / 2));
  CheckOneLine(Splintr("fingerprint " + half, dir), {half, "corrupt or truncated JPEG", "Premature end of JPEG file"});
  cv::imwrite(dir / "wide.png", cv::Mat(480, 40000, CV_8UC3, cv::Scalar(40, 80, 120)));
  CheckOneLine(Splintr("fingerprint " + dir / "wide.png", dir), {dir / "wide.png", "images.max_side", "40000x480"});
  // 60 views fused: the fused-scene width limit.
  cv::imwrite(dir / "v.png", splintr::synthetic::Place({640, 480}, 6));
  std::string views;
  for (int i = 0; i < 60; ++i) views += (i ? "," : "") + dir / "v.png";
  CheckOneLine(Splintr("compare " + views + " " + dir / "v.png", dir), {"images.max_fused_width", "'38400'", "60 views"});
}

TEST_CASE("An image libpng warns about but decodes: fingerprinted, nothing on stderr") {
  // scikit-image's astronaut.png carries an ICC profile libpng calls "known incorrect sRGB
  // profile"; the warning goes into the debug log, not before our output.
  const std::string photo = "/usr/lib/python3/dist-packages/skimage/data/astronaut.png";
  REQUIRE(std::ifstream(photo).good());  // python3-skimage (scripts/setup installs it)
  TempDir dir;
  const Result r = Splintr("fingerprint " + photo + " --config " +
                               dir.Write("fast.yaml", "ridges: {text: {enabled: false}, object: {enabled: false}}\n") +
                               " -o " + dir / "a.fng",
                           dir);
  INFO("stderr: " << r.err);
  CHECK(r.code == 0);
  CHECK(r.err.empty());
  CHECK(std::ifstream(dir / "a.fng").good());
}

// A short sequence of distinct places: steps file `name` of `lines` lines.
std::string Steps(const TempDir& dir, const std::string& name, int lines, int first_place = 0) {
  std::string text;
  for (int i = 0; i < lines; ++i) {
    const std::string image = "p" + std::to_string(first_place + i) + ".png";
    cv::imwrite(dir / image, splintr::synthetic::Place({320, 240}, 600 + first_place + i));
    text += image + "\n";
  }
  return dir.Write(name, text);
}

TEST_CASE("slam --resume: a steps file that differs from the mapped steps names the first differing line") {
  TempDir dir;
  const std::string cfg = dir.Write("fast.yaml", "ridges: {text: {enabled: false}}\n");
  const std::string first = Steps(dir, "first.txt", 3);
  REQUIRE(Splintr("slam --config " + cfg + " --steps " + first + " --out " + dir / "run", dir).code == 0);
  // Lines 1 and 2 as mapped, line 3 another image.
  std::string other = "p0.png\np1.png\n# a comment line\np7.png\n";
  Steps(dir, "unused.txt", 1, 7);
  const std::string changed = dir.Write("changed.txt", other);
  CheckOneLine(Splintr("slam --config " + cfg + " --steps " + changed + " --out " + dir / "run --resume", dir),
               {changed + ":4", "step 2", "'p7.png'", "differs from the step the map", "'p2.png'"});
  // Fewer steps than the map holds.
  const std::string shorter = dir.Write("short.txt", "p0.png\np1.png\n");
  CheckOneLine(Splintr("slam --config " + cfg + " --steps " + shorter + " --out " + dir / "run --resume", dir),
               {shorter, "already holds 3 steps"});
  // The same lines and more: resumes.
  Steps(dir, "more.txt", 5);
  CHECK(Splintr("slam --config " + cfg + " --steps " + dir / "more.txt" + " --out " + dir / "run --resume", dir).code == 0);
}

TEST_CASE("slam --resume on a map whose belief names a missing node: exit 2, not a crash") {
  TempDir dir;
  const std::string cfg = dir.Write("fast.yaml", "ridges: {text: {enabled: false}}\n");
  const std::string steps = Steps(dir, "steps.txt", 3);
  REQUIRE(Splintr("slam --config " + cfg + " --steps " + dir.Write("two.txt", "p0.png\np1.png\n") + " --out " +
                      dir / "run",
                  dir)
              .code == 0);
  sqlite3* db = nullptr;
  REQUIRE(sqlite3_open((dir / "run/map.db").c_str(), &db) == SQLITE_OK);
  REQUIRE(sqlite3_exec(db, "UPDATE state SET json = json_set(json, '$.current', 9999)", nullptr, nullptr, nullptr) ==
          SQLITE_OK);
  sqlite3_close(db);
  CheckOneLine(Splintr("slam --config " + cfg + " --steps " + steps + " --out " + dir / "run --resume", dir),
               {dir / "run/map.db", "state.current", "'9999'", "names a node the map does not have"});
}

}  // namespace
