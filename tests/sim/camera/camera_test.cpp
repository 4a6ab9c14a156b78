// sim/camera: the one focal-length formula, the two cameras' defaults against their specs,
// intrinsics at the output and the supersampled size, the mount X_RC, validation and YAML.
#include <catch2/catch.hpp>

#include <cmath>

#include <yaml-cpp/yaml.h>

#include "common/errors.h"
#include "common/options.h"
#include "sim/camera/camera.h"

namespace {

sim::CameraConfig Load(const std::string& text, sim::CameraConfig c) {
  common::LoadValidated(YAML::Load(text), "cam.yaml", "webcam", [&c](common::OptionsVisitor& v) { c.Visit(v); },
                        [&c] { return c.Validate(); });
  return c;
}

common::InputError ErrorOf(const std::string& text, const sim::CameraConfig& c) {
  try {
    Load(text, c);
  } catch (const common::InputError& e) {
    return e;
  }
  return common::InputError("", "", "", "no error");
}

}  // namespace

TEST_CASE("camera: fx = (w/2) / tan(hfov/2)", "[camera]") {
  CHECK(sim::FocalLengthPx(640, M_PI / 2) == Approx(320.0));
  CHECK(sim::FocalLengthPx(1600, 1.1487) == Approx(800.0 / std::tan(0.57435)));
}

TEST_CASE("camera: defaults are valid and match the cited specs", "[camera]") {
  const sim::CameraConfig w = sim::CameraConfig::Webcam(), k = sim::CameraConfig::Kinect();
  CHECK(w.Validate().empty());
  CHECK(k.Validate().empty());
  CHECK(w.kind == sim::CameraConfig::Kind::kColor);
  CHECK(k.kind == sim::CameraConfig::Kind::kDepth);
  CHECK(w.color.render_width == 1600);
  CHECK(w.color.render_height == 1200);
  CHECK(w.width == 640);
  CHECK(w.height == 480);
  CHECK(w.RenderWidth() == 1600);
  // C910: 78° diagonal at 4:3 -> 2 atan(0.8 tan 39°).
  CHECK(w.hfov_rad == Approx(2 * std::atan(0.8 * std::tan(39.0 * M_PI / 180))).epsilon(1e-3));
  CHECK(k.hfov_rad == Approx(57.0 * M_PI / 180).epsilon(1e-4));
  CHECK(k.vfov_rad == Approx(43.0 * M_PI / 180).epsilon(1e-4));
  CHECK(k.depth.min_m == 0.5f);
  CHECK(k.depth.max_m == 4.5f);
  CHECK(k.RenderWidth() == 640);
  // Mounts on R: 0.078 m + 3 ft = 0.992 m, 45° up; the Kinect 0.30 m, 5 cm ahead, level.
  CHECK(w.mount.z_m == 0.992);
  CHECK(w.mount.pitch_up_rad == Approx(M_PI / 4).margin(1e-4));
  CHECK(k.mount.x_m == 0.05);
  CHECK(k.mount.z_m == 0.30);
  CHECK(k.mount.pitch_up_rad == 0.0);
}

TEST_CASE("camera: intrinsics, square pixels, principal point, supersampled size", "[camera]") {
  sim::CameraConfig w = sim::CameraConfig::Webcam();
  const sim::Intrinsics out = w.OutputIntrinsics();
  CHECK(out.fx == sim::FocalLengthPx(640, w.hfov_rad));
  CHECK(out.fy == out.fx);  // vfov 0: square pixels
  CHECK(out.cx == 320.0);
  CHECK(out.cy == 240.0);
  const sim::Intrinsics hi = w.IntrinsicsAt(1600, 1200);
  CHECK(hi.fx == Approx(2.5 * out.fx));
  w.center_x_px = 300;
  CHECK(w.IntrinsicsAt(1600, 1200).cx == Approx(750.0));
  const sim::CameraConfig k = sim::CameraConfig::Kinect();
  CHECK(k.OutputIntrinsics().fy == sim::FocalLengthPx(480, k.vfov_rad));
  glm::vec2 uv;
  REQUIRE(out.Project(glm::vec3(2.0f, 0.0f, 0.0f), &uv));
  CHECK(uv.x == Approx(320));
  CHECK_FALSE(out.Project(glm::vec3(-1.0f, 0.0f, 0.0f), &uv));
}

TEST_CASE("camera: the mount X_RC translates then pitches the view up", "[camera]") {
  const sim::CameraMount m{.x_m = 0.1, .y_m = -0.2, .z_m = 1.0, .pitch_up_rad = M_PI / 6};
  const glm::mat4 X = m.X_RC();
  CHECK(X[3].x == Approx(0.1f));
  CHECK(X[3].y == Approx(-0.2f));
  CHECK(X[3].z == Approx(1.0f));
  CHECK(X[0].z == Approx(std::sin(M_PI / 6)).margin(1e-6));  // x_C tilted up
  CHECK(X[1].y == Approx(1.0f));                              // no roll
}

