#include "sign_scenes.h"

#include <algorithm>
#include <map>
#include <random>
#include <set>

#include <opencv2/freetype.hpp>
#include <opencv2/imgproc.hpp>

#include "splintr/text/validation.h"

namespace splintr::text::testing {
namespace {

const cv::Size kHi(1600, 1200);
const cv::Size kLo(640, 480);

double Uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// Smooth random texture in [-1, 1]-ish: white noise blurred at `sigma`, normalised.
cv::Mat SmoothNoise(cv::Size size, double sigma, std::mt19937_64& rng) {
  cv::Mat n(size, CV_32F);
  std::normal_distribution<float> g(0, 1);
  for (int y = 0; y < size.height; ++y) {
    float* p = n.ptr<float>(y);
    for (int x = 0; x < size.width; ++x) p[x] = g(rng);
  }
  if (sigma > 0) cv::GaussianBlur(n, n, cv::Size(), sigma);
  cv::Scalar mean, sd;
  cv::meanStdDev(n, mean, sd);
  return (n - mean[0]) / std::max(1e-6, sd[0]);
}

// base colour + amplitude x texture, per channel.
cv::Mat Tint(const cv::Mat& tex, cv::Scalar base, double amplitude) {
  std::vector<cv::Mat> ch(3);
  for (int c = 0; c < 3; ++c) ch[c] = tex * amplitude + base[c];
  cv::Mat f, out;
  cv::merge(ch, f);
  f.convertTo(out, CV_8UC3);
  return out;
}

cv::Ptr<cv::freetype::FreeType2> Font(const std::string& file) {
  thread_local std::map<std::string, cv::Ptr<cv::freetype::FreeType2>> fonts;
  auto& f = fonts[file];
  if (!f) {
    f = cv::freetype::createFreeType2();
    f->loadFontData("/usr/share/fonts/truetype/dejavu/" + file, 0);
  }
  return f;
}

// The plate: text lines centred on a coloured rectangle, rendered at 100 px glyph height.
cv::Mat RenderPlate(const SignSpec& s) {
  auto ft = Font(s.font);
  const int h = 100, gap = 30, pad = 45;
  int width = 0;
  std::vector<cv::Size> sizes;
  for (const std::string& l : s.lines) {
    int base = 0;
    sizes.push_back(ft->getTextSize(l, h, -1, &base));
    width = std::max(width, sizes.back().width);
  }
  const int height = static_cast<int>(s.lines.size()) * (h + gap) - gap;
  cv::Mat plate(height + 2 * pad, width + 2 * pad, CV_8UC3, s.plate_bgr);
  int y = pad;
  for (size_t i = 0; i < s.lines.size(); ++i) {
    ft->putText(plate, s.lines[i], {pad + (width - sizes[i].width) / 2, y}, h, s.ink_bgr, -1, cv::LINE_AA, false);
    y += h + gap;
  }
  return plate;
}

// Lighting gain, left-to-right gradient, blur and noise, then the 640x480 copy.
SignScene Finish(cv::Mat hi, double light, double gradient, double blur, double noise, std::mt19937_64& rng) {
  cv::Mat f;
  hi.convertTo(f, CV_32FC3);
  cv::Mat gain(kHi, CV_32F);
  for (int x = 0; x < kHi.width; ++x) gain.col(x).setTo(light * (1.0 + gradient * x / (kHi.width - 1.0)));
  cv::Mat gain3;
  cv::merge(std::vector<cv::Mat>{gain, gain, gain}, gain3);
  f = f.mul(gain3);
  if (blur > 0) cv::GaussianBlur(f, f, cv::Size(), blur);
  if (noise > 0) {
    cv::Mat n(kHi, CV_32FC3);
    std::normal_distribution<float> g(0, static_cast<float>(noise));
    for (int y = 0; y < kHi.height; ++y) {
      float* p = n.ptr<float>(y);
      for (int x = 0; x < kHi.width * 3; ++x) p[x] = g(rng);
    }
    f += n;
  }
  SignScene s;
  f.convertTo(s.hi, CV_8UC3);
  cv::resize(s.hi, s.lo, kLo, 0, 0, cv::INTER_AREA);
  return s;
}

}  // namespace

const char* BackgroundName(Background b) {
  switch (b) {
    case Background::kPaint: return "paint";
    case Background::kCinderBlock: return "cinder block";
    case Background::kDoor: return "door";
    case Background::kCarpet: return "carpet";
  }
  return "?";
}

cv::Mat RenderBackground(Background b, cv::Size size, uint64_t seed) {
  std::mt19937_64 rng(seed);
  const cv::Scalar paint(Uniform(rng, 150, 210), Uniform(rng, 160, 215), Uniform(rng, 165, 220));
  switch (b) {
    case Background::kPaint: {
      // Slightly uneven paint: low-frequency shading plus fine roller texture.
      cv::Mat tex = SmoothNoise(size, 40, rng) * 0.7 + SmoothNoise(size, 1.5, rng) * 0.3;
      return Tint(tex, paint, 5);
    }
    case Background::kCinderBlock: {
      // Close-up blocks (about 400x200 px at 1600x1200) with bumpy, pitted faces and mortar joints.
      cv::Mat tex = SmoothNoise(size, 2.0, rng) + SmoothNoise(size, 6.0, rng) * 0.8;
      cv::Mat img = Tint(tex, paint * 0.95, 14);
      const int bw = size.width / 4, bh = size.width / 8, joint = std::max(3, size.width / 160);
      const cv::Scalar mortar = paint * 0.72;
      for (int row = 0, y = static_cast<int>(Uniform(rng, 0, bh)) - bh; y < size.height; y += bh, ++row) {
        cv::rectangle(img, cv::Rect(0, y, size.width, joint), mortar, cv::FILLED);
        for (int x = (row % 2) * bw / 2 - bw; x < size.width; x += bw) {
          cv::rectangle(img, cv::Rect(x, y, joint, bh), mortar, cv::FILLED);
        }
      }
      std::uniform_int_distribution<int> px(0, size.width - 1), py(0, size.height - 1);
      for (int i = 0; i < size.area() / 900; ++i) {
        cv::circle(img, {px(rng), py(rng)}, 1 + static_cast<int>(Uniform(rng, 0, 3)), paint * 0.6, cv::FILLED);
      }
      return img;
    }
    case Background::kDoor: {
      // A wooden door (grain along y) in a painted wall, with a frame.
      cv::Mat img = Tint(SmoothNoise(size, 40, rng), paint, 5);
      const cv::Rect door(size.width * 3 / 10, size.height / 8, size.width * 2 / 5, size.height * 7 / 8);
      cv::Mat grain = SmoothNoise(door.size(), 1.0, rng);
      cv::GaussianBlur(grain, grain, cv::Size(1, 0), 1, 40);
      const cv::Scalar wood(Uniform(rng, 40, 70), Uniform(rng, 80, 110), Uniform(rng, 120, 160));
      Tint(grain, wood, 12).copyTo(img(door));
      cv::rectangle(img, door, paint * 0.5, std::max(4, size.width / 100));
      return img;
    }
    case Background::kCarpet: {
      // Textured carpet: dense loops (fine noise) with a coarse mottled pattern.
      cv::Mat tex = SmoothNoise(size, 0.8, rng) + SmoothNoise(size, 8.0, rng) * 0.6;
      const cv::Scalar c(Uniform(rng, 60, 120), Uniform(rng, 50, 100), Uniform(rng, 40, 90));
      return Tint(tex, c, 30);
    }
  }
  return {};
}

SignScene RenderSign(const SignSpec& s) {
  std::mt19937_64 rng(s.seed);
  cv::Mat img = RenderBackground(s.background, kHi, s.seed * 7919 + 1);
  const cv::Mat plate = RenderPlate(s);

  // Plate corners in the scene: scaled to width_frac, rotated, corners jittered (perspective).
  const double w = s.width_frac * kHi.width, h = w * plate.rows / plate.cols;
  const cv::Point2d c(s.center_frac.x * kHi.width, s.center_frac.y * kHi.height);
  const double a = s.angle_deg * CV_PI / 180.0;
  std::vector<cv::Point2f> src = {{0, 0}, {float(plate.cols), 0}, {float(plate.cols), float(plate.rows)}, {0, float(plate.rows)}};
  std::vector<cv::Point2f> dst;
  const double corners[4][2] = {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}};
  for (const auto& k : corners) {
    const double x = k[0] * w + Uniform(rng, -1, 1) * s.perspective * w;
    const double y = k[1] * h + Uniform(rng, -1, 1) * s.perspective * w;
    // Image frame (y down): a positive angle turns the plate clockwise on screen.
    dst.emplace_back(static_cast<float>(c.x + x * std::cos(a) - y * std::sin(a)),
                     static_cast<float>(c.y + x * std::sin(a) + y * std::cos(a)));
  }
  const cv::Mat H = cv::getPerspectiveTransform(src, dst);
  cv::Mat warped, mask;
  cv::warpPerspective(plate, warped, H, kHi, cv::INTER_AREA);
  cv::warpPerspective(cv::Mat(plate.size(), CV_8U, cv::Scalar(255)), mask, H, kHi, cv::INTER_LINEAR);
  warped.copyTo(img, mask > 127);
  return Finish(img, s.light, s.light_gradient, s.blur_sigma, s.noise_sigma, rng);
}

