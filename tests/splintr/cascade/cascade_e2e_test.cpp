// Issue 7's key test: a tiny cascade trained end to end on synthetic data, written as XML,
// loaded by cv::CascadeClassifier, which must decide every window exactly as the trainer's
// own evaluation does, and detect the object in held-out frames.
#include <algorithm>
#include <memory>

#include <catch2/catch.hpp>
#include <opencv2/core/ocl.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include "../../support/temp_dir.h"
#include "splintr/cascade/cascade.h"
#include "splintr/cascade/eval.h"
#include "splintr/cascade/train.h"
#include "splintr/cascade/vec.h"
#include "synth.h"

namespace sc = splintr::cascade;
using splintr::testing::Slurp;
using splintr::testing::TempDir;

namespace {

struct Trained {
  TempDir dir;
  sc::TrainOptions options;
  sc::TrainResult result;
  std::string xml_path;
};

// Trains on DIR/pos.vec and DIR/bg.txt as the CLI would, and writes DIR/cascade.xml.
std::unique_ptr<Trained> Train(const sc::TrainOptions& o, int positives, int images, uint64_t seed) {
  auto t = std::make_unique<Trained>();
  t->options = o;
  sc::testing::WriteTrainingSet(t->dir.path(), {o.width, o.height}, positives, images, {120, 90}, seed);
  const sc::VecFile vec = sc::ReadVec(t->dir / "pos.vec", o.width, o.height);
  const auto bg = sc::LoadBackgrounds(t->dir / "bg.txt", {o.width, o.height});
  t->result = sc::TrainCascade(o, vec.samples, bg, [](const std::string& line) { WARN(line); });
  t->xml_path = t->dir / "cascade.xml";
  sc::WriteCascadeXml(t->xml_path, t->result.cascade);
  return t;
}

// The stump cascade: 16x16 upright BASIC features.
const Trained& Stumps() {
  static const std::unique_ptr<Trained> t = Train(
      sc::TrainOptions{.width = 16, .height = 16, .num_stages = 12, .num_pos = 300, .num_neg = 300, .seed = 7, .threads = 2},
      330, 40, 101);
  return *t;
}

// Depth-2 trees over the full (tilted) feature set.
const Trained& Trees() {
  static const std::unique_ptr<Trained> t = Train(sc::TrainOptions{.width = 14, .height = 14, .num_stages = 8,
                                                                    .num_pos = 150, .num_neg = 150, .max_depth = 2,
                                                                    .mode = "all", .seed = 3, .threads = 2},
                                                  160, 20, 202);
  return *t;
}

cv::CascadeClassifier Load(const std::string& path) {
  cv::ocl::setUseOpenCL(false);
  cv::CascadeClassifier c;
  REQUIRE(c.load(path));
  REQUIRE(!c.empty());
  return c;
}

// Windows to compare on: held-out positives, background crops at several scales, and
// low-contrast windows.
std::vector<cv::Mat> TestWindows(cv::Size win, uint64_t seed) {
  cv::RNG rng(seed);
  std::vector<cv::Mat> out;
  for (int i = 0; i < 150; ++i) out.push_back(sc::testing::PositiveWindow(win, rng));
  for (int i = 0; i < 30; ++i) {
    const cv::Mat tex = sc::testing::Texture({120, 90}, rng);
    for (int j = 0; j < 10; ++j) {
      const int side = rng.uniform(win.width, 60);
      const cv::Rect r(rng.uniform(0, 120 - side + 1), rng.uniform(0, 90 - side + 1), side, side * win.height / win.width);
      cv::Mat w;
      cv::resize(tex(r & cv::Rect(0, 0, 120, 90)), w, win, 0, 0, cv::INTER_AREA);
      out.push_back(w);
    }
  }
  out.push_back(cv::Mat(win, CV_8UC1, cv::Scalar(128)));
  cv::Mat faint(win, CV_8UC1);
  rng.fill(faint, cv::RNG::UNIFORM, 120, 128);
  out.push_back(faint);
  return out;
}

// Every window decided by OpenCV (one window-size image: one window at scale 1) and by the
// trainer's evaluation; also the last stage sum OpenCV reports as the level weight.
void CheckWindowsAgree(const Trained& t) {
  cv::CascadeClassifier cv_cascade = Load(t.xml_path);
  const sc::Cascade& c = t.result.cascade;
  REQUIRE(cv_cascade.getOriginalWindowSize() == c.window);
  int accepted = 0, rejected = 0, low = 0, sums_compared = 0;
  for (const cv::Mat& w : TestWindows(c.window, 99)) {
    const sc::WindowDecision mine = sc::EvaluateWindow(c, w);
    std::vector<cv::Rect> objs;
    cv_cascade.detectMultiScale(w, objs, 1.1, 0, 0);
    REQUIRE(objs.size() <= 1);
    REQUIRE(mine.accepted == (objs.size() == 1));
    std::vector<int> levels;
    std::vector<double> weights;
    cv_cascade.detectMultiScale(w, objs, levels, weights, 1.1, 0, 0, cv::Size(), cv::Size(), true);
    // OpenCV 4.6 reports a level weight (the last stage's sum) for windows that pass every
    // stage; and, as the -1 of a low-contrast window equals minus the stage count of a
    // one-stage cascade, for those too (with the weight never set, 0).
    if (mine.accepted) {
      REQUIRE(weights.size() == 1);
      REQUIRE(weights[0] == mine.sum);  // bit-identical stage sum
      ++sums_compared;
    } else if (mine.low_contrast && c.stages.size() == 1) {
      REQUIRE(weights.size() == 1);
      CHECK(weights[0] == 0.0);
    } else {
      REQUIRE(weights.empty());
    }
    low += mine.low_contrast;
    (mine.accepted ? accepted : rejected) += 1;
  }
  // Both outcomes occur, so the comparison cannot pass by accident.
  CHECK(accepted >= 50);
  CHECK(rejected >= 50);
  CHECK(low >= 1);
  CHECK(sums_compared >= 50);
}

// OpenCV's raw detections at scale 1 on whole frames (minNeighbors 0, no grouping) against the
// trainer scanning the same positions: steps of 2 px, skipping a position after a window that
// fails the first stage, as the detector's scan loop does.
void CheckFramesAgree(const Trained& t) {
  cv::CascadeClassifier cv_cascade = Load(t.xml_path);
  const sc::Cascade& c = t.result.cascade;
  cv::RNG rng(5);
  int found = 0;
  for (int i = 0; i < 6; ++i) {
    cv::Rect box;
    const cv::Mat frame = sc::testing::FrameWithObject({160, 120}, c.window.width, c.window.width + 2, rng, &box);
    std::vector<cv::Rect> theirs;
    cv_cascade.detectMultiScale(frame, theirs, 1.1, 0, 0, c.window, c.window);
    const sc::IntegralImages ii = sc::ComputeIntegrals(frame, c.HasTilted());
    const sc::CascadeEvaluator eval(c, ii.stride());
    std::vector<cv::Rect> mine;
    for (int y = 0; y + c.window.height <= frame.rows; y += 2) {
      for (int x = 0; x + c.window.width <= frame.cols; x += 2) {
        const sc::WindowDecision d = eval.Evaluate(ii, x, y);
        if (d.accepted) mine.emplace_back(x, y, c.window.width, c.window.height);
        if (!d.accepted && !d.low_contrast && d.stages_passed == 0) x += 2;
      }
    }
    auto less = [](const cv::Rect& a, const cv::Rect& b) { return a.y < b.y || (a.y == b.y && a.x < b.x); };
    std::sort(theirs.begin(), theirs.end(), less);
    std::sort(mine.begin(), mine.end(), less);
    REQUIRE(mine == theirs);
    found += static_cast<int>(mine.size());
  }
  CHECK(found > 0);
}

}  // namespace

