// `splintr-sim render --world W (--pose X,Y,YAW | --place ID) --out DIR`: one capture from a
// robot base pose; writes rgb_hi.png, rgb.png, depth.png (16-bit mm) and labels.png (16-bit).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <yaml-cpp/yaml.h>

#include "commands.h"
#include "sim/render/renderer.h"
#include "sim/world/load.h"

namespace fs = std::filesystem;

namespace {

// Writes a PNG via a temporary name renamed into place.
void WritePng(const fs::path& path, const cv::Mat& img) {
  const fs::path tmp = path.parent_path() / (".tmp_" + path.filename().string());
  if (!cv::imwrite(tmp.string(), img)) throw std::runtime_error(path.string() + ": (file): cannot write");
  fs::rename(tmp, path);
}

}  // namespace

void AddRenderCommand(CLI::App& app) {
  struct Args {
    std::string world, pose, out, options;
    int place = -1;
    uint64_t seed = 0;
    float light_level = 1.0f;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("render", "Render the webcam (1600x1200 and 640x480), Kinect depth and label images from a robot base pose");
  cmd->add_option("--world", args->world, "world name (assets/hallways/NAME), directory or mesh file")->required();
  auto* pose = cmd->add_option("--pose", args->pose, "robot base pose X,Y,YAW in the world frame (metres, radians)");
  auto* place = cmd->add_option("--place", args->place, "render from a ground-truth place id (its pose)");
  pose->excludes(place);
  cmd->add_option("--out", args->out, "output directory")->required();
  cmd->add_option("--options", args->options, "renderer options YAML (webcam/depth/mount sections)");
  cmd->add_option("--seed", args->seed, "noise seed (same pose + seed -> identical images)");
  cmd->add_option("--light-level", args->light_level, "light level multiplier, [0, 4]")->check(CLI::Range(0.0f, 4.0f));
  cmd->callback([args] {
    if (args->pose.empty() && args->place < 0) throw std::runtime_error("render: give --pose X,Y,YAW or --place ID");
    const sim::World world = sim::LoadWorld(args->world);
    // Base pose from --pose or the place.
    double x = 0, y = 0, yaw = 0;
    if (!args->pose.empty()) {
      std::stringstream ss(args->pose);
      char c1 = 0, c2 = 0;
      if (!(ss >> x >> c1 >> y >> c2 >> yaw) || c1 != ',' || c2 != ',' || !ss.eof())
        throw std::runtime_error("render: --pose: expected X,Y,YAW (" + args->pose + ")");
    } else {
      const sim::Place* p = nullptr;
      for (const auto& q : world.truth.places) if (q.id == args->place) p = &q;
      if (!p) throw std::runtime_error("render: --place: no such place in " + world.name + " (" + std::to_string(args->place) + ")");
      x = p->x, y = p->y, yaw = p->yaw;
    }
    sim::RendererOptions opts;
    if (!args->options.empty()) {
      YAML::Node node;
      try {
        node = YAML::LoadFile(args->options);
      } catch (const YAML::Exception& e) {
        throw std::runtime_error(args->options + ": (yaml): " + e.what());
      }
      try {
        opts = sim::RendererOptionsFromYaml(node);
      } catch (const std::exception& e) {
        throw std::runtime_error(args->options + ": " + e.what());
      }
    }
    sim::WorldState state;
    state.light_level = args->light_level;
    sim::Renderer renderer(world, opts);
    const glm::mat4 X_WB = sim::BasePose(x, y, yaw);
    const sim::Views v = renderer.Capture(X_WB * opts.mount.X_BC(), X_WB * opts.mount.X_BD(), state, args->seed);
    std::error_code ec;
    fs::create_directories(args->out, ec);
    if (ec) throw std::runtime_error(args->out + ": (directory): cannot create: " + ec.message());
    if (!v.rgb_hi.empty()) WritePng(fs::path(args->out) / "rgb_hi.png", v.rgb_hi);
    WritePng(fs::path(args->out) / "rgb.png", v.rgb);
    WritePng(fs::path(args->out) / "depth.png", v.depth_mm);
    WritePng(fs::path(args->out) / "labels.png", v.labels);
    std::printf("rendered %s at (%.3f, %.3f, %.3f) nearest place %d -> %s\n", world.name.c_str(), x, y, yaw,
                world.truth.NearestPlace(x, y), args->out.c_str());
  });
}
