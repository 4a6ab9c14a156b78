#include "splintr/line_ridge.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "../support/scenes.h"
#include "splintr/bytes.h"
#include "splintr/config.h"
#include "splintr/scene.h"
#include "splintr/synthetic.h"

namespace splintr {
namespace {

using testing::FusedOf;

double Part(const RidgeSimilarity& s, const std::string& name) {
  for (const auto& [n, v] : s.parts) {
    if (n == name) return v;
  }
  return -1;
}

TEST_CASE("Histograms of hand-placed lines") {
  LineRidge ridge;
  cv::Mat img(100, 300, CV_8UC3, cv::Scalar(0, 0, 255));  // pure red: hue 0, saturation 255
  // Two horizontal lines (0 deg) 100 px long and one vertical (90 deg) 99 px long.
  auto d = ridge.Histograms(img, {{0, 10, 100, 10}, {0, 20, 100, 20}, {5, 0, 5, 99}});
  CHECK(d->FeatureCount() == 3);
  CHECK(d->orientation().at<float>(0, 0) == Approx(2.0 / 3));
  CHECK(d->orientation().at<float>(0, 15) == Approx(1.0 / 3));  // 90 deg / 6 deg per bin
  CHECK(d->length().at<float>(0, static_cast<int>(100.0 / 255 * 115)) == Approx(2.0 / 3));
  CHECK(d->line_pixel_count() == 101 + 101 + 100);
  // Every sampled pixel is red: all colour mass in the (hue 0, saturation 31) bin.
  CHECK(d->color().at<float>(0, 31) == Approx(1.0));
}

TEST_CASE("Line segments are kept compactly and serialised exactly, whatever their coordinates") {
  LineRidge ridge;
  const cv::Mat img(100, 300, CV_8UC3, cv::Scalar(0, 0, 255));
  // 16-bit coordinates (kept in 16 bits), and ones that do not fit 16 bits (kept in 32).
  for (const std::vector<cv::Vec4i>& lines :
       {std::vector<cv::Vec4i>{{0, 10, 100, 10}, {-32768, 0, 32767, 99}},
        std::vector<cv::Vec4i>{{0, 10, 100, 10}, {5, 0, 40000, -70000}}, std::vector<cv::Vec4i>{}}) {
    const auto d = ridge.Histograms(img, lines);
    CHECK(d->lines() == lines);
    CHECK(d->FeatureCount() == static_cast<int>(lines.size()));
    ByteWriter w;
    d->Serialize(w);
    // The format: the count, then each segment's four coordinates as 32-bit integers.
    ByteReader head(w.bytes());
    REQUIRE(head.U32() == lines.size());
    for (const cv::Vec4i& l : lines) {
      for (int k = 0; k < 4; ++k) CHECK(head.I32() == l[k]);
    }
    ByteReader r(w.bytes());
    const auto back = std::dynamic_pointer_cast<const LineRidgeData>(ridge.Deserialize(r));
    REQUIRE(back);
    CHECK(back->lines() == lines);
    ByteWriter again;
    back->Serialize(again);
    CHECK(again.bytes() == w.bytes());
  }
}

TEST_CASE("Line data describes its counts, orientation histogram and line colour") {
  LineRidge ridge;
  const cv::Mat img(100, 300, CV_8UC3, cv::Scalar(0, 0, 255));
  nlohmann::json d;
  ridge.Histograms(img, {{0, 10, 100, 10}, {0, 20, 100, 20}, {5, 0, 5, 99}})->Describe(&d);
  CHECK(d["summary"] == "3 lines, 302 line pixels");
  CHECK(d["empty"] == false);
  REQUIRE(d["parts"].size() == 2);
  REQUIRE(d["parts"][0]["values"].size() == 30);
  CHECK(d["parts"][0]["values"][0].get<double>() == Approx(2.0 / 3));
  CHECK(d["parts"][0]["values"][15].get<double>() == Approx(1.0 / 3));
  CHECK_FALSE(d["parts"][0].contains("colors"));
  // Every line pixel is red: the hue marginal's first bin, drawn red.
  CHECK(d["parts"][1]["label"] == "line colour hue");
  REQUIRE(d["parts"][1]["values"].size() == 30);
  CHECK(d["parts"][1]["values"][0].get<double>() == Approx(1.0));
  CHECK(d["parts"][1]["colors"][0] == "#d93826");
}

TEST_CASE("A line grid against a rotated grid: orientation tells them apart") {
  LineRidge ridge;
  const cv::Mat grid = synthetic::LineGrid({640, 480}, 40, 0);
  auto a = ridge.Extract(FusedOf(grid));
  auto quarter = ridge.Extract(FusedOf(synthetic::LineGrid({640, 480}, 40, 90)));
  auto diagonal = ridge.Extract(FusedOf(synthetic::LineGrid({640, 480}, 40, 45)));
  REQUIRE(a->FeatureCount() > 10);
  // A grid turned by 90 degrees has the same orientations (0 and 90 swap).
  const RidgeSimilarity q = ridge.Compare(*quarter, *a);
  CHECK(Part(q, "ori") > 0.9);
  // Turned by 45 degrees, its lines fall in other orientation bins; the colour stays grey.
  const RidgeSimilarity s = ridge.Compare(*diagonal, *a);
  CHECK(Part(s, "ori") < 0.1);
  CHECK(Part(s, "color") > 0.9);
  CHECK(s.value == Approx((Part(s, "ori") + Part(s, "color")) / 2));
  // The length histogram is kept but left out by default, as in the thesis.
  CHECK(Part(s, "len") == -1);
  LineRidge with_length(LineRidgeOptions{.use_length = true});
  CHECK(with_length.Compare(*diagonal, *a).parts.size() == 3);
}

TEST_CASE("A blank wall has no lines") {
  LineRidge ridge;
  CHECK(ridge.Extract(FusedOf(cv::Mat(480, 640, CV_8UC3, cv::Scalar(90, 120, 150))))->FeatureCount() == 0);
  CHECK(LineRidgeOptions{.blur_kernel = 4}.Validate().find("odd") != std::string::npos);
  CHECK_FALSE(LineRidgeOptions{.use_orientation = false, .use_color = false}.Validate().empty());
}

}  // namespace
}  // namespace splintr

namespace splintr {
namespace {

TEST_CASE("Extraction leaves the scene untouched and repeats exactly") {
  // The ridges share one fused scene: none may change its pixels (regression: the line
  // ridge once equalised and blurred the scene's grey image in place).
  const FusedScene fused = FusedOf(synthetic::Place({640, 480}, 900));
  const cv::Mat gray = fused.gray.clone(), bgr = fused.bgr.clone();
  const Config config = Config::Defaults();
  std::vector<int> counts;
  for (const RidgeSlot& slot : config.ridges) {
    for (int i = 0; i < 3; ++i) counts.push_back(slot.ridge->Extract(fused)->FeatureCount());
  }
  CHECK(cv::norm(gray, fused.gray, cv::NORM_INF) == 0);
  CHECK(cv::norm(bgr, fused.bgr, cv::NORM_INF) == 0);
  for (size_t i = 0; i < counts.size(); i += 3) {
    CHECK(counts[i] == counts[i + 1]);
    CHECK(counts[i] == counts[i + 2]);
  }
}

}  // namespace
}  // namespace splintr
