// Hostile input to the core (issue 14): fingerprints with a valid checksum but impossible
// content, images that are truncated or too large, scenes too wide for the line ridge. Each is
// one common::InputError naming the file (or scene), the field and the value.
#include <cmath>
#include <limits>

#include <catch2/catch.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <yaml-cpp/yaml.h>

#include "../support/temp_dir.h"
#include "common/errors.h"
#include "common/file.h"
#include "splintr/bytes.h"
#include "splintr/color_ridge.h"
#include "splintr/config.h"
#include "splintr/fingerprint.h"
#include "splintr/line_ridge.h"
#include "splintr/scene.h"
#include "splintr/synthetic.h"

namespace splintr {
namespace {

// A sealed fingerprint file of the given (name, payload) records.
std::string Sealed(const std::vector<std::pair<std::string, std::string>>& records) {
  ByteWriter w;
  w.Raw("SPLINTRF");
  w.U32(kFingerprintVersion);
  static_assert(kFingerprintVersion == 3, "the header below is version 2's and 3's");
  w.U32(2);    // views: the fused pair of 640 px
  w.I32(640);
  w.I32(640);
  w.U32(static_cast<uint32_t>(records.size()));
  for (const auto& [name, payload] : records) {
    w.Str(name);
    w.Str(payload);
  }
  const uint32_t crc = Crc32(w.bytes());
  w.U32(crc);
  return w.bytes();
}

std::string ColorPayload(const cv::Mat& hist) {
  ByteWriter p;
  p.I32(1000);
  p.Mat(hist);
  return p.bytes();
}

TEST_CASE("A fingerprint with a valid checksum but a NaN histogram is refused") {
  const Config config = Config::Defaults();
  cv::Mat hist(30, 32, CV_32F, cv::Scalar(1.0 / (30 * 32)));
  REQUIRE_NOTHROW(DecodeFingerprint(config, Sealed({{"color", ColorPayload(hist)}}), "ok.fng"));
  hist.at<float>(3, 4) = std::numeric_limits<float>::quiet_NaN();
  CHECK_THROWS_WITH(DecodeFingerprint(config, Sealed({{"color", ColorPayload(hist)}}), "nan.fng"),
                    Catch::Contains("nan.fng") && Catch::Contains("ridge color") && Catch::Contains("non-finite"));
  hist.at<float>(3, 4) = std::numeric_limits<float>::infinity();
  CHECK_THROWS_AS(DecodeFingerprint(config, Sealed({{"color", ColorPayload(hist)}}), "inf.fng"), common::InputError);
}

TEST_CASE("A fingerprint with NaN descriptors or keypoint coordinates is refused") {
  const Config config = Config::Defaults();
  auto keypoints = [](float x, float descriptor) {
    ByteWriter p;
    p.U32(1);
    for (float f : {x, 5.0f, 3.0f, 90.0f, 0.1f}) p.F32(f);
    p.I32(0);
    p.I32(-1);
    p.Mat(cv::Mat(1, 128, CV_32F, cv::Scalar(descriptor)));
    return p.bytes();
  };
  REQUIRE_NOTHROW(DecodeFingerprint(config, Sealed({{"keypoint", keypoints(4.0f, 0.5f)}}), "ok.fng"));
  CHECK_THROWS_WITH(DecodeFingerprint(config, Sealed({{"keypoint", keypoints(4.0f, NAN)}}), "d.fng"),
                    Catch::Contains("d.fng") && Catch::Contains("ridge keypoint") && Catch::Contains("non-finite"));
  CHECK_THROWS_WITH(DecodeFingerprint(config, Sealed({{"keypoint", keypoints(NAN, 0.5f)}}), "k.fng"),
                    Catch::Contains("k.fng") && Catch::Contains("non-finite"));
}

TEST_CASE("A fingerprint with no ridge or a ridge stored twice is refused") {
  const Config config = Config::Defaults();
  CHECK_THROWS_WITH(DecodeFingerprint(config, Sealed({}), "zero.fng"),
                    Catch::Equals("zero.fng: field 'ridges' = '0': a fingerprint holds at least one ridge"));
  const cv::Mat hist(30, 32, CV_32F, cv::Scalar(0.001));
  CHECK_THROWS_WITH(DecodeFingerprint(config, Sealed({{"color", ColorPayload(hist)}, {"color", ColorPayload(hist)}}), "twice.fng"),
                    Catch::Equals("twice.fng: field 'ridge' = 'color': ridge stored twice"));
}

TEST_CASE("A matrix header of 2^20 x 2^20 is checked against the payload before allocating") {
  ByteWriter w;
  w.I32(1 << 20);
  w.I32(1 << 20);
  w.I32(CV_32FC4);
  w.U64(uint64_t{1} << 44);  // the size the header claims: 16 TiB, with no payload behind it
  ByteReader r(w.bytes());
  CHECK_THROWS_WITH(r.Mat(), Catch::Contains("truncated record"));
  // A payload size that disagrees with the header.
  ByteWriter v;
  v.I32(1 << 20);
  v.I32(1 << 20);
  v.I32(CV_8U);
  v.U64(16);
  ByteReader s(v.bytes());
  CHECK_THROWS_WITH(s.Mat(), Catch::Contains("payload size mismatch"));
  // Through the reader: one InputError naming the file.
  ByteWriter p;
  p.I32(1);
  p.Raw(w.bytes());
  CHECK_THROWS_WITH(DecodeFingerprint(Config::Defaults(), Sealed({{"color", p.bytes()}}), "big.fng"),
                    Catch::Contains("big.fng") && Catch::Contains("corrupt ridge data"));
}

TEST_CASE("Half a JPEG is refused naming the file and the decoder's words") {
  testing::TempDir dir;
  const cv::Mat img = synthetic::Place({640, 480}, 5);
  std::vector<uchar> jpeg;
  REQUIRE(cv::imencode(".jpg", img, jpeg));
  const std::string whole(jpeg.begin(), jpeg.end());
  const std::string ok = dir.Write("whole.jpg", whole);
  CHECK(ReadImage(ok).size() == cv::Size(640, 480));
  const std::string half = dir.Write("half.jpg", whole.substr(0, whole.size() / 2));
  CHECK_THROWS_WITH(ReadImage(half), Catch::StartsWith(half + ": corrupt or truncated JPEG (decoder: ") &&
                                         Catch::Contains("Premature end of JPEG file"));
  // Half a PNG, and bytes that are no image.
  std::vector<uchar> png;
  REQUIRE(cv::imencode(".png", img, png));
  const std::string half_png = dir.Write("half.png", std::string(png.begin(), png.begin() + png.size() / 2));
  CHECK_THROWS_WITH(ReadImage(half_png), Catch::StartsWith(half_png + ": cannot read image"));
  CHECK_THROWS_WITH(ReadImage(dir.Write("x.png", "not an image")), Catch::Contains("cannot read image"));
}

// A PNG signature and IHDR claiming `w` x `h` with nothing behind it.
std::string PngHeader(uint32_t w, uint32_t h) {
  std::string b("\x89PNG\r\n\x1a\n", 8);
  b += std::string("\0\0\0\x0d", 4) + "IHDR";
  for (uint32_t v : {w, h}) {
    for (int s = 24; s >= 0; s -= 8) b += static_cast<char>((v >> s) & 0xFF);
  }
  b += std::string("\x08\x02\0\0\0", 5) + std::string(4, '\0');  // depth, colour, ..., CRC
  return b;
}

TEST_CASE("An image beyond images.max_pixels or max_side is refused from its header") {
  testing::TempDir dir;
  const std::string huge = dir.Write("huge.png", PngHeader(100000, 100000));
  CHECK_THROWS_WITH(ReadImage(huge),
                    Catch::Equals(huge + ": field 'images.max_side' = '100000x100000': image side exceeds the limit of 16384 px"));
  const std::string big = dir.Write("big.png", PngHeader(12000, 12000));
  CHECK_THROWS_WITH(ReadImage(big), Catch::Equals(big + ": field 'images.max_pixels' = '12000x12000': image exceeds the "
                                                        "limit of 16777216 pixels"));
  // A JPEG's start-of-frame: a real file, refused under a lower limit before decoding.
  std::vector<uchar> jpeg;
  REQUIRE(cv::imencode(".jpg", synthetic::Place({640, 480}, 5), jpeg));
  const std::string j = dir.Write("a.jpg", std::string(jpeg.begin(), jpeg.end()));
  ImageLimits small;
  small.max_pixels = 640 * 480 - 1;
  CHECK_THROWS_WITH(ReadImage(j, small), Catch::Contains("'640x480'") && Catch::Contains("images.max_pixels"));
  small.max_pixels = 640 * 480;
  CHECK(ReadImage(j, small).cols == 640);
}

TEST_CASE("A 40000 px wide image or 60 fused views: a clean error, not a crash in HoughLinesP") {
  const Config config = Config::Defaults();
  Scene wide;
  wide.views.push_back({cv::Mat(480, 40000, CV_8UC3, cv::Scalar(90, 120, 150)), cv::Mat()});
  CHECK_THROWS_WITH(config.Extract(wide), Catch::Contains("images.max_side") && Catch::Contains("40000x480"));
  Scene sixty;
  const cv::Mat view = synthetic::Place({640, 480}, 12);
  for (int i = 0; i < 60; ++i) sixty.views.push_back({view, cv::Mat()});
  CHECK_THROWS_WITH(config.Extract(sixty),
                    Catch::Equals("<scene>: field 'images.max_fused_width' = '38400': fused scene of 60 views exceeds "
                                  "the limit of 16384 px"));
  // The line ridge's own guard, for scenes fused without the limits.
  LineRidge ridge{LineRidgeOptions{}};
  FusedScene fused;
  fused.bgr = cv::Mat(480, 40000, CV_8UC3, cv::Scalar(0));
  cv::line(fused.bgr, {10, 10}, {39990, 400}, cv::Scalar(255, 255, 255), 3);
  cv::cvtColor(fused.bgr, fused.gray, cv::COLOR_BGR2GRAY);
  CHECK_THROWS_WITH(ridge.Extract(fused), Catch::Contains("HoughLinesP") && Catch::Contains("40000x480"));
  // At the limit it works.
  Scene limit;
  for (int i = 0; i < 25; ++i) limit.views.push_back({view, cv::Mat()});
  CHECK(ridge.Extract(Fuse(limit))->FeatureCount() > 0);
}

TEST_CASE("images: limits load from the configuration and are range-checked") {
  CHECK(Config::Defaults().images.max_fused_width == 16384);
  CHECK(Config::FromYaml(YAML::Load("images: {max_pixels: 1000}"), "c.yaml").images.max_pixels == 1000);
  CHECK_THROWS_WITH(Config::FromYaml(YAML::Load("images:\n  max_fused_width: 40000\n"), "c.yaml"),
                    Catch::Contains("c.yaml:2") && Catch::Contains("max_fused_width = 40000"));
  CHECK(Config::Defaults().ToYaml().find("images:") != std::string::npos);
}

}  // namespace
}  // namespace splintr
