// A sweep's finished scores, summarised per configuration and method.
#include "testbed/sweep_aggregate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include <nlohmann/json.hpp>

#include "common/errors.h"
#include "common/json.h"

namespace testbed {
namespace fs = std::filesystem;
namespace {

bool Kidnaps(const Score& s, double* v) {
  int n = 0, ok = 0;
  for (const KidnapScore& k : s.kidnaps) {
    if (!k.onto_mapped) continue;  // carried into unmapped territory: not a relocalization
    ++n;
    ok += k.relocalized ? 1 : 0;
  }
  if (n == 0) return false;
  *v = static_cast<double>(ok) / n;
  return true;
}

bool StepsToRelocalize(const Score& s, double* v) {
  int n = 0;
  double sum = 0;
  for (const KidnapScore& k : s.kidnaps) {
    if (!k.onto_mapped || !k.relocalized) continue;
    ++n;
    sum += k.steps_to_relocalize;
  }
  if (n == 0) return false;
  *v = sum / n;
  return true;
}

// "%.3f", or "-" when no task gave a value.
std::string Cell(const MeasureStats& m, int decimals) {
  if (m.n == 0) return "-";
  char buf[96];
  if (m.n == 1) {
    std::snprintf(buf, sizeof buf, "%.*f", decimals, m.mean);
  } else {
    std::snprintf(buf, sizeof buf, "%.*f ± %.*f (%.*f)", decimals, m.mean, decimals, m.stddev, decimals, m.worst);
  }
  return buf;
}

const MeasureStats* Find(const std::vector<MeasureStats>& ms, const std::string& name) {
  for (const MeasureStats& m : ms) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

// Each method's score file in a finished task's directory: the run's own, its further
// profiles' (sorted), its baselines' (sorted).
std::vector<std::pair<std::string, std::string>> MethodFiles(const std::string& task_dir) {
  std::vector<std::pair<std::string, std::string>> out{{"splintr thesis", task_dir + "/score.json"}};
  for (const auto& [sub, prefix] : {std::pair<std::string, std::string>{"profiles", "splintr "}, {"baselines", ""}}) {
    std::vector<std::string> names;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(fs::path(task_dir) / sub, ec)) {
      if (fs::is_regular_file(e.path() / "score.json")) names.push_back(e.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    for (const std::string& n : names) out.push_back({prefix + n, task_dir + "/" + sub + "/" + n + "/score.json"});
  }
  return out;
}

}  // namespace

MeasureStats Summarize(const std::string& name, const std::vector<double>& values, bool higher_is_better) {
  MeasureStats m;
  m.name = name;
  m.higher_is_better = higher_is_better;
  m.n = static_cast<int>(values.size());
  if (values.empty()) return m;
  double sum = 0;
  for (double v : values) sum += v;
  m.mean = sum / m.n;
  double ss = 0;
  for (double v : values) ss += (v - m.mean) * (v - m.mean);
  m.stddev = m.n > 1 ? std::sqrt(ss / (m.n - 1)) : 0.0;
  m.worst = higher_is_better ? *std::min_element(values.begin(), values.end())
                             : *std::max_element(values.begin(), values.end());
  return m;
}

const std::vector<MeasureDef>& SweepMeasures() {
  static const std::vector<MeasureDef> kMeasures = {
      {"recall_at_100p", true, [](const Score& s, double* v) { return *v = s.recall_at_100p, true; }},
      {"pr_auc", true, [](const Score& s, double* v) { return *v = s.pr_auc, true; }},
      {"precision", true, [](const Score& s, double* v) { return *v = s.precision, true; }},
      {"recall", true, [](const Score& s, double* v) { return *v = s.recall, true; }},
      {"edge_precision", true, [](const Score& s, double* v) { return *v = s.edge_precision, true; }},
      {"edge_recall", true, [](const Score& s, double* v) { return *v = s.edge_recall, true; }},
      {"places_per_node", false, [](const Score& s, double* v) { return *v = s.places_per_node, true; }},
      {"nodes_per_place", false, [](const Score& s, double* v) { return *v = s.nodes_per_place, true; }},
      {"loop_closures_correct", true,
       [](const Score& s, double* v) { return *v = s.loop_closures_correct, true; }},
      {"false_loop_closures", false,
       [](const Score& s, double* v) { return *v = static_cast<double>(s.false_loop_closures.size()), true; }},
      {"false_matches", false,
       [](const Score& s, double* v) { return *v = static_cast<double>(s.false_matches.size()), true; }},
      {"kidnaps_relocalized", true, Kidnaps},
      {"steps_to_relocalize", false, StepsToRelocalize},
      {"image.recall_at_100p", true,
       [](const Score& s, double* v) { return s.image.queries > 0 && (*v = s.image.recall_at_100p, true); }},
      {"image.pr_auc", true,
       [](const Score& s, double* v) { return s.image.queries > 0 && (*v = s.image.pr_auc, true); }},
  };
  return kMeasures;
}

SweepAggregate AggregateSweep(const std::string& dir) {
  const std::vector<SweepTask> tasks = ReadTasks(dir);
  SweepAggregate a;
  a.tasks = static_cast<int>(tasks.size());
  // Values per configuration: method -> measure -> values; run measures apart.
  struct Values {
    std::vector<std::string> methods;  // first-seen order
    std::map<std::string, std::vector<std::vector<double>>> by_method;
    std::vector<double> wall, per_step;
  };
  std::map<std::string, size_t> index;
  std::vector<Values> values;
  const auto& defs = SweepMeasures();
  for (const SweepTask& t : tasks) {
    if (!index.count(t.config)) {
      index[t.config] = a.configs.size();
      ConfigAggregate c;
      c.config = t.config;
      c.scenario = t.scenario_entry;
      c.overrides = t.overrides;
      a.configs.push_back(c);
      values.emplace_back();
    }
    ConfigAggregate& c = a.configs[index[t.config]];
    Values& v = values[index[t.config]];
    ++c.tasks;
    if (!TaskFinished(dir, t)) {
      c.unfinished.push_back(t.id);
      continue;
    }
    ++c.finished;
    ++a.finished;
    c.seeds.push_back(t.seed);
    for (const auto& [method, file] : MethodFiles(TaskDir(dir, t))) {
      const Score s = common::AsInputError(file, [&] { return common::ReadJsonFile(file).get<Score>(); });
      if (!v.by_method.count(method)) {
        v.methods.push_back(method);
        v.by_method[method].resize(defs.size());
      }
      for (size_t i = 0; i < defs.size(); ++i) {
        double x = 0;
        if (defs[i].get(s, &x)) v.by_method[method][i].push_back(x);
      }
    }
    const std::string timing = TaskDir(dir, t) + "/timing.json";
    std::error_code ec;
    if (fs::is_regular_file(timing, ec)) {
      const nlohmann::json j = common::ReadJsonFile(timing);
      const double wall = common::JsonNumber(j, "wall_seconds", timing);
      const int steps = common::JsonInt(j, "steps", timing);
      v.wall.push_back(wall);
      if (steps > 0) v.per_step.push_back(wall / steps);
    }
  }
  for (size_t k = 0; k < a.configs.size(); ++k) {
    ConfigAggregate& c = a.configs[k];
    const Values& v = values[k];
    c.run = {Summarize("wall_seconds", v.wall, false), Summarize("seconds_per_step", v.per_step, false)};
    for (const std::string& method : v.methods) {
      MethodAggregate m{method, {}};
      for (size_t i = 0; i < defs.size(); ++i) {
        m.measures.push_back(Summarize(defs[i].name, v.by_method.at(method)[i], defs[i].higher_is_better));
      }
      c.methods.push_back(std::move(m));
    }
  }
  return a;
}

std::string AggregateTable(const SweepAggregate& a) {
  std::string out = "sweep: " + std::to_string(a.finished) + " of " + std::to_string(a.tasks) +
                    " tasks finished; cells: mean ± std (worst) over the seeds\n\n";
  out += "| scenario | overrides | method | tasks | R@100P | PR AUC | edge precision | places/node | "
         "loop closures ok | false loop closures | relocalized | s/step |\n";
  out += "|---|---|---|---:|---|---|---|---|---|---|---|---|\n";
  for (const ConfigAggregate& c : a.configs) {
    std::string overrides;
    for (const std::string& o : c.overrides) overrides += (overrides.empty() ? "" : ", ") + o;
    if (overrides.empty()) overrides = "-";
    const MeasureStats* per_step = Find(c.run, "seconds_per_step");
    const std::string tasks = std::to_string(c.finished) + (c.finished < c.tasks ? "/" + std::to_string(c.tasks) : "");
    if (c.methods.empty()) {
      out += "| " + c.scenario + " | " + overrides + " | - | " + tasks + " | - | - | - | - | - | - | - | - |\n";
      continue;
    }
    for (size_t i = 0; i < c.methods.size(); ++i) {
      const auto& ms = c.methods[i].measures;
      auto cell = [&](const char* name, int decimals) {
        const MeasureStats* m = Find(ms, name);
        return m ? Cell(*m, decimals) : std::string("-");
      };
      out += "| " + c.scenario + " | " + overrides + " | " + c.methods[i].method + " | " + tasks + " | " +
             cell("recall_at_100p", 3) + " | " + cell("pr_auc", 3) + " | " + cell("edge_precision", 3) + " | " +
             cell("places_per_node", 2) + " | " + cell("loop_closures_correct", 1) + " | " +
             cell("false_loop_closures", 1) + " | " + cell("kidnaps_relocalized", 2) + " | " +
             (i == 0 && per_step ? Cell(*per_step, 2) : std::string("-")) + " |\n";
    }
  }
  return out;
}

void to_json(nlohmann::json& j, const MeasureStats& m) {
  j = nlohmann::json{{"name", m.name}, {"higher_is_better", m.higher_is_better}, {"n", m.n},
                     {"mean", m.mean}, {"std", m.stddev},                        {"worst", m.worst}};
}

void to_json(nlohmann::json& j, const MethodAggregate& m) {
  j = nlohmann::json{{"method", m.method}, {"measures", m.measures}};
}

void to_json(nlohmann::json& j, const ConfigAggregate& c) {
  j = nlohmann::json{{"config", c.config}, {"scenario", c.scenario}, {"overrides", c.overrides},
                     {"tasks", c.tasks},   {"finished", c.finished}, {"seeds", c.seeds},
                     {"unfinished", c.unfinished}, {"run", c.run}, {"methods", c.methods}};
}

void to_json(nlohmann::json& j, const SweepAggregate& a) {
  j = nlohmann::json{{"tasks", a.tasks}, {"finished", a.finished}, {"configs", a.configs}};
}

}  // namespace testbed
