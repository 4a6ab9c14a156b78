// A thread-safe least-recently-used cache under a byte budget: the match memo's and the page
// cache's (issue 15) one implementation. Values are shared pointers, so an entry evicted while
// a caller still uses it stays alive with the caller.
#pragma once

#include <cstddef>
#include <cstdint>
#include <list>
#include <mutex>
#include <unordered_map>
#include <utility>

namespace splintr::internal {

template <typename Key, typename Value, typename Hash = std::hash<Key>>
class ByteLru {
 public:
  struct Stats {
    size_t bytes = 0, entries = 0;
    uint64_t hits = 0, misses = 0, evictions = 0;
  };
  // The value under `key` (moved to the front), or an empty Value.
  Value Find(const Key& key) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = index_.find(key);
    if (it == index_.end()) {
      ++stats_.misses;
      return Value();
    }
    ++stats_.hits;
    lru_.splice(lru_.begin(), lru_, it->second);
    return it->second->value;
  }
  // Adds `value` (`bytes` large) unless the key is held already or it alone exceeds `budget`,
  // then drops the least recently used entries beyond `budget`.
  void Insert(const Key& key, Value value, size_t bytes, size_t budget) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (bytes > budget || index_.count(key)) {
      TrimLocked(budget);
      return;
    }
    lru_.push_front({key, std::move(value), bytes});
    index_[key] = lru_.begin();
    stats_.bytes += bytes;
    TrimLocked(budget);
  }
  void Erase(const Key& key) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = index_.find(key);
    if (it == index_.end()) return;
    stats_.bytes -= it->second->bytes;
    lru_.erase(it->second);
    index_.erase(it);
  }
  void Trim(size_t budget) {
    std::lock_guard<std::mutex> lock(mutex_);
    TrimLocked(budget);
  }
  Stats stats() const {
    std::lock_guard<std::mutex> lock(mutex_);
    Stats s = stats_;
    s.entries = index_.size();
    return s;
  }

 private:
  void TrimLocked(size_t budget) {
    while (stats_.bytes > budget && !lru_.empty()) {
      stats_.bytes -= lru_.back().bytes;
      index_.erase(lru_.back().key);
      lru_.pop_back();
      ++stats_.evictions;
    }
  }
  struct Entry {
    Key key;
    Value value;
    size_t bytes;
  };
  mutable std::mutex mutex_;
  std::list<Entry> lru_;
  std::unordered_map<Key, typename std::list<Entry>::iterator, Hash> index_;
  Stats stats_;
};

}  // namespace splintr::internal
