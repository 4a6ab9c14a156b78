#include "sim/render/webcam_model.h"

#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/rng.h"
#include "normal_stream.h"

namespace sim {
namespace {

// OpenCV's pixel coordinates put pixel centres on integers; Intrinsics' on half-integers.
constexpr double kHalfPixel = 0.5;

// The frames the AE settles over when it has no earlier view (after power-on, or when the
// capture's time is unknown), and the most it streams between two captures: 100 s at 30 fps,
// longer than any convergence.
constexpr long kMaxAeFrames = 3000;

// Decoding table of the render's values: kDecodeSteps steps over [0, kHeadroom], linear
// interpolation between them (relative error below 1e-6: far below an 8-bit level).
constexpr int kDecodeSteps = 1 << 16;

// Rec. 709 luminance weights on linear B, G, R.
constexpr float kLumaB = 0.0722f, kLumaG = 0.7152f, kLumaR = 0.2126f;

// The metering image's size.
const cv::Size kMeterSize(64, 48);

// Linear level boundaries of the 8-bit sRGB encoding: level k covers
// [SrgbDecode((k − ½)/255), SrgbDecode((k + ½)/255)); bounds[k] is the upper end of level k.
const std::array<float, 256>& LevelBounds() {
  static const std::array<float, 256> bounds = [] {
    std::array<float, 256> b{};
    for (int k = 0; k < 255; ++k) b[k] = static_cast<float>(SrgbDecode((k + 0.5) / 255.0));
    b[255] = std::numeric_limits<float>::infinity();
    return b;
  }();
  return bounds;
}

// The level of each of kLevelSteps bins of linear [0, 1] at the bin's lower end: a level is
// wider than a bin everywhere, so a value is that level or the next one.
constexpr int kLevelSteps = 1 << 16;
const std::vector<uint8_t>& LevelTable() {
  static const std::vector<uint8_t> table = [] {
    const std::array<float, 256>& bounds = LevelBounds();
    std::vector<uint8_t> t(kLevelSteps + 1);
    for (int i = 0; i <= kLevelSteps; ++i) {
      const float x = static_cast<float>(i) / kLevelSteps;
      t[i] = static_cast<uint8_t>(std::upper_bound(bounds.begin(), bounds.end(), x) - bounds.begin());
    }
    return t;
  }();
  return table;
}

// The 8-bit sRGB level of a linear value (clamped to [0, 1]), exactly the nearest level.
inline uint8_t Level(float linear, const std::vector<uint8_t>& table, const std::array<float, 256>& bounds) {
  if (!(linear > 0.0f)) return 0;
  if (linear >= 1.0f) return 255;
  uint8_t k = table[static_cast<int>(linear * kLevelSteps)];
  if (linear >= bounds[k]) ++k;
  return k;
}

// sRGB decoding of [0, kHeadroom] in kDecodeSteps steps.
const std::vector<float>& DecodeTable() {
  static const std::vector<float> table = [] {
    std::vector<float> t(kDecodeSteps + 2);
    for (int i = 0; i <= kDecodeSteps + 1; ++i)
      t[i] = static_cast<float>(SrgbDecode(static_cast<double>(i) * WebcamModel::kHeadroom / kDecodeSteps));
    return t;
  }();
  return table;
}

// Linear radiance of a render value (the shader's value / kHeadroom).
inline float Decode(float render, const std::vector<float>& table) {
  const float x = std::clamp(render, 0.0f, 1.0f) * kDecodeSteps;
  const int k = static_cast<int>(x);
  return table[k] + (x - static_cast<float>(k)) * (table[k + 1] - table[k]);
}

// The render as GL reads it back (CV_32FC4 RGBA, the shader's value / kHeadroom) to relative
// linear radiance, BGR, times the vignetting factor when `vignetting` is not empty.
cv::Mat DecodeRender(const cv::Mat& render, const cv::Mat& vignetting) {
  CV_Assert(render.type() == CV_32FC4);
  const std::vector<float>& table = DecodeTable();
  cv::Mat out(render.size(), CV_32FC3);
  cv::parallel_for_(cv::Range(0, render.rows), [&](const cv::Range& r) {
    for (int y = r.start; y < r.end; ++y) {
      const float* in = render.ptr<float>(y);
      const float* v = vignetting.empty() ? nullptr : vignetting.ptr<float>(y);
      float* o = out.ptr<float>(y);
      for (int x = 0; x < render.cols; ++x, in += 4, o += 3) {
        const float f = v ? v[x] : 1.0f;
        o[0] = f * Decode(in[2], table), o[1] = f * Decode(in[1], table), o[2] = f * Decode(in[0], table);
      }
    }
  });
  return out;
}

// The sensor's signal of one value, EMVA 1288 (see Expose): `normal` a standard normal draw.
struct SensorModelValues {
  float t, fw, k, read2;
  bool noise;
  SensorModelValues(double time_rel, double gain, const SensorNoiseOptions& o)
      : t(static_cast<float>(time_rel)), fw(static_cast<float>(o.full_well_e)),
        k(static_cast<float>(gain / o.full_well_e)),
        read2(static_cast<float>(o.read_noise_e * o.read_noise_e)), noise(o.enabled) {}
  float operator()(float linear, internal::NormalStream& normal) const {
    return Signal(linear, noise ? normal.Next() : 0.0f);
  }
  // The same with the normal draw given (read only with noise on).
  float Signal(float linear, float normal) const {
    // Electrons, saturated at the full well; shot noise (Poisson, variance μe) and read noise
    // as one Gaussian of variance μe + σ² (the Poisson's normal approximation).
    float e = std::min(std::max(linear, 0.0f) * t * fw, fw);
    if (noise) e += std::sqrt(e + read2) * normal;
    return std::clamp(e * k, 0.0f, 1.0f);
  }
};

// Each row's noise stream, so the result does not depend on the thread count.
uint64_t NoiseStream(uint64_t seed) { return common::Mix(seed ^ 0x5E450A5EB1A5ED01ull); }
internal::NormalStream RowNormals(uint64_t stream, int y) {
  return internal::NormalStream(stream + 0x9E3779B97F4A7C15ull * static_cast<uint64_t>(y + 1));
}

// The signals of one row of n values (SensorModelValues, value for value) given its normal
// draws (`normals`, used only with noise on). With AVX2 eight at a time: every operation is
// the scalar one's, in its order (max/min with the same NaN and operand rules, no fused
// multiply-add), so the floats are the same bit for bit.
void SignalRow(const float* in, const float* normals, int n, const SensorModelValues& s, float* out);

#if defined(__x86_64__)
__attribute__((target("avx2"))) int SignalRowAvx2(const float* in, const float* normals, int n,
                                                  const SensorModelValues& s, float* out) {
  const __m256 zero = _mm256_setzero_ps(), one = _mm256_set1_ps(1.0f), t = _mm256_set1_ps(s.t),
               fw = _mm256_set1_ps(s.fw), k = _mm256_set1_ps(s.k), read2 = _mm256_set1_ps(s.read2);
  int i = 0;
  for (; i + 8 <= n; i += 8) {
    // std::max(x, 0) = x < 0 ? 0 : x = max_ps(0, x); std::min(e, fw) = fw < e ? fw : e = min_ps(fw, e).
    __m256 e = _mm256_mul_ps(_mm256_mul_ps(_mm256_max_ps(zero, _mm256_loadu_ps(in + i)), t), fw);
    e = _mm256_min_ps(fw, e);
    if (s.noise)
      e = _mm256_add_ps(e, _mm256_mul_ps(_mm256_sqrt_ps(_mm256_add_ps(e, read2)), _mm256_loadu_ps(normals + i)));
    // std::clamp(v, 0, 1) = v < 0 ? 0 : (1 < v ? 1 : v).
    _mm256_storeu_ps(out + i, _mm256_min_ps(one, _mm256_max_ps(zero, _mm256_mul_ps(e, k))));
  }
  return i;
}
#endif

void SignalRow(const float* in, const float* normals, int n, const SensorModelValues& s, float* out) {
  int i = 0;
#if defined(__x86_64__)
  static const bool avx2 = __builtin_cpu_supports("avx2");
  if (avx2) i = SignalRowAvx2(in, normals, n, s, out);
#endif
  for (; i < n; ++i) out[i] = s.Signal(in[i], s.noise ? normals[i] : 0.0f);
}

}  // namespace

// Expose and ToneMap8 in one pass (what the camera does per frame): each row's normal draws,
// their signals (SignalRow), their levels.
cv::Mat ExposeToneMap8(const cv::Mat& linear, double time_rel, double gain, const SensorNoiseOptions& o,
                       uint64_t seed) {
  CV_Assert(linear.depth() == CV_32F);
  const SensorModelValues sensor(time_rel, gain, o);
  const std::vector<uint8_t>& table = LevelTable();
  const std::array<float, 256>& bounds = LevelBounds();
  const uint64_t stream = NoiseStream(seed);
  cv::Mat out(linear.size(), CV_8UC(linear.channels()));
  const int n = linear.cols * linear.channels();
  cv::parallel_for_(cv::Range(0, linear.rows), [&](const cv::Range& r) {
    std::vector<float> normals(sensor.noise ? n : 0), signal(n);
    for (int y = r.start; y < r.end; ++y) {
      internal::NormalStream normal = RowNormals(stream, y);
      for (float& v : normals) v = normal.Next();
      SignalRow(linear.ptr<float>(y), normals.data(), n, sensor, signal.data());
      uint8_t* px = out.ptr<uint8_t>(y);
      for (int i = 0; i < n; ++i) px[i] = Level(signal[i], table, bounds);
    }
  });
  return out;
}

namespace {

// OpenCV's camera matrix of intrinsics K (pixel centres on integers).
cv::Matx33d CvCameraMatrix(const Intrinsics& K) {
  return cv::Matx33d(K.fx, 0, K.cx - kHalfPixel, 0, K.fy, K.cy - kHalfPixel, 0, 0, 1);
}

// The normalised coordinates of a pixel centre (column i, row j).
glm::dvec2 Normalized(const Intrinsics& K, int i, int j) {
  return {(i + kHalfPixel - K.cx) / K.fx, (j + kHalfPixel - K.cy) / K.fy};
}

// Rotation of the optical frame O (x right, y down, z along the view) in the camera's link
// frame C (x along the view, y left, z up).
glm::dmat3 R_CO() {
  // Columns: x_O = −y_C, y_O = −z_C, z_O = x_C.
  return glm::dmat3(glm::dvec3(0, -1, 0), glm::dvec3(0, 0, -1), glm::dvec3(1, 0, 0));
}

}  // namespace

// ---------------------------------------------------------------------------------------
// Tone curve (IEC 61966-2-1)

double SrgbDecode(double v) {
  if (v <= 0) return 0;
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

double SrgbEncode(double l) {
  if (l <= 0) return 0;
  return l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055;
}

cv::Mat ToneMap8(const cv::Mat& linear) {
  CV_Assert(linear.depth() == CV_32F);
  const std::vector<uint8_t>& table = LevelTable();
  const std::array<float, 256>& bounds = LevelBounds();
  cv::Mat out(linear.size(), CV_8UC(linear.channels()));
  const int n = linear.cols * linear.channels();
  cv::parallel_for_(cv::Range(0, linear.rows), [&](const cv::Range& r) {
    for (int y = r.start; y < r.end; ++y) {
      const float* in = linear.ptr<float>(y);
      uint8_t* o = out.ptr<uint8_t>(y);
      for (int i = 0; i < n; ++i) o[i] = Level(in[i], table, bounds);
    }
  });
  return out;
}

// ---------------------------------------------------------------------------------------
// Lens

glm::dvec2 DistortNormalized(glm::dvec2 x_u, double k1, double k2) {
  const double r2 = glm::dot(x_u, x_u);
  return x_u * (1.0 + k1 * r2 + k2 * r2 * r2);
}

glm::dvec2 UndistortNormalized(glm::dvec2 x_d, double k1, double k2) {
  const double rd = glm::length(x_d);
  if (rd < 1e-12) return x_d;
  // Newton on f(r) = r (1 + k1 r² + k2 r⁴) − r_d, from r = r_d.
  double r = rd;
  for (int it = 0; it < 50; ++it) {
    const double r2 = r * r;
    const double f = r * (1 + k1 * r2 + k2 * r2 * r2) - rd;
    const double df = 1 + 3 * k1 * r2 + 5 * k2 * r2 * r2;
    const double step = f / df;
    r -= step;
    if (std::fabs(step) < 1e-14) break;
  }
  return x_d * (r / rd);
}

namespace {

// Distort's maps (cv::remap's): each distorted pixel's point in the pinhole image.
void DistortMaps(const Intrinsics& K_pinhole, const Intrinsics& K, double k1, double k2, cv::Mat* map_x,
                 cv::Mat* map_y) {
  // Each distorted pixel samples the pinhole image at its undistorted point.
  map_x->create(K.height, K.width, CV_32FC1);
  map_y->create(K.height, K.width, CV_32FC1);
  cv::parallel_for_(cv::Range(0, K.height), [&](const cv::Range& r) {
    for (int j = r.start; j < r.end; ++j) {
      float* mx = map_x->ptr<float>(j);
      float* my = map_y->ptr<float>(j);
      for (int i = 0; i < K.width; ++i) {
        const glm::dvec2 x_u = UndistortNormalized(Normalized(K, i, j), k1, k2);
        mx[i] = static_cast<float>(K_pinhole.cx + K_pinhole.fx * x_u.x - kHalfPixel);
        my[i] = static_cast<float>(K_pinhole.cy + K_pinhole.fy * x_u.y - kHalfPixel);
      }
    }
  });
}

// cv::undistort's maps of the camera (K, k1, k2), as floats.
void UndistortMaps(const Intrinsics& K, double k1, double k2, cv::Mat* map_x, cv::Mat* map_y) {
  const cv::Matx33d M = CvCameraMatrix(K);
  cv::initUndistortRectifyMap(M, cv::Vec4d(k1, k2, 0, 0), cv::Matx33d::eye(), M, cv::Size(K.width, K.height),
                              CV_32FC1, *map_x, *map_y);
}

}  // namespace

cv::Mat Distort(const cv::Mat& pinhole, const Intrinsics& K_pinhole, const Intrinsics& K, double k1, double k2,
                int interpolation) {
  cv::Mat map_x, map_y, out;
  DistortMaps(K_pinhole, K, k1, k2, &map_x, &map_y);
  cv::remap(pinhole, out, map_x, map_y, interpolation, cv::BORDER_REPLICATE);
  return out;
}

cv::Mat Undistort(const cv::Mat& distorted, const Intrinsics& K, double k1, double k2, int interpolation) {
  cv::Mat out;
  if (interpolation == cv::INTER_LINEAR) {
    cv::undistort(distorted, out, CvCameraMatrix(K), cv::Vec4d(k1, k2, 0, 0));
    return out;
  }
  cv::Mat map_x, map_y;
  UndistortMaps(K, k1, k2, &map_x, &map_y);
  cv::remap(distorted, out, map_x, map_y, interpolation, cv::BORDER_CONSTANT, cv::Scalar::all(0));
  return out;
}

// ---------------------------------------------------------------------------------------
// Vignetting

cv::Mat VignettingMap(const Intrinsics& K, const VignettingOptions& o, const LensDistortionOptions& distortion) {
  cv::Mat v(K.height, K.width, CV_32FC1);
  for (int j = 0; j < K.height; ++j) {
    float* row = v.ptr<float>(j);
    for (int i = 0; i < K.width; ++i) {
      glm::dvec2 x = Normalized(K, i, j);
      if (distortion.enabled) x = UndistortNormalized(x, distortion.k1, distortion.k2);
      // cos θ of the ray (x, y, 1): cos⁴θ = 1 / (1 + r²)².
      const double c2 = 1.0 / (1.0 + glm::dot(x, x));
      row[i] = static_cast<float>(1.0 - o.strength * (1.0 - c2 * c2));
    }
  }
  return v;
}

// ---------------------------------------------------------------------------------------
// Motion blur

glm::dvec2 BlurDisplacementPx(glm::dvec2 uv_px, const Intrinsics& K, const glm::mat4& X_RC,
                              const CaptureMotion& motion, double exposure_s, double depth_m) {
  // The camera's angular and linear velocity in its optical frame O: the base turns about
  // z_R and moves along x_R; the camera origin p_RC moves with ω × p_RC as well.
  const glm::dmat3 R_RC = glm::dmat3(glm::mat3(X_RC));
  const glm::dvec3 p_RC(X_RC[3]);
  const glm::dvec3 w_R(0, 0, motion.turn_rate_radps);
  const glm::dvec3 v_R = glm::dvec3(motion.speed_mps, 0, 0) + glm::cross(w_R, p_RC);
  const glm::dmat3 R_OR = glm::transpose(R_CO()) * glm::transpose(R_RC);
  const glm::dvec3 w = R_OR * w_R, v = R_OR * v_R;
  // A static point P (optical frame) moves relative to the camera as Ṗ = −v − ω × P; its
  // image x = P_x / P_z moves as ẋ = (Ṗ_x − x Ṗ_z) / P_z.
  const glm::dvec2 x((uv_px.x - K.cx) / K.fx, (uv_px.y - K.cy) / K.fy);
  const glm::dvec3 P = depth_m * glm::dvec3(x, 1.0);
  const glm::dvec3 dP = -v - glm::cross(w, P);
  const glm::dvec2 dx((dP.x - x.x * dP.z) / P.z, (dP.y - x.y * dP.z) / P.z);
  return exposure_s * glm::dvec2(K.fx * dx.x, K.fy * dx.y);
}

double MaxBlurPx(const Intrinsics& K, const glm::mat4& X_RC, const CaptureMotion& motion, double exposure_s,
                 double depth_m) {
  double m = 0;
  for (const double fu : {0.0, 0.5, 1.0})
    for (const double fv : {0.0, 0.5, 1.0})
      m = std::max(m, glm::length(BlurDisplacementPx({fu * K.width, fv * K.height}, K, X_RC, motion, exposure_s,
                                                     depth_m)));
  return m;
}

cv::Mat MotionBlur(const cv::Mat& linear, const Intrinsics& K, const glm::mat4& X_RC, const CaptureMotion& motion,
                   double exposure_s, const MotionBlurOptions& o) {
  const double longest = MaxBlurPx(K, X_RC, motion, exposure_s, o.scene_depth_m);
  if (!o.enabled || longest < o.min_px || longest == 0) return linear;
  // The displacement field, then the mean of the image sampled at n instants over ±½ of it.
  cv::Mat dx(linear.size(), CV_32FC1), dy(linear.size(), CV_32FC1);
  for (int j = 0; j < linear.rows; ++j)
    for (int i = 0; i < linear.cols; ++i) {
      const glm::dvec2 d =
          BlurDisplacementPx({i + kHalfPixel, j + kHalfPixel}, K, X_RC, motion, exposure_s, o.scene_depth_m);
      dx.at<float>(j, i) = static_cast<float>(d.x);
      dy.at<float>(j, i) = static_cast<float>(d.y);
    }
  const int n = std::clamp(static_cast<int>(std::ceil(longest)) + 1, 2, o.max_samples);
  cv::Mat sum = cv::Mat::zeros(linear.size(), linear.type()), sample;
  cv::Mat map_x(linear.size(), CV_32FC1), map_y(linear.size(), CV_32FC1);
  for (int k = 0; k < n; ++k) {
    const float t = static_cast<float>((k + 0.5) / n - 0.5);
    for (int j = 0; j < linear.rows; ++j) {
      const float* ddx = dx.ptr<float>(j);
      const float* ddy = dy.ptr<float>(j);
      float* mx = map_x.ptr<float>(j);
      float* my = map_y.ptr<float>(j);
      for (int i = 0; i < linear.cols; ++i) {
        mx[i] = static_cast<float>(i) - t * ddx[i];
        my[i] = static_cast<float>(j) - t * ddy[i];
      }
    }
    cv::remap(linear, sample, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    sum += sample;
  }
  return sum / static_cast<double>(n);
}

// ---------------------------------------------------------------------------------------
// Sensor

cv::Mat Expose(const cv::Mat& linear, double time_rel, double gain, const SensorNoiseOptions& o, uint64_t seed) {
  CV_Assert(linear.depth() == CV_32F);
  const SensorModelValues sensor(time_rel, gain, o);
  const uint64_t stream = NoiseStream(seed);
  cv::Mat out(linear.size(), linear.type());
  const int n = linear.cols * linear.channels();
  cv::parallel_for_(cv::Range(0, linear.rows), [&](const cv::Range& r) {
    for (int y = r.start; y < r.end; ++y) {
      internal::NormalStream normal = RowNormals(stream, y);
      const float* in = linear.ptr<float>(y);
      float* px = out.ptr<float>(y);
      for (int i = 0; i < n; ++i) px[i] = sensor(in[i], normal);
    }
  });
  return out;
}

// ---------------------------------------------------------------------------------------
// Auto exposure

cv::Mat MeteringImage(const cv::Mat& linear) {
  CV_Assert(linear.type() == CV_32FC3);
  cv::Mat luma;
  cv::transform(linear, luma, cv::Matx13f(kLumaB, kLumaG, kLumaR));
  cv::Mat meter;
  cv::resize(luma, meter, kMeterSize, 0, 0, cv::INTER_AREA);
  return meter;
}

double MeteredLuma(const cv::Mat& meter, double exposure, const AutoExposureOptions& o) {
  double sum = 0, weights = 0;
  const double half_diagonal = 0.5 * std::hypot(meter.cols, meter.rows);
  for (int j = 0; j < meter.rows; ++j)
    for (int i = 0; i < meter.cols; ++i) {
      double w = 1.0;
      if (o.metering == AutoExposureOptions::Metering::kCenterWeighted) {
        const double rho = std::hypot(i + 0.5 - 0.5 * meter.cols, j + 0.5 - 0.5 * meter.rows) / half_diagonal;
        w = std::exp(-0.5 * rho * rho / (o.center_sigma * o.center_sigma));
      }
      sum += w * SrgbEncode(std::min(exposure * meter.at<float>(j, i), 1.0));
      weights += w;
    }
  return sum / weights;
}

double AutoExposureStep(const cv::Mat& meter, double exposure, const AutoExposureOptions& o, double min_exposure,
                        double max_exposure) {
  const double m = MeteredLuma(meter, exposure, o);
  if (std::fabs(m - o.target) <= o.stable_band) return exposure;
  // A proportional step in log exposure; the metered linear luminance is floored so a black
  // frame asks for at most a 1e3 x brighter exposure.
  const double ratio = SrgbDecode(o.target) / std::max(SrgbDecode(m), SrgbDecode(o.target) * 1e-3);
  return std::clamp(exposure * std::pow(ratio, o.rate), min_exposure, max_exposure);
}

// ---------------------------------------------------------------------------------------
// JPEG

cv::Mat JpegRoundTrip(const cv::Mat& bgr8, int quality) {
  std::vector<uchar> bytes;
  cv::imencode(".jpg", bgr8, bytes, {cv::IMWRITE_JPEG_QUALITY, quality});
  return cv::imdecode(bytes, cv::IMREAD_COLOR);
}

// ---------------------------------------------------------------------------------------
// The camera

WebcamModel::WebcamModel(const CameraConfig& webcam) : camera_(webcam) {
  assert(webcam.kind == CameraConfig::Kind::kColor && !webcam.color.sensor_model.ideal);
  const WebcamSensorModel& m = camera_.color.sensor_model;
  K_ = camera_.IntrinsicsAt(camera_.RenderWidth(), camera_.RenderHeight());
  K_pinhole_ = PinholeIntrinsics(K_.width, K_.height);
  if (m.vignetting.enabled) vignetting_ = VignettingMap(K_, m.vignetting, m.distortion);
  if (m.distortion.enabled) {
    DistortMaps(K_pinhole_, K_, m.distortion.k1, m.distortion.k2, &distort_x_, &distort_y_);
    if (m.distortion.undistort) UndistortMaps(K_, m.distortion.k1, m.distortion.k2, &undistort_x_, &undistort_y_);
  }
}

cv::Mat WebcamModel::Remap(const cv::Mat& in, bool distort, int interpolation) const {
  cv::Mat out;
  if (distort) cv::remap(in, out, distort_x_, distort_y_, interpolation, cv::BORDER_REPLICATE);
  else cv::remap(in, out, undistort_x_, undistort_y_, interpolation, cv::BORDER_CONSTANT, cv::Scalar::all(0));
  return out;
}

Intrinsics WebcamModel::PinholeIntrinsics(int w, int h) const {
  Intrinsics K = camera_.IntrinsicsAt(w, h);
  const LensDistortionOptions& d = camera_.color.sensor_model.distortion;
  if (!d.enabled) return K;
  // A barrel lens sees farther out than the pinhole of the same focal length: shorten the
  // render's focal length until it covers the undistorted points of the distorted frame's
  // border (sampled along its four sides), plus two pixels for the bilinear footprint.
  const double x_edge = std::max(K.cx, w - K.cx) / K.fx, y_edge = std::max(K.cy, h - K.cy) / K.fy;
  double widen = 1.0;
  constexpr int kSamples = 256;
  for (int s = 0; s <= kSamples; ++s) {
    const double a = static_cast<double>(s) / kSamples;
    for (const glm::dvec2 x_d : {glm::dvec2((a * w - K.cx) / K.fx, -K.cy / K.fy),
                                 glm::dvec2((a * w - K.cx) / K.fx, (h - K.cy) / K.fy),
                                 glm::dvec2(-K.cx / K.fx, (a * h - K.cy) / K.fy),
                                 glm::dvec2((w - K.cx) / K.fx, (a * h - K.cy) / K.fy)}) {
      const glm::dvec2 x_u = UndistortNormalized(x_d, d.k1, d.k2);
      widen = std::max({widen, std::fabs(x_u.x) / x_edge, std::fabs(x_u.y) / y_edge});
    }
  }
  if (widen <= 1.0) return K;
  widen *= 1.0 + 2.0 / std::min(w, h);
  K.fx /= widen;
  K.fy /= widen;
  return K;
}

double WebcamModel::Exposure(const cv::Mat& meter, const CaptureMotion& motion) {
  const WebcamSensorModel& m = camera_.color.sensor_model;
  const AutoExposureOptions& ae = m.auto_exposure;
  if (!ae.enabled) return static_cast<double>(camera_.color.exposure) * camera_.color.gain;
  // Limits: the shortest exposure time at gain 1 up to the frame time at the largest gain.
  const double frame_rel = 1.0 / m.frame_rate_hz / m.exposure_time_s;
  const double lo = ae.min_exposure_time_s / m.exposure_time_s, hi = frame_rel * ae.max_gain;
  double E = std::clamp(state_.exposure, lo, hi);
  const bool known = state_.streaming && motion.time_s >= 0 && state_.time_s >= 0 && motion.time_s >= state_.time_s &&
                     state_.meter.size() == meter.size();
  if (!known) {
    // No earlier view to lag behind: the camera has been looking at this one; settle on it.
    for (long k = 0; k < kMaxAeFrames; ++k, ++state_.frames) {
      const double next = AutoExposureStep(meter, E, ae, lo, hi);
      if (next == E) break;
      E = next;
    }
  } else {
    // The frames streamed since the previous capture: the view turned from that capture's to
    // this one's (neither in between is rendered), so each frame meters the two cross-faded.
    const long n = std::min(kMaxAeFrames, static_cast<long>(std::floor((motion.time_s - state_.time_s) *
                                                                        m.frame_rate_hz + 1e-9)));
    cv::Mat blend;
    for (long k = 1; k <= n; ++k, ++state_.frames) {
      const double a = static_cast<double>(k) / static_cast<double>(n);
      cv::addWeighted(state_.meter, 1.0 - a, meter, a, 0.0, blend);
      E = AutoExposureStep(blend, E, ae, lo, hi);
    }
  }
  return E;
}

cv::Mat WebcamModel::Geometry(const cv::Mat& ids) const {
  const WebcamSensorModel& m = camera_.color.sensor_model;
  cv::Mat g = m.distortion.enabled ? Remap(ids, true, cv::INTER_NEAREST) : ids;
  if (m.distortion.enabled && m.distortion.undistort) g = Remap(g, false, cv::INTER_NEAREST);
  if (!camera_.color.high_res) return g;
  cv::Mat out;
  cv::resize(g, out, cv::Size(camera_.width, camera_.height), 0, 0, cv::INTER_NEAREST_EXACT);
  return out;
}

WebcamFrame WebcamModel::Capture(const cv::Mat& render, const cv::Mat& labels, const CaptureMotion& motion,
                                 uint64_t seed) {
  CV_Assert(render.type() == CV_32FC4 && render.size() == cv::Size(K_.width, K_.height));
  const WebcamSensorModel& m = camera_.color.sensor_model;
  WebcamFrame f;
  // Optics: the pinhole render's radiance (blurred by the camera's motion over the exposure),
  // distorted by the lens, vignetted. Labels follow the geometric stages only.
  auto optics = [&](const cv::Mat& pinhole) {
    const cv::Mat img =
        m.distortion.enabled ? Remap(pinhole, true, cv::INTER_LINEAR) : pinhole;
    if (vignetting_.empty()) return img;
    cv::Mat v3, vignetted;  // a new image: `img` may be `pinhole` itself
    cv::merge(std::vector<cv::Mat>{vignetting_, vignetting_, vignetting_}, v3);
    cv::multiply(img, v3, vignetted);
    return vignetted;
  };
  // Without a lens model the vignetting is applied while decoding (one pass); the linear
  // pinhole image is kept only when a motion blur may need it.
  const double longest_exposure_s = m.auto_exposure.enabled ? 1.0 / m.frame_rate_hz
                                                             : camera_.color.exposure * m.exposure_time_s;
  const bool lens = m.distortion.enabled;
  const bool may_blur = m.motion_blur.enabled && MaxBlurPx(K_pinhole_, camera_.X_RC(), motion, longest_exposure_s,
                                                           m.motion_blur.scene_depth_m) >= m.motion_blur.min_px;
  cv::Mat linear, optical;
  if (lens || may_blur) {
    linear = DecodeRender(render, cv::Mat());
    optical = optics(linear);
  } else {
    optical = DecodeRender(render, vignetting_);
  }
  // Exposure: manual, or the AE from the frames before this one (which meter the view
  // unblurred: a blur hardly changes a mean, and so the exposure does not depend on it).
  const cv::Mat meter = MeteringImage(optical);
  f.exposure = Exposure(meter, motion);
  const double frame_rel = 1.0 / m.frame_rate_hz / m.exposure_time_s;
  const double time_rel =
      m.auto_exposure.enabled ? std::min(f.exposure, frame_rel) : static_cast<double>(camera_.color.exposure);
  const double gain = m.auto_exposure.enabled ? f.exposure / time_rel : static_cast<double>(camera_.color.gain);
  f.exposure_time_s = time_rel * m.exposure_time_s;
  if (may_blur) {
    const cv::Mat blurred = MotionBlur(linear, K_pinhole_, camera_.X_RC(), motion, f.exposure_time_s, m.motion_blur);
    if (blurred.data != linear.data) optical = optics(blurred);
  }
  // Sensor, tone curve, the camera's JPEG.
  cv::Mat frame = ExposeToneMap8(optical, time_rel, gain, m.noise, seed);
  if (m.jpeg.enabled) frame = JpegRoundTrip(frame, m.jpeg.quality);
  // The robot's side: undistortion, downsampling to the output size.
  if (m.distortion.enabled && m.distortion.undistort) frame = Remap(frame, false, cv::INTER_LINEAR);
  const cv::Size out(camera_.width, camera_.height);
  if (!camera_.color.high_res) {
    f.rgb = frame;
  } else {
    f.rgb_hi = frame;
    cv::resize(frame, f.rgb, out, 0, 0, cv::INTER_AREA);
  }
  f.labels = Geometry(labels);
  // The state for the next capture.
  state_.streaming = true;
  state_.exposure = f.exposure;
  state_.time_s = motion.time_s;
  state_.meter = meter;
  return f;
}

}  // namespace sim
