// Fast seeded standard-normal draws for the renderer's noise models (the Kinect's depth noise,
// the webcam's sensor noise).
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "common/rng.h"

namespace sim {
namespace internal {

// common::SplitMix64 gives four 16-bit indices per step into a table of the normal quantiles
// Φ⁻¹((i + ½) / 65536). Deterministic for a given seed, and ~1 ns per draw.
class NormalStream {
 public:
  explicit NormalStream(uint64_t seed) : rng_(seed * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull) {}
  float Next() {
    if (left_ == 0) {
      bits_ = rng_.Next();
      left_ = 4;
    }
    const uint16_t i = static_cast<uint16_t>(bits_);
    bits_ >>= 16;
    --left_;
    return Table()[i];
  }

 private:
  static const float* Table() {
    static const std::vector<float> table = [] {
      std::vector<float> t(65536);
      for (int i = 0; i < 65536; ++i) {
        // Bisection on Φ(x) = erfc(-x / √2) / 2.
        const double p = (i + 0.5) / 65536.0;
        double lo = -6.0, hi = 6.0;
        for (int k = 0; k < 60; ++k) {
          const double mid = 0.5 * (lo + hi);
          (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
        }
        t[i] = static_cast<float>(0.5 * (lo + hi));
      }
      return t;
    }();
    return table.data();
  }
  common::SplitMix64 rng_;
  uint64_t bits_ = 0;
  int left_ = 0;
};

}  // namespace internal
}  // namespace sim
