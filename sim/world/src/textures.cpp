// Procedural textures: painted and cinder-block walls, floor and ceiling tiles, door
// plates, posters with procedural logos, bulletin boards, exit signs, elevator doors.
// Text is drawn with cv::freetype in DejaVu fonts. Every random draw is seeded.
#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <sstream>

#include <opencv2/freetype.hpp>
#include <opencv2/imgproc.hpp>

#include "internal.h"

namespace sim::internal {
namespace {

constexpr const char* kFontDir = "/usr/share/fonts/truetype/dejavu/";

// Smooth low-frequency noise in [-1, 1]: upsampled random grid.
cv::Mat LowNoise(cv::RNG& rng, cv::Size size, int cells) {
  cv::Mat grid(cells, cells, CV_32F);
  rng.fill(grid, cv::RNG::UNIFORM, -1.0, 1.0);
  cv::Mat big;
  // Tile 3x3 and crop the middle so the result wraps seamlessly.
  cv::Mat tiled;
  cv::repeat(grid, 3, 3, tiled);
  cv::resize(tiled, big, cv::Size(size.width * 3, size.height * 3), 0, 0, cv::INTER_CUBIC);
  return big(cv::Rect(size.width, size.height, size.width, size.height)).clone();
}

// Adds per-pixel grain and low-frequency variation to a BGR float image.
void AddVariation(cv::Mat& img32, cv::RNG& rng, float grain, float low, int cells) {
  cv::Mat g(img32.size(), CV_32F);
  rng.fill(g, cv::RNG::NORMAL, 0.0, grain);
  cv::Mat l = LowNoise(rng, img32.size(), cells) * low;
  cv::Mat m = 1.0f + g + l;
  cv::Mat m3;
  cv::merge(std::vector<cv::Mat>{m, m, m}, m3);
  img32 = img32.mul(m3);
}

}  // namespace

cv::Scalar Bgr(const cv::Vec3f& rgb, float scale) {
  auto c = [&](float v) { return std::clamp(v * scale, 0.0f, 1.0f) * 255.0f; };
  return cv::Scalar(c(rgb[2]), c(rgb[1]), c(rgb[0]));
}

cv::Mat ToU8(const cv::Mat& img32) {
  cv::Mat out;
  img32.convertTo(out, CV_8UC3, 255.0);
  return out;
}

cv::Mat Filled(int w, int h, const cv::Vec3f& rgb) {
  return cv::Mat(h, w, CV_32FC3, cv::Scalar(rgb[2], rgb[1], rgb[0]));
}


// One FreeType2 renderer per font file, created on first use.
cv::freetype::FreeType2& Font(const std::string& file) {
  static std::mutex mutex;
  static std::vector<std::pair<std::string, cv::Ptr<cv::freetype::FreeType2>>> fonts;
  std::lock_guard<std::mutex> lock(mutex);
  for (auto& [name, ft] : fonts)
    if (name == file) return *ft;
  auto ft = cv::freetype::createFreeType2();
  ft->loadFontData(file.rfind('/', 0) == 0 ? file : std::string(kFontDir) + file, 0);
  fonts.emplace_back(file, ft);
  return *fonts.back().second;
}

// Text centred horizontally at `cx` with its cap line at `top`, fitted to `max_w`.
void CenteredText(cv::Mat& img, const std::string& text, const std::string& font,
                  int height, int cx, int top, const cv::Scalar& color, int max_w) {
  auto& ft = Font(font);
  int baseline = 0;
  cv::Size size = ft.getTextSize(text, height, -1, &baseline);
  while (size.width > max_w && height > 6) {
    height = height * 9 / 10;
    size = ft.getTextSize(text, height, -1, &baseline);
  }
  ft.putText(img, text, cv::Point(cx - size.width / 2, top), height, color, -1, cv::LINE_AA,
             false);
}

// Wall, floor and ceiling textures. One texture tile covers the material's tile size:
// cinder_block 0.8 m (2 x 4 blocks of 0.4 x 0.2 m), floor_tile 1.2 m (4 x 4 tiles of
// 0.3 m), ceiling_tile 1.2 m (2 x 2 tiles of 0.6 m), smooth / carpet 1 m.
cv::Mat WallTexture(const std::string& kind, const cv::Vec3f& rgb, uint64_t seed, int size) {
  cv::RNG rng(seed);
  cv::Mat img = Filled(size, size, rgb);
  if (kind == "cinder_block") {
    // Blocks with their own shade, mortar joints, pitted surface.
    const int rows = 4, cols = 2, bh = size / rows, bw = size / cols;
    for (int r = 0; r < rows; ++r) {
      const int shift = (r % 2) ? bw / 2 : 0;
      for (int c = -1; c <= cols; ++c) {
        const float shade = 1.0f + static_cast<float>(rng.uniform(-0.04, 0.04));
        cv::Rect block(c * bw + shift, r * bh, bw, bh);
        cv::Rect clipped = block & cv::Rect(0, 0, size, size);
        if (clipped.area() > 0) img(clipped) *= shade;
      }
    }
    AddVariation(img, rng, 0.05f, 0.03f, 8);
    const cv::Scalar mortar = Bgr(rgb, 0.78f) / 255.0;
    const int joint = std::max(2, size / 100);
    for (int r = 0; r <= rows; ++r) {
      cv::line(img, {0, r * bh}, {size, r * bh}, mortar, joint);
      const int shift = (r % 2) ? bw / 2 : 0;
      for (int c = 0; c <= cols; ++c)
        cv::line(img, {c * bw + shift, r * bh}, {c * bw + shift, (r + 1) * bh}, mortar, joint);
    }
    cv::Mat pits(img.size(), CV_32F);
    rng.fill(pits, cv::RNG::UNIFORM, 0.0, 1.0);
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x)
        if (pits.at<float>(y, x) > 0.985f) img.at<cv::Vec3f>(y, x) *= 0.8f;
  } else if (kind == "floor_tile") {
    // Vinyl tiles in two alternating shades with speckle and grout.
    const int n = 4, t = size / n;
    for (int r = 0; r < n; ++r)
      for (int c = 0; c < n; ++c) {
        float shade = ((r + c) % 2 ? 0.94f : 1.0f) + static_cast<float>(rng.uniform(-0.02, 0.02));
        img(cv::Rect(c * t, r * t, t, t)) *= shade;
      }
    AddVariation(img, rng, 0.06f, 0.03f, 6);
    const cv::Scalar grout = Bgr(rgb, 0.7f) / 255.0;
    for (int i = 0; i <= n; ++i) {
      cv::line(img, {0, i * t}, {size, i * t}, grout, 1);
      cv::line(img, {i * t, 0}, {i * t, size}, grout, 1);
    }
  } else if (kind == "ceiling_tile") {
    // Acoustic tiles: fissured speckle, metal grid.
    AddVariation(img, rng, 0.08f, 0.02f, 4);
    const cv::Scalar grid = Bgr(rgb, 0.8f) / 255.0;
    const int t = size / 2;
    for (int i = 0; i <= 2; ++i) {
      cv::line(img, {0, i * t}, {size, i * t}, grid, std::max(2, size / 80));
      cv::line(img, {i * t, 0}, {i * t, size}, grid, std::max(2, size / 80));
    }
  } else if (kind == "carpet") {
    AddVariation(img, rng, 0.12f, 0.05f, 8);
  } else {
    // Smooth painted drywall: very subtle variation.
    AddVariation(img, rng, 0.015f, 0.02f, 4);
  }
  return ToU8(img);
}

