// `splintr slam`: SPLINTR's topological SLAM on any image sequence.
#pragma once

#include <optional>
#include <string>

namespace YAML { class Node; }

namespace splintr::cli {

struct SlamArgs {
  std::string steps_path;   // one step per line: that step's image paths, fused left to right
  std::string tum_dir;      // or a TUM RGB-D sequence directory (dataset_import.h)
  std::string images_dir;   // or a folder of images
  std::string poses_path;   // with images_dir: a TUM-format trajectory ("" = none)
  // Command-line overrides of the config's `import:` section (ImportOptions).
  std::optional<int> views_per_step, stride;
  std::optional<std::string> select;
  std::optional<double> min_distance_m;
  std::string out_dir;      // map.db, map.dot, map.svg, events.jsonl, config.yaml, import.yaml,
                            // steps.jsonl, summary.json
  std::string map_path;     // default OUT/map.db; an existing map is continued
  bool resume = false;      // skip the steps the map already holds
  bool localize = false;    // open --map read-only and only localize in it (no map changes)
  std::string config_file;  // for messages
};

// Runs the whole job; returns the exit code. Throws common::InputError on bad input.
int RunSlam(const SlamArgs& args, const YAML::Node& config_root);

}  // namespace splintr::cli
