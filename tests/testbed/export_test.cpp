// splintr-sim export (issue 19, docs/datasets.md §2): depth registration on synthetic images, then a
// short real run with export_frames and a short drive, exported to every format.
#include "testbed/export.h"

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <catch2/catch.hpp>
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "../support/input_error.h"
#include "../support/temp_dir.h"
#include "sim/robot_create/create.h"
#include "testbed/runner.h"

namespace testbed {
namespace {

namespace fs = std::filesystem;
using splintr::testing::InputErrorOf;
using splintr::testing::Slurp;

// The non-comment lines of a text file, split on blanks.
std::vector<std::vector<std::string>> Rows(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(Slurp(path));
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::vector<std::string> row;
    for (std::string w; words >> w;) row.push_back(w);
    rows.push_back(row);
  }
  return rows;
}

// The ray through the centre of webcam pixel (u, v) in its link frame C (x forward).
glm::dvec3 Ray_C(const sim::Intrinsics& k, int u, int v) {
  return {1.0, -(u + 0.5 - k.cx) / k.fx, -(v + 0.5 - k.cy) / k.fy};
}

glm::dmat4 Mount(const sim::CameraConfig& c) { return glm::dmat4(c.X_RC()); }

// The depth camera on the webcam's tripod (as a co-mounted RGB-D rig would sit): tilted with
// the webcam, 9 cm lower and 5 cm ahead of it, so the two views overlap.
sim::CameraConfig RigKinect() {
  sim::CameraConfig k = sim::CameraConfig::Kinect();
  k.mount.z_m = 0.9;
  k.mount.pitch_up_rad = sim::CameraConfig::Webcam().mount.pitch_up_rad;
  return k;
}

// The depth image `camera` sees of a wall x_R = wall_m (perpendicular to the robot's heading):
// each pixel's ray meets the wall at depth x (the ray's x component is 1), in mm.
cv::Mat WallDepth(const sim::CameraConfig& camera, double wall_m) {
  const sim::Intrinsics k = camera.OutputIntrinsics();
  const glm::dmat4 X_RD = Mount(camera);
  cv::Mat depth(k.height, k.width, CV_16UC1, cv::Scalar(0));
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const double s = (wall_m - X_RD[3].x) / (glm::dmat3(X_RD) * Ray_C(k, u, v)).x;
      if (s > 0) depth.at<uint16_t>(v, u) = static_cast<uint16_t>(std::lround(s * 1000));
    }
  }
  return depth;
}

TEST_CASE("Depth registered to the webcam: a wall straight ahead at a known distance") {
  const sim::CameraConfig webcam = sim::CameraConfig::Webcam(), kinect = RigKinect();
  constexpr double kWall_m = 2.0;
  const sim::Intrinsics kc = webcam.OutputIntrinsics();
  const cv::Mat reg = RegisterDepth(WallDepth(kinect, kWall_m), kinect, webcam);
  REQUIRE(reg.type() == CV_16UC1);
  REQUIRE(reg.cols == kc.width);
  REQUIRE(reg.rows == kc.height);
  // Each registered pixel: the webcam ray through its centre meets the wall at depth x_C.
  // 1.5 cm: a depth point lands anywhere in its webcam pixel, across which the tilted webcam's
  // depth of the wall changes by up to ~1 cm at 2 m, plus the depth image's 1 mm rounding.
  constexpr double kWallTolerance_m = 0.015;
  const glm::dmat4 X_RC = Mount(webcam);
  int valid = 0, wrong = 0;
  for (int v = 0; v < reg.rows; ++v) {
    for (int u = 0; u < reg.cols; ++u) {
      const uint16_t units = reg.at<uint16_t>(v, u);
      if (units == 0) continue;
      ++valid;
      const double s = (kWall_m - X_RC[3].x) / (glm::dmat3(X_RC) * Ray_C(kc, u, v)).x;
      if (std::abs(units / 5000.0 - s) > kWallTolerance_m) ++wrong;
    }
  }
  // The Kinect's narrower view (57 x 43 degrees) covers most of the webcam's centre.
  CHECK(valid > kc.width * kc.height / 3);
  CHECK(wrong == 0);
  CHECK(reg.at<uint16_t>(kc.height / 2, kc.width / 2) > 0);
  CHECK(cv::countNonZero(reg.col(0)) == 0);  // outside the Kinect's horizontal view
}

