#include "testbed/runner.h"

#include <chrono>
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "sim/render/renderer.h"
#include "sim/robot_create/behaviours.h"
#include "sim/world/load.h"
#include "splintr/errors.h"
#include "splintr/io.h"
#include "splintr/scene.h"
#include "splintr/slam/graphviz.h"
#include "splintr/slam/store.h"

namespace testbed {
namespace {

namespace fs = std::filesystem;

int ViewIndex(const std::string& name) {
  if (name == "front") return static_cast<int>(sim::View::kFront);
  if (name == "left") return static_cast<int>(sim::View::kLeft);
  if (name == "back") return static_cast<int>(sim::View::kBack);
  return static_cast<int>(sim::View::kRight);
}

// Simulator errors arrive as std::runtime_error; they are bad input of the scenario.
template <typename F>
auto AsInput(const std::string& what, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const splintr::InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw splintr::InputError(what, "", "", e.what());
  }
}

}  // namespace

RunResult RunScenario(const Scenario& s, const RunOptions& o) {
  // The world, the robot and the cameras.
  const sim::World world = AsInput(s.world, [&] { return sim::LoadWorld(s.world); });
  const sim::Route route = AsInput(s.route, [&] { return sim::LoadRoute(s.route); });
  sim::RendererOptions render_options;
  render_options.webcam.high_res = s.high_resolution;
  sim::Renderer renderer(world, render_options);
  const sim::CameraMountOptions mount;
  sim::CreateSim robot(sim::StaticCollision(world, {}), sim::CreateOptions{}, sim::OdometryOptions{}, route.start,
                       static_cast<uint64_t>(s.seed));

  // The output folder: the expanded scenario first, beside everything else.
  std::error_code ec;
  fs::create_directories(fs::path(o.out_dir) / "frames", ec);
  if (ec) throw splintr::InputError(o.out_dir, "", "", "cannot create output directory: " + ec.message());
  const fs::path out(o.out_dir);
  splintr::WriteFileAtomic((out / "scenario.yaml").string(), s.ToYaml());
  fs::remove(out / "map.db", ec);
  splintr::slam::MapStore store((out / "map.db").string(), splintr::slam::MapStore::Mode::kReadWrite, s.splintr.core);
  store.SetMeta("scenario", s.ToYaml());
  const splintr::slam::FingerprintSimilarity similarity(s.splintr.core);
  splintr::slam::SlamState state;

  // Which views feed SPLINTR, and which of the routine's four views completes a step.
  std::vector<int> wanted;
  for (const std::string& v : s.views) wanted.push_back(ViewIndex(v));
  int last_view = 0;
  for (int v : wanted) last_view = std::max(last_view, v);

  RunResult result;
  std::vector<splintr::slam::Event> events;
  // Stage timings, summed over the steps (ms), in first-seen order.
  std::vector<std::pair<std::string, double>> stage_ms;
  auto add_ms = [&stage_ms](const std::string& stage, double ms) {
    for (auto& [name, total] : stage_ms) {
      if (name == stage) {
        total += ms;
        return;
      }
    }
    stage_ms.emplace_back(stage, ms);
  };
  using Clock = std::chrono::steady_clock;
  auto ms_since = [](Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); };
  std::vector<cv::Mat> lo(4), hi(4);
  StepTruth current;
  int stop = -1;
  bool done = false;
  const auto t0 = std::chrono::steady_clock::now();
  auto on_stop = [&](const sim::RouteEvent& e) {
    stop = e.stop;
    current = StepTruth{};
    current.stop = e.stop;
    current.kidnapped = e.kidnapped;
  };
  auto take_view = [&](sim::View view, const sim::CreateSim& r) {
    if (done) return;
    const int v = static_cast<int>(view);
    if (view == sim::View::kFront) {
      // The stop's ground truth: where the robot stands, facing forward.
      const sim::Pose2 p = r.TruePose_W();
      current.x = p.x;
      current.y = p.y;
      current.yaw = p.yaw;
      current.place = world.truth.NearestPlace(p.x, p.y);
    }
    if (std::find(wanted.begin(), wanted.end(), v) != wanted.end()) {
      const glm::mat4 X_WR = r.X_WR();
      const uint64_t seed = static_cast<uint64_t>(s.seed) * 1000003ull + static_cast<uint64_t>(stop) * 4 + v;
      const auto t_render = Clock::now();
      sim::Views views = renderer.Capture(sim::WebcamPose(mount, X_WR), sim::DepthCameraPose(mount, X_WR), {}, seed);
      add_ms("render", ms_since(t_render));
      lo[v] = views.rgb;
      hi[v] = views.rgb_hi;
    }
    if (v != last_view) return;
    // All the wanted views are in: one SPLINTR step.
    splintr::Scene scene;
    for (int w : wanted) scene.views.push_back({lo[w], s.high_resolution ? hi[w] : cv::Mat()});
    const int step = state.belief.step + 1;
    std::string thumb;
    if (o.frames) {
      for (size_t k = 0; k < wanted.size(); ++k) {
        char name[64];
        std::snprintf(name, sizeof(name), "frames/step_%03d_%s.png", step, s.views[k].c_str());
        cv::imwrite((out / name).string(), lo[wanted[k]]);
        if (k == 0) thumb = name;
      }
    }
    std::vector<std::pair<std::string, double>> ridge_ms;
    const splintr::Fingerprint fp = s.splintr.core.Extract(scene, &ridge_ms);
    for (const auto& [stage, ms] : ridge_ms) add_ms(stage, ms);
    const auto t_slam = Clock::now();
    const splintr::slam::Event e = splintr::slam::Step(s.splintr.slam, similarity, &state, fp, thumb);
    store.Commit(state, e);
    add_ms("slam", ms_since(t_slam));
    events.push_back(e);
    current.step = step;
    result.truth.push_back(current);
    if (o.progress) {
      const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::fprintf(stderr, "step %d (stop %d): %s node %d  [%.1f s/step]\n", step, stop,
                   splintr::slam::DecisionName(e.decision), e.node, dt / (step + 1));
    }
    if (s.max_stops > 0 && step + 1 >= s.max_stops) done = true;
  };
  sim::RunRoute(robot, route, sim::MotionOptions{}, sim::CaptureOptions{}, on_stop, take_view);

  // Events, ground truth, the map pictures and the score.
  std::string event_lines, truth;
  for (const std::string& l : store.EventLines()) event_lines += l + "\n";
  for (const StepTruth& t : result.truth) {
    truth += nlohmann::json{{"step", t.step}, {"stop", t.stop}, {"x", t.x}, {"y", t.y}, {"yaw", t.yaw},
                            {"place", t.place}, {"kidnapped", t.kidnapped}}
                 .dump() +
             "\n";
  }
  splintr::WriteFileAtomic((out / "events.jsonl").string(), event_lines);
  splintr::WriteFileAtomic((out / "truth.jsonl").string(), truth);
  splintr::slam::WriteDot(state, (out / "map.dot").string());
  splintr::slam::RenderDot((out / "map.dot").string(), (out / "map.svg").string(), "svg");
  result.score = ScoreRun(state, result.truth, s.score, events, world.truth.edges);
  nlohmann::json j;
  result.score.ToJson(&j);
  splintr::WriteFileAtomic((out / "score.json").string(), j.dump(2) + "\n");
  nlohmann::json timing = nlohmann::json::object();
  const double steps = std::max<size_t>(1, result.truth.size());
  for (const auto& [stage, ms] : stage_ms) {
    result.timing.push_back({stage, ms / 1000.0 / steps});
    timing[stage] = ms / 1000.0 / steps;
  }
  splintr::WriteFileAtomic((out / "timing.json").string(), nlohmann::json{{"seconds_per_step", timing}}.dump(2) + "\n");
  return result;
}

}  // namespace testbed
