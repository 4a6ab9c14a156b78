// The real-photo evaluation set of the text ridge (issue 17): photographs and scans from
// Debian packages in tests/data/text_real/, each with a sidecar NAME.yaml giving its
// source package, licence, class, train/report split and the words it shows. Loaded by
// the tests and bench_text.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "sign_scenes.h"

namespace splintr::text::testing {

struct RealImage {
  std::string name;         // sidecar stem, e.g. "page"
  std::string file;         // absolute image path
  std::string klass;        // small_plate, large_sign, dense_paragraph, handwriting, no_text
  std::string split;        // train (defaults may be fitted on it) or report
  std::string words;        // transcription ("" for no_text)
};

// The classes a sidecar may name.
const std::vector<std::string>& RealClasses();

// Every NAME.yaml in `dir`, sorted by name. Throws common::InputError naming the sidecar,
// the field and the value when a field is missing or invalid or the image is absent.
std::vector<RealImage> LoadRealSet(const std::string& dir);

// The eval set's directory in the source tree.
std::string RealSetDir();

// The words of a transcription the validation rules can keep, as for the signs.
TruthWords KeepableWordsOf(const std::string& transcription, const Dictionary& dictionary);

// The photograph as the pipeline sees it: `lo` scaled (aspect kept) to fit 640x480,
// `hi` the original when it is larger than `lo`, else empty.
SignScene AsScene(const cv::Mat& bgr);

// Validated words of `sentences` that are not among `truth` (each truth word consumes one).
int FalseWords(const TruthWords& truth, const std::vector<std::string>& sentences);

}  // namespace splintr::text::testing