SignScene RenderNoText(Background b, double light, double noise_sigma, uint64_t seed) {
  std::mt19937_64 rng(seed);
  return Finish(RenderBackground(b, kHi, seed * 7919 + 1), light, 0.0, 0.0, noise_sigma, rng);
}

std::vector<SignSpec> TextSet(int count, uint64_t seed) {
  // The texts of the issue: room plates, name plates, posters of several lines.
  const std::vector<std::vector<std::string>> texts = {
      {"515"}, {"412B"}, {"ROBOTICS LAB"}, {"CONFERENCE ROOM 210"},
      {"GRADUATE SEMINAR", "Thursday 3 PM", "ROOM 106"}, {"Computer Science", "Department Office"},
      {"327"}, {"Please Keep", "This Door Closed"},
  };
  const std::vector<std::string> fonts = {"DejaVuSans-Bold.ttf", "DejaVuSans.ttf", "DejaVuSerif-Bold.ttf",
                                          "DejaVuSansCondensed-Bold.ttf"};
  // Plates: dark on light and light on dark.
  const std::vector<std::pair<cv::Scalar, cv::Scalar>> colours = {
      {{40, 40, 40}, {235, 235, 235}}, {{235, 235, 235}, {30, 30, 30}}, {{120, 60, 20}, {240, 240, 240}},
      {{200, 230, 245}, {20, 20, 90}}};
  const Background backgrounds[3] = {Background::kPaint, Background::kCinderBlock, Background::kDoor};
  std::mt19937_64 rng(seed);
  std::vector<SignSpec> set;
  for (int i = 0; i < count; ++i) {
    SignSpec s;
    s.lines = texts[i % texts.size()];
    s.font = fonts[(i / texts.size()) % fonts.size()];
    const auto& col = colours[(i + i / 3) % colours.size()];
    s.plate_bgr = col.first;
    s.ink_bgr = col.second;
    // Posters are wider than room plates.
    const bool poster = s.lines.size() > 1 || s.lines[0].size() > 8;
    s.width_frac = poster ? Uniform(rng, 0.12, 0.25) : Uniform(rng, 0.05, 0.12);
    s.center_frac = {Uniform(rng, 0.3, 0.7), Uniform(rng, 0.25, 0.6)};
    s.angle_deg = Uniform(rng, -20, 20);
    s.perspective = Uniform(rng, 0, 0.06);
    s.blur_sigma = Uniform(rng, 0, 2.0);
    s.noise_sigma = Uniform(rng, 0, 8);
    s.light = Uniform(rng, 0.6, 1.15);
    s.light_gradient = Uniform(rng, -0.3, 0.3);
    s.background = backgrounds[i % 3];
    s.seed = seed * 1000 + i;
    set.push_back(s);
  }
  return set;
}

