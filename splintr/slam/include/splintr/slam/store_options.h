// Options of the SQLite map store (slam.store): where the keypoint ridge's descriptors live.
#pragma once

#include <string>

#include "common/options.h"

namespace splintr::slam {

struct MapStoreOptions {
  // Issue 15: the keypoint ridge's keypoints and descriptors stay on disk (map.db) and come
  // into memory for the nodes compared only, through the page cache; the rest of a fingerprint
  // (its small ridges) stays resident, read from a summary table at open. Off: every
  // fingerprint decoded and held (the store before issue 15, byte for byte the same map.db).
  // Results are the same either way.
  bool descriptors_on_disk = false;
  // The page cache's budget, MB, [0, 1048576] (page_cache.h): the keypoints, descriptors and k-d
  // trees of the nodes compared most recently. Ours: 1024 MB holds about 1,800 two-view nodes,
  // more than a whole-map search of the index mode compares in 50 steps (K = 30 plus look-ahead).
  int descriptor_cache_mb = 1024;
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

}  // namespace splintr::slam
