#include "testbed/runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <future>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "common/errors.h"
#include "common/file.h"
#include "common/json.h"
#include "drivers.h"
#include "events.h"
#include "pipeline.h"
#include "sim/render/renderer.h"
#include "sim/robot_create/behaviours.h"
#include "sim/robot_create/route.h"
#include "sim/world/load.h"
#include "splintr/fingerprint.h"
#include "splintr/scene.h"
#include "splintr/slam/store.h"
#include "testbed/contact_sheet.h"
#include "testbed/report.h"

namespace testbed {
namespace internal {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double MsSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }
double SecondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

sim::Pose2 ToPose2(const Pose2D& p) { return sim::Pose2{p.x, p.y, p.yaw}; }

sim::View ViewOf(const std::string& name) {
  if (name == "front") return sim::View::kFront;
  if (name == "left") return sim::View::kLeft;
  if (name == "back") return sim::View::kBack;
  return sim::View::kRight;
}

// Simulator errors arrive as common::InputError already; any other exception while loading a
// scenario's inputs is bad input of that file too.
template <typename F>
auto AsInput(const std::string& what, F&& f) -> decltype(f()) {
  return common::AsInputError(what, std::forward<F>(f));
}

// One captured view the scenario uses (views.jsonl, docs/datasets.md §1): the true base pose X_WR and
// the odometry at its capture, and the simulated time of the capture.
struct ViewRecord {
  int step = 0, stop = 0;
  std::string view;
  double time_s = 0;          // sim::CreateSim::Time() at the capture, s
  sim::Pose2 X_WR, odometry;  // W, m / rad
  bool kidnapped = false;
};

std::string ViewLines(const std::vector<ViewRecord>& views) {
  auto pose = [](const sim::Pose2& p) { return nlohmann::ordered_json{{"x", p.x}, {"y", p.y}, {"yaw", p.yaw}}; };
  std::string out;
  for (const ViewRecord& v : views) {
    out += nlohmann::ordered_json{{"step", v.step},         {"stop", v.stop},
                                  {"view", v.view},         {"time_s", v.time_s},
                                  {"X_WR", pose(v.X_WR)},   {"odometry", pose(v.odometry)},
                                  {"kidnapped", v.kidnapped}}
               .dump() +
           "\n";
  }
  return out;
}

// Stage timings, summed over the steps (ms), in first-seen order.
class StageClock {
 public:
  void Add(const std::string& stage, double ms) {
    for (auto& [name, total] : stages_) {
      if (name == stage) {
        total += ms;
        return;
      }
    }
    stages_.emplace_back(stage, ms);
  }
  const std::vector<std::pair<std::string, double>>& stages() const { return stages_; }

 private:
  std::vector<std::pair<std::string, double>> stages_;
};

template <typename T>
T FromAttachment(const std::string& text, const std::string& source, const char* field) {
  try {
    return nlohmann::json::parse(text).get<T>();
  } catch (const std::exception& e) {
    throw common::InputError(source, std::string("attachments.") + field, "", std::string("corrupt: ") + e.what());
  }
}

// A step whose views are captured and whose fingerprint is being extracted in the background
// (while the robot drives to the next stop).
struct InFlight {
  int step = 0;
  StepTruth truth;
  std::string thumbnail;  // the first view's frame, relative to the run folder
  std::future<splintr::Fingerprint> fingerprint;
  std::shared_ptr<std::vector<std::pair<std::string, double>>> ridge_ms;  // written by the task
  std::shared_ptr<double> extract_ms;     // written by the task: its wall time
  double render_ms = 0;
  std::shared_ptr<const splintr::Scene> scene;  // kept for RunOptions::on_step only
};

// One run of a scenario: its state and its stages, in the order RunScenario calls them.
class ScenarioRun {
 public:
  ScenarioRun(const Scenario& s, const RunOptions& o) : s_(s), o_(o), t_start_(Clock::now()) {}

