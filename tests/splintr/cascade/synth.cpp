#include "synth.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "splintr/cascade/vec.h"

namespace splintr::cascade::testing {

void DrawObject(cv::Mat* img, const cv::Rect& box, cv::RNG& rng) {
  // Light square, then a dark plus whose bars are ~30% of the side, then mild noise.
  const int light = rng.uniform(170, 235), dark = rng.uniform(15, 70);
  cv::rectangle(*img, box, cv::Scalar(light), cv::FILLED);
  const double s = box.width, bar = s * rng.uniform(0.26, 0.34), len = s * rng.uniform(0.72, 0.86);
  const cv::Point2d c(box.x + s / 2, box.y + box.height / 2.0);
  cv::rectangle(*img, cv::Point(cvRound(c.x - bar / 2), cvRound(c.y - len / 2)),
                cv::Point(cvRound(c.x + bar / 2), cvRound(c.y + len / 2)), cv::Scalar(dark), cv::FILLED);
  cv::rectangle(*img, cv::Point(cvRound(c.x - len / 2), cvRound(c.y - bar / 2)),
                cv::Point(cvRound(c.x + len / 2), cvRound(c.y + bar / 2)), cv::Scalar(dark), cv::FILLED);
  cv::Mat roi = (*img)(box & cv::Rect(0, 0, img->cols, img->rows));
  cv::Mat noise(roi.size(), CV_16S);
  rng.fill(noise, cv::RNG::NORMAL, 0, 6);
  cv::Mat r16;
  roi.convertTo(r16, CV_16S);
  r16 += noise;
  r16.convertTo(roi, CV_8U);
}

cv::Mat PositiveWindow(cv::Size window, cv::RNG& rng) {
  // Drawn at 4x, shifted by up to ~1 window px and scaled by 0.9..1.1, then reduced.
  const int k = 4;
  cv::Mat big(window.height * k, window.width * k, CV_8UC1, cv::Scalar(rng.uniform(60, 200)));
  const double side = window.width * k * rng.uniform(0.9, 1.1);
  const cv::Rect box(cvRound((big.cols - side) / 2 + rng.uniform(-k, k + 1)),
                     cvRound((big.rows - side) / 2 + rng.uniform(-k, k + 1)), cvRound(side), cvRound(side));
  DrawObject(&big, box, rng);
  cv::Mat w;
  cv::resize(big, w, window, 0, 0, cv::INTER_AREA);
  return w;
}

cv::Mat Texture(cv::Size size, cv::RNG& rng) {
  cv::Mat img(size, CV_8UC1, cv::Scalar(rng.uniform(40, 220)));
  const int shapes = rng.uniform(25, 60);
  for (int i = 0; i < shapes; ++i) {
    const cv::Point p(rng.uniform(0, size.width), rng.uniform(0, size.height));
    const cv::Scalar g(rng.uniform(0, 256));
    switch (rng.uniform(0, 4)) {
      case 0:
        cv::circle(img, p, rng.uniform(2, size.width / 6 + 3), g, rng.uniform(0, 2) ? cv::FILLED : rng.uniform(1, 4));
        break;
      case 1:
        cv::ellipse(img, p, cv::Size(rng.uniform(3, size.width / 4 + 4), rng.uniform(2, size.height / 5 + 3)),
                    rng.uniform(0, 180), 0, 360, g, cv::FILLED);
        break;
      case 2:
        cv::line(img, p, cv::Point(rng.uniform(0, size.width), rng.uniform(0, size.height)), g, rng.uniform(1, 5));
        break;
      default: {
        const cv::Rect r(p.x, p.y, rng.uniform(3, size.width / 5 + 4), rng.uniform(3, size.height / 5 + 4));
        cv::rectangle(img, r, g, cv::FILLED);
      }
    }
  }
  // Distractors that share parts of the object: a light square with one dark bar, a dark
  // square, or a dark corner.
  const int distractors = rng.uniform(2, 6);
  for (int i = 0; i < distractors; ++i) {
    const int s = rng.uniform(10, std::max(11, std::min(size.width, size.height) / 2));
    const cv::Rect box(rng.uniform(0, size.width - s + 1), rng.uniform(0, size.height - s + 1), s, s);
    cv::rectangle(img, box, cv::Scalar(rng.uniform(160, 236)), cv::FILLED);
    const cv::Scalar dark(rng.uniform(15, 80));
    const int bar = std::max(2, s * 3 / 10), c = s / 2;
    switch (rng.uniform(0, 4)) {
      case 0: cv::rectangle(img, cv::Rect(box.x + c - bar / 2, box.y + s / 8, bar, s * 3 / 4), dark, cv::FILLED); break;
      case 1: cv::rectangle(img, cv::Rect(box.x + s / 8, box.y + c - bar / 2, s * 3 / 4, bar), dark, cv::FILLED); break;
      case 2: cv::rectangle(img, cv::Rect(box.x + s / 4, box.y + s / 4, s / 2, s / 2), dark, cv::FILLED); break;
      default:
        cv::rectangle(img, cv::Rect(box.x + s / 8, box.y + c - bar / 2, s * 3 / 8 + bar / 2, bar), dark, cv::FILLED);
        cv::rectangle(img, cv::Rect(box.x + c - bar / 2, box.y + s / 8, bar, s * 3 / 8 + bar / 2), dark, cv::FILLED);
    }
  }
  cv::GaussianBlur(img, img, cv::Size(3, 3), 0.8);
  cv::Mat noise(size, CV_16S), i16;
  rng.fill(noise, cv::RNG::NORMAL, 0, 8);
  img.convertTo(i16, CV_16S);
  i16 += noise;
  i16.convertTo(img, CV_8U);
  return img;
}

cv::Mat FrameWithObject(cv::Size size, int min_side, int max_side, cv::RNG& rng, cv::Rect* box) {
  cv::Mat img = Texture(size, rng);
  const int side = rng.uniform(min_side, max_side + 1);
  *box = cv::Rect(rng.uniform(0, size.width - side + 1), rng.uniform(0, size.height - side + 1), side, side);
  // Drawn at 4x resolution and reduced, as the positives.
  cv::Mat big;
  cv::resize(img, big, size * 4, 0, 0, cv::INTER_NEAREST);
  DrawObject(&big, cv::Rect(box->x * 4, box->y * 4, side * 4, side * 4), rng);
  cv::resize(big, img, size, 0, 0, cv::INTER_AREA);
  return img;
}

void WriteTrainingSet(const std::string& dir, cv::Size window, int count, int images, cv::Size image_size,
                      uint64_t seed) {
  cv::RNG rng(seed);
  std::vector<cv::Mat> pos;
  for (int i = 0; i < count; ++i) pos.push_back(PositiveWindow(window, rng));
  WriteVec(dir + "/pos.vec", pos, window.width, window.height);
  std::filesystem::create_directories(dir + "/bg");
  std::ofstream bg(dir + "/bg.txt");
  for (int i = 0; i < images; ++i) {
    const std::string name = "bg/" + std::to_string(i) + ".png";
    cv::imwrite(dir + "/" + name, Texture(image_size, rng));
    bg << name << "\n";
  }
}

}  // namespace splintr::cascade::testing
