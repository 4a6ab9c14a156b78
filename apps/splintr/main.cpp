// `splintr`: the SPLINTR core's command line. Bad input prints one line and exits 2
// (apps/common/app_main.h).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <yaml-cpp/yaml.h>

#include "app_main.h"
#include "cmd_cascade.h"
#include "cmd_score.h"
#include "cmd_slam.h"
#include "cmd_vocabulary.h"
#include "common/errors.h"
#include "common/file.h"
#include "common/format.h"
#include "common/lock.h"
#include "common/process.h"
#include "splintr/compare.h"
#include "splintr/config.h"
#include "splintr/fingerprint.h"
#include "splintr/learned_weights.h"
#include "splintr/scene.h"
#include "splintr/slam/slam_config.h"
#include "splintr/text/pipeline.h"
#include "splintr/text/validation.h"
#include "splintr/text_ridge.h"

namespace {

using common::InputError;

// Options shared by every subcommand that builds a configuration.
struct ConfigArgs {
  std::string config_path;
  std::vector<std::string> objects;   // NAME=IMAGE
  std::vector<std::string> cascades;  // NAME=XML
  std::optional<double> threshold;    // --threshold (compare): overrides compare.threshold

  void Add(CLI::App* cmd, bool with_objects) {
    cmd->add_option("--config", config_path, "YAML options file (see `splintr config --dump`)");
    if (with_objects) {
      cmd->add_option("--object", objects, "object database entry NAME=IMAGE (repeatable)");
      cmd->add_option("--cascade", cascades, "cascade detector NAME=XML (repeatable)");
    }
  }

