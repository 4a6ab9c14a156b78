#include "testbed/export.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <set>

#include <Eigen/SVD>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "common/errors.h"
#include "common/file.h"
#include "common/json.h"
#include "sim/config/robot_config.h"
#include "sim/render/renderer.h"
#include "sim/world/load.h"
#include "splintr/scene.h"
#include "testbed/scorer.h"

namespace testbed {
namespace internal {
namespace {

namespace fs = std::filesystem;

// The keys of drive.yaml beside the robot configuration (apps/splintr-sim/cmd_drive.cpp's
// DriveRun); only the robot configuration is read from it.
const std::vector<std::string> kDriveRunKeys = {"world", "route_file", "config_file", "seed", "light_level", "route"};

// One exported view: where and when it was captured and its image files (absolute; "" = none).
struct Frame {
  int step = 0, stop = 0;
  std::string view;
  double time_s = 0;
  Pose2D X_WR, odometry;
  bool kidnapped = false;
  std::string rgb, hi, depth;
  std::string ts;  // time_s as "%.6f": the frame's name in tum-rgbd
};

// A run or drive as the exporter reads it.
struct Source {
  std::string kind;  // "run" or "drive"
  std::string dir;
  sim::CameraConfig webcam = sim::CameraConfig::Webcam(), depth = sim::CameraConfig::Kinect();
  std::vector<Frame> frames;  // capture order
  std::vector<StepTruth> steps;
  std::vector<std::vector<int>> step_frames;  // per step: its frames (indices), in view order
  std::vector<std::string> fused_views;       // the views fused side by side (vpr), left to right
  std::vector<std::pair<int, int>> place_edges;
  ScoreOptions score;
  std::string splintr_yaml;  // the run's SlamConfig ("" for a drive)
  int views_per_step = 0;
};

// A rigid transform from glm (column-major) in double, its rotation re-orthonormalised.
Eigen::Isometry3d ToIsometry(const glm::mat4& X) {
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) R(r, c) = X[c][r];
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = svd.matrixU() * svd.matrixV().transpose();
  out.translation() = Eigen::Vector3d(X[3][0], X[3][1], X[3][2]);
  return out;
}

std::string Ts(double t) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6f", t);
  return buf;
}

Pose2D PoseOf(const nlohmann::json& j, const std::string& key, const std::string& file, const std::string& where) {
  const nlohmann::json& p = common::JsonAt(j, key, file, where);
  const std::string at = where + key + ".";
  return Pose2D{common::JsonNumber(p, "x", file, at), common::JsonNumber(p, "y", file, at),
                common::JsonNumber(p, "yaw", file, at)};
}

std::string Text(const nlohmann::json& j, const std::string& key, const std::string& file, const std::string& where) {
  const nlohmann::json& v = common::JsonAt(j, key, file, where);
  if (!v.is_string()) throw common::InputError(file, where + key, v.dump(), "must be a string");
  return v.get<std::string>();
}

bool Flag(const nlohmann::json& j, const std::string& key, const std::string& file, const std::string& where) {
  const nlohmann::json& v = common::JsonAt(j, key, file, where);
  if (!v.is_boolean()) throw common::InputError(file, where + key, v.dump(), "must be true or false");
  return v.get<bool>();
}

// A file a frame needs: `path` when it exists, else an InputError naming it.
std::string Need(const std::string& path, const std::string& field, const std::string& value, const std::string& why) {
  if (!fs::is_regular_file(path)) throw common::InputError(path, field, value, "missing: " + why);
  return path;
}
std::string IfExists(const std::string& path) { return fs::is_regular_file(path) ? path : ""; }

// A view name as runs and drives write them (it becomes part of file names: nothing else).
std::string ViewName(const nlohmann::json& j, const std::string& file, const std::string& where) {
  const std::string view = Text(j, "view", file, where);
  if (view != "front" && view != "left" && view != "back" && view != "right") {
    throw common::InputError(file, where + "view", view, "not one of front, left, back, right");
  }
  return view;
}

std::string CorridorOf(const sim::World& world, int place) {
  for (const sim::Place& p : world.truth.places) {
    if (p.id == place) return p.corridor;
  }
  return "";
}

// ---- Reading a run (docs/datasets.md §1) -------------------------------------------------------
Source ReadRun(const fs::path& dir) {
  Source src;
  src.kind = "run";
  src.dir = dir.string();
  const Scenario s = LoadScenario((dir / "scenario.yaml").string());
  src.webcam = s.sim.webcam;
  src.depth = s.sim.depth;
  src.score = s.score;
  src.splintr_yaml = s.splintr.ToYaml();
  src.views_per_step = static_cast<int>(s.views.size());
  src.fused_views = s.views;
  const sim::World world = sim::LoadWorld(s.world);
  src.place_edges = world.truth.edges;

  // The steps' ground truth, as the run scored it.
  const std::string truth_file = (dir / "truth.jsonl").string();
  for (const nlohmann::json& j : common::ReadJsonLines(truth_file, true)) {
    src.steps.push_back(common::AsInputError(truth_file, [&] { return j.get<StepTruth>(); }));
  }
  src.step_frames.resize(src.steps.size());

  // Its views and their frames.
  const std::string views_file = (dir / "views.jsonl").string();
  const fs::path frames = dir / "frames";
  if (!fs::is_directory(frames)) {
    throw common::InputError(frames.string(), "frames", "false", "the run wrote no frames; rerun with frames: true");
  }
  const std::vector<nlohmann::json> lines = common::ReadJsonLines(views_file, true);
  for (size_t i = 0; i < lines.size(); ++i) {
    const nlohmann::json& j = lines[i];
    const std::string where = "line " + std::to_string(i + 1) + ": ";
    Frame f;
    f.step = common::JsonInt(j, "step", views_file, where);
    f.stop = common::JsonInt(j, "stop", views_file, where);
    f.view = ViewName(j, views_file, where);
    f.time_s = common::JsonNumber(j, "time_s", views_file, where);
    f.X_WR = PoseOf(j, "X_WR", views_file, where);
    f.odometry = PoseOf(j, "odometry", views_file, where);
    f.kidnapped = Flag(j, "kidnapped", views_file, where);
    if (f.step < 0 || f.step >= static_cast<int>(src.steps.size())) {
      throw common::InputError(views_file, where + "step", std::to_string(f.step), "no such step in truth.jsonl");
    }
    char name[96];
    std::snprintf(name, sizeof name, "step_%03d_%s", f.step, f.view.c_str());
    const std::string base = (frames / name).string();
    f.rgb = Need(base + ".png", "views.jsonl " + where + "frame", name, "the view's frame");
    f.hi = IfExists(base + "_hi.png");
    f.depth = IfExists(base + "_depth.png");
    f.ts = Ts(f.time_s);
    src.frames.push_back(f);
  }
  // Each step's frames in the scenario's view order.
  for (size_t k = 0; k < src.frames.size(); ++k) src.step_frames[src.frames[k].step].push_back(static_cast<int>(k));
  for (std::vector<int>& list : src.step_frames) {
    auto rank = [&](int k) { return std::find(s.views.begin(), s.views.end(), src.frames[k].view) - s.views.begin(); };
    std::stable_sort(list.begin(), list.end(), [&](int a, int b) { return rank(a) < rank(b); });
  }
  return src;
}

// ---- Reading a drive (apps/splintr-sim/cmd_drive.cpp) -----------------------------------
Source ReadDrive(const fs::path& dir) {
  Source src;
  src.kind = "drive";
  src.dir = dir.string();
  const sim::RobotConfig config = sim::LoadRobotConfig((dir / "drive.yaml").string(), kDriveRunKeys);
  src.webcam = config.webcam;
  src.depth = config.depth;
  const std::string poses_file = (dir / "poses.json").string();
  const nlohmann::json poses = common::ReadJsonFile(poses_file);
  const sim::World world = sim::LoadWorld(Text(poses, "world", poses_file, ""));
  src.place_edges = world.truth.edges;

  // Every view of every stop; a new step at each new stop.
  const nlohmann::json& views = common::JsonAt(poses, "views", poses_file);
  if (!views.is_array()) throw common::InputError(poses_file, "views", views.dump(), "must be a list");
  std::map<std::string, int> view_count;
  for (size_t i = 0; i < views.size(); ++i) {
    const nlohmann::json& j = views[i];
    const std::string where = "views[" + std::to_string(i) + "].";
    Frame f;
    f.stop = common::JsonInt(j, "stop", poses_file, where);
    f.view = ViewName(j, poses_file, where);
    f.time_s = common::JsonNumber(j, "time_s", poses_file, where);
    f.X_WR = PoseOf(j, "ground_truth", poses_file, where);
    f.odometry = PoseOf(j, "odometry", poses_file, where);
    f.kidnapped = Flag(j, "kidnapped", poses_file, where);
    const std::string images = Text(j, "images", poses_file, where);
    char expected[64];
    std::snprintf(expected, sizeof expected, "stop_%03d/%s", f.stop, f.view.c_str());
    if (images != expected) {
      throw common::InputError(poses_file, where + "images", images,
                               std::string("not as drive writes it: ") + expected);
    }
    const std::string base = (dir / images).string();
    f.rgb = Need(base + ".png", "poses.json " + where + "images", images, "the view's frame");
    f.hi = IfExists(base + "_hi.png");
    f.depth = IfExists(base + "_depth.png");
    f.ts = Ts(f.time_s);
    if (src.steps.empty() || src.steps.back().stop != f.stop) {
      StepTruth t;
      t.step = static_cast<int>(src.steps.size());
      t.stop = f.stop;
      t.kidnapped = f.kidnapped;
      src.steps.push_back(t);
      src.step_frames.emplace_back();
    }
    f.step = src.steps.back().step;
    src.step_frames.back().push_back(static_cast<int>(src.frames.size()));
    // The step's ground truth: its front view's pose (as the runner records), else its first.
    StepTruth& t = src.steps.back();
    if (src.step_frames.back().size() == 1 || f.view == "front") {
      t.x = f.X_WR.x;
      t.y = f.X_WR.y;
      t.yaw = f.X_WR.yaw;
      t.place = world.truth.NearestPlace(t.x, t.y);
      t.corridor = CorridorOf(world, t.place);
    }
    ++view_count[f.view];
    src.frames.push_back(f);
  }
  for (const auto& list : src.step_frames)
    src.views_per_step = std::max(src.views_per_step, static_cast<int>(list.size()));
  // vpr fuses left and right as SPLINTR does (thesis §4.2.1), else every view of the stop.
  if (view_count.count("left") && view_count.count("right")) {
    src.fused_views = {"left", "right"};
  } else {
    for (int k : src.step_frames.empty() ? std::vector<int>{} : src.step_frames.front()) {
      src.fused_views.push_back(src.frames[k].view);
    }
  }
  return src;
}

Source ReadSource(const std::string& run_dir) {
  const fs::path dir(run_dir);
  if (!fs::is_directory(dir)) throw common::InputError(run_dir, "RUN_DIR", run_dir, "no such directory");
  if (fs::exists(dir / "scenario.yaml") && fs::exists(dir / "views.jsonl")) return ReadRun(dir);
  if (fs::exists(dir / "drive.yaml") && fs::exists(dir / "poses.json")) return ReadDrive(dir);
  if (fs::exists(dir / "scenario.yaml")) {
    throw common::InputError((dir / "views.jsonl").string(), "views.jsonl", "",
                             "missing: a run of an older splintr-sim; rerun it");
  }
  throw common::InputError(
      run_dir, "RUN_DIR", run_dir,
      "neither a splintr-sim run (scenario.yaml, views.jsonl) nor a drive (drive.yaml, poses.json)");
}

// ---- Writing -----------------------------------------------------------------------------
void Copy(const std::string& from, const fs::path& to) {
  std::error_code ec;
  fs::copy_file(from, to, fs::copy_options::overwrite_existing, ec);
  if (ec) throw common::InputError(to.string(), "", "", "cannot write: " + ec.message());
}

void MakeDir(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw common::InputError(dir.string(), "", "", "cannot create directory: " + ec.message());
}

// The pose as "tx ty tz qx qy qz qw".
std::string TumPose(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q = UnitQuaternion(X.rotation());
  const Eigen::Vector3d t = X.translation();
  char buf[256];
  std::snprintf(buf, sizeof buf, "%.9f %.9f %.9f %.9f %.9f %.9f %.9f", t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w());
  return buf;
}

// truth.json (docs/datasets.md, "truth.json").
void WriteTruth(const Source& src, const fs::path& out) {
  nlohmann::json edges = nlohmann::json::array();
  for (const auto& [a, b] : src.place_edges) edges.push_back({a, b});
  nlohmann::json steps = nlohmann::json::array();
  for (size_t i = 0; i < src.steps.size(); ++i) {
    nlohmann::json j = src.steps[i];
    nlohmann::json ts = nlohmann::json::array();
    for (int k : src.step_frames[i]) ts.push_back(std::stod(src.frames[k].ts));
    j["timestamps"] = ts;
    steps.push_back(std::move(j));
  }
  ScoreOptions score = src.score;
  const nlohmann::json score_json = common::OptionsToJson([&score](common::OptionsVisitor& v) { score.Visit(v); });
  common::WriteJsonFile((out / "truth.json").string(), nlohmann::json{{"format", "splintr-truth/1"},
                                                                      {"views_per_step", src.views_per_step},
                                                                      {"score", score_json},
                                                                      {"place_edges", edges},
                                                                      {"steps", steps}});
}

// ORB-SLAM2's TUM-style settings (its Examples/RGB-D/TUM1.yaml) from the webcam's output
// intrinsics and lens model.
std::string CameraYaml(const Source& src, const ExportOptions& o) {
  const sim::Intrinsics k = src.webcam.OutputIntrinsics();
  const sim::WebcamSensorModel& m = src.webcam.color.sensor_model;
  const bool distorted = !m.ideal && m.distortion.enabled && !m.distortion.undistort;
  const double k1 = distorted ? m.distortion.k1 : 0.0, k2 = distorted ? m.distortion.k2 : 0.0;
  const double fps = m.ideal ? 30.0 : m.frame_rate_hz;
  char buf[2048];
  std::snprintf(buf, sizeof buf,
                "%%YAML:1.0\n"
                "# SPLINTR webcam (%s %s): output intrinsics, pixel (0,0)'s top-left corner at (0,0)\n"
                "Camera.fx: %.9f\nCamera.fy: %.9f\nCamera.cx: %.9f\nCamera.cy: %.9f\n"
                "Camera.k1: %.9f\nCamera.k2: %.9f\nCamera.p1: 0.0\nCamera.p2: 0.0\nCamera.k3: 0.0\n"
                "Camera.width: %d\nCamera.height: %d\n"
                "# frames streamed per second (the exported frames are the capture stops' views)\n"
                "Camera.fps: %.1f\n"
                "# depth baseline times fx (the depth camera's baseline)\n"
                "Camera.bf: %.6f\n"
                "# colour order of the images (0: BGR, 1: RGB; as TUM's PNGs)\n"
                "Camera.RGB: 1\n"
                "ThDepth: 40.0\n"
                "DepthMapFactor: %.1f\n"
                "ORBextractor.nFeatures: 1000\nORBextractor.scaleFactor: 1.2\nORBextractor.nLevels: 8\n"
                "ORBextractor.iniThFAST: 20\nORBextractor.minThFAST: 7\n"
                "Viewer.KeyFrameSize: 0.05\nViewer.KeyFrameLineWidth: 1\nViewer.GraphLineWidth: 0.9\n"
                "Viewer.PointSize: 2\nViewer.CameraSize: 0.08\nViewer.CameraLineWidth: 3\nViewer.ViewpointX: 0\n"
                "Viewer.ViewpointY: -0.7\nViewer.ViewpointZ: -1.8\nViewer.ViewpointF: 500\n",
                src.kind.c_str(), src.dir.c_str(), k.fx, k.fy, k.cx, k.cy, k1, k2, k.width, k.height, fps,
                src.depth.depth.baseline_m * k.fx, o.depth_factor);
  return buf;
}

std::string TumHeader(const std::string& what, const Source& src, const std::string& columns) {
  return "# " + what + "\n# file: '" + src.dir + "'\n# " + columns + "\n";
}

void WriteTum(const Source& src, const fs::path& out, const ExportOptions& o, ExportResult* result) {
  // Depth is required: a run without export_frames has none.
  for (const Frame& f : src.frames) {
    if (!f.depth.empty()) continue;
    const bool none =
        std::none_of(src.frames.begin(), src.frames.end(), [](const Frame& g) { return !g.depth.empty(); });
    if (none && src.kind == "run") {
      throw common::InputError((fs::path(src.dir) / "frames").string(), "export_frames", "false",
                               "no depth frames: rerun with --set export_frames=true");
    }
    throw common::InputError(f.rgb.substr(0, f.rgb.size() - 4) + "_depth.png", "depth", f.view,
                             "missing: the view's depth");
  }
  const bool hi = std::all_of(src.frames.begin(), src.frames.end(), [](const Frame& f) { return !f.hi.empty(); });
  MakeDir(out / "rgb");
  MakeDir(out / "depth");
  if (hi) MakeDir(out / "rgb_hi");
  // Frames in time order (TUM's lists are sorted by timestamp).
  std::vector<const Frame*> order;
  for (const Frame& f : src.frames) order.push_back(&f);
  std::stable_sort(order.begin(), order.end(), [](const Frame* a, const Frame* b) { return a->time_s < b->time_s; });
  std::string rgb = TumHeader("color images", src, "timestamp filename");
  std::string depth = TumHeader("depth maps", src, "timestamp filename");
  std::string rgb_hi = TumHeader("color images, 1600x1200 companions (SPLINTR)", src, "timestamp filename");
  std::string truth = TumHeader("ground truth trajectory", src, "timestamp tx ty tz qx qy qz qw");
  std::string assoc;
  std::set<std::string> seen;
  for (const Frame* f : order) {
    if (!seen.insert(f->ts).second) {
      throw common::InputError(f->rgb, "time_s", f->ts, "two frames share this timestamp");
    }
    const std::string name = f->ts + ".png";
    Copy(f->rgb, out / "rgb" / name);
    const cv::Mat raw = cv::imread(f->depth, cv::IMREAD_UNCHANGED);
    if (raw.empty() || raw.type() != CV_16UC1) {
      throw common::InputError(f->depth, "depth", "", "not a 16-bit depth PNG");
    }
    const cv::Mat registered = RegisterDepth(raw, src.depth, src.webcam, o.depth_factor);
    if (cv::countNonZero(registered) == 0) ++result->empty_depth;
    sim::WritePng((out / "depth" / name).string(), registered);
    if (hi) Copy(f->hi, out / "rgb_hi" / name);
    rgb += f->ts + " rgb/" + name + "\n";
    depth += f->ts + " depth/" + name + "\n";
    rgb_hi += f->ts + " rgb_hi/" + name + "\n";
    truth += f->ts + " " + TumPose(OpticalPose_W(f->X_WR, src.webcam)) + "\n";
    assoc += f->ts + " rgb/" + name + " " + f->ts + " depth/" + name + "\n";
    ++result->frames;
  }
  common::WriteFileAtomic((out / "rgb.txt").string(), rgb);
  common::WriteFileAtomic((out / "depth.txt").string(), depth);
  if (hi) common::WriteFileAtomic((out / "rgb_hi.txt").string(), rgb_hi);
  common::WriteFileAtomic((out / "groundtruth.txt").string(), truth);
  common::WriteFileAtomic((out / "associations.txt").string(), assoc);
  common::WriteFileAtomic((out / "camera.yaml").string(), CameraYaml(src, o));
  // The run's configuration, and how `splintr slam --tum` makes the run's steps of the frames
  // again: every frame, views_per_step at a time.
  if (!src.splintr_yaml.empty()) {
    common::WriteFileAtomic((out / "splintr_config.yaml").string(),
                            src.splintr_yaml +
                                "import:  # splintr slam --tum: the run's steps again (apps/splintr/dataset_import.h)\n"
                                "  views_per_step: " + std::to_string(src.views_per_step) +
                                "  # the run's views, fused left to right\n"
                                "  select: all  # every step the run took\n");
  }
  common::WriteFileAtomic(
      (out / "README.txt").string(),
      "TUM RGB-D layout exported by splintr-sim export from " + src.dir + " (splintr-sim " + src.kind +
          ").\n"
          "rgb/TS.png          the webcam's 640x480 view, one per captured view; TS = simulated seconds\n"
          "depth/TS.png        16-bit depth, metres x " +
          std::to_string(static_cast<int>(o.depth_factor)) +
          ", 0 = invalid, the depth camera's image registered to the\n"
          "                    webcam (reprojected through both mounts, nearest surface kept)\n"
          "rgb.txt, depth.txt  timestamp filename, sorted by timestamp\n"
          "groundtruth.txt     timestamp tx ty tz qx qy qz qw: X_W,C_opt, the webcam's optical frame (z forward,\n"
          "                    x right, y down) in the world W (REP-103: x east, y north, z up, m)\n"
          "associations.txt    ts_rgb rgb/TS.png ts_depth depth/TS.png\n"
          "camera.yaml         ORB-SLAM2 TUM-style settings from the webcam's output intrinsics\n"
          "rgb_hi/, rgb_hi.txt the 1600x1200 companions (when the run has them; SPLINTR's text ridge)\n"
          "splintr_config.yaml the run's SPLINTR configuration and an import: section that makes the run's\n"
          "                    steps again: splintr slam --tum DIR --config DIR/splintr_config.yaml (runs only)\n"
          "truth.json          the testbed's ground truth of every step (splintr-truth/1)\n");
}

void WriteKitti(const Source& src, const fs::path& out, ExportResult* result) {
  std::string poses, times;
  for (const Frame& f : src.frames) {
    const Eigen::Matrix<double, 3, 4> X = OpticalPose_W(f.X_WR, src.webcam).matrix().topRows<3>();
    char buf[512];
    int n = 0;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c) n += std::snprintf(buf + n, sizeof buf - n, "%s%.12e", r + c ? " " : "", X(r, c));
    }
    poses += std::string(buf) + "\n";
    times += f.ts + "\n";
    ++result->frames;
  }
  common::WriteFileAtomic((out / "poses.txt").string(), poses);
  common::WriteFileAtomic((out / "times.txt").string(), times);
}

