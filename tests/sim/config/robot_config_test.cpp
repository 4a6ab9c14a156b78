// sim::RobotConfig: defaults, a dump that reloads to the same configuration, and one error per
// section — a bad key, a wrong type and an out-of-range value — naming the file, the line and
// the dotted key.
#include <catch2/catch.hpp>

#include <yaml-cpp/yaml.h>

#include "common/errors.h"
#include "sim/config/robot_config.h"

namespace {

common::InputError ErrorOf(const std::string& text) {
  try {
    sim::RobotConfigFromYaml(YAML::Load(text), "robot.yaml");
  } catch (const common::InputError& e) {
    return e;
  }
  return common::InputError("", "", "", "no error");
}

}  // namespace

TEST_CASE("robot config: defaults are valid and the cameras are the thesis's", "[config]") {
  const sim::RobotConfig c;
  CHECK(c.Validate().empty());
  CHECK(c.webcam.kind == sim::CameraConfig::Kind::kColor);
  CHECK(c.depth.kind == sim::CameraConfig::Kind::kDepth);
  CHECK(c.webcam.mount.z_m == 0.992);
  CHECK(c.depth.mount.z_m == 0.30);
  // A null document is all defaults.
  CHECK(sim::RobotConfigFromYaml(YAML::Node(), "none").ToYaml() == c.ToYaml());
}

TEST_CASE("robot config: out-of-range values are reported with section, field and value", "[config]") {
  sim::RobotConfig c;
  c.webcam.width = 5000;
  CHECK_THAT(c.Validate(), Catch::Contains("webcam.width") && Catch::Contains("5000"));
  c = {};
  c.depth.depth.min_m = 5.0f;
  CHECK_THAT(c.Validate(), Catch::Contains("depth.min_m"));
  c = {};
  c.webcam.mount.pitch_up_rad = 3.0;
  CHECK_THAT(c.Validate(), Catch::Contains("webcam.mount.pitch_up_rad"));
}

TEST_CASE("robot config: a dump reloads to the same configuration", "[config]") {
  sim::RobotConfig c;
  c.robot.tyre_friction = 0.55;
  c.odometry.noise_per_sqrt_m = (0.1 + 0.2) / 3;  // not exact in decimal: the dump must round-trip it
  c.motion.stop_on_bump = false;
  c.capture.advance_m = 0.5;
  c.webcam.color.high_res = false;
  c.webcam.mount.z_m = 1.1;
  c.depth.depth.axial_b = 0.002;
  c.renderer.mipmap_anisotropy = 4;
  const std::string text = c.ToYaml();
  const sim::RobotConfig back = sim::RobotConfigFromYaml(YAML::Load(text), "dump.yaml");
  CHECK(back.robot.tyre_friction == 0.55);
  CHECK(back.odometry.noise_per_sqrt_m == c.odometry.noise_per_sqrt_m);
  CHECK_FALSE(back.motion.stop_on_bump);
  CHECK(back.capture.advance_m == 0.5);
  CHECK_FALSE(back.webcam.color.high_res);
  CHECK(back.webcam.mount.z_m == 1.1);
  CHECK(back.depth.depth.axial_b == 0.002);
  CHECK(back.renderer.mipmap_anisotropy == 4);
  CHECK(back.ToYaml() == text);
  for (const char* section : {"robot:", "odometry:", "motion:", "capture:", "webcam:", "depth:", "renderer:"}) {
    INFO(section);
    CHECK(("\n" + text).find(std::string("\n") + section) != std::string::npos);
  }
}

TEST_CASE("robot config: loads keys of every section over the defaults", "[config]") {
  const sim::RobotConfig c = sim::RobotConfigFromYaml(
      YAML::Load("webcam: {color: {high_res: false, noise_sigma: 2, sensor_model: {ideal: true}}}\ndepth: {depth: {noise: false}}\n"
                 "robot: {tyre_friction: 0.6}\n"),
      "robot.yaml");
  CHECK_FALSE(c.webcam.color.high_res);
  CHECK(c.webcam.color.noise_sigma == 2.0);
  CHECK_FALSE(c.depth.depth.noise);
  CHECK(c.robot.tyre_friction == 0.6);
  CHECK(c.robot.body_radius_m == sim::CreateOptions{}.body_radius_m);
  // Other keys a caller names (a drive.yaml's run keys) are accepted.
  CHECK_NOTHROW(sim::RobotConfigFromYaml(YAML::Load("seed: 3\nrobot: {}\n"), "drive.yaml", {"seed"}));
}

TEST_CASE("robot config: every section's bad key, wrong type and range name file, line and dotted key", "[config]") {
  struct Case {
    const char* text;
    const char* file;
    const char* needle;  // the dotted key (and value) in the message
  };
  for (const Case& k : std::vector<Case>{
           // unknown keys
           {"robot:\n  tyre_friction: 0.5\n  wheelz: 2\n", "robot.yaml:3", "robot.wheelz"},
           {"odometry:\n  noise: 1\n", "robot.yaml:2", "odometry.noise"},
           {"motion: {cruise: 1}\n", "robot.yaml:1", "motion.cruise"},
           {"capture:\n\n  turn: 1\n", "robot.yaml:3", "capture.turn"},
           {"webcam:\n  widht: 3\n", "robot.yaml:2", "webcam.widht"},
           {"depth:\n  depth:\n    range: 3\n", "robot.yaml:3", "depth.depth.range"},
           {"renderer:\n  msaa: 4\n", "robot.yaml:2", "renderer.msaa"},
           {"mount:\n  z: 1\n", "robot.yaml:1", "mount"},
           // wrong types
           {"robot:\n  tyre_friction: grippy\n", "robot.yaml:2", "robot.tyre_friction' = 'grippy'"},
           {"motion:\n  stop_on_bump: 1.5\n", "robot.yaml:2", "motion.stop_on_bump"},
           {"webcam:\n  mount:\n    z_m: [1, 2]\n", "robot.yaml:3", "webcam.mount.z_m"},
           {"renderer: {mipmap_anisotropy: 2.5}\n", "robot.yaml:1", "renderer.mipmap_anisotropy"},
           {"capture: 3\n", "robot.yaml:1", "capture"},
           // out of range
           {"odometry:\n  left_scale_error: 0\n  noise_per_sqrt_m: 7\n", "robot.yaml:3", "odometry.noise_per_sqrt_m = 7"},
           {"robot:\n  control_rate_hz: 70\n", "robot.yaml:2", "robot.control_rate_hz = 70"},
           {"motion:\n  settle_s: 11\n", "robot.yaml:2", "motion.settle_s = 11"},
           {"capture:\n  advance_m: -1\n", "robot.yaml:2", "capture.advance_m = -1"},
           {"depth:\n  depth:\n    max_m: 100\n", "robot.yaml:3", "depth.depth.max_m = 100"},
           {"webcam:\n  mount: {pitch_up_rad: 2}\n", "robot.yaml:2", "webcam.mount.pitch_up_rad = 2"},
           {"renderer:\n  light_sample_m: 0\n", "robot.yaml:2", "renderer.light_sample_m = 0"},
       }) {
    INFO(k.text);
    const common::InputError e = ErrorOf(k.text);
    CHECK(e.file() == k.file);
    CHECK_THAT(e.what(), Catch::Contains(k.needle));
  }
}
