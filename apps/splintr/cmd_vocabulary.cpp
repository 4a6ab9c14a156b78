#include "cmd_vocabulary.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <opencv2/imgproc.hpp>
#include <yaml-cpp/yaml.h>

#include "common/errors.h"
#include "common/options.h"
#include "splintr/keypoint_ridge.h"
#include "splintr/scene.h"
#include "splintr/slam/slam_config.h"
#include "splintr/slam/vocabulary.h"

namespace splintr::cli {

struct VocabularyCommand::Impl {
  CLI::App* cmd = nullptr;
  std::vector<std::string> inputs, sets;
  std::string out, config;
};

namespace {

namespace fs = std::filesystem;

// Image files by extension (what cv::imread reads in our builds).
bool IsImagePath(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  for (const char* e : {".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff", ".pgm", ".ppm", ".webp"}) {
    if (ext == e) return true;
  }
  return false;
}

// The images named: files as given; folders searched recursively for image files, sorted by
// path (so the training set, and the vocabulary, do not depend on the file system's order).
std::vector<std::string> ExpandInputs(const std::vector<std::string>& inputs) {
  std::vector<std::string> out;
  for (const std::string& in : inputs) {
    std::error_code ec;
    if (fs::is_directory(in, ec)) {
      std::vector<std::string> found;
      for (fs::recursive_directory_iterator it(in, ec), end; !ec && it != end; it.increment(ec)) {
        if (it->is_regular_file(ec) && IsImagePath(it->path())) found.push_back(it->path().string());
      }
      if (ec) throw common::InputError(in, "", "", "cannot list folder: " + ec.message());
      if (found.empty()) throw common::InputError(in, "", "", "folder holds no image files");
      std::sort(found.begin(), found.end());
      out.insert(out.end(), found.begin(), found.end());
    } else if (fs::is_regular_file(in, ec)) {
      out.push_back(in);
    } else {
      throw common::InputError(in, "", "", "no such image file or folder");
    }
  }
  return out;
}

// --set vocabulary.KEY=VALUE entries as a `vocabulary:` mapping (values parsed as YAML).
YAML::Node SetsToYaml(const std::vector<std::string>& sets) {
  YAML::Node section(YAML::NodeType::Map);
  constexpr char kPrefix[] = "vocabulary.";
  for (const std::string& s : sets) {
    const size_t eq = s.find('=');
    if (eq == std::string::npos || s.rfind(kPrefix, 0) != 0 || eq <= sizeof(kPrefix) - 1) {
      throw common::InputError("--set", "", s, "expected vocabulary.KEY=VALUE, e.g. vocabulary.branching=8");
    }
    const std::string key = s.substr(sizeof(kPrefix) - 1, eq - (sizeof(kPrefix) - 1)), text = s.substr(eq + 1);
    try {
      section[key] = YAML::Load(text);
    } catch (const YAML::Exception& e) {
      throw common::InputError("--set", "vocabulary." + key, text, "malformed YAML value: " + e.msg);
    }
  }
  return section;
}

}  // namespace

VocabularyCommand::VocabularyCommand(CLI::App* app) : impl_(std::make_unique<Impl>()) {
  Impl& I = *impl_;
  I.cmd = app->add_subcommand("train-vocabulary",
                              "train a visual vocabulary (hierarchical k-means over SIFT descriptors) on images");
  I.cmd->add_option("images", I.inputs, "image files or folders (searched recursively, sorted by path)")->required();
  I.cmd->add_option("--out", I.out, "vocabulary file to write (atomically)")->required();
  I.cmd->add_option("--set", I.sets,
                    "vocabulary option, e.g. --set vocabulary.branching=8 (keys: branching, depth, "
                    "kmeans_iterations, seed, max_descriptors, threads)");
  I.cmd->add_option("--config", I.config,
                    "SPLINTR configuration YAML whose ridges.keypoint.sift settings extract the descriptors "
                    "(default: the keypoint ridge's defaults)");
}

VocabularyCommand::~VocabularyCommand() = default;

bool VocabularyCommand::Parsed() const { return impl_->cmd->parsed(); }

int VocabularyCommand::Run() {
  const Impl& I = *impl_;
  // Options and the SIFT settings, all checked before any image is read.
  slam::VocabularyOptions options;
  common::LoadValidated(
      SetsToYaml(I.sets), "--set", "vocabulary", [&](common::OptionsVisitor& v) { options.Visit(v); },
      [&] { return options.Validate(); });
  SiftOptions sift;
  ImageLimits limits;
  if (!I.config.empty()) {
    const YAML::Node root = common::ReadYamlMapping(I.config);
    limits = slam::SlamConfig::FromYaml(root, I.config).core.images;  // the whole file is a valid configuration
    const YAML::Node& croot = root;
    const YAML::Node ridges = croot["ridges"];
    const YAML::Node keypoint = ridges && ridges.IsMap() ? ridges["keypoint"] : YAML::Node();
    const YAML::Node section = keypoint && keypoint.IsMap() ? keypoint["sift"] : YAML::Node();
    common::LoadValidated(
        section, I.config, "ridges.keypoint.sift", [&](common::OptionsVisitor& v) { sift.Visit(v); },
        [&] { return sift.Validate(); });
  }
  const fs::path out_dir = fs::path(I.out).parent_path();
  std::error_code ec;
  if (!out_dir.empty() && !fs::is_directory(out_dir, ec)) {
    throw common::InputError(I.out, "--out", out_dir.string(), "no such folder to write the vocabulary into");
  }
  const std::vector<std::string> paths = ExpandInputs(I.inputs);
  if (paths.size() < 2) {
    throw common::InputError("<arguments>", "images", std::to_string(paths.size()),
                             "need at least two images (the idf, log(N/n_i), is 0 for every word of one image)");
  }

  // SIFT on each image's grey version, as the keypoint ridge extracts a fused scene's.
  std::vector<cv::Mat> descriptors;
  descriptors.reserve(paths.size());
  for (size_t i = 0; i < paths.size(); ++i) {
    cv::Mat gray;
    cv::cvtColor(ReadImage(paths[i], limits), gray, cv::COLOR_BGR2GRAY);
    std::vector<cv::KeyPoint> keypoints;
    cv::Mat d;
    KeypointRidge::DetectSift(gray, sift, &keypoints, &d);
    cv::Mat d8;
    d.convertTo(d8, CV_8U);  // SIFT's values are integers in [0, 255]: lossless, a quarter of the memory
    descriptors.push_back(d8);
    if ((i + 1) % 50 == 0 || i + 1 == paths.size()) {
      std::fprintf(stderr, "sift: %zu of %zu images\n", i + 1, paths.size());
      std::fflush(stderr);
    }
  }

  const slam::Vocabulary v = slam::Vocabulary::Train(descriptors, options, sift, [](const std::string& line) {
    std::fprintf(stderr, "%s\n", line.c_str());
    std::fflush(stderr);
  });
  v.Save(I.out);
  std::cout << "wrote " << I.out << ": " << v.WordCount() << " words (branching " << options.branching << ", depth "
            << options.depth << "), " << v.provenance().training_images << " images, "
            << v.provenance().training_descriptors << " descriptors (" << v.provenance().sampled_descriptors
            << " for k-means), id " << v.id() << "\n";
  return 0;
}

}  // namespace splintr::cli