TEST_CASE("camera: only the kind's sensor section is a key; bad key, type and range name file, line and key",
          "[camera]") {
  const sim::CameraConfig w = Load("width: 320\nheight: 240\ncolor: {high_res: false, noise_sigma: 2, sensor_model: {ideal: true}}\n",
                                   sim::CameraConfig::Webcam());
  CHECK(w.width == 320);
  CHECK_FALSE(w.color.high_res);
  CHECK(w.color.noise_sigma == 2.0);
  const sim::CameraConfig k = Load("depth: {noise: false}\nmount: {z_m: 0.4}\n", sim::CameraConfig::Kinect());
  CHECK_FALSE(k.depth.noise);
  CHECK(k.mount.z_m == 0.4);
  CHECK(k.kind == sim::CameraConfig::Kind::kDepth);
  // A webcam has no depth model, a Kinect no colour sensor.
  common::InputError e = ErrorOf("width: 640\ndepth: {noise: false}\n", sim::CameraConfig::Webcam());
  CHECK(e.file() == "cam.yaml:2");
  CHECK(e.field() == "webcam.depth");
  e = ErrorOf("color: {gain: 2}\n", sim::CameraConfig::Kinect());
  CHECK(e.field() == "webcam.color");
  e = ErrorOf("mount:\n  x_m: 0\n  z: 1\n", sim::CameraConfig::Webcam());
  CHECK(e.file() == "cam.yaml:3");
  CHECK(e.field() == "webcam.mount.z");
  e = ErrorOf("color:\n  high_res: maybe\n", sim::CameraConfig::Webcam());
  CHECK(e.file() == "cam.yaml:2");
  CHECK(e.field() == "webcam.color.high_res");
  CHECK(e.value() == "maybe");
  e = ErrorOf("hfov_rad: 1\ncolor:\n  render_width: 320\n", sim::CameraConfig::Webcam());
  CHECK(e.file() == "cam.yaml:3");
  CHECK_THAT(e.what(), Catch::Contains("color.render_width = 320"));
  e = ErrorOf("width: 640\n\nvfov_rad: 3\n", sim::CameraConfig::Webcam());
  CHECK(e.file() == "cam.yaml:3");
  CHECK_THAT(e.what(), Catch::Contains("vfov_rad = 3"));
  e = ErrorOf("depth:\n  min_m: 0.5\n  max_m: 100\n", sim::CameraConfig::Kinect());
  CHECK(e.file() == "cam.yaml:3");
  CHECK_THAT(e.what(), Catch::Contains("depth.max_m = 100"));
  e = ErrorOf("center_x_px: 700\n", sim::CameraConfig::Webcam());
  CHECK_THAT(e.what(), Catch::Contains("center_x_px = 700"));
}

TEST_CASE("camera: a dump reloads to the same configuration", "[camera]") {
  sim::CameraConfig k = sim::CameraConfig::Kinect();
  k.depth.axial_a = 0.1 + 0.2;
  k.mount.pitch_up_rad = -0.1;
  k.near_m = 0.07f;
  const std::string text = common::DumpYaml([&k](common::OptionsVisitor& v) { k.Visit(v); });
  CHECK(text.find("color:") == std::string::npos);
  const sim::CameraConfig back = Load(text, sim::CameraConfig::Kinect());
  CHECK(back.depth.axial_a == k.depth.axial_a);
  CHECK(back.mount.pitch_up_rad == -0.1);
  CHECK(back.near_m == 0.07f);
  sim::CameraConfig w = sim::CameraConfig::Webcam();
  w.color.sensor_model.jpeg.quality = 70;
  w.color.sensor_model.auto_exposure.metering = sim::AutoExposureOptions::Metering::kMean;
  w.color.sensor_model.distortion.k1 = 0.1 + 0.02;
  const std::string wtext = common::DumpYaml([&w](common::OptionsVisitor& v) { w.Visit(v); });
  CHECK(wtext.find("sensor_model:") != std::string::npos);
  CHECK(wtext.find("metering: mean") != std::string::npos);
  const sim::CameraConfig wback = Load(wtext, sim::CameraConfig::IdealWebcam());
  CHECK(wback.color.render_width == 1600);
  CHECK_FALSE(wback.color.sensor_model.ideal);
  CHECK(wback.color.sensor_model.jpeg.quality == 70);
  CHECK(wback.color.sensor_model.auto_exposure.metering == sim::AutoExposureOptions::Metering::kMean);
  CHECK(wback.color.sensor_model.distortion.k1 == w.color.sensor_model.distortion.k1);
  CHECK(wback.color.sensor_model.exposure_time_s == w.color.sensor_model.exposure_time_s);
}

