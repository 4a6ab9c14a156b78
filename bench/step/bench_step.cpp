// bench_step (issue 18): the cost of a whole two-view step of a scenario against its floor,
// one SIFT pass over the same fused views, measured in the same run. Runs the scenario's
// first N stops with the thesis profile only (no baselines, no other profile, no image-level
// protocol, no frames) and prints, per stage, the median and 95th percentile over the stops,
// then the ratio the issue asks for: median whole step / median SIFT pass.
//
//   bench_step [SCENARIO] [STOPS]     (defaults: scenarios/boyd_floor1.yaml, 10)
//
// "Whole step" = render (every view and companion) + fingerprint extraction (wall; its ridges
// run in parallel) + retrieval query + SLAM step (with the map store's commit): the step's
// cost without the overlap of the next step's render. The SIFT pass is
// KeypointRidge::DetectSift on the fused grey image with the scenario's SIFT options, timed
// after the run on the scenes the runner kept (the machine then does nothing else).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "bench_args.h"
#include "common/errors.h"
#include "common/process.h"
#include "common/threads.h"
#include "splintr/keypoint_ridge.h"
#include "splintr/object_ridge.h"
#include "splintr/scene.h"
#include "splintr/text/ocr.h"
#include "splintr/text/pipeline.h"
#include "splintr/text/validation.h"
#include "splintr/text_ridge.h"
#include "testbed/runner.h"
#include "testbed/scenario.h"

namespace {

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const size_t lo = static_cast<size_t>(pos), hi = std::min(v.size() - 1, lo + 1);
  return v[lo] + (v[hi] - v[lo]) * (pos - static_cast<double>(lo));
}

}  // namespace