TEST_CASE("a tiny stump cascade trains end to end, OpenCV agrees with it and it detects the object",
          "[cascade][e2e]") {
  // One training run shared by the sections (ctest runs each test case in its own process).
  SECTION("it trains and OpenCV loads it") {
    const Trained& t = Stumps();
    const sc::Cascade& c = t.result.cascade;
    CHECK(c.stages.size() >= 3);
    CHECK(t.result.stages.size() == c.stages.size());
    for (const sc::StageReport& r : t.result.stages) {
      CHECK(r.hit_rate >= t.options.min_hit_rate);
      CHECK(r.false_alarm <= t.options.max_false_alarm);
    }
    // Every stage's negatives are harder: the earlier stages accept fewer background windows.
    for (size_t k = 1; k < t.result.stages.size(); ++k) {
      CHECK(t.result.stages[k].acceptance_ratio < t.result.stages[k - 1].acceptance_ratio);
    }
    const std::string xml = Slurp(t.xml_path);
    CHECK(xml.find("<featureType>HAAR</featureType>") != std::string::npos);
    CHECK(xml.find("<mode>BASIC</mode>") != std::string::npos);
    Load(t.xml_path);
  }
  SECTION("OpenCV decides every window as the trainer's evaluation does") {
    CheckWindowsAgree(Stumps());
    CheckFramesAgree(Stumps());
  }
  SECTION("it detects the object in held-out frames") {
    const Trained& t = Stumps();
    // Held-out frames (other seed) with the object at 16..32 px, in OpenCV's info.dat format.
    TempDir dir;
    cv::RNG rng(4242);
    std::string info;
    for (int i = 0; i < 30; ++i) {
      cv::Rect box;
      const cv::Mat f = sc::testing::FrameWithObject({160, 120}, 16, 32, rng, &box);
      const std::string name = "f" + std::to_string(i) + ".png";
      cv::imwrite(dir / name, f);
      info += name + " 1 " + std::to_string(box.x) + " " + std::to_string(box.y) + " " + std::to_string(box.width) + " " +
              std::to_string(box.height) + "\n";
    }
    for (int i = 0; i < 10; ++i) {
      const std::string name = "n" + std::to_string(i) + ".png";
      cv::imwrite(dir / name, sc::testing::Texture({160, 120}, rng));
      info += name + " 0\n";
    }
    dir.Write("info.dat", info);
    const sc::EvalReport r = sc::EvaluateCascade(t.xml_path, dir / "info.dat", {});
    WARN(r.Table());
    CHECK(r.frames == 40);
    CHECK(r.objects == 30);
    CHECK(r.recall >= 0.8);
    CHECK(r.fp_per_frame <= 1.0);
  }
}

TEST_CASE("OpenCV decides every window as the trainer's evaluation does (depth-2, tilted)", "[cascade][e2e]") {
  const Trained& t = Trees();
  CHECK(t.result.cascade.HasTilted());
  bool deep = false;
  for (const sc::Stage& s : t.result.cascade.stages) {
    for (const sc::WeakTree& w : s.trees) deep = deep || w.nodes.size() > 1;
  }
  CHECK(deep);
  CheckWindowsAgree(t);
  CheckFramesAgree(t);
}

TEST_CASE("training is deterministic: the same inputs and seed give the same XML bytes", "[cascade][e2e]") {
  const Trained& t = Stumps();
  // The same data and seed on one thread instead of two.
  sc::TrainOptions o = t.options;
  o.threads = 1;
  const sc::VecFile vec = sc::ReadVec(t.dir / "pos.vec", o.width, o.height);
  const auto bg = sc::LoadBackgrounds(t.dir / "bg.txt", {o.width, o.height});
  const sc::TrainResult again = sc::TrainCascade(o, vec.samples, bg);
  CHECK(sc::CascadeXml(again.cascade) == Slurp(t.xml_path));
}
