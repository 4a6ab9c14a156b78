// `splintr train-vocabulary` end to end (issue 15): synthetic place images in, a vocabulary
// file out, the same bytes every run; bad input is one stderr line naming it, exit 2.
#include <string>

#include <catch2/catch.hpp>
#include <opencv2/imgcodecs.hpp>

#include "../support/run_tool.h"
#include "../support/temp_dir.h"
#include "splintr/synthetic.h"

namespace {

using splintr::testing::TempDir;

splintr::testing::ToolResult Splintr(const std::string& args, const TempDir& dir) {
  return splintr::testing::RunTool(std::string(SPLINTR_BIN_DIR) + "/splintr " + args, dir);
}

int Lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

// Four 320x240 places in dir/images/.
std::string WriteImages(const TempDir& dir) {
  const std::string folder = dir / "images";
  std::filesystem::create_directories(folder);
  for (int i = 0; i < 4; ++i) {
    cv::imwrite(folder + "/place_" + std::to_string(i) + ".png", splintr::synthetic::Place({320, 240}, 70 + i));
  }
  return folder;
}

TEST_CASE("train-vocabulary writes the same file twice and reports it") {
  const TempDir dir;
  const std::string images = WriteImages(dir);
  const auto a = Splintr("train-vocabulary " + images + " --out " + (dir / "a.voc") + " --set vocabulary.depth=2", dir);
  INFO(a.err);
  REQUIRE(a.code == 0);
  CHECK_THAT(a.out, Catch::Contains("wrote") && Catch::Contains("4 images"));
  const auto b = Splintr("train-vocabulary " + images + " --out " + (dir / "b.voc") +
                             " --set vocabulary.depth=2 --set vocabulary.threads=1",
                         dir);
  REQUIRE(b.code == 0);
  const std::string bytes = splintr::testing::Slurp(dir / "a.voc");
  CHECK(bytes.substr(0, 8) == "SPLVOCAB");
  CHECK(bytes == splintr::testing::Slurp(dir / "b.voc"));
}

TEST_CASE("train-vocabulary: bad input is one line naming it, exit 2") {
  const TempDir dir;
  const std::string images = WriteImages(dir);
  const std::string out = " --out " + (dir / "x.voc");
  struct Case {
    std::string args, needle;
  };
  const std::string garbage = dir.Write("garbage.png", "not a png");
  for (const Case& c : {
           Case{dir / "missing.png" + out, "missing.png"},
           Case{garbage + " " + images + out, "garbage.png"},
           Case{images + out + " --set vocabulary.branching=1", "branching = 1"},
           Case{images + out + " --set vocabulary.nope=3", "vocabulary.nope"},
           Case{images + out + " --set depth=3", "depth=3"},
           Case{images + " --out " + (dir / "no/such/dir/x.voc"), "no/such/dir"},
           Case{images + "/place_0.png" + out, "at least two images"},
       }) {
    INFO(c.args);
    const auto r = Splintr("train-vocabulary " + c.args, dir);
    CHECK(r.code == 2);
    CHECK(Lines(r.err) == 1);
    CHECK_THAT(r.err, Catch::Contains("error") && Catch::Contains(c.needle));
  }
  CHECK_FALSE(std::filesystem::exists(dir / "x.voc"));
}

}  // namespace
