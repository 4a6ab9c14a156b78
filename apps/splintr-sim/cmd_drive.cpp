// `splintr-sim drive --world W --route ROUTE.yaml --out DIR`: drives the Bullet Create along a
// scripted route, runs the thesis's four-view capture routine (§5.2.6) at every stop and
// writes, per stop, the four webcam views at both resolutions, their Kinect depth and label
// images, plus a table (poses.csv, poses.json) of ground-truth poses, odometry poses and the
// nearest ground-truth place of every view, and drive.yaml with every option of the run. Every file is written to a temporary name and
// renamed into place. Errors are thrown and reported once by main (one line, exit 2).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <yaml-cpp/yaml.h>

#include "commands.h"
#include "sim/render/renderer.h"
#include "sim/robot_create/behaviours.h"
#include "sim/robot_create/create.h"
#include "sim/robot_create/route.h"
#include "sim/world/load.h"

namespace fs = std::filesystem;

namespace {

// Writes bytes to `path` through a temporary sibling renamed into place.
void WriteFileAtomically(const fs::path& path, const std::string& bytes) {
  const fs::path tmp = path.parent_path() / (".tmp_" + path.filename().string());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out) throw std::runtime_error(tmp.string() + ": cannot write");
  }
  fs::rename(tmp, path);
}

void WritePng(const fs::path& path, const cv::Mat& image) {
  std::vector<uchar> buf;
  if (image.empty() || !cv::imencode(".png", image, buf))
    throw std::runtime_error(path.string() + ": cannot encode PNG");
  WriteFileAtomically(path, std::string(buf.begin(), buf.end()));
}

// Everything the drive command can be configured with, from one YAML file with optional
// sections robot / odometry / mount / motion / capture / renderer. A saved drive.yaml works
// too: its run keys (world, route, seed, ...) are ignored here.
struct DriveConfig {
  sim::CreateOptions robot;
  sim::OdometryOptions odometry;
  sim::CameraMountOptions mount;
  sim::MotionOptions motion;
  sim::CaptureOptions capture;
  sim::RendererOptions renderer;
};

DriveConfig LoadDriveConfig(const std::string& path) {
  DriveConfig c;
  if (path.empty()) return c;
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::runtime_error(path + ": cannot open options file");
  } catch (const YAML::ParserException& e) {
    throw std::runtime_error(path + ":" + std::to_string(e.mark.line + 1) + ": yaml: " + e.msg);
  }
  if (!root.IsMap()) throw std::runtime_error(path + ":1: expected a map of sections");
  for (const auto& kv : root) {
    const std::string k = kv.first.as<std::string>();
    const bool run_key = k == "world" || k == "route_file" || k == "options_file" ||
                         k == "seed" || k == "light_level" || k == "route";
    if (!run_key && k != "robot" && k != "odometry" && k != "mount" && k != "motion" &&
        k != "capture" && k != "renderer")
      throw std::runtime_error(path + ":" + std::to_string(kv.first.Mark().line + 1) +
                               ": unknown section '" + k + "'");
  }
  c.robot = sim::CreateOptionsFromYaml(root["robot"], path);
  c.odometry = sim::OdometryOptionsFromYaml(root["odometry"], path);
  c.mount = sim::CameraMountOptionsFromYaml(root["mount"], path);
  c.motion = sim::MotionOptionsFromYaml(root["motion"], path);
  c.capture = sim::CaptureOptionsFromYaml(root["capture"], path);
  if (root["renderer"]) {
    try {
      c.renderer = sim::RendererOptionsFromYaml(root["renderer"]);
    } catch (const std::exception& e) {
      throw std::runtime_error(path + ": renderer: " + e.what());
    }
  }
  return c;
}

// One row of the output table: a view taken at a stop.
struct Row {
  int stop = 0;
  std::string view;
  double time_s = 0.0;
  int item = -1;
  bool kidnapped = false;
  sim::Pose2 truth, odometry;
  int place = -1;
  std::string prefix;  // relative path prefix of the view's images
};

std::string Fixed(double v, int digits = 6) {
  if (std::abs(v) < 0.5 * std::pow(10.0, -digits)) v = 0.0;  // no "-0.000000"
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string Csv(const std::vector<Row>& rows) {
  std::ostringstream s;
  s << "stop,view,time_s,route_item,kidnapped,gt_x,gt_y,gt_yaw,odom_x,odom_y,odom_yaw,"
       "nearest_place,rgb_hi,rgb,depth,labels\n";
  for (const Row& r : rows)
    s << r.stop << ',' << r.view << ',' << Fixed(r.time_s, 4) << ',' << r.item << ','
      << (r.kidnapped ? 1 : 0) << ',' << Fixed(r.truth.x) << ',' << Fixed(r.truth.y) << ','
      << Fixed(r.truth.yaw) << ',' << Fixed(r.odometry.x) << ',' << Fixed(r.odometry.y) << ','
      << Fixed(r.odometry.yaw) << ',' << r.place << ',' << r.prefix << "_hi.png," << r.prefix
      << ".png," << r.prefix << "_depth.png," << r.prefix << "_labels.png\n";
  return s.str();
}

std::string Json(const std::vector<Row>& rows, const std::string& world,
                 const std::string& route, uint64_t seed) {
  auto quote = [](const std::string& t) {
    std::string q = "\"";
    for (char c : t) {
      if (c == '"' || c == '\\') q += '\\';
      q += c;
    }
    return q + "\"";
  };
  std::ostringstream s;
  s << "{\n  \"world\": " << quote(world) << ",\n  \"route\": " << quote(route)
    << ",\n  \"seed\": " << seed << ",\n  \"views\": [";
  for (size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    s << (i ? ",\n" : "\n") << "    {\"stop\": " << r.stop << ", \"view\": " << quote(r.view)
      << ", \"time_s\": " << Fixed(r.time_s, 4) << ", \"route_item\": " << r.item
      << ", \"kidnapped\": " << (r.kidnapped ? "true" : "false")
      << ", \"ground_truth\": {\"x\": " << Fixed(r.truth.x) << ", \"y\": " << Fixed(r.truth.y)
      << ", \"yaw\": " << Fixed(r.truth.yaw) << "}, \"odometry\": {\"x\": "
      << Fixed(r.odometry.x) << ", \"y\": " << Fixed(r.odometry.y)
      << ", \"yaw\": " << Fixed(r.odometry.yaw) << "}, \"nearest_place\": " << r.place
      << ", \"images\": " << quote(r.prefix) << "}";
  }
  s << "\n  ]\n}\n";
  return s.str();
}

}  // namespace

