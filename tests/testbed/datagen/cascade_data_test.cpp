// testbed/datagen with real OSMesa rendering of boyd_floor1: tight label boxes, visible
// fractions, negatives free of the object's kind, OpenCV list files and the .vec, eval
// sets with ignore boxes, byte-for-byte determinism, and bad input.
#include <catch2/catch.hpp>

#include "../../support/temp_dir.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "testbed/datagen/cascade_data.h"
#include "sim/render/renderer.h"
#include "sim/world/load.h"
#include "splintr/cascade/vec.h"
#include "common/errors.h"

namespace fs = std::filesystem;
using testbed::datagen::DatagenOptions;

namespace {

const sim::World& Boyd() {
  static const sim::World w = sim::LoadWorld("boyd_floor1");
  return w;
}

// One renderer for every run (640x480 direct: the checks do not depend on the 1600x1200
// supersampling, and it keeps the test fast).
sim::Renderer& SharedRenderer() {
  static std::unique_ptr<sim::Renderer> r = [] {
    sim::CameraConfig webcam = sim::CameraConfig::IdealWebcam();
    webcam.color.high_res = false;
    return std::make_unique<sim::Renderer>(Boyd(), webcam, sim::CameraConfig::Kinect());
  }();
  return *r;
}

DatagenOptions Small(int seed) {
  return DatagenOptions{.world = "boyd_floor1", .object = "IAI logo", .positives = 6, .negatives = 4, .seed = seed,
                        .high_res = false, .save_labels = true};
}

fs::path Fresh(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("splintr_datagen_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  return p;
}


std::vector<std::string> Lines(const fs::path& p) {
  std::vector<std::string> out;
  std::ifstream in(p);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(line);
  return out;
}

// One info.dat / ignore.dat line: path count x y w h ...
struct Listed {
  std::string path;
  std::vector<cv::Rect> boxes;
};
Listed ParseListLine(const std::string& line) {
  std::istringstream in(line);
  Listed l;
  int count = -1;
  in >> l.path >> count;
  REQUIRE(count >= 0);
  for (int i = 0; i < count; ++i) {
    cv::Rect b;
    REQUIRE(static_cast<bool>(in >> b.x >> b.y >> b.width >> b.height));
    l.boxes.push_back(b);
  }
  std::string rest;
  CHECK_FALSE(static_cast<bool>(in >> rest));
  return l;
}

// Every file under `dir`, relative path -> bytes.
std::map<std::string, std::string> Tree(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out[fs::relative(e.path(), dir).string()] = splintr::testing::Slurp(e.path());
  return out;
}

const testbed::datagen::DatagenReport& Run(const fs::path& dir, const DatagenOptions& o) {
  static std::map<std::string, testbed::datagen::DatagenReport> done;
  auto it = done.find(dir.string());
  if (it == done.end()) it = done.emplace(dir.string(), testbed::datagen::GenerateCascadeData(Boyd(), o, dir.string(), &SharedRenderer())).first;
  return it->second;
}

// Removes a directory when the test executable exits.
struct RemovedAtExit {
  fs::path dir;
  ~RemovedAtExit() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

const fs::path& RunA() {
  static const RemovedAtExit holder{Fresh("a")};
  const fs::path& dir = holder.dir;
  Run(dir, Small(7));
  return dir;
}

}  // namespace

TEST_CASE("positives have tight label boxes and visible fractions and their info.dat and pos.vec parse") {
  const fs::path dir = RunA();
  const auto& report = Run(dir, Small(7));
  CHECK(report.positives == 6);
  CHECK(report.negatives == 4);
  const nlohmann::json m = nlohmann::json::parse(splintr::testing::Slurp(dir / "manifest.json"));
  CHECK(m["options"]["object"] == "IAI logo");
  CHECK(m["options"]["min_visible_fraction"] == 0.8);
  const auto info = Lines(dir / "info.dat");
  REQUIRE(info.size() == 6);
  int k = 0;
  for (const auto& s : m["samples"]) {
    if (s["type"] != "positive") continue;
    const Listed l = ParseListLine(info[k]);
    CHECK(l.path == s["file"].get<std::string>());
    REQUIRE(l.boxes.size() >= 1);
    const cv::Rect box = l.boxes[0];
    // The box is exactly the bounding box of the prop's label pixels.
    const cv::Mat labels = cv::imread((dir / "labels" / fs::path(l.path).filename()).string(), cv::IMREAD_UNCHANGED);
    REQUIRE(labels.type() == CV_16UC1);
    const cv::Rect tight = cv::boundingRect(labels == s["label"].get<int>());
    CHECK(box == tight);
    CHECK(s["box"] == nlohmann::json::array({box.x, box.y, box.width, box.height}));
    // Away from the border, big enough, visible enough.
    CHECK(box.x >= 2);
    CHECK(box.y >= 2);
    CHECK(box.br().x <= 638);
    CHECK(box.br().y <= 478);
    CHECK(std::min(box.width, box.height) >= 16);
    CHECK(s["visible_fraction"].get<double>() >= 0.8);
    CHECK(s["occlusion_fraction"].get<double>() <= 0.3 + 1e-9);
    // The frame on disk is the colour 640x480 frame.
    const cv::Mat frame = cv::imread((dir / l.path).string(), cv::IMREAD_UNCHANGED);
    CHECK(frame.type() == CV_8UC3);
    CHECK(frame.size() == cv::Size(640, 480));
    // Pose fields are present (REP-103 position and roll-pitch-yaw).
    CHECK(s["X_WC"]["p_m"].size() == 3);
    CHECK(s["X_WC"]["rpy_rad"].size() == 3);
    CHECK(s["distance_m"].get<double>() >= 0.8);
    CHECK(s["distance_m"].get<double>() <= 4.0);
    ++k;
  }
  CHECK(k == 6);
  // The .vec holds one 24x24 sample per positive.
  const splintr::cascade::VecFile vec = splintr::cascade::ReadVec((dir / "pos.vec").string(), 24, 24);
  CHECK(vec.samples.size() == 6);
}

TEST_CASE("negatives show no logo in the label image and bg.txt lists them") {
  const fs::path dir = RunA();
  const auto bg = Lines(dir / "bg.txt");
  REQUIRE(bg.size() == 4);
  std::vector<int> logo_labels;
  for (const auto& p : Boyd().truth.props)
    if (p.kind == "logo") logo_labels.push_back(p.label);
  REQUIRE(logo_labels.size() == 2);
  for (const std::string& path : bg) {
    const cv::Mat frame = cv::imread((dir / path).string(), cv::IMREAD_UNCHANGED);
    CHECK(frame.size() == cv::Size(640, 480));
    const cv::Mat labels = cv::imread((dir / "labels" / ("neg_" + fs::path(path).filename().string())).string(), cv::IMREAD_UNCHANGED);
    REQUIRE(labels.type() == CV_16UC1);
    for (int label : logo_labels) CHECK(cv::countNonZero(labels == label) == 0);
  }
}

TEST_CASE("the same seed gives byte-identical files and another seed differs") {
  const fs::path a = RunA();
  const fs::path b = Fresh("b"), c = Fresh("c");
  Run(b, Small(7));
  const auto ta = Tree(a), tb = Tree(b);
  REQUIRE(ta.size() == tb.size());
  for (const auto& [name, bytes] : ta) {
    INFO(name);
    REQUIRE(tb.count(name));
    CHECK(tb.at(name) == bytes);
  }
  DatagenOptions o = Small(8);
  o.negatives = 1;
  Run(c, o);
  CHECK(splintr::testing::Slurp(c / "info.dat") != splintr::testing::Slurp(a / "info.dat"));
  CHECK(splintr::testing::Slurp(c / "pos/img_0001.png") != splintr::testing::Slurp(a / "pos/img_0001.png"));
  fs::remove_all(b);
  fs::remove_all(c);
}

TEST_CASE("eval sets list every instance with ignore boxes apart") {
  const fs::path dir = Fresh("eval");
  DatagenOptions o{.world = "boyd_floor1", .object = "logo", .eval = true, .frames = 4, .seed = 3,
                   .eval_aimed_fraction = 0.75, .high_res = false, .save_labels = true};
  const auto& r = Run(dir, o);
  CHECK(r.frames == 4);
  const auto info = Lines(dir / "info.dat"), ignore = Lines(dir / "ignore.dat");
  REQUIRE(info.size() == 4);
  REQUIRE(ignore.size() == 4);
  std::vector<int> logos;
  for (const auto& p : Boyd().truth.props)
    if (p.kind == "logo") logos.push_back(p.label);
  int boxes = 0;
  for (size_t i = 0; i < info.size(); ++i) {
    const Listed l = ParseListLine(info[i]), g = ParseListLine(ignore[i]);
    CHECK(l.path == g.path);
    const cv::Mat labels = cv::imread((dir / "labels" / fs::path(l.path).filename()).string(), cv::IMREAD_UNCHANGED);
    REQUIRE(labels.type() == CV_16UC1);
    // Every logo with a labelled pixel is a box or an ignore box, each tight.
    std::vector<cv::Rect> listed = l.boxes;
    listed.insert(listed.end(), g.boxes.begin(), g.boxes.end());
    int present = 0;
    for (int label : logos) {
      const cv::Mat mask = labels == label;
      if (cv::countNonZero(mask) == 0) continue;
      ++present;
      CHECK(std::count(listed.begin(), listed.end(), cv::boundingRect(mask)) == 1);
    }
    CHECK(static_cast<int>(listed.size()) == present);
    boxes += static_cast<int>(l.boxes.size());
  }
  CHECK(boxes >= 1);  // three aimed frames of four (seeded); at least one is a clean view
  fs::remove_all(dir);
}

TEST_CASE("bad input is an common::InputError naming the field and value") {
  using testbed::datagen::MatchProps;
  // Unknown object: the message lists what exists.
  try {
    MatchProps(Boyd(), "no such prop");
    FAIL("no throw");
  } catch (const common::InputError& e) {
    CHECK(e.field() == "--object");
    CHECK(std::string(e.what()).find("IAI logo") != std::string::npos);
    CHECK(std::string(e.what()).find("exit_sign") != std::string::npos);
  }
  CHECK(MatchProps(Boyd(), "exit_sign").size() == 3);
  CHECK(MatchProps(Boyd(), "IAI logo").size() == 1);
  // Window strings.
  int w = 0, h = 0;
  testbed::datagen::ParseWindow("32x20", &w, &h);
  CHECK((w == 32 && h == 20));
  CHECK_THROWS_AS(testbed::datagen::ParseWindow("24by24", &w, &h), common::InputError);
  CHECK_THROWS_AS(testbed::datagen::ParseWindow("2x24", &w, &h), common::InputError);
  CHECK_THROWS_AS(testbed::datagen::ParseWindow("24x24x", &w, &h), common::InputError);
  // Counts out of range.
  DatagenOptions o = Small(1);
  o.positives = 0;
  CHECK_THROWS_AS(testbed::datagen::GenerateCascadeData(Boyd(), o, Fresh("bad").string(), &SharedRenderer()), common::InputError);
  o = Small(1);
  o.distance_max_m = 0.5;  // below distance_min_m
  CHECK(o.Validate().find("distance_max_m") != std::string::npos);
  // YAML: malformed, unknown key, wrong type, out of range.
  const fs::path yaml = fs::temp_directory_path() / ("splintr_datagen_test_" + std::to_string(::getpid()) + ".yaml");
  auto apply = [&](const std::string& text) {
    std::ofstream(yaml) << text;
    DatagenOptions x = Small(1);
    testbed::datagen::ApplyDatagenYaml(yaml.string(), &x);
    return x;
  };
  CHECK(apply("roll_max_deg: 20\nseed: 5\n").roll_max_deg == 20.0);
  CHECK_THROWS_AS(apply("roll_max_deg: [1, 2\n"), common::InputError);
  CHECK_THROWS_WITH(apply("seed: 5\nno_such_key: 1\n"), Catch::Contains(yaml.string() + ":2") &&
                                                          Catch::Contains("'no_such_key'") && Catch::Contains("unknown key"));
  CHECK_THROWS_WITH(apply("min_box_px: many\n"), Catch::Contains(yaml.string() + ":1") &&
                                                    Catch::Contains("'min_box_px'") && Catch::Contains("many"));
  CHECK(apply("occlusion_max: 0.95\n").Validate().find("occlusion_max") != std::string::npos);
  {  // a range error found after loading names the key's line
    std::ofstream(yaml) << "seed: 5\n\nocclusion_max: 0.95\n";
    DatagenOptions x = Small(1);
    common::YamlLines lines;
    testbed::datagen::ApplyDatagenYaml(yaml.string(), &x, &lines);
    CHECK_THROWS_WITH(common::ThrowIfInvalid(x.Validate(), yaml.string(), "", &lines),
                      Catch::Contains(yaml.string() + ":3") && Catch::Contains("occlusion_max = 0.95"));
  }
  fs::remove(yaml);
}

TEST_CASE("webcam_model renders eval frames through the C910 model: other pixels, same poses, boxes from its labels") {
  DatagenOptions o{.world = "boyd_floor1", .object = "logo", .eval = true, .frames = 3, .seed = 5,
                   .noise_min = 0.0, .noise_max = 0.0, .eval_aimed_fraction = 1.0, .high_res = false,
                   .save_labels = true};
  const fs::path ideal = Fresh("ideal"), c910 = Fresh("c910"), again = Fresh("c910_again");
  testbed::datagen::GenerateCascadeData(Boyd(), o, ideal.string(), nullptr);
  o.webcam_model = true;
  testbed::datagen::GenerateCascadeData(Boyd(), o, c910.string(), nullptr);
  testbed::datagen::GenerateCascadeData(Boyd(), o, again.string(), nullptr);
  // Deterministic: the model's noise is seeded per sample.
  const auto ta = Tree(c910), tb = Tree(again);
  REQUIRE(ta.size() == tb.size());
  for (const auto& [name, bytes] : ta) {
    INFO(name);
    CHECK(tb.at(name) == bytes);
  }
  const std::string manifest = splintr::testing::Slurp(c910 / "manifest.json");
  CHECK(manifest.find("C910") != std::string::npos);
  CHECK(splintr::testing::Slurp(ideal / "manifest.json").find("ideal pinhole") != std::string::npos);
  const auto info = Lines(c910 / "info.dat");
  REQUIRE(info.size() == 3);
  for (const std::string& line : info) {
    const Listed l = ParseListLine(line);
    INFO(l.path);
    const cv::Mat a = cv::imread((ideal / l.path).string(), cv::IMREAD_COLOR);
    const cv::Mat b = cv::imread((c910 / l.path).string(), cv::IMREAD_COLOR);
    REQUIRE(a.size() == b.size());
    CHECK(cv::norm(a, b, cv::NORM_L1) > 0.0);  // vignetting, noise, JPEG, exposure
    const cv::Mat labels = cv::imread((c910 / "labels" / fs::path(l.path).filename()).string(), cv::IMREAD_UNCHANGED);
    REQUIRE(labels.type() == CV_16UC1);
    for (const cv::Rect& box : l.boxes) {
      // Each box is the tight box of one label's pixels in the model's label image.
      bool found = false;
      for (const auto& p : Boyd().truth.props)
        if (p.kind == "logo" && cv::countNonZero(labels == p.label) > 0 && cv::boundingRect(labels == p.label) == box)
          found = true;
      CHECK(found);
    }
  }
  for (const fs::path& d : {ideal, c910, again}) fs::remove_all(d);
}
