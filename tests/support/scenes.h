// Scene helpers shared by the ridge tests.
#pragma once

#include <opencv2/core.hpp>

#include "splintr/scene.h"

namespace splintr::testing {

// A one-view scene of `img`, fused as the ridges consume it.
inline FusedScene FusedOf(const cv::Mat& img) {
  Scene s;
  s.views.push_back({img, cv::Mat()});
  return Fuse(s);
}

}  // namespace splintr::testing