  // ---- Set up ------------------------------------------------------------------------
  // The world, the robot on its start pose, the cameras, and how it drives.
  void SetUpWorldAndRobot() {
    world_ = AsInput(s_.world, [&] { return sim::LoadWorld(s_.world); });
    CheckEvents(s_, world_);
    exploring_ = s_.explore.steps > 0;
    if (!exploring_) route_ = AsInput(s_.route, [&] { return sim::LoadRoute(s_.route); });
    const sim::Pose2 start = s_.start ? ToPose2(*s_.start) : route_.start;
    renderer_ = std::make_unique<sim::Renderer>(world_, s_.sim.webcam, s_.sim.depth, s_.sim.renderer);
    for (const sim::Door& d : world_.doors) world_state_.doors.push_back(d.state);
    world_state_.light_level = static_cast<float>(s_.light_level);
    robot_ = std::make_unique<sim::CreateSim>(
        AsInput(s_.world, [&] { return sim::StaticCollision(world_, world_state_.doors); }), s_.sim.robot,
        s_.sim.odometry, start, static_cast<uint64_t>(s_.seed));
    driver_ = exploring_ ? MakeExploreDriver(*robot_, *renderer_, s_.explore, s_.sim.motion, world_state_,
                                             static_cast<uint64_t>(s_.seed))
                         : MakeRouteDriver(*robot_, route_, s_.sim.motion);
    budget_ = exploring_ ? s_.explore.steps : EstimateStops(route_, start);
    if (s_.max_stops > 0) budget_ = std::min(budget_, s_.max_stops);
  }

  // The output folder with the expanded scenario, and the map store (a fresh one, or the
  // earlier run's on --resume, which must have been made by the same expanded scenario).
  void OpenOutput() {
    out_ = fs::path(o_.out_dir);
    std::error_code ec;
    fs::create_directories(out_, ec);
    if (ec) throw common::InputError(o_.out_dir, "", "", "cannot create output directory: " + ec.message());
    frames_ = o_.frames && s_.frames;
    if (frames_) fs::create_directories(out_ / "frames", ec);
    const std::string expanded = s_.ToYaml();
    db_ = (out_ / "map.db").string();
    if (o_.resume) {
      if (!fs::exists(db_)) throw common::InputError(db_, "", "", "--resume: no map of an earlier run here");
    } else {
      for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(db_ + suffix, ec);
    }
    store_ = std::make_unique<splintr::slam::MapStore>(db_, splintr::slam::MapStore::Mode::kReadWrite, s_.splintr.core,
                                                       s_.splintr.slam.store);
    if (o_.resume) {
      const std::optional<std::string> was = store_->Meta("scenario");
      if (!was || *was != expanded) {
        throw common::InputError(db_, "scenario", "",
                                 "--resume: this map was made by a different scenario (or other options); "
                                 "run into a new --out directory");
      }
    } else {
      store_->SetMeta("scenario", expanded);
    }
    common::WriteFileAtomic((out_ / "scenario.yaml").string(), expanded);
  }

  // SPLINTR, and the baselines that map the same fingerprints after the run.
  void SetUpPipelines() {
    splintr_ = MakeSplintrPipeline(s_.splintr.core);
    AttachIndex(&splintr_, s_.splintr.slam);
    for (const std::string& name : s_.baselines) {
      baselines_.push_back(MakeBaselinePipeline(s_.splintr.core, name, s_.splintr.slam));
      AttachIndex(&baselines_.back(), s_.splintr.slam);
    }
  }

  // --resume: the map, fingerprints, ground truth and retrievals the earlier run committed.
  void ResumeFromStore() {
    if (!o_.resume) return;
    splintr_.state = store_->Load();
    done_ = store_->StepCount();
    // The candidate index from the map, its BoW vectors from the store.
    if (splintr_.index) {
      splintr_.index = splintr::slam::BuildCandidateIndex(s_.splintr.slam, splintr_.state.map, store_->BowRecords(), db_);
    }
    const auto fps = store_->Attached("fingerprint");
    const auto truths = store_->Attached("truth");
    const auto retrievals = store_->Attached("retrieval");
    if (static_cast<int>(fps.size()) != done_ || static_cast<int>(truths.size()) != done_ ||
        static_cast<int>(retrievals.size()) != done_) {
      throw common::InputError(db_, "attachments", std::to_string(fps.size()),
                               "--resume: the map lacks the testbed's per-step data for its " + std::to_string(done_) +
                                   " steps (not written by splintr-sim run)");
    }
    for (int k = 0; k < done_; ++k) {
      inputs_.push_back(
          splintr::DecodeFingerprint(s_.splintr.core, fps[k].second, db_ + " (step " + std::to_string(k) + ")"));
      truth_.push_back(FromAttachment<StepTruth>(truths[k].second, db_, "truth"));
      splintr_.retrievals.push_back(FromAttachment<Retrieval>(retrievals[k].second, db_, "retrieval"));
    }
    committed_ = done_;
  }

