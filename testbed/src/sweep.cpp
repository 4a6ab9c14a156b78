// Sweep files, their expansion into tasks, the task list and what "finished" means.
#include "testbed/sweep.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <regex>
#include <set>

#include <nlohmann/json.hpp>

#include "common/errors.h"
#include "common/file.h"
#include "common/json.h"
#include "common/options.h"
#include "sim/world/build.h"
#include "sim/world/load.h"
#include "testbed/scenario.h"
#include "testbed/scorer.h"

namespace testbed {
namespace fs = std::filesystem;
namespace {

std::string Scalar(const YAML::Node& n) {
  return n.IsScalar() ? n.Scalar() : std::string("<") + (n.IsMap() ? "map" : n.IsSequence() ? "list" : "null") + ">";
}

// An integer of the sweep file, in [lo, hi].
int IntOf(const YAML::Node& n, const std::string& file, const std::string& key, long lo, long hi) {
  long v = 0;
  try {
    if (!n.IsScalar()) throw YAML::Exception(n.Mark(), "not a number");
    v = n.as<long>();
  } catch (const YAML::Exception&) {
    throw common::InputError(common::YamlWhere(file, n), key, Scalar(n), "must be an integer");
  }
  if (v < lo || v > hi) {
    throw common::InputError(common::YamlWhere(file, n), key, Scalar(n),
                             "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return static_cast<int>(v);
}

// The most seeds and tasks one sweep may hold: 10^5 each, ours (a sweep of a thousand runs
// is already days of machine time; a typo like {from: 0, to: 1000000000} is refused).
constexpr long kMaxSeeds = 100000;
constexpr size_t kMaxTasks = 100000;

// A task id's stem from a scenario file's stem: the characters a task id allows
// ([A-Za-z0-9_.+-], TaskFromJson), every other byte '_' ("my corridor" -> "my_corridor").
std::string IdStem(const std::string& stem) {
  std::string out;
  for (unsigned char c : stem) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
                    c == '.' || c == '+' || c == '-';  // not std::isalnum: that depends on the locale
    out += ok ? static_cast<char>(c) : '_';
  }
  return out.empty() ? "scenario" : out;
}

std::vector<int> SeedsOf(const YAML::Node& n, const std::string& file) {
  std::vector<int> seeds;
  if (n.IsSequence()) {
    if (n.size() == 0) throw common::InputError(common::YamlWhere(file, n), "seeds", "[]", "must list a seed");
    for (size_t i = 0; i < n.size(); ++i) {
      seeds.push_back(IntOf(n[i], file, "seeds[" + std::to_string(i) + "]", 0, 2147483647L));
    }
  } else if (n.IsMap()) {
    common::CheckYamlKeys(n, file, "seeds", {"from", "to"});
    if (!n["from"] || !n["to"]) {
      throw common::InputError(common::YamlWhere(file, n), n["from"] ? "seeds.to" : "seeds.from", "", "missing");
    }
    const int from = IntOf(n["from"], file, "seeds.from", 0, 2147483647L);
    const int to = IntOf(n["to"], file, "seeds.to", 0, 2147483647L);
    if (to < from) {
      throw common::InputError(common::YamlWhere(file, n["to"]), "seeds.to", Scalar(n["to"]),
                               "must be >= seeds.from (" + std::to_string(from) + ")");
    }
    if (static_cast<long>(to) - from + 1 > kMaxSeeds) {
      throw common::InputError(common::YamlWhere(file, n["to"]), "seeds.to", Scalar(n["to"]),
                               "more than " + std::to_string(kMaxSeeds) + " seeds");
    }
    for (long s = from; s <= to; ++s) seeds.push_back(static_cast<int>(s));
  } else {
    throw common::InputError(common::YamlWhere(file, n), "seeds", Scalar(n), "must be a list or {from, to}");
  }
  std::set<int> seen;
  for (size_t i = 0; i < seeds.size(); ++i) {
    if (!seen.insert(seeds[i]).second) {
      throw common::InputError(common::YamlWhere(file, n.IsSequence() ? n[i] : n), "seeds", std::to_string(seeds[i]),
                               "listed twice");
    }
  }
  return seeds;
}

// A YAML value as the one-line flow text `--set` parses back.
std::string FlowText(const YAML::Node& n) {
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

std::vector<GridAxis> GridOf(const YAML::Node& n, const std::string& file) {
  std::vector<GridAxis> grid;
  if (!n.IsMap()) throw common::InputError(common::YamlWhere(file, n), "grid", Scalar(n), "must be a mapping");
  static const std::regex kKey(R"([A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)*)");
  for (const auto& kv : n) {
    GridAxis axis;
    axis.key = kv.first.Scalar();
    axis.line = kv.first.Mark().line + 1;
    const std::string where = common::YamlWhere(file, kv.first);
    if (!std::regex_match(axis.key, kKey)) {
      throw common::InputError(where, "grid", axis.key, "not a dotted scenario key");
    }
    if (axis.key == "seed") throw common::InputError(where, "grid.seed", "", "seeds go in `seeds:`, not the grid");
    if (!kv.second.IsSequence() || kv.second.size() == 0) {
      throw common::InputError(common::YamlWhere(file, kv.second), "grid." + axis.key, Scalar(kv.second),
                               "must be a non-empty list of values");
    }
    std::set<std::string> seen;
    for (const YAML::Node& value : kv.second) {
      const std::string text = FlowText(value);
      if (!seen.insert(text).second) {
        throw common::InputError(common::YamlWhere(file, value), "grid." + axis.key, text, "listed twice");
      }
      axis.values.push_back(text);
    }
    grid.push_back(std::move(axis));
  }
  return grid;
}

std::string Hex(uint64_t v, int digits) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return std::string(buf).substr(16 - digits);
}

// "#SBATCH ..." lines, partitions and the like must stay one line of the job script.
bool OneLine(const std::string& s) { return s.find_first_of("\n\r") == std::string::npos; }

// One `generated:` entry (its scenario resolved beside the sweep file, not yet loaded).
GeneratedWorlds GeneratedOf(const YAML::Node& n, const std::string& file, const std::string& key) {
  if (!n.IsMap()) throw common::InputError(common::YamlWhere(file, n), key, Scalar(n), "must be a mapping");
  common::CheckYamlKeys(n, file, key, {"seeds", "styles", "world", "route", "scenario"});
  GeneratedWorlds g;
  for (const char* required : {"seeds", "scenario"}) {
    if (!n[required]) throw common::InputError(common::YamlWhere(file, n), key + "." + required, "", "missing");
  }
  g.seeds = SeedsOf(n["seeds"], file);
  if (n["styles"]) {
    const YAML::Node st = n["styles"];
    if (!st.IsSequence() || st.size() == 0) {
      throw common::InputError(common::YamlWhere(file, st), key + ".styles", Scalar(st), "must be a non-empty list");
    }
    g.styles.clear();
    const auto& names = sim::GenerateOptions::StyleNames();
    for (size_t i = 0; i < st.size(); ++i) {
      const std::string v = st[i].IsScalar() ? st[i].Scalar() : Scalar(st[i]);
      if (std::find(names.begin(), names.end(), v) == names.end()) {
        std::string list;
        for (const char* name : names) list += (list.empty() ? "" : ", ") + std::string(name);
        throw common::InputError(common::YamlWhere(file, st[i]), key + ".styles[" + std::to_string(i) + "]", v,
                                 "must be one of " + list);
      }
      g.styles.push_back(v);
    }
  }
  // The generators' own options, validated by them; seed, style and name are set per building.
  if (n["world"]) {
    common::CheckYamlKeys(n["world"], file, key + ".world", {"size", "repetitiveness", "spurs", "lobby"});
    common::LoadValidated(n["world"], file, key + ".world", [&g](common::OptionsVisitor& v) { g.world.Visit(v); },
                          [&g] { return g.world.Validate(); });
  }
  if (n["route"]) {
    common::CheckYamlKeys(n["route"], file, key + ".route", {"revisit_share", "kidnaps", "step_m"});
    common::LoadValidated(n["route"], file, key + ".route", [&g](common::OptionsVisitor& v) { g.route.Visit(v); },
                          [&g] { return g.route.Validate(); });
  }
  if (!n["scenario"].IsScalar()) {
    throw common::InputError(common::YamlWhere(file, n["scenario"]), key + ".scenario", Scalar(n["scenario"]),
                             "must be a file name");
  }
  g.scenario = n["scenario"].Scalar();
  g.scenario_path = common::ResolveBeside(file, g.scenario);
  g.text = FlowText(n);
  return g;
}

}  // namespace

std::string GeneratedWorlds::Name(size_t k) const { return "gen_" + Style(k) + "_" + std::to_string(seeds[k]); }

// ---------------------------------------------------------------------------------------
// Options

void LocalBackendOptions::Visit(common::OptionsVisitor& v) {
  v.Field("jobs", &jobs, "tasks run at a time, 0 = the machine's core count, [0, 1024]");
}

std::string LocalBackendOptions::Validate() const { return common::CheckRange("jobs", jobs, 0, 1024); }

void AggregateOptions::Visit(common::OptionsVisitor& v) {
  v.Field("relocalize_within_steps", &relocalize_within_steps,
          "a kidnap counts as relocalized in time when its first correct match comes at most this many steps "
          "after the landing step (0 = the landing step), [0, 1000]");
}

std::string AggregateOptions::Validate() const {
  return common::CheckRange("relocalize_within_steps", relocalize_within_steps, 0, 1000);
}

void SlurmBackendOptions::Visit(common::OptionsVisitor& v) {
  v.Field("partition", &partition, "#SBATCH --partition, \"\" = the cluster's default");
  v.Field("account", &account, "#SBATCH --account, \"\" = the user's default");
  v.Field("cpus_per_task", &cpus_per_task, "#SBATCH --cpus-per-task, [1, 1024]");
  v.Field("mem_per_cpu_mb", &mem_per_cpu_mb, "#SBATCH --mem-per-cpu, MB, [1, 10000000]");
  v.Field("time_limit", &time_limit, "#SBATCH --time: minutes, MM:SS, HH:MM:SS, D-HH, D-HH:MM or D-HH:MM:SS");
  v.Field("max_parallel", &max_parallel, "array tasks running at once (%P), 0 = no limit, [0, 100000]");
  v.Field("max_array_size", &max_array_size,
          "array tasks one submission may hold, the cluster's MaxArraySize (Slurm default 1001), [1, 4000001]");
  v.Field("retries", &retries, "resubmissions of tasks without a complete score.json, [0, 100]");
  v.Field("poll_interval_s", &poll_interval_s, "seconds between squeue polls, (0, 3600]");
  v.Field("extra_sbatch_lines", &extra_sbatch_lines, "more #SBATCH lines for the job script, as written");
  v.Field("setup_lines", &setup_lines, "shell lines run before each task (e.g. module load ...)");
}

std::string SlurmBackendOptions::Validate() const {
  static const std::regex kTime(R"(\d+|\d+:\d{1,2}|\d+:\d{1,2}:\d{1,2}|\d+-\d+|\d+-\d+:\d{1,2}|\d+-\d+:\d{1,2}:\d{1,2})");
  static const std::regex kName(R"([A-Za-z0-9_.+-]*)");
  if (!std::regex_match(partition, kName)) return "partition = " + partition + ": letters, digits, _ . + - only";
  if (!std::regex_match(account, kName)) return "account = " + account + ": letters, digits, _ . + - only";
  if (!std::regex_match(time_limit, kTime)) {
    return "time_limit = " + time_limit + ": must be minutes, MM:SS, HH:MM:SS, D-HH, D-HH:MM or D-HH:MM:SS";
  }
  for (size_t i = 0; i < extra_sbatch_lines.size(); ++i) {
    const std::string& l = extra_sbatch_lines[i];
    if (!OneLine(l) || l.rfind("#SBATCH ", 0) != 0) {
      return "extra_sbatch_lines[" + std::to_string(i) + "] = " + l + ": must be one line starting with '#SBATCH '";
    }
  }
  for (size_t i = 0; i < setup_lines.size(); ++i) {
    if (!OneLine(setup_lines[i])) return "setup_lines[" + std::to_string(i) + "] = " + setup_lines[i] + ": one line each";
  }
  return common::FirstError({common::CheckRange("cpus_per_task", cpus_per_task, 1, 1024),
                             common::CheckRange("mem_per_cpu_mb", mem_per_cpu_mb, 1, 1e7),
                             common::CheckRange("max_parallel", max_parallel, 0, 100000),
                             common::CheckRange("max_array_size", max_array_size, 1, 4000001),
                             common::CheckRange("retries", retries, 0, 100),
                             poll_interval_s > 0 ? common::CheckRange("poll_interval_s", poll_interval_s, 0, 3600)
                                                 : "poll_interval_s = " + std::to_string(poll_interval_s) +
                                                       ": must be in (0, 3600]"});
}

void SweepSpec::Visit(common::OptionsVisitor& v) {
  v.Field("scenarios", &scenarios, "scenario files, relative to the sweep file");
  v.Section("local", "the local backend", [this](common::OptionsVisitor& s) { local.Visit(s); });
  v.Section("slurm", "the Slurm backend", [this](common::OptionsVisitor& s) { slurm.Visit(s); });
  v.Section("aggregate", "how splintr-sim aggregate summarises the tasks",
            [this](common::OptionsVisitor& s) { aggregate.Visit(s); });
}

std::string SweepSpec::Validate() const {
  if (scenarios.empty() && generated.empty()) return "scenarios = []: must list a scenario (or generated: worlds)";
  return common::FirstError({common::Prefixed("local", local.Validate()), common::Prefixed("slurm", slurm.Validate()),
                             common::Prefixed("aggregate", aggregate.Validate())});
}

// ---------------------------------------------------------------------------------------
// Loading and expansion

SweepSpec LoadSweep(const std::string& path) {
  const YAML::Node root = common::ReadYamlMapping(path);
  SweepSpec s;
  s.source = path;
  common::YamlLines lines;
  common::ApplyYaml(root, path, "", [&s](common::OptionsVisitor& v) { s.Visit(v); }, {"seeds", "grid", "generated"},
                    &lines);
  if (const YAML::Node g = root["generated"]) {
    if (g.IsSequence()) {
      for (size_t i = 0; i < g.size(); ++i) s.generated.push_back(GeneratedOf(g[i], path, "generated[" + std::to_string(i) + "]"));
    } else {
      s.generated.push_back(GeneratedOf(g, path, "generated"));
    }
  }
  if (s.generated.empty()) common::RequireKeys(lines, path, "", {"scenarios"});
  common::ThrowIfInvalid(s.Validate(), path, "", &lines);
  s.seeds = root["seeds"] ? SeedsOf(root["seeds"], path) : std::vector<int>{1};
  if (root["grid"]) s.grid = GridOf(root["grid"], path);
  // Every scenario must exist and load; each grid value must be one the scenario accepts.
  const std::string where = path + ":" + std::to_string(lines.count("scenarios") ? lines.at("scenarios") : 0);
  for (size_t i = 0; i < s.scenarios.size(); ++i) {
    const std::string resolved = common::ResolveBeside(path, s.scenarios[i]);
    const std::string field = "scenarios[" + std::to_string(i) + "]";
    std::error_code ec;
    if (!fs::is_regular_file(resolved, ec)) throw common::InputError(where, field, s.scenarios[i], "no such file");
    for (size_t k = 0; k < s.scenario_paths.size(); ++k) {
      if (fs::equivalent(s.scenario_paths[k], resolved, ec)) {
        throw common::InputError(where, field, s.scenarios[i], "the same file as scenarios[" + std::to_string(k) + "]");
      }
    }
    s.scenario_paths.push_back(resolved);
    try {
      LoadScenario(resolved);
    } catch (const common::InputError& e) {
      throw common::InputError(where, field, s.scenarios[i], "does not load: " + std::string(e.what()));
    }
    for (const GridAxis& axis : s.grid) {
      for (const std::string& value : axis.values) {
        try {
          LoadScenario(resolved, {axis.key + "=" + value});
        } catch (const common::InputError& e) {
          throw common::InputError(path + ":" + std::to_string(axis.line), "grid." + axis.key, value,
                                   "refused by " + s.scenarios[i] + ": " + e.problem());
        }
      }
    }
  }
  for (size_t i = 0; i < s.generated.size(); ++i) {
    const GeneratedWorlds& g = s.generated[i];
    const std::string field = "generated" + (s.generated.size() > 1 ? "[" + std::to_string(i) + "]" : std::string()) +
                              ".scenario";
    std::error_code ec;
    if (!fs::is_regular_file(g.scenario_path, ec)) throw common::InputError(path, field, g.scenario, "no such file");
    try {
      LoadScenario(g.scenario_path);
    } catch (const common::InputError& e) {
      throw common::InputError(path, field, g.scenario, "does not load: " + std::string(e.what()));
    }
    for (const GridAxis& axis : s.grid) {
      for (const std::string& value : axis.values) {
        try {
          LoadScenario(g.scenario_path, {axis.key + "=" + value});
        } catch (const common::InputError& e) {
          throw common::InputError(path + ":" + std::to_string(axis.line), "grid." + axis.key, value,
                                   "refused by " + g.scenario + ": " + e.problem());
        }
      }
    }
  }
  return s;
}

std::string HashHex(const std::string& text) {
  uint64_t h = 1469598103934665603ULL;  // FNV-1a 64 (Fowler, Noll, Vo)
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  // SplitMix64's finaliser (Steele et al. 2014), so texts differing in their last byte give
  // ids that differ in every digit.
  h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9ULL;
  h = (h ^ (h >> 27)) * 0x94d049bb133111ebULL;
  h ^= h >> 31;
  return Hex(h, 16);
}

std::vector<SweepTask> ExpandSweep(const SweepSpec& spec, const std::string& dir) {
  // Tasks per grid combination: every scenario x seed, and every generated building.
  size_t runs_per_combo = spec.seeds.size() * spec.scenarios.size();
  for (const GeneratedWorlds& g : spec.generated) runs_per_combo += g.seeds.size();
  // The grid's combinations, the first axis slowest.
  std::vector<std::vector<std::string>> combos{{}};
  for (const GridAxis& axis : spec.grid) {
    std::vector<std::vector<std::string>> next;
    for (const auto& c : combos) {
      for (const std::string& v : axis.values) {
        next.push_back(c);
        next.back().push_back(axis.key + "=" + v);
      }
    }
    combos = std::move(next);
    if (combos.size() * std::max<size_t>(runs_per_combo, 1) > kMaxTasks) {
      throw common::InputError(spec.source, "grid", "", "more than " + std::to_string(kMaxTasks) + " tasks");
    }
  }
  std::vector<SweepTask> tasks;
  std::set<std::string> ids;
  for (size_t i = 0; i < spec.scenarios.size(); ++i) {
    const std::string path = i < spec.scenario_paths.size() ? spec.scenario_paths[i]
                                                            : common::ResolveBeside(spec.source, spec.scenarios[i]);
    // The scenario's content is part of its configuration: an edited scenario runs afresh.
    const std::string content = HashHex(common::ReadFile(path));
    const std::string stem = IdStem(fs::path(path).stem().string());
    for (const auto& overrides : combos) {
      std::string key = "scenario=" + spec.scenarios[i] + "\ncontent=" + content + "\n";
      for (const std::string& o : overrides) key += "set=" + o + "\n";
      const std::string config = HashHex(key);
      for (int seed : spec.seeds) {
        SweepTask t;
        t.scenario = path;
        t.scenario_entry = spec.scenarios[i];
        t.seed = seed;
        t.overrides = overrides;
        t.config = config;
        t.id = stem + "-s" + std::to_string(seed) + "-" + HashHex(config + "\nseed=" + std::to_string(seed)).substr(0, 8);
        if (!ids.insert(t.id).second) {
          throw common::InputError(spec.source, "scenarios", spec.scenarios[i], "gives the same task twice (listed twice?)");
        }
        tasks.push_back(std::move(t));
      }
    }
  }
  // Generated buildings: one configuration per entry and grid combination, a task per building.
  // A building's directory is named by style and seed (DIR/worlds/NAME): two entries cannot
  // share one, or one entry's tasks would run on the other's building.
  std::map<std::string, std::string> building_entry;
  for (size_t i = 0; i < spec.generated.size(); ++i) {
    const GeneratedWorlds& g = spec.generated[i];
    if (dir.empty()) throw common::InputError(spec.source, "generated", "", "needs the sweep's directory");
    const std::string entry = "generated" + (spec.generated.size() > 1 ? "[" + std::to_string(i) + "]" : std::string());
    for (size_t k = 0; k < g.seeds.size(); ++k) {
      const auto [it, fresh] = building_entry.emplace(g.Name(k), entry);
      if (!fresh) {
        throw common::InputError(spec.source, entry + ".seeds", g.Name(k),
                                 "is also a building of " + it->second + " (same style and seed): give the entries "
                                 "different seeds");
      }
    }
    const std::string content = HashHex(common::ReadFile(g.scenario_path));
    for (const auto& overrides : combos) {
      std::string key = entry + "=" + g.text + "\nscenario=" + g.scenario + "\ncontent=" + content + "\n";
      for (const std::string& o : overrides) key += "set=" + o + "\n";
      const std::string config = HashHex(key);
      for (size_t k = 0; k < g.seeds.size(); ++k) {
        SweepTask t;
        t.scenario = GeneratedScenarioPath(dir, g.Name(k));
        t.scenario_entry = entry + " (" + g.scenario + ")";
        t.seed = g.seeds[k];
        t.overrides = overrides;
        t.config = config;
        t.id = g.Name(k) + "-" + HashHex(config + "\nseed=" + std::to_string(t.seed)).substr(0, 8);
        if (!ids.insert(t.id).second) {
          throw common::InputError(spec.source, entry, g.Name(k), "gives the same task twice (a building listed twice?)");
        }
        tasks.push_back(std::move(t));
      }
    }
  }
  if (tasks.size() > kMaxTasks) {
    throw common::InputError(spec.source, "generated", "", "more than " + std::to_string(kMaxTasks) + " tasks");
  }
  return tasks;
}

std::string GeneratedScenarioPath(const std::string& dir, const std::string& name) {
  return (fs::path(dir) / "worlds" / name / "scenario.yaml").string();
}

int GenerateSweepWorlds(const SweepSpec& spec, const std::string& dir, const std::function<void(const std::string&)>& log) {
  int made = 0;
  for (const GeneratedWorlds& g : spec.generated) {
    const YAML::Node scenario = common::ReadYamlMapping(g.scenario_path);
    const std::string scenario_text = common::ReadFile(g.scenario_path);
    for (size_t k = 0; k < g.seeds.size(); ++k) {
      const std::string name = g.Name(k);
      sim::GenerateOptions wo = g.world;
      wo.seed = g.seeds[k];
      wo.name = name;
      const auto& styles = sim::GenerateOptions::StyleNames();
      wo.style = static_cast<sim::GenerateOptions::Style>(
          std::find(styles.begin(), styles.end(), g.Style(k)) - styles.begin());
      const std::string plan = sim::GeneratePlanYaml(wo);
      const fs::path final_dir = fs::path(dir) / "worlds" / name;
      // What the building's files are made from: the entry (world and route options), the
      // entry's scenario file and the plan. An earlier invocation's building is kept only when
      // all three are the same (an edited route option or scenario makes it again).
      const std::string source = "# what this building was made from (splintr-sim sweep)\nentry: " +
                                 HashHex(g.text) + "\nscenario: " + HashHex(scenario_text) +
                                 "\nplan: " + HashHex(plan) + "\n";
      std::error_code ec;
      if (fs::is_regular_file(final_dir / "scenario.yaml", ec) && fs::is_regular_file(final_dir / "source.txt", ec) &&
          common::ReadFile((final_dir / "source.txt").string()) == source) {
        continue;  // made by an earlier invocation
      }
      const fs::path tmp = fs::path(dir) / "worlds" / ("." + name + ".tmp");
      fs::remove_all(tmp, ec);
      fs::create_directories(tmp, ec);
      if (ec) throw common::InputError(tmp.string(), "", "", "cannot create: " + ec.message());
      common::WriteFileAtomic((tmp / "plan.yaml").string(), plan);
      sim::WriteWorld(sim::BuildWorldFromPlan((tmp / "plan.yaml").string()), tmp.string());
      // The route over the world as written (the form every run loads).
      sim::RouteGenerateOptions ro = g.route;
      ro.seed = g.seeds[k];
      const sim::World world = sim::LoadWorld(tmp.string());
      common::WriteFileAtomic((tmp / "route.yaml").string(), sim::RouteYaml(sim::GenerateRoute(world, ro)));
      // The scenario: the entry's, on this building.
      YAML::Node s = YAML::Clone(scenario);
      s["name"] = name;
      s["world"] = final_dir.string();
      s["route"] = "route.yaml";
      YAML::Emitter e;
      e << s;
      common::WriteFileAtomic((tmp / "scenario.yaml").string(),
                              "# " + name + ": " + g.scenario + " on a generated building (splintr-sim sweep, issue 16)\n" +
                                  e.c_str() + "\n");
      common::WriteFileAtomic((tmp / "source.txt").string(), source);  // last: the building is whole
      fs::remove_all(final_dir, ec);
      fs::rename(tmp, final_dir, ec);
      if (ec) throw common::InputError(final_dir.string(), "", "", "cannot rename the generated building: " + ec.message());
      ++made;
      if (log) log("generated " + name + " (" + final_dir.string() + ")");
    }
  }
  return made;
}

// ---------------------------------------------------------------------------------------
// The task list

nlohmann::json TaskToJson(const SweepTask& t) {
  return nlohmann::json{{"id", t.id},         {"scenario", t.scenario}, {"scenario_entry", t.scenario_entry},
                        {"seed", t.seed},     {"overrides", t.overrides}, {"config", t.config}};
}

SweepTask TaskFromJson(const nlohmann::json& j, const std::string& file, int line) {
  const std::string where = "line " + std::to_string(line) + ": ";
  SweepTask t;
  try {
    t.id = j.at("id").get<std::string>();
    t.scenario = j.at("scenario").get<std::string>();
    t.scenario_entry = j.at("scenario_entry").get<std::string>();
    t.seed = j.at("seed").get<int>();
    t.overrides = j.at("overrides").get<std::vector<std::string>>();
    t.config = j.at("config").get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    throw common::InputError(file + ":" + std::to_string(line), "", "", std::string("not a sweep task: ") + e.what());
  }
  static const std::regex kId(R"([A-Za-z0-9_.+-]+)");
  if (!std::regex_match(t.id, kId) || t.id == "." || t.id == "..") {
    throw common::InputError(file + ":" + std::to_string(line), "id", t.id, "not a task id");
  }
  (void)where;
  return t;
}

void WriteTasks(const std::string& dir, const std::vector<SweepTask>& tasks) {
  std::vector<nlohmann::json> lines;
  for (const SweepTask& t : tasks) lines.push_back(TaskToJson(t));
  common::WriteJsonLines((fs::path(dir) / "tasks.jsonl").string(), lines);
}

std::vector<SweepTask> ReadTasks(const std::string& dir) {
  const std::string file = (fs::path(dir) / "tasks.jsonl").string();
  std::vector<SweepTask> tasks;
  int line = 0;
  for (const nlohmann::json& j : common::ReadJsonLines(file, true)) tasks.push_back(TaskFromJson(j, file, ++line));
  return tasks;
}

std::string TaskDir(const std::string& dir, const SweepTask& t) { return (fs::path(dir) / "tasks" / t.id).string(); }
std::string TaskScorePath(const std::string& dir, const SweepTask& t) { return TaskDir(dir, t) + "/score.json"; }
std::string TaskLogPath(const std::string& dir, const SweepTask& t) { return TaskDir(dir, t) + "/log.txt"; }
std::string TaskStatusPath(const std::string& dir, const SweepTask& t) { return TaskDir(dir, t) + "/exit_status"; }

void WriteTaskStatus(const std::string& dir, const SweepTask& t, int exit_code) {
  common::WriteFileAtomic(TaskStatusPath(dir, t), std::to_string(exit_code) + "\n");
}

bool TaskFinished(const std::string& dir, const SweepTask& t) {
  std::error_code ec;
  const std::string status = TaskStatusPath(dir, t);
  if (!fs::is_regular_file(status, ec)) return false;
  try {
    const std::string code = common::ReadFile(status);
    if (code != "0\n" && code != "1\n") return false;
  } catch (const std::exception&) {
    return false;
  }
  const std::string path = TaskScorePath(dir, t);
  if (!fs::is_regular_file(path, ec)) return false;
  try {
    common::ReadJsonFile(path).get<Score>();
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

std::vector<SweepTask> PendingTasks(const std::string& dir, const std::vector<SweepTask>& tasks) {
  std::vector<SweepTask> out;
  for (const SweepTask& t : tasks) {
    if (!TaskFinished(dir, t)) out.push_back(t);
  }
  return out;
}

std::vector<std::string> TaskCommand(const std::string& binary, const std::string& dir, const SweepTask& t) {
  std::vector<std::string> argv{binary, "run", t.scenario, "--out", TaskDir(dir, t), "--set",
                                "seed=" + std::to_string(t.seed)};
  for (const std::string& o : t.overrides) {
    argv.push_back("--set");
    argv.push_back(o);
  }
  argv.push_back("--quiet");
  argv.push_back("--no-frames");
  return argv;
}

}  // namespace testbed
