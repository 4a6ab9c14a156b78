// `splintr-sim cascade-data --world W --object NAME --positives N --negatives M --out DIR
// [--seed S] [--window WxH] [--config datagen.yaml] [--eval --frames N]`: synthetic cascade
// training data (pos/, info.dat, neg/, bg.txt, pos.vec, manifest.json) or, with --eval, a
// held-out evaluation set (frames/, info.dat, ignore.dat, manifest.json). See
// testbed/datagen/include/testbed/datagen/cascade_data.h for the formats and every option.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <set>

#include "commands.h"
#include "testbed/datagen/cascade_data.h"
#include "sim/world/load.h"
#include "common/errors.h"
#include "common/lock.h"
#include "common/options.h"

namespace fs = std::filesystem;

void AddCascadeDataCommand(CLI::App& app) {
  struct Args {
    std::string world, object, out, config, window;
    int positives = 0, negatives = 0, frames = 0, seed = 0;
    bool eval = false, dump = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("cascade-data", "Render synthetic training data (or, with --eval, an evaluation set) for an object cascade");
  auto* world = cmd->add_option("--world", args->world, "world name (assets/hallways/NAME) or directory");
  auto* object = cmd->add_option("--object", args->object, "prop name (e.g. \"IAI logo\") or prop kind (e.g. exit_sign)");
  auto* pos = cmd->add_option("--positives", args->positives, "positive samples, [1, 100000]");
  auto* neg = cmd->add_option("--negatives", args->negatives, "negative frames, [0, 100000]");
  cmd->add_option("--out", args->out, "output directory");
  auto* seed = cmd->add_option("--seed", args->seed, "seed of every random draw, >= 0 (same seed -> same files)");
  auto* window = cmd->add_option("--window", args->window, "window (.vec sample) size WxH, px (default 24x24)");
  cmd->add_option("--config", args->config, "datagen options YAML (keys as in --dump-config)");
  auto* eval = cmd->add_flag("--eval", args->eval, "evaluation set: --frames frames listing every instance (info.dat, ignore.dat)");
  auto* frames = cmd->add_option("--frames", args->frames, "evaluation frames, [1, 100000] (with --eval)");
  cmd->add_flag("--dump-config", args->dump, "print the fully expanded options as YAML and exit");
  pos->excludes(eval), neg->excludes(eval), frames->needs(eval);
  cmd->callback([=] {
    // Options: defaults, then the YAML file, then the flags given.
    testbed::datagen::DatagenOptions o;
    if (!args->config.empty()) {
      common::YamlLines lines;
      testbed::datagen::ApplyDatagenYaml(args->config, &o, &lines);
      testbed::datagen::DatagenOptions check = o;  // world and object may still come from flags
      if (check.world.empty()) check.world = "-";
      if (check.object.empty()) check.object = "-";
      common::ThrowIfInvalid(check.Validate(), args->config, "", &lines);
    }
    if (*world) o.world = args->world;
    if (*object) o.object = args->object;
    if (*pos) o.positives = args->positives;
    if (*neg) o.negatives = args->negatives;
    if (*seed) o.seed = args->seed;
    if (*eval) o.eval = true;
    if (*frames) o.frames = args->frames;
    if (*window) testbed::datagen::ParseWindow(args->window, &o.window_width, &o.window_height);
    if (args->dump) {
      std::fputs(testbed::datagen::DatagenYaml(o).c_str(), stdout);
      return;
    }
    if (o.world.empty()) throw common::InputError("<argument>", "--world", "", "a world is required");
    if (o.object.empty()) throw common::InputError("<argument>", "--object", "", "an object (prop name or kind) is required");
    common::CheckOutputDir(args->out, "--out");
    common::ThrowIfInvalid(o.Validate(), "<argument>", "");
    // A bare world name must exist under assets/hallways/.
    const fs::path hallways = fs::path(SPLINTR_SOURCE_DIR) / "assets" / "hallways";
    if (!fs::exists(o.world) && !fs::exists(hallways / o.world)) {
      std::set<std::string> names;
      std::error_code ec;
      for (const auto& e : fs::directory_iterator(hallways, ec)) names.insert(e.path().filename().string());
      std::string list;
      for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
      throw common::InputError("<argument>", "--world", o.world, "no such world or directory; worlds: " + list);
    }
    const sim::World w = sim::LoadWorld(o.world);
    const common::OutputDirLock lock(args->out, "--out");  // OUT is this run's while it writes
    const testbed::datagen::DatagenReport r = testbed::datagen::GenerateCascadeData(w, o, args->out);
    std::printf("cascade-data %s / %s -> %s: %s\n", w.name.c_str(), o.object.c_str(), args->out.c_str(), r.Summary().c_str());
  });
}
