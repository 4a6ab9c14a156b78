// Renderer throughput on the default world: frames per second for the 640x480 set
// (RGB + depth + labels, rendered directly at 640x480), the full 1600x1200 capture
// (downsampled, plus depth and labels) and depth only, with the ideal pinhole; then the
// 1600x1200 capture through the C910 webcam model (sim/render/webcam_model.h): its defaults,
// and every stage on while turning. Prints a markdown table; the "downsample / webcam model"
// column is the model's whole cost per frame when it is on.
// Then where the 640x480 set's time goes: the same set with the furniture models (plan props of
// kind `model`, sweethome3d-furniture) hidden, the triangles per kind of mesh, and the
// light-baking subdivision trade-off.
// Usage: bench_render [frames_per_row=60] [world=boyd_floor1] [rows=9]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <set>
#include <string>
#include <thread>

#include "common/process.h"
#include "sim/render/renderer.h"
#include "sim/robot_create/create.h"
#include "sim/world/load.h"

namespace {

double Fps(int frames, const std::function<void(int)>& f) {
  f(0);  // warm-up
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < frames; ++i) f(i);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return frames / s;
}

}  // namespace

// A positive integer argument, or a usage line and exit 2.
int PositiveArg(const char* arg, const char* what) {
  char* end = nullptr;
  const long v = std::strtol(arg, &end, 10);
  if (end == arg || *end != '\0' || v < 1 || v > 1000000) {
    std::fprintf(stderr, "bench_render: %s must be an integer in [1, 1000000], got '%s' "
                         "(usage: bench_render [frames_per_row=60] [world=boyd_floor1] [rows=9])\n", what, arg);
    std::exit(2);
  }
  return static_cast<int>(v);
}

