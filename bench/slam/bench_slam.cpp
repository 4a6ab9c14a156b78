// SLAM loop-detection step time against map size, exhaustive (thesis §5.2.2: the input
// compared with every node) and index mode (issue 15: the candidate index's top K, then the
// full comparison), on maps of distinct places.
//
// Places: N distinct synthetic scenes (splintr::synthetic::Place, one seed each: random
// textured rectangles, ellipses, strokes and glyphs, SIFT-rich like the rendered hallways'
// posters), one 640x480 view per place, fingerprinted once each with the keypoint, colour
// and line ridges (text and object off: their extraction would take hours at 10^4 places;
// the comparison time is the keypoint ridge's). No place is reused: node i is place i.
// Probes: revisits of random mapped places (synthetic::Revisit: shifted, rotated, scaled,
// noisy), each a loop-detection step on the map (the robot lost: loop detection from the last
// node). Every probe's step is timed in index mode; the first `--exhaustive` probes are also
// timed in exhaustive mode, and with them the retrieval recall is measured (the share of
// probes whose every exhaustive match is among the candidates).
// Also: resident memory per node (the process's RSS growth over building the map, and the
// candidate index's own bytes), the map.db size and the time to open it (load + index rebuild
// from the stored BoW vectors).
//
// With --paged MB (issue 15, descriptors on disk) instead: each map is built place by place and
// committed every 1,000 nodes with slam.store.descriptors_on_disk and a page cache of MB (so
// any size fits in memory), opened again that way, and probed in index mode (the page cache
// cold at the first probe); the table gives the open's time, the heap the opened map and its
// index hold per node (mallinfo2: bytes allocated and not freed, so memory the allocator keeps
// after frees does not hide it) and of that the candidate index's own bytes
// (CandidateIndex::MemoryBytes), the step, the probes whose revisited place was among the
// candidates (both modes), and the cache's hits and misses; with --exhaustive E
// also the retrieval recall of the first E probes (each stepped again with
// slam.index.measure_recall, untimed: every node scored, so slow on large maps), and under the
// table a line per missed node: its total and ridges, its keypoints, its fused rank.
// Both modes also count "top match in candidates": probes whose best-scoring exhaustive match
// (the one a loop-detection step acts on first) was among the candidates; a probe without
// exhaustive matches counts as held.
// --profile FILE: the comparison of a profile overlay (e.g. assets/profiles/verified.yaml: its
// compare and ridges sections; the fingerprints are the same) instead of the thesis's.
// --reuse (with --paged): a map kept by an earlier --keep run of the same size is opened
// instead of built again (building 100,000 places takes most of an hour); kept again.
//
// Usage: bench_slam [--probes P] [--exhaustive E] [--top-k K] [--source-depth D] [--vocabulary FILE]
//                   [--store] [--paged MB] [--keep] [--reuse] [--profile FILE] [SIZES...]
//        (defaults: 20 probes, 3 exhaustive (with --paged: none unless given), K = slam.index.top_k's default,
//        D = slam.index.source_depth's (each source's ranking depth before the fusion), the
//        shipped vocabulary, no store; sizes 1000 10000)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <malloc.h>
#include <opencv2/core.hpp>
#include <yaml-cpp/yaml.h>

#include "bench_args.h"
#include "common/format.h"
#include "common/options.h"
#include "common/process.h"
#include "common/rng.h"
#include "splintr/page_cache.h"
#include "splintr/scene.h"
#include "splintr/slam/engine.h"
#include "splintr/slam/store.h"
#include "splintr/synthetic.h"

