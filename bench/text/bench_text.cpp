// bench_text: the recognized-text ridge (thesis §3.4) on rendered signs. Prints markdown
// tables: word recall and false sentences of the pipeline (multi-resolution and
// low-resolution only) against Tesseract on the whole image, and ms per scene by stage.
//   bench_text [--signs N] [--walls N] [--seed S] [--verbose] [--no-baseline] [--dump DIR]
//              [--median-factor X] [--min-feature X] [--no-equalize]   (ablations)
//   bench_text --classes [--split train|report|all] [--scales N] [--keep-large] [--deskew]
//              [--layout | --layout-only] [--layout-scale X] [--layout-min-lines N] [--layout-merge X] [--layout-no-deskew]
//              [--layout-psm N] [--layout-line-px X] [--verbose] [--dump DIR]
//     issue 17: per image class (real photographs of tests/data/text_real, issue 5's signs
//     at plate widths 5-90%, a notice board, the no-text sets), word recall, number recall,
//     false words per image and ms, for the thesis defaults, the ridge with the options given
//     and Tesseract on the whole (largest) image.
#include <algorithm>
#include <chrono>
#include <climits>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "bench_args.h"
#include "common/process.h"
#include "real_set.h"
#include "sign_scenes.h"
#include "splintr/text/ocr.h"
#include "splintr/text/pipeline.h"
#include "splintr/text/validation.h"
#include "splintr/text_ridge.h"

using namespace splintr;
using namespace splintr::text;
using namespace splintr::text::testing;

namespace {

const bench::Args kArgs("bench_text",
                        "[--signs N] [--walls N] [--seed S] [--verbose] [--no-baseline] [--dump DIR] "
                        "[--median-factor X] [--min-feature X] [--no-equalize] | --classes [--split train|report|all] "
                        "[--scales N] [--keep-large] [--deskew] [--layout | --layout-only] [--layout-scale X] "
                        "[--layout-min-lines N] [--layout-merge X] [--layout-no-deskew] [--layout-psm N] "
                        "[--layout-line-px X] [--verbose] [--dump DIR]");

double Ms(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

std::string Join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : " | ") + x;
  return s;
}

struct Mode {
  const char* name;
  int kind;  // 0 pipeline hi, 1 pipeline lo only, 2 baseline hi, 3 baseline lo
  RecallCount recall;
  int false_sentences = 0, false_scenes = 0, false_raw = 0;
  int last_raw = 0;  // raw (unvalidated) sentences of the last scene
  double detect_ms = 0, focus_ms = 0, ocr_ms = 0, total_ms = 0;
};

// Detection boxes on the low-res image and every focus sub-image, as PNGs.
void DumpScene(const std::string& prefix, const SignScene& sc, const TextRidgeOptions& o) {
  cv::Mat gray, pre;
  cv::cvtColor(sc.lo, gray, cv::COLOR_BGR2GRAY);
  if (o.equalize) {
    cv::equalizeHist(gray, pre);
  } else {
    pre = gray.clone();
  }
  cv::GaussianBlur(pre, pre, {o.gaussian_kernel, o.gaussian_kernel}, 0);
  const TextDetection det = DetectText(pre, o.detector, static_cast<double>(gray.total()));
  cv::Mat vis = sc.lo.clone();
  for (const TextBlob& b : det.blobs) cv::rectangle(vis, b.box, {0, 0, 255}, 1);
  if (o.layout.enabled) {
    // The layout blocks the pipeline read (green).
    const auto dict = Dictionary::Load(o.validation.dictionary, o.validation.user_words);
    for (const cv::Rect& b : RunTextPipeline(sc.lo, sc.hi, 1, o, *dict).layout_boxes) cv::rectangle(vis, b, {0, 200, 0}, 1);
  }
  cv::imwrite(prefix + "_det.png", vis);
  cv::Mat f8;
  det.feature.convertTo(f8, CV_8U, 128.0 / std::max(1.0, det.threshold));
  cv::imwrite(prefix + "_feat.png", f8);
  cv::imwrite(prefix + "_pre.png", pre);
  std::printf("%s threshold %.1f\n", prefix.c_str(), det.threshold);
  cv::Mat hig;
  cv::cvtColor(sc.hi.empty() ? sc.lo : sc.hi, hig, cv::COLOR_BGR2GRAY);
  for (size_t b = 0; b < det.blobs.size(); ++b) {
    const FocusImages f = FocusOfAttention(hig, gray.size(), det, static_cast<int>(b), o.focus);
    if (!f.unrotated.empty()) cv::imwrite(prefix + "_b" + std::to_string(b) + ".png", f.unrotated);
    if (!f.rotated.empty()) cv::imwrite(prefix + "_b" + std::to_string(b) + "r.png", f.rotated);
  }
}

