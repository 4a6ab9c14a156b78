#include "cmd_slam.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "common/errors.h"
#include "common/file.h"
#include "common/options.h"
#include "dataset_import.h"
#include "splintr/fingerprint.h"
#include "splintr/scene.h"
#include "splintr/slam/graphviz.h"
#include "splintr/slam/slam_config.h"
#include "splintr/slam/store.h"

namespace splintr::cli {
namespace {

namespace fs = std::filesystem;

// A step's images as the dataset names them, joined by one space (kept with each commit).
std::string Joined(const InputStep& step) {
  std::string out;
  for (const std::string& w : step.written) out += (out.empty() ? "" : " ") + w;
  return out;
}

// The import options: the config's `import:` section, then the command-line overrides.
ImportOptions LoadImportOptions(const YAML::Node& section, const std::string& file, const SlamArgs& args) {
  ImportOptions o;
  common::ApplyYaml(section, file, "import", [&o](common::OptionsVisitor& v) { o.Visit(v); });
  common::ThrowIfInvalid(o.Validate(), file, "import");
  YAML::Node flags(YAML::NodeType::Map);
  if (args.views_per_step) flags["views_per_step"] = *args.views_per_step;
  if (args.select) flags["select"] = *args.select;
  if (args.stride) flags["stride"] = *args.stride;
  if (args.min_distance_m) flags["min_distance_m"] = *args.min_distance_m;
  common::ApplyYaml(flags, "<arguments>", "import", [&o](common::OptionsVisitor& v) { o.Visit(v); });
  common::ThrowIfInvalid(o.Validate(), "<arguments>", "import");
  return o;
}

// The steps of whichever input the arguments name.
InputSequence ReadInput(const SlamArgs& args, const ImportOptions& o) {
  if (!args.tum_dir.empty()) return ReadTumSequence(args.tum_dir, o);
  if (!args.images_dir.empty()) return ReadImageFolder(args.images_dir, args.poses_path, o);
  return ReadStepsFile(args.steps_path);
}

// steps.jsonl: each step's timestamp and images, for `splintr score` (issue 19).
std::string StepsJsonl(const InputSequence& seq) {
  std::string out;
  for (size_t i = 0; i < seq.steps.size(); ++i) {
    const InputStep& s = seq.steps[i];
    nlohmann::ordered_json j;
    j["step"] = i;
    j["timestamp"] = s.timestamp ? nlohmann::ordered_json(*s.timestamp) : nlohmann::ordered_json(nullptr);
    // Absolute paths (the report shows them from the run folder); `written` as the dataset names them.
    nlohmann::ordered_json images = nlohmann::ordered_json::array(), hi = nlohmann::ordered_json::array();
    for (const std::string& p : s.images) images.push_back(fs::absolute(p).lexically_normal().string());
    for (const std::string& p : s.hi_images) hi.push_back(fs::absolute(p).lexically_normal().string());
    j["images"] = images;
    j["hi_images"] = hi;
    j["written"] = s.written;
    j["source"] = seq.source;
    out += j.dump() + "\n";
  }
  return out;
}

// The attachment under which each committed step keeps its steps-file line (as written).
constexpr const char* kStepLineKey = "steps_line";

// --resume: the steps the map holds must be the first lines of the steps file. Each step's
// line is attached to its commit; a map made before that is checked by its nodes' thumbnails
// (the first image of the step that created each node).
void CheckResumedSteps(slam::MapStore& store, const slam::SlamState& state, const std::vector<InputStep>& steps,
                       const std::string& steps_path) {
  const int held = state.belief.step + 1;
  if (held > static_cast<int>(steps.size())) {
    throw common::InputError(steps_path, "", std::to_string(steps.size()) + " steps",
                             "the map " + store.path() + " already holds " + std::to_string(held) + " steps");
  }
  auto differs = [&](int step, const std::string& mapped) {
    throw common::InputError(steps[step].where, "step " + std::to_string(step), Joined(steps[step]),
                             "differs from the step the map " + store.path() + " holds ('" + mapped + "')");
  };
  const auto lines = store.Attached(kStepLineKey);
  for (const auto& [step, written] : lines) {
    if (step < 0 || step >= held) continue;  // the store checked steps against its belief
    if (written != Joined(steps[step])) differs(step, written);
  }
  if (!lines.empty()) return;
  for (const slam::MapNode& n : state.map.nodes()) {
    const int step = n.fingerprint_steps.empty() ? n.created_step : n.fingerprint_steps.front();
    if (step >= 0 && step < held && !n.thumbnail.empty() && n.thumbnail != steps[step].images.front()) {
      differs(step, n.thumbnail);
    }
  }
}

// Counts for the one-screen summary, from every stored event.
nlohmann::json Summarize(const slam::SlamState& state, const std::vector<std::string>& events) {
  std::map<std::string, int> decisions;
  for (const std::string& line : events) decisions[nlohmann::json::parse(line)["decision"].get<std::string>()] += 1;
  std::map<std::string, int> edges;
  for (const slam::MapEdge& e : state.map.edges()) edges[slam::EdgeKindName(e.kind)] += 1;
  nlohmann::json s;
  s["steps"] = events.size();
  s["nodes"] = state.map.size();
  s["edges"] = state.map.edges().size();
  s["edges_by_kind"] = edges;
  s["loop_closures"] = edges.count("loop_closure") ? edges.at("loop_closure") : 0;
  s["self_loops"] = edges.count("self_loop") ? edges.at("self_loop") : 0;
  s["sll_episodes"] = decisions.count("sll_started") ? decisions.at("sll_started") : 0;
  s["decisions"] = decisions;
  s["current"] = state.belief.current;
  s["behaviour"] = slam::BehaviourName(state.belief.behaviour);
  return s;
}

}  // namespace

int RunSlam(const SlamArgs& args, const YAML::Node& root) {
  const std::string config_file = args.config_file.empty() ? "<arguments>" : args.config_file;
  // The `import:` section is the importer's (dataset_import.h), not SPLINTR's.
  YAML::Node slam_root = YAML::Clone(root);
  YAML::Node import_section;
  if (slam_root.IsMap() && slam_root["import"]) {
    import_section = slam_root["import"];
    slam_root.remove("import");
  }
  const slam::SlamConfig config = slam::SlamConfig::FromYaml(slam_root, config_file);
  const ImportOptions import = LoadImportOptions(import_section, config_file, args);
  const InputSequence input = ReadInput(args, import);
  const std::vector<InputStep>& steps = input.steps;
  const std::string input_path = input.path;

  // The output folder, the map, and the expanded configuration beside the results.
  std::error_code ec;
  fs::create_directories(args.out_dir, ec);
  if (ec) throw common::InputError(args.out_dir, "", "", "cannot create output directory: " + ec.message());
  if (args.localize && args.map_path.empty()) throw common::InputError("<arguments>", "--localize", "", "needs --map");
  if (args.localize && args.resume) throw common::InputError("<arguments>", "--resume", "", "cannot be used with --localize");
  const std::string map_path = args.map_path.empty() ? (fs::path(args.out_dir) / "map.db").string() : args.map_path;
  const auto mode = args.localize ? slam::MapStore::Mode::kReadOnly : slam::MapStore::Mode::kReadWrite;
  slam::MapStore store(map_path, mode, config.core, config.slam.store);
  slam::SlamState state = store.Load();
  if (args.resume) CheckResumedSteps(store, state, steps, input_path);
  slam::SlamOptions options = config.slam;
  if (args.localize) {
    // Localizing: the map stays as it is; the robot starts lost and searches the whole map.
    options.localize_only = true;
    state.belief.current = -1;
    state.belief.behaviour = slam::Behaviour::kLoopDetection;
    state.belief.candidates.clear();
    state.belief.accumulated.clear();
  } else {
    store.SetMeta("config", config.ToYaml());
  }
  common::WriteFileAtomic((fs::path(args.out_dir) / "config.yaml").string(), config.ToYaml());
  ImportOptions import_copy = import;
  common::WriteFileAtomic((fs::path(args.out_dir) / "import.yaml").string(),
                          "# splintr slam: how the input's frames became steps (dataset_import.h)\n"
                          "# input: " + input.source + " " + input.path + "\n# " + input.selection + "\n" +
                              common::DumpYaml([&import_copy](common::OptionsVisitor& v) { import_copy.Visit(v); }));
  common::WriteFileAtomic((fs::path(args.out_dir) / "steps.jsonl").string(), StepsJsonl(input));
  if (input.without_pose > 0) {
    std::fprintf(stderr, "splintr slam: %d step%s left out: no pose in %s within import.max_pose_gap_s\n",
                 input.without_pose, input.without_pose == 1 ? "" : "s", input.trajectory.c_str());
  }
  if (input.source != "steps") std::fprintf(stderr, "splintr slam: %s\n", input.selection.c_str());

  // Map every step (skipping those a resumed map holds), committing each.
  const slam::FingerprintSimilarity similarity(config.core);
  // slam.candidates index: the map's candidate index, its BoW vectors from the store.
  std::unique_ptr<slam::CandidateIndex> index;
  if (options.candidates == slam::Candidates::kIndex) {
    index = slam::BuildCandidateIndex(options, state.map, store.BowRecords(), map_path);
  }
  const size_t first = args.resume ? static_cast<size_t>(state.belief.step + 1) : 0;
  std::vector<std::string> localized;  // events when localizing (nothing is committed)
  const bool progress = ::isatty(2);
  const auto t0 = std::chrono::steady_clock::now();
  for (size_t i = first; i < steps.size(); ++i) {
    const Fingerprint fp = config.core.Extract(LoadScene(steps[i].images, steps[i].hi_images, config.core.images));
    const slam::Event e = slam::Step(options, similarity, &state, fp, steps[i].images.front(), index.get());
    if (args.localize) {
      nlohmann::json j;
      e.ToJson(&j);
      localized.push_back(j.dump());
    } else {
      // The input's fingerprint too, so `splintr score` can replay the run exactly.
      store.Commit(state, e, {{kStepLineKey, Joined(steps[i])}, {"fingerprint", EncodeFingerprint(fp)}},
                   index.get());
    }
    if (progress) {
      const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double per = dt / static_cast<double>(i - first + 1);
      std::fprintf(stderr, "\r[%zu/%zu] %-16s node %-4d %5.2f s/step, ETA %4.0f s ", i + 1, steps.size(),
                   slam::DecisionName(e.decision), e.node, per, per * static_cast<double>(steps.size() - i - 1));
    }
  }
  if (progress) std::fprintf(stderr, "\n");

  // Events, the map pictures and the summary.
  const std::vector<std::string> events = args.localize ? localized : store.EventLines();
  std::string jsonl;
  for (const std::string& l : events) jsonl += l + "\n";
  const fs::path out(args.out_dir);
  common::WriteFileAtomic((out / "events.jsonl").string(), jsonl);
  slam::WriteDot(state, (out / "map.dot").string());
  slam::RenderDot((out / "map.dot").string(), (out / "map.svg").string(), "svg");
  const nlohmann::json summary = Summarize(state, events);
  common::WriteFileAtomic((out / "summary.json").string(), summary.dump(2) + "\n");
  std::cout << "steps: " << summary["steps"] << "  nodes: " << summary["nodes"] << "  edges: " << summary["edges"]
            << " " << summary["edges_by_kind"].dump() << "\n"
            << "loop closures: " << summary["loop_closures"] << "  self-loops: " << summary["self_loops"]
            << "  SLL episodes: " << summary["sll_episodes"] << "\n"
            << "decisions: " << summary["decisions"].dump() << "\n"
            << "now at node " << summary["current"] << " (" << summary["behaviour"].get<std::string>() << ")\n"
            << "map: " << map_path << "\nwrote: " << (out / "map.svg").string() << ", events.jsonl, summary.json\n";
  return 0;
}

}  // namespace splintr::cli
