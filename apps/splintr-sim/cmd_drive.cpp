// `splintr-sim drive --world W --route ROUTE.yaml --out DIR [--config FILE]`: drives the Bullet
// Create along a scripted route, runs the thesis's four-view capture routine (§5.2.6) at every
// stop and writes, per stop, the four webcam views at both resolutions, their Kinect depth,
// label and surface-class images, plus a table (poses.csv, poses.json) of ground-truth poses, odometry poses and
// the nearest ground-truth place of every view, and drive.yaml with the run's arguments, the
// route and the fully expanded robot configuration (sim::RobotConfig). Every file is written
// atomically (common::WriteFileAtomic). Errors are thrown and reported once by main (one
// line, exit 2).
#include <climits>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "common/errors.h"
#include "common/file.h"
#include "common/format.h"
#include "sim/config/robot_config.h"
#include "sim/render/renderer.h"
#include "sim/robot_create/behaviours.h"
#include "sim/robot_create/create.h"
#include "sim/robot_create/route.h"
#include "sim/world/load.h"

namespace fs = std::filesystem;

namespace {

// A run as saved in drive.yaml: the command's arguments, the route and the robot's whole
// configuration at the top level, so a drive.yaml is also a --config (its run keys ignored).
struct DriveRun {
  std::string world, route_file, config_file;
  int seed = 0;
  float light_level = 1.0f;
  sim::Route route;
  sim::RobotConfig config;
  void Visit(common::OptionsVisitor& v) {
    v.Field("world", &world, "--world");
    v.Field("route_file", &route_file, "--route");
    v.Field("config_file", &config_file, "--config (\"\" = defaults)");
    v.Field("seed", &seed, "--seed: odometry and sensor noise");
    v.Field("light_level", &light_level, "--light-level");
    v.Section("route", "the route as read", [this](common::OptionsVisitor& s) { route.Visit(s); });
    config.Visit(v);
  }
};
const std::vector<std::string> kRunKeys = {"world", "route_file", "config_file", "seed", "light_level", "route"};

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

std::string Csv(const std::vector<Row>& rows) {
  using common::FormatFixed;
  std::ostringstream s;
  s << "stop,view,time_s,route_item,kidnapped,gt_x,gt_y,gt_yaw,odom_x,odom_y,odom_yaw,"
       "nearest_place,rgb_hi,rgb,depth,labels,surface\n";
  for (const Row& r : rows)
    s << r.stop << ',' << r.view << ',' << FormatFixed(r.time_s, 4) << ',' << r.item << ','
      << (r.kidnapped ? 1 : 0) << ',' << FormatFixed(r.truth.x, 6) << ',' << FormatFixed(r.truth.y, 6) << ','
      << FormatFixed(r.truth.yaw, 6) << ',' << FormatFixed(r.odometry.x, 6) << ',' << FormatFixed(r.odometry.y, 6)
      << ',' << FormatFixed(r.odometry.yaw, 6) << ',' << r.place << ',' << r.prefix << "_hi.png," << r.prefix
      << ".png," << r.prefix << "_depth.png," << r.prefix << "_labels.png," << r.prefix
      << "_surface.png\n";
  return s.str();
}

// Poses at full (round-trip) precision: `render --pose` of a ground-truth pose read from
// here renders the very frame the drive took.
nlohmann::ordered_json Json(const std::vector<Row>& rows, const DriveRun& run) {
  auto pose = [](const sim::Pose2& p) { return nlohmann::ordered_json{{"x", p.x}, {"y", p.y}, {"yaw", p.yaw}}; };
  nlohmann::ordered_json views = nlohmann::ordered_json::array();
  for (const Row& r : rows) {
    views.push_back({{"stop", r.stop}, {"view", r.view}, {"time_s", r.time_s}, {"route_item", r.item},
                     {"kidnapped", r.kidnapped}, {"ground_truth", pose(r.truth)}, {"odometry", pose(r.odometry)},
                     {"nearest_place", r.place}, {"images", r.prefix}});
  }
  return {{"world", run.world}, {"route", run.route_file}, {"seed", run.seed}, {"views", views}};
}

}  // namespace

void AddDriveCommand(CLI::App& app) {
  struct Args {
    std::string world, route, out, config;
    int seed = 0;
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
  cmd->add_option("--config,--options", args->config,
                  "robot configuration YAML (see `splintr-sim config --dump`; a saved drive.yaml works too)");
  cmd->add_option("--seed", args->seed, "seed of odometry and sensor noise (same seed -> same run)")
      ->check(CLI::Range(0, INT_MAX));
  cmd->add_option("--light-level", args->light_level, "light level multiplier, [0, 4]")->check(CLI::Range(0.0f, 4.0f));
  cmd->callback([args] {
    // Inputs first: every bad file fails before anything is written.
    DriveRun run;
    run.world = args->world;
    run.route_file = args->route;
    run.config_file = args->config;
    run.seed = args->seed;
    run.light_level = args->light_level;
    run.route = sim::LoadRoute(args->route);
    run.config = sim::LoadRobotConfig(args->config, kRunKeys);
    const sim::RobotConfig& config = run.config;
    const sim::World world = sim::LoadWorld(args->world);

    // The robot in the world's static collision (doors as built), and the renderer.
    sim::CreateSim robot(sim::StaticCollision(world, {}), config.robot, config.odometry, run.route.start,
                         static_cast<uint64_t>(run.seed));
    sim::Renderer renderer(world, config.webcam, config.depth, config.renderer);
    sim::WorldState state;
    state.light_level = run.light_level;

    const fs::path out(args->out);
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec) throw common::InputError(args->out, "--out", "", "cannot create the directory: " + ec.message());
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
      const uint64_t view_seed = static_cast<uint64_t>(run.seed) * 1000003ULL +
                                 static_cast<uint64_t>(current.stop) * 4 + static_cast<uint64_t>(view);
      const sim::Views v = renderer.CaptureAt(r.X_WR(), state, view_seed, r.CameraMotion());
      const std::string base = sim::ToString(view);
      if (!v.rgb_hi.empty()) sim::WritePng((stop_dir / (base + "_hi.png")).string(), v.rgb_hi);
      sim::WritePng((stop_dir / (base + ".png")).string(), v.rgb);
      sim::WritePng((stop_dir / (base + "_depth.png")).string(), v.depth_mm);
      sim::WritePng((stop_dir / (base + "_labels.png")).string(), v.labels);
      sim::WritePng((stop_dir / (base + "_surface.png")).string(), v.surface);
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
        sim::RunRoute(robot, run.route, config.motion, config.capture, on_stop, take_view);

    // The fully expanded run beside its results, then the table, written last so its
    // presence means the run completed.
    common::WriteFileAtomic((out / "drive.yaml").string(),
                            "# splintr-sim drive: the run's arguments, route and robot configuration, fully expanded\n" +
                                common::DumpYaml([&run](common::OptionsVisitor& v) { run.Visit(v); }));
    common::WriteFileAtomic((out / "poses.csv").string(), Csv(rows));
    common::WriteFileAtomic((out / "poses.json").string(), Json(rows, run).dump(2) + "\n");
    std::printf("drive: %d stops, %zu views, %d blocked legs, %.1f s simulated -> %s\n",
                result.stops, rows.size(), result.blocked_legs, result.seconds,
                out.string().c_str());
  });
}
