// Per-ridge extraction and comparison times at 640x480 and on a fused 1280x480 pair
// (median of N runs), and the whole fingerprint as a ratio to SIFT detect+compute alone.
// The verified profile's whole comparison beside the thesis's (issue 13: extra cost < 2x).
// Prints a markdown table. Usage: bench_fingerprint [RUNS]  (default 11, at least 10)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <yaml-cpp/yaml.h>

#include "bench_args.h"
#include "common/errors.h"
#include "common/process.h"
#include "splintr/compare.h"
#include "splintr/config.h"
#include "splintr/scene.h"
#include "splintr/synthetic.h"

namespace {

template <typename F>
double MedianMs(int runs, F&& f) {
  std::vector<double> ms;
  for (int i = 0; i < runs; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::nth_element(ms.begin(), ms.begin() + ms.size() / 2, ms.end());
  return ms[ms.size() / 2];
}

}  // namespace

namespace {
int Measure(int runs);
}  // namespace

int main(int argc, char** argv) {
  common::TuneAllocator();
  const bench::Args args("bench_fingerprint", "[RUNS]  (default 11, at least 10)");
  args.HelpIfAsked(argc, argv);
  if (argc > 2) args.Fail("at most one argument (RUNS)");
  if (argc > 1 && argv[1][0] == '-') args.Unknown(argv[1]);
  const int runs = argc > 1 ? static_cast<int>(args.Whole("RUNS", argv[1], 10, 100000)) : 11;
  // A configuration that does not load (the verified profile, the object images): one line, exit 2.
  return bench::Run("bench_fingerprint", [&] { return Measure(runs); });
}

namespace {

int Measure(int runs) {
  namespace syn = splintr::synthetic;

  // An object database of three logos, one of which is in the scene.
  const std::string dir = (std::filesystem::temp_directory_path() / "splintr_bench_objects").string();
  std::filesystem::create_directories(dir);
  YAML::Node root;
  for (int i = 0; i < 3; ++i) {
    const std::string path = dir + "/logo" + std::to_string(i) + ".png";
    cv::imwrite(path, syn::TexturedPatch({160, 120}, 500 + i));
    root["ridges"]["object"]["objects"]["logo " + std::to_string(i)] = path;
  }
  const splintr::Config config = splintr::Config::FromYaml(root, "<bench>");
  // The verified profile (assets/profiles/verified.yaml): its compare and ridges keys over the
  // same configuration (its slam keys do not change a comparison).
  const std::string profile = std::string(SPLINTR_SOURCE_DIR) + "/assets/profiles/verified.yaml";
  const YAML::Node overlay = common::AsInputError(profile, [&] { return YAML::LoadFile(profile); });
  YAML::Node verified_root = YAML::Clone(root);
  for (const auto& kv : overlay["compare"]) verified_root["compare"][kv.first.as<std::string>()] = kv.second;
  for (const auto& ridge : overlay["ridges"]) {
    for (const auto& kv : ridge.second) verified_root["ridges"][ridge.first.as<std::string>()][kv.first.as<std::string>()] = kv.second;
  }
  const splintr::Config verified = splintr::Config::FromYaml(verified_root, profile);

  std::printf("| image | ridge | features | extract ms | compare ms |\n|---|---|---:|---:|---:|\n");
  for (int views : {1, 2}) {
    splintr::Scene scene, again;
    for (int v = 0; v < views; ++v) {
      cv::Mat img = syn::Place({640, 480}, 900 + v);
      if (v == 0) syn::PasteWarped(img, cv::imread(dir + "/logo0.png"), {400, 200}, 15, 0.9);
      scene.views.push_back({img, cv::Mat()});
      again.views.push_back({syn::Revisit(img, 10, 5, 2.0, 1.02, 1.5, 11 + v), cv::Mat()});
    }
    const splintr::FusedScene fused = splintr::Fuse(scene), fused2 = splintr::Fuse(again);
    const std::string label = views == 1 ? "640x480" : "1280x480 (fused pair)";
    for (const splintr::RidgeSlot& slot : config.ridges) {
      std::shared_ptr<const splintr::RidgeData> a, b;
      // A fresh scene cache per run: each ridge's standalone cost, SIFT included.
      const double ex = MedianMs(runs, [&] {
        splintr::FusedScene f = fused;
        f.cache = std::make_shared<splintr::SceneCache>();
        a = slot.ridge->Extract(f);
      });
      b = slot.ridge->Extract(fused2);
      const double cmp = MedianMs(runs, [&] { slot.ridge->Compare(*b, *a); });
      std::printf("| %s | %s | %d | %.1f | %.2f |\n", label.c_str(), slot.name.c_str(), a->FeatureCount(), ex, cmp);
    }
    // The whole fingerprint (fusing, then every ridge sharing one SIFT pass) against SIFT
    // detect+compute alone.
    splintr::Fingerprint fa, fb = config.Extract(again);
    const double whole = MedianMs(runs, [&] { fa = config.Extract(scene); });
    const double whole_cmp = MedianMs(runs, [&] { splintr::Compare(config, fb, fa); });
    cv::Ptr<cv::SIFT> sift = cv::SIFT::create();
    const double sift_ms = MedianMs(runs, [&] {
      std::vector<cv::KeyPoint> k;
      cv::Mat d;
      sift->detectAndCompute(fused.gray, cv::noArray(), k, d);
    });
    std::printf("| %s | **whole fingerprint** | | %.1f (%.2fx SIFT alone: %.1f ms) | %.2f |\n", label.c_str(), whole,
                whole / sift_ms, sift_ms, whole_cmp);
    // The verified profile compares the same fingerprints (its verified keypoints: mutual
    // matches and a homography per view pair and arrangement); a map's word frequencies as the
    // SLAM engine keeps them (here: the one node).
    splintr::DocumentFrequencies words;
    words.documents = 1;
    if (const splintr::RidgeData* t = fa.Find("text")) {
      for (const std::string& w : t->Terms()) words.Add(w);
    }
    splintr::CompareContext cc;
    cc.word_frequencies = &words;
    const splintr::CompareReport vr = splintr::Compare(verified, fb, fa, cc);
    const double verified_cmp = MedianMs(runs, [&] { splintr::Compare(verified, fb, fa, cc); });
    std::printf("| %s | **verified profile compare** (%d arrangement(s), total %.3f vs thesis %.3f) | | | %.2f (%.2fx thesis) |\n",
                label.c_str(), vr.arrangements, vr.total, splintr::Compare(config, fb, fa).total, verified_cmp,
                verified_cmp / whole_cmp);
  }
  std::printf("\nmedian of %d runs; %d hardware threads; OpenCV %s\n", runs, cv::getNumberOfCPUs(), CV_VERSION);
  std::filesystem::remove_all(dir);
  return 0;
}

}  // namespace
