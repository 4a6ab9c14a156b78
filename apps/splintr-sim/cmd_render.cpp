// `splintr-sim render --world W (--pose X,Y,YAW | --place ID) --out DIR [--config FILE]`: one
// capture from a robot base pose X_WR (sim::ToMat4, the pose function runs and drives use, so
// a run or drive at the same pose gives the same frames), through the webcam and depth
// cameras of the robot configuration; writes rgb_hi.png, rgb.png, depth.png (16-bit mm),
// labels.png (16-bit) and surface.png (8-bit sim::SurfaceClass values: 0 other, 1 floor,
// 2 wall, 3 ceiling, 4 door, 5 fixture, 6 prop).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>

#include "commands.h"
#include "common/errors.h"
#include "common/format.h"
#include "sim/config/robot_config.h"
#include "sim/render/renderer.h"
#include "sim/robot_create/create.h"
#include "sim/world/load.h"

namespace fs = std::filesystem;

namespace {

// "X,Y,YAW" (metres, metres, radians) read exactly (strtod).
sim::Pose2 ParsePose(const std::string& text) {
  std::stringstream ss(text);
  sim::Pose2 p;
  char c1 = 0, c2 = 0;
  if (!(ss >> p.x >> c1 >> p.y >> c2 >> p.yaw) || c1 != ',' || c2 != ',' || !ss.eof())
    throw common::InputError("<argument>", "--pose", text, "expected X,Y,YAW (metres, metres, radians)");
  return p;
}

}  // namespace

void AddRenderCommand(CLI::App& app) {
  struct Args {
    std::string world, pose, out, config;
    int place = -1;
    uint64_t seed = 0;
    float light_level = 1.0f;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("render", "Render the webcam (1600x1200 and 640x480), Kinect depth, label and surface-class images from a robot base pose");
  cmd->add_option("--world", args->world, "world name (assets/hallways/NAME), directory or mesh file")->required();
  auto* pose = cmd->add_option("--pose", args->pose, "robot base pose X_WR as X,Y,YAW in the world frame (metres, radians)");
  auto* place = cmd->add_option("--place", args->place, "render from a ground-truth place id (its pose)");
  pose->excludes(place);
  cmd->add_option("--out", args->out, "output directory")->required();
  cmd->add_option("--config,--options", args->config,
                  "robot configuration YAML (see `splintr-sim config --dump`); its webcam, depth and renderer are used");
  cmd->add_option("--seed", args->seed, "noise seed (same pose + seed -> identical images)");
  cmd->add_option("--light-level", args->light_level, "light level multiplier, [0, 4]")->check(CLI::Range(0.0f, 4.0f));
  cmd->callback([args] {
    if (args->pose.empty() && args->place < 0) {
      throw common::InputError("<argument>", "--pose", "", "give --pose X,Y,YAW or --place ID");
    }
    // Inputs first: a bad file fails before anything is written.
    const sim::RobotConfig config = sim::LoadRobotConfig(args->config);
    const sim::World world = sim::LoadWorld(args->world);
    sim::Pose2 X_WR;
    if (!args->pose.empty()) {
      X_WR = ParsePose(args->pose);
    } else {
      const sim::Place* p = nullptr;
      for (const auto& q : world.truth.places) if (q.id == args->place) p = &q;
      if (!p) throw common::InputError("<argument>", "--place", std::to_string(args->place), "no such place in " + world.name);
      X_WR = sim::Pose2{p->x, p->y, p->yaw};
    }
    sim::WorldState state;
    state.light_level = args->light_level;
    sim::Renderer renderer(world, config.webcam, config.depth, config.renderer);
    const sim::Views v = renderer.CaptureAt(sim::ToMat4(X_WR), state, args->seed);
    std::error_code ec;
    fs::create_directories(args->out, ec);
    if (ec) throw common::InputError(args->out, "--out", "", "cannot create the directory: " + ec.message());
    const fs::path out(args->out);
    if (!v.rgb_hi.empty()) sim::WritePng((out / "rgb_hi.png").string(), v.rgb_hi);
    sim::WritePng((out / "rgb.png").string(), v.rgb);
    sim::WritePng((out / "depth.png").string(), v.depth_mm);
    sim::WritePng((out / "labels.png").string(), v.labels);
    sim::WritePng((out / "surface.png").string(), v.surface);
    std::printf("rendered %s at (%s, %s, %s) nearest place %d -> %s\n", world.name.c_str(),
                common::FormatFixed(X_WR.x).c_str(), common::FormatFixed(X_WR.y).c_str(),
                common::FormatFixed(X_WR.yaw).c_str(), world.truth.NearestPlace(X_WR.x, X_WR.y), args->out.c_str());
  });
}