std::vector<SignSpec> ScaleSet(const std::vector<double>& widths, uint64_t seed) {
  const std::vector<SignSpec> base = TextSet(8, seed);  // the eight texts, one font each
  std::mt19937_64 rng(seed + 17);
  std::vector<SignSpec> out;
  for (double w : widths) {
    for (SignSpec s : base) {
      s.width_frac = w;
      s.center_frac = {0.5, 0.5};
      s.angle_deg = Uniform(rng, -5, 5);
      s.perspective = Uniform(rng, 0, 0.03);
      s.blur_sigma = Uniform(rng, 0, 1.0);
      s.noise_sigma = Uniform(rng, 0, 4);
      s.light = Uniform(rng, 0.8, 1.1);
      s.light_gradient = Uniform(rng, -0.15, 0.15);
      s.background = Background::kPaint;
      s.seed = seed * 1000 + out.size();
      out.push_back(s);
    }
  }
  return out;
}

// `sheet` turned by `angle` degrees, scaled by `scale` and pinned on `img` (1600x1200) with its
// centre at (cx_frac of the width, half the height); then the scene's light, blur and noise.
static SignScene PinSheet(cv::Mat img, const cv::Mat& sheet, double angle, double scale, double cx_frac, std::mt19937_64& rng) {
  cv::Mat r = cv::getRotationMatrix2D(cv::Point2f(sheet.cols / 2.0f, sheet.rows / 2.0f), angle, scale);
  r.at<double>(0, 2) += kHi.width * cx_frac - sheet.cols / 2.0;
  r.at<double>(1, 2) += kHi.height * 0.5 - sheet.rows / 2.0;
  cv::Mat warped, mask;
  cv::warpAffine(sheet, warped, r, kHi, cv::INTER_AREA);
  cv::warpAffine(cv::Mat(sheet.size(), CV_8U, cv::Scalar(255)), mask, r, kHi, cv::INTER_LINEAR);
  warped.copyTo(img, mask > 127);
  return Finish(img, Uniform(rng, 0.8, 1.05), Uniform(rng, -0.2, 0.2), 0.8, 3.0, rng);
}