void WriteVpr(const Source& src, const fs::path& out, const ExportOptions& o, ExportResult* result) {
  MakeDir(out / "database");
  MakeDir(out / "queries");
  // First visit of a place -> database, later visits -> queries.
  std::set<int> places;
  std::vector<int> database, queries;
  for (const StepTruth& t : src.steps) (places.insert(t.place).second ? database : queries).push_back(t.step);
  auto name = [](int step, const std::string& what) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%06d_%s.png", step, what.c_str());
    return std::string(buf);
  };
  auto pose = [](const Pose2D& p) {
    char buf[128];
    std::snprintf(buf, sizeof buf, " %.9f %.9f %.9f", p.x, p.y, p.yaw);
    return std::string(buf);
  };
  auto write = [&](const std::vector<int>& steps, const fs::path& dir) {
    std::string list;
    for (int step : steps) {
      const StepTruth& t = src.steps[step];
      std::vector<std::string> fused;
      for (int k : src.step_frames[step]) {
        const Frame& f = src.frames[k];
        Copy(f.rgb, dir / name(step, f.view));
        ++result->frames;
        list += name(step, f.view) + pose(f.X_WR) + "\n";
      }
      for (const std::string& view : src.fused_views) {
        for (int k : src.step_frames[step]) {
          if (src.frames[k].view == view) fused.push_back(src.frames[k].rgb);
        }
      }
      if (!fused.empty()) {
        sim::WritePng((dir / name(step, "fused")).string(), splintr::Fuse(splintr::LoadScene(fused)).bgr);
        list += name(step, "fused") + pose(Pose2D{t.x, t.y, t.yaw}) + "\n";
      }
    }
    return list;
  };
  common::WriteFileAtomic((out / "database.txt").string(), write(database, out / "database"));
  common::WriteFileAtomic((out / "queries.txt").string(), write(queries, out / "queries"));
  // Each query's database steps within the tolerance.
  std::string gt;
  for (int q : queries) {
    gt += std::to_string(q);
    for (int d : database) {
      if (std::hypot(src.steps[q].x - src.steps[d].x, src.steps[q].y - src.steps[d].y) <= o.tolerance_m) {
        gt += " " + std::to_string(d);
      }
    }
    gt += "\n";
  }
  common::WriteFileAtomic((out / "ground_truth.txt").string(), gt);
  result->database = static_cast<int>(database.size());
  result->queries = static_cast<int>(queries.size());
}