// A room-number plate: dark background, border, "ROOM" and the number in bold.
cv::Mat RoomPlateTexture(const std::string& number, const cv::Vec3f& rgb, int w, int h) {
  cv::Mat img(h, w, CV_8UC3, Bgr(rgb));
  const cv::Scalar white(245, 245, 245);
  cv::rectangle(img, cv::Rect(w / 30, h / 30, w - w / 15, h - h / 15), white,
                std::max(2, w / 60));
  CenteredText(img, "ROOM", "DejaVuSans.ttf", h / 6, w / 2, h / 10, white, w * 8 / 10);
  CenteredText(img, number, "DejaVuSans-Bold.ttf", h * 9 / 20, w / 2, h * 3 / 10, white,
               w * 85 / 100);
  return img;
}

// A name plate: light background, dark text.
cv::Mat NamePlateTexture(const std::string& name, const cv::Vec3f& rgb, int w, int h) {
  cv::Mat img(h, w, CV_8UC3, Bgr(rgb));
  cv::rectangle(img, cv::Rect(0, 0, w, h), cv::Scalar(60, 60, 60), std::max(2, h / 20));
  CenteredText(img, name, "DejaVuSans.ttf", h * 55 / 100, w / 2, h / 5, cv::Scalar(30, 30, 30),
               w * 9 / 10);
  return img;
}

