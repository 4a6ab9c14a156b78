// SLAM end to end on real fingerprints (all five ridges' extraction and comparison) of
// generated image sequences: a revisit must close a loop, distinct places must not.
#include <catch2/catch.hpp>

#include "splintr/scene.h"
#include "splintr/slam/engine.h"
#include "splintr/synthetic.h"

namespace splintr::slam {
namespace {

Scene TwoViews(const cv::Mat& left, const cv::Mat& right) {
  Scene s;
  s.views.push_back({left, cv::Mat()});
  s.views.push_back({right, cv::Mat()});
  return s;
}

TEST_CASE("A loop of distinct places, then a revisit of the start: one loop closure, no false ones") {
  const Config config = Config::Defaults();
  const FingerprintSimilarity sim(config);
  SlamState st;
  std::vector<Event> events;
  // Eight distinct places, each seen left and right.
  std::vector<std::pair<cv::Mat, cv::Mat>> places;
  for (int i = 0; i < 8; ++i) places.emplace_back(synthetic::Place({640, 480}, 300 + 2 * i), synthetic::Place({640, 480}, 301 + 2 * i));
  for (const auto& [l, r] : places) events.push_back(Step(SlamOptions{}, sim, &st, config.Extract(TwoViews(l, r))));
  for (size_t i = 1; i < events.size(); ++i) {
    INFO("step " << i);
    CHECK(events[i].decision == Decision::kNewNode);
  }
  REQUIRE(st.map.size() == 8);
  // Back at places 0 and 1, seen from slightly different poses.
  for (int i = 0; i < 2; ++i) {
    const auto& [l, r] = places[i];
    events.push_back(Step(SlamOptions{}, sim, &st,
                          config.Extract(TwoViews(synthetic::Revisit(l, 9, -5, 2.0, 1.02, 1.5, 40 + i),
                                                  synthetic::Revisit(r, -7, 4, -1.5, 0.98, 1.5, 50 + i)))));
  }
  const Event& back0 = events[8];
  CHECK(back0.decision == Decision::kLoopClosed);
  CHECK(back0.node == 0);
  CHECK(st.map.HasEdge(7, 0));
  const Event& back1 = events[9];
  CHECK(back1.decision == Decision::kPathFollowed);
  CHECK(back1.node == 1);
  CHECK(st.map.size() == 8);
  // The revisit's best score is its own place, far above every other place.
  REQUIRE(back0.scores.size() >= 2);
  CHECK(back0.scores[0].node == 0);
  CHECK(back0.scores[0].total > back0.scores[1].total + 0.2);
}

}  // namespace
}  // namespace splintr::slam