int main(int argc, char** argv) {
  common::TuneAllocator();
  splintr::text::ConfigureTesseractProcess();  // OpenMP limited, Leptonica's messages to the log
  const bench::Args args("bench_step", "[SCENARIO] [STOPS]  (defaults: scenarios/boyd_floor1.yaml, 10)");
  args.HelpIfAsked(argc, argv);
  if (argc > 3) args.Fail("at most two arguments (SCENARIO, STOPS)");
  for (int i = 1; i < argc; ++i) {
    if (argv[i][0] == '-') args.Unknown(argv[i]);
  }
  const std::string path = argc > 1 ? argv[1] : std::string(SPLINTR_SOURCE_DIR) + "/scenarios/boyd_floor1.yaml";
  const int stops = argc > 2 ? static_cast<int>(args.Whole("STOPS", argv[2], 1, 1000)) : 10;
  try {
    testbed::Scenario s = testbed::LoadScenario(
        path, {"max_stops=" + std::to_string(stops), "baselines=[]", "profiles=[thesis]", "score.image_level=false",
               "frames=false", "goals=[]"});
    const auto dir = std::filesystem::temp_directory_path() / ("bench_step_" + std::to_string(::getpid()));
    std::map<std::string, std::vector<double>> ms;
    std::vector<splintr::Scene> scenes;
    std::vector<std::string> ridges;  // the extraction's stages, first-seen order
    testbed::RunOptions o;
    o.out_dir = dir.string();
    o.frames = false;
    o.on_step = [&](const testbed::StepCost& c) {
      ms["render"].push_back(c.render_ms);
      ms["extract"].push_back(c.extract_ms);
      for (const auto& [stage, t] : c.extract_stages_ms) {
        const std::string key = "  " + stage;
        if (!ms.count(key)) ridges.push_back(key);
        ms[key].push_back(t);
      }
      ms["retrieval"].push_back(c.retrieval_ms);
      ms["slam"].push_back(c.slam_ms);
      ms["whole step"].push_back(c.render_ms + c.extract_ms + c.retrieval_ms + c.slam_ms);
      if (c.scene) scenes.push_back(*c.scene);
    };
    const auto t0 = std::chrono::steady_clock::now();
    (void)testbed::RunScenario(s, o);
    const double run_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::filesystem::remove_all(dir);
    // Each kept scene fused once; the passes below share it (the keypoint ridge's SIFT, cached
    // in the fused scene, is what the object ridge then reuses, as in a run).
    std::vector<splintr::FusedScene> fused_scenes;
    for (const splintr::Scene& scene : scenes) fused_scenes.push_back(splintr::Fuse(scene, s.splintr.core.images));
    // The floor: one SIFT pass over each fused scene, the keypoint ridge's options.
    splintr::SiftOptions sift;
    if (const splintr::Ridge* ridge = s.splintr.core.FindRidge("keypoint"))
      sift = static_cast<const splintr::KeypointRidge&>(*ridge).options().sift;
    for (const splintr::FusedScene& fused : fused_scenes) {
      std::vector<cv::KeyPoint> kps;
      cv::Mat desc;
      const auto t = std::chrono::steady_clock::now();
      splintr::KeypointRidge::DetectSift(fused.gray, sift, &kps, &desc);
      ms["SIFT pass"].push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count());
    }
    // Each ridge alone on the same scenes, one after the other (the keypoint ridge computes the
    // scene's SIFT, which the object ridge then reuses from the scene's cache).
    std::vector<std::string> alone;
    for (const splintr::FusedScene& fused : fused_scenes) {
      for (const splintr::RidgeSlot& slot : s.splintr.core.ridges) {
        if (!slot.enabled || !slot.ridge) continue;
        const std::string key = "  " + slot.name + " alone";
        if (!ms.count(key)) alone.push_back(key);
        const auto t = std::chrono::steady_clock::now();
        (void)slot.ridge->Extract(fused);
        ms[key].push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count());
      }
    }
    // The text ridge's own stages on the same scenes: blobs, OCR calls' time.
    std::vector<double> blobs, detect, focus, ocr, sentences;
    // ... and with Tesseract's layout as a second source (ridges.text.layout, issue 17).
    std::vector<double> layout_total, layout_ms, layout_blocks, layout_sentences;
    // ... and per blob, by the character blobs its focus of attention kept: what the OCR
    // time buys (issue 18: which regions a cheap check could spare Tesseract).
    struct BlobClass {
      int blobs = 0, sentences = 0;
      double ocr_ms = 0;
    };
    std::map<int, BlobClass> blob_classes;
    if (const splintr::Ridge* ridge = s.splintr.core.FindRidge("text")) {
      const splintr::TextRidgeOptions& to = static_cast<const splintr::TextRidge&>(*ridge).options();
      splintr::TextRidgeOptions with_layout = to;
      with_layout.layout.enabled = true;
      const auto dictionary = splintr::text::Dictionary::Load(to.validation.dictionary, to.validation.user_words);
      for (const splintr::FusedScene& fused : fused_scenes) {
        const auto r = splintr::text::RunTextPipeline(fused.bgr, fused.bgr_hi, static_cast<int>(fused.views.size()), to,
                                                      *dictionary);
        blobs.push_back(r.blobs);
        detect.push_back(r.detect_ms);
        focus.push_back(r.focus_ms);
        ocr.push_back(r.ocr_ms);
        sentences.push_back(static_cast<double>(r.sentences.size()));
        for (const splintr::text::BlobRecord& b : r.blob_records) {
          BlobClass& c = blob_classes[std::min(b.components, 9)];
          c.blobs += 1;
          c.ocr_ms += b.ocr_ms;
          c.sentences += b.sentences;
        }
        const auto t = std::chrono::steady_clock::now();
        const auto l = splintr::text::RunTextPipeline(fused.bgr, fused.bgr_hi, static_cast<int>(fused.views.size()),
                                                      with_layout, *dictionary);
        layout_total.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count());
        layout_ms.push_back(l.layout_ms);
        layout_blocks.push_back(static_cast<double>(l.layout_boxes.size()));
        layout_sentences.push_back(static_cast<double>(l.sentences.size()));
      }
    }
    // The object ridge's two halves alone: recognition against the database (on the scene's
    // SIFT, computed first and not counted) and the cascades.
    std::vector<double> recognition, cascades;
    if (const splintr::Ridge* ridge = s.splintr.core.FindRidge("object")) {
      splintr::ObjectRidgeOptions only_db = static_cast<const splintr::ObjectRidge&>(*ridge).options(), only_cascades = only_db;
      only_db.cascades.clear();
      only_cascades.objects.clear();
      const splintr::ObjectRidge db(only_db), cc(only_cascades);
      for (const splintr::FusedScene& fused : fused_scenes) {
        (void)splintr::KeypointRidge::SceneSift(fused, only_db.sift);
        auto t = std::chrono::steady_clock::now();
        (void)db.Extract(fused);
        recognition.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count());
        t = std::chrono::steady_clock::now();
        (void)cc.Extract(fused);
        cascades.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count());
      }
    }
    std::vector<std::string> order = {"render", "extract"};
    order.insert(order.end(), ridges.begin(), ridges.end());
    for (const char* k : {"retrieval", "slam", "whole step", "SIFT pass"}) order.push_back(k);
    order.insert(order.end(), alone.begin(), alone.end());
    std::printf("bench_step: %s, %d stops, thesis profile; %.1f s wall\n\n", path.c_str(), stops, run_s);
    std::printf("| stage | median ms | p95 ms |\n|---|---:|---:|\n");
    for (const std::string& k : order)
      if (ms.count(k)) std::printf("| %s | %.1f | %.1f |\n", k.c_str(), Quantile(ms[k], 0.5), Quantile(ms[k], 0.95));
    if (!blobs.empty())
      std::printf("\ntext pipeline per scene (median / p95): blobs %.0f / %.0f, detection %.1f / %.1f ms, focus %.1f / %.1f ms, "
                  "OCR + validation %.1f / %.1f ms, sentences %.0f / %.0f\n",
                  Quantile(blobs, 0.5), Quantile(blobs, 0.95), Quantile(detect, 0.5), Quantile(detect, 0.95),
                  Quantile(focus, 0.5), Quantile(focus, 0.95), Quantile(ocr, 0.5), Quantile(ocr, 0.95),
                  Quantile(sentences, 0.5), Quantile(sentences, 0.95));
    if (!blob_classes.empty()) {
      std::printf("\ntext ridge blobs by the character blobs the focus of attention kept, over all %zu scenes:\n\n",
                  fused_scenes.size());
      std::printf("| characters kept | blobs | OCR ms (sum) | validated sentences |\n|---:|---:|---:|---:|\n");
      for (const auto& [k, c] : blob_classes)
        std::printf("| %s | %d | %.0f | %d |\n", k == 9 ? "9+" : std::to_string(k).c_str(), c.blobs, c.ocr_ms, c.sentences);
      std::printf("\n");
    }
    if (!layout_total.empty())
      std::printf("text pipeline with ridges.text.layout on (median / p95): whole %.1f / %.1f ms, of which layout analysis "
                  "and its blocks %.1f / %.1f ms; blocks read %.0f / %.0f, sentences %.0f / %.0f\n",
                  Quantile(layout_total, 0.5), Quantile(layout_total, 0.95), Quantile(layout_ms, 0.5),
                  Quantile(layout_ms, 0.95), Quantile(layout_blocks, 0.5), Quantile(layout_blocks, 0.95),
                  Quantile(layout_sentences, 0.5), Quantile(layout_sentences, 0.95));
    if (!recognition.empty())
      std::printf("object ridge per scene (median / p95): recognition (%zu objects, SIFT not counted) %.1f / %.1f ms, "
                  "cascades (%zu) %.1f / %.1f ms\n",
                  static_cast<const splintr::ObjectRidge&>(*s.splintr.core.FindRidge("object")).options().objects.size(),
                  Quantile(recognition, 0.5), Quantile(recognition, 0.95),
                  static_cast<const splintr::ObjectRidge&>(*s.splintr.core.FindRidge("object")).options().cascades.size(),
                  Quantile(cascades, 0.5), Quantile(cascades, 0.95));
    const double ratio = Quantile(ms["whole step"], 0.5) / std::max(1e-9, Quantile(ms["SIFT pass"], 0.5));
    std::printf("\nwhole step / SIFT pass (medians): %.2f (goal <= 1.5)\n", ratio);
  } catch (const common::InputError& e) {
    std::fprintf(stderr, "bench_step: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    // Not bad input: a broken invariant (apps/common/app_main.h's policy).
    std::fprintf(stderr, "bench_step: internal error: %s\n", e.what());
    return 3;
  }
  return 0;
}