int main(int argc, char** argv) {
  common::TuneAllocator();
  if (argc > 1 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    std::printf("usage: bench_render [frames_per_row=60] [world=boyd_floor1] [rows=9]\n");
    return 0;
  }
  if (argc > 4) {
    std::fprintf(stderr, "bench_render: at most three arguments (frames_per_row, world, rows)\n");
    return 2;
  }
  const int frames = argc > 1 ? PositiveArg(argv[1], "frames_per_row") : 60;
  const std::string name = argc > 2 ? argv[2] : "boyd_floor1";
  int rows_left = argc > 3 ? PositiveArg(argv[3], "rows") : 9;
  float light_sample = sim::RendererOptions{}.light_sample_m;
  sim::World world;
  try {
    world = sim::LoadWorld(name);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_render: %s\n", e.what());
    return 2;
  }
  // The furniture models' meshes (props of kind `model`), to hide them in one row.
  std::set<int> model_labels;
  for (const auto& p : world.truth.props)
    if (p.kind == "model") model_labels.insert(p.label);
  auto is_model = [&](const sim::Mesh& m) { return m.label != 0 && model_labels.count(m.label) > 0; };
  // Poses: every place, looking left and right of the corridor direction.
  std::vector<glm::mat4> bases;
  for (const auto& p : world.truth.places)
    for (double turn : {M_PI / 2, -M_PI / 2}) bases.push_back(sim::ToMat4(sim::Pose2{p.x, p.y, p.yaw + turn}));
  const char* lp = std::getenv("LP_NUM_THREADS");
  std::printf("world %s, %zu triangles over %zu meshes, %zu poses, %d frames per row, %u hardware threads, LP_NUM_THREADS=%s\n\n",
              name.c_str(), [&] { size_t n = 0; for (auto& m : world.meshes) n += m.indices.size() / 3; return n; }(),
              world.meshes.size(), bases.size(), frames, std::thread::hardware_concurrency(), lp ? lp : "(unset)");
  // Other processes share the machine: print the load so the numbers can be judged.
  std::string load;
  std::getline(std::ifstream("/proc/loadavg"), load);
  std::printf("load average at start: %s\n\n", load.c_str());
  std::printf("| capture | noise | fps | ms/frame | colour draw | colour read | downsample+noise / webcam model | depth draw | depth read | Kinect model |\n"
              "|---|---|---|---|---|---|---|---|---|---|\n");
  // The webcam: the ideal pinhole, the C910 model's defaults, or every stage of it on.
  enum class Model { kIdeal, kC910, kEverything };
  const sim::World* drawn = &world;
  auto row = [&](const char* what, bool hi, bool noise, bool depth_only, Model model = Model::kIdeal) {
    if (rows_left-- <= 0) return;
    sim::RendererOptions o;
    o.light_sample_m = light_sample;
    sim::CameraConfig webcam = model == Model::kIdeal ? sim::CameraConfig::IdealWebcam() : sim::CameraConfig::Webcam();
    sim::CameraConfig depth = sim::CameraConfig::Kinect();
    webcam.color.high_res = hi;
    depth.depth.noise = noise;
    if (model == Model::kIdeal) webcam.color.noise_sigma = noise ? 2.0 : 0.0;
    sim::CaptureMotion motion;  // at rest: no blur
    if (model == Model::kEverything) {
      webcam.color.sensor_model.auto_exposure.enabled = true;
      webcam.color.sensor_model.distortion = {.enabled = true, .k1 = -0.05, .k2 = 0.0, .undistort = true};
      motion.turn_rate_radps = 0.5;  // 4.6 px of blur at 640x480
    }
    sim::Renderer r(*drawn, webcam, depth, o);
    sim::RenderTimings sum;
    const double fps = Fps(frames, [&](int i) {
      const glm::mat4& X_WR = bases[static_cast<size_t>(i) % bases.size()];
      if (depth_only) r.RenderDepthAt(X_WR, {}, static_cast<uint64_t>(i));
      else r.CaptureAt(X_WR, {}, static_cast<uint64_t>(i), motion);
      motion.time_s += 3.0;  // (auto exposure: a capture stop's spacing)
      const auto& t = r.last_timings();
      sum.color_draw_ms += t.color_draw_ms, sum.color_read_ms += t.color_read_ms, sum.downsample_ms += t.downsample_ms;
      sum.depth_draw_ms += t.depth_draw_ms, sum.depth_read_ms += t.depth_read_ms, sum.kinect_ms += t.kinect_ms;
    });
    const double n = frames + 1;  // timed frames plus the warm-up
    auto ms = [&](double v) { return v / n; };
    std::printf("| %s | %s | %.1f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f |\n", what, noise ? "on" : "off", fps,
                1000.0 / fps, depth_only ? 0.0 : ms(sum.color_draw_ms), depth_only ? 0.0 : ms(sum.color_read_ms),
                depth_only ? 0.0 : ms(sum.downsample_ms), ms(sum.depth_draw_ms), ms(sum.depth_read_ms), ms(sum.kinect_ms));
    std::fflush(stdout);
  };
  row("640x480 RGB + depth + labels", false, false, false);
  row("640x480 RGB + depth + labels", false, true, false);
  row("1600x1200 RGB (+640x480 RGB, depth, labels)", true, false, false);
  row("1600x1200 RGB (+640x480 RGB, depth, labels)", true, true, false);
  row("640x480 depth only", false, false, true);
  row("640x480 depth only", false, true, true);
  row("1600x1200 RGB, C910 model (defaults)", true, true, false, Model::kC910);
  row("1600x1200 RGB, C910 model, AE + lens + undistort + blur", true, true, false, Model::kEverything);
  row("1600x1200 RGB, ideal pinhole (same run, for the ratio)", true, true, false, Model::kIdeal);
  // Where the 640x480 set's time goes: furniture models hidden (same poses), interleaved
  // with the full world so machine load affects both alike.
  sim::World no_models = world;
  size_t model_tris = 0, model_meshes = 0, all_tris = 0;
  for (sim::Mesh& m : no_models.meshes) {
    if (!m.visible) continue;
    all_tris += m.indices.size() / 3;
    if (is_model(m)) {
      model_tris += m.indices.size() / 3;
      ++model_meshes;
      m.visible = false;
    }
  }
  // The per-pixel passes: specular shading (64 lights per fragment) off, and the decals
  // (multiply-blended stains, scuffs, dirt) hidden.
  sim::World no_specular = world;
  for (sim::Material& m : no_specular.materials) m.specular = 0.0f;
  sim::World no_decals = world;
  for (sim::Mesh& m : no_decals.meshes)
    if (m.material >= 0 && no_decals.materials[m.material].blend == sim::Material::Blend::kMultiply) m.visible = false;
  for (int rep = 0; rep < 2; ++rep) {
    rows_left = 4;
    drawn = &world;
    row("640x480 RGB + depth + labels, whole world", false, false, false);
    drawn = &no_models;
    row("640x480 RGB + depth + labels, furniture models hidden", false, false, false);
    drawn = &no_specular;
    row("640x480 RGB + depth + labels, specular shading off", false, false, false);
    drawn = &no_decals;
    row("640x480 RGB + depth + labels, decals hidden", false, false, false);
  }
  drawn = &world;
  // Light-baking subdivision trade-off, interleaved so machine load affects both alike.
  for (int rep = 0; rep < 2; ++rep)
    for (float edge : {0.5f, 1.0f, 2.0f, 100.0f}) {
      light_sample = edge;
      char what[96];
      std::snprintf(what, sizeof what, "640x480 set, light_sample_m = %.1f", edge);
      rows_left = 1;
      row(what, false, false, false);
    }
  std::printf("\nvisible triangles: %zu, of which furniture models %zu over %zu meshes (%.0f%%)\n", all_tris,
              model_tris, model_meshes, all_tris ? 100.0 * model_tris / all_tris : 0.0);
  std::getline(std::ifstream("/proc/loadavg"), load);
  std::printf("\nload average at end: %s\n", load.c_str());
  return 0;
}
