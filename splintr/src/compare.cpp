#include "splintr/compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

#include "splintr/learned_weights.h"
#include "common/options.h"

namespace splintr {

std::string CompareContext::Validate() const {
  if (!average_keypoint_count) return "";
  return common::FirstError({common::CheckFinite("average_keypoint_count", *average_keypoint_count),
                             common::CheckPositive("average_keypoint_count", *average_keypoint_count)});
}

const char* WarningText(Warning w) {
  switch (w) {
    case Warning::kSimilarTextureDissimilarText:
      return "WARNING: Consider disregarding match. Failed \"similar texture, dissimilar text\" check.";
    case Warning::kKeypointsAgreeColorDisagrees:
      return "WARNING: Consider disregarding match. Failed \"keypoints agree, colour disagrees\" check.";
  }
  return "";
}

const char* WarningKey(Warning w) {
  switch (w) {
    case Warning::kSimilarTextureDissimilarText: return "similar_texture_dissimilar_text";
    case Warning::kKeypointsAgreeColorDisagrees: return "keypoints_agree_color_disagrees";
  }
  return "";
}

const RidgeReport* CompareReport::Find(const std::string& name) const {
  for (const RidgeReport& r : ridges) {
    if (r.outcome.name == name) return &r;
  }
  return nullptr;
}

namespace {

// Eq. 4.5 with the thesis's weights: equal over the ridges taking part (§4.1.6, §4.1.7) and
// the dynamic keypoint weight (§4.1.1).
void WeightedSum(const CompareOptions& options, const CompareContext& context, CompareReport* out) {
  CompareReport& rep = *out;
  // Base weights: equal over the ridges taking part; excluded ridges' weight is spread
  // evenly over the rest (§4.1.6, §4.1.7).
  int n = 0;
  for (const RidgeReport& r : rep.ridges) n += r.outcome.included ? 1 : 0;
  const double base = n > 0 ? 1.0 / n : 0.0;
  for (RidgeReport& r : rep.ridges) r.weight = r.outcome.included ? base : 0.0;

  // Dynamic keypoint weight (§4.1.1): base x input count / running average, capped; the
  // difference comes from, or goes to, the other included ridges in equal shares.
  if (options.dynamic_keypoint_weight && context.average_keypoint_count && *context.average_keypoint_count > 0 && n >= 2) {
    for (RidgeReport& k : rep.ridges) {
      if (!k.outcome.dynamic_weight || !k.outcome.included) continue;
      const double factor = std::min(static_cast<double>(rep.input_keypoints) / *context.average_keypoint_count,
                                     options.max_keypoint_weight_factor);
      const double wk = std::min(base * factor, 1.0);
      const double share = (base - wk) / (n - 1);
      for (RidgeReport& r : rep.ridges) {
        if (&r != &k && r.outcome.included) r.weight += share;
      }
      k.weight = wk;
      rep.keypoint_weight_factor = wk / base;
      break;
    }
  }

  // Eq. 4.5: the weighted sum.
  for (const RidgeReport& r : rep.ridges) rep.total += r.weight * r.outcome.similarity;
  rep.match = rep.total > options.threshold;
}

// Learned weights (learned_weights.h): the logistic model's probability of the same place.
// An excluded ridge adds its own learned term instead of having its weight spread (§4.1.7's
// role, learned); the dynamic keypoint weight is not applied (the model weighs the keypoint
// similarity as fitted; the verified similarity is count-aware itself).
void LearnedTotal(const LearnedWeights& learned, CompareReport* out) {
  CompareReport& rep = *out;
  double z = learned.bias;
  for (RidgeReport& r : rep.ridges) {
    if (r.outcome.included) {
      r.weight = learned.Weight(r.outcome.name);
      z += r.weight * r.outcome.similarity;
    } else {
      r.weight = 0.0;
      z += learned.Excluded(r.outcome.name);
    }
  }
  rep.total = 1.0 / (1.0 + std::exp(-z));
  rep.threshold = learned.threshold;
  rep.bias = learned.bias;
  rep.match = rep.total > learned.threshold;
}

}  // namespace

CompareReport Combine(const CompareOptions& options, std::vector<RidgeOutcome> outcomes, int input_keypoints,
                      const CompareContext& context) {
  CompareReport rep;
  rep.threshold = options.threshold;
  rep.input_keypoints = input_keypoints;
  rep.average_keypoints = context.average_keypoint_count;

  for (RidgeOutcome& o : outcomes) rep.ridges.push_back({std::move(o), 0.0});
  if (options.learned) {
    LearnedTotal(*options.learned, &rep);
  } else {
    WeightedSum(options, context, &rep);
  }

  // Conflicts (ours): a ridge's evidence that the places differ vetoes or costs the total.
  if (options.conflicts != ConflictRule::kIgnore) {
    for (const RidgeReport& r : rep.ridges) {
      if (!r.outcome.conflict.empty()) rep.conflicts.push_back(r.outcome.name + ": " + r.outcome.conflict);
    }
    if (!rep.conflicts.empty() && options.conflicts == ConflictRule::kPenalty) {
      rep.total = std::max(0.0, rep.total - options.conflict_penalty);
      rep.match = rep.total > rep.threshold;
    }
    if (!rep.conflicts.empty() && options.conflicts == ConflictRule::kVeto) rep.match = false;
  }

  // Warning rules (§4.2): "key && lines && color && !text", and keypoints agree but colour not.
  if (options.warnings) {
    auto above = [&](const char* name) {
      const RidgeReport* r = rep.Find(name);
      return r && r->outcome.included && r->outcome.similarity > options.threshold;
    };
    auto below = [&](const char* name) {
      const RidgeReport* r = rep.Find(name);
      return r && r->outcome.included && r->outcome.similarity <= options.threshold;
    };
    if (above("keypoint") && above("lines") && above("color") && below("text")) {
      rep.warnings.push_back(Warning::kSimilarTextureDissimilarText);
    }
    if (above("keypoint") && below("color")) rep.warnings.push_back(Warning::kKeypointsAgreeColorDisagrees);
    if (options.warnings_veto && !rep.warnings.empty()) rep.match = false;
  }
  return rep;
}

std::vector<ViewOrder> ViewArrangementsFor(const CompareOptions& options, const ViewLayout& input, const ViewLayout& map) {
  const int n = input.count();
  std::vector<ViewOrder> orders = {IdentityOrder(n)};
  if (!input.known() || !map.known() || map.count() != n || n < 2) return orders;
  if (options.view_arrangements == ViewArrangements::kSwappedToo && n % 2 == 0) {
    orders.push_back(Rotation(n, n / 2));
  } else if (options.view_arrangements == ViewArrangements::kAllRotations) {
    for (int k = 1; k < n; ++k) orders.push_back(Rotation(n, k));
  }
  return orders;
}

CompareReport Compare(const Config& config, const Fingerprint& input, const Fingerprint& map,
                      const CompareContext& context) {
  const std::vector<ViewOrder> orders = ViewArrangementsFor(config.compare, input.views, map.views);
  const RidgeComparison how{input.views, map.views, orders, context};
  // Per arrangement, every configured ridge's outcome.
  std::vector<std::vector<RidgeOutcome>> outcomes(orders.size());
  for (const RidgeSlot& slot : config.ridges) {
    if (!slot.ridge) continue;
    const Ridge& ridge = *slot.ridge;
    RidgeOutcome o;
    o.name = ridge.Name();
    o.report_name = ridge.ReportName();
    o.dynamic_weight = ridge.DynamicWeight();
    const std::shared_ptr<const RidgeData>* a = nullptr;
    for (const auto& p : input.ridges) {
      if (p.first == o.name) a = &p.second;
    }
    const RidgeData* b = map.Find(o.name);
    o.input_count = a ? (*a)->FeatureCount() : 0;
    o.map_count = b ? b->FeatureCount() : 0;
    // Fallback (§4.1.7): both empty -> excluded (never the colour ridge); one empty -> 0.
    o.included = ridge.AlwaysIncluded() || o.input_count > 0 || o.map_count > 0;
    std::vector<RidgeSimilarity> sims;
    if (a && b && o.input_count > 0 && o.map_count > 0) sims = ridge.CompareArranged(*a, *b, how);
    for (size_t k = 0; k < orders.size(); ++k) {
      RidgeOutcome ok = o;
      if (k < sims.size()) {
        ok.similarity = std::clamp(sims[k].value, 0.0, 1.0);
        ok.parts = sims[k].parts;
        ok.conflict = sims[k].conflict;
      }
      outcomes[k].push_back(std::move(ok));
    }
  }
  // The best arrangement's report (the first on ties: the stored one wins them).
  std::optional<CompareReport> best;
  for (size_t k = 0; k < orders.size(); ++k) {
    CompareReport r = Combine(config.compare, std::move(outcomes[k]), input.Count("keypoint"), context);
    r.view_order = orders[k];
    if (!best || r.total > best->total) best = std::move(r);
  }
  best->arrangements = static_cast<int>(orders.size());
  return *best;
}

namespace {
std::string Bracket(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "[%.6f]", v);
  return buf;
}
}  // namespace