TEST_CASE("camera: the webcam's sensor model - defaults, keys, and bad key, type and range with file, line and key",
          "[camera]") {
  // The default is the thesis's C910: the model on, manual exposure (thesis 6), no lens model.
  const sim::WebcamSensorModel m = sim::CameraConfig::Webcam().color.sensor_model;
  CHECK_FALSE(m.ideal);
  CHECK_FALSE(m.auto_exposure.enabled);
  CHECK(m.vignetting.enabled);
  CHECK(m.noise.enabled);
  CHECK(m.motion_blur.enabled);
  CHECK(m.jpeg.enabled);
  CHECK_FALSE(m.distortion.enabled);
  CHECK(m.frame_rate_hz == 30.0);
  CHECK(sim::CameraConfig::IdealWebcam().color.sensor_model.ideal);
  CHECK(sim::CameraConfig::IdealWebcam().Validate().empty());
  // Keys load.
  const sim::CameraConfig w = Load(
      "color:\n  sensor_model:\n    auto_exposure: {enabled: true, rate: 0.3, metering: mean}\n"
      "    jpeg: {quality: 60}\n    distortion: {enabled: true, k1: -0.1, undistort: true}\n",
      sim::CameraConfig::Webcam());
  CHECK(w.color.sensor_model.auto_exposure.enabled);
  CHECK(w.color.sensor_model.auto_exposure.rate == 0.3);
  CHECK(w.color.sensor_model.jpeg.quality == 60);
  CHECK(w.color.sensor_model.distortion.undistort);
  CHECK(Load("color: {sensor_model: {ideal: true}}\n", sim::CameraConfig::Webcam()).color.sensor_model.ideal);
  // An unknown key, a wrong type, out of range: file, line, dotted key, value.
  common::InputError e = ErrorOf("color:\n  sensor_model:\n    vignette: {strength: 1}\n", sim::CameraConfig::Webcam());
  CHECK(e.file() == "cam.yaml:3");
  CHECK(e.field() == "webcam.color.sensor_model.vignette");
  e = ErrorOf("color:\n  sensor_model:\n    auto_exposure:\n      enabled: sometimes\n", sim::CameraConfig::Webcam());
  CHECK(e.file() == "cam.yaml:4");
  CHECK(e.field() == "webcam.color.sensor_model.auto_exposure.enabled");
  CHECK(e.value() == "sometimes");
  e = ErrorOf("color:\n  sensor_model:\n    auto_exposure: {metering: spot}\n", sim::CameraConfig::Webcam());
  CHECK(e.field() == "webcam.color.sensor_model.auto_exposure.metering");
  e = ErrorOf("color:\n  sensor_model:\n    jpeg:\n      quality: 101\n", sim::CameraConfig::Webcam());
  CHECK(e.file() == "cam.yaml:4");
  CHECK_THAT(e.what(), Catch::Contains("color.sensor_model.jpeg.quality = 101"));
  e = ErrorOf("color:\n  sensor_model:\n    frame_rate_hz: 60\n", sim::CameraConfig::Webcam());
  CHECK_THAT(e.what(), Catch::Contains("sensor_model.exposure_time_s"));  // longer than a frame at 60 fps
  e = ErrorOf("color:\n  sensor_model:\n    noise: {read_noise_e: -1}\n", sim::CameraConfig::Webcam());
  CHECK(e.file() == "cam.yaml:3");
  CHECK_THAT(e.what(), Catch::Contains("noise.read_noise_e = -1"));
  // The ideal camera's Gaussian noise is not the sensor model's.
  e = ErrorOf("color:\n  noise_sigma: 2\n", sim::CameraConfig::Webcam());
  CHECK(e.file() == "cam.yaml:2");
  CHECK_THAT(e.what(), Catch::Contains("noise_sigma = 2") && Catch::Contains("ideal"));
  // A lens that folds the image over inside its field of view.
  e = ErrorOf("color:\n  sensor_model:\n    distortion: {enabled: true, k1: -0.9}\n", sim::CameraConfig::Webcam());
  CHECK_THAT(e.what(), Catch::Contains("distortion.k1 = -0.9") && Catch::Contains("folds"));
  CHECK(sim::DistortionFolds(-0.9, 0.0, 0.8));
  CHECK_FALSE(sim::DistortionFolds(-0.05, 0.0, 0.8));
  CHECK_FALSE(sim::DistortionFolds(0.3, 0.1, 0.8));
}