void AddDriveCommand(CLI::App& app) {
  struct Args {
    std::string world, route, out, options;
    uint64_t seed = 0;
    float light_level = 1.0f;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "drive", "Drive the simulated iRobot Create along a route, running the four-view capture "
               "routine at every stop; writes images per stop and a pose table");
  cmd->add_option("--world", args->world, "world name (assets/hallways/NAME), directory or mesh file")
      ->required();
  cmd->add_option("--route", args->route, "route YAML (start, step_m, waypoints, kidnap)")
      ->required();
  cmd->add_option("--out", args->out, "output directory (created)")->required();
  cmd->add_option("--options", args->options,
                  "options YAML with sections robot, odometry, mount, motion, capture, renderer");
  cmd->add_option("--seed", args->seed, "seed of odometry and sensor noise (same seed -> same run)");
  cmd->add_option("--light-level", args->light_level, "light level multiplier, [0, 4]");
  cmd->callback([args] {
    // Inputs first: every bad file fails before anything is written.
    const sim::Route route = sim::LoadRoute(args->route);
    const DriveConfig config = LoadDriveConfig(args->options);
    if (const std::string e = config.mount.Validate(); !e.empty())
      throw std::runtime_error("drive: mount: " + e);
    const sim::World world = sim::LoadWorld(args->world);

    // The robot in the world's static collision (doors as built), and the renderer.
    sim::CreateSim robot(sim::StaticCollision(world, {}), config.robot, config.odometry,
                         route.start, args->seed);
    sim::Renderer renderer(world, config.renderer);
    sim::WorldState state;
    state.light_level = args->light_level;

    const fs::path out(args->out);
    fs::create_directories(out);
    std::vector<Row> rows;
    sim::RouteEvent current;
    fs::path stop_dir;

    // Before each stop: its directory. At each view: render from the true pose, write, log.
    auto on_stop = [&](const sim::RouteEvent& e) {
      current = e;
      char name[32];
      std::snprintf(name, sizeof name, "stop_%03d", e.stop);
      stop_dir = out / name;
      fs::create_directories(stop_dir);
    };
    auto take_view = [&](sim::View view, const sim::CreateSim& r) {
      const glm::mat4 X_WR = r.X_WR();
      const uint64_t view_seed = args->seed * 1000003ULL + static_cast<uint64_t>(current.stop) * 4 +
                                 static_cast<uint64_t>(view);
      const sim::Views v = renderer.Capture(sim::WebcamPose(config.mount, X_WR),
                                            sim::DepthCameraPose(config.mount, X_WR), state,
                                            view_seed);
      const std::string base = sim::ToString(view);
      if (!v.rgb_hi.empty()) WritePng(stop_dir / (base + "_hi.png"), v.rgb_hi);
      WritePng(stop_dir / (base + ".png"), v.rgb);
      WritePng(stop_dir / (base + "_depth.png"), v.depth_mm);
      WritePng(stop_dir / (base + "_labels.png"), v.labels);
      Row row;
      row.stop = current.stop;
      row.view = base;
      row.time_s = r.Time();
      row.item = current.item;
      row.kidnapped = current.kidnapped;
      row.truth = r.TruePose_W();
      row.odometry = r.OdometryPose();
      row.place = world.truth.NearestPlace(row.truth.x, row.truth.y);
      row.prefix = stop_dir.filename().string() + "/" + base;
      rows.push_back(row);
    };
    const sim::RouteResult result =
        sim::RunRoute(robot, route, config.motion, config.capture, on_stop, take_view);

    // The fully expanded run (every option, the route) beside its results, then the table,
    // written last so its presence means the run completed.
    YAML::Node saved(YAML::NodeType::Map);
    saved["world"] = args->world;
    saved["route_file"] = args->route;
    saved["options_file"] = args->options;
    saved["seed"] = args->seed;
    saved["light_level"] = args->light_level;
    saved["route"] = sim::ToYaml(route);
    saved["robot"] = sim::ToYaml(config.robot);
    saved["odometry"] = sim::ToYaml(config.odometry);
    saved["mount"] = sim::ToYaml(config.mount);
    saved["motion"] = sim::ToYaml(config.motion);
    saved["capture"] = sim::ToYaml(config.capture);
    YAML::Emitter emitter;
    emitter << saved;
    WriteFileAtomically(out / "drive.yaml", std::string(emitter.c_str()) + "\n");
    WriteFileAtomically(out / "poses.csv", Csv(rows));
    WriteFileAtomically(out / "poses.json", Json(rows, args->world, args->route, args->seed));
    std::printf("drive: %d stops, %zu views, %d blocked legs, %.1f s simulated -> %s\n",
                result.stops, rows.size(), result.blocked_legs, result.seconds,
                out.string().c_str());
  });
}
