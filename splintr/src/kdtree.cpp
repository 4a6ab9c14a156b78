#if defined(__x86_64__)
#include <immintrin.h>
#define SPLINTR_HAVE_AVX2_KERNEL 1
#endif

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

namespace {

// The two smallest of d[0..n) (ties keep the lower index), into `out`.
template <typename T>
void TwoSmallest(const T* d, int n, Neighbours2* out) {
  T d1 = std::numeric_limits<T>::has_infinity ? std::numeric_limits<T>::infinity() : std::numeric_limits<T>::max();
  T d2 = d1;
  int i1 = -1, i2 = -1;
  for (int j = 0; j < n; ++j) {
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
  out->first = i1;
  out->dist1_sq = static_cast<float>(d1);
  if (i2 >= 0) {
    out->second = i2;
    out->dist2_sq = static_cast<float>(d2);
  }
}

#ifdef SPLINTR_HAVE_AVX2_KERNEL
// Squared distances of one int16 query row to every train row (cols a multiple of 16, at most
// 256): differences in 16 bits, squares summed in pairs into 32 bits (vpmaddwd). For whole
// bytes every step is exact, so the sums equal the float distances bit for bit.
__attribute__((target("avx2"))) void SquaredDistancesAvx2(const int16_t* q, const int16_t* train, int rows, int cols,
                                                          int32_t* out) {
  __m256i qv[16];
  const int blocks = cols / 16;
  for (int k = 0; k < blocks; ++k) qv[k] = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(q + 16 * k));
  for (int j = 0; j < rows; ++j, train += cols) {
    __m256i acc = _mm256_setzero_si256();
    for (int k = 0; k < blocks; ++k) {
      const __m256i d = _mm256_sub_epi16(qv[k], _mm256_loadu_si256(reinterpret_cast<const __m256i*>(train + 16 * k)));
      acc = _mm256_add_epi32(acc, _mm256_madd_epi16(d, d));
    }
    __m128i s = _mm_add_epi32(_mm256_castsi256_si128(acc), _mm256_extracti128_si256(acc, 1));
    s = _mm_add_epi32(s, _mm_shuffle_epi32(s, 0x4E));
    s = _mm_add_epi32(s, _mm_shuffle_epi32(s, 0xB1));
    out[j] = _mm_cvtsi128_si32(s);
  }
}

bool HaveAvx2() {
  static const bool have = __builtin_cpu_supports("avx2");
  return have;
}
#endif

}  // namespace

std::vector<Neighbours2> ExactKnn2(const cv::Mat& queries, const cv::Mat& train) {
  std::vector<Neighbours2> out(queries.rows);
  if (queries.rows == 0 || train.rows == 0) return out;
  CV_Assert(queries.type() == CV_32F && train.type() == CV_32F && queries.cols == train.cols);
#ifdef SPLINTR_HAVE_AVX2_KERNEL
  if (HaveAvx2() && queries.cols > 0 && queries.cols % 16 == 0 && queries.cols <= 256) {
    // Integer distances (2.5-7x cv::batchDistance's float ones at 300-1,500 rows a side).
    cv::Mat q16, t16;
    queries.convertTo(q16, CV_16S);
    train.convertTo(t16, CV_16S);
    std::vector<int32_t> d(train.rows);
    for (int i = 0; i < queries.rows; ++i) {
      SquaredDistancesAvx2(q16.ptr<int16_t>(i), t16.ptr<int16_t>(0), train.rows, train.cols, d.data());
      TwoSmallest(d.data(), train.rows, &out[i]);
    }
    return out;
  }
#endif
  constexpr int kBlock = 256;  // query rows per distance block (bounded memory)
  cv::Mat dist;
  for (int b = 0; b < queries.rows; b += kBlock) {
    const int end = std::min(queries.rows, b + kBlock);
    cv::batchDistance(queries.rowRange(b, end), train, dist, CV_32F, cv::noArray(), cv::NORM_L2SQR);
    for (int i = b; i < end; ++i) TwoSmallest(dist.ptr<float>(i - b), train.rows, &out[i]);
  }
  return out;
}

}  // namespace splintr
