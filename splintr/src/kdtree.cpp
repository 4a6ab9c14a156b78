#include <algorithm>
#include <cmath>
#include <limits>

#include <flann/flann.hpp>

#include "splintr/descriptor_index.h"

namespace splintr {

void KdTreeOptions::Visit(common::OptionsVisitor& v) {
  v.Field("leaf_max_size", &leaf_max_size, "k-d tree points per leaf, [1, 1000] (FLANN default 10)");
  v.Field("eps", &eps, "search approximation, [0, 10]; 0 = exact nearest neighbours");
}

std::string KdTreeOptions::Validate() const {
  if (leaf_max_size < 1 || leaf_max_size > 1000) return common::CheckRange("leaf_max_size", leaf_max_size, 1, 1000);
  return common::CheckRange("eps", eps, 0.0, 10.0);
}

struct DescriptorIndex::Impl {
  flann::Matrix<float> data;
  std::unique_ptr<flann::Index<flann::L2<float>>> index;
};

DescriptorIndex::DescriptorIndex(const cv::Mat& descriptors, const KdTreeOptions& options)
    : descriptors_(descriptors), options_(options), impl_(std::make_unique<Impl>()) {
  CV_Assert(descriptors_.empty() || (descriptors_.type() == CV_32F && descriptors_.isContinuous()));
  if (descriptors_.rows == 0) return;
  impl_->data = flann::Matrix<float>(descriptors_.ptr<float>(), descriptors_.rows, descriptors_.cols);
  impl_->index = std::make_unique<flann::Index<flann::L2<float>>>(
      impl_->data, flann::KDTreeSingleIndexParams(options_.leaf_max_size));
  impl_->index->buildIndex();
}

DescriptorIndex::~DescriptorIndex() = default;

std::vector<Neighbours2> DescriptorIndex::Knn2(const cv::Mat& queries) const {
  std::vector<Neighbours2> out(queries.rows);
  if (queries.rows == 0 || descriptors_.rows == 0) return out;
  CV_Assert(queries.type() == CV_32F && queries.cols == descriptors_.cols);
  const cv::Mat q = queries.isContinuous() ? queries : queries.clone();
  const int k = std::min(2, descriptors_.rows);
  std::vector<int> idx(static_cast<size_t>(q.rows) * k, -1);
  std::vector<float> dist(static_cast<size_t>(q.rows) * k, 0.f);
  flann::Matrix<float> qm(const_cast<float*>(q.ptr<float>()), q.rows, q.cols);
  flann::Matrix<int> im(idx.data(), q.rows, k);
  flann::Matrix<float> dm(dist.data(), q.rows, k);
  flann::SearchParams params(flann::FLANN_CHECKS_UNLIMITED, static_cast<float>(options_.eps), true);
  params.cores = 1;
  impl_->index->knnSearch(qm, im, dm, k, params);
  for (int i = 0; i < q.rows; ++i) {
    out[i].first = idx[i * k];
    out[i].dist1_sq = dist[i * k];
    if (k == 2) {
      out[i].second = idx[i * k + 1];
      out[i].dist2_sq = dist[i * k + 1];
    }
  }
  return out;
}

bool WholeByteValues(const cv::Mat& descriptors) {
  if (descriptors.type() != CV_32F) return false;
  for (int r = 0; r < descriptors.rows; ++r) {
    const float* row = descriptors.ptr<float>(r);
    for (int c = 0; c < descriptors.cols; ++c) {
      if (!(row[c] >= 0.0f && row[c] <= 255.0f && row[c] == std::nearbyint(row[c]))) return false;
    }
  }
  return true;
}

std::vector<Neighbours2> ExactKnn2(const cv::Mat& queries, const cv::Mat& train) {
  std::vector<Neighbours2> out(queries.rows);
  if (queries.rows == 0 || train.rows == 0) return out;
  CV_Assert(queries.type() == CV_32F && train.type() == CV_32F && queries.cols == train.cols);
  constexpr int kBlock = 256;  // query rows per distance block (bounded memory)
  cv::Mat dist;
  for (int b = 0; b < queries.rows; b += kBlock) {
    const int end = std::min(queries.rows, b + kBlock);
    cv::batchDistance(queries.rowRange(b, end), train, dist, CV_32F, cv::noArray(), cv::NORM_L2SQR);
    for (int i = b; i < end; ++i) {
      const float* d = dist.ptr<float>(i - b);
      float d1 = std::numeric_limits<float>::infinity(), d2 = d1;
      int i1 = -1, i2 = -1;
      for (int j = 0; j < train.rows; ++j) {
        if (d[j] < d1) {
          d2 = d1;
          i2 = i1;
          d1 = d[j];
          i1 = j;
        } else if (d[j] < d2) {
          d2 = d[j];
          i2 = j;
        }
      }
      out[i].first = i1;
      out[i].dist1_sq = d1;
      if (i2 >= 0) {
        out[i].second = i2;
        out[i].dist2_sq = d2;
      }
    }
  }
  return out;
}

}  // namespace splintr
