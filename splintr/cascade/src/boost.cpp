#include "splintr/cascade/boost.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <numeric>

#include "parallel.h"

namespace splintr::cascade {
namespace {

constexpr int kMaxBins = 256;        // bins per feature (a uint8 bin index per sample)
constexpr int kQuantileSamples = 256;   // samples the bin borders are taken from

// A threshold t with a < t <= b (a < b), so that "value < t" separates them.
float Between(float a, float b) {
  float m = static_cast<float>(0.5 * (static_cast<double>(a) + static_cast<double>(b)));
  if (!(m > a) || m > b) m = b;
  return m;
}

// Bin borders of one feature's values: quantiles of an evenly spaced subsample, distinct and
// increasing; bin(v) = number of borders <= v.
void BinBorders(const float* values, int n, std::vector<float>* borders, std::vector<float>* scratch) {
  const int m = std::min(n, kQuantileSamples);
  scratch->resize(m);
  for (int i = 0; i < m; ++i) (*scratch)[i] = values[static_cast<long>(i) * n / m];
  std::sort(scratch->begin(), scratch->end());
  borders->clear();
  const std::vector<float>& s = *scratch;
  for (int k = 1; k < kMaxBins; ++k) {
    const int r = static_cast<int>(static_cast<long>(k) * m / kMaxBins);
    if (r <= 0 || r >= m || !(s[r - 1] < s[r])) continue;
    const float t = Between(s[r - 1], s[r]);
    if (borders->empty() || t > borders->back()) borders->push_back(t);
  }
}

struct Split {
  double score = -1;  // SL^2/WL + SR^2/WR; larger is better
  int feature = -1;
  int bin = -1;       // bins <= bin go left
  bool valid() const { return feature >= 0; }
  // Strictly better, ties to the lower feature then bin (deterministic).
  bool Beats(const Split& o) const {
    if (!o.valid()) return valid();
    if (score != o.score) return score > o.score;
    return feature < o.feature || (feature == o.feature && bin < o.bin);
  }
};

class Booster {
 public:
  Booster(const FeatureSource& src, const std::vector<int>& labels, const BoostOptions& o)
      : src_(src), labels_(labels), o_(o), n_(src.num_samples()), f_(src.num_features()) {}

  BoostedStage Run();

 private:
  void ComputeBins();
  // Best split of the samples `idx` (side[i] selects which of `sides` groups sample idx[i]
  // is in); one Split per group.
  std::vector<Split> BestSplits(const std::vector<int>& idx, const std::vector<uint8_t>& side, int sides) const;
  float ExactThreshold(const Split& s, std::vector<float>* values) const;
  std::vector<int> Trimmed() const;

