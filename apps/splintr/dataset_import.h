// The image sequences `splintr slam` maps (issue 19), each turned into a list of steps (one
// scene per step, its views fused left to right):
// - a steps file: one line per step, that step's image paths (as before);
// - a TUM RGB-D sequence directory (rgb.txt; optional rgb_hi.txt with the high-resolution
//   companions, as `splintr-sim export` writes them; optional groundtruth.txt);
// - a folder of images (sorted by timestamp: the file name's stem when every stem is a number,
//   as TUM names its frames, else the name) with an optional trajectory file in TUM format.
// Capture stops are picked the way the robot's one-metre routine would (thesis §5.2.6): by
// the distance travelled along the trajectory where there is one, by frame stride otherwise.
// Bad or inconsistent datasets are common::InputError naming the file (and line), the field
// and the value.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/options.h"

namespace splintr::cli {

enum class Select { kAuto, kDistance, kStride, kAll };

struct ImportOptions {
  int views_per_step = 1;         // consecutive frames fused into one step, left to right, [1, 8];
                                  // 1 for a robot's single camera; a `splintr-sim export` of a
                                  // run: its views per step (truth.json "views_per_step")
  Select select = Select::kAuto;  // which steps to map: auto (distance with a trajectory, else
                                  // stride) | distance | stride | all
  double min_distance_m = 1.0;    // distance: a step once the camera has moved this far from
                                  // the last step's position, m, (0, 100]; thesis §5.2.6's
                                  // capture stop every metre
  int stride = 30;                // stride: every this many steps, [1, 100000]; 30 = one a
                                  // second at the 30 Hz of the TUM RGB-D benchmark's camera
  double max_pose_gap_s = 0.5;    // a frame's position is interpolated between trajectory
                                  // poses at most this far apart (a longer gap is a tracking
                                  // dropout: the frame has no pose), s, (0, 60]; the same
                                  // default as `splintr score`'s trajectory.max_gap_s (ours:
                                  // TUM's ground truth runs at 100 Hz)
  bool companions = true;         // use rgb_hi.txt's high-resolution companions when present
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

struct InputStep {
  std::vector<std::string> images;     // resolved paths, one per view
  std::vector<std::string> hi_images;  // their companions (empty, or one per view)
  std::vector<std::string> written;    // the images as the dataset names them
  std::string where;                   // the step's origin, for messages ("rgb.txt:12")
  int line = 0;                        // its first frame's line (steps file, list), or 0
  std::optional<double> timestamp;     // its first frame's, s
};

struct InputSequence {
  std::string source;             // "steps", "tum" or "images"
  std::string path;               // the steps file or the directory
  std::string trajectory;         // the trajectory file used for selection ("" = none)
  std::vector<InputStep> steps;
  int frames = 0;                 // frames read, before grouping and selection
  int without_pose = 0;           // groups left out by distance selection for want of a pose
  std::string selection;          // how the steps were picked, one line
};

// A steps file (every image checked before mapping starts).
InputSequence ReadStepsFile(const std::string& path);
// A TUM RGB-D sequence directory.
InputSequence ReadTumSequence(const std::string& dir, const ImportOptions& options);
// A folder of images; `poses` ("" = none) a trajectory in TUM format, matched by timestamp.
InputSequence ReadImageFolder(const std::string& dir, const std::string& poses, const ImportOptions& options);

}  // namespace splintr::cli
