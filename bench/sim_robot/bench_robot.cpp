// bench_robot: speed of the Bullet Create. Prints a markdown table of
//  - physics steps per second (open tiled floor; and the world's own static mesh),
//  - wall-clock seconds per four-view capture routine, physics only and with rendering
//    (webcam 1600x1200 -> 640x480 + Kinect depth + labels per view).
// Usage: bench_robot [WORLD]   (default boyd_floor1, falling back to aliasing_corridor)
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "bench_args.h"
#include "common/process.h"
#include "sim/render/renderer.h"
#include "sim/robot_create/behaviours.h"
#include "sim/robot_create/create.h"
#include "sim/world/load.h"

namespace {

using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// A 20 m x 20 m floor of 1 m tiles (800 triangles), like a world mesh's floor.
sim::CollisionTriangles TiledFloor() {
  sim::CollisionTriangles t;
  const int n = 20;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) t.vertices_W.push_back({i - 10.0f, j - 10.0f, 0.0f});
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const uint32_t a = i * (n + 1) + j, b = a + n + 1;
      for (uint32_t k : {a, b, b + 1, a, b + 1, a + 1}) t.indices.push_back(k);
    }
  return t;
}

struct Row {
  std::string what;
  std::string value;
  std::string note;
};

// Drives a circle for `sim_seconds`; returns physics steps per wall-clock second.
double StepsPerSecond(const sim::CollisionTriangles& statics, const sim::Pose2& start,
                      double sim_seconds) {
  sim::CreateSim robot(statics, sim::CreateOptions{}, sim::OdometryOptions{}, start, 1);
  robot.Drive(0.2, 0.4);
  const auto t0 = Clock::now();
  robot.Run(sim_seconds);
  return robot.PhysicsSteps() / Since(t0);
}

}  // namespace

namespace {
int Measure(const std::string& name, const sim::World& world);
}  // namespace

int main(int argc, char** argv) {
  common::TuneAllocator();
  const bench::Args args("bench_robot", "[WORLD]  (default boyd_floor1, else aliasing_corridor)");
  args.HelpIfAsked(argc, argv);
  if (argc > 2) args.Fail("at most one argument (WORLD)");
  if (argc > 1 && argv[1][0] == '-') args.Unknown(argv[1]);
  return bench::Run("bench_robot", [&] {
    // The world first: a name that does not load is an error before any measurement.
    std::string name = argc > 1 ? argv[1] : "boyd_floor1";
    sim::World world;
    try {
      world = sim::LoadWorld(name);
    } catch (const std::exception& e) {
      if (argc > 1) throw;
      std::fprintf(stderr, "bench_robot: %s not loadable (%s); using aliasing_corridor\n", name.c_str(), e.what());
      name = "aliasing_corridor";
      world = sim::LoadWorld(name);
    }
    return Measure(name, world);
  });
}

namespace {

int Measure(const std::string& name, const sim::World& world) {
  std::vector<Row> rows;
  char buf[128];

  // Physics steps per second, open floor.
  const sim::CollisionTriangles floor = TiledFloor();
  const double sps = StepsPerSecond(floor, sim::Pose2{}, 120.0);
  std::snprintf(buf, sizeof buf, "%.0f", sps);
  rows.push_back({"physics steps / s (tiled floor, 800 tris)", buf,
                  "real-time factor " + std::to_string(static_cast<int>(sps / 240.0)) + "x at 240 Hz"});

  // Capture routine, physics only.
  {
    sim::CreateSim robot(floor, sim::CreateOptions{}, sim::OdometryOptions{}, sim::Pose2{}, 1);
    const int n = 5;
    double simulated = 0.0;
    const auto t0 = Clock::now();
    for (int i = 0; i < n; ++i)
      simulated += sim::CaptureRoutine(robot, sim::CaptureOptions{}, sim::MotionOptions{},
                                       nullptr).seconds;
    std::snprintf(buf, sizeof buf, "%.4f", Since(t0) / n);
    char note[96];
    std::snprintf(note, sizeof note, "%.1f s simulated per routine (4 turns + 1 m)", simulated / n);
    rows.push_back({"s / capture routine, physics only", buf, note});
  }

  // The same on a real world, with rendering at every view.
  const sim::CollisionTriangles statics = sim::StaticCollision(world, {});
  const sim::Pose2 start = world.truth.places.empty()
      ? sim::Pose2{}
      : sim::Pose2{world.truth.places[0].x, world.truth.places[0].y, world.truth.places[0].yaw};
  const double sps_world = StepsPerSecond(statics, start, 30.0);
  std::snprintf(buf, sizeof buf, "%.0f", sps_world);
  rows.push_back({"physics steps / s (" + name + ", " +
                      std::to_string(statics.indices.size() / 3) + " tris)",
                  buf, "turning circles at a place"});
  {
    sim::CreateSim robot(statics, sim::CreateOptions{}, sim::OdometryOptions{}, start, 1);
    sim::Renderer renderer(world, sim::CameraConfig::Webcam(), sim::CameraConfig::Kinect());
    const sim::WorldState state;
    double render_s = 0.0;
    auto take = [&](sim::View v, const sim::CreateSim& r) {
      const auto t = Clock::now();
      renderer.CaptureAt(r.X_WR(), state, static_cast<uint64_t>(v));
      render_s += Since(t);
    };
    const int n = 3;
    sim::CaptureOptions capture;
    capture.advance_m = 0.0;  // stay at the place (the world may be narrow)
    const auto t0 = Clock::now();
    for (int i = 0; i < n; ++i) sim::CaptureRoutine(robot, capture, sim::MotionOptions{}, take);
    std::snprintf(buf, sizeof buf, "%.3f", Since(t0) / n);
    char note[96];
    std::snprintf(note, sizeof note, "of which rendering 4 views: %.3f s", render_s / n);
    rows.push_back({"s / capture routine, with rendering (" + name + ")", buf, note});
  }

  // The table.
  std::printf("| measurement | value | note |\n|---|---|---|\n");
  for (const Row& r : rows)
    std::printf("| %s | %s | %s |\n", r.what.c_str(), r.value.c_str(), r.note.c_str());
  return 0;
}

}  // namespace