  const FeatureSource& src_;
  const std::vector<int>& labels_;
  BoostOptions o_;
  int n_, f_;
  std::vector<uint8_t> bins_;  // f_ x n_, feature-major
  std::vector<uint16_t> nbins_;
  std::vector<double> w_;
};

void Booster::ComputeBins() {
  bins_.assign(static_cast<size_t>(f_) * n_, 0);
  nbins_.assign(f_, 1);
  internal::ParallelBlocks(f_, o_.threads, [&](int, int begin, int end) {
    std::vector<float> values(n_), borders, scratch;
    for (int f = begin; f < end; ++f) {
      src_.Values(f, values.data());
      BinBorders(values.data(), n_, &borders, &scratch);
      nbins_[f] = static_cast<uint16_t>(borders.size() + 1);
      // bin = number of borders <= v: a branch-free binary search over the borders padded
      // with +inf to 255 entries.
      borders.resize(kMaxBins - 1, INFINITY);
      const float* b = borders.data();
      uint8_t* row = &bins_[static_cast<size_t>(f) * n_];
      int i = 0;
      for (; i + 4 <= n_; i += 4) {  // four independent searches at once hide the load latency
        const float v0 = values[i], v1 = values[i + 1], v2 = values[i + 2], v3 = values[i + 3];
        int p0 = 0, p1 = 0, p2 = 0, p3 = 0;
        for (int step = kMaxBins / 2; step >= 1; step >>= 1) {
          p0 += b[p0 + step - 1] <= v0 ? step : 0;
          p1 += b[p1 + step - 1] <= v1 ? step : 0;
          p2 += b[p2 + step - 1] <= v2 ? step : 0;
          p3 += b[p3 + step - 1] <= v3 ? step : 0;
        }
        row[i] = static_cast<uint8_t>(p0);
        row[i + 1] = static_cast<uint8_t>(p1);
        row[i + 2] = static_cast<uint8_t>(p2);
        row[i + 3] = static_cast<uint8_t>(p3);
      }
      for (; i < n_; ++i) {
        int pos = 0;
        for (int step = kMaxBins / 2; step >= 1; step >>= 1) pos += b[pos + step - 1] <= values[i] ? step : 0;
        row[i] = static_cast<uint8_t>(pos);
      }
    }
  });
}

std::vector<Split> Booster::BestSplits(const std::vector<int>& idx, const std::vector<uint8_t>& side, int sides) const {
  const int threads = std::max(1, std::min(o_.threads, f_));
  std::vector<std::vector<Split>> best(threads, std::vector<Split>(sides));
  internal::ParallelBlocks(f_, threads, [&](int block, int begin, int end) {
    std::vector<double> hw(static_cast<size_t>(kMaxBins) * sides), hs(static_cast<size_t>(kMaxBins) * sides);
    std::vector<double> tw(sides), ts(sides);
    std::vector<Split>& mine = best[block];
    for (int f = begin; f < end; ++f) {
      // Weighted histograms of the labels per bin, one per group.
      std::fill(hw.begin(), hw.end(), 0.0);
      std::fill(hs.begin(), hs.end(), 0.0);
      const uint8_t* row = &bins_[static_cast<size_t>(f) * n_];
      for (size_t k = 0; k < idx.size(); ++k) {
        const int i = idx[k];
        const size_t b = static_cast<size_t>(side[k]) * kMaxBins + row[i];
        hw[b] += w_[i];
        hs[b] += w_[i] * labels_[i];
      }
      // Scan the borders: the left part is bins 0..b.
      const int nb = nbins_[f];
      for (int g = 0; g < sides; ++g) {
        const double* W = &hw[static_cast<size_t>(g) * kMaxBins];
        const double* S = &hs[static_cast<size_t>(g) * kMaxBins];
        double wt = 0, st = 0;
        for (int b = 0; b < nb; ++b) wt += W[b], st += S[b];
        double wl = 0, sl = 0;
        for (int b = 0; b + 1 < nb; ++b) {
          wl += W[b];
          sl += S[b];
          const double wr = wt - wl, sr = st - sl;
          if (W[b] == 0 && b > 0) continue;  // same partition as the previous border
          if (wl <= 0 || wr <= 1e-300 * wt) continue;
          const Split s{sl * sl / wl + sr * sr / wr, f, b};
          if (s.Beats(mine[g])) mine[g] = s;
        }
      }
    }
  });
  std::vector<Split> out(sides);
  for (int t = 0; t < threads; ++t) {
    for (int g = 0; g < sides; ++g) {
      if (best[t][g].Beats(out[g])) out[g] = best[t][g];
    }
  }
  return out;
}

float Booster::ExactThreshold(const Split& s, std::vector<float>* values) const {
  values->resize(n_);
  src_.Values(s.feature, values->data());
  const uint8_t* row = &bins_[static_cast<size_t>(s.feature) * n_];
  float lo = -INFINITY, hi = INFINITY;
  for (int i = 0; i < n_; ++i) {
    const float v = (*values)[i];
    if (row[i] <= s.bin) {
      lo = std::max(lo, v);
    } else {
      hi = std::min(hi, v);
    }
  }
  assert(lo < hi);
  return Between(lo, hi);
}

std::vector<int> Booster::Trimmed() const {
  std::vector<int> order(n_);
  std::iota(order.begin(), order.end(), 0);
  if (o_.weight_trim_rate >= 1.0) return order;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return w_[a] > w_[b] || (w_[a] == w_[b] && a < b); });
  const double total = std::accumulate(w_.begin(), w_.end(), 0.0);
  double acc = 0;
  size_t keep = 0;
  while (keep < order.size() && acc < o_.weight_trim_rate * total) acc += w_[order[keep++]];
  order.resize(std::max<size_t>(keep, 1));
  std::sort(order.begin(), order.end());
  return order;
}