std::string CompareReport::ToText() const {
  std::ostringstream out;
  if (average_keypoints) {
    out << "numKeypointFeaturesDetected: [" << input_keypoints << "]\n";
    char buf[64];
    std::snprintf(buf, sizeof(buf), "averageKeypointCount: [%.2f]\n", *average_keypoints);
    out << buf;
  }
  out << "*****\n";
  for (const RidgeReport& r : ridges) {
    out << "wt_" << r.outcome.report_name << ": " << (r.outcome.included ? Bracket(r.weight) : "[excl]") << "\n";
  }
  out << "*****\n";
  for (const RidgeReport& r : ridges) {
    out << "sim_" << r.outcome.report_name << ": " << (r.outcome.included ? Bracket(r.outcome.similarity) : "[excl]")
        << "\n";
    if (r.outcome.included) {
      for (const auto& [part, value] : r.outcome.parts) {
        out << "sim_<" << r.outcome.report_name << ":" << part << ">: " << Bracket(value) << "\n";
      }
    }
  }
  out << "sim_TOTAL: " << Bracket(total) << "\n";
  // Beyond the thesis's report, only what is in use.
  if (bias) out << "learned_bias: " << Bracket(*bias) << " (total = logistic; threshold " << Bracket(threshold) << ")\n";
  if (arrangements > 1) {
    out << "view_order: [";
    for (size_t p = 0; p < view_order.size(); ++p) out << (p ? " " : "") << view_order[p];
    out << "] (best of " << arrangements << " arrangements)\n";
  }
  out << "*****\n";
  for (Warning w : warnings) out << WarningText(w) << "\n";
  for (const std::string& c : conflicts) out << "CONFLICT: " << c << "\n";
  return out.str();
}

