// `splintr-sim pairs RUN_DIR... --out PAIRS.csv [--profile NAME]`: the labelled same- and
// different-place pairs of runs, each ridge's similarity under a profile, for
// `splintr fit-weights` (testbed/fidelity.h WritePairs). Runs of training worlds only.
#include <cstdio>
#include <memory>

#include "commands.h"
#include "testbed/fidelity.h"

void AddPairsCommand(CLI::App& app) {
  struct Args {
    std::vector<std::string> runs;
    std::string out, profile = "thesis";
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "pairs", "Write the labelled same/different-place pairs of runs (each ridge's similarity) for splintr fit-weights");
  cmd->add_option("runs", args->runs, "run directories of splintr-sim run (training worlds, not the scored ones)")
      ->required();
  cmd->add_option("--out", args->out, "the PAIRS CSV file to write")->required();
  cmd->add_option("--profile", args->profile, "compare under this profile: thesis, a name in assets/profiles/ or a YAML path")
      ->capture_default_str();
  cmd->callback([args] {
    const testbed::PairsSummary s = testbed::WritePairs(args->runs, args->profile, args->out);
    std::printf("%s: %d same-place and %d different-place pairs from %d runs (profile %s)\n", args->out.c_str(), s.same,
                s.different, s.runs, args->profile.c_str());
  });
}