// The temporary sibling of `out`, and its rename onto `out` (an earlier export there replaced).
fs::path TemporaryFor(const fs::path& out) {
  const fs::path parent = out.parent_path().empty() ? fs::path(".") : out.parent_path();
  MakeDir(parent);
  const fs::path tmp = parent / (out.filename().string() + ".tmp." + std::to_string(::getpid()));
  std::error_code ec;
  fs::remove_all(tmp, ec);
  MakeDir(tmp);
  return tmp;
}

void Publish(const fs::path& tmp, const fs::path& out) {
  std::error_code ec;
  fs::path old;
  if (fs::exists(out)) {
    old = out.parent_path() / (out.filename().string() + ".old." + std::to_string(::getpid()));
    fs::rename(out, old, ec);
    if (ec) throw common::InputError(out.string(), "--out", "", "cannot replace: " + ec.message());
  }
  fs::rename(tmp, out, ec);
  if (ec) throw common::InputError(out.string(), "--out", "", "cannot rename the export into place: " + ec.message());
  if (!old.empty()) fs::remove_all(old, ec);
}

}  // namespace
}  // namespace internal

void ExportOptions::Visit(common::OptionsVisitor& v) {
  v.Field("format", &format, "tum-rgbd, vpr or kitti-poses");
  v.Field("tolerance_m", &tolerance_m, "vpr ground truth: database steps this close to a query, m, (0, 100]");
  v.Field("depth_factor", &depth_factor, "tum-rgbd depth PNG units per metre, [1, 1e5] (TUM: 5000)");
}