  // ---- Per step ----------------------------------------------------------------------
  // One capture stop: events, drive, capture; then the previous step's SLAM step while this
  // step's fingerprint is extracted. Replayed steps (--resume) only drive. False when done.
  bool Step(int step) {
    if (s_.max_stops > 0 && step >= s_.max_stops) return false;
    if (exploring_ && step >= s_.explore.steps) return false;
    ApplyEvents(step);
    sim::RouteEvent stop;
    if (!driver_->Next(&stop)) return false;
    const bool replay = step < done_;
    StepTruth truth;
    truth.step = step;
    truth.stop = stop.stop;
    truth.kidnapped = stop.kidnapped;
    const std::vector<sim::Views> views = Capture(stop, replay, &truth);
    if (replay) {
      CheckReplay(step, truth);
      return true;
    }
    InFlight next = Fingerprint(step, truth, views);
    if (in_flight_) CommitStep(*in_flight_);
    in_flight_.emplace(std::move(next));
    return true;
  }

  // The last step in flight.
  void Flush() {
    if (in_flight_) CommitStep(*in_flight_);
    in_flight_.reset();
  }

  // ---- Finish ------------------------------------------------------------------------
  RunResult Finish() {
    RunResult result;
    result.resumed_steps = done_;
    common::WriteJsonLines((out_ / "truth.jsonl").string(), {truth_.begin(), truth_.end()});
    common::WriteFileAtomic((out_ / "views.jsonl").string(), ViewLines(views_));
    result.truth = truth_;
    result.score = ScoreSplintr();
    std::vector<std::pair<std::string, double>> extra_seconds = RunProfiles(&result);
    for (const auto& b : RunBaselines(&result)) extra_seconds.push_back(b);
    CheckAndWriteExpectations(&result);
    // The maps' pictures, drawn one at a time beside the profiles and baselines; the first
    // failure in the order added is the one reported.
    map_renders_.Wait();
    WriteTiming(extra_seconds, &result);
    if (frames_) WriteContactSheet(out_.string(), truth_, s_.views, (out_ / "contact_sheet.jpg").string());
    WriteReport(out_.string(), world_);
    return result;
  }

 private:
  // Events due before this stop: kidnaps go to the driver, scene changes to the world state
  // (and the robot's collision when a door moved).
  void ApplyEvents(int step) {
    bool collision_changed = false;
    for (; next_event_ < s_.events.size() && s_.events[next_event_].step <= step; ++next_event_) {
      const ScenarioEvent& e = s_.events[next_event_];
      if (e.step < step) continue;
      if (const auto* kidnap = std::get_if<KidnapEvent>(&e.action)) {
        driver_->Kidnap(ToPose2(kidnap->pose));
      } else {
        collision_changed = ApplySceneEvent(e.action, world_, &world_state_) || collision_changed;
      }
    }
    if (collision_changed) robot_->SetStatics(sim::StaticCollision(world_, world_state_.doors));
  }

