// BoW inverted index query time and memory against map size (issue 15). Synthetic nodes: each
// `words` descriptors' word ids drawn from a Zipf-like distribution over a 10^5-word vocabulary
// (k = 10, L = 5: p(rank r) ∝ 1 / r^s, ranks shuffled over the word ids), with the idf the
// distribution implies, log(1 / P(word in a node)) (what training on such nodes would learn).
// One index is grown to each size in turn; each size is queried with fresh nodes of the same
// distribution (new places: every node that shares a word is scored), asking for the top 10.
// Usage: bench_bow [--s EXPONENT] [--words N] [--queries Q] [SIZES...]
//        (defaults: s = 1, 800 words per node, 200 queries, sizes 1000 10000 100000)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "bench_args.h"
#include "common/process.h"
#include "common/rng.h"
#include "splintr/slam/bow_index.h"

namespace {

constexpr int kVocabularyWords = 100000;  // 10^5: VocabularyOptions' defaults (k = 10, L = 5)
constexpr int kTopK = 10;                 // results asked for per query
constexpr int kCounted = 20;              // queries whose scored nodes are counted

// Word ids of one node: `n` draws by inverse CDF over the cumulative rank probabilities.
std::vector<int> NodeWords(common::SplitMix64* rng, const std::vector<double>& cdf,
                           const std::vector<int>& rank_to_word, int n) {
  std::vector<int> w(n);
  for (int& x : w) {
    const double u = rng->Uniform() * cdf.back();
    const size_t r = std::upper_bound(cdf.begin(), cdf.end(), u) - cdf.begin();
    x = rank_to_word[std::min(r, cdf.size() - 1)];
  }
  return w;
}

double Percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const size_t i = std::min(v.size() - 1, static_cast<size_t>(std::ceil(p * v.size())) - 1);
  return v[i];
}

}  // namespace

int main(int argc, char** argv) {
  common::TuneAllocator();
  double s = 1.0;
  int words = 800, queries = 200;
  std::vector<int> sizes;
  const bench::Args args("bench_bow", "[--s EXPONENT] [--words N] [--queries Q] [SIZES...]");
  args.HelpIfAsked(argc, argv);
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--s")) {
      s = args.Real("--s", args.Value(argc, argv, &i), 0, 10);
    } else if (!std::strcmp(argv[i], "--words")) {
      words = static_cast<int>(args.Whole("--words", args.Value(argc, argv, &i), 1, kVocabularyWords));
    } else if (!std::strcmp(argv[i], "--queries")) {
      queries = static_cast<int>(args.Whole("--queries", args.Value(argc, argv, &i), 1, 1000000));
    } else if (argv[i][0] == '-') {
      args.Unknown(argv[i]);
    } else {
      sizes.push_back(static_cast<int>(args.Whole("map size", argv[i], 1, 10000000)));
    }
  }
  if (sizes.empty()) sizes = {1000, 10000, 100000};
  std::sort(sizes.begin(), sizes.end());

  // The distribution: Zipf over ranks, ranks shuffled onto word ids (seeded).
  common::SplitMix64 rng(15);
  std::vector<double> p(kVocabularyWords), cdf(kVocabularyWords);
  double total = 0;
  for (int r = 0; r < kVocabularyWords; ++r) total += p[r] = 1.0 / std::pow(r + 1.0, s);
  double acc = 0;
  for (int r = 0; r < kVocabularyWords; ++r) cdf[r] = acc += p[r] / total;
  std::vector<int> rank_to_word(kVocabularyWords);
  for (int r = 0; r < kVocabularyWords; ++r) rank_to_word[r] = r;
  for (int r = kVocabularyWords - 1; r > 0; --r) std::swap(rank_to_word[r], rank_to_word[rng.Below(r + 1)]);
  // idf = log(1 / P(word in a node)), P = 1 - (1 - p)^words.
  std::vector<float> idf(kVocabularyWords);
  for (int r = 0; r < kVocabularyWords; ++r) {
    const double in_node = -std::expm1(words * std::log1p(-p[r] / total));
    idf[rank_to_word[r]] = static_cast<float>(std::max(0.0, -std::log(in_node)));
  }

  std::printf("BoW index: %d-word vocabulary, %d words per node, Zipf s = %.2f, %d queries per size\n\n",
              kVocabularyWords, words, s, queries);
  std::printf(
      "| nodes | add us/node | query ms median | query ms p95 | nodes scored per query | entries per node | bytes per "
      "node |\n"
      "|---:|---:|---:|---:|---:|---:|---:|\n");
  splintr::slam::BowIndex index(idf, 0);
  common::SplitMix64 node_rng(1), query_rng(2);
  double entries = 0;
  for (int n : sizes) {
    // Grow the index to n nodes.
    const int from = index.size();
    double add_s = 0;
    for (int id = from; id < n; ++id) {
      const std::vector<int> w = NodeWords(&node_rng, cdf, rank_to_word, words);
      const auto t0 = std::chrono::steady_clock::now();
      entries += index.Add(id, w).entries.size();
      add_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    // Queries with fresh nodes (word drawing outside the timing).
    std::vector<double> ms;
    double scored = 0;
    for (int q = 0; q < queries; ++q) {
      const std::vector<int> w = NodeWords(&query_rng, cdf, rank_to_word, words);
      const auto t0 = std::chrono::steady_clock::now();
      const std::vector<splintr::slam::BowHit> hits = index.Query(w, kTopK);
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      if (q < kCounted) scored += index.Query(w, 0).size();  // untimed: how many nodes a query scores
    }
    std::printf("| %d | %.1f | %.3f | %.3f | %.0f | %.0f | %.0f |\n", n, 1e6 * add_s / std::max(1, n - from),
                Percentile(ms, 0.5), Percentile(ms, 0.95), scored / std::min(queries, kCounted), entries / n,
                double(index.MemoryBytes()) / n);
    std::fflush(stdout);
  }
  return 0;
}