void CompareReport::ToJson(nlohmann::json* out) const {
  nlohmann::json& j = *out;
  j["total"] = total;
  j["match"] = match;
  j["threshold"] = threshold;
  j["input_keypoints"] = input_keypoints;
  j["average_keypoints"] = average_keypoints ? nlohmann::json(*average_keypoints) : nlohmann::json(nullptr);
  j["keypoint_weight_factor"] = keypoint_weight_factor;
  j["warnings"] = nlohmann::json::array();
  for (Warning w : warnings) j["warnings"].push_back(WarningKey(w));
  j["view_order"] = view_order;
  j["view_rotation"] = RotationOf(view_order);
  j["arrangements"] = arrangements;
  j["conflicts"] = conflicts;
  j["bias"] = bias ? nlohmann::json(*bias) : nlohmann::json(nullptr);
  nlohmann::json& rj = j["ridges"];
  rj = nlohmann::json::object();
  for (const RidgeReport& r : ridges) {
    nlohmann::json e;
    e["similarity"] = r.outcome.included ? nlohmann::json(r.outcome.similarity) : nlohmann::json(nullptr);
    e["weight"] = r.weight;
    e["input_count"] = r.outcome.input_count;
    e["map_count"] = r.outcome.map_count;
    e["parts"] = nlohmann::json::object();
    for (const auto& [part, value] : r.outcome.parts) e["parts"][part] = value;
    rj[r.outcome.name] = e;
  }
}

}  // namespace splintr