SignScene RenderNoticeBoard(uint64_t seed, std::vector<std::string>* lines) {
  std::mt19937_64 rng(seed);
  // Cork: a brown mottled texture over the whole view.
  cv::Mat tex = SmoothNoise(kHi, 1.2, rng) * 0.6 + SmoothNoise(kHi, 6.0, rng) * 0.6;
  cv::Mat img = Tint(tex, cv::Scalar(70, 120, 170), 18);
  // The flyer: white sheet, headline and a paragraph, rendered upright, then pinned askew.
  const std::vector<std::string> text = {
      "LOST CAT",        "Our grey cat Chelsea went missing last Tuesday",
      "near the library", "building. She is friendly and wears a blue collar",
      "with a small bell. If you have seen her, please", "call the number below or leave a note at the",
      "front desk of the Computer Science department.", "Reward offered for any information.",
      "Thank you for your help!", "Phone 5551234"};
  auto head = Font("DejaVuSerif-Bold.ttf");
  auto body = Font("DejaVuSerif.ttf");
  const int hh = 70, bh = 30, gap = 14, pad = 40;
  int baseline = 0;
  int width = head->getTextSize(text[0], hh, -1, &baseline).width;
  for (size_t i = 1; i < text.size(); ++i) width = std::max(width, body->getTextSize(text[i], bh, -1, &baseline).width);
  const int height = hh + 2 * gap + static_cast<int>(text.size() - 1) * (bh + gap);
  cv::Mat sheet(height + 2 * pad, width + 2 * pad, CV_8UC3, cv::Scalar(245, 248, 250));
  head->putText(sheet, text[0], {pad + (width - head->getTextSize(text[0], hh, -1, &baseline).width) / 2, pad}, hh,
                cv::Scalar(20, 20, 20), -1, cv::LINE_AA, false);
  int y = pad + hh + 2 * gap;
  for (size_t i = 1; i < text.size(); ++i, y += bh + gap) {
    body->putText(sheet, text[i], {pad, y}, bh, cv::Scalar(30, 30, 30), -1, cv::LINE_AA, false);
  }
  const double angle = Uniform(rng, -4, 4);
  if (lines) *lines = text;
  return PinSheet(img, sheet, angle, 0.5 * kHi.width / sheet.cols, 0.45, rng);
}

