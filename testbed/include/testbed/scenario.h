// A scenario is data (thesis §5.2.6 run set-up as a struct with a seed): the world, the
// robot's route, the capture settings and the SPLINTR options. A run saves it fully
// expanded beside its results, so it can be replayed after defaults change.
//
// First slice of issue 6: scripted routes only; explore mode, scenario events (light,
// doors, props), expectations and baselines are still to come.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "splintr/options.h"
#include "splintr/slam/slam_config.h"

namespace testbed {

struct ScoreOptions {
  double tolerance_m = 1.5;  // a match is correct when the input step's pose and the matched
                             // node's creation pose are this close (ground truth), m, (0, 20]
  int exclude_recent_steps = 5;  // the threshold sweep leaves out nodes created in the last
                                 // this many steps (temporal neighbours), [0, 1000]; ours
  void Visit(splintr::OptionsVisitor& v);
  std::string Validate() const;
};

struct Scenario {
  std::string name;                          // defaults to the file's stem
  int seed = 1;                              // every random draw of the run, >= 0
  std::string world = "boyd_floor1";         // assets/hallways/NAME, or a world directory
  std::string route;                         // route YAML (see sim/robot_create/route.h);
                                             // relative paths are relative to the scenario
  int max_stops = 0;                         // stop after this many capture stops, 0 = all
  std::vector<std::string> views = {"left", "right"};  // fused left to right (thesis §4.2.1)
  bool high_resolution = true;               // pass the 1600x1200 companions (text ridge)
  ScoreOptions score;
  splintr::slam::SlamConfig splintr{splintr::Config::Defaults(), {}};
  std::string source;                        // the file it came from (not saved)

  // Scalar members (not the splintr section) for YAML.
  void Visit(splintr::OptionsVisitor& v);
  std::string Validate() const;
  // Fully expanded YAML (the splintr section included).
  std::string ToYaml() const;
};

// Loads a scenario; unknown keys, wrong types and out-of-range values throw
// splintr::InputError naming the file, line and key.
Scenario LoadScenario(const std::string& path);

}  // namespace testbed