// A procedural logo, distinct per index: shape family, colours and symmetry all vary.
cv::Mat LogoTexture(const std::string& text, int logo_index, uint64_t seed, int size) {
  cv::RNG rng(seed ^ (0x9E3779B97F4A7C15ull * static_cast<uint64_t>(logo_index + 1)));
  cv::Mat img(size, size, CV_8UC3, cv::Scalar(250, 250, 250));
  // Two well-separated hues from the golden-ratio sequence.
  auto hue_color = [](double hue, double v) {
    cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(std::fmod(hue, 1.0) * 180.0, 220, v * 255.0));
    cv::Mat bgr;
    cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
    cv::Vec3b c = bgr.at<cv::Vec3b>(0, 0);
    return cv::Scalar(c[0], c[1], c[2]);
  };
  const double hue = std::fmod(0.61803398875 * logo_index + 0.13, 1.0);
  const cv::Scalar c1 = hue_color(hue, 0.85), c2 = hue_color(hue + 0.45, 0.7);
  const cv::Point centre(size / 2, size * 42 / 100);
  const int r = size * 30 / 100;
  const int family = logo_index % 5;
  const int n = 3 + (logo_index * 7 + static_cast<int>(rng.uniform(0, 3))) % 6;
  const double phase = rng.uniform(0.0, CV_PI);
  if (family == 0) {
    // Concentric rings, alternating colours.
    for (int i = 4; i >= 1; --i) cv::circle(img, centre, r * i / 4, i % 2 ? c1 : c2, -1, cv::LINE_AA);
  } else if (family == 1) {
    // An n-pointed star.
    std::vector<cv::Point> pts;
    for (int i = 0; i < 2 * n; ++i) {
      const double a = phase + CV_PI * i / n, rr = (i % 2) ? r * 0.45 : r;
      pts.emplace_back(centre.x + static_cast<int>(rr * std::cos(a)),
                       centre.y + static_cast<int>(rr * std::sin(a)));
    }
    cv::fillPoly(img, std::vector<std::vector<cv::Point>>{pts}, c1, cv::LINE_AA);
    cv::circle(img, centre, r / 4, c2, -1, cv::LINE_AA);
  } else if (family == 2) {
    // Diagonal stripes inside a square.
    cv::Rect sq(centre.x - r, centre.y - r, 2 * r, 2 * r);
    cv::rectangle(img, sq, c2, -1);
    for (int i = -2 * r; i < 2 * r; i += r / std::max(2, n / 2 + 1))
      cv::line(img, {sq.x + i, sq.y + 2 * r}, {sq.x + i + 2 * r, sq.y}, c1, std::max(3, r / 6),
               cv::LINE_AA);
  } else if (family == 3) {
    // A ring of n dots around a polygon.
    std::vector<cv::Point> poly;
    for (int i = 0; i < n; ++i) {
      const double a = phase + 2 * CV_PI * i / n;
      poly.emplace_back(centre.x + static_cast<int>(0.55 * r * std::cos(a)),
                        centre.y + static_cast<int>(0.55 * r * std::sin(a)));
      cv::circle(img, {centre.x + static_cast<int>(r * std::cos(a)),
                       centre.y + static_cast<int>(r * std::sin(a))},
                 r / 5, c2, -1, cv::LINE_AA);
    }
    cv::fillConvexPoly(img, poly, c1, cv::LINE_AA);
  } else {
    // Overlapping triangles (a chevron stack).
    for (int i = 0; i < 3; ++i) {
      const int dy = (i - 1) * r / 2;
      std::vector<cv::Point> tri{{centre.x - r, centre.y + dy + r / 3},
                                 {centre.x, centre.y + dy - r / 2},
                                 {centre.x + r, centre.y + dy + r / 3}};
      cv::polylines(img, tri, false, i % 2 ? c2 : c1, std::max(4, r / 5), cv::LINE_AA);
    }
  }
  CenteredText(img, text, "DejaVuSans-Bold.ttf", size / 7, size / 2, size * 78 / 100,
               cv::Scalar(40, 40, 40), size * 9 / 10);
  return img;
}

