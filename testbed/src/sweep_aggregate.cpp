// A sweep's finished scores, summarised per configuration and method.
#include "testbed/sweep_aggregate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "common/errors.h"
#include "common/json.h"
#include "common/options.h"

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

// "k/n (share)" of the kidnaps onto mapped ground relocalized in time, "-" without any.
std::string InTimeCell(const MethodAggregate& m) {
  if (m.kidnaps_onto_mapped == 0) return "-";
  char buf[96];
  std::snprintf(buf, sizeof buf, "%d/%d (%.2f)", m.relocalized_in_time, m.kidnaps_onto_mapped,
                static_cast<double>(m.relocalized_in_time) / m.kidnaps_onto_mapped);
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

// The task's kidnaps that landed on ground the route had passed (KidnapsOntoVisitedGround, with
// the score options of the run's saved scenario.yaml), by step: the same for every method.
// nullopt when the task has no truth.jsonl (then each method's own onto_mapped is used).
std::optional<std::set<int>> KidnapsOntoVisited(const std::string& task_dir) {
  const std::string truth_path = task_dir + "/truth.jsonl";
  std::error_code ec;
  if (!fs::is_regular_file(truth_path, ec)) return std::nullopt;
  ScoreOptions score;
  const std::string scenario = task_dir + "/scenario.yaml";
  if (fs::is_regular_file(scenario, ec)) {
    const YAML::Node root = common::ReadYamlMapping(scenario);
    common::LoadValidated(root["score"], scenario, "score", [&score](common::OptionsVisitor& v) { score.Visit(v); },
                          [&score] { return score.Validate(); });
  }
  std::vector<StepTruth> truth;
  for (const nlohmann::json& j : common::ReadJsonLines(truth_path, true)) {
    truth.push_back(common::AsInputError(truth_path, [&] { return j.get<StepTruth>(); }));
  }
  const std::vector<int> steps = KidnapsOntoVisitedGround(truth, score);
  return std::set<int>(steps.begin(), steps.end());
}

}  // namespace

MeasureStats Summarize(const std::string& name, const std::vector<double>& values, bool higher_is_better) {
  MeasureStats m;
  m.name = name;
  m.higher_is_better = higher_is_better;
  m.n = static_cast<int>(values.size());
  m.values = values;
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

AggregateOptions AggregateOptionsOf(const std::string& dir) {
  AggregateOptions o;
  const std::string path = dir + "/sweep.yaml";
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return o;
  const YAML::Node root = common::ReadYamlMapping(path);
  common::LoadValidated(root["aggregate"], path, "aggregate", [&o](common::OptionsVisitor& v) { o.Visit(v); },
                        [&o] { return o.Validate(); });
  return o;
}

SweepAggregate AggregateSweep(const std::string& dir, const AggregateOptions& options) {
  const std::vector<SweepTask> tasks = ReadTasks(dir);
  SweepAggregate a;
  a.options = options;
  a.tasks = static_cast<int>(tasks.size());
  // Values per configuration: method -> measure -> values; run measures apart.
  struct Values {
    std::vector<std::string> methods;  // first-seen order
    std::map<std::string, std::vector<std::vector<double>>> by_method;
    std::map<std::string, std::vector<std::vector<PrPoint>>> curves;
    std::map<std::string, std::vector<double>> in_time;  // per task: share relocalized in time
    std::map<std::string, std::pair<int, int>> pooled;  // kidnaps onto mapped ground, in time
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
    const std::optional<std::set<int>> onto_visited = KidnapsOntoVisited(TaskDir(dir, t));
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
      v.curves[method].push_back(s.pr_curve);
      // In time: every kidnap onto visited ground counts, for every method alike (one whose
      // map has no node there has not relocalized); without truth.jsonl, the method's own
      // onto_mapped decides.
      int n = 0, ok = 0;
      for (const KidnapScore& k : s.kidnaps) {
        if (onto_visited ? !onto_visited->count(k.step) : !k.onto_mapped) continue;
        ++n;
        ok += k.relocalized && k.steps_to_relocalize <= options.relocalize_within_steps ? 1 : 0;
      }
      if (n > 0) v.in_time[method].push_back(static_cast<double>(ok) / n);
      v.pooled[method].first += n;
      v.pooled[method].second += ok;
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
      MethodAggregate m{method, {}, v.curves.count(method) ? v.curves.at(method) : std::vector<std::vector<PrPoint>>{}};
      for (size_t i = 0; i < defs.size(); ++i) {
        m.measures.push_back(Summarize(defs[i].name, v.by_method.at(method)[i], defs[i].higher_is_better));
      }
      m.measures.push_back(Summarize("kidnaps_relocalized_in_time",
                                     v.in_time.count(method) ? v.in_time.at(method) : std::vector<double>{}, true));
      m.kidnaps_onto_mapped = v.pooled.at(method).first;
      m.relocalized_in_time = v.pooled.at(method).second;
      c.methods.push_back(std::move(m));
    }
  }
  return a;
}