TEST_CASE("The thesis's rig has no common view: webcam 45 degrees up, Kinect level and low") {
  // The webcam's lowest ray (45 - 25.9 degrees up from 0.992 m) meets the Kinect's highest
  // (21.5 degrees up from 0.30 m) only 14 m ahead, beyond the Kinect's 4.5 m.
  const sim::CameraConfig webcam = sim::CameraConfig::Webcam(), kinect = sim::CameraConfig::Kinect();
  for (double wall_m : {1.0, 2.0, 4.0}) {
    const cv::Mat reg = RegisterDepth(WallDepth(kinect, wall_m), kinect, webcam);
    CHECK(cv::countNonZero(reg) == 0);
  }
}

TEST_CASE("Depth registered onto the same camera is the depth itself") {
  sim::CameraConfig same = sim::CameraConfig::Kinect();
  sim::CameraConfig webcam = sim::CameraConfig::Webcam();
  webcam.hfov_rad = same.hfov_rad;
  webcam.vfov_rad = same.vfov_rad;
  webcam.mount = same.mount;
  cv::Mat depth(same.height, same.width, CV_16UC1);
  cv::randu(depth, 500, 4500);
  const cv::Mat reg = RegisterDepth(depth, same, webcam, 5000.0);
  cv::Mat expected;
  depth.convertTo(expected, CV_16UC1, 5.0);  // mm -> metres x 5000
  CHECK(cv::countNonZero(reg != expected) == 0);
}

TEST_CASE("Optical poses: unit quaternions with qw >= 0, z along the webcam's view") {
  const sim::CameraConfig webcam = sim::CameraConfig::Webcam();
  for (double yaw : {-3.0, -1.0, 0.0, 0.5, 2.0, 3.14159}) {
    const Eigen::Isometry3d X = OpticalPose_W(Pose2D{1.0, 2.0, yaw}, webcam);
    const Eigen::Quaterniond q = UnitQuaternion(X.rotation());
    CHECK(q.norm() == Approx(1.0).margin(1e-12));
    CHECK(q.w() >= 0);
    // Optical z = the link frame's x: heading yaw, tilted up by the mount's pitch.
    const Eigen::Vector3d z = X.rotation().col(2);
    CHECK(z.z() == Approx(std::sin(webcam.mount.pitch_up_rad)).margin(1e-6));
    CHECK(std::atan2(z.y(), z.x()) == Approx(std::atan2(std::sin(yaw), std::cos(yaw))).margin(1e-6));
    // Optical y points down-ish (x right of the view, y = z × x).
    CHECK(X.rotation().col(1).z() < 0);
    CHECK(X.translation().z() == Approx(webcam.mount.z_m).margin(1e-6));
  }
}

// A 3-stop run with export_frames and the depth camera on the webcam's tripod (RigKinect),
// single profile, no image-level protocol (keeps it short); stop 2 is kidnapped back to stop
// 0's place, a revisit (a vpr query).
std::string RunShort(const splintr::testing::TempDir& dir) {
  const std::string scenario =
      dir.Write("short.yaml", std::string("seed: 3\nworld: boyd_floor1\nroute: ") + SPLINTR_SOURCE_DIR +
                                  "/assets/routes/boyd_floor1_loop.yaml\nmax_stops: 3\nexport_frames: true\n"
                                  "profiles: [thesis]\nscore: {image_level: false}\n"
                                  "sim: {depth: {mount: {z_m: 0.9, pitch_up_rad: 0.7854}}}\n"
                                  "events:\n  - {step: 2, kidnap: {x: 1.2, y: 0.0, yaw: 0.0}}\n");
  RunOptions o;
  o.out_dir = dir / "run";
  RunScenario(LoadScenario(scenario), o);
  return o.out_dir;
}