// A poster: coloured header band with the title, a logo, body text lines.
cv::Mat PosterTexture(const std::string& title, const std::string& text, int logo_index,
                      uint64_t seed, int w, int h) {
  cv::RNG rng(seed);
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(240, 242, 245));
  const double hue = std::fmod(0.61803398875 * logo_index + 0.5, 1.0);
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(hue * 180.0, 200, 150)), bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  const cv::Vec3b band = bgr.at<cv::Vec3b>(0, 0);
  cv::rectangle(img, cv::Rect(0, 0, w, h / 5), cv::Scalar(band[0], band[1], band[2]), -1);
  CenteredText(img, title, "DejaVuSans-Bold.ttf", h / 12, w / 2, h / 20, cv::Scalar(255, 255, 255),
               w * 9 / 10);
  cv::Mat logo = LogoTexture("", logo_index, seed, w / 2);
  logo.copyTo(img(cv::Rect(w / 4, h / 5 + h / 40, w / 2, w / 2)));
  // Body text: the given text split on '|', or seeded filler lines.
  std::vector<std::string> lines;
  std::stringstream ss(text);
  for (std::string line; std::getline(ss, line, '|');) lines.push_back(line);
  int y = h / 5 + h / 40 + w / 2 + h / 40;
  for (const auto& line : lines) {
    CenteredText(img, line, "DejaVuSans.ttf", h / 22, w / 2, y, cv::Scalar(40, 40, 40), w * 9 / 10);
    y += h / 16;
  }
  for (; y < h - h / 20; y += h / 28) {
    const int len = static_cast<int>(rng.uniform(w * 5 / 10, w * 8 / 10));
    cv::line(img, {(w - len) / 2, y}, {(w + len) / 2, y}, cv::Scalar(150, 150, 150), 2);
  }
  return img;
}

// Cork in a wooden frame, w x h px.
cv::Mat CorkBoard(cv::RNG& rng, int w, int h) {
  cv::Mat img32 = Filled(w, h, {0.62f, 0.45f, 0.28f});
  AddVariation(img32, rng, 0.12f, 0.05f, 6);
  cv::Mat img = ToU8(img32);
  cv::rectangle(img, cv::Rect(0, 0, w, h), cv::Scalar(60, 80, 100), std::max(4, w / 50));
  return img;
}