// ---- Per-class tables (issue 17) ---------------------------------------------------------
struct ClassRow {
  RecallCount recall;
  int images = 0, false_words = 0;
  double ms = 0;
};

struct Sample {
  std::string klass;
  SignScene scene;
  TruthWords truth;
  std::string label;
};

int ClassTables(int argc, char** argv) {
  std::string split = "all";
  bool verbose = false;
  std::string dump;
  TextRidgeOptions ours;
  // Numbers parsed here; their ranges are the options' own (Validate below).
  const auto whole = [&](int* i) {
    const std::string flag = argv[*i];  // before Value moves *i on
    return kArgs.Whole(flag, kArgs.Value(argc, argv, i));
  };
  const auto real = [&](int* i) {
    const std::string flag = argv[*i];
    return kArgs.Real(flag, kArgs.Value(argc, argv, i));
  };
  for (int i = 1; i < argc; ++i) {
    const char* a = argv[i];
    if (!std::strcmp(a, "--classes")) continue;
    if (!std::strcmp(a, "--split"))
      split = kArgs.Value(argc, argv, &i);
    else if (!std::strcmp(a, "--dump"))
      dump = kArgs.Value(argc, argv, &i);
    else if (!std::strcmp(a, "--scales"))
      ours.detector.scales = whole(&i);
    else if (!std::strcmp(a, "--keep-large"))
      ours.detector.keep_large_blobs = true;
    else if (!std::strcmp(a, "--deskew"))
      ours.focus.deskew = true;
    else if (!std::strcmp(a, "--layout"))
      ours.layout.enabled = true;
    else if (!std::strcmp(a, "--layout-only"))
      ours.layout.enabled = true, ours.layout.detector = false;
    else if (!std::strcmp(a, "--layout-scale"))
      ours.layout.analysis_scale = real(&i);
    else if (!std::strcmp(a, "--layout-min-lines"))
      ours.layout.min_lines = whole(&i);
    else if (!std::strcmp(a, "--layout-merge"))
      ours.layout.merge_gap_lines = real(&i);
    else if (!std::strcmp(a, "--layout-no-deskew"))
      ours.layout.deskew = false;
    else if (!std::strcmp(a, "--layout-psm"))
      ours.layout.page_seg_mode = whole(&i);
    else if (!std::strcmp(a, "--layout-line-px"))
      ours.layout.line_height_px = real(&i);
    else if (!std::strcmp(a, "--verbose"))
      verbose = true;
    else
      kArgs.Unknown(a);
  }
  if (split != "all" && split != "train" && split != "report")
    kArgs.Fail("--split = '" + split + "': not train, report or all");
  if (const std::string m = ours.Validate(); !m.empty()) {
    std::fprintf(stderr, "bench_text: %s\n", m.c_str());
    return 2;
  }
  const TextRidgeOptions thesis;
  const auto dict = Dictionary::Load(thesis.validation.dictionary, thesis.validation.user_words);

  // The samples, in a fixed order.
  std::vector<Sample> samples;
  for (const RealImage& im : LoadRealSet(RealSetDir())) {
    if (split != "all" && im.split != split) continue;
    const cv::Mat bgr = cv::imread(im.file, cv::IMREAD_COLOR);
    if (bgr.empty()) {
      std::fprintf(stderr, "%s: field 'file' = '%s': not a readable image\n", im.file.c_str(), im.file.c_str());
      return 2;
    }
    samples.push_back({"real " + im.klass, AsScene(bgr), KeepableWordsOf(im.words, *dict), im.name});
  }
  // Rendered scenes of several lines (a notice board, a turned page), one per seed.
  auto add_rendered = [&](const std::string& klass, SignScene (*render)(uint64_t, std::vector<std::string>*),
                          std::initializer_list<uint64_t> seeds, const std::string& label) {
    for (uint64_t seed : seeds) {
      SignSpec spec;
      SignScene sc = render(seed, &spec.lines);
      samples.push_back({klass, sc, KeepableWords(spec, *dict), label});
    }
  };
  if (split != "train") {
    for (const SignSpec& s : TextSet(24, 5)) {
      samples.push_back({"rendered small sign (issue 5 set, 5-25%)", RenderSign(s), KeepableWords(s, *dict), Join(s.lines)});
    }
    const std::vector<double> widths = {0.05, 0.1, 0.25, 0.5, 0.7, 0.9};
    for (const SignSpec& s : ScaleSet(widths, 11)) {
      char k[64];
      std::snprintf(k, sizeof k, "rendered sign, width %2.0f%%", s.width_frac * 100);
      samples.push_back({k, RenderSign(s), KeepableWords(s, *dict), Join(s.lines)});
    }
    add_rendered("rendered notice board (dense flyer)", RenderNoticeBoard, {21, 22, 23}, "board");
    for (const SignScene& sc : NoTextSet(6, 6)) samples.push_back({"rendered no text (walls)", sc, {}, "wall"});
  } else {
    // Training renders: other seeds than the reported ones.
    for (const SignSpec& s : TextSet(24, 7)) {
      samples.push_back({"rendered small sign (seed 7)", RenderSign(s), KeepableWords(s, *dict), Join(s.lines)});
    }
    for (const SignSpec& s : ScaleSet({0.35, 0.6, 0.8}, 12)) {
      samples.push_back({"rendered large sign (seed 12)", RenderSign(s), KeepableWords(s, *dict), Join(s.lines)});
    }
    // The training page turned by +-6 degrees (a slanted page: what layout.deskew is for).
    const cv::Mat page = cv::imread(RealSetDir() + "/page.png", cv::IMREAD_COLOR);
    const RealImage* page_truth = nullptr;
    const std::vector<RealImage> set = LoadRealSet(RealSetDir());
    for (const RealImage& im : set) page_truth = im.name == "page" ? &im : page_truth;
    if (!page.empty() && page_truth) {
      for (double angle : {6.0, -6.0}) {
        const cv::Point2f c(page.cols / 2.0f, page.rows / 2.0f);
        cv::Mat r = cv::getRotationMatrix2D(c, angle, 1.0), turned;
        const cv::Rect2f bb = cv::RotatedRect(c, page.size(), static_cast<float>(angle)).boundingRect2f();
        r.at<double>(0, 2) += bb.width / 2.0 - c.x;
        r.at<double>(1, 2) += bb.height / 2.0 - c.y;
        cv::warpAffine(page, turned, r, cv::Size(cvCeil(bb.width), cvCeil(bb.height)), cv::INTER_CUBIC,
                       cv::BORDER_CONSTANT, cv::Scalar(255, 255, 255));
        samples.push_back({"page turned 6 degrees (train)", AsScene(turned), KeepableWordsOf(page_truth->words, *dict),
                           "page turned"});
      }
    }
    add_rendered("rendered page turned 4-9 degrees (seeds 41-45)", RenderTurnedPage, {41, 42, 43, 44, 45}, "turned page");
    add_rendered("rendered notice board (seeds 31-35)", RenderNoticeBoard, {31, 32, 33, 34, 35}, "board");
    for (const SignScene& s : NoTextSet(3, 9)) samples.push_back({"rendered no text (seed 9)", s, {}, "wall"});
  }

  // Methods: the thesis defaults, the ridge with the options given, the baseline.
  const char* names[3] = {"SPLINTR, thesis defaults", "SPLINTR, options given", "Tesseract whole image (baseline)"};
  std::vector<std::string> classes;
  std::map<std::string, ClassRow> rows[3];
  for (size_t i = 0; i < samples.size(); ++i) {
    const Sample& s = samples[i];
    if (!dump.empty()) {
      char prefix[32];
      std::snprintf(prefix, sizeof prefix, "/%03zu", i);
      DumpScene(dump + prefix, s.scene, ours);
    }
    if (std::find(classes.begin(), classes.end(), s.klass) == classes.end()) classes.push_back(s.klass);
    for (int m = 0; m < 3; ++m) {
      const auto t0 = std::chrono::steady_clock::now();
      std::vector<std::string> out;
      if (m < 2) {
        out = RunTextPipeline(s.scene.lo, s.scene.hi, 1, m == 0 ? thesis : ours, *dict).sentences;
      } else {
        out = WholeImageBaseline(s.scene.hi.empty() ? s.scene.lo : s.scene.hi, thesis, *dict);
      }
      ClassRow& r = rows[m][s.klass];
      r.ms += Ms(t0);
      r.images += 1;
      r.recall.Add(s.truth, out);
      r.false_words += FalseWords(s.truth, out);
      if (verbose) std::printf("%-28.28s %-26.26s %-10.10s [%s]\n", s.klass.c_str(), s.label.c_str(), names[m], Join(out).c_str());
    }
  }
  std::printf("\nsplit %s; options given: scales %d, keep_large_blobs %s, deskew %s, layout %s\n\n", split.c_str(),
              ours.detector.scales, ours.detector.keep_large_blobs ? "on" : "off", ours.focus.deskew ? "on" : "off",
              !ours.layout.enabled ? "off"
              : (std::string(ours.layout.detector ? "with the detector" : "alone") + ", analysis scale " + std::to_string(ours.layout.analysis_scale).substr(0, 4) +
                 (ours.layout.deskew ? ", deskew" : ", no deskew") + std::string(", merge ") + std::to_string(ours.layout.merge_gap_lines).substr(0, 4) + ", min_lines " + std::to_string(ours.layout.min_lines) + ", psm " + std::to_string(ours.layout.page_seg_mode) +
                 ", line " + std::to_string(static_cast<int>(ours.layout.line_height_px)) + " px").c_str());
  std::printf("| class | images | method | word recall | number recall | false words / image | ms / image |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const std::string& k : classes) {
    for (int m = 0; m < 3; ++m) {
      const ClassRow& r = rows[m][k];
      auto frac = [](int a, int b) {
        char buf[48];
        if (b == 0) std::snprintf(buf, sizeof buf, "-");
        else std::snprintf(buf, sizeof buf, "%.2f (%d/%d)", double(a) / b, a, b);
        return std::string(buf);
      };
      std::printf("| %s | %d | %s | %s | %s | %.2f | %.0f |\n", k.c_str(), r.images, names[m],
                  frac(r.recall.words_found, r.recall.words).c_str(), frac(r.recall.numbers_found, r.recall.numbers).c_str(),
                  double(r.false_words) / r.images, r.ms / r.images);
    }
  }
  return 0;
}

}  // namespace