namespace {

using Clock = std::chrono::steady_clock;
double Ms(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

double Percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t i = std::min(v.size() - 1, static_cast<size_t>(p * static_cast<double>(v.size() - 1) + 0.5));
  return v[i];
}

// Resident set size, bytes (/proc/self/statm).
double RssBytes() {
  FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  long pages = 0, resident = 0;
  if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
  std::fclose(f);
  return static_cast<double>(resident) * 4096.0;
}

// Heap bytes allocated and not freed (glibc).
double HeapBytes() {
  const struct mallinfo2 m = mallinfo2();
  return static_cast<double>(m.uordblks) + static_cast<double>(m.hblkhd);
}

splintr::Fingerprint Extract(const splintr::Config& config, const cv::Mat& view) {
  splintr::Scene s;
  s.views.push_back({view, cv::Mat()});
  return config.Extract(s);
}

// A probe: a revisit of a random one of the n places (shifted, rotated, scaled, noisy).
// `place_out`: the revisited place (= its node).
splintr::Fingerprint Probe(const splintr::Config& config, int n, common::SplitMix64* rng, int* place_out) {
  namespace syn = splintr::synthetic;
  const int place = static_cast<int>(rng->Below(static_cast<uint64_t>(n)));
  *place_out = place;
  const cv::Mat view =
      syn::Revisit(syn::Place({640, 480}, 1000003ull + place), rng->Uniform(-20, 20), rng->Uniform(-15, 15),
                   rng->Uniform(-5, 5), rng->Uniform(0.95, 1.05), 3.0, rng->Next());
  return Extract(config, view);
}

// The nodes a loop-detection step from `state`'s current node compares in full in index mode:
// the index's top K and the look-ahead set.
std::vector<int> StepCandidates(const splintr::slam::CandidateIndex& index, const splintr::slam::SlamState& state,
                                const splintr::Fingerprint& probe) {
  std::vector<int> c = index.Candidates(index.KeysOf(probe));
  if (state.belief.current >= 0) {
    for (int x : state.map.LookAhead(state.belief.current)) c.push_back(x);
  }
  return c;
}

// Whether those hold node `place` (the place the probe revisits).
bool CandidatesHold(const splintr::slam::CandidateIndex& index, const splintr::slam::SlamState& state,
                    const splintr::Fingerprint& probe, int place) {
  const std::vector<int> c = StepCandidates(index, state, probe);
  return std::find(c.begin(), c.end(), place) != c.end();
}

// One recall probe's account: whether every exhaustive match was among the candidates
// (`complete`), whether the best-scoring one was (`top`: what a loop-detection step acts on
// first), and a line per missed node (its total and ridges, its fused rank, the revisited
// place's own total) for the notes under the table.
struct RecallCheck {
  bool complete = false;
  bool top = false;
  std::vector<std::string> misses;
};

// "keypoints n (probe m)": a node's keypoint count beside the probe's (eq. 4.1's ratio is noisy
// over few matches).
std::string Keypoints(const splintr::slam::SlamState& state, int node, const splintr::Fingerprint& probe) {
  return "keypoints " + std::to_string(state.map.node(node).fingerprints.front().Count("keypoint")) + " (probe " +
         std::to_string(probe.Count("keypoint")) + ")";
}

// IndexSearch::ranks' value in words.
std::string RankText(int rank) {
  if (rank < 0) return "ranked by no source within its depth";
  if (rank == 0) return "in the look-ahead set";
  return "fused rank " + std::to_string(rank);
}

RecallCheck CheckRecall(const splintr::slam::Event& e, const splintr::slam::NodeSimilarity& similarity,
                        const splintr::slam::SlamState& state, const splintr::Fingerprint& probe, int probe_index,
                        int place) {
  namespace slam = splintr::slam;
  RecallCheck r;
  r.complete = !e.index_searches.empty();  // a loop-detection step searches the map
  r.top = r.complete;
  const splintr::CompareContext context = slam::CompareContextOf(state);
  for (const slam::IndexSearch& search : e.index_searches) {
    r.complete = r.complete && search.measured && search.missed.empty();
    if (!search.measured || search.exhaustive.empty()) continue;
    std::vector<int> nodes = search.exhaustive;
    nodes.push_back(place);
    const std::vector<slam::NodeScore> scores = similarity.Score(state.map, nodes, probe, state.belief.step, context);
    size_t best = 0;
    for (size_t i = 1; i + 1 < scores.size(); ++i) {
      if (scores[i].total > scores[best].total) best = i;
    }
    const bool best_missed =
        std::find(search.missed.begin(), search.missed.end(), search.exhaustive[best]) != search.missed.end();
    r.top = r.top && !best_missed;
    for (size_t i = 0; i + 1 < scores.size(); ++i) {
      if (std::find(search.missed.begin(), search.missed.end(), search.exhaustive[i]) == search.missed.end()) continue;
      std::string ridges;
      for (const auto& [name, value] : scores[i].ridges) {
        ridges += (ridges.empty() ? "" : ", ") + name + " " + (value ? common::FormatFixed(*value, 3) : "excluded");
      }
      r.misses.push_back("probe " + std::to_string(probe_index) + " (revisits node " + std::to_string(place) +
                         ", total " + common::FormatFixed(scores.back().total, 3) + "): missed node " +
                         std::to_string(search.exhaustive[i]) + ", total " + common::FormatFixed(scores[i].total, 3) +
                         " (" + ridges + "; " + Keypoints(state, search.exhaustive[i], probe) + "), " +
                         RankText(search.ranks[i]) +
                         (best_missed && i == best ? "; the best-scoring match" : "; not the best-scoring match"));
    }
  }
  return r;
}

// --paged: each map built place by place and committed every 1,000 nodes with descriptors on
// disk (each commit spills its nodes' keypoints, so memory stays bounded at any size), then
// opened again that way and probed in index mode.
int RunPaged(const splintr::Config& config, const splintr::slam::SlamOptions& indexed,
             const splintr::slam::NodeSimilarity& similarity, const std::vector<int>& sizes, int probes, int cache_mb,
             int exhaustive_probes, bool keep, bool reuse) {
  namespace syn = splintr::synthetic;
  namespace slam = splintr::slam;
  slam::MapStoreOptions options;
  options.descriptors_on_disk = true;
  options.descriptor_cache_mb = cache_mb;
  std::printf(
      "| map nodes | build s | map.db MB | open s | heap per node KB (opened map + index) | of which index KB | "
      "index step ms median / p95 (probes) | nodes compared | recall | top match in candidates | place in candidates | "
      "page cache hits / misses | cache MB after |\n"
      "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  std::vector<std::string> notes;  // the recall misses, printed under the table
  double keypoints = 0, places = 0;
  for (int n : sizes) {
    const std::string db =
        (std::filesystem::temp_directory_path() / ("bench_slam_paged_" + std::to_string(n) + ".db")).string();
    const bool reused = reuse && std::filesystem::exists(db);
    if (!reused) {
      for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(db + suffix);
    }
    auto t = Clock::now();
    if (!reused) {
      slam::MapStore store(db, slam::MapStore::Mode::kReadWrite, config, options);
      slam::SlamState base;
      slam::CandidateIndex index(indexed.index);
      constexpr int kChunk = 1000;
      for (int c = 0; c < n; c += kChunk) {
        const int end = std::min(n, c + kChunk);
        std::vector<splintr::Fingerprint> chunk(static_cast<size_t>(end - c));
        cv::parallel_for_(cv::Range(c, end), [&](const cv::Range& r) {
          for (int i = r.start; i < r.end; ++i) chunk[i - c] = Extract(config, syn::Place({640, 480}, 1000003ull + i));
        });
        for (int i = c; i < end; ++i) {
          keypoints += chunk[i - c].Count("keypoint");
          places += 1;
          base.map.AddNode(chunk[i - c], i);
          if (i > 0) base.map.AddEdge(i - 1, i, slam::EdgeKind::kTravel, i);
          index.Add(i, index.KeysOf(chunk[i - c]));
        }
        base.belief.step = end - 1;
        base.belief.current = end - 1;
        base.belief.inputs = end;
        base.belief.keypoint_sum = keypoints / places * end;
        slam::Event e;
        e.step = end - 1;
        store.Commit(base, e, {}, &index);
      }
    }
    const double build_s = Ms(t) / 1000;
    double db_mb = 0;
    std::error_code ec;
    for (const char* suffix : {"", "-wal"}) {
      if (std::filesystem::exists(db + suffix, ec))
        db_mb += static_cast<double>(std::filesystem::file_size(db + suffix)) / 1e6;
    }
    // The page cache emptied (what the commits spilled into it), so the heap's growth over the
    // open is what the opened map and index hold (the open reads no page).
    splintr::SetPageCacheBudget(0);
    const double heap_before = HeapBytes();
    t = Clock::now();
    slam::MapStore s(db, slam::MapStore::Mode::kReadOnly, config, options);
    const slam::SlamState loaded = s.Load();
    const auto rebuilt = slam::BuildCandidateIndex(indexed, loaded.map, s.BowRecords(), db);
    const double open_s = Ms(t) / 1000;
    if (loaded.map.size() != n) {
      std::fprintf(stderr, "%s: %d nodes, not %d (a kept map of an interrupted build?)\n", db.c_str(),
                   loaded.map.size(), n);
      return 2;
    }
    const double heap_node = (HeapBytes() - heap_before) / n;
    const double index_node = static_cast<double>(rebuilt->MemoryBytes()) / n;
    if (reused) {
      for (const slam::MapNode& node : loaded.map.nodes()) keypoints += node.fingerprints.front().Count("keypoint");
      places += n;
    }
    // Probes: revisits of random places, each a loop-detection step from the last node.
    const splintr::PageCacheStats c0 = splintr::GetPageCacheStats();
    common::SplitMix64 rng(static_cast<uint64_t>(n));
    std::vector<double> ms;
    double compared = 0;
    std::vector<splintr::Fingerprint> recall_probes;
    std::vector<int> recall_places;
    int found = 0;  // probes whose revisited place was among the candidates
    for (int p = 0; p < probes; ++p) {
      int place = -1;
      const splintr::Fingerprint probe = Probe(config, n, &rng, &place);
      if (p < exhaustive_probes) {
        recall_probes.push_back(probe);
        recall_places.push_back(place);
      }
      slam::SlamState st = loaded;
      slam::CandidateIndex copy = *rebuilt;
      t = Clock::now();
      compared += slam::Step(indexed, similarity, &st, probe, "", &copy).compared;
      ms.push_back(Ms(t));
      found += CandidatesHold(*rebuilt, loaded, probe, place);
    }
    const splintr::PageCacheStats c1 = splintr::GetPageCacheStats();
    // Retrieval recall on the first `exhaustive_probes` probes: the same step with
    // slam.index.measure_recall (every node scored too), complete when no exhaustive match was
    // missing from the candidates (untimed; after the cache statistics).
    int complete = 0, top = 0;
    for (size_t p = 0; p < recall_probes.size(); ++p) {
      slam::SlamOptions o = indexed;
      o.index.measure_recall = true;
      slam::SlamState st = loaded;
      slam::CandidateIndex copy = *rebuilt;
      const slam::Event e = slam::Step(o, similarity, &st, recall_probes[p], "", &copy);
      const RecallCheck check =
          CheckRecall(e, similarity, loaded, recall_probes[p], static_cast<int>(p), recall_places[p]);
      complete += check.complete;
      top += check.top;
      for (const std::string& m : check.misses) notes.push_back(std::to_string(n) + " nodes, " + m);
    }
    const std::string of = "/" + std::to_string(recall_probes.size());
    const std::string recall_text = recall_probes.empty() ? "-" : std::to_string(complete) + of;
    const std::string top_text = recall_probes.empty() ? "-" : std::to_string(top) + of;
    const std::string build_text = reused ? "reused" : common::FormatFixed(build_s, 0);
    std::printf(
        "| %d | %s | %.0f | %.2f | %.1f | %.1f | %.1f / %.1f (%d) | %.1f | %s | %s | %d/%d | %llu / %llu | %.0f |\n", n,
        build_text.c_str(), db_mb, open_s, heap_node / 1024, index_node / 1024, Percentile(ms, 0.5),
        Percentile(ms, 0.95), probes, compared / probes, recall_text.c_str(), top_text.c_str(), found, probes,
        static_cast<unsigned long long>(c1.hits - c0.hits), static_cast<unsigned long long>(c1.misses - c0.misses),
        static_cast<double>(c1.bytes) / 1e6);
    std::fflush(stdout);
    if (keep || reuse) {
      std::fprintf(stderr, "kept %s\n", db.c_str());
    } else {
      for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(db + suffix);
    }
  }
  std::printf("\n%.0f keypoints per fingerprint on average; K = %d; source depth %d; page cache %d MB; %d threads\n",
              keypoints / places, indexed.index.top_k, indexed.index.source_depth, cache_mb, cv::getNumberOfCPUs());
  if (!notes.empty()) std::printf("\nRecall misses (exhaustive matches not among the candidates):\n");
  for (const std::string& m : notes) std::printf("- %s\n", m.c_str());
  return 0;
}

}  // namespace

int Main(int argc, char** argv) {
  common::TuneAllocator();
  namespace syn = splintr::synthetic;
  namespace slam = splintr::slam;
  int probes = 20, exhaustive_probes = 3, top_k = slam::CandidateIndexOptions{}.top_k;
  int source_depth = slam::CandidateIndexOptions{}.source_depth;
  bool store = false, keep = false;  // keep: leave the map.db files in the temporary directory
  bool reuse = false;                // reuse: open a kept map.db of the size instead of building it
  bool exhaustive_set = false;       // --paged measures recall only when --exhaustive is given
  std::string profile;               // a profile overlay (assets/profiles/*.yaml); "" = thesis
  int paged_mb = -1;                 // < 0: descriptors in memory
  std::string vocabulary = slam::DefaultVocabularyPath();
  std::vector<int> sizes;
  const bench::Args args("bench_slam",
                         "[--probes P] [--exhaustive E] [--top-k K] [--source-depth D] [--vocabulary FILE] [--store] "
                         "[--paged MB] [--keep] [--reuse] [--profile FILE] [SIZES...]");
  args.HelpIfAsked(argc, argv);
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto whole = [&](long least) {
      return static_cast<int>(args.Whole(a, args.Value(argc, argv, &i), least, 100000000));
    };
    if (a == "--probes") {
      probes = whole(1);
    } else if (a == "--exhaustive") {
      exhaustive_probes = whole(0);
      exhaustive_set = true;
    } else if (a == "--top-k") {
      top_k = whole(1);
    } else if (a == "--source-depth") {
      source_depth = whole(1);
    } else if (a == "--vocabulary") {
      vocabulary = args.Value(argc, argv, &i);
    } else if (a == "--store") {
      store = true;
    } else if (a == "--keep") {
      keep = true;
    } else if (a == "--reuse") {
      reuse = true;
    } else if (a == "--profile") {
      profile = args.Value(argc, argv, &i);
    } else if (a == "--paged") {
      paged_mb = static_cast<int>(args.Whole(a, args.Value(argc, argv, &i), 0, 1048576));  // MapStoreOptions' range
    } else if (!a.empty() && a[0] == '-') {
      args.Unknown(argv[i]);
    } else {
      sizes.push_back(static_cast<int>(args.Whole("map size", argv[i], 2, 100000000)));
    }
  }
  if (sizes.empty()) sizes = {1000, 10000};
  const int largest = *std::max_element(sizes.begin(), sizes.end());
  std::vector<std::string> written;  // map.db files

