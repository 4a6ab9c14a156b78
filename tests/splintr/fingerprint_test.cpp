#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "../support/temp_dir.h"
#include "splintr/bytes.h"
#include "splintr/compare.h"
#include "common/errors.h"
#include "splintr/fingerprint.h"
#include "splintr/keypoint_ridge.h"
#include "common/file.h"
#include "splintr/scene.h"
#include "splintr/synthetic.h"

namespace splintr {
namespace {

Fingerprint Sample(const Config& config) {
  Scene s;
  s.views.push_back({synthetic::Place({640, 480}, 8), cv::Mat()});
  s.views.push_back({synthetic::Place({640, 480}, 9), cv::Mat()});
  return config.Extract(s);
}

// Re-seals a modified body with a valid checksum, to reach the ridge decoders.
std::string Reseal(std::string bytes) {
  bytes.resize(bytes.size() - 4);
  ByteWriter w;
  w.Raw(bytes);
  w.U32(Crc32(bytes));
  return w.bytes();
}

// CRC-32 one bit at a time, by its definition (reflected polynomial 0xEDB88320).
uint32_t BitwiseCrc32(const std::string& bytes) {
  uint32_t crc = 0xFFFFFFFFu;
  for (unsigned char b : bytes) {
    crc ^= b;
    for (int k = 0; k < 8; ++k) crc = (crc & 1) ? 0xEDB88320u ^ (crc >> 1) : crc >> 1;
  }
  return crc ^ 0xFFFFFFFFu;
}

TEST_CASE("Crc32 is CRC-32 (IEEE 802.3): the check value, and the definition on any length") {
  CHECK(Crc32("123456789") == 0xCBF43926u);  // the standard check value
  CHECK(Crc32("") == 0u);
  std::string bytes;
  uint32_t x = 12345;
  for (int i = 0; i < 100003; ++i) {
    x = x * 1664525u + 1013904223u;
    bytes.push_back(static_cast<char>(x >> 24));
  }
  for (size_t n : {size_t{1}, size_t{7}, size_t{8}, size_t{33}, size_t{4096}, bytes.size()}) {
    CHECK(Crc32(std::string_view(bytes).substr(0, n)) == BitwiseCrc32(bytes.substr(0, n)));
  }
  // Unaligned starts.
  CHECK(Crc32(std::string_view(bytes).substr(3, 5000)) == BitwiseCrc32(bytes.substr(3, 5000)));
}

TEST_CASE("A fingerprint round trip is exact") {
  const Config config = Config::Defaults();
  const Fingerprint fp = Sample(config);
  REQUIRE(fp.Count("keypoint") > 100);
  REQUIRE(fp.Count("lines") > 0);
  const std::string bytes = EncodeFingerprint(fp);
  const Fingerprint back = DecodeFingerprint(config, bytes, "mem");
  CHECK(EncodeFingerprint(back) == bytes);
  for (const auto& [name, data] : fp.ridges) CHECK(back.Count(name) == data->FeatureCount());
  const CompareReport self = Compare(config, fp, fp);
  const CompareReport round = Compare(config, back, fp);
  CHECK(round.total == self.total);

  testing::TempDir dir;
  SaveFingerprint(fp, dir / "a.fng");
  CHECK(IsFingerprintFile(dir / "a.fng"));
  CHECK(EncodeFingerprint(LoadFingerprint(config, dir / "a.fng")) == bytes);
  // Saving is atomic: no temporary file is left behind.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) files += e.is_regular_file() ? 1 : 0;
  CHECK(files == 1);
}

TEST_CASE("Corrupt, truncated and wrong-version fingerprints give clear errors") {
  const Config config = Config::Defaults();
  const std::string bytes = EncodeFingerprint(Sample(config));

  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x5A;
  CHECK_THROWS_WITH(DecodeFingerprint(config, flipped, "f.fng"), Catch::Contains("f.fng") && Catch::Contains("checksum"));

  CHECK_THROWS_WITH(DecodeFingerprint(config, bytes.substr(0, bytes.size() - 100), "t.fng"), Catch::Contains("t.fng"));
  CHECK_THROWS_WITH(DecodeFingerprint(config, bytes.substr(0, 10), "s.fng"), Catch::Contains("not a SPLINTR fingerprint"));
  CHECK_THROWS_WITH(DecodeFingerprint(config, "", "e.fng"), Catch::Contains("e.fng"));
  CHECK_THROWS_WITH(DecodeFingerprint(config, "GIF89a" + bytes, "m.fng"), Catch::Contains("bad magic"));

  std::string newer = bytes;
  newer[8] = 99;  // version field, little-endian, right after the magic
  CHECK_THROWS_WITH(DecodeFingerprint(config, newer, "v.fng"), Catch::Contains("version") && Catch::Contains("99"));

  // A structurally corrupt ridge under a valid checksum: the keypoint count is absurd.
  std::string body = bytes;
  const size_t at = body.find("keypoint") + 8 + 8;  // name, then the payload length
  body[at] = '\xff';
  body[at + 1] = '\xff';
  body[at + 2] = '\xff';
  CHECK_THROWS_WITH(DecodeFingerprint(config, Reseal(body), "k.fng"), Catch::Contains("corrupt"));

  testing::TempDir dir;
  CHECK_THROWS_WITH(LoadFingerprint(config, dir / "missing.fng"), Catch::Contains("missing.fng"));
}

TEST_CASE("The JSON summary holds the documented keys") {
  const Config config = Config::Defaults();
  nlohmann::json j;
  Sample(config).ToJson(&j);
  for (const char* key : {"keypoint_count", "objects", "object_names", "line_count", "line_pixel_count", "text"}) {
    CHECK(j.contains(key));
  }
  CHECK(j["text"].is_array());
  CHECK(j["keypoint_count"].get<int>() > 100);
}

TEST_CASE("Fingerprints carry their view layout (v2) and version-1 files still read, as the fused pair") {
  const Config config = Config::Defaults();
  const Fingerprint fp = Sample(config);
  CHECK(fp.views.widths == std::vector<int>{640, 640});
  const std::string v2 = EncodeFingerprint(fp);
  CHECK(v2[8] == 3);  // version 3 has version 2's header
  CHECK(DecodeFingerprint(config, v2, "mem").views == fp.views);
  // The same fingerprint as version 1 wrote it: no view block after the version.
  std::string v1 = v2.substr(0, 8) + std::string("\x01\0\0\0", 4) + v2.substr(12 + 4 + 4 * 2);
  v1 = Reseal(v1);
  const Fingerprint old = DecodeFingerprint(config, v1, "old.fng");
  CHECK(old.views == kVersion1Views);
  for (const auto& [name, data] : fp.ridges) CHECK(old.Count(name) == data->FeatureCount());
  CHECK(Compare(config, old, fp).total == Compare(config, fp, fp).total);
  // A view block out of range is corrupt, not a crash.
  std::string bad = v2;
  bad[12] = '\x7f';
  CHECK_THROWS_WITH(DecodeFingerprint(config, Reseal(bad), "b.fng"), Catch::Contains("b.fng"));
}

TEST_CASE("Keypoint descriptors are stored as bytes (v3), exactly; version-2 float descriptors still read") {
  const Config config = Config::Defaults();
  const Fingerprint fp = Sample(config);
  const KeypointRidgeData* kd = nullptr;
  for (const auto& [name, data] : fp.ridges) {
    if (name == "keypoint") kd = dynamic_cast<const KeypointRidgeData*>(data.get());
  }
  REQUIRE(kd != nullptr);
  const cv::Mat d = kd->payload()->descriptors;
  REQUIRE(d.rows > 100);
  // SIFT's descriptors are whole numbers in [0, 255]: the byte form loses nothing.
  cv::Mat rounded;
  d.convertTo(rounded, CV_8U);
  rounded.convertTo(rounded, CV_32F);
  CHECK(cv::norm(rounded, d, cv::NORM_INF) == 0);
  const std::string v3 = EncodeFingerprint(fp);
  const Fingerprint back = DecodeFingerprint(config, v3, "v3.fng");
  const KeypointRidgeData* kb = nullptr;
  for (const auto& [name, data] : back.ridges) {
    if (name == "keypoint") kb = dynamic_cast<const KeypointRidgeData*>(data.get());
  }
  REQUIRE(kb != nullptr);
  CHECK(kb->payload()->descriptors.type() == CV_32F);
  CHECK(cv::norm(kb->payload()->descriptors, d, cv::NORM_INF) == 0);
  // The descriptors' bytes: one per value, not four.
  ByteWriter payload;
  kd->Serialize(payload);
  CHECK(payload.bytes().size() < static_cast<size_t>(d.rows) * (28 + 128) + 64);

  // The same ridge as version 2 wrote it (CV_32F descriptors) reads to the same data.
  ByteWriter p2;
  p2.U32(static_cast<uint32_t>(kd->payload()->keypoints.size()));
  for (const cv::KeyPoint& k : kd->payload()->keypoints) {
    p2.F32(k.pt.x);
    p2.F32(k.pt.y);
    p2.F32(k.size);
    p2.F32(k.angle);
    p2.F32(k.response);
    p2.I32(k.octave);
    p2.I32(k.class_id);
  }
  p2.Mat(d);
  ByteReader r2(p2.bytes());
  const auto old = KeypointRidge(KeypointRidgeOptions{}).Deserialize(r2);
  CHECK(cv::norm(static_cast<const KeypointRidgeData&>(*old).payload()->descriptors, d, cv::NORM_INF) == 0);
  CHECK(Compare(config, fp, back).total == Compare(config, fp, fp).total);

  // Descriptors that are not whole bytes keep their floats.
  cv::Mat frac = d.clone();
  frac.at<float>(0, 0) += 0.5f;
  const KeypointRidgeData fd(kd->payload()->keypoints, frac, KdTreeOptions{});
  ByteWriter pf;
  fd.Serialize(pf);
  ByteReader rf(pf.bytes());
  const auto fback = KeypointRidge(KeypointRidgeOptions{}).Deserialize(rf);
  CHECK(cv::norm(static_cast<const KeypointRidgeData&>(*fback).payload()->descriptors, frac, cv::NORM_INF) == 0);
}

}  // namespace
}  // namespace splintr
