// Recognition quality of the text ridge on rendered signs (real Tesseract, no mocks).
// Floors are measured values of this deterministic set (bench_text prints the same
// numbers for --signs 24 --walls 6, its defaults), lowered by the slack named at each floor.
#include <catch2/catch.hpp>

#include "sign_scenes.h"
#include "splintr/scene.h"
#include "splintr/text/pipeline.h"
#include "splintr/text_ridge.h"

namespace splintr::text {
namespace {

using testing::Background;
using testing::RecallCount;
using testing::SignScene;
using testing::SignSpec;

const Dictionary& Cmu() {
  const TextValidationOptions o;
  return *Dictionary::Load(o.dictionary, o.user_words);
}

SignSpec CleanPlate(std::vector<std::string> lines, double width_frac) {
  SignSpec s;
  s.lines = std::move(lines);
  s.width_frac = width_frac;
  s.background = Background::kPaint;
  return s;
}

TEST_CASE("A clean room plate reads through the ridge, deterministically") {
  const SignScene sc = testing::RenderSign(CleanPlate({"515"}, 0.10));
  TextRidge ridge;
  const Scene scene{{View{sc.lo, sc.hi}}};
  const auto a = ridge.Extract(Fuse(scene));
  const auto b = ridge.Extract(Fuse(scene));
  const auto& sa = static_cast<const TextRidgeData&>(*a).sentences();
  CHECK(sa == std::vector<std::string>{"515"});
  // Same image, same sentences.
  CHECK(static_cast<const TextRidgeData&>(*b).sentences() == sa);
}

TEST_CASE("keep_images: the blob records keep the sub-images read, and the result is the same") {
  const SignScene sc = testing::RenderSign(CleanPlate({"CONFERENCE ROOM 210"}, 0.22));
  const TextRidgeOptions o;
  const auto plain = RunTextPipeline(sc.lo, sc.hi, 1, o, Cmu());
  const auto kept = RunTextPipeline(sc.lo, sc.hi, 1, o, Cmu(), /*keep_images=*/true);
  CHECK(kept.sentences == plain.sentences);
  CHECK(kept.raw == plain.raw);
  REQUIRE(kept.blob_records.size() == plain.blob_records.size());
  int read = 0;
  for (size_t i = 0; i < kept.blob_records.size(); ++i) {
    const BlobRecord& k = kept.blob_records[i];
    const BlobRecord& p = plain.blob_records[i];
    CHECK(k.blob == p.blob);
    CHECK(k.box == p.box);
    CHECK(k.raw == p.raw);
    CHECK(k.raw_rotated == p.raw_rotated);
    CHECK(p.unrotated.empty());  // not kept unless asked
    // A blob with characters kept was read from its sub-image, which is kept when asked.
    CHECK(k.unrotated.empty() == (k.components == 0));
    if (k.components > 0) {
      ++read;
      CHECK(k.unrotated.type() == CV_8UC1);
    }
  }
  CHECK(read >= 1);
  // The sentence came from a blob record that says so, with its reading.
  bool found = false;
  for (const BlobRecord& k : kept.blob_records) {
    const std::string& used = k.used_rotated ? k.raw_rotated : k.raw;
    found = found || (k.sentences > 0 && used.find("CONFERENCE") != std::string::npos);
  }
  CHECK(found);
}

TEST_CASE("Without a high-resolution companion the low-resolution image is used") {
  const SignScene sc = testing::RenderSign(CleanPlate({"ROBOTICS LAB"}, 0.25));
  TextRidge ridge;
  const auto d = ridge.Extract(Fuse(Scene{{View{sc.lo, cv::Mat()}}}));
  CHECK(static_cast<const TextRidgeData&>(*d).sentences() == std::vector<std::string>{"ROBOTICS LAB"});
}

TEST_CASE("Two fused views: blobs bounded by one view, sentences from both") {
  const SignScene left = testing::RenderSign(CleanPlate({"412B"}, 0.12));
  const SignScene right = testing::RenderSign(CleanPlate({"CONFERENCE ROOM 210"}, 0.22));
  TextRidge ridge;
  const auto d = ridge.Extract(Fuse(Scene{{View{left.lo, left.hi}, View{right.lo, right.hi}}}));
  const auto& s = static_cast<const TextRidgeData&>(*d).sentences();
  CHECK(std::find(s.begin(), s.end(), "412B") != s.end());
  CHECK(std::find(s.begin(), s.end(), "CONFERENCE ROOM 210") != s.end());
}

TEST_CASE("Detection at every scale finds a sign filling most of the view that one scale misses") {
  // Issue 17: "515" on a plate 80% of the image wide; its strokes are too wide for the
  // 640x480 compass operators, so the thesis's single scale reads nothing.
  const SignScene sc = testing::RenderSign(CleanPlate({"515"}, 0.8));
  const Dictionary& d = Cmu();
  TextRidgeOptions one, pyramid;
  pyramid.detector.scales = 3;
  const auto single = RunTextPipeline(sc.lo, sc.hi, 1, one, d);
  const auto multi = RunTextPipeline(sc.lo, sc.hi, 1, pyramid, d);
  INFO("single scale: " << single.sentences.size() << " sentences, " << single.blobs << " blobs; pyramid: "
                        << multi.blobs << " blobs");
  CHECK(std::find(single.sentences.begin(), single.sentences.end(), "515") == single.sentences.end());
  CHECK(std::find(multi.sentences.begin(), multi.sentences.end(), "515") != multi.sentences.end());
}

// The measurement: the pipeline with the companion, without it, and the whole-image
// baseline on the 1600x1200 image, over the same signs and no-text scenes.
struct Measured {
  RecallCount multi, low, base;
  int false_multi = 0, false_low = 0, false_base = 0;
};

const Measured& Measure() {
  static const Measured m = [] {
    Measured r;
    TextRidgeOptions hi;
    TextRidgeOptions lo;
    lo.use_high_resolution = false;
    const Dictionary& d = Cmu();
    for (const SignSpec& s : testing::TextSet(24, 5)) {
      const SignScene sc = testing::RenderSign(s);
      const testing::TruthWords t = testing::KeepableWords(s, d);
      r.multi.Add(t, RunTextPipeline(sc.lo, sc.hi, 1, hi, d).sentences);
      r.low.Add(t, RunTextPipeline(sc.lo, cv::Mat(), 1, lo, d).sentences);
      r.base.Add(t, WholeImageBaseline(sc.hi, hi, d));
    }
    for (const SignScene& sc : testing::NoTextSet(6, 6)) {
      r.false_multi += static_cast<int>(RunTextPipeline(sc.lo, sc.hi, 1, hi, d).sentences.size());
      r.false_low += static_cast<int>(RunTextPipeline(sc.lo, cv::Mat(), 1, lo, d).sentences.size());
      r.false_base += static_cast<int>(WholeImageBaseline(sc.hi, hi, d).size());
    }
    return r;
  }();
  return m;
}

// One test case so the set is recognised once per run (ctest runs each case in its own process).
TEST_CASE("Rendered signs: word recall floors, multi-resolution gain, baseline, false sentences") {
  const Measured& m = Measure();
  INFO("numbers " << m.multi.numbers_found << "/" << m.multi.numbers << " low " << m.low.numbers_found
                  << " base " << m.base.numbers_found << "; words " << m.multi.words_found << "/" << m.multi.words
                  << " low " << m.low.words_found << " base " << m.base.words_found);
  // Measured (Debian 12, Tesseract 5.3.0, OpenCV 4.6): numbers 8/15, words 19/51. The set
  // is deterministic; the floors allow one number and two words less for LSTM float
  // differences between CPU paths and library builds.
  constexpr double kNumberFloor = 7.0 / 15;
  constexpr double kWordFloor = 17.0 / 51;
  CHECK(m.multi.NumberRecall() >= kNumberFloor);
  CHECK(m.multi.WordRecall() >= kWordFloor);
  // The multi-resolution focus of attention reads more than the low-resolution image alone.
  CHECK(m.multi.words_found + m.multi.numbers_found > m.low.words_found + m.low.numbers_found);
  // The pipeline beats Tesseract on the whole image.
  CHECK(m.multi.words_found + m.multi.numbers_found > m.base.words_found + m.base.numbers_found);

  // False sentences on plain walls, cinder block close up, textured carpet and doors.
  INFO("false sentences: multi " << m.false_multi << " low " << m.false_low << " base " << m.false_base);
  // Measured on these 24 scenes: 0 validated false sentences for the pipeline, 1 for the
  // baseline (1600x1200). One is allowed for the same build differences.
  constexpr int kFalseCeiling = 1;
  CHECK(m.false_multi <= kFalseCeiling);
  CHECK(m.false_multi <= m.false_base);
}

}  // namespace
}  // namespace splintr::text
