// Recognized text ridge (thesis §3.4, similarity §4.1.3): the array of validated
// sentences read in the scene. This file holds the ridge's slot in the fingerprint, its
// similarity measure (eq. 4.3) and its serialisation. The recognition pipeline (text
// detection, multi-resolution focus of attention, Tesseract, validation) is not built yet:
// until then extraction yields no sentences, so the ridge is excluded by the fallback
// procedure whenever both sides are empty.
#pragma once

#include <string>
#include <vector>

#include "splintr/ridge.h"

namespace splintr {

struct TextRidgeOptions {
  void Visit(OptionsVisitor& v);
  std::string Validate() const { return ""; }
};

class TextRidgeData : public RidgeData {
 public:
  explicit TextRidgeData(std::vector<std::string> sentences);
  int FeatureCount() const override { return static_cast<int>(sentences_.size()); }
  void Serialize(ByteWriter& out) const override;
  void ToJson(nlohmann::json* out) const override;
  const std::vector<std::string>& sentences() const { return sentences_; }

 private:
  std::vector<std::string> sentences_;
};

class TextRidge : public Ridge {
 public:
  explicit TextRidge(const TextRidgeOptions& options = {});
  const char* Name() const override { return "text"; }
  const char* ReportName() const override { return "text"; }
  std::shared_ptr<const RidgeData> Extract(const FusedScene& scene) const override;
  RidgeSimilarity Compare(const RidgeData& input, const RidgeData& map) const override;
  std::shared_ptr<const RidgeData> Deserialize(ByteReader& in) const override;
  void DescribeOptions(OptionsVisitor& v) const override;

 private:
  TextRidgeOptions options_;
};

// Levenshtein edit distance (insertions, deletions, substitutions of bytes).
int Levenshtein(const std::string& a, const std::string& b);

// Eq. 4.3: the ridge with more characters is compared against the one with fewer; each of
// its sentences takes its best (minimum Levenshtein) match; sim = 1 - sum(min) / sum(max),
// max being the longer string's length of each pair. Two empty lists score 1.
double TextSimilarity(const std::vector<std::string>& a, const std::vector<std::string>& b);

}  // namespace splintr