std::string AggregateTable(const SweepAggregate& a) {
  const std::string within = std::to_string(a.options.relocalize_within_steps);
  std::string out = "sweep: " + std::to_string(a.finished) + " of " + std::to_string(a.tasks) +
                    " tasks finished; cells: mean ± std (worst) over the tasks; relocalized: the share of a task's "
                    "kidnaps onto mapped ground relocalized before the next; within " + within +
                    ": relocalized within " + within + " steps of the landing, pooled over the tasks\n\n";
  out += "| scenario | overrides | method | tasks | R@100P | PR AUC | edge precision | places/node | "
         "loop closures ok | false loop closures | relocalized | within " + within + " | s/step |\n";
  out += "|---|---|---|---:|---|---|---|---|---|---|---|---|---|\n";
  for (const ConfigAggregate& c : a.configs) {
    std::string overrides;
    for (const std::string& o : c.overrides) overrides += (overrides.empty() ? "" : ", ") + o;
    if (overrides.empty()) overrides = "-";
    const MeasureStats* per_step = Find(c.run, "seconds_per_step");
    const std::string tasks = std::to_string(c.finished) + (c.finished < c.tasks ? "/" + std::to_string(c.tasks) : "");
    if (c.methods.empty()) {
      out += "| " + c.scenario + " | " + overrides + " | - | " + tasks + " | - | - | - | - | - | - | - | - | - |\n";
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
             InTimeCell(c.methods[i]) + " | " + (i == 0 && per_step ? Cell(*per_step, 2) : std::string("-")) + " |\n";
    }
  }
  return out;
}

namespace {

std::string Esc(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '&') o += "&amp;";
    else if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

// The first `chars` UTF-8 characters of `s` (a label cut before it is escaped, so neither an
// entity nor a multi-byte character such as "·" is split), "…" when cut.
std::string Clip(const std::string& s, size_t chars) {
  size_t i = 0, n = 0;
  while (i < s.size() && n < chars) {
    ++i;
    while (i < s.size() && (static_cast<unsigned char>(s[i]) & 0xC0) == 0x80) ++i;  // continuation bytes
    ++n;
  }
  return i < s.size() ? s.substr(0, i) + "\u2026" : s;
}

std::string Num(double x, int decimals = 3) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", decimals, x);
  return b;
}

const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};

std::string ConfigLabel(const ConfigAggregate& c) {
  std::string o;
  for (const std::string& s : c.overrides) o += (o.empty() ? "" : ", ") + s;
  return c.scenario + (o.empty() ? "" : " [" + o + "]");
}

