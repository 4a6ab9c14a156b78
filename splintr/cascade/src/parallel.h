// A fixed-partition parallel loop: [0, n) is cut into `threads` contiguous blocks, block k
// run by thread k, so which index lands in which block depends only on n and threads.
#pragma once

#include <algorithm>
#include <functional>
#include <thread>
#include <vector>

namespace splintr::cascade::internal {

inline void ParallelBlocks(int n, int threads, const std::function<void(int block, int begin, int end)>& body) {
  threads = std::max(1, std::min(threads, n));
  if (threads == 1) {
    if (n > 0) body(0, 0, n);
    return;
  }
  std::vector<std::thread> pool;
  for (int k = 1; k < threads; ++k) {
    pool.emplace_back([&, k] { body(k, static_cast<int>(static_cast<long>(n) * k / threads),
                                    static_cast<int>(static_cast<long>(n) * (k + 1) / threads)); });
  }
  body(0, 0, static_cast<int>(static_cast<long>(n) / threads));
  for (std::thread& t : pool) t.join();
}

// Threads to use: `requested`, or every core when 0.
inline int ThreadCount(int requested) {
  if (requested > 0) return requested;
  return std::max(1u, std::thread::hardware_concurrency());
}

}  // namespace splintr::cascade::internal