std::string ExportOptions::Validate() const {
  const auto& formats = ExportFormats();
  if (std::find(formats.begin(), formats.end(), format) == formats.end()) {
    return "format = " + format + ": not one of tum-rgbd, vpr, kitti-poses";
  }
  return common::FirstError({common::CheckPositive("tolerance_m", tolerance_m),
                             common::CheckRange("tolerance_m", tolerance_m, 0, 100),
                             common::CheckRange("depth_factor", depth_factor, 1, 1e5)});
}

const std::vector<std::string>& ExportFormats() {
  static const std::vector<std::string> formats = {"tum-rgbd", "vpr", "kitti-poses"};
  return formats;
}

Eigen::Quaterniond UnitQuaternion(const Eigen::Matrix3d& R) {
  Eigen::Quaterniond q(R);
  q.normalize();
  if (q.w() < 0) q.coeffs() *= -1.0;
  return q;
}

Eigen::Isometry3d OpticalPose_W(const Pose2D& p, const sim::CameraConfig& webcam) {
  // X_WR: planar, as sim::ToMat4 (in double here).
  Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();
  X_WR.translation() = Eigen::Vector3d(p.x, p.y, 0.0);
  X_WR.linear() = Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Isometry3d X_RC = internal::ToIsometry(webcam.X_RC());
  // X_C,Copt: optical z = link x, optical x = link -y, optical y = link -z.
  Eigen::Isometry3d X_CCopt = Eigen::Isometry3d::Identity();
  X_CCopt.linear() << 0, 0, 1,  //
      -1, 0, 0,                 //
      0, -1, 0;
  return X_WR * X_RC * X_CCopt;
}