// A cork bulletin board with pinned notes of varied size and colour.
cv::Mat BulletinTexture(uint64_t seed, int w, int h) {
  cv::RNG rng(seed);
  cv::Mat img = CorkBoard(rng, w, h);
  const cv::Scalar papers[] = {{250, 250, 250}, {150, 240, 250}, {250, 220, 200}, {200, 250, 200}};
  const int notes = 6 + static_cast<int>(rng.uniform(0, 5));
  for (int i = 0; i < notes; ++i) {
    const int nw = static_cast<int>(rng.uniform(w / 8, w / 4));
    const int nh = static_cast<int>(rng.uniform(h / 6, h / 3));
    const int x = static_cast<int>(rng.uniform(w / 20, w - nw - w / 20));
    const int y = static_cast<int>(rng.uniform(h / 20, h - nh - h / 20));
    cv::rectangle(img, cv::Rect(x, y, nw, nh), papers[rng.uniform(0, 4)], -1);
    for (int ly = y + nh / 6; ly < y + nh - 4; ly += std::max(4, nh / 7))
      cv::line(img, {x + nw / 8, ly}, {x + nw - nw / 8, ly}, cv::Scalar(90, 90, 90), 1);
    cv::circle(img, {x + nw / 2, y + 5}, 4, cv::Scalar(30, 30, 200), -1);
  }
  return img;
}

// An exit sign: red "EXIT" on white with an arrow.
cv::Mat ExitSignTexture(int w, int h) {
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(245, 245, 245));
  cv::rectangle(img, cv::Rect(0, 0, w, h), cv::Scalar(40, 40, 200), std::max(3, h / 20));
  CenteredText(img, "EXIT", "DejaVuSans-Bold.ttf", h / 2, w / 2, h / 8, cv::Scalar(20, 20, 210),
               w * 8 / 10);
  const int y = h * 80 / 100;
  cv::arrowedLine(img, {w / 3, y}, {w * 2 / 3, y}, cv::Scalar(20, 20, 210), std::max(2, h / 20),
                  cv::LINE_AA, 0, 0.3);
  return img;
}

// Brushed-steel elevator doors with a centre seam.
cv::Mat ElevatorTexture(const cv::Vec3f& rgb, uint64_t seed, int w, int h) {
  cv::RNG rng(seed);
  cv::Mat img32 = Filled(w, h, rgb);
  cv::Mat streak(1, w, CV_32F);
  rng.fill(streak, cv::RNG::NORMAL, 0.0, 0.04);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) img32.at<cv::Vec3f>(y, x) *= 1.0f + streak.at<float>(0, x);
  cv::Mat img = ToU8(img32);
  cv::line(img, {w / 2, 0}, {w / 2, h}, cv::Scalar(50, 50, 50), 2);
  cv::rectangle(img, cv::Rect(0, 0, w, h), cv::Scalar(90, 90, 90), 3);
  return img;
}

// A painted wooden door leaf: grain streaks and (unless the plate is built) a painted kick plate.
cv::Mat DoorLeafTexture(const cv::Vec3f& rgb, uint64_t seed, int w, int h, bool kick_plate) {
  cv::RNG rng(seed);
  cv::Mat img32 = Filled(w, h, rgb);
  cv::Mat streak(1, w, CV_32F);
  rng.fill(streak, cv::RNG::NORMAL, 0.0, 0.05);
  cv::GaussianBlur(streak, streak, cv::Size(5, 1), 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) img32.at<cv::Vec3f>(y, x) *= 1.0f + streak.at<float>(0, x);
  cv::Mat img = ToU8(img32);
  if (kick_plate)
    cv::rectangle(img, cv::Rect(w / 20, h * 92 / 100, w - w / 10, h * 6 / 100),
                  cv::Scalar(150, 150, 150), -1);
  return img;
}

// A plain sign: text on a background colour.
cv::Mat SignTexture(const std::string& text, const cv::Vec3f& bg, const cv::Vec3f& fg, int w,
                    int h) {
  cv::Mat img(h, w, CV_8UC3, Bgr(bg));
  CenteredText(img, text, "DejaVuSans-Bold.ttf", h / 2, w / 2, h / 5, Bgr(fg), w * 9 / 10);
  return img;
}

}  // namespace sim::internal
