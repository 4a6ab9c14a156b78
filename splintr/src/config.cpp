#include "splintr/config.h"

#include <chrono>
#include <future>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "registry.h"
#include "common/errors.h"
#include "splintr/learned_weights.h"
#include "splintr/scene.h"

namespace splintr {
namespace {

void CheckKeys(const YAML::Node& node, const std::string& file, const std::string& prefix,
               const std::set<std::string>& allowed) {
  common::CheckYamlKeys(node, file, prefix, std::vector<std::string>(allowed.begin(), allowed.end()));
}

}  // namespace

void CompareOptions::Visit(common::OptionsVisitor& v) {
  v.Field("threshold", &threshold, "match when the total similarity exceeds this, (0, 1) (thesis 4.2: 0.7)");
  v.Field("dynamic_keypoint_weight", &dynamic_keypoint_weight,
          "keypoint weight x input / running-average keypoint count (thesis 4.1.1)");
  v.Field("max_keypoint_weight_factor", &max_keypoint_weight_factor,
          "cap on that factor, [1, 10] (thesis 4.1.1 gives no number)");
  v.Field("warnings", &warnings, "apply the warning rules of thesis 4.2");
  v.Field("warnings_veto", &warnings_veto,
          "ours, off in the thesis: a match with a 4.2 warning (e.g. similar texture, dissimilar text) is no match");
  common::VisitEnum(v, "view_arrangements", &view_arrangements, {"stored", "swapped_too", "all_rotations"},
                    "ours (thesis: stored): also compare the input with its views swapped (swapped_too: the half "
                    "turn, left <-> right for two views) or every rotation of them (all_rotations); the best counts");
  common::VisitEnum(v, "conflicts", &conflicts, {"ignore", "veto", "penalty"},
                    "ours (thesis: ignore): what a ridge's conflict (two different room numbers read) does to a "
                    "match: veto it, or subtract conflict_penalty from the total");
  v.Field("conflict_penalty", &conflict_penalty, "conflicts: penalty: subtracted from the total, [0, 1]");
  v.Field("weights_file", &weights_file,
          "ours (thesis: \"\", equal weights): learned ridge weights from `splintr fit-weights`, relative to this file");
}

std::string CompareOptions::Validate() const {
  if (!(threshold > 0 && threshold < 1)) {
    std::ostringstream m;  // as CheckRange prints its values
    m << "threshold = " << threshold << ": must be in (0, 1)";
    return m.str();
  }
  return common::FirstError({common::CheckRange("max_keypoint_weight_factor", max_keypoint_weight_factor, 1, 10),
                             common::CheckRange("conflict_penalty", conflict_penalty, 0, 1)});
}

Config Config::Defaults() { return FromYaml(YAML::Node(), "<defaults>"); }

Config Config::FromYaml(const YAML::Node& root, const std::string& file,
                        const std::vector<std::string>& other_sections) {
  const auto& registry = internal::RidgeRegistry();
  std::set<std::string> top = {"compare", "images", "ridges"};
  top.insert(other_sections.begin(), other_sections.end());
  CheckKeys(root, file, "", top);
  Config c;
  // compare: …
  const YAML::Node compare = root && root.IsMap() ? root["compare"] : YAML::Node();
  common::YamlLines lines;
  common::ApplyYaml(compare, file, "compare", [&c](common::OptionsVisitor& v) { c.compare.Visit(v); }, {}, &lines);
  common::ThrowIfInvalid(c.compare.Validate(), file, "compare", &lines);
  // The learned weights, beside the file naming them (as the object database's images).
  if (!c.compare.weights_file.empty()) {
    c.compare.weights_file = common::ResolveBeside(file, c.compare.weights_file);
    c.compare.learned = std::make_shared<const LearnedWeights>(LearnedWeights::FromFile(c.compare.weights_file));
  }
  // images: limits on image files and fused scenes.
  const YAML::Node images = root && root.IsMap() ? root["images"] : YAML::Node();
  common::LoadValidated(images, file, "images", [&c](common::OptionsVisitor& v) { c.images.Visit(v); },
                        [&c] { return c.images.Validate(); });
  // ridges: one section per registered ridge.
  const YAML::Node ridges = root && root.IsMap() ? root["ridges"] : YAML::Node();
  std::set<std::string> names;
  for (const auto& r : registry) names.insert(r.name);
  CheckKeys(ridges, file, "ridges", names);
  for (const auto& r : registry) {
    RidgeSlot slot;
    slot.name = r.name;
    const YAML::Node section = ridges && ridges.IsMap() ? ridges[r.name] : YAML::Node();
    slot.ridge = r.make(section, file, std::string("ridges.") + r.name, &slot.enabled, &slot.expanded_yaml);
    c.ridges.push_back(std::move(slot));
  }
  // A fingerprint of no ridge would compare as nothing (and is refused when read back).
  bool any = false;
  for (const RidgeSlot& s : c.ridges) any = any || s.ridge;
  if (!any) throw common::InputError(file, "ridges", "", "at least one ridge must be enabled");
  return c;
}

Config Config::FromFile(const std::string& path) { return FromYaml(common::ReadYamlMapping(path), path); }

const Ridge* Config::FindRidge(const std::string& name) const {
  for (const RidgeSlot& s : ridges) {
    if (s.name == name) return s.ridge.get();
  }
  return nullptr;
}

std::string Config::ToYaml() const {
  std::ostringstream out;
  CompareOptions copy = compare;
  out << "compare:  # fingerprint comparison (thesis 4.1.6, 4.1.7, 4.2)\n"
      << common::DumpYaml([&copy](common::OptionsVisitor& v) { copy.Visit(v); }, 2);
  ImageLimits limits = images;
  out << "images:  # limits on image files and fused scenes (beyond them: exit 2)\n"
      << common::DumpYaml([&limits](common::OptionsVisitor& v) { limits.Visit(v); }, 2) << "ridges:\n";
  const auto& registry = internal::RidgeRegistry();
  for (size_t i = 0; i < ridges.size(); ++i) {
    out << "  " << ridges[i].name << ":  # " << registry[i].doc << "\n" << ridges[i].expanded_yaml;
  }
  return out.str();
}

Fingerprint Config::Extract(const Scene& scene, std::vector<std::pair<std::string, double>>* timings_ms) const {
  using Clock = std::chrono::steady_clock;
  auto ms_since = [](Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); };
  auto t = Clock::now();
  const FusedScene fused = Fuse(scene, images);
  if (timings_ms) timings_ms->emplace_back("fuse", ms_since(t));
  // The ridges are independent: each runs in its own task and its result goes to its own
  // slot, so the fingerprint does not depend on scheduling. (Shared intermediate results,
  // e.g. SIFT for the keypoint and object ridges, are computed once through the scene cache.)
  std::vector<const RidgeSlot*> active;
  for (const RidgeSlot& s : ridges) {
    if (s.ridge) active.push_back(&s);
  }
  std::vector<std::shared_ptr<const RidgeData>> data(active.size());
  std::vector<double> ms(active.size(), 0.0);
  std::vector<std::future<void>> tasks;
  for (size_t i = 0; i < active.size(); ++i) {
    auto run = [&, i] {
      const auto start = Clock::now();
      data[i] = active[i]->ridge->Extract(fused);
      ms[i] = ms_since(start);
    };
    if (i + 1 == active.size()) {
      run();  // the last on this thread
    } else {
      tasks.push_back(std::async(std::launch::async, run));
    }
  }
  for (std::future<void>& f : tasks) f.get();  // rethrows a ridge's exception
  Fingerprint fp;
  for (const cv::Rect& v : fused.views) fp.views.widths.push_back(v.width);
  for (size_t i = 0; i < active.size(); ++i) {
    fp.ridges.emplace_back(active[i]->name, data[i]);
    if (timings_ms) timings_ms->emplace_back(active[i]->name, ms[i]);
  }
  return fp;
}

}  // namespace splintr
