#include <catch2/catch.hpp>

#include "splintr/compare.h"
#include "splintr/view_layout.h"

namespace splintr {
namespace {

TEST_CASE("View layouts: offsets, the view at x, rotations") {
  const ViewLayout two{{640, 640}};
  CHECK(two.count() == 2);
  CHECK(two.Offset(1) == 640);
  CHECK(two.ViewAt(639.5) == 0);
  CHECK(two.ViewAt(640) == 1);
  CHECK(two.ViewAt(5000) == 1);
  CHECK(ViewLayout{}.count() == 1);
  CHECK_FALSE(ViewLayout{}.known());

  CHECK(Rotation(4, 1) == ViewOrder{1, 2, 3, 0});
  CHECK(Rotation(2, 1) == ViewOrder{1, 0});
  CHECK(IsIdentity(Rotation(3, 3)));
  CHECK(RotationOf(ViewOrder{2, 3, 0, 1}) == 2);
  CHECK(RotationOf(ViewOrder{1, 0, 2}) == -1);
  // A point moves with its view: x = 100 in the left view is x = 740 once swapped.
  CHECK(RearrangedX(two, {1, 0}, 100) == 740);
  CHECK(RearrangedX(two, {1, 0}, 700) == 60);
  const ViewLayout uneven{{100, 300}};
  CHECK(Rearranged(uneven, {1, 0}).widths == std::vector<int>{300, 100});
  CHECK(RearrangedX(uneven, {1, 0}, 50) == 350);
}

TEST_CASE("compare.view_arrangements asks for the stored views, the half turn or every rotation") {
  const ViewLayout two{{640, 640}}, four{{320, 320, 320, 320}};
  CompareOptions o;
  CHECK(ViewArrangementsFor(o, two, two) == std::vector<ViewOrder>{{0, 1}});  // the thesis
  o.view_arrangements = ViewArrangements::kSwappedToo;
  CHECK(ViewArrangementsFor(o, two, two) == std::vector<ViewOrder>{{0, 1}, {1, 0}});
  CHECK(ViewArrangementsFor(o, four, four) == std::vector<ViewOrder>{{0, 1, 2, 3}, {2, 3, 0, 1}});
  // Different or unknown view counts: only as stored.
  CHECK(ViewArrangementsFor(o, two, four).size() == 1);
  CHECK(ViewArrangementsFor(o, ViewLayout{}, two).size() == 1);
  o.view_arrangements = ViewArrangements::kAllRotations;
  CHECK(ViewArrangementsFor(o, four, four) ==
        std::vector<ViewOrder>{{0, 1, 2, 3}, {1, 2, 3, 0}, {2, 3, 0, 1}, {3, 0, 1, 2}});
}

}  // namespace
}  // namespace splintr
