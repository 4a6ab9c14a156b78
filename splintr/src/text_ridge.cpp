#include "splintr/text_ridge.h"

#include <algorithm>
#include <cctype>
#include <limits>
#include <numeric>
#include <set>

#include <sys/stat.h>

#include <nlohmann/json.hpp>

#include "common/errors.h"
#include "describe.h"
#include "splintr/bytes.h"
#include "splintr/scene.h"
#include "splintr/text/pipeline.h"

namespace splintr {

// ---- Options ----------------------------------------------------------------------------
void TextRidgeOptions::Visit(common::OptionsVisitor& v) {
  v.Field("equalize", &equalize, "histogram equalisation before detection (thesis 3.4.1: on)");
  v.Field("gaussian_kernel", &gaussian_kernel, "Gaussian smoothing before detection, odd px kernel, 0 = none, [0, 15]");
  v.Field("use_high_resolution", &use_high_resolution,
          "focus of attention on the high-resolution companion when present (thesis 3.4.2)");
  v.Field("rotate", &rotate, "also recognise the orientation-corrected sub-image (thesis 3.4.2)");
  v.Section("detector", "edge-based text detection, Samarabandu & Liu 2007 (thesis 3.4.1)",
            [this](common::OptionsVisitor& s) { detector.Visit(s); });
  v.Section("focus", "multi-resolution focus of attention (thesis 3.4.2)", [this](common::OptionsVisitor& s) { focus.Visit(s); });
  v.Section("ocr", "Tesseract 5 LSTM recognition (thesis 3.4.3)", [this](common::OptionsVisitor& s) { ocr.Visit(s); });
  v.Section("validation", "garbage detector, dictionary and word rules (thesis 3.4.3)",
            [this](common::OptionsVisitor& s) { validation.Visit(s); });
  v.Section("layout", "ours (issue 17): Tesseract's layout analysis as a second proposal source, blocks read whole",
            [this](common::OptionsVisitor& s) { layout.Visit(s); });
  v.Field("identifiers_exact", &identifiers_exact,
          "ours (thesis: off): a sentence pair whose identifiers (room numbers) differ counts as entirely different");
  v.Field("identifier_min_digits", &identifier_min_digits,
          "an identifier is a word of digits, letters and '-' with at least this many digits, [1, 20]");
  v.Field("idf", &idf, "ours (thesis: off): weigh sentences by the mean inverse document frequency of their words over the map");
}

std::string TextRidgeOptions::Validate() const {
  if (gaussian_kernel != 0 && (gaussian_kernel < 1 || gaussian_kernel > 15 || gaussian_kernel % 2 == 0)) {
    return "gaussian_kernel = " + std::to_string(gaussian_kernel) + ": must be 0 or odd in [1, 15]";
  }
  if (std::string m = detector.Validate(); !m.empty()) return "detector." + m;
  if (std::string m = focus.Validate(); !m.empty()) return "focus." + m;
  if (std::string m = ocr.Validate(); !m.empty()) return "ocr." + m;
  if (std::string m = validation.Validate(); !m.empty()) return "validation." + m;
  if (std::string m = layout.Validate(); !m.empty()) return "layout." + m;
  return common::CheckRange("identifier_min_digits", identifier_min_digits, 1, 20);
}

TextRidgeData::TextRidgeData(std::vector<std::string> sentences) : sentences_(std::move(sentences)) {}

void TextRidgeData::Serialize(ByteWriter& out) const {
  out.U32(static_cast<uint32_t>(sentences_.size()));
  for (const std::string& s : sentences_) out.Str(s);
}

void TextRidgeData::ToJson(nlohmann::json* out) const { (*out)["text"] = sentences_; }

namespace {
std::string Upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}
}  // namespace

std::vector<std::string> TextRidgeData::Terms() const {
  std::set<std::string> words;
  for (const std::string& s : sentences_) {
    for (const std::string& w : text::SplitWords(s)) words.insert(Upper(w));
  }
  return {words.begin(), words.end()};
}

RetrievalKeys TextRidgeData::Keys() const {
  RetrievalKeys k;
  k.terms = Terms();
  return k;
}

void TextRidgeData::Describe(nlohmann::json* out) const {
  if (sentences_.empty()) {
    internal::SetDescription(out, "no text read", true);
    return;
  }
  internal::SetDescription(out, std::to_string(sentences_.size()) + " sentence(s)", false,
                           nlohmann::json::array({internal::ListPart("", sentences_, true)}));
}