cv::Mat RegisterDepth(const cv::Mat& depth_mm, const sim::CameraConfig& depth_camera, const sim::CameraConfig& webcam,
                      double depth_factor) {
  const sim::Intrinsics kd = depth_camera.OutputIntrinsics(), kc = webcam.OutputIntrinsics();
  if (depth_mm.type() != CV_16UC1 || depth_mm.cols != kd.width || depth_mm.rows != kd.height) {
    throw common::InputError("<depth image>", "depth",
                             std::to_string(depth_mm.cols) + "x" + std::to_string(depth_mm.rows),
                             "not a CV_16UC1 image of the depth camera's size");
  }
  // X_CD = X_RC⁻¹ · X_RD, from the mounts (sim::CameraMount::X_RC).
  const Eigen::Isometry3d X_CD =
      internal::ToIsometry(webcam.X_RC()).inverse() * internal::ToIsometry(depth_camera.X_RC());
  // The nearest depth (along the webcam's x) landing in each webcam pixel.
  cv::Mat nearest(kc.height, kc.width, CV_64FC1, cv::Scalar(std::numeric_limits<double>::infinity()));
  for (int v = 0; v < depth_mm.rows; ++v) {
    const uint16_t* row = depth_mm.ptr<uint16_t>(v);
    for (int u = 0; u < depth_mm.cols; ++u) {
      if (row[u] == 0) continue;
      // Back-project the pixel's centre (depth = x_D, the link frame's viewing direction).
      const double z = row[u] / 1000.0;
      const Eigen::Vector3d p_D(z, -(u + 0.5 - kd.cx) * z / kd.fx, -(v + 0.5 - kd.cy) * z / kd.fy);
      const Eigen::Vector3d p_C = X_CD * p_D;
      if (p_C.x() <= 1e-6) continue;
      // Project through the webcam's output intrinsics (sim::Intrinsics::Project, in double).
      const double uc = kc.cx - kc.fx * p_C.y() / p_C.x(), vc = kc.cy - kc.fy * p_C.z() / p_C.x();
      const int iu = static_cast<int>(std::floor(uc)), iv = static_cast<int>(std::floor(vc));
      if (iu < 0 || iv < 0 || iu >= kc.width || iv >= kc.height) continue;
      double& d = nearest.at<double>(iv, iu);
      d = std::min(d, p_C.x());
    }
  }
  cv::Mat out(kc.height, kc.width, CV_16UC1, cv::Scalar(0));
  for (int v = 0; v < kc.height; ++v) {
    for (int u = 0; u < kc.width; ++u) {
      const double d = nearest.at<double>(v, u);
      if (!std::isfinite(d)) continue;
      const double units = std::round(d * depth_factor);
      if (units >= 1 && units <= 65535) out.at<uint16_t>(v, u) = static_cast<uint16_t>(units);
    }
  }
  return out;
}

