#include "splintr/compare.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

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

CompareReport Combine(const CompareOptions& options, std::vector<RidgeOutcome> outcomes, int input_keypoints,
                      const CompareContext& context) {
  CompareReport rep;
  rep.threshold = options.threshold;
  rep.input_keypoints = input_keypoints;
  rep.average_keypoints = context.average_keypoint_count;

  // Base weights: equal over the ridges taking part; excluded ridges' weight is spread
  // evenly over the rest (§4.1.6, §4.1.7).
  int n = 0;
  for (const RidgeOutcome& o : outcomes) n += o.included ? 1 : 0;
  const double base = n > 0 ? 1.0 / n : 0.0;
  for (RidgeOutcome& o : outcomes) rep.ridges.push_back({std::move(o), 0.0});
  for (RidgeReport& r : rep.ridges) r.weight = r.outcome.included ? base : 0.0;

  // Dynamic keypoint weight (§4.1.1): base x input count / running average, capped; the
  // difference comes from, or goes to, the other included ridges in equal shares.
  if (options.dynamic_keypoint_weight && context.average_keypoint_count && *context.average_keypoint_count > 0 && n >= 2) {
    for (RidgeReport& k : rep.ridges) {
      if (!k.outcome.dynamic_weight || !k.outcome.included) continue;
      const double factor =
          std::min(static_cast<double>(input_keypoints) / *context.average_keypoint_count, options.max_keypoint_weight_factor);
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

CompareReport Compare(const Config& config, const Fingerprint& input, const Fingerprint& map,
                      const CompareContext& context) {
  std::vector<RidgeOutcome> outcomes;
  for (const RidgeSlot& slot : config.ridges) {
    if (!slot.ridge) continue;
    const Ridge& ridge = *slot.ridge;
    RidgeOutcome o;
    o.name = ridge.Name();
    o.report_name = ridge.ReportName();
    o.dynamic_weight = ridge.DynamicWeight();
    const RidgeData* a = input.Find(o.name);
    const RidgeData* b = map.Find(o.name);
    o.input_count = a ? a->FeatureCount() : 0;
    o.map_count = b ? b->FeatureCount() : 0;
    // Fallback (§4.1.7): both empty -> excluded (never the colour ridge); one empty -> 0.
    o.included = ridge.AlwaysIncluded() || o.input_count > 0 || o.map_count > 0;
    if (a && b && o.input_count > 0 && o.map_count > 0) {
      RidgeSimilarity s = ridge.Compare(*a, *b);
      o.similarity = std::clamp(s.value, 0.0, 1.0);
      o.parts = std::move(s.parts);
    }
    outcomes.push_back(std::move(o));
  }
  return Combine(config.compare, std::move(outcomes), input.Count("keypoint"), context);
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
  out << "sim_TOTAL: " << Bracket(total) << "\n*****\n";
  for (Warning w : warnings) out << WarningText(w) << "\n";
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
