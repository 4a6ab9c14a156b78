#include <catch2/catch.hpp>

#include "splintr/color_ridge.h"
#include "../support/scenes.h"
#include "splintr/scene.h"
#include "splintr/synthetic.h"

namespace splintr {
namespace {

using testing::FusedOf;

TEST_CASE("Eq. 4.4 correlation is clamped to [0, 1]") {
  const cv::Mat a = (cv::Mat_<float>(1, 4) << 1, 0, 0, 0);
  const cv::Mat b = (cv::Mat_<float>(1, 4) << 0, 1, 1, 1);
  // Raw correlation of a and b is -1: clamped to 0.
  CHECK(ClampedCorrelation(a, b) == 0.0);
  CHECK(ClampedCorrelation(a, a) == Approx(1.0));
  // Hand-computed: x = (1,2,3,4), y = (2,1,4,3): sum dx dy = 3, sum dx^2 = sum dy^2 = 5, r = 0.6.
  const cv::Mat x = (cv::Mat_<float>(1, 4) << 1, 2, 3, 4);
  const cv::Mat y = (cv::Mat_<float>(1, 4) << 2, 1, 4, 3);
  CHECK(ClampedCorrelation(x, y) == Approx(0.6));
}

TEST_CASE("The histogram has 30 x 32 bins and sums to one") {
  ColorRidge ridge;
  auto d = ridge.Extract(FusedOf(synthetic::Place({640, 480}, 3)));
  const auto& c = static_cast<const ColorRidgeData&>(*d);
  CHECK(c.histogram().rows == 30);
  CHECK(c.histogram().cols == 32);
  CHECK(cv::sum(c.histogram())[0] == Approx(1.0));
  CHECK(c.FeatureCount() == 640 * 480);
}

TEST_CASE("An image against its hue-shifted copy: colour tells them apart") {
  const cv::Mat img = synthetic::Place({640, 480}, 4);
  ColorRidge ridge;
  auto a = ridge.Extract(FusedOf(img));
  auto same = ridge.Extract(FusedOf(synthetic::Revisit(img, 4, 3, 1.0, 1.0, 0.0, 5)));
  auto noisy = ridge.Extract(FusedOf(synthetic::Revisit(img, 4, 3, 1.0, 1.0, 2.0, 5)));
  // Pixel noise of 2 grey levels moves near-grey pixels across hue bins (measured 0.87), still far
  // above a hue rotation.
  CHECK(ridge.Compare(*noisy, *a).value > 0.8);
  auto shifted = ridge.Extract(FusedOf(synthetic::HueShift(img, 60)));
  // A small revisit keeps the colour distribution; a 120-degree hue rotation moves it.
  CHECK(ridge.Compare(*a, *a).value == Approx(1.0));
  CHECK(ridge.Compare(*same, *a).value > 0.9);
  CHECK(ridge.Compare(*shifted, *a).value < 0.3);
}

}  // namespace
}  // namespace splintr