ExportResult ExportRun(const std::string& run_dir, const std::string& out_dir, const ExportOptions& options) {
  namespace fs = std::filesystem;
  const auto t0 = std::chrono::steady_clock::now();
  common::ThrowIfInvalid(options.Validate(), "<argument>", "");
  const internal::Source src = internal::ReadSource(run_dir);
  // The output: only an earlier export (its truth.json) is replaced.
  const fs::path out(out_dir);
  if (fs::exists(out) && !(fs::is_directory(out) && (fs::is_empty(out) || fs::exists(out / "truth.json")))) {
    throw common::InputError(out_dir, "--out", out_dir,
                             "exists and is not an earlier export; choose another directory");
  }
  ExportResult result;
  result.source = src.kind;
  result.steps = static_cast<int>(src.steps.size());
  const fs::path tmp = internal::TemporaryFor(out);
  try {
    if (options.format == "tum-rgbd") internal::WriteTum(src, tmp, options, &result);
    if (options.format == "kitti-poses") internal::WriteKitti(src, tmp, &result);
    if (options.format == "vpr") internal::WriteVpr(src, tmp, options, &result);
    internal::WriteTruth(src, tmp);
    internal::Publish(tmp, out);
  } catch (...) {
    std::error_code ec;
    fs::remove_all(tmp, ec);
    throw;
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace testbed