TextRidge::TextRidge(const TextRidgeOptions& options) : options_(options) {
  // Cheap checks only: the files exist. The dictionary loads on first extraction.
  text::CheckTessdata(options_.ocr);
  struct stat st {};
  if (stat(options_.validation.dictionary.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) {
    throw common::InputError(options_.validation.dictionary, "ridges.text.validation.dictionary", options_.validation.dictionary,
                     "dictionary file not found (install pocketsphinx-en-us)");
  }
}

void TextRidge::DescribeOptions(common::OptionsVisitor& v) const {
  TextRidgeOptions copy = options_;
  copy.Visit(v);
}

std::shared_ptr<const RidgeData> TextRidge::Extract(const FusedScene& scene) const {
  // The pipeline of §3.4 on the fused views; the companion when every view has one.
  const auto dictionary = text::Dictionary::Load(options_.validation.dictionary, options_.validation.user_words);
  const int views = std::max<int>(1, static_cast<int>(scene.views.size()));
  text::TextPipelineResult r = text::RunTextPipeline(scene.bgr, scene.bgr_hi, views, options_, *dictionary);
  return std::make_shared<TextRidgeData>(std::move(r.sentences));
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

std::vector<std::string> Identifiers(const std::string& sentence, int min_digits) {
  std::vector<std::string> out;
  for (const std::string& w : text::SplitWords(sentence)) {
    int digits = 0;
    bool plain = true;
    for (char c : w) {
      const unsigned char u = static_cast<unsigned char>(c);
      digits += std::isdigit(u) ? 1 : 0;
      plain = plain && (std::isalnum(u) || c == '-');
    }
    if (plain && digits >= min_digits) out.push_back(w);
  }
  return out;
}

std::string IdentifierConflict(const std::vector<std::string>& a, const std::vector<std::string>& b, int min_digits) {
  auto all = [min_digits](const std::vector<std::string>& v) {
    std::set<std::string> ids;
    for (const std::string& s : v) {
      for (const std::string& id : Identifiers(s, min_digits)) ids.insert(id);
    }
    return ids;
  };
  const std::set<std::string> ia = all(a), ib = all(b);
  if (ia.empty() || ib.empty()) return "";
  for (const std::string& id : ia) {
    if (ib.count(id)) return "";
  }
  auto joined = [](const std::set<std::string>& ids) {
    std::string s;
    for (const std::string& id : ids) s += (s.empty() ? "" : " ") + id;
    return s;
  };
  return "identifiers " + joined(ia) + " / " + joined(ib);
}

double TextSimilarity(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  return TextSimilarity(a, b, TextSimilarityOptions{});
}

double TextSimilarity(const std::vector<std::string>& a, const std::vector<std::string>& b,
                      const TextSimilarityOptions& o) {
  auto chars = [](const std::vector<std::string>& v) {
    size_t n = 0;
    for (const auto& s : v) n += s.size();
    return n;
  };
  // The larger ridge (by characters) is compared against the smaller (§4.1.3).
  const bool a_larger = chars(a) >= chars(b);
  const std::vector<std::string>& larger = a_larger ? a : b;
  const std::vector<std::string>& smaller = a_larger ? b : a;
  // Identifiers of the smaller ridge's sentences, once (identifiers_exact).
  std::vector<std::vector<std::string>> smaller_ids;
  if (o.identifiers_exact) {
    for (const std::string& t : smaller) smaller_ids.push_back(Identifiers(t, o.identifier_min_digits));
  }
  double min_sum = 0, max_sum = 0;
  for (const std::string& s : larger) {
    std::vector<std::string> ids;
    if (o.identifiers_exact) ids = Identifiers(s, o.identifier_min_digits);
    // Best match = minimum distance (first on ties); no sentence at all = the empty string.
    int best = smaller.empty() ? static_cast<int>(s.size()) : std::numeric_limits<int>::max();
    size_t best_len = s.size();
    for (size_t k = 0; k < smaller.size(); ++k) {
      const std::string& t = smaller[k];
      int d = -1;
      if (o.identifiers_exact && !ids.empty() && !smaller_ids[k].empty()) {
        bool shared = false;
        for (const std::string& id : ids) {
          shared = shared || std::find(smaller_ids[k].begin(), smaller_ids[k].end(), id) != smaller_ids[k].end();
        }
        if (!shared) d = static_cast<int>(std::max(s.size(), t.size()));  // different identifiers: nothing in common
      }
      if (d < 0) d = Levenshtein(s, t);
      if (d < best) {
        best = d;
        best_len = std::max(s.size(), t.size());
      }
    }
    // The sentence's weight: 1, or the mean idf of its words.
    double w = 1.0;
    if (o.frequencies) {
      const std::vector<std::string> words = text::SplitWords(s);
      if (!words.empty()) {
        double sum = 0;
        for (const std::string& word : words) sum += o.frequencies->Idf(Upper(word));
        w = sum / static_cast<double>(words.size());
      }
    }
    min_sum += w * best;
    max_sum += w * static_cast<double>(best_len);
  }
  return max_sum > 0 ? 1.0 - min_sum / max_sum : 1.0;
}

RidgeSimilarity TextRidge::Compare(const RidgeData& input, const RidgeData& map) const {
  return Similarity(input, map, nullptr);
}

std::vector<RidgeSimilarity> TextRidge::CompareArranged(const std::shared_ptr<const RidgeData>& input, const RidgeData& map,
                                                        const RidgeComparison& how) const {
  const DocumentFrequencies* frequencies = options_.idf ? how.context.word_frequencies : nullptr;
  return std::vector<RidgeSimilarity>(how.orders.size(), Similarity(*input, map, frequencies));
}

RidgeSimilarity TextRidge::Similarity(const RidgeData& input, const RidgeData& map,
                                      const DocumentFrequencies* frequencies) const {
  const auto& a = static_cast<const TextRidgeData&>(input).sentences();
  const auto& b = static_cast<const TextRidgeData&>(map).sentences();
  RidgeSimilarity s;
  s.value = TextSimilarity(a, b, {options_.identifiers_exact, options_.identifier_min_digits, frequencies});
  s.conflict = IdentifierConflict(a, b, options_.identifier_min_digits);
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
