// The views of a fused scene (thesis §4.2.1: the views side by side, left to right) and
// arrangements of them. A robot driving a corridor the other way sees with its left camera
// what its right camera saw; with four views around it, turning changes which view sees
// what. Comparing a scene under re-arranged views makes the comparison independent of the
// travel direction (compare.view_arrangements).
#pragma once

#include <vector>

namespace splintr {

struct ViewLayout {
  // Each view's width in the fused low-resolution image, px, left to right. Empty: unknown
  // (hand-made fingerprints); the image then counts as one view.
  std::vector<int> widths;

  int count() const { return widths.empty() ? 1 : static_cast<int>(widths.size()); }
  bool known() const { return !widths.empty(); }
  // x of view `view`'s left edge in the fused image, px (0 when unknown).
  int Offset(int view) const;
  // The view containing fused-image x (left of the first: the first; right of the last: the
  // last); 0 when unknown.
  int ViewAt(double x) const;
  bool operator==(const ViewLayout& o) const = default;
};

// An arrangement of a fingerprint's views: order[p] = the stored view shown at position p,
// a permutation of 0..n-1. The identity is the fingerprint as stored.
using ViewOrder = std::vector<int>;

ViewOrder IdentityOrder(int views);
// The views rotated by k positions: order[p] = (p + k) mod n. With views at equal angles
// around the robot (two: left and right), a rotation is the robot turned by k·360°/n.
ViewOrder Rotation(int views, int k);
bool IsIdentity(const ViewOrder& order);
// Views rotated by how many positions (0 for the identity); -1 when `order` is no rotation.
int RotationOf(const ViewOrder& order);

// The layout after re-arranging: position p has the width of stored view order[p].
ViewLayout Rearranged(const ViewLayout& layout, const ViewOrder& order);
// Fused-image x of a point after re-arranging: it moves with its view.
double RearrangedX(const ViewLayout& layout, const ViewOrder& order, double x);

}  // namespace splintr
