// testbed::datagen — synthetic training and evaluation data for object cascades (issue 7),
// rendered with sim::Renderer (OSMesa) from a sim::World.
//
// Three kinds of sample, all 640x480 webcam frames:
//   positive  the camera is drawn around one instance of the object, in the prop frame P
//             (origin Prop::p_W, x = outward normal, z up): distance, azimuth about z
//             from the normal, elevation above P's horizontal plane, and roll about the
//             viewing axis; plus light level, sensor noise and partial occlusion. The
//             box is the tight box of the prop's pixels in the renderer's label image.
//   negative  a hallway view (robot-like camera near a ground-truth place, random yaw)
//             in which no prop of the object's kind(s) has a single labelled pixel.
//   eval      hallway and aimed views listing every visible instance of the object as a
//             box, and instances seen but not cleanly (below the visible fraction, cut by
//             the image border, too small, or seen from outside the azimuth / elevation
//             ranges positives are drawn from) as "ignore" boxes.
//
// Output (paths in the list files are relative to the output directory; OpenCV's
// documented formats, see the opencv_createsamples / opencv_traincascade docs):
//   training (positives, negatives):
//     pos/img_NNNN.png   full frames;   info.dat  "pos/img_0001.png 1 x y w h" per frame
//     neg/img_NNNN.png   full frames;   bg.txt    "neg/img_0001.png" per frame
//     pos.vec            one window-size grey sample per positive (opencv_createsamples
//                        layout, splintr::cascade::WriteVec)
//   eval:
//     frames/img_NNNN.png; info.dat "path count x y w h ..." (count may be 0) and
//     ignore.dat in the same format: boxes a detector may hit without it counting as a
//     false positive nor their miss as a false negative.
//   both: manifest.json — the expanded options, the matched props, every sample's
//     camera pose X_WC (REP-103: metres, radians, x forward, y left, z up), its draw
//     (distance, azimuth, elevation, roll, light, noise, occlusion), visible fraction and
//     boxes; and the rejection counts. labels/img_NNNN.png (16-bit prop labels) when
//     save_labels is set.
// Every file is written atomically (temporary name + rename). The same options (seed
// included) give byte-identical files: each sample draws from its own generator seeded
// from (seed, sample kind, sample index, attempt), and PNG encoding is deterministic.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/world/world.h"

#include "common/options.h"

namespace sim {
class Renderer;
}

