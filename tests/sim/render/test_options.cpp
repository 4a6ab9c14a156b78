// sim/render options: defaults valid, ranges checked, YAML loading, mounts, projection.
#include <catch2/catch.hpp>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include <yaml-cpp/yaml.h>

#include "sim/render/renderer.h"

TEST_CASE("default options are valid and match the cited specs", "[render][options]") {
  const sim::RendererOptions o;
  CHECK(o.Validate().empty());
  CHECK(o.webcam.width_hi == 1600);
  CHECK(o.webcam.height_hi == 1200);
  CHECK(o.webcam.width == 640);
  CHECK(o.webcam.height == 480);
  // C910: 78° diagonal at 4:3 -> 2 atan(0.8 tan 39°).
  CHECK(o.webcam.hfov_rad == Approx(2 * std::atan(0.8 * std::tan(39.0 * M_PI / 180))).epsilon(1e-3));
  CHECK(o.depth.hfov_rad == Approx(57.0 * M_PI / 180).epsilon(1e-4));
  CHECK(o.depth.vfov_rad == Approx(43.0 * M_PI / 180).epsilon(1e-4));
  CHECK(o.depth.min_m == 0.5f);
  CHECK(o.depth.max_m == 4.5f);
}

TEST_CASE("out-of-range options are reported with field and value", "[render][options]") {
  sim::RendererOptions o;
  o.webcam.width = 5000;
  CHECK_THAT(o.Validate(), Catch::Contains("webcam.width") && Catch::Contains("5000"));
  o = {};
  o.depth.min_m = 5.0f;
  CHECK_THAT(o.Validate(), Catch::Contains("depth.min_m"));
  o = {};
  o.mount.webcam_pitch_up_rad = 3.0f;
  CHECK_THAT(o.Validate(), Catch::Contains("mount.webcam_pitch_up_rad"));
}

TEST_CASE("options load from YAML and unknown keys or bad values throw", "[render][options]") {
  const auto o = sim::RendererOptionsFromYaml(YAML::Load("{webcam: {high_res: false, noise_sigma: 2}, depth: {noise: false}}"));
  CHECK_FALSE(o.webcam.high_res);
  CHECK(o.webcam.noise_sigma == 2.0);
  CHECK_FALSE(o.depth.noise);
  CHECK_THROWS_WITH(sim::RendererOptionsFromYaml(YAML::Load("{webcam: {widht: 3}}")), Catch::Contains("webcam.widht"));
  CHECK_THROWS_WITH(sim::RendererOptionsFromYaml(YAML::Load("{depth: {max_m: 100}}")), Catch::Contains("depth.max_m"));
  CHECK_THROWS_WITH(sim::RendererOptionsFromYaml(YAML::Load("{mount: {p_BC: [1, 2]}}")), Catch::Contains("mount.p_BC"));
}

TEST_CASE("webcam mount looks forward and up 45 degrees", "[render][options]") {
  const sim::MountOptions m;
  const glm::mat4 X_WC = sim::BasePose(2, 3, M_PI / 2) * m.X_BC();
  const glm::vec3 x = glm::vec3(X_WC[0]);  // viewing direction
  CHECK(x.x == Approx(0).margin(1e-5));
  CHECK(x.y == Approx(std::cos(M_PI / 4)).epsilon(1e-5));
  CHECK(x.z == Approx(std::sin(M_PI / 4)).epsilon(1e-5));
  CHECK(X_WC[3].z == Approx(1.0f));
  // A point straight ahead projects to the image centre; one to the left lands left.
  sim::WebcamOptions w;
  glm::vec2 uv;
  REQUIRE(sim::ProjectToWebcam(glm::vec3(X_WC[3]) + x * 2.0f, X_WC, w, &uv));
  CHECK(uv.x == Approx(320).margin(1e-3));
  CHECK(uv.y == Approx(240).margin(1e-3));
  REQUIRE(sim::ProjectToWebcam(glm::vec3(X_WC[3]) + x * 2.0f + glm::vec3(-0.5f, 0, 0), X_WC, w, &uv));
  CHECK(uv.x < 320);
  CHECK_FALSE(sim::ProjectToWebcam(glm::vec3(X_WC[3]) - x, X_WC, w, &uv));
}
