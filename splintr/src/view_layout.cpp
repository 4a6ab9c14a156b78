#include "splintr/view_layout.h"

#include <algorithm>
#include <cassert>
#include <numeric>

namespace splintr {

int ViewLayout::Offset(int view) const {
  int x = 0;
  for (int v = 0; v < view && v < static_cast<int>(widths.size()); ++v) x += widths[v];
  return x;
}

int ViewLayout::ViewAt(double x) const {
  int right = 0;
  for (int v = 0; v < static_cast<int>(widths.size()); ++v) {
    right += widths[v];
    if (x < right) return v;
  }
  return std::max(0, static_cast<int>(widths.size()) - 1);
}

ViewOrder IdentityOrder(int views) {
  ViewOrder order(std::max(views, 1));
  std::iota(order.begin(), order.end(), 0);
  return order;
}

ViewOrder Rotation(int views, int k) {
  ViewOrder order = IdentityOrder(views);
  const int n = static_cast<int>(order.size());
  for (int p = 0; p < n; ++p) order[p] = ((p + k) % n + n) % n;
  return order;
}

bool IsIdentity(const ViewOrder& order) {
  for (size_t p = 0; p < order.size(); ++p) {
    if (order[p] != static_cast<int>(p)) return false;
  }
  return true;
}

int RotationOf(const ViewOrder& order) {
  if (order.empty()) return 0;
  const int k = order[0];
  return order == Rotation(static_cast<int>(order.size()), k) ? k : -1;
}

ViewLayout Rearranged(const ViewLayout& layout, const ViewOrder& order) {
  if (!layout.known()) return layout;
  assert(order.size() == layout.widths.size());
  ViewLayout out;
  for (int v : order) out.widths.push_back(layout.widths[v]);
  return out;
}

double RearrangedX(const ViewLayout& layout, const ViewOrder& order, double x) {
  if (!layout.known() || IsIdentity(order)) return x;
  const int v = layout.ViewAt(x);
  const int p = static_cast<int>(std::find(order.begin(), order.end(), v) - order.begin());
  return x - layout.Offset(v) + Rearranged(layout, order).Offset(p);
}

}  // namespace splintr
