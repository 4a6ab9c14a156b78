// Recognized text ridge (thesis §3.4, similarity §4.1.3): the array of validated
// sentences read in the scene. The pipeline lives in splintr/text/: pre-processing,
// Samarabandu & Liu text detection on the low-resolution image (text/detector.h),
// multi-resolution focus of attention on the high-resolution companion (text/focus.h),
// Tesseract (text/ocr.h) and the garbage, dictionary and word rules (text/validation.h).
#pragma once

#include <string>
#include <vector>

#include "splintr/ridge.h"
#include "splintr/text/detector.h"
#include "splintr/text/focus.h"
#include "splintr/text/layout.h"
#include "splintr/text/ocr.h"
#include "splintr/text/validation.h"

namespace splintr {

struct TextRidgeOptions {
  // Pre-processing before detection (§3.4.1, on by default): histogram equalisation, then
  // a Gaussian blur of this odd kernel size (0 = no blur).
  bool equalize = true;                 // histogram equalisation of the grey image
  int gaussian_kernel = 3;              // odd px kernel, 0 = none, [0, 15]
  bool use_high_resolution = true;      // focus on the 1600x1200 companion when present (§3.4.2)
  bool rotate = true;                   // also OCR the orientation-corrected copy (§3.4.2)
  text::TextDetectorOptions detector{};
  text::FocusOptions focus{};
  text::OcrOptions ocr{};
  text::TextValidationOptions validation{};
  text::LayoutOptions layout{};  // ours (issue 17): Tesseract's layout as a second proposal source
  // Comparison beyond eq. 4.3 (ours, issue 13), off by default (= the thesis):
  bool identifiers_exact = false;  // identifiers (room numbers) are names, not words: a sentence
                                   // pair whose identifiers differ counts as entirely different
  int identifier_min_digits = 3;   // an identifier: a word of digits, letters and '-' with at least
                                   // this many digits, [1, 20] (the validation keeps words with 3+
                                   // digits, §3.4.3; the thesis's room numbers have 3 and 4)
  bool idf = false;                // weigh each sentence by the mean idf of its words over the
                                   // map's nodes (CompareContext::word_frequencies)
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

class TextRidgeData : public RidgeData {
 public:
  explicit TextRidgeData(std::vector<std::string> sentences);
  int FeatureCount() const override { return static_cast<int>(sentences_.size()); }
  void Serialize(ByteWriter& out) const override;
  void ToJson(nlohmann::json* out) const override;
  // The sentences read, quoted.
  void Describe(nlohmann::json* out) const override;
  const std::vector<std::string>& sentences() const { return sentences_; }
  // The words of every sentence (text::SplitWords), upper case, sorted, each once.
  std::vector<std::string> Terms() const override;
  // Terms(): the words read.
  RetrievalKeys Keys() const override;

 private:
  std::vector<std::string> sentences_;
};

class TextRidge : public Ridge {
 public:
  // Throws common::InputError when the tessdata or the dictionary file is missing. The dictionary
  // itself is loaded (once per process) on the first extraction.
  explicit TextRidge(const TextRidgeOptions& options = {});
  const char* Name() const override { return "text"; }
  const char* ReportName() const override { return "text"; }
  std::shared_ptr<const RidgeData> Extract(const FusedScene& scene) const override;
  // Eq. 4.3 (or its options) without word frequencies; a conflict when both sides read
  // identifiers and share none (IdentifierConflict).
  RidgeSimilarity Compare(const RidgeData& input, const RidgeData& map) const override;
  // The same, with the context's word frequencies for `idf`; the sentences are a set, so every
  // arrangement of the views scores the same.
  std::vector<RidgeSimilarity> CompareArranged(const std::shared_ptr<const RidgeData>& input, const RidgeData& map,
                                               const RidgeComparison& how) const override;
  std::shared_ptr<const RidgeData> Deserialize(ByteReader& in) const override;
  void DescribeOptions(common::OptionsVisitor& v) const override;
  const TextRidgeOptions& options() const { return options_; }

 private:
  RidgeSimilarity Similarity(const RidgeData& input, const RidgeData& map, const DocumentFrequencies* frequencies) const;
  TextRidgeOptions options_;
};

// Levenshtein edit distance (insertions, deletions, substitutions of bytes).
int Levenshtein(const std::string& a, const std::string& b);

// Eq. 4.3: the ridge with more characters is compared against the one with fewer; each of
// its sentences takes its best (minimum Levenshtein) match; sim = 1 - sum(min) / sum(max),
// max being the longer string's length of each pair. Two empty lists score 1.
double TextSimilarity(const std::vector<std::string>& a, const std::vector<std::string>& b);

// Eq. 4.3 generalised (ours, issue 13); the defaults give eq. 4.3 exactly:
//   sim = 1 - Σ_s w(s)·d(s, t_s) / Σ_s w(s)·max(|s|, |t_s|)
// over the sentences s of the larger ridge, t_s its best match (minimum d, first on ties).
//   d: Levenshtein; with identifiers_exact, max(|s|, |t|) (nothing in common) when both
//      sentences hold identifiers and share none: "ROOM 1101" vs "ROOM 1103" scores 0, not 8/9.
//   w(s): 1; with word frequencies, the mean idf over s's words (DocumentFrequencies::Idf, words
//      upper case), so a sentence of rare words (a room number) counts more than one of words
//      on every sign ("EXIT").
struct TextSimilarityOptions {
  bool identifiers_exact = false;
  int identifier_min_digits = 3;
  const DocumentFrequencies* frequencies = nullptr;  // null: w = 1; not owned
};
double TextSimilarity(const std::vector<std::string>& a, const std::vector<std::string>& b,
                      const TextSimilarityOptions& options);

// The identifiers of a sentence: its words (text::SplitWords) of digits, letters and '-' with
// at least `min_digits` digits ("1101", "412B", "B-210"), in order.
std::vector<std::string> Identifiers(const std::string& sentence, int min_digits);
// "1101 / 1103" when both lists read identifiers and share none (evidence of different
// places: two doors' numbers); "" otherwise.
std::string IdentifierConflict(const std::vector<std::string>& a, const std::vector<std::string>& b, int min_digits);

}  // namespace splintr
