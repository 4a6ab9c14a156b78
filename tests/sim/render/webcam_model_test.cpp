// The webcam model's stages on synthetic images (no OpenGL): each stage changes what it should
// and nothing else — the tone curve and its 8-bit levels, vignetting on a flat field, the
// EMVA 1288 noise variance on a flat field, JPEG as cv::imencode gives it, Brown–Conrady
// distortion of a known point and its undistortion, motion blur only with motion, auto
// exposure's convergence and lag, determinism of a sequence.
#include "sim/render/webcam_model.h"

#include <cmath>
#include <limits>
#include <vector>

#include <catch2/catch.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/rng.h"

namespace {

constexpr double kPi = 3.14159265358979323846;

// The C910 at a small output size, rendered directly (no supersampling), every stage off:
// tests switch on the one they look at.
sim::CameraConfig Bare(int w = 160, int h = 120) {
  sim::CameraConfig c = sim::CameraConfig::Webcam();
  c.width = w;
  c.height = h;
  c.color.high_res = false;
  sim::WebcamSensorModel& m = c.color.sensor_model;
  m.auto_exposure.enabled = false;
  m.vignetting.enabled = false;
  m.noise.enabled = false;
  m.motion_blur.enabled = false;
  m.jpeg.enabled = false;
  m.distortion.enabled = false;
  REQUIRE(c.Validate().empty());
  return c;
}

// A render as the renderer hands it to the model: RGBA, the shader's value / headroom.
cv::Mat Render(const cv::Mat& value_bgr) {
  cv::Mat f, rgba;
  value_bgr.convertTo(f, CV_32FC3, 1.0 / sim::WebcamModel::kHeadroom);
  cv::cvtColor(f, rgba, cv::COLOR_BGR2RGBA);
  return rgba;
}
cv::Mat FlatRender(const sim::CameraConfig& c, double value) {
  return cv::Mat(c.height, c.width, CV_32FC4, cv::Scalar::all(value / sim::WebcamModel::kHeadroom));
}
cv::Mat NoLabels(const sim::CameraConfig& c) { return cv::Mat::zeros(c.height, c.width, CV_16UC1); }

// A seeded 8-bit test pattern (values in [0, 1] as floats): noise plus a few bars.
cv::Mat Pattern(int w, int h, uint64_t seed) {
  common::SplitMix64 rng(seed);
  cv::Mat p(h, w, CV_32FC3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) p.at<cv::Vec3f>(y, x)[c] = static_cast<float>(rng.Below(256)) / 255.0f;
  return p;
}

// Linear value of an 8-bit output level.
double Linear(double level) { return sim::SrgbDecode(level / 255.0); }

// Intensity-weighted centroid of `img` (CV_32FC1) in Intrinsics' pixel coordinates (centre of
// pixel i at i + 0.5) over a window around `at`.
cv::Point2d Centroid(const cv::Mat& img, cv::Point2d at, int half = 8) {
  double s = 0, sx = 0, sy = 0;
  for (int y = static_cast<int>(at.y) - half; y <= static_cast<int>(at.y) + half; ++y)
    for (int x = static_cast<int>(at.x) - half; x <= static_cast<int>(at.x) + half; ++x) {
      const double v = img.at<float>(y, x);
      s += v, sx += v * (x + 0.5), sy += v * (y + 0.5);
    }
  return {sx / s, sy / s};
}

// A Gaussian dot (σ = 1.5 px) centred at `p` (Intrinsics' pixel coordinates).
cv::Mat Dot(int w, int h, cv::Point2d p) {
  cv::Mat img(h, w, CV_32FC1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      img.at<float>(y, x) = static_cast<float>(std::exp(-(std::pow(x + 0.5 - p.x, 2) + std::pow(y + 0.5 - p.y, 2)) /
                                                        (2 * 1.5 * 1.5)));
  return img;
}

}  // namespace

TEST_CASE("webcam model: the sRGB tone curve inverts and quantises to exactly the nearest level", "[webcam]") {
  for (double x = 0; x <= 1.0; x += 1.0 / 1024) CHECK(sim::SrgbEncode(sim::SrgbDecode(x)) == Approx(x).margin(1e-12));
  CHECK(sim::SrgbDecode(0.5) == Approx(0.214041).epsilon(1e-5));  // IEC 61966-2-1
  cv::Mat levels(1, 256, CV_32FC3);
  for (int k = 0; k < 256; ++k) levels.at<cv::Vec3f>(0, k) = cv::Vec3f::all(static_cast<float>(Linear(k)));
  const cv::Mat q = sim::ToneMap8(levels);
  for (int k = 0; k < 256; ++k) CHECK(q.at<cv::Vec3b>(0, k)[1] == k);
  cv::Mat out_of_range(1, 2, CV_32FC3);
  out_of_range.at<cv::Vec3f>(0, 0) = cv::Vec3f::all(-0.5f);
  out_of_range.at<cv::Vec3f>(0, 1) = cv::Vec3f::all(7.0f);
  const cv::Mat clipped = sim::ToneMap8(out_of_range);
  CHECK(clipped.at<cv::Vec3b>(0, 0)[0] == 0);
  CHECK(clipped.at<cv::Vec3b>(0, 1)[0] == 255);
}

TEST_CASE("webcam model: with every stage off the model gives back the ideal camera's image", "[webcam]") {
  const sim::CameraConfig c = Bare();
  sim::WebcamModel model(c);
  const cv::Mat value = Pattern(c.width, c.height, 3);
  const sim::WebcamFrame f = model.Capture(Render(value), NoLabels(c), {}, 0);
  cv::Mat ideal;
  value.convertTo(ideal, CV_8UC3, 255.0);
  CHECK(cv::norm(f.rgb, ideal, cv::NORM_INF) == 0);
  CHECK(f.rgb_hi.empty());
  CHECK(f.exposure == 1.0);
  CHECK(f.exposure_time_s == Approx(1.0 / 30));
}

TEST_CASE("webcam model: vignetting darkens a flat field's corners by 1 - s (1 - cos^4 theta) and nothing else",
          "[webcam]") {
  // The map at the C910's output size: its corner is 39 degrees off axis (78 degrees diagonal).
  const sim::CameraConfig c910 = sim::CameraConfig::Webcam();
  const sim::Intrinsics K = c910.OutputIntrinsics();
  const cv::Mat full = sim::VignettingMap(K, {.enabled = true, .strength = 1.0}, {});
  const double theta = std::atan(std::hypot((0.5 - K.cx) / K.fx, (0.5 - K.cy) / K.fy));  // first pixel's centre
  CHECK(full.at<float>(0, 0) == Approx(std::pow(std::cos(theta), 4)).epsilon(1e-6));
  CHECK(std::pow(std::cos(theta), 4) == Approx(std::pow(std::cos(39.0 * kPi / 180), 4)).margin(0.002));
  CHECK(full.at<float>(240, 320) == Approx(1.0).margin(1e-5));

  // Through the model on a flat field, default strength: corner / centre in linear output.
  sim::CameraConfig c = Bare(640, 480);
  c.color.sensor_model.vignetting.enabled = true;
  const double s = c.color.sensor_model.vignetting.strength;
  sim::WebcamModel model(c);
  const sim::WebcamFrame f = model.Capture(FlatRender(c, 200.0 / 255), NoLabels(c), {}, 0);
  const double centre = Linear(f.rgb.at<cv::Vec3b>(240, 320)[1]), corner = Linear(f.rgb.at<cv::Vec3b>(0, 0)[1]);
  // 8-bit quantisation: ±half a level, at level 200 about ±0.3% of the linear value; 1%.
  constexpr double kQuantisation = 0.01;
  CHECK(centre == Approx(Linear(200)).epsilon(kQuantisation));
  CHECK(corner / centre == Approx(1 - s * (1 - full.at<float>(0, 0))).epsilon(kQuantisation));
  CHECK(corner / centre < 0.72);  // a visible falloff: 0.68 at s = 0.5
  // Symmetric corners; the middle of the top edge in between.
  CHECK(f.rgb.at<cv::Vec3b>(0, 639) == f.rgb.at<cv::Vec3b>(0, 0));
  CHECK(f.rgb.at<cv::Vec3b>(479, 0) == f.rgb.at<cv::Vec3b>(0, 0));
  CHECK(Linear(f.rgb.at<cv::Vec3b>(0, 320)[1]) > corner);
  CHECK(Linear(f.rgb.at<cv::Vec3b>(0, 320)[1]) < centre);
  // Grey stays grey: vignetting scales all channels alike.
  CHECK(f.rgb.at<cv::Vec3b>(0, 0)[0] == f.rgb.at<cv::Vec3b>(0, 0)[2]);
}

TEST_CASE("webcam model: sensor noise on a flat field has the EMVA 1288 variance K^2 sigma_d^2 + K mu", "[webcam]") {
  const sim::SensorNoiseOptions o;  // 6000 e- full well, 3 e- read noise
  const int w = 640, h = 480;
  for (const auto& [level, time_rel, gain] : std::vector<std::tuple<double, double, double>>{
           {0.25, 1.0, 1.0}, {0.25, 0.5, 2.0}, {0.02, 1.0, 4.0}, {0.6, 1.0, 1.0}}) {
    INFO("linear " << level << ", time x" << time_rel << ", gain " << gain);
    const cv::Mat flat(h, w, CV_32FC3, cv::Scalar::all(level));
    const cv::Mat y = sim::Expose(flat, time_rel, gain, o, 11);
    cv::Scalar mean, stddev;
    cv::meanStdDev(y.reshape(1), mean, stddev);
    const double K = gain / o.full_well_e;                    // DN (full scale 1) per electron
    const double mu_e = level * time_rel * o.full_well_e;     // electrons
    const double variance = K * K * o.read_noise_e * o.read_noise_e + K * (K * mu_e);
    // N = 921600 samples: the sample variance's relative standard error is sqrt(2 / N) =
    // 0.15%, the mean's sqrt(variance / N); 1% and 5 standard errors.
    const double n = static_cast<double>(w) * h * 3;
    CHECK(mean[0] == Approx(K * mu_e).margin(5 * std::sqrt(variance / n)));
    CHECK(stddev[0] * stddev[0] == Approx(variance).epsilon(0.01));
  }
  // The camera's frame is that noise, tone-mapped: only noise on, a flat render.
  sim::CameraConfig c = Bare();
  c.color.sensor_model.noise.enabled = true;
  sim::WebcamModel model(c);
  const cv::Mat frame = model.Capture(FlatRender(c, 0.5), NoLabels(c), {}, 21).rgb;
  const cv::Mat linear(c.height, c.width, CV_32FC3, cv::Scalar::all(Linear(127.5)));
  const cv::Mat expected = sim::ToneMap8(sim::Expose(linear, 1.0, 1.0, o, 21));
  cv::Mat d;
  cv::absdiff(frame, expected, d);
  CHECK(cv::norm(d, cv::NORM_INF) <= 1);  // the render's decoding table vs the exact sRGB decode
  CHECK(cv::countNonZero(d.reshape(1)) < 0.001 * d.total() * 3);
  cv::Scalar fm, fs;
  cv::meanStdDev(frame.reshape(1), fm, fs);
  CHECK(fs[0] > 0.5);  // noise is visible in 8 bits: about 1.3 levels at mid-grey
  // Without noise: exactly the exposed signal; a seed changes the noise, the same seed not.
  const cv::Mat flat(48, 64, CV_32FC3, cv::Scalar::all(0.3));
  const cv::Mat clean = sim::Expose(flat, 0.5, 2.0, {.enabled = false}, 1);
  CHECK(cv::norm(clean, cv::Mat(48, 64, CV_32FC3, cv::Scalar::all(0.3f * 0.5f * 2.0f)), cv::NORM_INF) < 1e-6);
  CHECK(cv::norm(sim::Expose(flat, 1, 1, o, 1), sim::Expose(flat, 1, 1, o, 1), cv::NORM_INF) == 0);
  CHECK(cv::norm(sim::Expose(flat, 1, 1, o, 1), sim::Expose(flat, 1, 1, o, 2), cv::NORM_INF) > 0);
  // Saturation: past the full well the output is 1 (at gain 1) whatever the noise.
  const cv::Mat bright = sim::Expose(cv::Mat(8, 8, CV_32FC3, cv::Scalar::all(3.0)), 1, 1, {.read_noise_e = 0}, 1);
  CHECK(cv::norm(bright, cv::Mat(8, 8, CV_32FC3, cv::Scalar::all(1.0)), cv::NORM_INF) < 0.05);
}

TEST_CASE("webcam model: the one-pass exposure and tone map equals ToneMap8(Expose) value for value", "[webcam]") {
  // Rows of odd lengths (the eight-wide path's tail), values below 0, past saturation, at
  // level boundaries, and NaN; noise on and off, two gains and exposure times.
  cv::RNG rng(5);
  for (const cv::Size size : {cv::Size(1, 3), cv::Size(7, 5), cv::Size(203, 17), cv::Size(640, 8)}) {
    cv::Mat linear(size, CV_32FC3);
    rng.fill(linear, cv::RNG::UNIFORM, -0.2, 1.6);
    float* v = linear.ptr<float>(0);
    const float special[] = {0.0f, -0.0f, 1.0f, 3.0f, std::numeric_limits<float>::quiet_NaN(), 1e-8f, 0.5f};
    for (size_t i = 0; i < std::size(special) && i < linear.total() * 3; ++i) v[i] = special[i];
    for (const bool noise : {true, false}) {
      for (const auto& [time_rel, gain] : {std::pair{1.0, 1.0}, std::pair{0.37, 2.5}}) {
        INFO(size << " noise " << noise << " time " << time_rel << " gain " << gain);
        const sim::SensorNoiseOptions o{.enabled = noise};
        const cv::Mat one_pass = sim::ExposeToneMap8(linear, time_rel, gain, o, 9);
        const cv::Mat reference = sim::ToneMap8(sim::Expose(linear, time_rel, gain, o, 9));
        REQUIRE(one_pass.size() == reference.size());
        CHECK(cv::norm(one_pass, reference, cv::NORM_INF) == 0);
        CHECK(cv::norm(one_pass, cv::NORM_INF) > 0);  // not all black
      }
    }
  }
}

TEST_CASE("webcam model: JPEG at quality q is cv::imencode at q, and only JPEG changes", "[webcam]") {
  sim::CameraConfig c = Bare(320, 240);
  const cv::Mat value = Pattern(c.width, c.height, 5);
  sim::WebcamModel plain(c);
  const cv::Mat before = plain.Capture(Render(value), NoLabels(c), {}, 0).rgb;
  for (const int q : {50, 85, 95}) {
    INFO("quality " << q);
    c.color.sensor_model.jpeg = {.enabled = true, .quality = q};
    sim::WebcamModel model(c);
    const cv::Mat after = model.Capture(Render(value), NoLabels(c), {}, 0).rgb;
    std::vector<uchar> bytes;
    cv::imencode(".jpg", before, bytes, {cv::IMWRITE_JPEG_QUALITY, q});
    CHECK(cv::norm(after, cv::imdecode(bytes, cv::IMREAD_COLOR), cv::NORM_INF) == 0);
    CHECK(cv::norm(after, before, cv::NORM_INF) > 0);
  }
  // Higher quality, closer to the original (on a smooth image: per-pixel noise is lost to the
  // chroma subsampling at any quality).
  cv::Mat smooth;
  cv::GaussianBlur(before, smooth, cv::Size(0, 0), 3.0);
  CHECK(cv::PSNR(sim::JpegRoundTrip(smooth, 95), smooth) > cv::PSNR(sim::JpegRoundTrip(smooth, 50), smooth) + 3);
}

TEST_CASE("webcam model: Brown-Conrady distortion moves a known point as predicted and undistortion brings it back",
          "[webcam]") {
  // The normalised model agrees with OpenCV's projectPoints (same k1, k2) and inverts.
  for (const double k1 : {-0.05, 0.1})
    for (const glm::dvec2 x_u : {glm::dvec2(0.3, -0.2), glm::dvec2(-0.6, 0.45), glm::dvec2(0.01, 0.0)}) {
      const double k2 = 0.02;
      const glm::dvec2 x_d = sim::DistortNormalized(x_u, k1, k2);
      std::vector<cv::Point2d> projected;
      cv::projectPoints(std::vector<cv::Point3d>{{x_u.x, x_u.y, 1.0}}, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0),
                        cv::Matx33d::eye(), cv::Vec4d(k1, k2, 0, 0), projected);
      CHECK(x_d.x == Approx(projected[0].x).margin(1e-12));
      CHECK(x_d.y == Approx(projected[0].y).margin(1e-12));
      const glm::dvec2 back = sim::UndistortNormalized(x_d, k1, k2);
      CHECK(glm::length(back - x_u) < 1e-12);
    }
  // A dot in the pinhole image, distorted by the lens (the pinhole render widened for the
  // barrel, as the renderer draws it), lands where Brown-Conrady puts it; the robot's
  // undistortion (cv::undistort) puts it back.
  sim::CameraConfig c = Bare(640, 480);
  c.color.sensor_model.distortion = {.enabled = true, .k1 = -0.08, .k2 = 0.01, .undistort = false};
  REQUIRE(c.Validate().empty());
  const sim::WebcamModel model(c);
  const sim::Intrinsics K = c.OutputIntrinsics(), K_pinhole = model.PinholeIntrinsics(640, 480);
  CHECK(K_pinhole.fx < K.fx);  // a barrel lens: the render covers a wider field
  for (const cv::Point2d p : {cv::Point2d(560.3, 70.6), cv::Point2d(100.8, 400.2), cv::Point2d(330.1, 250.4)}) {
    INFO("point " << p);
    // The scene point's normalised coordinates, where the pinhole render shows it, and where the
    // distorted frame must.
    const glm::dvec2 x_u((p.x - K.cx) / K.fx, (p.y - K.cy) / K.fy);
    const cv::Point2d in_render(K_pinhole.cx + K_pinhole.fx * x_u.x, K_pinhole.cy + K_pinhole.fy * x_u.y);
    const glm::dvec2 x_d = sim::DistortNormalized(x_u, c.color.sensor_model.distortion.k1,
                                                  c.color.sensor_model.distortion.k2);
    const cv::Point2d expected(K.cx + K.fx * x_d.x, K.cy + K.fy * x_d.y);
    const cv::Mat distorted = sim::Distort(Dot(640, 480, in_render), K_pinhole, K, -0.08, 0.01);
    const cv::Point2d seen = Centroid(distorted, expected);
    // Bilinear resampling of a σ = 1.5 px dot and the lens's stretch varying across it (the
    // dot comes out slightly elliptic): its centroid is within 0.05 px (measured: < 0.02).
    constexpr double kResampleTolerancePx = 0.05;
    CHECK(std::hypot(seen.x - expected.x, seen.y - expected.y) < kResampleTolerancePx);
    CHECK(std::hypot(seen.x - p.x, seen.y - p.y) > (p.x == 330.1 ? 0.0 : 2.0));  // the lens moved it
    // Undistorted with the camera's intrinsics: back at the pinhole position of the point,
    // within two resamplings' tolerance.
    const cv::Point2d back = Centroid(sim::Undistort(distorted, K, -0.08, 0.01), p);
    CHECK(std::hypot(back.x - p.x, back.y - p.y) < 2 * kResampleTolerancePx);
  }
}