int Main(int argc, char** argv) {
  common::TuneAllocator();
  ConfigureTesseractProcess();  // OpenMP limited, Leptonica's messages to the log
  kArgs.HelpIfAsked(argc, argv);
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--classes")) return ClassTables(argc, argv);
  }
  int signs = 24, walls = 6;
  uint64_t seed = 5;
  bool verbose = false, baseline = true;
  std::string dump;  // directory for detection and sub-image PNGs (debugging)
  TextRidgeOptions hi_opt;
  for (int i = 1; i < argc; ++i) {
    const char* a = argv[i];
    if (!std::strcmp(a, "--signs"))
      signs = static_cast<int>(kArgs.Whole(a, kArgs.Value(argc, argv, &i), 1, 100000));
    else if (!std::strcmp(a, "--walls"))
      walls = static_cast<int>(kArgs.Whole(a, kArgs.Value(argc, argv, &i), 0, 100000));
    else if (!std::strcmp(a, "--seed"))
      seed = static_cast<uint64_t>(kArgs.Whole(a, kArgs.Value(argc, argv, &i), 0, LONG_MAX));
    else if (!std::strcmp(a, "--verbose"))
      verbose = true;
    else if (!std::strcmp(a, "--no-baseline"))
      baseline = false;
    else if (!std::strcmp(a, "--dump"))
      dump = kArgs.Value(argc, argv, &i);
    else if (!std::strcmp(a, "--median-factor"))
      hi_opt.detector.median_factor = kArgs.Real(a, kArgs.Value(argc, argv, &i));
    else if (!std::strcmp(a, "--min-feature"))
      hi_opt.detector.min_feature = kArgs.Real(a, kArgs.Value(argc, argv, &i));
    else if (!std::strcmp(a, "--no-equalize"))
      hi_opt.equalize = false;
    else
      kArgs.Unknown(a);
  }
  if (const std::string m = hi_opt.Validate(); !m.empty()) kArgs.Fail(m);
  TextRidgeOptions lo_opt = hi_opt;
  lo_opt.use_high_resolution = false;
  const auto dict = Dictionary::Load(hi_opt.validation.dictionary, hi_opt.validation.user_words);

  std::vector<Mode> modes = {{"SPLINTR, multi-resolution (640x480 + 1600x1200)", 0, {}},
                             {"SPLINTR, low resolution only (640x480)", 1, {}},
                             {"Tesseract whole image, 1600x1200 (baseline)", 2, {}},
                             {"Tesseract whole image, 640x480 (baseline)", 3, {}}};
  if (!baseline) modes.resize(2);

  // Run one mode on one scene: the validated sentences, timings accumulated.
  auto run = [&](Mode& m, const SignScene& sc) {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<std::string> out;
    std::vector<std::string> raw;
    if (m.kind <= 1) {
      TextPipelineResult r = RunTextPipeline(sc.lo, sc.hi, 1, m.kind == 0 ? hi_opt : lo_opt, *dict);
      m.detect_ms += r.detect_ms;
      m.focus_ms += r.focus_ms;
      m.ocr_ms += r.ocr_ms;
      out = r.sentences;
      raw = r.raw;
    } else {
      out = WholeImageBaseline(m.kind == 2 ? sc.hi : sc.lo, hi_opt, *dict, &raw);
      m.ocr_ms += Ms(t0);
    }
    m.total_ms += Ms(t0);
    m.last_raw = static_cast<int>(raw.size());
    if (verbose) std::printf("    %-12.12s raw [%s] -> [%s]\n", m.name + 9, Join(raw).c_str(), Join(out).c_str());
    return out;
  };

  // Signs: word recall.
  const std::vector<SignSpec> set = TextSet(signs, seed);
  for (size_t i = 0; i < set.size(); ++i) {
    const SignScene sc = RenderSign(set[i]);
    const TruthWords truth = KeepableWords(set[i], *dict);
    if (verbose) std::printf("sign %zu '%s' %s w=%.2f a=%.0f blur=%.1f noise=%.1f light=%.2f\n", i,
                             Join(set[i].lines).c_str(), BackgroundName(set[i].background), set[i].width_frac,
                             set[i].angle_deg, set[i].blur_sigma, set[i].noise_sigma, set[i].light);
    for (Mode& m : modes) m.recall.Add(truth, run(m, sc));
    if (!dump.empty()) DumpScene(dump + "/sign" + std::to_string(i), sc, hi_opt);
  }
  // No-text scenes: false sentences.
  const std::vector<SignScene> none = NoTextSet(walls, seed + 1);
  for (size_t i = 0; i < none.size(); ++i) {
    if (verbose) std::printf("no-text %zu\n", i);
    for (Mode& m : modes) {
      const auto out = run(m, none[i]);
      m.false_sentences += static_cast<int>(out.size());
      m.false_scenes += out.empty() ? 0 : 1;
      m.false_raw += m.last_raw;
    }
  }

  // Tables.
  const double n_scenes = static_cast<double>(set.size() + none.size());
  std::printf("\n%zu signs (seed %llu), %zu no-text scenes (paint, cinder block, carpet, door)\n\n", set.size(),
              static_cast<unsigned long long>(seed), none.size());
  std::printf("| method | number recall | word recall | false sentences | no-text scenes with text | raw OCR sentences on no-text scenes (before validation) |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (const Mode& m : modes) {
    std::printf("| %s | %.2f (%d/%d) | %.2f (%d/%d) | %d | %d/%zu | %d |\n", m.name, m.recall.NumberRecall(),
                m.recall.numbers_found, m.recall.numbers, m.recall.WordRecall(), m.recall.words_found, m.recall.words,
                m.false_sentences, m.false_scenes, none.size(), m.false_raw);
  }
  std::printf("\n| method | detection ms | focus of attention ms | recognition + validation ms | total ms / scene |\n");
  std::printf("|---|---|---|---|---|\n");
  for (const Mode& m : modes) {
    if (m.kind <= 1) {
      std::printf("| %s | %.1f | %.1f | %.1f | %.1f |\n", m.name, m.detect_ms / n_scenes, m.focus_ms / n_scenes,
                  m.ocr_ms / n_scenes, m.total_ms / n_scenes);
    } else {
      std::printf("| %s | - | - | %.1f | %.1f |\n", m.name, m.ocr_ms / n_scenes, m.total_ms / n_scenes);
    }
  }
  return 0;
}

// A loader's InputError (the real-photo set's words files, a dump directory) is one line, exit 2.
int main(int argc, char** argv) {
  return bench::Run("bench_text", [&] { return Main(argc, argv); });
}