TEST_CASE("A run with export_frames exports to tum-rgbd, kitti-poses and vpr") {
  splintr::testing::TempDir dir;
  const std::string run = RunShort(dir);
  // views.jsonl: one line per view the scenario uses, in capture order, times increasing.
  std::vector<nlohmann::json> views;
  {
    std::istringstream in(Slurp(run + "/views.jsonl"));
    for (std::string line; std::getline(in, line);) views.push_back(nlohmann::json::parse(line));
  }
  REQUIRE(views.size() == 6);
  for (size_t i = 0; i < views.size(); ++i) {
    CHECK(views[i]["step"] == static_cast<int>(i / 2));
    CHECK(views[i]["view"] == (i % 2 == 0 ? "left" : "right"));
    if (i > 0) CHECK(views[i]["time_s"].get<double>() > views[i - 1]["time_s"].get<double>());
    for (const char* suffix : {".png", "_hi.png", "_depth.png"}) {
      const std::string f =
          run + "/frames/step_00" + std::to_string(i / 2) + "_" + views[i]["view"].get<std::string>() + suffix;
      INFO(f);
      CHECK(fs::exists(f));
    }
  }
  CHECK(Slurp(run + "/scenario.yaml").find("export_frames: true") != std::string::npos);

  // ---- tum-rgbd
  ExportOptions tum;
  const ExportResult r = ExportRun(run, dir / "tum", tum);
  CHECK(r.source == "run");
  CHECK(r.frames == 6);
  CHECK(r.steps == 3);
  const std::string t = dir / "tum";
  for (const char* f : {"rgb.txt", "depth.txt", "groundtruth.txt", "associations.txt", "camera.yaml", "rgb_hi.txt",
                        "splintr_config.yaml", "truth.json", "README.txt"}) {
    INFO(f);
    CHECK(fs::exists(t + "/" + f));
  }
  for (const char* list : {"rgb.txt", "depth.txt", "rgb_hi.txt", "groundtruth.txt", "associations.txt"}) {
    INFO(list);
    CHECK(Rows(t + "/" + list).size() == views.size());
  }
  // Three header lines as TUM writes them.
  CHECK(Slurp(t + "/rgb.txt").rfind("# color images\n# file: '", 0) == 0);
  CHECK(Slurp(t + "/groundtruth.txt").rfind("# ground truth trajectory\n", 0) == 0);
  const auto rgb = Rows(t + "/rgb.txt"), gt = Rows(t + "/groundtruth.txt");
  for (size_t i = 0; i < views.size(); ++i) {
    char ts[64];
    std::snprintf(ts, sizeof ts, "%.6f", views[i]["time_s"].get<double>());
    CHECK(rgb[i][0] == ts);
    CHECK(rgb[i][1] == std::string("rgb/") + ts + ".png");
    CHECK(gt[i][0] == ts);
    REQUIRE(gt[i].size() == 8);
    const Eigen::Quaterniond q(std::stod(gt[i][7]), std::stod(gt[i][4]), std::stod(gt[i][5]), std::stod(gt[i][6]));
    CHECK(q.norm() == Approx(1.0).margin(1e-8));
    CHECK(q.w() >= 0);
    // The position: the webcam on its mount over the true base pose.
    const Pose2D p{views[i]["X_WR"]["x"], views[i]["X_WR"]["y"], views[i]["X_WR"]["yaw"]};
    const glm::dvec4 o_W =
        glm::dmat4(sim::ToMat4(sim::Pose2{p.x, p.y, p.yaw})) * glm::dmat4(sim::CameraConfig::Webcam().X_RC())[3];
    CHECK(std::stod(gt[i][1]) == Approx(o_W.x).margin(1e-5));
    CHECK(std::stod(gt[i][2]) == Approx(o_W.y).margin(1e-5));
    CHECK(std::stod(gt[i][3]) == Approx(o_W.z).margin(1e-5));
    // The rgb frame is the run's frame, byte for byte.
    CHECK(Slurp(t + "/rgb/" + ts + ".png") ==
          Slurp(run + "/frames/step_00" + std::to_string(i / 2) + "_" + views[i]["view"].get<std::string>() + ".png"));
  }
  // Registered depth: 16-bit, each webcam pixel the nearest of the raw depth pixels
  // reprojected into it (here with glm in double, apart from the exporter's Eigen), x 5000.
  // A pixel whose nearest point sits on a pixel border may fall on either side (round-off):
  // 99 % of the pixels agree within 2 units (0.4 mm).
  {
    const sim::CameraConfig webcam = sim::CameraConfig::Webcam(), kinect = RigKinect();
    const cv::Mat raw = cv::imread(run + "/frames/step_001_left_depth.png", cv::IMREAD_UNCHANGED);
    const cv::Mat reg = cv::imread(t + "/" + Rows(t + "/depth.txt")[2][1], cv::IMREAD_UNCHANGED);
    REQUIRE(raw.type() == CV_16UC1);
    REQUIRE(reg.type() == CV_16UC1);
    REQUIRE(reg.size() == cv::Size(640, 480));
    const sim::Intrinsics kd = kinect.OutputIntrinsics(), kc = webcam.OutputIntrinsics();
    const glm::dmat4 X_CD = glm::inverse(Mount(webcam)) * Mount(kinect);
    cv::Mat want(kc.height, kc.width, CV_64FC1, cv::Scalar(0));
    for (int v = 0; v < raw.rows; ++v) {
      for (int u = 0; u < raw.cols; ++u) {
        const double z = raw.at<uint16_t>(v, u) / 1000.0;
        if (z <= 0) continue;
        const glm::dvec4 p_C =
            X_CD * glm::dvec4(z, -(u + 0.5 - kd.cx) * z / kd.fx, -(v + 0.5 - kd.cy) * z / kd.fy, 1.0);
        const int uc = static_cast<int>(std::floor(kc.cx - kc.fx * p_C.y / p_C.x));
        const int vc = static_cast<int>(std::floor(kc.cy - kc.fy * p_C.z / p_C.x));
        if (uc < 0 || vc < 0 || uc >= kc.width || vc >= kc.height) continue;
        double& w = want.at<double>(vc, uc);
        if (w == 0 || p_C.x * 5000.0 < w) w = p_C.x * 5000.0;
      }
    }
    int valid = 0, agree = 0;
    for (int v = 0; v < kc.height; ++v) {
      for (int u = 0; u < kc.width; ++u) {
        const double got = reg.at<uint16_t>(v, u), w = want.at<double>(v, u);
        if (got == 0 && w == 0) continue;
        ++valid;
        if (got > 0 && w > 0 && std::abs(got - w) <= 2) ++agree;
      }
    }
    CHECK(valid > kc.width * kc.height / 3);  // the rig's views overlap
    CHECK(agree >= 0.99 * valid);
  }
  // camera.yaml: the webcam's output intrinsics.
  const std::string cam = Slurp(t + "/camera.yaml");
  CHECK(cam.rfind("%YAML:1.0\n", 0) == 0);
  CHECK(cam.find("DepthMapFactor: 5000.0") != std::string::npos);
  char fx[64];
  std::snprintf(fx, sizeof fx, "Camera.fx: %.9f", sim::CameraConfig::Webcam().OutputIntrinsics().fx);
  CHECK(cam.find(fx) != std::string::npos);
  // truth.json: every step's StepTruth as truth.jsonl has it, with its frames' timestamps.
  const nlohmann::json truth = nlohmann::json::parse(Slurp(t + "/truth.json"));
  CHECK(truth["format"] == "splintr-truth/1");
  CHECK(truth["views_per_step"] == 2);
  CHECK(truth["score"]["tolerance_m"] == 1.5);
  CHECK(truth["score"]["image_level"] == false);
  CHECK(truth["place_edges"].size() > 10);
  REQUIRE(truth["steps"].size() == 3);
  {
    std::istringstream in(Slurp(run + "/truth.jsonl"));
    int k = 0;
    for (std::string line; std::getline(in, line); ++k) {
      nlohmann::json step = truth["steps"][k];
      CHECK(step["timestamps"].size() == 2);
      CHECK(step["timestamps"][0].get<double>() == Approx(std::stod(rgb[2 * k][0])).margin(1e-9));
      step.erase("timestamps");
      CHECK(step == nlohmann::json::parse(line));
    }
    CHECK(k == 3);
  }

  // ---- kitti-poses: 12 numbers per frame, the TUM poses as matrices.
  ExportOptions kitti;
  kitti.format = "kitti-poses";
  CHECK(ExportRun(run, dir / "kitti", kitti).frames == 6);
  const auto poses = Rows(dir / "kitti/poses.txt"), times = Rows(dir / "kitti/times.txt");
  REQUIRE(poses.size() == views.size());
  REQUIRE(times.size() == views.size());
  CHECK(fs::exists(dir / "kitti/truth.json"));
  for (size_t i = 0; i < poses.size(); ++i) {
    REQUIRE(poses[i].size() == 12);
    CHECK(times[i][0] == gt[i][0]);
    const Eigen::Quaterniond q(std::stod(gt[i][7]), std::stod(gt[i][4]), std::stod(gt[i][5]), std::stod(gt[i][6]));
    const Eigen::Matrix3d R = q.normalized().toRotationMatrix();
    for (int row = 0; row < 3; ++row) {
      for (int c = 0; c < 3; ++c) CHECK(std::stod(poses[i][4 * row + c]) == Approx(R(row, c)).margin(1e-7));
      CHECK(std::stod(poses[i][4 * row + 3]) == Approx(std::stod(gt[i][1 + row])).margin(1e-8));
    }
  }

  // ---- vpr: first visits to database/, revisits to queries/, ground truth within tolerance.
  ExportOptions vpr;
  vpr.format = "vpr";
  vpr.tolerance_m = 1.5;
  const ExportResult rv = ExportRun(run, dir / "vpr", vpr);
  CHECK(rv.database == 2);
  CHECK(rv.queries == 1);
  const auto db = Rows(dir / "vpr/database.txt"), queries = Rows(dir / "vpr/queries.txt");
  CHECK(db.size() == 3 * static_cast<size_t>(rv.database));  // left, right, fused
  CHECK(queries.size() == 3 * static_cast<size_t>(rv.queries));
  for (const auto& row : db) {
    REQUIRE(row.size() == 4);
    CHECK(fs::exists(dir / ("vpr/database/" + row[0])));
  }
  const cv::Mat fused = cv::imread(dir / "vpr/database/000000_fused.png");
  CHECK(fused.cols == 2 * 640);
  CHECK(fused.rows == 480);
  // Each query's listed database steps are exactly those within the tolerance.
  std::map<int, std::pair<double, double>> xy;
  for (const nlohmann::json& s : truth["steps"]) xy[s["step"]] = {s["x"], s["y"]};
  std::set<int> db_steps;
  for (const auto& row : db) db_steps.insert(std::stoi(row[0].substr(0, 6)));
  const auto vgt = Rows(dir / "vpr/ground_truth.txt");
  CHECK(vgt.size() == static_cast<size_t>(rv.queries));
  for (const auto& row : vgt) {
    const int q = std::stoi(row[0]);
    std::set<int> listed;
    for (size_t k = 1; k < row.size(); ++k) listed.insert(std::stoi(row[k]));
    std::set<int> within;
    for (int d : db_steps) {
      if (std::hypot(xy[q].first - xy[d].first, xy[q].second - xy[d].second) <= vpr.tolerance_m) within.insert(d);
    }
    CHECK(listed == within);
    CHECK_FALSE(listed.empty());  // the kidnap's revisit of step 0
  }

  // ---- Bad input: InputError naming the file, field and value.
  CHECK(InputErrorOf([&] { ExportRun(dir / "nowhere", dir / "x", tum); }, "no such dir").file() == dir / "nowhere");
  fs::create_directories(dir / "empty");
  CHECK(InputErrorOf([&] { ExportRun(dir / "empty", dir / "x", tum); }, "neither").problem().find("neither") !=
        std::string::npos);
  ExportOptions bad;
  bad.format = "colmap";
  CHECK(InputErrorOf([&] { ExportRun(run, dir / "x", bad); }, "format").what() != std::string());
  // A run without depth: one line naming RUN_DIR/frames and export_frames.
  fs::copy(run, dir / "nodepth", fs::copy_options::recursive);
  for (const auto& e : fs::directory_iterator(dir / "nodepth/frames")) {
    if (e.path().string().find("_depth.png") != std::string::npos) fs::remove(e.path());
  }
  const common::InputError nodepth = InputErrorOf([&] { ExportRun(dir / "nodepth", dir / "x", tum); }, "no depth");
  CHECK(nodepth.file() == dir / "nodepth/frames");
  CHECK(std::string(nodepth.what()).find("export_frames=true") != std::string::npos);
  // ... which kitti-poses does not need.
  CHECK(ExportRun(dir / "nodepth", dir / "kitti2", kitti).frames == 6);
  // A missing frame file.
  fs::remove(dir / "nodepth/frames/step_002_right.png");
  CHECK(InputErrorOf([&] { ExportRun(dir / "nodepth", dir / "x", kitti); }, "missing frame").file() ==
        dir / "nodepth/frames/step_002_right.png");
  CHECK_FALSE(fs::exists(dir / "x"));
  // A view name that would leave frames/ (views.jsonl is input too).
  fs::copy(run, dir / "hostile", fs::copy_options::recursive);
  {
    std::string lines = Slurp(dir / "hostile/views.jsonl");
    lines.replace(lines.find("\"left\""), 6, "\"../../x\"");
    std::ofstream(dir / "hostile/views.jsonl") << lines;
  }
  const common::InputError hostile = InputErrorOf([&] { ExportRun(dir / "hostile", dir / "x", kitti); }, "view");
  CHECK(hostile.field() == "line 1: view");
  CHECK(hostile.value() == "../../x");
  // An --out that is not an earlier export is left alone.
  fs::create_directories(dir / "mine");
  std::ofstream(dir / "mine/notes.txt") << "mine";
  CHECK(InputErrorOf([&] { ExportRun(run, dir / "mine", kitti); }, "out").field() == "--out");
  // An earlier export is replaced.
  CHECK(ExportRun(run, dir / "kitti", kitti).frames == 6);
  // The app: one line, exit 2.
  const std::string cmd = std::string(SPLINTR_BIN_DIR) + "/splintr-sim export " + dir / "nowhere" +
                          " --format tum-rgbd --out " + dir / "y" + " 2>" + dir / "err.txt";
  const int status = std::system(cmd.c_str());
  CHECK(WEXITSTATUS(status) == 2);
  const std::string err = Slurp(dir / "err.txt");
  CHECK(std::count(err.begin(), err.end(), '\n') == 1);
  CHECK(err.find("no such directory") != std::string::npos);
}

