// The run's self-contained HTML report (issue 6): `report.html` beside a run's files.
//
// The report renders data it is given. ReportData holds what a run produced — the score of
// SPLINTR and of each baseline (the scorer's, as in score.json), the scorer's per-node
// verdicts, the map, the truth, events and frames of every step, timings, expectations and
// goals, the world's floor plan and each node's ridge descriptions (RidgeData::Describe) —
// and nothing is scored here. RenderReport serialises it to JSON and injects it into a static
// page (testbed/report/report.html, report.css, report.js, embedded at build time) whose
// script draws:
// - the map over the floor plan (REP-103 W: x east to the right, y north up, metres, with a
//   scale bar): walls, floors, doors, places and props; map nodes at their creation poses
//   (the ground-truth pose of the step that created them), map edges, the scorer's wrong
//   edges and false closures in red;
// - the precision–recall curves (SPLINTR and the baselines) with AUC and R@100P;
// - the score tables, the baselines side by side, expectations, goals and timing;
// - a node panel on a click (thesis §6.2.2's proposed GUI): the frames of the steps that
//   created the node and were absorbed into it, the visits' verdicts and similarities, and
//   its fingerprints' ridge descriptions.
// No external URL (frames are JPEG data: URIs); the same data always gives the same bytes.
//
// Sim-free (part of splintr_scoring, which `splintr score` links): a floor plan comes in as
// data. FloorPlanOf(World) and the World overloads of GatherReport / WriteReport are
// splintr_testbed's (report_world.cpp).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "testbed/scorer.h"

namespace sim {
struct World;
}
namespace splintr {
class Config;
}

