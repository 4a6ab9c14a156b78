#include "splintr/ridge.h"

namespace splintr {

std::vector<RidgeSimilarity> Ridge::CompareArranged(const std::shared_ptr<const RidgeData>& input,
                                                    const RidgeData& map, const RidgeComparison& how) const {
  // The stored arrangement first; another one costs a comparison only when it changes the data.
  std::vector<RidgeSimilarity> out;
  out.push_back(Compare(*input, map));
  for (size_t k = 1; k < how.orders.size(); ++k) {
    const std::shared_ptr<const RidgeData> moved = Rearranged(input, how.input_views, how.orders[k]);
    out.push_back(moved == input ? out.front() : Compare(*moved, map));
  }
  return out;
}

}  // namespace splintr
