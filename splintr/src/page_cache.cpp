#include "splintr/page_cache.h"

#include <atomic>

#include "byte_lru.h"
#include "page_cache_internal.h"

namespace splintr {
namespace {

struct PageCache {
  internal::ByteLru<uint64_t, std::shared_ptr<const void>> lru;
  std::atomic<size_t> budget{kDefaultPageCacheBytes};
};

PageCache& Cache() {
  static PageCache cache;
  return cache;
}

}  // namespace

void SetPageCacheBudget(size_t bytes) {
  Cache().budget = bytes;
  Cache().lru.Trim(bytes);
}

PageCacheStats GetPageCacheStats() {
  const auto s = Cache().lru.stats();
  PageCacheStats out;
  out.budget = Cache().budget;
  out.bytes = s.bytes;
  out.entries = s.entries;
  out.hits = s.hits;
  out.misses = s.misses;
  out.evictions = s.evictions;
  return out;
}

namespace internal {

std::shared_ptr<const void> PageCacheFind(uint64_t uid) { return Cache().lru.Find(uid); }

void PageCacheInsert(uint64_t uid, std::shared_ptr<const void> value, size_t bytes) {
  Cache().lru.Insert(uid, std::move(value), bytes, Cache().budget);
}

void PageCacheErase(uint64_t uid) { Cache().lru.Erase(uid); }

}  // namespace internal
}  // namespace splintr
