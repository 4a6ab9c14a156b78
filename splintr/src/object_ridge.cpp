#include "splintr/object_ridge.h"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include "common/errors.h"
#include "common/format.h"
#include "describe.h"
#include "splintr/bytes.h"
#include "splintr/descriptor_index.h"
#include "splintr/scene.h"

namespace splintr {

// ---- Options ----------------------------------------------------------------------------
void ObjectRidgeOptions::Visit(common::OptionsVisitor& v) {
  v.Field("objects", &objects, "object database, name: image file (thesis 3.3.1, Fig. 4.4)");
  v.Field("cascades", &cascades, "Haar cascade detectors, name: cascade XML (thesis 3.3.1, Fig. 4.5)");
  v.Section("sift", "SIFT on object images and scenes", [this](common::OptionsVisitor& s) { sift.Visit(s); });
  v.Field("ratio", &ratio, "nearest/second-nearest distance ratio, (0, 1]");
  v.Field(
      "brute_force", &brute_force,
      "2-NN by SIMD brute force where it is the k-d tree's exact answer (whole-byte descriptors); false = the tree");
  v.Field("orientation_bins", &orientation_bins, "orientation-difference histogram bins (thesis 3.3.1: 24)");
  v.Field("grid_cols", &grid_cols, "position cells across the image, plus one border cell each side (thesis: 8)");
  v.Field("grid_rows", &grid_rows, "position cells down the image, plus one border cell each side (thesis: 6)");
  v.Field("position_tolerance_cells", &position_tolerance_cells,
          "a match agrees with the position peak within this many cells, [0, 9]");
  v.Field("min_matches", &min_matches, "consensus matches needed to fit a homography (thesis 3.3.1: 4)");
  v.Field("min_inliers", &min_inliers, "RANSAC inliers needed, [4, 1000]");
  v.Field("ransac_reprojection_px", &ransac_reprojection_px, "RANSAC inlier threshold in scene px, > 0");
  v.Field("min_abs_det", &min_abs_det, "reject a normalised homography with |det| below this");
  v.Field("max_abs_det", &max_abs_det, "reject a normalised homography with |det| above this");
  v.Field("max_condition", &max_condition, "reject a normalised homography with SVD condition number above this");
  v.Field("cascade_scale_factor", &cascade_scale_factor, "detectMultiScale scale step, > 1");
  v.Field("cascade_min_neighbors", &cascade_min_neighbors, "detectMultiScale neighbours, >= 0");
  v.Field("cascade_min_size_px", &cascade_min_size_px, "smallest detection window side in px, >= 1");
}

std::string ObjectRidgeOptions::Validate() const {
  for (const std::string& m :
       {sift.Validate(), common::CheckRange("ratio", ratio, 1e-9, 1.0), common::CheckRange("orientation_bins", orientation_bins, 4, 360),
        common::CheckRange("grid_cols", grid_cols, 1, 100), common::CheckRange("grid_rows", grid_rows, 1, 100),
        common::CheckRange("position_tolerance_cells", position_tolerance_cells, 0, 9),
        common::CheckRange("min_matches", min_matches, 4, 1000), common::CheckRange("min_inliers", min_inliers, 4, 1000),
        common::CheckPositive("ransac_reprojection_px", ransac_reprojection_px), common::CheckPositive("min_abs_det", min_abs_det),
        common::CheckRange("max_abs_det", max_abs_det, min_abs_det, 1e12), common::CheckRange("max_condition", max_condition, 1, 1e18),
        common::CheckRange("cascade_scale_factor", cascade_scale_factor, 1.0001, 10),
        common::CheckMin("cascade_min_neighbors", cascade_min_neighbors, 0), common::CheckMin("cascade_min_size_px", cascade_min_size_px, 1)}) {
    if (!m.empty()) return m;
  }
  for (const auto& [name, path] : objects) {
    if (name.empty()) return "objects: an object name is empty";
  }
  for (const auto& [name, path] : cascades) {
    if (name.empty()) return "cascades: a cascade name is empty";
  }
  return "";
}

// ---- Similarity (eq. 4.2) -----------------------------------------------------------------
int SharedLetters(const std::string& a, const std::string& b) {
  // Each letter of the shorter string consumes one equal letter of a copy of the longer.
  const std::string& shorter = a.size() <= b.size() ? a : b;
  std::string longer = a.size() <= b.size() ? b : a;
  int n = 0;
  for (char c : shorter) {
    const size_t pos = longer.find(c);
    if (pos != std::string::npos) {
      longer[pos] = ' ';
      ++n;
    }
  }
  return n;
}

int LongestCommonSubsequence(const std::string& a, const std::string& b) {
  std::vector<int> prev(b.size() + 1, 0), cur(b.size() + 1, 0);
  for (size_t i = 1; i <= a.size(); ++i) {
    for (size_t j = 1; j <= b.size(); ++j) {
      cur[j] = a[i - 1] == b[j - 1] ? prev[j - 1] + 1 : std::max(prev[j], cur[j - 1]);
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

double ObjectSimilarity(const std::string& a, const std::string& b) {
  const size_t max_length = std::max(a.size(), b.size());
  if (max_length == 0) return 1.0;
  return (SharedLetters(a, b) + 0.5 * LongestCommonSubsequence(a, b)) / (1.5 * max_length);
}

// ---- Data -------------------------------------------------------------------------------
ObjectRidgeData::ObjectRidgeData(std::vector<ObjectDetection> objects) : objects_(std::move(objects)) {
  // Left to right by x (§3.3.2); ties by name for a deterministic order.
  std::stable_sort(objects_.begin(), objects_.end(), [](const ObjectDetection& p, const ObjectDetection& q) {
    const float px = p.box.x + p.box.width / 2, qx = q.box.x + q.box.width / 2;
    return px != qx ? px < qx : p.name < q.name;
  });
  for (const ObjectDetection& o : objects_) acronym_ += o.name.empty() ? '?' : o.name[0];
}

RetrievalKeys ObjectRidgeData::Keys() const {
  RetrievalKeys k;
  for (const ObjectDetection& o : objects_) k.terms.push_back(o.name);
  std::sort(k.terms.begin(), k.terms.end());
  k.terms.erase(std::unique(k.terms.begin(), k.terms.end()), k.terms.end());
  return k;
}

void ObjectRidgeData::Serialize(ByteWriter& out) const {
  out.U32(static_cast<uint32_t>(objects_.size()));
  for (const ObjectDetection& o : objects_) {
    out.Str(o.name);
    out.F32(o.box.x);
    out.F32(o.box.y);
    out.F32(o.box.width);
    out.F32(o.box.height);
    out.U8(o.detected ? 1 : 0);
    out.I32(o.inliers);
  }
}

void ObjectRidgeData::ToJson(nlohmann::json* out) const {
  (*out)["objects"] = acronym_;
  std::vector<std::string> names;
  for (const ObjectDetection& o : objects_) names.push_back(o.name);
  (*out)["object_names"] = names;
}

void ObjectRidgeData::Describe(nlohmann::json* out) const {
  if (objects_.empty()) {
    internal::SetDescription(out, "no object", true);
    return;
  }
  std::vector<std::string> items;
  for (const ObjectDetection& d : objects_) {
    items.push_back(d.name + " (" +
                    (d.detected ? std::string("detected by cascade") : "recognised, " + std::to_string(d.inliers) + " inliers") +
                    ", x " + common::FormatFixed(d.box.x + d.box.width / 2, 0) + " px)");
  }
  internal::SetDescription(out, "acronym " + acronym_, false, nlohmann::json::array({internal::ListPart("objects, left to right", items)}));
}

// ---- Ridge ------------------------------------------------------------------------------
struct ObjectRidge::DatabaseObject {
  std::string name;
  cv::Size size;
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
  std::unique_ptr<DescriptorIndex> index;
  bool whole_bytes = false;  // every descriptor value a whole number in [0, 255] (SIFT's)
};

struct ObjectRidge::Cascade {
  std::string name;
  std::mutex mutex;  // detectMultiScale is not safe to call concurrently on one classifier
  cv::CascadeClassifier classifier;
};

ObjectRidge::ObjectRidge(const ObjectRidgeOptions& options) : options_(options) {
  // Object database: SIFT features of each named image, each in its own k-d tree (§3.3.1).
  for (const auto& [name, path] : options_.objects) {
    auto obj = std::make_unique<DatabaseObject>();
    obj->name = name;
    cv::Mat gray;
    cv::cvtColor(ReadImage(path), gray, cv::COLOR_BGR2GRAY);
    obj->size = gray.size();
    KeypointRidge::DetectSift(gray, options_.sift, &obj->keypoints, &obj->descriptors);
    if (obj->keypoints.size() < 4) {
      throw common::InputError(path, "object.objects." + name, std::to_string(obj->keypoints.size()) + " keypoints",
                       "object image has too little texture to recognise (need >= 4 SIFT keypoints)");
    }
    obj->index = std::make_unique<DescriptorIndex>(obj->descriptors, KdTreeOptions{});
    obj->whole_bytes = WholeByteValues(obj->descriptors);
    database_.push_back(std::move(obj));
  }
  // Cascade detectors.
  for (const auto& [name, path] : options_.cascades) {
    auto c = std::make_unique<Cascade>();
    c->name = name;
    bool ok = false;
    try {
      ok = c->classifier.load(path);
    } catch (const cv::Exception&) {
      ok = false;
    }
    if (!ok || c->classifier.empty()) {
      throw common::InputError(path, "object.cascades." + name, "", "cannot load cascade classifier XML");
    }
    cascades_.push_back(std::move(c));
  }
}

ObjectRidge::~ObjectRidge() = default;

void ObjectRidge::DescribeOptions(common::OptionsVisitor& v) const {
  ObjectRidgeOptions copy = options_;
  copy.Visit(v);
}

namespace {

// Maps a w x h image onto [-1, 1] along its longer side, centred.
cv::Matx33d Normaliser(cv::Size size) {
  const double s = 2.0 / std::max(size.width, size.height);
  return cv::Matx33d(s, 0, -s * size.width / 2.0, 0, s, -s * size.height / 2.0, 0, 0, 1);
}

bool IsConvexQuad(const std::vector<cv::Point2f>& q) {
  std::vector<cv::Point2f> hull;
  cv::convexHull(q, hull);
  return hull.size() == 4 && cv::isContourConvex(q);
}

}  // namespace

RecognitionResult ObjectRidge::Recognize(size_t index, const std::vector<cv::KeyPoint>& keypoints,
                                         const cv::Mat& descriptors, cv::Size scene) const {
  return Recognize(index, keypoints, descriptors, WholeByteValues(descriptors), scene);
}

RecognitionResult ObjectRidge::Recognize(size_t index, const std::vector<cv::KeyPoint>& keypoints,
                                         const cv::Mat& descriptors, bool scene_whole_bytes, cv::Size scene) const {
  const DatabaseObject& obj = *database_.at(index);
  const ObjectRidgeOptions& o = options_;
  RecognitionResult r;

  // 1. Ratio-test matches of scene keypoints against the object's tree.
  struct Vote {
    int scene, object;
    int bins[2];
    int cx, cy;
  };
  std::vector<Vote> votes;
  // The tree is exact (KdTreeOptions{}: eps 0), so brute force gives its answer but at a tie,
  // which fails the ratio test either way (keypoint_ridge.h, Forward).
  const bool brute =
      o.brute_force && ExactKnn2MatchesTree(KdTreeOptions{}.eps, scene_whole_bytes, obj.whole_bytes, descriptors.cols);
  const std::vector<Neighbours2> nn = brute ? ExactKnn2(descriptors, obj.descriptors) : obj.index->Knn2(descriptors);
  const double bin_width = 360.0 / o.orientation_bins;
  const cv::Point2f centre(obj.size.width / 2.f, obj.size.height / 2.f);
  const int cols = o.grid_cols + 2, rows = o.grid_rows + 2;
  for (size_t i = 0; i < nn.size(); ++i) {
    if (!PassesRatioTest(nn[i], o.ratio)) continue;
    const cv::KeyPoint& s = keypoints[i];
    const cv::KeyPoint& m = obj.keypoints[nn[i].first];
    Vote v{static_cast<int>(i), nn[i].first, {0, 0}, 0, 0};
    // Orientation difference, voting into the two nearest of the 24 bins (§3.3.1).
    double d = std::fmod(s.angle - m.angle + 720.0, 360.0);
    const double f = d / bin_width - 0.5;
    const int b0 = static_cast<int>(std::floor(f));
    v.bins[0] = (b0 % o.orientation_bins + o.orientation_bins) % o.orientation_bins;
    v.bins[1] = (v.bins[0] + 1) % o.orientation_bins;
    // Predicted object centre: rotate and scale the keypoint-to-centre offset (Lowe 2004 §7.1).
    const double scale = s.size / std::max(1e-6f, m.size);
    const double a = d * CV_PI / 180.0;
    const double ox = centre.x - m.pt.x, oy = centre.y - m.pt.y;
    const double px = s.pt.x + scale * (std::cos(a) * ox - std::sin(a) * oy);
    const double py = s.pt.y + scale * (std::sin(a) * ox + std::cos(a) * oy);
    // Position cell on the 8x6 grid plus one border cell on each side (§3.3.1).
    v.cx = std::clamp(static_cast<int>(std::floor(px / scene.width * o.grid_cols)) + 1, 0, cols - 1);
    v.cy = std::clamp(static_cast<int>(std::floor(py / scene.height * o.grid_rows)) + 1, 0, rows - 1);
    votes.push_back(v);
  }
  r.matches = static_cast<int>(votes.size());
  if (r.matches < o.min_matches) {
    r.rejected = "too few matches";
    return r;
  }

  // 2. Consensus: the orientation peak, then the position peak among its voters.
  std::vector<int> ori(o.orientation_bins, 0);
  for (const Vote& v : votes) {
    ++ori[v.bins[0]];
    ++ori[v.bins[1]];
  }
  const int peak_bin = static_cast<int>(std::max_element(ori.begin(), ori.end()) - ori.begin());
  std::vector<int> cells(cols * rows, 0);
  for (const Vote& v : votes) {
    if (v.bins[0] == peak_bin || v.bins[1] == peak_bin) ++cells[v.cy * cols + v.cx];
  }
  const int peak_cell = static_cast<int>(std::max_element(cells.begin(), cells.end()) - cells.begin());
  const int pcx = peak_cell % cols, pcy = peak_cell / cols;
  std::vector<cv::Point2f> obj_pts, scene_pts;
  for (const Vote& v : votes) {
    const bool agrees_ori = v.bins[0] == peak_bin || v.bins[1] == peak_bin;
    const bool agrees_pos = std::abs(v.cx - pcx) <= o.position_tolerance_cells &&
                            std::abs(v.cy - pcy) <= o.position_tolerance_cells;
    if (!agrees_ori || !agrees_pos) continue;
    obj_pts.push_back(obj.keypoints[v.object].pt);
    scene_pts.push_back(keypoints[v.scene].pt);
  }
  r.consensus = static_cast<int>(obj_pts.size());
  if (r.consensus < o.min_matches) {
    r.rejected = "too few consensus matches";
    return r;
  }

  // 3. RANSAC homography (OpenCV's RANSAC is seeded deterministically).
  cv::Mat inlier_mask;
  cv::Mat h = cv::findHomography(obj_pts, scene_pts, cv::RANSAC, o.ransac_reprojection_px, inlier_mask, 2000, 0.995);
  if (h.empty()) {
    r.rejected = "no homography";
    return r;
  }
  r.homography = h;
  r.inliers = cv::countNonZero(inlier_mask);
  if (r.inliers < o.min_inliers) {
    r.rejected = "too few inliers";
    return r;
  }

  // 4. Quality checks on H in normalised coordinates: |det| and condition number (§3.3.1).
  cv::Matx33d hn = Normaliser(scene) * cv::Matx33d(h) * Normaliser(obj.size).inv();
  if (std::fabs(hn(2, 2)) < 1e-12) {
    r.rejected = "homography maps the object to infinity";
    return r;
  }
  hn *= 1.0 / hn(2, 2);
  const double det = cv::determinant(hn);
  cv::Mat w;
  cv::SVD::compute(cv::Mat(hn), w, cv::SVD::NO_UV);
  const double cond = w.at<double>(0) / std::max(w.at<double>(2), 1e-300);
  char why[128] = "";
  if (std::fabs(det) < o.min_abs_det) {
    std::snprintf(why, sizeof(why), "|det| %.3g < %.3g", std::fabs(det), o.min_abs_det);
  } else if (std::fabs(det) > o.max_abs_det) {
    std::snprintf(why, sizeof(why), "|det| %.3g > %.3g", std::fabs(det), o.max_abs_det);
  } else if (cond > o.max_condition) {
    std::snprintf(why, sizeof(why), "condition number %.3g > %.3g", cond, o.max_condition);
  } else if (hn(0, 0) * hn(1, 1) - hn(0, 1) * hn(1, 0) <= 0) {
    std::snprintf(why, sizeof(why), "mirrored");
  }
  // The projected object outline must be a convex quadrilateral.
  std::vector<cv::Point2f> corners = {{0, 0},
                                      {float(obj.size.width), 0},
                                      {float(obj.size.width), float(obj.size.height)},
                                      {0, float(obj.size.height)}},
                           projected;
  cv::perspectiveTransform(corners, projected, h);
  if (!*why && !IsConvexQuad(projected)) std::snprintf(why, sizeof(why), "projected outline not convex");
  if (*why) {
    r.rejected = why;
    return r;
  }
  r.found = true;
  r.box = cv::boundingRect(projected) & cv::Rect(0, 0, scene.width, scene.height);
  return r;
}

std::shared_ptr<const RidgeData> ObjectRidge::Extract(const FusedScene& scene) const {
  std::vector<ObjectDetection> found;
  // Recognition against the object database.
  if (!database_.empty()) {
    const auto sift = KeypointRidge::SceneSift(scene, options_.sift);
    const bool whole_bytes = WholeByteValues(sift->descriptors);
    for (size_t i = 0; i < database_.size(); ++i) {
      const RecognitionResult r = Recognize(i, sift->keypoints, sift->descriptors, whole_bytes, scene.gray.size());
      if (r.found) found.push_back({database_[i]->name, r.box, false, r.inliers});
    }
  }
  // Detection with each cascade.
  for (const auto& c : cascades_) {
    std::vector<cv::Rect> boxes;
    {
      std::lock_guard<std::mutex> lock(c->mutex);
      c->classifier.detectMultiScale(scene.gray, boxes, options_.cascade_scale_factor, options_.cascade_min_neighbors,
                                     0, cv::Size(options_.cascade_min_size_px, options_.cascade_min_size_px));
    }
    for (const cv::Rect& b : boxes) found.push_back({c->name, cv::Rect2f(b), true, 0});
  }
  return std::make_shared<ObjectRidgeData>(std::move(found));
}

RidgeSimilarity ObjectRidge::Compare(const RidgeData& input, const RidgeData& map) const {
  RidgeSimilarity s;
  s.value = ObjectSimilarity(static_cast<const ObjectRidgeData&>(input).acronym(),
                             static_cast<const ObjectRidgeData&>(map).acronym());
  return s;
}

std::shared_ptr<const RidgeData> ObjectRidge::Rearranged(const std::shared_ptr<const RidgeData>& data,
                                                         const ViewLayout& layout, const ViewOrder& order) const {
  if (!layout.known() || IsIdentity(order)) return data;
  std::vector<ObjectDetection> moved = static_cast<const ObjectRidgeData&>(*data).objects();
  for (ObjectDetection& o : moved) {
    const double centre = o.box.x + o.box.width / 2;
    o.box.x += static_cast<float>(RearrangedX(layout, order, centre) - centre);
  }
  return std::make_shared<ObjectRidgeData>(std::move(moved));  // sorted left to right again
}

std::shared_ptr<const RidgeData> ObjectRidge::Deserialize(ByteReader& in) const {
  const uint32_t n = in.U32();
  if (n > in.remaining() / 29) throw FormatError("object count out of range");
  std::vector<ObjectDetection> objects(n);
  for (ObjectDetection& o : objects) {
    o.name = in.Str();
    o.box.x = in.FiniteF32();
    o.box.y = in.FiniteF32();
    o.box.width = in.FiniteF32();
    o.box.height = in.FiniteF32();
    o.detected = in.U8() != 0;
    o.inliers = in.I32();
  }
  return std::make_shared<ObjectRidgeData>(std::move(objects));
}

}  // namespace splintr