namespace testbed::datagen {

// Every parameter of one generation run. Ranges are inclusive; angles in degrees here
// (radians in the manifest's per-sample records).
struct DatagenOptions {
  // What to generate.
  std::string world;                   // world name (assets/hallways/NAME) or directory
  std::string object;                  // a prop name (Prop::name) or a prop kind (Prop::kind)
  int positives = 100;                 // positive samples, [1, 100000] (training mode)
  int negatives = 100;                 // negative frames, [0, 100000] (training mode)
  bool eval = false;                   // evaluation mode: `frames` frames with all instances
  int frames = 100;                    // evaluation frames, [1, 100000] (eval mode)
  int seed = 0;                        // seed of every random draw, >= 0
  int window_width = 24;               // .vec sample width, px, [4, 256]
  int window_height = 24;              // .vec sample height, px, [4, 256]
  // Positive camera draw, in the prop frame P.
  double distance_min_m = 0.8;         // camera–prop-centre distance, m, [0.2, 50]
  double distance_max_m = 4.0;         // m, [distance_min_m, 50]
  double azimuth_max_deg = 60.0;       // |azimuth| about z from the outward normal, [0, 85]
  double elevation_min_deg = -45.0;    // camera above P's horizontal plane, deg, [-85, 85]
  double elevation_max_deg = 20.0;     // deg, [elevation_min_deg, 85]
  double roll_max_deg = 10.0;          // |roll| about the viewing axis, deg, [0, 90]
  double aim_jitter = 0.6;             // prop centre lands uniformly within this fraction
                                       // of the half-image around the centre, [0, 1]
  // Appearance (positives, negatives and eval frames).
  double light_min = 0.5;              // WorldState::light_level, [0, 4]
  double light_max = 1.25;             // [light_min, 4]; above ≈1.3 the pale walls clip white
  double noise_min = 0.0;              // Gaussian sensor noise std-dev, 8-bit levels, added
                                       // to the 640x480 frame, [0, 50]; the renderer's own
                                       // webcam color.noise_sigma (off here) acts at
                                       // 1600x1200, ≈2.5x weaker after INTER_AREA
  double noise_max = 3.0;              // [noise_min, 50]
  double occlusion_probability = 0.3;  // chance a positive gets an occluder patch, [0, 1]
  double occlusion_max = 0.3;          // largest fraction of the prop's pixels it covers,
                                       // [0, 0.9]. The occluder is a 2-D rectangle pasted
                                       // over one side of the box, filled with a patch of
                                       // the same frame from outside the box (hallway
                                       // texture); the box stays the prop's full box.
  // Acceptance.
  double min_visible_fraction = 0.8;   // PropInView::visible_fraction (rendered occlusion
                                       // by the world), [0, 1]
  int min_box_px = 16;                 // shorter box side, px, [1, 480]
  int border_px = 2;                   // box and projected prop rectangle keep this far
                                       // from the image border, px, [0, 100]
  int max_attempts = 200;              // draws per sample before giving up, [1, 100000]
  // Free space: the camera must lie in the hallway, not in or behind a wall.
  double clearance_m = 0.15;           // least distance to any triangle (walls, floor,
                                       // ceiling, props, doors as built), m, [0, 2]
  double max_place_distance_m = 1.6;   // nearest ground-truth place within this, m, (0, 20],
                                       // and in line of sight (at place_sight_height_m)
  double place_sight_height_m = 1.0;   // height of the place point sighted, m, [0.05, 10]
  // Hallway views (negatives, eval): camera near a place, yaw uniform in [0, 2π).
  double position_jitter_m = 0.6;      // uniform offset in x and y from the place, m, [0, 5]
  double camera_height_min_m = 0.6;    // m, [0.05, 10]
  double camera_height_max_m = 1.6;    // m, [camera_height_min_m, 10]
  double pitch_min_deg = -10.0;        // camera pitch up, deg, [-89, 89]; the robot: 45
  double pitch_max_deg = 50.0;         // deg, [pitch_min_deg, 89]
  double hallway_roll_max_deg = 5.0;   // |roll|, deg, [0, 90]
  double eval_aimed_fraction = 0.5;    // eval frames drawn like positives around a random
                                       // instance (then every instance listed), [0, 1]
  // Samples and rendering.
  double crop_margin = 0.1;            // .vec crop: box grown by this fraction of its side
                                       // on each side, then to the window aspect, [0, 2]
  bool high_res = true;                // render 1600x1200 and INTER_AREA to 640x480, as
                                       // the scenario runner does; false: 640x480 direct
  bool save_labels = false;            // also write labels/img_NNNN.png (CV_16UC1)
  bool webcam_model = false;           // render through the robot's webcam model
                                       // (CameraConfig::Webcam(): the C910's exposure,
                                       // vignetting, Poisson-Gaussian noise, JPEG; what the
                                       // scenario runner sees) instead of the ideal pinhole.
                                       // Off for training data, whose light and noise draws
                                       // are the augmentation (docs/cascades.md); on to
                                       // evaluate a detector on the frames SPLINTR gets

  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;        // empty = ok, else "key = value: must be ..."
};

// Loads `path` (YAML mapping, keys = DatagenOptions members) over `options`. Throws
// common::InputError naming the file, line, key and value. `lines`, when given, receives the
// line of every key (for common::ThrowIfInvalid once the command line is applied too).
void ApplyDatagenYaml(const std::string& path, DatagenOptions* options, common::YamlLines* lines = nullptr);

// Fully expanded YAML of `options`, each key with its comment.
std::string DatagenYaml(const DatagenOptions& options);

// "24x24" -> (24, 24). Throws common::InputError("<argument>", "--window", text, ...).
void ParseWindow(const std::string& text, int* width, int* height);

// Props named `object` (Prop::name), else of kind `object` (Prop::kind), in label order.
// Throws common::InputError listing every prop name and kind when none matches.
std::vector<const sim::Prop*> MatchProps(const sim::World& world, const std::string& object);

// Counts of one run.
struct DatagenReport {
  int positives = 0, negatives = 0, frames = 0;  // samples written
  int attempts = 0;                             // camera draws in all
  int rejected_free_space = 0;    // camera not in the hallway (clearance, place sight)
  int rejected_not_visible = 0;   // target absent, or below min_visible_fraction
  int rejected_border = 0;        // box or projected rectangle at the image border
  int rejected_small = 0;         // shorter box side below min_box_px (or seen from
                                  // outside the azimuth / elevation ranges)
  int rejected_instance = 0;      // negative: an instance of the object's kind in view
  double seconds = 0.0;           // wall-clock (not written to the manifest)
  std::string Summary() const;    // one line
};

// Generates into `out_dir` (created if missing). `world` is not owned; `renderer`, when
// given, is not owned, must draw `world`, and is used as is (its options then decide the
// resolution); when null a renderer is made from the options. Throws common::InputError
// on bad options, no match, a sample that finds no view in max_attempts draws, or an
// unwritable directory.
DatagenReport GenerateCascadeData(const sim::World& world, const DatagenOptions& options,
                                  const std::string& out_dir, sim::Renderer* renderer = nullptr);

}  // namespace testbed::datagen