  // The configuration: the thesis's, text and object ridges off (extraction time); with
  // --profile FILE, that overlay's compare and ridges sections merged over it (key by key, the
  // overlay's values win, as a scenario's profiles), its files resolved beside it.
  YAML::Node root = YAML::Load("ridges: {text: {enabled: false}, object: {enabled: false}}");
  std::string config_source = "<bench>";
  if (!profile.empty()) {
    const YAML::Node overlay = common::AsInputError(profile, [&] { return YAML::LoadFile(profile); });
    for (const char* section : {"compare", "ridges"}) {
      if (overlay[section]) common::MergeYaml(root[section], overlay[section]);
    }
    root["ridges"]["text"]["enabled"] = false;
    root["ridges"]["object"]["enabled"] = false;
    config_source = profile;
  }
  const splintr::Config config = splintr::Config::FromYaml(root, config_source);
  slam::SlamOptions exhaustive;
  slam::SlamOptions indexed;
  indexed.candidates = slam::Candidates::kIndex;
  indexed.index.top_k = top_k;
  indexed.index.source_depth = source_depth;
  if (const std::string m = indexed.index.Validate(); !m.empty()) args.Fail("slam.index." + m);
  indexed.index.loaded = std::make_shared<const slam::Vocabulary>(slam::Vocabulary::Load(vocabulary));
  const slam::FingerprintSimilarity similarity(config);
  if (paged_mb >= 0)
    return RunPaged(config, indexed, similarity, sizes, probes, paged_mb, exhaustive_set ? exhaustive_probes : 0, keep,
                    reuse);

