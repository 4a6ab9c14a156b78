// SLAM step time against map size, with real fingerprints: the linear scan of thesis §5.2.2
// compares the input with every node, so a loop-detection step grows with the map. A map of N
// nodes is built from N distinct synthetic places (fingerprints extracted once and reused
// cyclically); the step timed is a loop-detection check of a new place against all of them.
// Usage: bench_slam [SIZES...]   (default 100 1000 5000)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "splintr/scene.h"
#include "splintr/slam/engine.h"
#include "splintr/synthetic.h"

int main(int argc, char** argv) {
  std::vector<int> sizes;
  for (int i = 1; i < argc; ++i) sizes.push_back(std::atoi(argv[i]));
  if (sizes.empty()) sizes = {100, 1000, 5000};
  const splintr::Config config = splintr::Config::Defaults();
  namespace syn = splintr::synthetic;

  // A pool of distinct two-view fingerprints (640x480 views fused), extracted once.
  constexpr int kPool = 50;
  std::vector<splintr::Fingerprint> pool;
  double keypoints = 0;
  for (int i = 0; i < kPool; ++i) {
    splintr::Scene s;
    s.views.push_back({syn::Place({640, 480}, 5000 + 2 * i), cv::Mat()});
    s.views.push_back({syn::Place({640, 480}, 5001 + 2 * i), cv::Mat()});
    pool.push_back(config.Extract(s));
    keypoints += pool.back().Count("keypoint");
  }
  splintr::Scene probe_scene;
  probe_scene.views.push_back({syn::Place({640, 480}, 99991), cv::Mat()});
  probe_scene.views.push_back({syn::Place({640, 480}, 99992), cv::Mat()});
  const splintr::Fingerprint probe = config.Extract(probe_scene);

  std::printf("| map nodes | loop-detection step ms (median of 3) | ms per node compared |\n|---:|---:|---:|\n");
  const splintr::slam::FingerprintSimilarity sim(config);
  for (int n : sizes) {
    // Build the map directly: a chain of n nodes (no comparisons needed to build it).
    splintr::slam::SlamState base;
    for (int i = 0; i < n; ++i) {
      base.map.AddNode(pool[i % kPool], i);
      if (i > 0) base.map.AddEdge(i - 1, i, splintr::slam::EdgeKind::kTravel, i);
    }
    base.belief.step = n - 1;
    base.belief.current = n - 1;
    base.belief.inputs = n;
    base.belief.keypoint_sum = keypoints / kPool * n;
    std::vector<double> ms;
    for (int rep = 0; rep < 3; ++rep) {
      splintr::slam::SlamState st = base;
      const auto t0 = std::chrono::steady_clock::now();
      const splintr::slam::Event e = splintr::slam::Step(splintr::slam::SlamOptions{}, sim, &st, probe);
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      if (e.compared != n) std::fprintf(stderr, "warning: compared %d of %d nodes\n", e.compared, n);
    }
    std::sort(ms.begin(), ms.end());
    std::printf("| %d | %.0f | %.2f |\n", n, ms[1], ms[1] / n);
  }
  std::printf("\n%.0f keypoints per fingerprint on average; %d threads\n", keypoints / kPool, cv::getNumberOfCPUs());
  return 0;
}