  // The capture routine at the stop (thesis §5.2.6, without its advance: the driver moves
  // the robot on). Records the stop's ground truth (the front view's pose) and each of the
  // scenario's views (views.jsonl, in capture order; replayed ones too) and renders them, in
  // its order (none when replaying).
  std::vector<sim::Views> Capture(const sim::RouteEvent& stop, bool replay, StepTruth* truth) {
    std::vector<sim::Views> views(s_.views.size());
    auto take_view = [&](sim::View view, const sim::CreateSim& r) {
      if (view == sim::View::kFront) {
        const sim::Pose2 p = r.TruePose_W();
        truth->x = p.x;
        truth->y = p.y;
        truth->yaw = p.yaw;
        truth->place = world_.truth.NearestPlace(p.x, p.y);
        truth->corridor = CorridorOf(truth->place);
      }
      for (size_t k = 0; k < s_.views.size(); ++k) {
        if (ViewOf(s_.views[k]) != view) continue;
        views_.push_back(ViewRecord{truth->step, stop.stop, s_.views[k], r.Time(), r.TruePose_W(), r.OdometryPose(),
                                    stop.kidnapped});
        if (replay) continue;
        const uint64_t seed = static_cast<uint64_t>(s_.seed) * 1000003ull + static_cast<uint64_t>(stop.stop) * 4 +
                              static_cast<uint64_t>(view);
        const auto t = Clock::now();
        // The depth frame only where it is written (export_frames); no stage reads it.
        views[k] = s_.export_frames && frames_
                       ? renderer_->CaptureAt(r.X_WR(), world_state_, seed, r.CameraMotion())
                       : renderer_->CaptureWebcamAt(r.X_WR(), world_state_, seed, r.CameraMotion());
        const double ms = MsSince(t);
        clock_.Add("render", ms);
        render_acc_ms_ += ms;
      }
    };
    sim::CaptureOptions at_stop = s_.sim.capture;
    at_stop.advance_m = 0.0;
    sim::CaptureRoutine(*robot_, at_stop, s_.sim.motion, take_view);
    return views;
  }

  // The corridor of a ground-truth place ("" when the world names none).
  std::string CorridorOf(int place) const {
    for (const sim::Place& p : world_.truth.places) {
      if (p.id == place) return p.corridor;
    }
    return "";
  }

  void CheckReplay(int step, const StepTruth& truth) const {
    if (std::hypot(truth.x - truth_[step].x, truth.y - truth_[step].y) > 1e-6) {
      throw common::InputError(db_, "truth", std::to_string(step),
                               "--resume: the replayed robot is not where the earlier run was at this step");
    }
  }

  // Writes the step's frames and starts extracting its fingerprint in the background.
  InFlight Fingerprint(int step, const StepTruth& truth, const std::vector<sim::Views>& views) {
    const bool hi = s_.sim.webcam.color.high_res;
    splintr::Scene scene;
    for (const sim::Views& v : views) scene.views.push_back({v.rgb.clone(), hi ? v.rgb_hi.clone() : cv::Mat()});
    InFlight next;
    next.step = step;
    next.truth = truth;
    if (frames_) {
      for (size_t k = 0; k < views.size(); ++k) {
        char name[64];
        std::snprintf(name, sizeof(name), "frames/step_%03d_%s.png", step, s_.views[k].c_str());
        std::vector<uchar> png;
        cv::imencode(".png", views[k].rgb, png);
        common::WriteFileAtomic((out_ / name).string(), std::string(png.begin(), png.end()));
        if (k == 0) next.thumbnail = name;
        // The companions `splintr-sim export` needs (scenario export_frames).
        if (s_.export_frames) {
          if (!views[k].rgb_hi.empty()) {
            std::snprintf(name, sizeof(name), "frames/step_%03d_%s_hi.png", step, s_.views[k].c_str());
            sim::WritePng((out_ / name).string(), views[k].rgb_hi);
          }
          std::snprintf(name, sizeof(name), "frames/step_%03d_%s_depth.png", step, s_.views[k].c_str());
          sim::WritePng((out_ / name).string(), views[k].depth_mm);
        }
        // The view's surface classes (sim::SurfaceClass per pixel), for `splintr-sim fidelity`.
        if (!views[k].surface.empty()) {
          std::snprintf(name, sizeof(name), "frames/step_%03d_%s_surface.png", step, s_.views[k].c_str());
          cv::imencode(".png", views[k].surface, png);
          common::WriteFileAtomic((out_ / name).string(), std::string(png.begin(), png.end()));
        }
      }
    }
    next.ridge_ms = std::make_shared<std::vector<std::pair<std::string, double>>>();
    next.extract_ms = std::make_shared<double>(0.0);
    next.render_ms = render_acc_ms_;
    render_acc_ms_ = 0;
    auto shared = std::make_shared<const splintr::Scene>(std::move(scene));
    if (o_.on_step) next.scene = shared;
    next.fingerprint = std::async(std::launch::async, [this, shared, timings = next.ridge_ms, wall = next.extract_ms] {
      const auto t = Clock::now();
      splintr::Fingerprint fp = s_.splintr.core.Extract(*shared, timings.get());
      *wall = MsSince(t);
      return fp;
    });
    return next;
  }

