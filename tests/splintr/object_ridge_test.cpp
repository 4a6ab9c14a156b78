#include "splintr/object_ridge.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "../support/edge_cascade.h"
#include "../support/scenes.h"
#include "../support/temp_dir.h"
#include "common/errors.h"
#include "splintr/descriptor_index.h"
#include "splintr/keypoint_ridge.h"
#include "splintr/scene.h"
#include "splintr/synthetic.h"

namespace splintr {
namespace {

using testing::FusedOf;

double IoU(const cv::Rect2f& a, const cv::Rect2f& b) {
  const float inter = (a & b).area();
  return inter / (a.area() + b.area() - inter);
}

// The axis-aligned box of a w x h patch rotated by angle and scaled about `center`.
cv::Rect2f ExpectedBox(cv::Size patch, cv::Point2f center, double angle_deg, double scale) {
  const cv::RotatedRect r(center, cv::Size2f(patch.width * scale, patch.height * scale), -angle_deg);
  return r.boundingRect2f();
}

TEST_CASE("Object data describes its acronym and each object left to right") {
  nlohmann::json d;
  ObjectRidgeData({{"exit sign", cv::Rect2f(100, 0, 40, 20), true, 0}, {"IAI logo", cv::Rect2f(10, 5, 40, 30), false, 23}})
      .Describe(&d);
  CHECK(d["summary"] == "acronym Ie");
  CHECK(d["empty"] == false);
  REQUIRE(d["parts"].size() == 1);
  CHECK(d["parts"][0]["kind"] == "list");
  CHECK(d["parts"][0]["items"] ==
        std::vector<std::string>{"IAI logo (recognised, 23 inliers, x 30 px)", "exit sign (detected by cascade, x 120 px)"});
  nlohmann::json none;
  ObjectRidgeData({}).Describe(&none);
  CHECK(none["summary"] == "no object");
  CHECK(none["empty"] == true);
}

TEST_CASE("Eq. 4.2 on hand-made acronyms") {
  CHECK(ObjectSimilarity("wf", "wf") == Approx(1.0));
  // 3 shared letters, longest in-order run "ab" = 2: (3 + 1) / 4.5.
  CHECK(ObjectSimilarity("abc", "cab") == Approx(4.0 / 4.5));
  // 2 shared, in order 2, longer length 4: (2 + 1) / 6.
  CHECK(ObjectSimilarity("ab", "abcd") == Approx(0.5));
  // Reversed pair: 2 shared, in order 1: (2 + 0.5) / 3.
  CHECK(ObjectSimilarity("ba", "ab") == Approx(2.5 / 3.0));
  // Each letter is used once: "ab" against "aab" shares 2, not 3.
  CHECK(SharedLetters("aab", "ab") == 2);
  CHECK(ObjectSimilarity("aab", "ab") == Approx(3.0 / 4.5));
  CHECK(ObjectSimilarity("abc", "xyz") == 0.0);
  CHECK(LongestCommonSubsequence("wfew", "fwwe") == 2);
}

TEST_CASE("The acronym orders objects left to right") {
  ObjectRidgeData d({{"fire alarm", {300, 10, 40, 40}, false, 9},
                     {"water fountain", {20, 200, 60, 80}, true, 0},
                     {"exit sign", {500, 0, 50, 20}, false, 12}});
  CHECK(d.acronym() == "wfe");
  CHECK(d.FeatureCount() == 3);
}

TEST_CASE("A textured box pasted rotated and scaled is recognised where it was pasted") {
  testing::TempDir dir;
  const cv::Mat box = synthetic::TexturedPatch({200, 160}, 7);
  cv::imwrite(dir / "box.png", box);
  ObjectRidge ridge(ObjectRidgeOptions{.objects = {{"box", dir / "box.png"}}});
  REQUIRE(ridge.database_size() == 1);

  const double angles[] = {0, 25, -40, 90, 160};
  const double scales[] = {0.5, 0.8, 1.3};
  int found = 0, tried = 0;
  for (double angle : angles) {
    for (double scale : scales) {
      cv::Mat scene = synthetic::Place({640, 480}, 11);
      const cv::Point2f at(400, 220);
      synthetic::PasteWarped(scene, box, at, angle, scale);
      auto data = ridge.Extract(FusedOf(scene));
      const auto& objects = static_cast<const ObjectRidgeData&>(*data);
      ++tried;
      INFO("angle " << angle << " scale " << scale);
      REQUIRE(objects.FeatureCount() <= 1);
      if (objects.FeatureCount() == 1) {
        CHECK(objects.acronym() == "b");
        CHECK(IoU(objects.objects()[0].box, ExpectedBox(box.size(), at, angle, scale)) > 0.7);
        ++found;
      }
    }
  }
  // Every pose of this strongly textured box is recognised.
  CHECK(found == tried);

  // The same place without the box: nothing is found.
  auto none = ridge.Extract(FusedOf(synthetic::Place({640, 480}, 11)));
  CHECK(none->FeatureCount() == 0);
}

TEST_CASE("Recognition by brute-force 2-NN gives the k-d tree's results exactly") {
  testing::TempDir dir;
  const cv::Mat box = synthetic::TexturedPatch({200, 160}, 7), other = synthetic::TexturedPatch({160, 160}, 22);
  cv::imwrite(dir / "box.png", box);
  cv::imwrite(dir / "other.png", other);
  ObjectRidgeOptions o{.objects = {{"box", dir / "box.png"}, {"other", dir / "other.png"}}};
  o.brute_force = false;
  const ObjectRidge tree(o);
  o.brute_force = true;
  const ObjectRidge brute(o);
  int found = 0, matches = 0;
  for (double angle : {0.0, 25.0, -40.0, 160.0}) {
    for (double scale : {0.5, 0.8, 1.3}) {
      cv::Mat scene = synthetic::Place({640, 480}, 11 + static_cast<int>(angle));
      synthetic::PasteWarped(scene, box, {400, 220}, angle, scale);
      cv::Mat gray;
      cv::cvtColor(scene, gray, cv::COLOR_BGR2GRAY);
      std::vector<cv::KeyPoint> keypoints;
      cv::Mat descriptors;
      KeypointRidge::DetectSift(gray, o.sift, &keypoints, &descriptors);
      REQUIRE(WholeByteValues(descriptors));  // SIFT's values: the brute-force path is taken
      for (size_t i = 0; i < 2; ++i) {
        INFO("angle " << angle << " scale " << scale << " object " << i);
        const RecognitionResult a = tree.Recognize(i, keypoints, descriptors, gray.size());
        const RecognitionResult b = brute.Recognize(i, keypoints, descriptors, gray.size());
        CHECK(a.found == b.found);
        CHECK(a.matches == b.matches);
        CHECK(a.consensus == b.consensus);
        CHECK(a.inliers == b.inliers);
        CHECK(a.rejected == b.rejected);
        CHECK(a.box == b.box);
        if (!a.homography.empty()) CHECK(cv::norm(a.homography, b.homography, cv::NORM_INF) == 0);
        found += a.found;
        matches += a.matches;
      }
    }
  }
  CHECK(found >= 10);    // the box in (nearly) every scene: the comparison covers real fits
  CHECK(matches > 200);  // and many ratio-test matches
}

TEST_CASE("Two objects give their acronym in left-to-right order") {
  testing::TempDir dir;
  const cv::Mat w = synthetic::TexturedPatch({160, 160}, 21);
  const cv::Mat f = synthetic::TexturedPatch({160, 160}, 22);
  cv::imwrite(dir / "w.png", w);
  cv::imwrite(dir / "f.png", f);
  ObjectRidge ridge(ObjectRidgeOptions{.objects = {{"fire alarm", dir / "f.png"}, {"water fountain", dir / "w.png"}}});
  cv::Mat scene = synthetic::Place({640, 480}, 5);
  synthetic::PasteWarped(scene, w, {150, 200}, 10, 0.7);
  synthetic::PasteWarped(scene, f, {480, 260}, -15, 0.8);
  auto data = ridge.Extract(FusedOf(scene));
  CHECK(static_cast<const ObjectRidgeData&>(*data).acronym() == "wf");
}

TEST_CASE("Homography quality checks reject a degenerate fit") {
  testing::TempDir dir;
  const cv::Mat box = synthetic::TexturedPatch({200, 160}, 7);
  cv::imwrite(dir / "box.png", box);
  // A box squashed to a sliver (1% of its height): |det| collapses.
  cv::Mat scene = synthetic::Place({640, 480}, 11);
  cv::Mat sliver;
  cv::resize(box, sliver, {200, 4});
  sliver.copyTo(scene(cv::Rect(200, 200, 200, 4)));
  ObjectRidge ridge(ObjectRidgeOptions{.objects = {{"box", dir / "box.png"}}});
  CHECK(ridge.Extract(FusedOf(scene))->FeatureCount() == 0);
  // With an impossible condition-number limit every fit is rejected, with its reason.
  cv::Mat good = synthetic::Place({640, 480}, 11);
  synthetic::PasteWarped(good, box, {300, 240}, 0, 1.0);
  ObjectRidge strict(ObjectRidgeOptions{.objects = {{"box", dir / "box.png"}}, .max_condition = 1.0});
  const FusedScene fs = FusedOf(good);
  std::vector<cv::KeyPoint> kps;
  cv::Mat desc;
  KeypointRidge::DetectSift(fs.gray, SiftOptions{}, &kps, &desc);
  const RecognitionResult r = strict.Recognize(0, kps, desc, fs.gray.size());
  CHECK_FALSE(r.found);
  CHECK(r.rejected.find("condition number") != std::string::npos);
  CHECK(r.inliers >= 4);
}

using splintr::testing::kEdgeCascade;

TEST_CASE("Cascade detections enter the acronym; a bad cascade file is an input error") {
  testing::TempDir dir;
  const std::string xml = dir.Write("edge.xml", kEdgeCascade);
  ObjectRidge ridge(ObjectRidgeOptions{.cascades = {{"edge", xml}}, .cascade_min_neighbors = 1});
  // A dark square with a bright right half on a mid-grey wall: windows on its edge fire.
  cv::Mat scene(480, 640, CV_8UC3, cv::Scalar(128, 128, 128));
  cv::rectangle(scene, cv::Rect(200, 200, 30, 60), cv::Scalar(0, 0, 0), cv::FILLED);
  cv::rectangle(scene, cv::Rect(230, 200, 30, 60), cv::Scalar(255, 255, 255), cv::FILLED);
  auto data = ridge.Extract(FusedOf(scene));
  const auto& objects = static_cast<const ObjectRidgeData&>(*data);
  REQUIRE(objects.FeatureCount() >= 1);
  CHECK(objects.objects()[0].detected);
  CHECK(objects.acronym()[0] == 'e');
  // A flat wall has no edge: nothing detected.
  CHECK(ridge.Extract(FusedOf(cv::Mat(480, 640, CV_8UC3, cv::Scalar(128, 128, 128))))->FeatureCount() == 0);

  const std::string bad = dir.Write("bad.xml", "<opencv_storage><cascade>nonsense");
  CHECK_THROWS_WITH(ObjectRidge(ObjectRidgeOptions{.cascades = {{"x", bad}}}), Catch::Contains("bad.xml"));
  CHECK_THROWS_WITH(ObjectRidge(ObjectRidgeOptions{.objects = {{"x", dir / "missing.png"}}}),
                    Catch::Contains("missing.png"));
  // An object image without texture cannot be recognised.
  cv::imwrite(dir / "flat.png", cv::Mat(100, 100, CV_8UC3, cv::Scalar(50, 60, 70)));
  CHECK_THROWS_AS(ObjectRidge(ObjectRidgeOptions{.objects = {{"flat", dir / "flat.png"}}}), common::InputError);
}

}  // namespace
}  // namespace splintr
