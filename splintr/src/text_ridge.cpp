#include "splintr/text_ridge.h"

#include <algorithm>
#include <limits>
#include <numeric>

#include <nlohmann/json.hpp>

#include "splintr/bytes.h"

namespace splintr {

void TextRidgeOptions::Visit(OptionsVisitor&) {}

TextRidgeData::TextRidgeData(std::vector<std::string> sentences) : sentences_(std::move(sentences)) {}

void TextRidgeData::Serialize(ByteWriter& out) const {
  out.U32(static_cast<uint32_t>(sentences_.size()));
  for (const std::string& s : sentences_) out.Str(s);
}

void TextRidgeData::ToJson(nlohmann::json* out) const { (*out)["text"] = sentences_; }

TextRidge::TextRidge(const TextRidgeOptions& options) : options_(options) {}

void TextRidge::DescribeOptions(OptionsVisitor& v) const {
  TextRidgeOptions copy = options_;
  copy.Visit(v);
}

std::shared_ptr<const RidgeData> TextRidge::Extract(const FusedScene&) const {
  // The recognition pipeline of §3.4 is not built yet: no sentences.
  return std::make_shared<TextRidgeData>(std::vector<std::string>{});
}

int Levenshtein(const std::string& a, const std::string& b) {
  // Two-row dynamic programme over edit distances.
  std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
  std::iota(prev.begin(), prev.end(), 0);
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      const int sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

double TextSimilarity(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  auto chars = [](const std::vector<std::string>& v) {
    size_t n = 0;
    for (const auto& s : v) n += s.size();
    return n;
  };
  // The larger ridge (by characters) is compared against the smaller (§4.1.3).
  const bool a_larger = chars(a) >= chars(b);
  const std::vector<std::string>& larger = a_larger ? a : b;
  const std::vector<std::string>& smaller = a_larger ? b : a;
  double min_sum = 0, max_sum = 0;
  for (const std::string& s : larger) {
    // Best match = minimum distance (first on ties); no sentence at all = the empty string.
    int best = smaller.empty() ? static_cast<int>(s.size()) : std::numeric_limits<int>::max();
    size_t best_len = s.size();
    for (const std::string& t : smaller) {
      const int d = Levenshtein(s, t);
      if (d < best) {
        best = d;
        best_len = std::max(s.size(), t.size());
      }
    }
    min_sum += best;
    max_sum += static_cast<double>(best_len);
  }
  return max_sum > 0 ? 1.0 - min_sum / max_sum : 1.0;
}

RidgeSimilarity TextRidge::Compare(const RidgeData& input, const RidgeData& map) const {
  RidgeSimilarity s;
  s.value = TextSimilarity(static_cast<const TextRidgeData&>(input).sentences(),
                           static_cast<const TextRidgeData&>(map).sentences());
  return s;
}

std::shared_ptr<const RidgeData> TextRidge::Deserialize(ByteReader& in) const {
  const uint32_t n = in.U32();
  if (n > in.remaining() / 8) throw FormatError("sentence count out of range");
  std::vector<std::string> sentences(n);
  for (std::string& s : sentences) s = in.Str();
  return std::make_shared<TextRidgeData>(std::move(sentences));
}

}  // namespace splintr
