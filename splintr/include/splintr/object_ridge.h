// Object ridge (thesis §3.3, similarity §4.1.2). Objects are recognised from an object
// database of named images (SIFT features, one k-d tree per object, Hough consensus on
// orientation and position, then a RANSAC homography with quality checks) and detected
// with boosted Haar cascades (cv::CascadeClassifier). The ridge is the "acronym": the first
// letter of each found object's name, left to right by x; the full names are kept too.
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "splintr/keypoint_ridge.h"
#include "splintr/ridge.h"

namespace cv { class CascadeClassifier; }

namespace splintr {

struct ObjectRidgeOptions {
  common::NamedPaths objects{};             // object database: name -> image file (§3.3.1, Fig. 4.4)
  common::NamedPaths cascades{};            // detectors: name -> cascade XML (§3.3.1, Fig. 4.5)
  // Recognition (§3.3.1).
  SiftOptions sift{};               // SIFT on the object images and the scene
  double ratio = 0.7;               // NN / 2nd-NN distance ratio, (0, 1] (as the keypoint ridge)
  bool brute_force = true;          // the scene's 2-NN among an object's descriptors by SIMD brute
                                    // force (ExactKnn2) where that is the k-d tree's answer bit
                                    // for bit (whole-byte descriptors, SIFT's); false = the tree
                                    // (ours, issue 18: the same answers, 3x fewer cycles)
  int orientation_bins = 24;        // orientation-difference histogram bins (§3.3.1: 24)
  int grid_cols = 8;                // position cells across the image (§3.3.1: 8, plus 2 border)
  int grid_rows = 6;                // position cells down the image (§3.3.1: 6, plus 2 border)
  int position_tolerance_cells = 1; // a match agrees when its cell is within this many cells of
                                    // the peak (Chebyshev), [0, 9]; our choice: 0 splits objects
                                    // whose centre lies on a cell border
  int min_matches = 4;              // consensus matches needed for a homography (§3.3.1: 4)
  int min_inliers = 4;              // RANSAC inliers needed, [4, 1000]
  double ransac_reprojection_px = 5.0;  // RANSAC inlier threshold in scene pixels, > 0
  // Homography quality (§3.3.1), on H in normalised coordinates (object and scene each mapped
  // to [-1, 1] along their longer side), so the numbers do not depend on image sizes. The
  // thesis tuned its thresholds "through experimentation" without giving them; these are ours:
  double min_abs_det = 1e-4;        // |det| below: degenerate (object ~1% of the scene's width)
  double max_abs_det = 4.0;         // |det| above: object larger than twice the scene
  double max_condition = 1e4;       // SVD condition number above: ill-conditioned
  // Detection (§3.3.1): cv::CascadeClassifier::detectMultiScale parameters (OpenCV defaults).
  double cascade_scale_factor = 1.1;  // > 1
  int cascade_min_neighbors = 3;      // >= 0
  int cascade_min_size_px = 24;       // smallest window side, px
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

// One object found in a scene.
struct ObjectDetection {
  std::string name;        // object name from the database or cascade
  cv::Rect2f box;          // bounding box in the fused image, px
  bool detected = false;   // false = recognised (SIFT), true = detected (cascade)
  int inliers = 0;         // RANSAC inliers (recognition only)
};

class ObjectRidgeData : public RidgeData {
 public:
  // Sorts `objects` left to right by box centre x (§3.3.2).
  explicit ObjectRidgeData(std::vector<ObjectDetection> objects);
  int FeatureCount() const override { return static_cast<int>(objects_.size()); }
  void Serialize(ByteWriter& out) const override;
  void ToJson(nlohmann::json* out) const override;
  // The acronym and each object: recognised (with its inliers) or detected, and where.
  void Describe(nlohmann::json* out) const override;
  const std::vector<ObjectDetection>& objects() const { return objects_; }
  const std::string& acronym() const { return acronym_; }
  // The objects' names, sorted, each once.
  RetrievalKeys Keys() const override;

 private:
  std::vector<ObjectDetection> objects_;
  std::string acronym_;
};

// The outcome of recognising one database object, for reports and tests.
struct RecognitionResult {
  bool found = false;
  int matches = 0;          // ratio-test matches
  int consensus = 0;        // matches agreeing with the orientation and position peaks
  int inliers = 0;          // RANSAC inliers
  cv::Mat homography;       // object image -> scene, 3x3 CV_64F (when fitted)
  std::string rejected;     // why not found, e.g. "condition number 3.2e+05 > 1e+04"
  cv::Rect2f box;
};

class ObjectRidge : public Ridge {
 public:
  // Loads the object database and cascades; throws common::InputError naming a bad file.
  explicit ObjectRidge(const ObjectRidgeOptions& options = {});
  ~ObjectRidge() override;
  const char* Name() const override { return "object"; }
  const char* ReportName() const override { return "obj"; }
  std::shared_ptr<const RidgeData> Extract(const FusedScene& scene) const override;
  RidgeSimilarity Compare(const RidgeData& input, const RidgeData& map) const override;
  // Objects move with their views (by their box centre), so the acronym is re-ordered.
  std::shared_ptr<const RidgeData> Rearranged(const std::shared_ptr<const RidgeData>& data, const ViewLayout& layout,
                                              const ViewOrder& order) const override;
  std::shared_ptr<const RidgeData> Deserialize(ByteReader& in) const override;
  const ObjectRidgeOptions& options() const { return options_; }
  void DescribeOptions(common::OptionsVisitor& v) const override;

  // Recognition of database object `index` among scene keypoints.
  RecognitionResult Recognize(size_t index, const std::vector<cv::KeyPoint>& keypoints,
                              const cv::Mat& descriptors, cv::Size scene_size) const;
  size_t database_size() const { return database_.size(); }

 private:
  struct DatabaseObject;
  struct Cascade;
  // Recognize with whether the scene's descriptors are whole bytes known (once per scene).
  RecognitionResult Recognize(size_t index, const std::vector<cv::KeyPoint>& keypoints, const cv::Mat& descriptors,
                              bool scene_whole_bytes, cv::Size scene_size) const;
  ObjectRidgeOptions options_;
  std::vector<std::unique_ptr<DatabaseObject>> database_;
  std::vector<std::unique_ptr<Cascade>> cascades_;
};

// Eq. 4.2: (numMatches + 0.5 maxSeqLength) / (1.5 maxLength), where numMatches counts shared
// letters each used once, maxSeqLength is the longest in-order shared subsequence and
// maxLength the longer acronym's length. Two empty acronyms score 1.
double ObjectSimilarity(const std::string& a, const std::string& b);
int SharedLetters(const std::string& a, const std::string& b);
int LongestCommonSubsequence(const std::string& a, const std::string& b);

}  // namespace splintr
