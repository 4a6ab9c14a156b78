#include <filesystem>
#include <fstream>
#include <sstream>

#include <catch2/catch.hpp>

#include "../../support/temp_dir.h"
#include "scripted.h"
#include "common/errors.h"
#include "splintr/slam/graphviz.h"

namespace splintr::slam {
namespace {

using testing::RunTo;
using testing::Scripted;

std::string Line(const std::string& dot, const std::string& start) {
  std::istringstream in(dot);
  std::string l;
  while (std::getline(in, l)) {
    if (l.rfind(start, 0) == 0) return l;
  }
  return "";
}

TEST_CASE("DOT in the thesis's style: red diamond, blue SLL candidates, dashed loop edges") {
  Scripted s;
  s.Set(6, 2, 0.9);   // loop closure 5 -> 2
  s.Set(8, 0, 0.8);   // SLL over 0 and 3 ...
  s.Set(8, 3, 0.8);
  SlamState st;
  RunTo(6, SlamOptions{}, s, &st);
  std::string dot = MapToDot(st);
  CHECK(Line(dot, "2[").find("shape=diamond, style=filled, fillcolor=red") != std::string::npos);
  CHECK(Line(dot, "5->2 ").find("style=dashed") != std::string::npos);
  CHECK(Line(dot, "0->1 ").find("style=dashed") == std::string::npos);
  // Step 7 matches nothing (a new node off 2); step 8 looks like 0 and 3: SLL.
  RunTo(8, SlamOptions{}, s, &st);
  REQUIRE(st.belief.behaviour == Behaviour::kSequenceLocalization);
  dot = MapToDot(st);
  CHECK(Line(dot, "0[").find("fillcolor=lightblue") != std::string::npos);
  CHECK(Line(dot, "3[").find("fillcolor=lightblue") != std::string::npos);
  CHECK(Line(dot, "6[").find("fillcolor=red") != std::string::npos);
  ::splintr::testing::TempDir dir;
  WriteDot(st, dir / "map.dot");
  RenderDot(dir / "map.dot", dir / "map.svg", "svg");
  std::ifstream in(dir / "map.svg");
  std::stringstream svg;
  svg << in.rdbuf();
  CHECK(svg.str().find("<svg") != std::string::npos);
  CHECK_THROWS_AS(RenderDot(dir / "missing.dot", dir / "x.svg", "svg"), common::InputError);
}

TEST_CASE("a map Graphviz cannot route with curved edges is drawn with straight ones", "[slam][graphviz]") {
  // A generated building's keypoint_only map (79 edges) on which Debian 12's Graphviz 2.43
  // aborts in neato's spline router (heap corruption) whatever the seed of the run.
  const std::string dot = std::string(SPLINTR_SOURCE_DIR) + "/tests/data/graphviz/neato_spline_abort.dot";
  ::splintr::testing::TempDir dir;
  RenderDot(dot, dir / "map.svg", "svg");
  std::ifstream in(dir / "map.svg");
  std::stringstream svg;
  svg << in.rdbuf();
  CHECK(svg.str().find("<svg") != std::string::npos);
  CHECK(svg.str().find("<title>63&#45;&gt;64</title>") != std::string::npos);  // its last edge is drawn
  // Nothing but the SVG is left beside it (the temporary and dot's stderr are removed).
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) files += e.is_regular_file();
  CHECK(files == 1);
}

}  // namespace
}  // namespace splintr::slam
