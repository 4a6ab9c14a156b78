// The page cache's entries, for the ridges that page (keypoint_ridge.cpp).
#pragma once

#include <memory>

#include "splintr/page_cache.h"

namespace splintr::internal {

// The entry of data `uid`, or null.
std::shared_ptr<const void> PageCacheFind(uint64_t uid);
void PageCacheInsert(uint64_t uid, std::shared_ptr<const void> value, size_t bytes);
void PageCacheErase(uint64_t uid);  // data `uid` is gone

}  // namespace splintr::internal