BoostedStage Booster::Run() {
  ComputeBins();
  w_.assign(n_, 1.0 / n_);
  int num_pos = 0;
  for (int y : labels_) num_pos += y > 0;
  const int num_neg = n_ - num_pos;
  BoostedStage out;
  out.sums.assign(n_, 0.0);
  std::vector<float> values;
  std::vector<double> pos_sums;

  for (int round = 0; round < o_.max_weak_count; ++round) {
    // 1. The root split on the (trimmed) samples.
    std::vector<int> idx = Trimmed();
    std::vector<uint8_t> side(idx.size(), 0);
    const Split root = BestSplits(idx, side, 1)[0];
    if (!root.valid()) break;  // no feature separates anything
    const float root_t = ExactThreshold(root, &values);

    // 2. Depth 2: split each side again when that lowers the error.
    struct Part {
      double w = 0, s = 0;
    };
    Part parts[2];
    for (size_t k = 0; k < idx.size(); ++k) {
      side[k] = values[idx[k]] < root_t ? 0 : 1;
      parts[side[k]].w += w_[idx[k]];
      parts[side[k]].s += w_[idx[k]] * labels_[idx[k]];
    }
    Split child[2];
    float child_t[2] = {0, 0};
    if (o_.max_depth >= 2) {
      const std::vector<Split> c = BestSplits(idx, side, 2);
      for (int g = 0; g < 2; ++g) {
        const double before = parts[g].s * parts[g].s / parts[g].w;
        if (c[g].valid() && c[g].score > before * (1 + 1e-12) + 1e-300) {
          child[g] = c[g];
          child_t[g] = ExactThreshold(c[g], &values);
        }
      }
      src_.Values(root.feature, values.data());  // restore the root's values
    }

    // 3. The tree in breadth-first order; leaves hold the weighted mean label of their samples.
    WeakTree tree;
    tree.nodes.push_back({0, 0, root.feature, root_t});
    int next_node = 1, next_leaf = 0;
    int child_node[2] = {-1, -1};
    int leaf_index[2][2] = {{-1, -1}, {-1, -1}};
    for (int g = 0; g < 2; ++g) {
      int& link = g == 0 ? tree.nodes[0].left : tree.nodes[0].right;
      if (child[g].valid()) {
        child_node[g] = next_node++;
        link = child_node[g];
        tree.nodes.push_back({0, 0, child[g].feature, child_t[g]});
      } else {
        leaf_index[g][0] = next_leaf++;
        link = -leaf_index[g][0];
      }
    }
    for (int g = 0; g < 2; ++g) {
      if (child_node[g] < 0) continue;
      TreeNode& n = tree.nodes[child_node[g]];
      leaf_index[g][0] = next_leaf++;
      n.left = -leaf_index[g][0];
      leaf_index[g][1] = next_leaf++;
      n.right = -leaf_index[g][1];
    }
    // Which leaf every sample reaches.
    std::vector<int> leaf(n_);
    std::vector<float> child_values[2];
    for (int g = 0; g < 2; ++g) {
      if (child_node[g] < 0) continue;
      child_values[g].resize(n_);
      src_.Values(child[g].feature, child_values[g].data());
    }
    for (int i = 0; i < n_; ++i) {
      const int g = values[i] < root_t ? 0 : 1;
      leaf[i] = child_node[g] < 0 ? leaf_index[g][0] : leaf_index[g][child_values[g][i] < child_t[g] ? 0 : 1];
    }
    std::vector<double> lw(next_leaf, 0.0), ls(next_leaf, 0.0);
    for (int i : idx) {
      lw[leaf[i]] += w_[i];
      ls[leaf[i]] += w_[i] * labels_[i];
    }
    tree.leaves.resize(next_leaf);
    for (int l = 0; l < next_leaf; ++l) tree.leaves[l] = lw[l] > 0 ? static_cast<float>(ls[l] / lw[l]) : 0.f;

    // 4. Add the tree: stage sums (in double, as the detector), then the reweighting.
    double total = 0;
    for (int i = 0; i < n_; ++i) {
      const float h = tree.leaves[leaf[i]];
      out.sums[i] += h;
      w_[i] *= std::exp(-labels_[i] * static_cast<double>(h));
      total += w_[i];
    }
    for (double& w : w_) w /= total;
    out.stage.trees.push_back(std::move(tree));

    // 5. The stage threshold keeping min_hit_rate of the positives, and the rates it gives.
    pos_sums.clear();
    for (int i = 0; i < n_; ++i) {
      if (labels_[i] > 0) pos_sums.push_back(out.sums[i]);
    }
    std::sort(pos_sums.begin(), pos_sums.end());
    const int at = std::clamp(static_cast<int>(std::floor((1.0 - o_.min_hit_rate) * num_pos)), 0, num_pos - 1);
    out.stage.threshold = static_cast<float>(pos_sums[at]);
    const float loaded = CascadeEvaluator::LoadedThreshold(out.stage.threshold);
    int hits = 0, false_alarms = 0;
    for (int i = 0; i < n_; ++i) {
      const bool pass = !(out.sums[i] < loaded);
      (labels_[i] > 0 ? hits : false_alarms) += pass;
    }
    out.hit_rate = static_cast<double>(hits) / num_pos;
    out.false_alarm = static_cast<double>(false_alarms) / num_neg;
    if (out.false_alarm <= o_.max_false_alarm) break;
  }
  return out;
}

}  // namespace

BoostedStage TrainBoostedStage(const FeatureSource& source, const std::vector<int>& labels, const BoostOptions& options) {
  assert(static_cast<int>(labels.size()) == source.num_samples());
  Booster b(source, labels, options);
  return b.Run();
}

}  // namespace splintr::cascade