SignScene RenderTurnedPage(uint64_t seed, std::vector<std::string>* lines) {
  std::mt19937_64 rng(seed);
  // A desk: a smooth grey-brown texture.
  cv::Mat tex = SmoothNoise(kHi, 3.0, rng) * 0.4 + SmoothNoise(kHi, 20.0, rng) * 0.4;
  cv::Mat img = Tint(tex, cv::Scalar(95, 110, 125), 12);
  const std::vector<std::string> text = {
      "Meeting notes from the planning group",
      "The new laboratory will open on the second floor",
      "next to the library and the student lounge.",
      "Each research team keeps one desk near the window",
      "and shares the printer with the office staff.",
      "Please return borrowed books before the end of",
      "the month so that the shelves can be cleaned.",
      "Questions about the move should be sent to the",
      "building manager, who answers every Monday.",
      "The kitchen stays closed during the painting work",
      "and the main stairs will be used as the exit.",
      "Thank you for keeping the hallways clear."};
  auto body = Font("DejaVuSerif.ttf");
  const int bh = 26, gap = 12, pad = 50;
  int baseline = 0, width = 0;
  for (const std::string& t : text) width = std::max(width, body->getTextSize(t, bh, -1, &baseline).width);
  const int height = static_cast<int>(text.size()) * (bh + gap);
  cv::Mat sheet(height + 2 * pad, width + 2 * pad, CV_8UC3, cv::Scalar(242, 246, 248));
  int y = pad;
  for (const std::string& t : text) {
    body->putText(sheet, t, {pad, y}, bh, cv::Scalar(25, 25, 25), -1, cv::LINE_AA, false);
    y += bh + gap;
  }
  const double sign = Uniform(rng, 0, 1) < 0.5 ? -1.0 : 1.0;
  const double angle = sign * Uniform(rng, 4, 9);
  if (lines) *lines = text;
  return PinSheet(img, sheet, angle, 0.8 * kHi.width / sheet.cols, 0.5, rng);
}

TruthWords KeepableWords(const SignSpec& spec, const Dictionary& dictionary) {
  TruthWords t;
  for (const std::string& line : spec.lines) {
    for (const std::string& w : SplitWords(line)) {
      if (!KeepWord(w, dictionary)) continue;
      const bool number = std::any_of(w.begin(), w.end(), [](char c) { return c >= '0' && c <= '9'; });
      (number ? t.numbers : t.words).push_back(w);
    }
  }
  return t;
}

void RecallCount::Add(const TruthWords& truth, const std::vector<std::string>& sentences) {
  std::multiset<std::string> seen;
  for (const std::string& s : sentences) {
    for (const std::string& w : SplitWords(s)) seen.insert(w);
  }
  // Each truth word consumes one occurrence (a word printed twice must be read twice).
  auto take = [&](const std::string& w) {
    auto it = seen.find(w);
    if (it == seen.end()) return 0;
    seen.erase(it);
    return 1;
  };
  for (const std::string& w : truth.numbers) {
    ++numbers;
    numbers_found += take(w);
  }
  for (const std::string& w : truth.words) {
    ++words;
    words_found += take(w);
  }
}

std::vector<SignScene> NoTextSet(int per_background, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<SignScene> out;
  for (Background b : {Background::kPaint, Background::kCinderBlock, Background::kCarpet, Background::kDoor}) {
    for (int i = 0; i < per_background; ++i) {
      const double light = Uniform(rng, 0.6, 1.15), noise = Uniform(rng, 0, 8);
      out.push_back(RenderNoText(b, light, noise, seed * 1000 + out.size()));
    }
  }
  return out;
}

}  // namespace splintr::text::testing