  // The retrieval query and the SLAM step on a fingerprinted step, committed to the store
  // with its fingerprint, ground truth and retrieval in one transaction.
  void CommitStep(InFlight& f) {
    const splintr::Fingerprint fp = f.fingerprint.get();
    for (const auto& [stage, ms] : *f.ridge_ms) clock_.Add(stage, ms);
    auto t = Clock::now();
    const Retrieval r = Retrieve(splintr_, fp, f.step, s_.score.exclude_recent_steps);
    const double retrieval_ms = MsSince(t);
    clock_.Add("retrieval", retrieval_ms);
    t = Clock::now();
    const splintr::slam::Event e =
        splintr::slam::Step(s_.splintr.slam, *splintr_.similarity, &splintr_.state, fp, f.thumbnail, splintr_.index.get());
    store_->Commit(splintr_.state, e,
                   {{"fingerprint", splintr::EncodeFingerprint(fp)},
                    {"truth", nlohmann::json(f.truth).dump()},
                    {"retrieval", nlohmann::json(r).dump()}},
                   splintr_.index.get());
    const double slam_ms = MsSince(t);
    clock_.Add("slam", slam_ms);
    if (o_.on_step) {
      StepCost cost;
      cost.step = f.step;
      cost.render_ms = f.render_ms;
      cost.extract_ms = *f.extract_ms;
      cost.retrieval_ms = retrieval_ms;
      cost.slam_ms = slam_ms;
      cost.extract_stages_ms = *f.ridge_ms;
      cost.scene = f.scene.get();
      o_.on_step(cost);
    }
    splintr_.retrievals.push_back(r);
    splintr_.events.push_back(e);
    truth_.push_back(f.truth);
    inputs_.push_back(fp);
    ++committed_;
    ReportProgress(e);
  }

  void ReportProgress(const splintr::slam::Event& e) const {
    if (!o_.on_progress) return;
    RunProgress p;
    p.committed = committed_;
    p.total = std::max(budget_, committed_);
    p.resumed = done_;
    p.nodes = splintr_.state.map.size();
    p.decision = splintr::slam::DecisionName(e.decision);
    p.elapsed_s = SecondsSince(t_start_);
    p.eta_s = p.elapsed_s / std::max(1, committed_ - done_) * (p.total - committed_);
    o_.on_progress(p);
  }

  // SPLINTR's map, events and score. A resumed run scores the earlier steps' events too: their
  // decisions come back from the store's event lines.
  Score ScoreSplintr() {
    const std::vector<std::string> lines = store_->EventLines();
    if (o_.resume && done_ > 0) {
      splintr_.events.clear();
      for (const std::string& line : lines) splintr_.events.push_back(EventFromLine(line));
    }
    return WritePipelineResults(splintr_, out_, truth_, s_.score, world_.truth.edges, lines, Images(*splintr_.config),
                                &map_renders_);
  }

  // The image-level retrievals of a configuration, when the scenario scores them.
  std::vector<ImageRetrieval> Images(const splintr::Config& config) const {
    if (!s_.score.image_level) return {};
    const auto t = Clock::now();
    std::vector<ImageRetrieval> r = RetrieveImages(config, inputs_, s_.score.exclude_recent_steps);
    image_ms_ += MsSince(t);
    return r;
  }
  // A baseline's: with its own image similarity when it has one (bow).
  std::vector<ImageRetrieval> Images(const Pipeline& p) const {
    if (!s_.score.image_level) return {};
    const auto t = Clock::now();
    std::vector<ImageRetrieval> r = RetrieveImages(p, inputs_, s_.score.exclude_recent_steps);
    image_ms_ += MsSince(t);
    return r;
  }

