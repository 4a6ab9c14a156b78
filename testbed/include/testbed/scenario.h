// A scenario is data (thesis §5.2.6 run set-up as a struct with a seed), composed of the
// components' own configurations:
//   sim:      the simulated robot, exactly the schema of `splintr-sim drive --config`
//             (sim::RobotConfig: robot, odometry, motion, capture, webcam, depth, renderer);
//   splintr:  the core's and the SLAM engine's options (`splintr config --dump`);
// plus what only a run has: the world, the start and the route or an exploration budget, the
// views SPLINTR sees, events at given steps (kidnap, light level, doors, props), the
// expectations the run must meet and the baselines to run beside it. A run saves it fully
// expanded beside its results, so it can be replayed after defaults change.
//
// Steps are SPLINTR input steps, 0-based; one capture stop is one step. An event "at step k"
// happens before the robot reaches stop k (a kidnap puts stop k at the kidnap pose; a light,
// door or prop change is seen from stop k on).
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "common/options.h"
#include "sim/config/robot_config.h"
#include "sim/robot_create/explore.h"
#include "sim/world/world.h"
#include "splintr/slam/slam_config.h"
#include "testbed/score_options.h"  // ScoreOptions, Expectations (sim-free)

namespace testbed {

// Exploration instead of a route (thesis §5.2.6: "move toward depth ... using depth
// information from the Kinect"); on when steps > 0.
struct ExploreSettings {
  int steps = 0;              // capture stops to make (the step budget), 0 = follow the route,
                              // [0, 100000]
  double step_m = 1.0;        // odometry distance between stops, m, (0.05, 20] (thesis ≈ 1 m)
  double timeout_s = 60.0;    // simulated seconds allowed per step, (0, 3600]
  sim::ExploreOptions controller;  // the depth-seeking controller (sim/robot_create/explore.h)
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

struct Pose2D {
  double x = 0, y = 0, yaw = 0;  // X_WR: metres, radians, world frame W (REP-103)
};

// What an event does, one type per kind.
struct KidnapEvent {
  Pose2D pose;                // the robot's new pose X_WR; odometry is not told
};
struct LightEvent {
  double level = 1.0;         // the new light level, [0, 4]
};
struct DoorEvent {
  std::string door;           // sim::Door::id, e.g. "door 1101"
  sim::DoorState state = sim::DoorState::kClosed;  // collision changes too
};
struct PropRemoveEvent {
  std::string prop;           // sim::Prop::name
};
struct PropMoveEvent {
  std::string prop;           // sim::Prop::name
  Pose2D pose;                // the prop's new centre (x, y; z kept) and facing yaw (outward
                              // normal)
};
using EventAction = std::variant<KidnapEvent, LightEvent, DoorEvent, PropRemoveEvent, PropMoveEvent>;

struct ScenarioEvent {
  int step = 0;               // happens before stop `step`
  EventAction action;
  int line = 0;               // 1-based line in the scenario file
};

struct Scenario {
  std::string name;                          // defaults to the file's stem
  int seed = 1;                              // every random draw of the run, >= 0
  std::string world = "boyd_floor1";         // assets/hallways/NAME, or a world directory
  std::string route;                         // route YAML (see sim/robot_create/route.h);
                                             // relative paths are relative to the scenario
  std::optional<Pose2D> start;               // overrides the route's start; explore: required
  ExploreSettings explore;
  int max_stops = 0;                         // stop after this many capture stops, 0 = all
  std::vector<std::string> views = {"left", "right"};  // fused left to right (thesis §4.2.1)
  bool frames = true;                        // write each step's views into frames/
  bool export_frames = false;                // with frames: also each view's 1600x1200 companion
                                             // (frames/step_NNN_VIEW_hi.png, when webcam
                                             // color.high_res) and depth image
                                             // (step_NNN_VIEW_depth.png, CV_16UC1 mm, the depth
                                             // camera's own image), for `splintr-sim export`
  double light_level = 1.0;                  // light level at the start, [0, 4] (1 = as built)
  sim::RobotConfig sim;                      // the robot, its odometry, motion, capture
                                             // routine, webcam, depth camera and renderer; the
                                             // webcam's color.high_res also gives the ridges the
                                             // 1600x1200 companions (text ridge)
  ScoreOptions score;
  // The SPLINTR profiles that map the run's fingerprints: "thesis" (the `splintr` section as it
  // is; first, its map is the run's main one) and others, each an overlay on it from
  // assets/profiles/NAME.yaml (or a YAML path, relative to the scenario) that must change
  // comparison options only (every profile compares the same fingerprints).
  std::vector<std::string> profiles = {"thesis", "verified"};  // issue 13: every scenario maps both
  std::vector<std::string> profile_files;    // each profile's overlay file ("" for thesis); filled
                                             // by LoadScenario, not saved
  std::vector<Expectations> expect;          // a failed one makes the run exit 1; YAML: one
                                             // mapping (the thesis profile's) or a list, each
                                             // naming its profile
  std::vector<Expectations> goals;           // the same; reported against, never fail the run
  std::vector<std::string> baselines;        // keypoint_only, keypoint_count, colour_only
  std::vector<ScenarioEvent> events;         // by step
  splintr::slam::SlamConfig splintr{splintr::Config::Defaults(), {}};
  std::string source;                        // the file it came from (not saved)

  // Scalar members and sections (not start, events or splintr) for YAML.
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
  // Fully expanded YAML (start, events and the splintr section included).
  std::string ToYaml() const;
};

// The baselines a scenario may ask for (issue 6), each run through the same runner and
// scorer on the same steps.
const std::vector<std::string>& BaselineNames();

// The overlay file of profile `name` ("" for "thesis"): `name` itself when it names a YAML
// file (relative to `scenario_dir`), else <SPLINTR_SOURCE_DIR>/assets/profiles/NAME.yaml.
// Throws common::InputError naming `where` when there is no such profile.
std::string ProfileFile(const std::string& name, const std::string& scenario_dir, const std::string& where);

// The short name of a profile entry: the entry, or the file stem of a YAML path
// ("profiles/loose.yaml" -> "loose"); a run writes profile NAME into profiles/NAME/.
std::string ProfileLabel(const std::string& entry);

// The SPLINTR configuration of profile `index` of the scenario: its `splintr` section with the
// profile's overlay applied (mappings merged key by key, the overlay's values win). An overlay
// may name another profile as its `base:` (a name in assets/profiles/ or a path relative to
// it), whose overlay is applied first: `{base: verified, slam: {closure_consistency_steps: 0}}`
// is the verified profile without temporal consistency.
splintr::slam::SlamConfig ProfileConfig(const Scenario& scenario, size_t index);

// Loads a scenario; unknown keys, wrong types and out-of-range values throw
// common::InputError naming the file, line and key. `sets` are "dotted.key=value"
// overrides applied to the YAML before it is read (value parsed as YAML; `splintr.` keys
// reach the core's options, `sim.` keys the robot's).
Scenario LoadScenario(const std::string& path, const std::vector<std::string>& sets = {});

}  // namespace testbed