namespace testbed {

// A world seen from above, in W (REP-103: x east, y north, metres), for drawing: the
// vertical faces of static unlabelled meshes as wall segments, upward faces at floor height
// as floor triangles, door leaves' footprints, and the ground truth's places and props. A
// real run scored against a trajectory (`splintr score`) has no walls: its plan is the
// trajectory's places and adjacency and the trajectory itself.
struct FloorPlan {
  struct Segment {
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  };
  struct Triangle {
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0, x2 = 0, y2 = 0;
  };
  struct Place {
    int id = 0;
    double x = 0, y = 0;
    std::string corridor;
  };
  struct Prop {
    std::string name, kind, text;
    double x = 0, y = 0;      // centre
  };
  std::string world;          // the world's name
  std::vector<Segment> walls, doors;
  std::vector<Triangle> floor;
  std::vector<Place> places;
  std::vector<std::pair<int, int>> place_edges;  // ground-truth adjacency, place ids
  std::vector<Prop> props;
  struct Point {
    double x = 0, y = 0;
  };
  std::vector<Point> trajectory;  // a real run's ground-truth trajectory (positions in W, m, in
                                  // time order); empty for a simulated world (then not in the
                                  // page's JSON)
};
// The floor plan of `world` (vertices rounded to 1 cm, duplicate segments dropped).
// splintr_testbed only.
FloorPlan FloorPlanOf(const sim::World& world);

// One scored method: SPLINTR or a baseline run through the same runner and scorer.
struct ReportMethod {
  std::string name;           // "SPLINTR", "keypoint_only", ...
  Score score;
};

// One ridge of a fingerprint: its feature count and its description (RidgeData::Describe);
// a null description: the ridge is configured but was not extracted.
struct ReportRidge {
  std::string name;           // "keypoint", "object", "lines", "color", "text"
  int count = 0;
  nlohmann::json description;
};

// One fingerprint a node keeps (one, or a set with thesis §6.2.1's fingerprint sets).
struct ReportFingerprint {
  int step = 0;               // the input step it came from
  std::vector<ReportRidge> ridges;  // configuration order, then any others
};

struct ReportNode {
  int id = 0;
  int created_step = 0;
  std::vector<int> absorbed_steps;  // later steps moved here
  std::vector<ReportFingerprint> fingerprints;  // empty when the run has no map.db
};

struct ReportEdge {
  int from = 0, to = 0;
  int step = 0;               // the step that added it
  std::string kind;           // travel, loop_closure, self_loop
};

// A view of one step as an image for the page.
struct ReportFrame {
  std::string view;           // left, right, front, back
  std::string image;          // a data: URI (FrameDataUri)
};
// A BGR image as a JPEG data: URI, resized to `width` px (aspect kept); "" when empty.
std::string FrameDataUri(const cv::Mat& bgr, int width);

// What happened at one input step.
struct ReportStep {
  int step = 0;
  nlohmann::json event;       // the SLAM event as events.jsonl records it (splintr::slam::
                              // Event::ToJson: decision, node, scores with per-ridge values,
                              // warnings, ...); null when the run has no events
  std::vector<ReportFrame> frames;  // the scenario's views in order; empty without frames
};

struct ReportTiming {
  std::vector<std::pair<std::string, double>> seconds_per_step;  // (stage, s per step), as
                                                                 // [stage, s] in JSON
  int steps = 0, resumed_steps = 0;
  double wall_seconds = 0;
};

struct ReportData {
  std::string scenario_name;
  std::string scenario_yaml;        // the fully expanded scenario ("" when unknown)
  FloorPlan plan;
  std::vector<ReportMethod> methods;  // SPLINTR first, then the baselines by name
  std::vector<StepTruth> truth;       // by step
  std::vector<ScoredNode> scored_nodes;  // SPLINTR's, by node (empty when unknown)
  std::string map_source;             // where the map came from: "map.db", "events.jsonl", ""
  std::vector<ReportNode> nodes;      // by id
  std::vector<ReportEdge> edges;      // in the order they were added
  std::vector<ReportStep> steps;      // by step
  std::vector<ExpectationResult> expectations, goals;
  std::optional<ReportTiming> timing;
  std::string contact_sheet;          // contact_sheet.jpg as a data: URI ("" when absent)
  std::vector<std::string> notes;     // what is missing, said on the page
};

// The data as the page reads it (keys: the members' names; the floor plan's segments as
// [x0, y0, x1, y1], triangles as [x0, y0, x1, y1, x2, y2], place edges as [a, b], trajectory
// points as [x, y]).
void to_json(nlohmann::json& j, const ReportData& d);

// The page for `data`: the template with the data's JSON in it (every '<' of the JSON
// written as \u003c, so no string can close the script element).
std::string RenderReportHtml(const ReportData& data);
// RenderReportHtml written atomically to `path`.
void RenderReport(const ReportData& data, const std::string& path);

// The map of a map store (`map_db`, decoded with `config`): its nodes with their fingerprints'
// ridge descriptions and its edges, map_source "map.db". Throws common::InputError naming the
// file when it is not a readable map.
void AddMapFromStore(const std::string& map_db, const splintr::Config& config, ReportData* d);

// A step's frames: (view, image file) in view order.
using ReportFrameFiles = std::vector<std::pair<std::string, std::string>>;
// The page's steps, by step: every step with an event (events.jsonl's lines, `events_file`
// naming them in errors), a ground truth or frames (read and shrunk to thumbnails whose width
// follows the number of frames; an unreadable image is left out).
std::vector<ReportStep> ReportStepsOf(const std::vector<nlohmann::json>& events, const std::string& events_file,
                                      const std::vector<StepTruth>& truth,
                                      const std::map<int, ReportFrameFiles>& frames);

// Gathers what a run wrote into `run_dir` — reading files, never re-scoring: the scores are
// score.json's (and baselines/<name>/score.json's) through from_json. Required: score.json.
// Optional (the page says what is missing): score_nodes.json, scenario.yaml, map.db (else
// the map's structure comes from events.jsonl), events.jsonl, truth.jsonl, timing.json,
// frames/, expectations.json. `plan` is the run's floor plan. Throws common::InputError
// naming the file (and field) when a file present is unreadable or corrupt.
ReportData GatherReport(const std::string& run_dir, const FloorPlan& plan);
// The same with the floor plan of the run's world (`world` not kept). splintr_testbed only.
ReportData GatherReport(const std::string& run_dir, const sim::World& world);

// GatherReport, then RenderReport into `run_dir/report.html`. splintr_testbed only.
void WriteReport(const std::string& run_dir, const sim::World& world);

}  // namespace testbed