// The threshold a configuration's overrides set (a key ending in "threshold"), if any.
bool ThresholdOf(const ConfigAggregate& c, std::string* key, double* value, std::string* rest) {
  bool found = false;
  std::string others;
  for (const std::string& o : c.overrides) {
    const auto eq = o.find('=');
    const std::string k = o.substr(0, eq);
    if (!found && eq != std::string::npos && k.size() >= 9 && k.compare(k.size() - 9, 9, "threshold") == 0) {
      try {
        *value = std::stod(o.substr(eq + 1));
        *key = k;
        found = true;
        continue;
      } catch (const std::exception&) {
      }
    }
    others += (others.empty() ? "" : ", ") + o;
  }
  *rest = c.scenario + (others.empty() ? "" : " [" + others + "]");
  return found;
}

}  // namespace

std::string SweepHtml(const SweepAggregate& a) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>sweep</title>\n<style>"
       "body{font:14px sans-serif;margin:16px;color:#222}table{border-collapse:collapse}td,th{border:1px solid #ccc;"
       "padding:2px 6px;text-align:right}td:first-child,td:nth-child(2),td:nth-child(3){text-align:left}"
       "svg{background:#fff;border:1px solid #ddd;margin:4px}.legend span{margin-right:12px}</style></head><body>\n";
  h << "<h1>Sweep: " << a.finished << " of " << a.tasks << " tasks finished</h1>\n";
  // The table.
  h << "<h2>Per configuration and method (mean ± std, worst)</h2>\n<table id=\"table\"><tr><th>scenario</th><th>overrides"
       "</th><th>method</th><th>tasks</th><th>R@100P</th><th>PR AUC</th><th>edge precision</th><th>places/node</th>"
       "<th>loop closures ok</th><th>false loop closures</th><th>relocalized</th><th>within "
    << a.options.relocalize_within_steps << " steps (pooled)</th></tr>\n";
  for (const ConfigAggregate& c : a.configs) {
    std::string overrides;
    for (const std::string& o : c.overrides) overrides += (overrides.empty() ? "" : ", ") + o;
    for (const MethodAggregate& m : c.methods) {
      auto cell = [&](const char* name, int d) {
        const MeasureStats* s = Find(m.measures, name);
        return s ? Cell(*s, d) : std::string("-");
      };
      h << "<tr><td>" << Esc(c.scenario) << "</td><td>" << Esc(overrides.empty() ? "-" : overrides) << "</td><td>"
        << Esc(m.method) << "</td><td>" << c.finished << "/" << c.tasks << "</td><td>" << Esc(cell("recall_at_100p", 3))
        << "</td><td>" << Esc(cell("pr_auc", 3)) << "</td><td>" << Esc(cell("edge_precision", 3)) << "</td><td>"
        << Esc(cell("places_per_node", 2)) << "</td><td>" << Esc(cell("loop_closures_correct", 1)) << "</td><td>"
        << Esc(cell("false_loop_closures", 1)) << "</td><td>" << Esc(cell("kidnaps_relocalized", 2)) << "</td><td>"
        << Esc(InTimeCell(m)) << "</td></tr>\n";
    }
  }
  h << "</table>\n";
  // Methods' colours, in first-seen order.
  std::vector<std::string> methods;
  for (const ConfigAggregate& c : a.configs)
    for (const MethodAggregate& m : c.methods)
      if (std::find(methods.begin(), methods.end(), m.method) == methods.end()) methods.push_back(m.method);
  auto colour = [&](const std::string& m) {
    const size_t i = static_cast<size_t>(std::find(methods.begin(), methods.end(), m) - methods.begin());
    return kColours[i % 8];
  };
  h << "<p class=\"legend\" id=\"legend\">";
  for (const std::string& m : methods)
    h << "<span class=\"method\" data-method=\"" << Esc(m) << "\"><svg width=\"24\" height=\"10\"><rect width=\"24\" height=\"10\" fill=\""
      << colour(m) << "\"/></svg> " << Esc(m) << "</span>";
  h << "</p>\n";
  // Distributions: one strip per configuration and method, x in [0, 1] (places per node on
  // its own scale).
  struct Plot { const char* name; const char* title; };
  for (const Plot& p : {Plot{"recall_at_100p", "R@100P per task"}, Plot{"pr_auc", "PR AUC per task"},
                        Plot{"edge_precision", "edge precision per task"}, Plot{"places_per_node", "places per node per task"}}) {
    int rows = 0;
    double hi = 1.0;
    for (const ConfigAggregate& c : a.configs)
      for (const MethodAggregate& m : c.methods) {
        ++rows;
        if (const MeasureStats* s = Find(m.measures, p.name))
          for (double v : s->values) hi = std::max(hi, v);
      }
    const int W = 900, left = 330, rowh = 18, H = 40 + rows * rowh;
    h << "<h2>" << p.title << "</h2>\n<svg class=\"strip\" data-measure=\"" << p.name << "\" width=\"" << W << "\" height=\"" << H
      << "\" viewBox=\"0 0 " << W << " " << H << "\">";
    auto X = [&](double v) { return left + (W - left - 20) * v / hi; };
    for (int k = 0; k <= 4; ++k) {
      const double v = hi * k / 4;
      h << "<line x1=\"" << Num(X(v), 1) << "\" y1=\"20\" x2=\"" << Num(X(v), 1) << "\" y2=\"" << H - 20
        << "\" stroke=\"#eee\"/><text x=\"" << Num(X(v), 1) << "\" y=\"" << H - 6 << "\" font-size=\"11\" text-anchor=\"middle\">"
        << Num(v, 2) << "</text>";
    }
    int row = 0;
    for (const ConfigAggregate& c : a.configs)
      for (const MethodAggregate& m : c.methods) {
        const double y = 28 + row * rowh;
        h << "<text x=\"4\" y=\"" << Num(y + 4, 1) << "\" font-size=\"11\">" << Esc(Clip(ConfigLabel(c) + " · " + m.method, 60))
          << "</text>";
        if (const MeasureStats* s = Find(m.measures, p.name)) {
          for (double v : s->values)
            h << "<circle class=\"task\" cx=\"" << Num(X(v), 1) << "\" cy=\"" << Num(y, 1) << "\" r=\"4\" fill=\"" << colour(m.method)
              << "\" fill-opacity=\"0.6\"><title>" << Num(v) << "</title></circle>";
          if (s->n > 0)
            h << "<line class=\"mean\" x1=\"" << Num(X(s->mean), 1) << "\" y1=\"" << Num(y - 7, 1) << "\" x2=\"" << Num(X(s->mean), 1)
              << "\" y2=\"" << Num(y + 7, 1) << "\" stroke=\"#000\" stroke-width=\"2\"/>";
        }
        ++row;
      }
    h << "</svg>\n";
  }
  // PR curves, every task overlaid, a plot per configuration.
  h << "<h2>PR curves (every task)</h2>\n";
  for (const ConfigAggregate& c : a.configs) {
    const int S = 300, m0 = 36;
    h << "<svg class=\"pr\" width=\"" << S + m0 + 10 << "\" height=\"" << S + m0 + 24 << "\"><text x=\"" << m0 << "\" y=\"14\" font-size=\"11\">"
      << Esc(Clip(ConfigLabel(c), 70)) << "</text>";
    h << "<rect x=\"" << m0 << "\" y=\"20\" width=\"" << S << "\" height=\"" << S << "\" fill=\"none\" stroke=\"#999\"/>"
      << "<text x=\"" << m0 + S / 2 << "\" y=\"" << S + 50 << "\" font-size=\"11\" text-anchor=\"middle\">recall</text>"
      << "<text x=\"10\" y=\"" << 20 + S / 2 << "\" font-size=\"11\" transform=\"rotate(-90 10 " << 20 + S / 2
      << ")\" text-anchor=\"middle\">precision</text>";
    for (const MethodAggregate& m : c.methods)
      for (const std::vector<PrPoint>& curve : m.pr_curves) {
        if (curve.empty()) continue;
        h << "<polyline class=\"curve\" data-method=\"" << Esc(m.method) << "\" fill=\"none\" stroke=\"" << colour(m.method)
          << "\" stroke-opacity=\"0.7\" points=\"";
        for (const PrPoint& q : curve)
          h << Num(m0 + S * q.recall, 1) << "," << Num(20 + S * (1 - q.precision), 1) << " ";
        h << "\"/>";
      }
    h << "</svg>\n";
  }
  // Measures against the threshold, when the grid varies one.
  std::map<std::string, std::map<std::string, std::vector<std::pair<double, const MethodAggregate*>>>> series;  // group -> method
  std::string key;
  for (const ConfigAggregate& c : a.configs) {
    double t = 0;
    std::string k, rest;
    if (!ThresholdOf(c, &k, &t, &rest)) continue;
    key = k;
    for (const MethodAggregate& m : c.methods) series[rest][m.method].push_back({t, &m});
  }
  if (!series.empty()) {
    h << "<h2>Against " << Esc(key) << "</h2>\n";
    for (const auto& [group, by_method] : series)
      for (const char* measure : {"recall_at_100p", "pr_auc", "edge_precision"}) {
        const int W = 300, H = 220, m0 = 40;
        double lo = 1e9, hi = -1e9;
        for (const auto& [method, pts] : by_method)
          for (const auto& [t, m] : pts) lo = std::min(lo, t), hi = std::max(hi, t);
        if (hi <= lo) hi = lo + 1;
        auto X = [&](double t) { return m0 + (W - m0 - 10) * (t - lo) / (hi - lo); };
        auto Y = [&](double v) { return 20 + (H - 50) * (1 - v); };
        h << "<svg class=\"threshold\" data-measure=\"" << measure << "\" width=\"" << W << "\" height=\"" << H << "\"><text x=\"" << m0
          << "\" y=\"14\" font-size=\"11\">" << measure << " · " << Esc(Clip(group, 40)) << "</text>";
        for (const double t : {lo, hi})
          h << "<text x=\"" << Num(X(t), 1) << "\" y=\"" << H - 12 << "\" font-size=\"11\" text-anchor=\"middle\">" << Num(t, 2) << "</text>";
        for (const auto& [method, pts0] : by_method) {
          auto pts = pts0;
          std::sort(pts.begin(), pts.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
          h << "<polyline class=\"series\" data-method=\"" << Esc(method) << "\" fill=\"none\" stroke=\"" << colour(method)
            << "\" points=\"";
          for (const auto& [t, m] : pts) {
            const MeasureStats* s = Find(m->measures, measure);
            h << Num(X(t), 1) << "," << Num(Y(s && s->n ? s->mean : 0), 1) << " ";
          }
          h << "\"/>";
        }
        h << "</svg>\n";
      }
  }
  h << "</body></html>\n";
  return h.str();
}