  // Every place's fingerprint, in parallel (each from its own seed: deterministic).
  const double rss0 = RssBytes();
  auto t = Clock::now();
  std::vector<splintr::Fingerprint> places(static_cast<size_t>(largest));
  cv::parallel_for_(cv::Range(0, largest), [&](const cv::Range& r) {
    for (int i = r.start; i < r.end; ++i) places[i] = Extract(config, syn::Place({640, 480}, 1000003ull + i));
  });
  double keypoints = 0;
  for (const splintr::Fingerprint& fp : places) keypoints += fp.Count("keypoint");
  std::fprintf(stderr, "%d places fingerprinted in %.0f s, %.0f keypoints each on average\n", largest, Ms(t) / 1000,
               keypoints / largest);

  std::printf(
      "| map nodes | exhaustive step ms median / p95 (probes) | index step ms median / p95 (probes) | "
      "nodes compared (index) | recall | top match in candidates | place in candidates | RSS per node KB | "
      "index per node KB | map.db MB | open s |\n"
      "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (int n : sizes) {
    // The map: a chain of n places, the candidate index built as the engine would.
    const double rss_before = RssBytes();
    slam::SlamState base;
    slam::CandidateIndex index(indexed.index);
    for (int i = 0; i < n; ++i) {
      base.map.AddNode(places[i], i);
      if (i > 0) base.map.AddEdge(i - 1, i, slam::EdgeKind::kTravel, i);
      index.Add(i, index.KeysOf(places[i]));
    }
    base.belief.step = n - 1;
    base.belief.current = n - 1;
    base.belief.inputs = n;
    base.belief.keypoint_sum = keypoints / largest * n;
    const double rss_node = (RssBytes() - rss_before + (n == sizes.front() ? rss_before - rss0 : 0)) / n;
    // Before the store block (its commit drops the BoW vectors the index kept until stored).
    const double index_node = static_cast<double>(index.MemoryBytes()) / n;

    // Probes: revisits of random places, each a loop-detection step from the last node.
    common::SplitMix64 rng(static_cast<uint64_t>(n));
    std::vector<double> ms_index, ms_exhaustive;
    int measured = 0, complete = 0, top = 0;
    double compared = 0;
    int found = 0;  // probes whose revisited place was among the candidates
    for (int p = 0; p < probes; ++p) {
      int place = -1;
      const splintr::Fingerprint probe = Probe(config, n, &rng, &place);
      found += CandidatesHold(index, base, probe, place);
      slam::SlamState st = base;
      slam::CandidateIndex copy = index;
      slam::SlamOptions o = indexed;
      o.index.measure_recall = false;
      t = Clock::now();
      const slam::Event e = slam::Step(o, similarity, &st, probe, "", &copy);
      ms_index.push_back(Ms(t));
      compared += e.compared;
      if (p < exhaustive_probes) {
        // The same step exhaustively: its time, and whether the candidates held its matches.
        slam::SlamState ex = base;
        t = Clock::now();
        const slam::Event full = slam::Step(exhaustive, similarity, &ex, probe);
        ms_exhaustive.push_back(Ms(t));
        const std::vector<int> cand = StepCandidates(index, base, probe);
        bool all = true;
        const slam::NodeScore* best = nullptr;  // the best-scoring exhaustive match
        for (const slam::NodeScore& s : full.scores) {
          if (!s.match) continue;
          if (std::find(cand.begin(), cand.end(), s.node) == cand.end()) all = false;
          if (!best || s.total > best->total) best = &s;
        }
        measured += 1;
        complete += all;
        top += !best || std::find(cand.begin(), cand.end(), best->node) != cand.end();
      }
    }

    // The store: every node committed (one transaction), then opened and the index rebuilt.
    double db_mb = 0, open_s = 0;
    if (store) {
      const std::string db =
          (std::filesystem::temp_directory_path() / ("bench_slam_" + std::to_string(n) + ".db")).string();
      for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(db + suffix);
      {
        slam::MapStore s(db, slam::MapStore::Mode::kReadWrite, config);
        slam::Event e;
        e.step = n - 1;
        s.Commit(base, e, {}, &index);
      }
      db_mb = static_cast<double>(std::filesystem::file_size(db)) / 1e6;
      std::error_code ec;
      if (std::filesystem::exists(db + "-wal", ec))
        db_mb += static_cast<double>(std::filesystem::file_size(db + "-wal")) / 1e6;
      t = Clock::now();
      {
        slam::MapStore s(db, slam::MapStore::Mode::kReadOnly, config);
        const slam::SlamState loaded = s.Load();
        const auto rebuilt = slam::BuildCandidateIndex(indexed, loaded.map, s.BowRecords(), db);
        if (rebuilt->size() != n) std::fprintf(stderr, "warning: rebuilt index has %d nodes\n", rebuilt->size());
        open_s = Ms(t) / 1000;
      }
      // Removed at the end: with descriptors on disk the places' fingerprints page from it.
      written.push_back(db);
    }
    char ex_text[64] = "-";
    if (!ms_exhaustive.empty()) {
      std::snprintf(ex_text, sizeof(ex_text), "%.0f / %.0f (%zu)", Percentile(ms_exhaustive, 0.5),
                    Percentile(ms_exhaustive, 0.95), ms_exhaustive.size());
    }
    char recall_text[32] = "-", top_text[32] = "-";
    if (measured > 0) {
      std::snprintf(recall_text, sizeof(recall_text), "%d/%d", complete, measured);
      std::snprintf(top_text, sizeof(top_text), "%d/%d", top, measured);
    }
    char store_text[64] = "- | -";
    if (store) std::snprintf(store_text, sizeof(store_text), "%.0f | %.1f", db_mb, open_s);
    std::printf("| %d | %s | %.1f / %.1f (%d) | %.1f | %s | %s | %d/%d | %.0f | %.1f | %s |\n", n, ex_text,
                Percentile(ms_index, 0.5), Percentile(ms_index, 0.95), probes, compared / probes, recall_text, top_text,
                found, probes, rss_node / 1024, index_node / 1024, store_text);
    std::fflush(stdout);
  }
  std::printf("\n%.0f keypoints per fingerprint on average; K = %d; source depth %d; %d threads\n", keypoints / largest,
              top_k, indexed.index.source_depth, cv::getNumberOfCPUs());
  for (const std::string& db : written) {
    if (keep) {
      std::fprintf(stderr, "kept %s\n", db.c_str());
    } else {
      for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(db + suffix);
    }
  }
  return 0;
}

// Bad input past the command line (the vocabulary, the profile): one line, exit 2.
int main(int argc, char** argv) {
  return bench::Run("bench_slam", [&] { return Main(argc, argv); });
}