  // The other profiles: every step's fingerprint through their own SLAM run, into
  // profiles/NAME/ with their expanded configuration; returns each one's seconds per step.
  std::vector<std::pair<std::string, double>> RunProfiles(RunResult* result) {
    std::vector<std::pair<std::string, double>> seconds;
    for (size_t i = 1; i < s_.profiles.size(); ++i) {
      const auto t = Clock::now();
      splintr::slam::SlamConfig config = ProfileConfig(s_, i);
      const std::string expanded = config.ToYaml();
      Pipeline p = MakeProfilePipeline(ProfileLabel(s_.profiles[i]), std::move(config));
      for (size_t k = 0; k < inputs_.size(); ++k) {
        StepPipeline(&p, *p.own_slam, inputs_[k], static_cast<int>(k), s_.score.exclude_recent_steps);
      }
      const fs::path dir = out_ / "profiles" / p.name;
      std::error_code ec;
      fs::create_directories(dir, ec);
      if (ec) throw common::InputError(dir.string(), "", "", "cannot create directory: " + ec.message());
      common::WriteFileAtomic((dir / "config.yaml").string(), expanded);
      const double mapping_s = MsSince(t) / 1000.0 / std::max<size_t>(1, inputs_.size());
      result->profiles.push_back({p.name, WritePipelineResults(p, dir, truth_, s_.score, world_.truth.edges, {},
                                                               Images(*p.config), &map_renders_)});
      seconds.emplace_back("profile " + p.name, mapping_s);
    }
    return seconds;
  }

  splintr::slam::Event EventFromLine(const std::string& line) const {
    const nlohmann::json j = common::ParseJson(line, db_ + " (events)");
    splintr::slam::Event e;
    e.step = common::JsonInt(j, "step", db_, "events.");
    e.node = j.contains("node") && !j.at("node").is_null() ? common::JsonInt(j, "node", db_, "events.") : -1;
    const nlohmann::json& name = common::JsonAt(j, "decision", db_, "events.");
    const auto decision = name.is_string() ? splintr::slam::DecisionFromName(name.get<std::string>()) : std::nullopt;
    if (!decision) throw common::InputError(db_, "events.decision", name.dump(), "unknown decision");
    e.decision = *decision;
    // Index mode's searches, for the candidate recall of a resumed run.
    if (j.contains("index_searches") && j.at("index_searches").is_array()) {
      for (const nlohmann::json& x : j.at("index_searches")) {
        splintr::slam::IndexSearch s;
        s.candidates = common::JsonInt(x, "candidates", db_, "events.index_searches.");
        s.measured = x.contains("missed");
        if (s.measured) {
          s.exhaustive = x.value("exhaustive", std::vector<int>{});
          s.missed = x.value("missed", std::vector<int>{});
        }
        e.index_searches.push_back(std::move(s));
      }
    }
    return e;
  }

  // The baselines: every step's fingerprint (resumed ones included) through their own SLAM
  // run; returns each one's seconds per step.
  std::vector<std::pair<std::string, double>> RunBaselines(RunResult* result) {
    std::vector<std::pair<std::string, double>> seconds;
    for (Pipeline& p : baselines_) {
      const auto t = Clock::now();
      for (size_t k = 0; k < inputs_.size(); ++k) {
        StepPipeline(&p, s_.splintr.slam, Restrict(inputs_[k], *p.config), static_cast<int>(k),
                     s_.score.exclude_recent_steps);
      }
      const fs::path dir = out_ / "baselines" / p.name;
      std::error_code ec;
      fs::create_directories(dir, ec);
      if (ec) throw common::InputError(dir.string(), "", "", "cannot create directory: " + ec.message());
      result->baselines.push_back(
          {p.name, WritePipelineResults(p, dir, truth_, s_.score, world_.truth.edges, {}, Images(p), &map_renders_)});
      seconds.emplace_back("baseline " + p.name, MsSince(t) / 1000.0 / std::max<size_t>(1, inputs_.size()));
    }
    return seconds;
  }