  // The configuration file with the command-line overrides applied.
  YAML::Node Root() const {
    YAML::Node root = config_path.empty() ? YAML::Node(YAML::NodeType::Map) : common::ReadYamlMapping(config_path);
    auto put = [&](const std::vector<std::string>& entries, const char* field, const char* flag) {
      for (const std::string& e : entries) {
        const size_t eq = e.find('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 == e.size()) {
          throw common::InputError("<arguments>", flag, e, "expected NAME=PATH");
        }
        root["ridges"]["object"][field][e.substr(0, eq)] = e.substr(eq + 1);
      }
    };
    put(objects, "objects", "--object");
    put(cascades, "cascades", "--cascade");
    if (threshold) {
      // Checked by the option's own Validate, naming the flag (not the file).
      splintr::CompareOptions o;
      o.threshold = *threshold;
      common::ThrowIfInvalid(o.Validate(), "<arguments>", "--threshold");
      root["compare"]["threshold"] = *threshold;
    }
    return root;
  }
  std::string Source() const { return config_path.empty() ? "<arguments>" : config_path; }
  // The core's configuration; a `slam:` section is accepted (and checked) too, so one file
  // serves every command.
  splintr::Config Build() const { return splintr::slam::SlamConfig::FromYaml(Root(), Source()).core; }
  splintr::slam::SlamConfig BuildSlam() const { return splintr::slam::SlamConfig::FromYaml(Root(), Source()); }
};

std::vector<std::string> SplitComma(const std::string& s) {
  std::vector<std::string> out;
  size_t start = 0;
  while (true) {
    const size_t comma = s.find(',', start);
    out.push_back(s.substr(start, comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

// A fingerprint from a saved file, or extracted from images ("a.png" or "left.png,right.png").
splintr::Fingerprint FingerprintOf(const splintr::Config& config, const std::string& arg) {
  if (splintr::IsFingerprintFile(arg)) return splintr::LoadFingerprint(config, arg);
  return config.Extract(splintr::LoadScene(SplitComma(arg), {}, config.images));
}

void PrintSummary(const splintr::Fingerprint& fp) {
  nlohmann::json j;
  fp.ToJson(&j);
  std::cout << "keypoints: " << j["keypoint_count"] << "\n"
            << "objects: \"" << j["objects"].get<std::string>() << "\" " << j["object_names"].dump() << "\n"
            << "lines: " << j["line_count"] << " (" << j["line_pixel_count"] << " px)\n"
            << "text: " << j["text"].dump() << "\n";
}

// `splintr fingerprint --text-dump DIR`: the text ridge's pipeline on the scene once more, with
// what a person needs to see why a sign was or was not read: DIR/detection.png (the fused
// low-resolution image; red: every detector blob, green: a blob that gave a sentence, blue: a
// layout block read), DIR/blob_NNN.png and blob_NNN_rotated.png (the sub-images Tesseract
// read, black on white) and DIR/text.json (per blob: box, characters kept, Tesseract's raw
// readings, which one was kept, sentences; the validated sentences, which are the
// fingerprint's text). DIR must be new or empty; each file is written atomically.
// The text ridge, and `dir` new or empty (checked before any work is done).
const splintr::TextRidge& TextDumpRidge(const splintr::Config& config, const std::string& dir) {
  namespace fs = std::filesystem;
  const splintr::Ridge* ridge = config.FindRidge("text");
  if (!ridge) throw InputError("<arguments>", "--text-dump", dir, "the text ridge is off in this configuration");
  common::CheckOutputDir(dir, "--text-dump");  // not the root, not a file
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_empty(dir, ec)) {
    throw InputError("<arguments>", "--text-dump", dir, "exists and is not an empty directory");
  }
  return static_cast<const splintr::TextRidge&>(*ridge);
}

void WriteTextDump(const splintr::Config& config, const splintr::Scene& scene, const std::string& dir) {
  namespace fs = std::filesystem;
  const splintr::TextRidgeOptions& o = TextDumpRidge(config, dir).options();
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError("<arguments>", "--text-dump", dir, "cannot create the directory: " + ec.message());
  const splintr::FusedScene fused = splintr::Fuse(scene, config.images);
  const auto dictionary = splintr::text::Dictionary::Load(o.validation.dictionary, o.validation.user_words);
  const int views = std::max<int>(1, static_cast<int>(fused.views.size()));
  const splintr::text::TextPipelineResult r =
      splintr::text::RunTextPipeline(fused.bgr, fused.bgr_hi, views, o, *dictionary, /*keep_images=*/true);
  const auto png = [&](const std::string& name, const cv::Mat& image) {
    std::vector<uchar> bytes;
    if (!cv::imencode(".png", image, bytes)) throw InputError(dir + "/" + name, "", "", "cannot encode the image");
    common::WriteFileAtomic((fs::path(dir) / name).string(), std::string(bytes.begin(), bytes.end()));
  };
  cv::Mat vis = fused.bgr.clone();
  nlohmann::json blobs = nlohmann::json::array();
  for (const splintr::text::BlobRecord& b : r.blob_records) {
    char name[32];
    std::snprintf(name, sizeof name, "%03d", b.blob);
    cv::rectangle(vis, b.box, b.sentences > 0 ? cv::Scalar(0, 200, 0) : cv::Scalar(0, 0, 255), 1);
    cv::putText(vis, std::to_string(b.blob), b.box.tl() + cv::Point(1, 10), cv::FONT_HERSHEY_PLAIN, 0.8, {0, 255, 255},
                1);
    nlohmann::json j = {{"blob", b.blob},
                        {"box", {b.box.x, b.box.y, b.box.width, b.box.height}},
                        {"characters_kept", b.components},
                        {"raw", b.raw},
                        {"raw_rotated", b.raw_rotated},
                        {"rotated_kept", b.used_rotated},
                        {"sentences", b.sentences}};
    if (!b.unrotated.empty()) {
      j["image"] = std::string("blob_") + name + ".png";
      png(j["image"], b.unrotated);
    }
    if (!b.rotated.empty()) {
      j["rotated_image"] = std::string("blob_") + name + "_rotated.png";
      png(j["rotated_image"], b.rotated);
    }
    blobs.push_back(std::move(j));
  }
  nlohmann::json layout = nlohmann::json::array();
  for (const cv::Rect& b : r.layout_boxes) {
    cv::rectangle(vis, b, {255, 0, 0}, 1);
    layout.push_back({b.x, b.y, b.width, b.height});
  }
  png("detection.png", vis);
  const nlohmann::json out = {{"sentences", r.sentences},
                              {"detector_blobs", r.blobs},
                              {"high_resolution", o.use_high_resolution && !fused.bgr_hi.empty()},
                              {"blobs", blobs},
                              {"layout_blocks", layout},
                              {"blobs_in_layout_blocks", r.blobs_covered}};
  common::WriteFileAtomic((fs::path(dir) / "text.json").string(), out.dump(2) + "\n");
}

int Run(int argc, char** argv) {
  CLI::App app{"SPLINTR: multi-ridge visual fingerprints for place recognition (thesis ch. 3-4)"};
  app.require_subcommand(1);

  // splintr fingerprint
  CLI::App* fpc = app.add_subcommand("fingerprint", "extract a fingerprint from images fused side by side");
  std::vector<std::string> images, hi_images;
  std::string out_path;
  bool fp_json = false;
  ConfigArgs fp_args;
  fpc->add_option("images", images, "view images, left to right")->required();
  fpc->add_option("--hi", hi_images, "high-resolution companion of each view (one per view)");
  fpc->add_option("-o,--output", out_path, "save the fingerprint (versioned binary format)");
  fpc->add_flag("--json", fp_json, "print the summary as JSON");
  std::string text_dump;
  fpc->add_option("--text-dump", text_dump,
                  "write the text ridge's detection boxes, the sub-images Tesseract read and its readings to this "
                  "new or empty directory (detection.png, blob_NNN.png, text.json)");
  fp_args.Add(fpc, true);

  // splintr compare
  CLI::App* cmp = app.add_subcommand("compare", "compare two scenes (images or saved fingerprints)");
  std::string a_arg, b_arg;
  bool cmp_json = false;
  std::optional<double> average;
  ConfigArgs cmp_args;
  cmp->add_option("A", a_arg, "input: image, img1,img2 (fused) or fingerprint file")->required();
  cmp->add_option("B", b_arg, "map: image, img1,img2 (fused) or fingerprint file")->required();
  cmp->add_flag("--json", cmp_json, "print the report as JSON");
  cmp->add_option_function<double>(
      "--threshold", [&](const double& v) { cmp_args.threshold = v; },
      "match threshold in (0, 1) (default 0.7, thesis 4.2)");
  cmp->add_option_function<double>(
      "--average-keypoints", [&](const double& v) { average = v; },
      "running average keypoint count (> 0), enabling the dynamic keypoint weight (thesis 4.1.1)");
  cmp_args.Add(cmp, true);

  // splintr slam
  CLI::App* slm = app.add_subcommand("slam", "topological SLAM over an image sequence (thesis ch. 5)");
  splintr::cli::SlamArgs slam_args;
  ConfigArgs slam_cfg;
  // The input: exactly one of a steps file, a TUM RGB-D sequence, an image folder.
  CLI::Option* steps_opt =
      slm->add_option("--steps", slam_args.steps_path, "steps file: one line per step, its image paths (fused)");
  CLI::Option* tum_opt = slm->add_option(
      "--tum", slam_args.tum_dir, "TUM RGB-D sequence directory (rgb.txt; optional rgb_hi.txt, groundtruth.txt)");
  CLI::Option* images_opt =
      slm->add_option("--images", slam_args.images_dir, "folder of images, in timestamp (name) order");
  slm->add_option("--poses", slam_args.poses_path, "with --images: a TUM-format trajectory (timestamp tx ty tz qx qy qz qw)")
      ->needs(images_opt);
  steps_opt->excludes(tum_opt)->excludes(images_opt);
  tum_opt->excludes(images_opt);
  slm->add_option_function<int>("--views-per-step", [&](const int& v) { slam_args.views_per_step = v; },
                                "import.views_per_step: consecutive frames fused into one step");
  slm->add_option_function<std::string>("--select", [&](const std::string& v) { slam_args.select = v; },
                                        "import.select: auto | distance | stride | all");
  slm->add_option_function<int>("--stride", [&](const int& v) { slam_args.stride = v; },
                                "import.stride: every this many steps");
  slm->add_option_function<double>("--min-distance-m", [&](const double& v) { slam_args.min_distance_m = v; },
                                   "import.min_distance_m: a step every this many metres along the trajectory");
  slm->add_option("--out", slam_args.out_dir, "output folder: map.db, map.dot, map.svg, events.jsonl")->required();
  slm->add_option("--map", slam_args.map_path, "map store (default OUT/map.db); an existing map is continued");
  slm->add_flag("--resume", slam_args.resume, "skip the steps the map already holds (continue a killed run)");
  slm->add_flag("--localize", slam_args.localize, "open --map read-only and localize in it; the map is not changed");
  slam_cfg.Add(slm, true);

  // splintr train-cascade, splintr eval-cascade
  splintr::cli::CascadeCommands cascade_cmds(&app);

  // splintr score (issue 19): a slam run against ground truth, with the testbed's scorer
  splintr::cli::ScoreCommand score_cmd(&app);

  // splintr train-vocabulary
  splintr::cli::VocabularyCommand vocabulary_cmd(&app);

  // splintr fit-weights
  CLI::App* fit = app.add_subcommand("fit-weights", "fit learned ridge weights (L2 logistic regression) on labelled pairs");
  std::string pairs_path, weights_out;
  splintr::FitOptions fit_options;
  fit->add_option("PAIRS", pairs_path, "CSV: header label,<ridge>,...; one pair per line: 1/0 and each similarity, empty = excluded")
      ->required();
  fit->add_option("--out", weights_out, "the weights YAML to write (for compare.weights_file)")->required();
  fit->add_option("--lambda", fit_options.lambda, "L2 penalty on every coefficient but the bias (default 0.1)");

  // splintr config
  CLI::App* cfg = app.add_subcommand("config", "show the configuration");
  bool dump = false;
  ConfigArgs cfg_args;
  cfg->add_flag("--dump", dump, "print the fully expanded configuration (defaults + --config) as YAML");
  cfg_args.Add(cfg, false);

  // An unknown command word gets a message naming it (CLI11 would only say one is required).
  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    for (const CLI::App* sub : app.get_subcommands({})) known = known || sub->get_name() == argv[1];
    if (!known) {
      std::cerr << "splintr: unknown command '" << argv[1] << "' (see --help)\n";
      return 2;
    }
  }
  return apps::RunApp("splintr", app, argc, argv, [&]() -> int {
  if (fpc->parsed()) {
    const splintr::Config config = fp_args.Build();
    if (!text_dump.empty()) TextDumpRidge(config, text_dump);  // a bad --text-dump before the work
    const splintr::Scene scene = splintr::LoadScene(images, hi_images, config.images);
    const splintr::Fingerprint fp = config.Extract(scene);
    if (!out_path.empty()) splintr::SaveFingerprint(fp, out_path);
    if (!text_dump.empty()) WriteTextDump(config, scene, text_dump);
    if (fp_json) {
      nlohmann::json j;
      fp.ToJson(&j);
      std::cout << j.dump(2) << "\n";
    } else {
      PrintSummary(fp);
    }
    return 0;
  }
  if (cmp->parsed()) {
    const splintr::Config config = cmp_args.Build();
    const splintr::Fingerprint a = FingerprintOf(config, a_arg);
    const splintr::Fingerprint b = FingerprintOf(config, b_arg);
    splintr::CompareContext ctx;
    ctx.average_keypoint_count = average;
    common::ThrowIfInvalid(ctx.Validate(), "<arguments>", "--average-keypoints");
    const splintr::CompareReport rep = splintr::Compare(config, a, b, ctx);
    if (cmp_json) {
      nlohmann::json j;
      rep.ToJson(&j);
      std::cout << j.dump(2) << "\n";
    } else {
      std::cout << rep.ToText() << (rep.match ? "MATCH" : "NO MATCH") << " (threshold " << rep.threshold << ")\n";
    }
    return 0;
  }
  if (fit->parsed()) {
    const splintr::FitResult r = splintr::FitLogistic(splintr::ReadPairs(pairs_path), fit_options, pairs_path);
    common::WriteFileAtomic(weights_out, r.weights.ToYaml());
    std::cout << "pairs: " << r.weights.pairs << " (" << r.weights.same_pairs << " same place), lambda "
              << common::FormatShortest(fit_options.lambda) << ", " << r.weights.iterations << " Newton steps"
              << (r.weights.converged ? "" : " (NOT converged)") << "\n"
              << "coefficient            value  std. error\n";
    for (size_t i = 0; i < r.names.size(); ++i) {
      char line[128];
      std::snprintf(line, sizeof(line), "%-18s %10.4f %11.4f\n", r.names[i].c_str(), r.coefficients[i], r.standard_errors[i]);
      std::cout << line;
    }
    std::cout << "log loss " << common::FormatFixed(r.log_loss, 4) << ", accuracy " << common::FormatFixed(r.accuracy, 4)
              << " on the fitted pairs\nwrote " << weights_out << "\n";
    return 0;
  }
  if (cfg->parsed()) {
    if (!dump) {
      std::cerr << "splintr: config: nothing to do (use --dump)\n";
      return 2;
    }
    std::cout << cfg_args.BuildSlam().ToYaml();
    return 0;
  }
  if (slm->parsed()) {
    if (slam_args.steps_path.empty() && slam_args.tum_dir.empty() && slam_args.images_dir.empty()) {
      throw InputError("<arguments>", "--steps", "", "give the input: --steps FILE, --tum DIR or --images DIR");
    }
    slam_args.config_file = slam_cfg.config_path;
    const common::OutputDirLock out_lock(slam_args.out_dir, "--out");  // --out is this run's while it maps
    return splintr::cli::RunSlam(slam_args, slam_cfg.Root());
  }
  if (score_cmd.Parsed()) return score_cmd.Run();
  if (cascade_cmds.Parsed()) return cascade_cmds.Run();
  if (vocabulary_cmd.Parsed()) return vocabulary_cmd.Run();
  return 2;
  });
}

}  // namespace

int main(int argc, char** argv) {
  common::TuneAllocator();
  return Run(argc, argv);
}
