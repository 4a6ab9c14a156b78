#include "splintr/compare_context.h"

#include <cmath>

namespace splintr {

double DocumentFrequencies::Idf(const std::string& term) const {
  const auto it = counts.find(term);
  const int df = it == counts.end() ? 0 : it->second;
  return std::log((1.0 + documents) / (1.0 + df)) + 1.0;
}

void DocumentFrequencies::Remove(const std::string& term) {
  const auto it = counts.find(term);
  if (it == counts.end()) return;
  if (--it->second <= 0) counts.erase(it);
}

}  // namespace splintr