  void CheckAndWriteExpectations(RunResult* result) const {
    const Score* keypoint_only = nullptr;
    for (const BaselineResult& b : result->baselines) {
      if (b.name == "keypoint_only") keypoint_only = &b.score;
    }
    // Each item against its profile's score; the profile's name leads its texts.
    auto check = [&](const std::vector<Expectations>& list, std::vector<ExpectationResult>* out) {
      for (const Expectations& x : list) {
        const size_t i = std::find(s_.profiles.begin(), s_.profiles.end(), x.profile) - s_.profiles.begin();
        const Score* score = i == 0 || i > result->profiles.size() ? &result->score : &result->profiles[i - 1].score;
        for (ExpectationResult r : CheckExpectations(x, *score, keypoint_only)) {
          if (s_.profiles.size() > 1) r.text = ProfileLabel(x.profile) + ": " + r.text;
          out->push_back(std::move(r));
        }
      }
    };
    check(s_.expect, &result->expectations);
    check(s_.goals, &result->goals);
    nlohmann::json ex = nlohmann::json::array();
    for (const auto* list : {&result->expectations, &result->goals}) {
      for (const ExpectationResult& e : *list) {
        nlohmann::json j = e;
        j["kind"] = list == &result->goals ? "goal" : "expect";
        ex.push_back(std::move(j));
      }
    }
    common::WriteJsonFile((out_ / "expectations.json").string(), ex);
  }

  // Mean seconds per new step of each stage (timing.json; kept out of score.json).
  void WriteTiming(const std::vector<std::pair<std::string, double>>& baseline_seconds, RunResult* result) const {
    nlohmann::json timing = nlohmann::json::object();
    const double steps = std::max(1, committed_ - done_);
    for (const auto& [stage, ms] : clock_.stages()) {
      result->timing.push_back({stage, ms / 1000.0 / steps});
      timing[stage] = ms / 1000.0 / steps;
    }
    if (image_ms_ > 0) {
      result->timing.push_back({"image-level protocol", image_ms_ / 1000.0 / std::max<size_t>(1, inputs_.size())});
      timing["image-level protocol"] = result->timing.back().seconds_per_step;
    }
    for (const auto& [stage, sec] : baseline_seconds) {
      result->timing.push_back({stage, sec});
      timing[stage] = sec;
    }
    result->wall_seconds = SecondsSince(t_start_);
    common::WriteJsonFile((out_ / "timing.json").string(),
                          nlohmann::json{{"seconds_per_step", timing},
                                         {"steps", committed_ - done_},
                                         {"resumed_steps", done_},
                                         {"wall_seconds", result->wall_seconds}});
  }

  const Scenario& s_;
  const RunOptions& o_;
  const Clock::time_point t_start_;
  // The simulation.
  sim::World world_;
  sim::Route route_;
  bool exploring_ = false;
  std::unique_ptr<sim::Renderer> renderer_;
  sim::WorldState world_state_;
  std::unique_ptr<sim::CreateSim> robot_;
  std::unique_ptr<Driver> driver_;
  int budget_ = 0;
  size_t next_event_ = 0;
  // The output.
  fs::path out_;
  bool frames_ = true;
  MapRenderQueue map_renders_;  // map.svg renders in the background (joined in Finish)
  std::string db_;
  std::unique_ptr<splintr::slam::MapStore> store_;
  // The mapping.
  Pipeline splintr_;
  std::vector<Pipeline> baselines_;
  std::vector<splintr::Fingerprint> inputs_;  // every step's fingerprint (for the baselines)
  std::vector<StepTruth> truth_;
  std::vector<ViewRecord> views_;             // every captured view the scenario uses (views.jsonl)
  std::optional<InFlight> in_flight_;
  int done_ = 0;                              // steps resumed from the store
  int committed_ = 0;
  double render_acc_ms_ = 0;                  // render time of the views captured since the last fingerprint
  StageClock clock_;
  mutable double image_ms_ = 0;               // the image-level protocol, every pipeline
};

}  // namespace
}  // namespace internal

bool RunResult::Passed() const {
  for (const ExpectationResult& e : expectations) {
    if (!e.passed) return false;
  }
  return true;
}

RunResult RunScenario(const Scenario& scenario, const RunOptions& options) {
  internal::ScenarioRun run(scenario, options);
  run.SetUpWorldAndRobot();
  run.OpenOutput();
  run.SetUpPipelines();
  run.ResumeFromStore();
  for (int step = 0; run.Step(step); ++step) {
  }
  run.Flush();
  return run.Finish();
}

}  // namespace testbed