TEST_CASE("A drive output exports too (every view of a stop, its front view's ground truth)") {
  splintr::testing::TempDir dir;
  const std::string route = dir.Write("route.yaml",
                                      "start: {x: 1.0, y: 0.0, yaw: 0.0}\nstep_m: 1.0\n"
                                      "waypoints:\n  - {x: 2.0, y: 0.0}\n");
  const std::string cmd = std::string(SPLINTR_BIN_DIR) + "/splintr-sim drive --world boyd_floor1 --route " + route +
                          " --out " + dir / "drive" + " >/dev/null";
  REQUIRE(WEXITSTATUS(std::system(cmd.c_str())) == 0);
  const nlohmann::json poses = nlohmann::json::parse(Slurp(dir / "drive/poses.json"));
  const size_t n = poses["views"].size();
  REQUIRE(n >= 8);
  ExportOptions tum;
  const ExportResult r = ExportRun(dir / "drive", dir / "tum", tum);
  CHECK(r.source == "drive");
  CHECK(r.frames == static_cast<int>(n));
  CHECK(r.steps == static_cast<int>(n / 4));
  CHECK(Rows(dir / "tum/associations.txt").size() == n);
  CHECK(Rows(dir / "tum/rgb_hi.txt").size() == n);
  CHECK_FALSE(fs::exists(dir / "tum/splintr_config.yaml"));
  const nlohmann::json truth = nlohmann::json::parse(Slurp(dir / "tum/truth.json"));
  CHECK(truth["views_per_step"] == 4);
  for (const nlohmann::json& v : poses["views"]) {
    if (v["view"] != "front") continue;
    const nlohmann::json& s = truth["steps"][v["stop"].get<int>()];
    CHECK(s["x"].get<double>() == v["ground_truth"]["x"].get<double>());
    CHECK(s["place"] == v["nearest_place"]);
  }
  ExportOptions vpr;
  vpr.format = "vpr";
  ExportRun(dir / "drive", dir / "vpr", vpr);
  const cv::Mat fused = cv::imread(dir / "vpr/database/000000_fused.png");
  CHECK(fused.cols == 2 * 640);  // left + right, as SPLINTR fuses them
}

}  // namespace
}  // namespace testbed
