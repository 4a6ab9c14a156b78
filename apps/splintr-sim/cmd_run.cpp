// `splintr-sim run SCENARIO --out DIR`: simulate, render and fingerprint each step, step the
// SLAM engine, and score the map against the world's ground truth.
#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "commands.h"
#include "testbed/runner.h"

void AddRunCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "run a scenario: simulator -> SPLINTR -> map -> score");
  auto scenario = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto no_frames = std::make_shared<bool>(false);
  cmd->add_option("scenario", *scenario, "scenario YAML (scenarios/*.yaml)")->required();
  cmd->add_option("--out", *out, "output directory")->required();
  cmd->add_flag("--no-frames", *no_frames, "do not write each step's views into OUT/frames/");
  cmd->callback([scenario, out, no_frames] {
    const testbed::Scenario s = testbed::LoadScenario(*scenario);
    testbed::RunOptions o;
    o.out_dir = *out;
    o.frames = !*no_frames;
    o.progress = ::isatty(2);
    const testbed::RunResult r = testbed::RunScenario(s, o);
    std::cout << "scenario " << s.name << " (seed " << s.seed << ", world " << s.world << ")\n" << r.score.Summary();
    std::cout << "seconds per step:";
    for (const testbed::StageTiming& t : r.timing) std::printf(" %s %.3f", t.stage.c_str(), t.seconds_per_step);
    std::cout << "\nresults in " << *out << " (score.json, timing.json, map.svg, events.jsonl)\n";
  });
}