TEST_CASE("webcam model: motion blur follows the motion field, and only with motion", "[webcam]") {
  const sim::CameraConfig c910 = sim::CameraConfig::Webcam();
  const sim::Intrinsics K = c910.OutputIntrinsics();
  const glm::mat4 X_RC = c910.X_RC();
  const double T = 1.0 / 30, f = K.fx, pitch = c910.mount.pitch_up_rad;
  const glm::dvec2 centre(K.cx, K.cy);
  // At rest: nothing moves.
  CHECK(glm::length(sim::BlurDisplacementPx(centre, K, X_RC, {}, T, 2.0)) == 0);
  // Turning left at 1 rad/s: the image centre moves right by f ω T cos(pitch) (the camera
  // looks up 45 degrees, so only cos(pitch) of the yaw is a pan), whatever the depth. (The
  // mount X_RC is single precision: 1e-6.)
  const sim::CaptureMotion turn{.turn_rate_radps = 1.0};
  for (const double z : {1.0, 5.0}) {
    const glm::dvec2 d = sim::BlurDisplacementPx(centre, K, X_RC, turn, T, z);
    CHECK(d.x == Approx(f * T * std::cos(pitch)).epsilon(1e-6));
    CHECK(d.y == Approx(0.0).margin(1e-6));
  }
  // Driving forward at 0.5 m/s: the centre moves up by f v T sin(pitch) / Z (the view
  // direction is tilted up from the motion).
  const glm::dvec2 d = sim::BlurDisplacementPx(centre, K, X_RC, {.speed_mps = 0.5}, T, 2.0);
  CHECK(d.x == Approx(0.0).margin(1e-6));
  CHECK(d.y == Approx(-f * 0.5 * T * std::sin(pitch) / 2.0).epsilon(1e-6));

  // On an image: a vertical bar at the centre widens by the blur length, its light kept; a
  // motion below min_px leaves the image untouched.
  cv::Mat bars = cv::Mat::zeros(480, 640, CV_32FC3);
  bars(cv::Rect(316, 0, 8, 480)).setTo(cv::Scalar::all(1.0));
  const sim::MotionBlurOptions o;
  const cv::Mat still = sim::MotionBlur(bars, K, X_RC, {.turn_rate_radps = 1e-5}, T, o);
  CHECK(still.data == bars.data);
  const cv::Mat blurred = sim::MotionBlur(bars, K, X_RC, {.turn_rate_radps = 0.5}, T, o);
  const double length = f * T * 0.5 * std::cos(pitch);  // 6.3 px
  REQUIRE(length > 5);
  cv::Mat column;
  cv::extractChannel(blurred.row(240), column, 1);
  CHECK(cv::sum(column)[0] == Approx(8.0).epsilon(0.01));
  const int lit = cv::countNonZero(column > 0.01f);
  CHECK(lit >= 8 + static_cast<int>(length) - 1);
  CHECK(lit <= 8 + static_cast<int>(std::ceil(length)) + 2);
  // The blur is horizontal at the centre: a horizontal bar there keeps its rows.
  cv::Mat hbar = cv::Mat::zeros(480, 640, CV_32FC3);
  hbar(cv::Rect(0, 236, 640, 8)).setTo(cv::Scalar::all(1.0));
  const cv::Mat hblurred = sim::MotionBlur(hbar, K, X_RC, {.turn_rate_radps = 0.5}, T, o);
  cv::Mat centre_column;
  cv::extractChannel(hblurred.col(320), centre_column, 1);
  CHECK(cv::countNonZero(centre_column > 0.01f) <= 9);
  CHECK(centre_column.at<float>(240, 0) == Approx(1.0f));
}