void to_json(nlohmann::json& j, const MeasureStats& m) {
  j = nlohmann::json{{"name", m.name}, {"higher_is_better", m.higher_is_better}, {"n", m.n},
                     {"mean", m.mean}, {"std", m.stddev},                        {"worst", m.worst},
                     {"values", m.values}};
}

void to_json(nlohmann::json& j, const MethodAggregate& m) {
  j = nlohmann::json{{"method", m.method},
                     {"measures", m.measures},
                     {"kidnaps_onto_mapped", m.kidnaps_onto_mapped},
                     {"relocalized_in_time", m.relocalized_in_time}};
}

void to_json(nlohmann::json& j, const ConfigAggregate& c) {
  j = nlohmann::json{{"config", c.config}, {"scenario", c.scenario}, {"overrides", c.overrides},
                     {"tasks", c.tasks},   {"finished", c.finished}, {"seeds", c.seeds},
                     {"unfinished", c.unfinished}, {"run", c.run}, {"methods", c.methods}};
}

void to_json(nlohmann::json& j, const SweepAggregate& a) {
  j = nlohmann::json{{"options", {{"relocalize_within_steps", a.options.relocalize_within_steps}}},
                     {"tasks", a.tasks},
                     {"finished", a.finished},
                     {"configs", a.configs}};
}

}  // namespace testbed
