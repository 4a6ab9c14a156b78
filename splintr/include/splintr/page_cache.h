// The page cache (issue 15): the process-wide, least-recently-used cache of ridge data that
// lives on disk (a map opened or written with slam.store.descriptors_on_disk). A paged
// keypoint ridge holds only its keypoint count; its keypoints, descriptors and k-d tree come
// from here, read again from the map store on a miss. Results never depend on the budget, only
// the time (a miss decodes the node's fingerprint and rebuilds its k-d tree).
#pragma once

#include <cstddef>
#include <cstdint>

namespace splintr {

// Default budget: 1024 MB (slam.store.descriptor_cache_mb), about 1,800 two-view nodes of
// 570 SIFT keypoints with their k-d trees.
constexpr size_t kDefaultPageCacheBytes = size_t{1024} << 20;

struct PageCacheStats {
  size_t budget = 0;  // bytes
  size_t bytes = 0;   // held
  size_t entries = 0;
  uint64_t hits = 0, misses = 0, evictions = 0;
};

// Sets the budget (evicting down to it at once). The last store opened with descriptors on
// disk sets it for the process.
void SetPageCacheBudget(size_t bytes);
PageCacheStats GetPageCacheStats();

}  // namespace splintr