TEST_CASE("webcam model: auto exposure converges toward the target frame by frame and lags a change of view",
          "[webcam]") {
  sim::AutoExposureOptions ae;
  ae.enabled = true;
  // One step corrects `rate` of the log error (outside the stable band).
  const cv::Mat dark(48, 64, CV_32FC1, cv::Scalar(0.01));
  const double m0 = sim::MeteredLuma(dark, 1.0, ae);
  const double e1 = sim::AutoExposureStep(dark, 1.0, ae, 1e-3, 1e3);
  CHECK(std::log(e1) == Approx(ae.rate * std::log(sim::SrgbDecode(ae.target) / sim::SrgbDecode(m0))).epsilon(1e-9));
  // Repeated steps converge monotonically into the band and stop there.
  double e = 1.0, last = m0;
  int frames = 0;
  while (std::fabs(sim::MeteredLuma(dark, e, ae) - ae.target) > ae.stable_band && frames < 200) {
    e = sim::AutoExposureStep(dark, e, ae, 1e-3, 1e3);
    const double m = sim::MeteredLuma(dark, e, ae);
    CHECK(m > last);
    last = m;
    ++frames;
  }
  CHECK(frames > 5);   // it lags: not in one frame
  CHECK(frames < 40);  // but within about a second at 30 fps
  CHECK(sim::AutoExposureStep(dark, e, ae, 1e-3, 1e3) == e);
  // Limits hold.
  CHECK(sim::AutoExposureStep(dark, 1.0, ae, 0.5, 1.2) == 1.2);

  // Through the camera: a dark view right after a bright one comes out dark, then brightens
  // capture by capture as the frames stream.
  sim::CameraConfig c = Bare();
  c.color.sensor_model.auto_exposure.enabled = true;
  c.color.sensor_model.auto_exposure.metering = sim::AutoExposureOptions::Metering::kMean;
  const auto& o = c.color.sensor_model.auto_exposure;
  auto luma = [&](const sim::WebcamFrame& f) { return cv::mean(f.rgb)[1] / 255.0; };
  sim::WebcamModel model(c);
  const sim::WebcamFrame bright = model.Capture(FlatRender(c, 0.9), NoLabels(c), {.time_s = 10.0}, 0);
  CHECK(std::fabs(luma(bright) - o.target) <= o.stable_band + 0.01);  // settled on its first view
  CHECK(bright.exposure < 1.0);
  const sim::WebcamFrame first_dark = model.Capture(FlatRender(c, 0.25), NoLabels(c), {.time_s = 10.0 + 1.0 / 30}, 0);
  CHECK(luma(first_dark) < o.target - o.stable_band);  // one frame later: still exposed for bright
  double previous = luma(first_dark);
  sim::WebcamFrame f = first_dark;
  for (int k = 1; k <= 10; ++k) {
    f = model.Capture(FlatRender(c, 0.25), NoLabels(c), {.time_s = 10.0 + 1.0 / 30 + 0.1 * k}, 0);
    CHECK(luma(f) >= previous);
    previous = luma(f);
  }
  CHECK(std::fabs(luma(f) - o.target) <= o.stable_band + 0.01);  // converged after a second
  // The same sequence gives the same frames; a reset camera is a fresh one.
  sim::WebcamModel again(c);
  CHECK(cv::norm(again.Capture(FlatRender(c, 0.9), NoLabels(c), {.time_s = 10.0}, 0).rgb, bright.rgb,
                 cv::NORM_INF) == 0);
  CHECK(cv::norm(again.Capture(FlatRender(c, 0.25), NoLabels(c), {.time_s = 10.0 + 1.0 / 30}, 0).rgb, first_dark.rgb,
                 cv::NORM_INF) == 0);
  model.Reset();
  CHECK(model.state().streaming == false);
  sim::WebcamModel fresh(c);
  CHECK(cv::norm(model.Capture(FlatRender(c, 0.25), NoLabels(c), {}, 0).rgb,
                 fresh.Capture(FlatRender(c, 0.25), NoLabels(c), {}, 0).rgb, cv::NORM_INF) == 0);
  // Without auto exposure the exposure is the manual one, whatever came before.
  sim::CameraConfig manual = Bare();
  manual.color.exposure = 1.5f;
  sim::WebcamModel fixed(manual);
  CHECK(fixed.Capture(FlatRender(manual, 0.9), NoLabels(manual), {.time_s = 1}, 0).exposure == 1.5);
  CHECK(fixed.Capture(FlatRender(manual, 0.1), NoLabels(manual), {.time_s = 1.1}, 0).exposure == 1.5);
}

TEST_CASE("webcam model: the default C910 capture is deterministic for a seed and its noise changes with it",
          "[webcam]") {
  sim::CameraConfig c = sim::CameraConfig::Webcam();
  c.width = 320;
  c.height = 240;
  c.color.render_width = 800;
  c.color.render_height = 600;
  const cv::Mat render = Render(Pattern(800, 600, 9));
  const cv::Mat labels = cv::Mat::zeros(600, 800, CV_16UC1);
  sim::WebcamModel a(c), b(c);
  const sim::WebcamFrame fa = a.Capture(render, labels, {}, 4), fb = b.Capture(render, labels, {}, 4);
  REQUIRE(fa.rgb_hi.size() == cv::Size(800, 600));
  REQUIRE(fa.rgb.size() == cv::Size(320, 240));
  CHECK(cv::norm(fa.rgb_hi, fb.rgb_hi, cv::NORM_INF) == 0);
  CHECK(cv::norm(fa.rgb, fb.rgb, cv::NORM_INF) == 0);
  CHECK(cv::norm(fa.rgb, a.Capture(render, labels, {}, 5).rgb, cv::NORM_INF) > 0);
}
