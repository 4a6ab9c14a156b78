#include "splintr/synthetic.h"

#include <opencv2/imgproc.hpp>

namespace splintr::synthetic {
namespace {

cv::Scalar RandomColor(cv::RNG& rng) { return cv::Scalar(rng.uniform(0, 256), rng.uniform(0, 256), rng.uniform(0, 256)); }

}  // namespace

cv::Mat TexturedPatch(cv::Size size, uint64_t seed) {
  cv::RNG rng(seed * 2654435761ull + 17);
  cv::Mat img(size, CV_8UC3, RandomColor(rng));
  const int n = std::max(24, size.area() / 250);
  for (int i = 0; i < n; ++i) {
    const cv::Point p(rng.uniform(0, size.width), rng.uniform(0, size.height));
    const int r = rng.uniform(3, std::max(4, std::min(size.width, size.height) / 8));
    switch (rng.uniform(0, 4)) {
      case 0:
        cv::rectangle(img, p, p + cv::Point(rng.uniform(-r, r), rng.uniform(-r, r)), RandomColor(rng), cv::FILLED);
        break;
      case 1:
        cv::ellipse(img, p, cv::Size(r, rng.uniform(2, r + 1)), rng.uniform(0, 180), 0, 360, RandomColor(rng),
                    cv::FILLED);
        break;
      case 2:
        cv::line(img, p, p + cv::Point(rng.uniform(-3 * r, 3 * r), rng.uniform(-3 * r, 3 * r)), RandomColor(rng),
                 rng.uniform(1, 4));
        break;
      default: {
        const char glyphs[] = "ABCDEFGHKMNPRSTUWXYZ2345678#";
        std::string s(1, glyphs[rng.uniform(0, static_cast<int>(sizeof(glyphs) - 1))]);
        cv::putText(img, s, p, cv::FONT_HERSHEY_SIMPLEX, 0.4 + r / 30.0, RandomColor(rng), rng.uniform(1, 3));
      }
    }
  }
  return img;
}

cv::Mat Place(cv::Size size, uint64_t seed) {
  cv::RNG rng(seed * 40503ull + 3);
  // Painted wall, floor strip and ceiling edge.
  const cv::Scalar wall(rng.uniform(120, 230), rng.uniform(120, 230), rng.uniform(120, 230));
  cv::Mat img(size, CV_8UC3, wall);
  const int floor_y = size.height * 4 / 5;
  cv::rectangle(img, cv::Point(0, floor_y), cv::Point(size.width, size.height),
                cv::Scalar(rng.uniform(40, 110), rng.uniform(40, 110), rng.uniform(40, 110)), cv::FILLED);
  // A door with its frame and a plate.
  const int dw = size.width / 5, dh = size.height * 3 / 5;
  const int dx = rng.uniform(0, size.width - dw);
  const cv::Rect door(dx, floor_y - dh, dw, dh);
  cv::rectangle(img, door, cv::Scalar(rng.uniform(30, 90), rng.uniform(50, 120), rng.uniform(80, 160)), cv::FILLED);
  cv::rectangle(img, door, cv::Scalar(40, 40, 40), 4);
  cv::circle(img, cv::Point(door.x + dw - 12, door.y + dh / 2), 5, cv::Scalar(200, 200, 200), cv::FILLED);
  // Posters: textured patches at random places.
  const int posters = rng.uniform(2, 5);
  for (int i = 0; i < posters; ++i) {
    const cv::Size ps(rng.uniform(size.width / 8, size.width / 4), rng.uniform(size.height / 6, size.height / 3));
    const cv::Point at(rng.uniform(0, size.width - ps.width), rng.uniform(size.height / 20, floor_y - ps.height));
    TexturedPatch(ps, seed * 131 + i).copyTo(img(cv::Rect(at, ps)));
    cv::rectangle(img, cv::Rect(at, ps), cv::Scalar(20, 20, 20), 2);
  }
  return img;
}

cv::Mat Revisit(const cv::Mat& image, double dx, double dy, double angle_deg, double scale, double noise_sigma,
                uint64_t seed) {
  const cv::Point2f c(image.cols / 2.f, image.rows / 2.f);
  cv::Mat m = cv::getRotationMatrix2D(c, angle_deg, scale);
  m.at<double>(0, 2) += dx;
  m.at<double>(1, 2) += dy;
  cv::Mat out;
  cv::warpAffine(image, out, m, image.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
  if (noise_sigma > 0) {
    cv::RNG rng(seed);
    cv::Mat noise(out.size(), CV_16SC3);
    rng.fill(noise, cv::RNG::NORMAL, 0, noise_sigma);
    cv::Mat o16;
    out.convertTo(o16, CV_16SC3);
    o16 += noise;
    o16.convertTo(out, CV_8UC3);
  }
  return out;
}

void PasteWarped(cv::Mat& scene, const cv::Mat& patch, cv::Point2f center, double angle_deg, double scale) {
  const cv::Point2f pc(patch.cols / 2.f, patch.rows / 2.f);
  cv::Mat m = cv::getRotationMatrix2D(pc, angle_deg, scale);
  m.at<double>(0, 2) += center.x - pc.x;
  m.at<double>(1, 2) += center.y - pc.y;
  cv::Mat warped, mask;
  cv::warpAffine(patch, warped, m, scene.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT);
  cv::warpAffine(cv::Mat(patch.size(), CV_8UC1, cv::Scalar(255)), mask, m, scene.size(), cv::INTER_NEAREST,
                 cv::BORDER_CONSTANT);
  warped.copyTo(scene, mask);
}

cv::Mat LineGrid(cv::Size size, int spacing, double angle_deg, int thickness) {
  // Draw a larger grid, rotate it, crop the centre, so no border shows.
  const int d = static_cast<int>(std::ceil(std::hypot(size.width, size.height))) + 2 * spacing;
  cv::Mat big(d, d, CV_8UC3, cv::Scalar(225, 225, 225));
  for (int x = 0; x < d; x += spacing) cv::line(big, {x, 0}, {x, d}, cv::Scalar(40, 40, 40), thickness);
  for (int y = 0; y < d; y += spacing) cv::line(big, {0, y}, {d, y}, cv::Scalar(40, 40, 40), thickness);
  cv::Mat rot;
  cv::warpAffine(big, rot, cv::getRotationMatrix2D(cv::Point2f(d / 2.f, d / 2.f), angle_deg, 1.0), big.size(),
                 cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  return rot(cv::Rect((d - size.width) / 2, (d - size.height) / 2, size.width, size.height)).clone();
}

cv::Mat HueShift(const cv::Mat& bgr, int delta) {
  cv::Mat hsv;
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  for (int y = 0; y < hsv.rows; ++y) {
    for (int x = 0; x < hsv.cols; ++x) {
      cv::Vec3b& p = hsv.at<cv::Vec3b>(y, x);
      p[0] = static_cast<uchar>(((p[0] + delta) % 180 + 180) % 180);
    }
  }
  cv::Mat out;
  cv::cvtColor(hsv, out, cv::COLOR_HSV2BGR);
  return out;
}

}  // namespace splintr::synthetic
