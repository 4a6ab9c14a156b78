// The visual vocabulary (issue 15) on synthetic descriptors: Gaussian blobs around random
// centres, drawn from a seeded generator, stand in for SIFT descriptors of repeated structures.
#include "splintr/slam/vocabulary.h"

#include <cmath>
#include <set>

#include <catch2/catch.hpp>

#include "../../support/temp_dir.h"
#include "common/errors.h"
#include "common/rng.h"
#include "splintr/bytes.h"

namespace splintr::slam {
namespace {

constexpr int kBlobs = 8;
constexpr double kBlobSigma = 4.0;  // per dimension, in descriptor units (SIFT's are 0..255)

// Blob centres in [20, 235]^128: neighbouring blobs lie ~1000 apart in L2, members ~45 from
// their centre, so no sane clustering mixes two blobs.
std::vector<std::array<float, 128>> BlobCentres(uint64_t seed) {
  common::SplitMix64 rng(seed);
  std::vector<std::array<float, 128>> c(kBlobs);
  for (auto& centre : c) {
    for (float& x : centre) x = static_cast<float>(rng.Uniform(20, 235));
  }
  return c;
}

// One member of blob `b`: centre + N(0, sigma^2) per dimension (Box-Muller), rounded to integers
// in [0, 255] as SIFT's.
void Member(const std::array<float, 128>& centre, common::SplitMix64* rng, float* out) {
  for (int d = 0; d < 128; ++d) {
    const double u1 = 1.0 - rng->Uniform(), u2 = rng->Uniform();
    const double n = std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
    out[d] = static_cast<float>(std::clamp(std::round(centre[d] + kBlobSigma * n), 0.0, 255.0));
  }
}

// Training images: blob 0 in every image, blob 1 in the even ones, each other blob in a
// random half; `per_blob` members of each blob an image has. Row labels in `labels`.
std::vector<cv::Mat> Images(int count, int per_blob, uint64_t seed, std::vector<std::vector<int>>* labels = nullptr) {
  const auto centres = BlobCentres(42);
  common::SplitMix64 rng(seed);
  std::vector<cv::Mat> images;
  for (int i = 0; i < count; ++i) {
    std::vector<int> blobs = {0};
    if (i % 2 == 0) blobs.push_back(1);
    for (int b = 2; b < kBlobs; ++b) {
      if (rng.Below(2)) blobs.push_back(b);
    }
    cv::Mat m(static_cast<int>(blobs.size()) * per_blob, 128, CV_32F);
    std::vector<int> rows;
    int r = 0;
    for (int b : blobs) {
      for (int k = 0; k < per_blob; ++k, ++r) {
        Member(centres[b], &rng, m.ptr<float>(r));
        rows.push_back(b);
      }
    }
    images.push_back(m);
    if (labels) labels->push_back(rows);
  }
  return images;
}

VocabularyOptions Small() { return VocabularyOptions{.branching = 4, .depth = 3, .kmeans_iterations = 10, .seed = 7}; }

// The error a callable throws, as text ("" when it throws none).
template <typename F>
std::string ErrorOf(F&& f) {
  try {
    f();
  } catch (const common::InputError& e) {
    return e.what();
  }
  return "";
}

TEST_CASE("vocabulary options: defaults valid, out-of-range values named") {
  CHECK(VocabularyOptions{}.Validate().empty());
  CHECK(VocabularyOptions{}.branching == 10);
  CHECK(VocabularyOptions{}.depth == 4);  // 10^4 words: the shipped vocabulary's (assets/vocabulary/README.md)
  CHECK_THAT(VocabularyOptions{.branching = 1}.Validate(), Catch::Contains("branching"));
  CHECK_THAT(VocabularyOptions{.depth = 0}.Validate(), Catch::Contains("depth"));
  CHECK_THAT((VocabularyOptions{.branching = 10, .depth = 8}.Validate()), Catch::Contains("10^7"));
  CHECK_THAT(VocabularyOptions{.kmeans_iterations = 0}.Validate(), Catch::Contains("kmeans_iterations"));
  CHECK_THAT(VocabularyOptions{.max_descriptors = -1}.Validate(), Catch::Contains("max_descriptors"));
  const std::string e = ErrorOf([] { Vocabulary::Train(Images(4, 10, 1), VocabularyOptions{.branching = 1}); });
  CHECK_THAT(e, Catch::Contains("vocabulary") && Catch::Contains("branching = 1"));
}

TEST_CASE("vocabulary training is byte-for-byte deterministic, whatever the thread count") {
  // 30 images x ~5 blobs x 40 members = ~6000 descriptors: enough that two threads split the work.
  const std::vector<cv::Mat> images = Images(30, 40, 3);
  VocabularyOptions one = Small(), two = Small();
  one.threads = 1;
  two.threads = 2;
  const Vocabulary a = Vocabulary::Train(images, one);
  const Vocabulary b = Vocabulary::Train(images, two);
  const Vocabulary c = Vocabulary::Train(images, one);
  REQUIRE(a.WordCount() > kBlobs);
  CHECK(a.Encode() == b.Encode());
  CHECK(a.Encode() == c.Encode());
  CHECK(a.id() == b.id());

  // Saved twice: identical files.
  const testing::TempDir dir;
  a.Save(dir / "a.voc");
  b.Save(dir / "b.voc");
  CHECK(testing::Slurp(dir / "a.voc") == testing::Slurp(dir / "b.voc"));
  CHECK(testing::Slurp(dir / "a.voc") == a.Encode());

  // The sample is seeded too: a capped sample trains the same file twice.
  VocabularyOptions capped = Small();
  capped.max_descriptors = 1000;
  const Vocabulary d = Vocabulary::Train(images, capped);
  CHECK(d.provenance().sampled_descriptors == 1000);
  CHECK(d.Encode() == Vocabulary::Train(images, capped).Encode());
}

TEST_CASE("vocabulary: members of a blob share a word, other blobs have others") {
  std::vector<std::vector<int>> labels;
  const std::vector<cv::Mat> images = Images(20, 30, 5, &labels);
  // One level of kBlobs children: one word per blob.
  const Vocabulary v = Vocabulary::Train(images, VocabularyOptions{.branching = kBlobs, .depth = 1, .seed = 1});
  REQUIRE(v.WordCount() == kBlobs);
  std::vector<std::set<int>> words_of_blob(kBlobs);
  for (size_t i = 0; i < images.size(); ++i) {
    const std::vector<int> w = v.Transform(images[i]);
    REQUIRE(w.size() == labels[i].size());
    for (size_t r = 0; r < w.size(); ++r) words_of_blob[labels[i][r]].insert(w[r]);
  }
  std::set<int> all;
  for (int b = 0; b < kBlobs; ++b) {
    INFO("blob " << b);
    CHECK(words_of_blob[b].size() == 1);
    all.insert(words_of_blob[b].begin(), words_of_blob[b].end());
  }
  CHECK(all.size() == kBlobs);

  // Fresh members (not trained on) land in their blob's word; CV_8U input gives the same words.
  const auto centres = BlobCentres(42);
  common::SplitMix64 rng(99);
  cv::Mat fresh(kBlobs, 128, CV_32F);
  for (int b = 0; b < kBlobs; ++b) Member(centres[b], &rng, fresh.ptr<float>(b));
  const std::vector<int> w = v.Transform(fresh);
  for (int b = 0; b < kBlobs; ++b) CHECK(w[b] == *words_of_blob[b].begin());
  cv::Mat fresh8;
  fresh.convertTo(fresh8, CV_8U);
  CHECK(v.Transform(fresh8) == w);

  // idf = log(N / n_i): blob 0 is in every image (0), blob 1 in half of them (log 2).
  CHECK(v.idf()[*words_of_blob[0].begin()] == 0.f);
  CHECK(v.idf()[*words_of_blob[1].begin()] == Approx(std::log(2.0)).margin(1e-6));
  CHECK(v.provenance().training_images == 20);
}

TEST_CASE("vocabulary training refuses unusable input") {
  // One image: every idf would be log(1/1) = 0.
  CHECK_THAT(ErrorOf([] { Vocabulary::Train(Images(1, 10, 1), Small()); }), Catch::Contains("at least two images"));
  // Not 128-D.
  const std::string e = ErrorOf([] {
    Vocabulary::Train({cv::Mat(3, 64, CV_32F, cv::Scalar(1)), cv::Mat(3, 64, CV_32F, cv::Scalar(2))}, Small());
  });
  CHECK_THAT(e, Catch::Contains("N x 128"));
}

TEST_CASE("vocabulary save/load round trip") {
  const std::vector<cv::Mat> images = Images(12, 20, 8);
  SiftOptions sift;
  sift.contrast_threshold = 0.03;
  const Vocabulary v = Vocabulary::Train(images, Small(), sift);
  const testing::TempDir dir;
  const std::string path = dir / "v.voc";
  v.Save(path);
  const Vocabulary w = Vocabulary::Load(path);
  CHECK(w.Encode() == v.Encode());
  CHECK(w.id() == v.id());
  CHECK(w.WordCount() == v.WordCount());
  CHECK(w.idf() == v.idf());
  CHECK(w.options().branching == 4);
  CHECK(w.options().depth == 3);
  CHECK(w.provenance().sift.contrast_threshold == 0.03);
  for (const cv::Mat& m : images) CHECK(w.Transform(m) == v.Transform(m));

  // The id is the file's checksum: another training set gives another id.
  const Vocabulary other = Vocabulary::Train(Images(12, 20, 9), Small(), sift);
  CHECK(other.Encode() != v.Encode());
  CHECK(other.id() != v.id());
  const std::string encoded = v.Encode();
  ByteReader tail(std::string_view(encoded).substr(encoded.size() - 4));
  CHECK(tail.U32() == v.id());
}

TEST_CASE("vocabulary load refuses corrupt, truncated and foreign files, naming the file") {
  const Vocabulary v = Vocabulary::Train(Images(12, 20, 8), Small());
  const std::string good = v.Encode();
  const testing::TempDir dir;
  auto load = [&](const std::string& name, const std::string& bytes) {
    const std::string path = dir.Write(name, bytes);
    return ErrorOf([&] { Vocabulary::Load(path); });
  };
  const std::string ok = load("ok.voc", good);
  REQUIRE(ok.empty());

  std::string flipped = good;
  flipped[good.size() / 2] ^= 0x10;
  const std::string e1 = load("flipped.voc", flipped);
  CHECK_THAT(e1, Catch::Contains("flipped.voc") && Catch::Contains("checksum mismatch"));

  const std::string e2 = load("short.voc", good.substr(0, good.size() - 10));
  CHECK_THAT(e2, Catch::Contains("short.voc") && Catch::Contains("truncated"));
  const std::string e3 = load("stub.voc", good.substr(0, 12));
  CHECK_THAT(e3, Catch::Contains("stub.voc") && Catch::Contains("truncated"));

  std::string magic = good;
  magic[0] = 'X';
  CHECK_THAT(load("magic.voc", magic), Catch::Contains("magic.voc") && Catch::Contains("bad magic"));
  CHECK_THAT(load("empty.voc", ""), Catch::Contains("empty.voc") && Catch::Contains("bad magic"));

  std::string version = good;
  version[8] = 99;  // u32 version after the 8-byte magic
  CHECK_THAT(load("version.voc", version), Catch::Contains("version.voc") && Catch::Contains("version"));

  CHECK_THAT(load("long.voc", good + "x"), Catch::Contains("long.voc") && Catch::Contains("trailing"));
  CHECK_THAT(ErrorOf([&] { Vocabulary::Load(dir / "missing.voc"); }),
             Catch::Contains("missing.voc") && Catch::Contains("no such"));

  // A well-formed checksum over a broken tree: the root's child count beyond the branching.
  // Offsets: header 20, options 20, provenance 8 + 24 + 24 = 56, node count 4, then node 0's
  // first_child (4) and child_count (4).
  std::string tree = good.substr(0, good.size() - 4);
  tree[20 + 20 + 56 + 4 + 4] = 50;
  ByteWriter crc;
  crc.U32(Crc32(tree));
  CHECK_THAT(load("tree.voc", tree + crc.bytes()), Catch::Contains("tree.voc") && Catch::Contains("child count"));
}

}  // namespace
}  // namespace splintr::slam
