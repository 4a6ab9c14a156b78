#include "real_set.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include <opencv2/imgproc.hpp>
#include <yaml-cpp/yaml.h>

#include "common/errors.h"
#include "splintr/text/validation.h"

#ifndef SPLINTR_SOURCE_DIR
#error "SPLINTR_SOURCE_DIR must be defined"
#endif

namespace splintr::text::testing {

const std::vector<std::string>& RealClasses() {
  static const std::vector<std::string> c = {"small_plate", "large_sign", "dense_paragraph", "handwriting", "no_text"};
  return c;
}

std::string RealSetDir() { return std::string(SPLINTR_SOURCE_DIR) + "/tests/data/text_real"; }

namespace {

// A required string field of the sidecar.
std::string Field(const YAML::Node& n, const std::string& sidecar, const std::string& key) {
  if (!n[key] || !n[key].IsScalar()) throw common::InputError(sidecar, key, "", "missing or not a string");
  return n[key].as<std::string>();
}

}  // namespace

std::vector<RealImage> LoadRealSet(const std::string& dir) {
  namespace fs = std::filesystem;
  std::vector<std::string> sidecars;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() == ".yaml") sidecars.push_back(e.path().string());
  }
  std::sort(sidecars.begin(), sidecars.end());
  std::vector<RealImage> out;
  for (const std::string& sc : sidecars) {
    const YAML::Node n = common::AsInputError(sc, [&] { return YAML::LoadFile(sc); });
    RealImage im;
    im.name = fs::path(sc).stem().string();
    const std::string file = Field(n, sc, "file");
    if (file.find('/') != std::string::npos) throw common::InputError(sc, "file", file, "must be a file name in the set's folder");
    im.file = (fs::path(dir) / file).string();
    if (!fs::is_regular_file(im.file)) throw common::InputError(sc, "file", file, "image not found beside the sidecar");
    im.klass = Field(n, sc, "class");
    const auto& classes = RealClasses();
    if (std::find(classes.begin(), classes.end(), im.klass) == classes.end()) {
      throw common::InputError(sc, "class", im.klass, "must be small_plate, large_sign, dense_paragraph, handwriting or no_text");
    }
    im.split = Field(n, sc, "split");
    if (im.split != "train" && im.split != "report") throw common::InputError(sc, "split", im.split, "must be train or report");
    im.words = Field(n, sc, "words");
    if ((im.klass == "no_text") != im.words.empty()) {
      throw common::InputError(sc, "words", im.words, "must be empty exactly for class no_text");
    }
    for (const char* k : {"source_package", "source_path", "licence", "modified"}) Field(n, sc, k);
    out.push_back(std::move(im));
  }
  return out;
}

TruthWords KeepableWordsOf(const std::string& transcription, const Dictionary& dictionary) {
  SignSpec s;
  s.lines = {transcription};
  return KeepableWords(s, dictionary);
}

SignScene AsScene(const cv::Mat& bgr) {
  SignScene s;
  const double k = std::min(640.0 / bgr.cols, 480.0 / bgr.rows);
  const cv::Size lo(std::max(1, static_cast<int>(bgr.cols * k + 0.5)), std::max(1, static_cast<int>(bgr.rows * k + 0.5)));
  cv::resize(bgr, s.lo, lo, 0, 0, k < 1 ? cv::INTER_AREA : cv::INTER_CUBIC);
  if (bgr.cols > lo.width) s.hi = bgr;
  return s;
}

int FalseWords(const TruthWords& truth, const std::vector<std::string>& sentences) {
  std::multiset<std::string> t(truth.words.begin(), truth.words.end());
  t.insert(truth.numbers.begin(), truth.numbers.end());
  int n = 0;
  for (const std::string& s : sentences) {
    for (const std::string& w : SplitWords(s)) {
      auto it = t.find(w);
      if (it == t.end()) {
        ++n;
      } else {
        t.erase(it);
      }
    }
  }
  return n;
}

}  // namespace splintr::text::testing
