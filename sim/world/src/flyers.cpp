// Photo posters and flyer-covered cork boards: the photographs, fonts and corpora they draw
// on, seeded layouts, and their drawing with cv::freetype.
#include "flyers.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include <opencv2/freetype.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/log.h"
#include "common/rng.h"
#include "common/stderr_capture.h"
#include "furniture.h"
#include "internal.h"
#include "sim/world/build.h"

namespace sim::internal {

// ---------------------------------------------------------------------------------------
// What is drawn from

const std::vector<PhotoInfo>& Photos() {
  // Colour photographs first; "camera" and "coins" are grey.
  static const std::vector<PhotoInfo> photos = {
      {"astronaut", "astronaut.png", "Eileen Collins, NASA astronaut", "NASA (Great Images database)",
       "public domain (no known copyright restrictions)"},
      {"coffee", "coffee.png", "Coffee cup, Pikolo Espresso Bar", "Rachel Michetti", "CC0"},
      {"chelsea", "chelsea.png", "Chelsea the cat", "Stefan van der Walt", "CC0"},
      {"rocket", "rocket.jpg", "Launch of DSCOVR on Falcon 9", "SpaceX", "public domain"},
      {"hubble_deep_field", "hubble_deep_field.jpg", "Hubble eXtreme Deep Field", "NASA", "public domain"},
      {"camera", "camera.png", "Cameraman (grey)", "Lav Varshney", "CC0"},
      {"coins", "coins.png", "Greek coins from Pompeii (grey)", "Brooklyn Museum", "no known copyright restrictions"},
  };
  return photos;
}

const PhotoInfo* FindPhoto(const std::string& name) {
  for (const PhotoInfo& p : Photos())
    if (name == p.name) return &p;
  return nullptr;
}

cv::Mat LoadPhoto(const PhotoInfo& photo) {
  const std::string path = std::string(kSkimageDataDir) + photo.file;
  cv::Mat img;
  std::string printed;
  {
    // libpng warns about the ICC profiles of astronaut.png, chelsea.png and page.png
    // ("iCCP: known incorrect sRGB profile"): harmless, kept off stderr.
    common::StderrCapture capture;
    img = cv::imread(path, cv::IMREAD_COLOR);
    printed = capture.Finish();
  }
  if (img.empty()) {
    throw std::runtime_error(path + ": cannot read the photograph (install python3-skimage)" +
                             (printed.empty() ? std::string() : " (decoder: " + printed + ")"));
  }
  if (!printed.empty()) common::Log(common::LogLevel::kDebug, path + ": image decoder: " + printed);
  return img;
}

const std::vector<FontInfo>& Fonts() {
  static const std::vector<FontInfo> fonts = {
      {"dejavu_sans", "DejaVu Sans", "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
       "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf", "fonts-dejavu-core", "Bitstream, Inc.; the DejaVu authors",
       "Bitstream Vera Fonts licence; DejaVu changes public domain"},
      {"dejavu_serif", "DejaVu Serif", "/usr/share/fonts/truetype/dejavu/DejaVuSerif.ttf",
       "/usr/share/fonts/truetype/dejavu/DejaVuSerif-Bold.ttf", "fonts-dejavu-core", "Bitstream, Inc.; the DejaVu authors",
       "Bitstream Vera Fonts licence; DejaVu changes public domain"},
      {"liberation_sans", "Liberation Sans", "/usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf",
       "/usr/share/fonts/truetype/liberation/LiberationSans-Bold.ttf", "fonts-liberation", "Red Hat, Inc.",
       "GNU GPL v2 with Red Hat's font exceptions"},
      {"liberation_serif", "Liberation Serif", "/usr/share/fonts/truetype/liberation/LiberationSerif-Regular.ttf",
       "/usr/share/fonts/truetype/liberation/LiberationSerif-Bold.ttf", "fonts-liberation", "Red Hat, Inc.",
       "GNU GPL v2 with Red Hat's font exceptions"},
      {"liberation_sans_narrow", "Liberation Sans Narrow",
       "/usr/share/fonts/truetype/liberation/LiberationSansNarrow-Regular.ttf",
       "/usr/share/fonts/truetype/liberation/LiberationSansNarrow-Bold.ttf", "fonts-liberation", "Red Hat, Inc.",
       "GNU GPL v2 with Red Hat's font exceptions"},
      {"free_sans", "FreeSans", "/usr/share/fonts/truetype/freefont/FreeSans.ttf",
       "/usr/share/fonts/truetype/freefont/FreeSansBold.ttf", "fonts-freefont-ttf", "GNU FreeFont contributors",
       "GNU GPL v3 or later with the GNU FreeFont font exception"},
      {"free_serif", "FreeSerif", "/usr/share/fonts/truetype/freefont/FreeSerif.ttf",
       "/usr/share/fonts/truetype/freefont/FreeSerifBold.ttf", "fonts-freefont-ttf", "GNU FreeFont contributors",
       "GNU GPL v3 or later with the GNU FreeFont font exception"},
      {"free_mono", "FreeMono", "/usr/share/fonts/truetype/freefont/FreeMono.ttf",
       "/usr/share/fonts/truetype/freefont/FreeMonoBold.ttf", "fonts-freefont-ttf", "GNU FreeFont contributors",
       "GNU GPL v3 or later with the GNU FreeFont font exception"},
      {"nimbus_sans", "Nimbus Sans", "/usr/share/fonts/opentype/urw-base35/NimbusSans-Regular.otf",
       "/usr/share/fonts/opentype/urw-base35/NimbusSans-Bold.otf", "fonts-urw-base35", "URW++ Design & Development GmbH",
       "GNU AGPL v3 with URW's font exception"},
      {"nimbus_roman", "Nimbus Roman", "/usr/share/fonts/opentype/urw-base35/NimbusRoman-Regular.otf",
       "/usr/share/fonts/opentype/urw-base35/NimbusRoman-Bold.otf", "fonts-urw-base35", "URW++ Design & Development GmbH",
       "GNU AGPL v3 with URW's font exception"},
      {"urw_bookman", "URW Bookman", "/usr/share/fonts/opentype/urw-base35/URWBookman-Light.otf",
       "/usr/share/fonts/opentype/urw-base35/URWBookman-Demi.otf", "fonts-urw-base35", "URW++ Design & Development GmbH",
       "GNU AGPL v3 with URW's font exception"},
      {"urw_gothic", "URW Gothic", "/usr/share/fonts/opentype/urw-base35/URWGothic-Book.otf",
       "/usr/share/fonts/opentype/urw-base35/URWGothic-Demi.otf", "fonts-urw-base35", "URW++ Design & Development GmbH",
       "GNU AGPL v3 with URW's font exception"},
      {"c059", "C059 (Century Schoolbook)", "/usr/share/fonts/opentype/urw-base35/C059-Roman.otf",
       "/usr/share/fonts/opentype/urw-base35/C059-Bold.otf", "fonts-urw-base35", "URW++ Design & Development GmbH",
       "GNU AGPL v3 with URW's font exception"},
      {"p052", "P052 (Palatino)", "/usr/share/fonts/opentype/urw-base35/P052-Roman.otf",
       "/usr/share/fonts/opentype/urw-base35/P052-Bold.otf", "fonts-urw-base35", "URW++ Design & Development GmbH",
       "GNU AGPL v3 with URW's font exception"},
  };
  return fonts;
}

const FontInfo* FindFont(const std::string& name) {
  for (const FontInfo& f : Fonts())
    if (name == f.name) return &f;
  return nullptr;
}

const Corpus& LoadCorpus(const std::string& name) {
  static std::mutex mutex;
  static std::map<std::string, Corpus> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  Corpus c;
  c.name = name;
  c.path = std::string(kFortuneDir) + name;
  std::ifstream in(c.path, std::ios::binary);
  if (!in) throw std::runtime_error(c.path + ": cannot read the corpus (install fortunes-min)");
  // Entries end at a line "%"; blanks collapse to one space.
  std::string entry, line;
  auto flush = [&] {
    std::string out;
    bool ascii = true;
    for (unsigned char ch : entry) {
      if (ch >= 0x80 || (ch < 0x20 && ch != '\t' && ch != '\n')) ascii = false;
      const bool blank = ch == ' ' || ch == '\t' || ch == '\n';
      if (blank) {
        if (!out.empty() && out.back() != ' ') out += ' ';
      } else {
        out += static_cast<char>(ch);
      }
    }
    while (!out.empty() && out.back() == ' ') out.pop_back();
    if (ascii && !out.empty()) c.entries.push_back(out);
    entry.clear();
  };
  while (std::getline(in, line)) {
    if (line == "%") flush();
    else entry += line + "\n";
  }
  flush();
  return cache.emplace(name, std::move(c)).first->second;
}

namespace {

// ---------------------------------------------------------------------------------------
// Text

int TextWidth(const std::string& font_file, const std::string& text, int height) {
  int baseline = 0;
  return Font(font_file).getTextSize(text, height, -1, &baseline).width;
}

void PutText(cv::Mat& img, const std::string& text, const std::string& font_file, int height, cv::Point top_left,
             const cv::Scalar& colour) {
  Font(font_file).putText(img, text, top_left, height, colour, -1, cv::LINE_AA, false);
}

// `text`'s words, greedily wrapped to `max_width` px at `height` px, at most `max_lines`
// lines (the rest is left out; a line keeps at least one word).
std::vector<std::string> Wrap(const std::string& text, const std::string& font_file, int height, int max_width,
                              int max_lines) {
  std::vector<std::string> words, lines;
  std::stringstream ss(text);
  for (std::string w; ss >> w;) words.push_back(w);
  std::string line;
  for (const std::string& w : words) {
    const std::string candidate = line.empty() ? w : line + " " + w;
    if (!line.empty() && TextWidth(font_file, candidate, height) > max_width) {
      lines.push_back(line);
      if (static_cast<int>(lines.size()) == max_lines) return lines;
      line = w;
    } else {
      line = candidate;
    }
  }
  if (!line.empty() && static_cast<int>(lines.size()) < max_lines) lines.push_back(line);
  return lines;
}

// The largest height <= `height` at which `text` fits in `max_width` px (>= 6 px).
int FitHeight(const std::string& font_file, const std::string& text, int height, int max_width) {
  while (height > 6 && TextWidth(font_file, text, height) > max_width) height = height * 9 / 10;
  return height;
}

// A corpus entry of at most `max_chars` characters, drawn from `rng`.
int PickEntry(const Corpus& corpus, common::SplitMix64& rng, size_t max_chars) {
  std::vector<int> fit;
  for (size_t i = 0; i < corpus.entries.size(); ++i)
    if (corpus.entries[i].size() <= max_chars) fit.push_back(static_cast<int>(i));
  if (fit.empty()) return corpus.entries.empty() ? -1 : static_cast<int>(rng.Below(corpus.entries.size()));
  return fit[rng.Below(fit.size())];
}

// `photo` cropped to the aspect of `size` about its centre and resized into it.
cv::Mat FitPhoto(const cv::Mat& photo, cv::Size size) {
  const double want = static_cast<double>(size.width) / size.height;
  cv::Rect crop(0, 0, photo.cols, photo.rows);
  if (static_cast<double>(photo.cols) / photo.rows > want) {
    crop.width = std::max(1, static_cast<int>(std::lround(photo.rows * want)));
    crop.x = (photo.cols - crop.width) / 2;
  } else {
    crop.height = std::max(1, static_cast<int>(std::lround(photo.cols / want)));
    crop.y = (photo.rows - crop.height) / 2;
  }
  cv::Mat out;
  cv::resize(photo(crop), out, size, 0, 0, cv::INTER_AREA);
  return out;
}

// Photographs, each read once per process.
const cv::Mat& Photo(const std::string& name) {
  static std::mutex mutex;
  static std::map<std::string, cv::Mat> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  const PhotoInfo* info = FindPhoto(name);
  if (!info) throw std::runtime_error("no photograph called " + name);
  return cache.emplace(name, LoadPhoto(*info)).first->second;
}

// ---------------------------------------------------------------------------------------
// Flyers

// Event headlines (ours); a photograph that fits some of them.
struct Headline {
  const char* text;
  const char* photo;  // "" = none
};
const std::vector<Headline>& Headlines() {
  static const std::vector<Headline> h = {
      {"LOST CAT", "chelsea"},           {"COFFEE HOUR", "coffee"},         {"ASTRONOMY NIGHT", "hubble_deep_field"},
      {"ROCKETRY CLUB", "rocket"},       {"SPACE LECTURE", "astronaut"},    {"PHOTO CLUB", "camera"},
      {"COIN COLLECTORS", "coins"},      {"FOR SALE", ""},                  {"ROOM FOR RENT", ""},
      {"TUTORING", ""},                  {"BOOK SWAP", ""},                 {"CHOIR REHEARSAL", ""},
      {"CHESS CLUB", ""},                {"BAKE SALE", ""},                 {"SEMINAR", ""},
      {"RIDE SHARE", ""},                {"VOLUNTEERS WANTED", ""},         {"STUDY GROUP", ""},
      {"GUEST LECTURE", ""},             {"OPEN HOUSE", ""},
  };
  return h;
}

// Paper colours (BGR): white most often, then canary, pink, blue, green, salmon.
cv::Scalar Paper(common::SplitMix64& rng) {
  static const cv::Scalar papers[] = {{246, 248, 250}, {246, 248, 250}, {242, 245, 247}, {150, 240, 252},
                                      {215, 200, 250}, {245, 225, 195}, {200, 245, 205}, {170, 200, 250}};
  return papers[rng.Below(sizeof papers / sizeof papers[0])];
}

cv::Scalar PinColour(common::SplitMix64& rng) {
  static const cv::Scalar pins[] = {{40, 40, 210}, {200, 80, 30}, {40, 160, 40}, {30, 200, 230}, {235, 235, 235}};
  return pins[rng.Below(sizeof pins / sizeof pins[0])];
}

std::string When(common::SplitMix64& rng) {
  static const char* days[] = {"Monday", "Tuesday", "Wednesday", "Thursday", "Friday", "Saturday"};
  const int hour = 9 + static_cast<int>(rng.Below(10));
  const int minute = static_cast<int>(rng.Below(4)) * 15;
  const int room = 1100 + static_cast<int>(rng.Below(60));
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s %d:%02d %s, Room %d", days[rng.Below(6)], hour > 12 ? hour - 12 : hour, minute,
                hour >= 12 ? "pm" : "am", room);
  return buf;
}

// Font sizes of a flyer, px, from its width.
struct FlyerType {
  int headline, body, when, margin;
};
FlyerType Sizes(const FlyerLayout& f) {
  const int w = f.size.width;
  return {std::max(10, w / 8), std::max(8, w / 17), std::max(8, w / 18), std::max(4, w / 16)};
}

// The body of a flyer: a corpus entry wrapped at the largest size in [body, 2.2 body] px
// that fits `room` px of height (flyers are set large to be read from afar), else at the
// body size cut to the lines that fit.
void FillBody(FlyerLayout& f, const Corpus& corpus, common::SplitMix64& rng, int room) {
  const FlyerType t = Sizes(f);
  const FontInfo* font = FindFont(f.font);
  if (room < t.body * 13 / 10) return;
  f.body.entry = PickEntry(corpus, rng, f.headline.empty() ? 240 : 160);
  if (f.body.entry < 0) return;
  const std::string& text = corpus.entries[static_cast<size_t>(f.body.entry)];
  const int width = f.size.width - 2 * t.margin;
  for (int h = t.body * 22 / 10; h > t.body; h = h * 9 / 10) {
    std::vector<std::string> lines = Wrap(text, font->regular, h, width, 1000);
    if (static_cast<int>(lines.size()) * (h * 13 / 10) <= room) {
      f.body_px = h;
      f.body.lines = std::move(lines);
      return;
    }
  }
  f.body_px = t.body;
  f.body.lines = Wrap(text, font->regular, t.body, width, room / (t.body * 13 / 10));
}

// The push pin's head radius on flyer `f`, px, and its centre's distance from the top edge.
int PinRadius(const FlyerLayout& f) { return std::max(3, f.size.width / 28); }
float PinDepth(const FlyerLayout& f) { return std::max(6.0f, f.size.height * 0.04f); }

// Draws flyer `f` upright on its paper.
cv::Mat DrawFlyer(const FlyerLayout& f) {
  cv::Mat img(f.size, CV_8UC3, f.paper);
  const FlyerType t = Sizes(f);
  const FontInfo* font = FindFont(f.font);
  const FontInfo* head = FindFont(f.headline_font);
  const cv::Scalar ink(35, 35, 35);
  int y = t.margin + PinRadius(f) * 2;  // below the pin
  if (!f.headline.empty()) {
    const int hh = FitHeight(head->bold, f.headline, t.headline, f.size.width - 2 * t.margin);
    CenteredText(img, f.headline, head->bold, hh, f.size.width / 2, y, ink, f.size.width - 2 * t.margin);
    y += hh * 13 / 10;
  }
  if (!f.photo.empty()) {
    const cv::Size ps(f.size.width - 2 * t.margin, std::min(f.size.height * 36 / 100, f.size.height - y));
    if (ps.width > 0 && ps.height > 0) FitPhoto(Photo(f.photo), ps).copyTo(img(cv::Rect(t.margin, y, ps.width, ps.height)));
    y += ps.height + t.body / 2;
  }
  for (const std::string& line : f.body.lines) {
    PutText(img, line, font->regular, f.body_px, {t.margin, y}, ink);
    y += f.body_px * 13 / 10;
  }
  const int tab_h = f.tabs.empty() ? 0 : f.size.height * 17 / 100;
  if (!f.when.empty()) {
    const int wy = f.size.height - tab_h - t.margin - t.when;
    CenteredText(img, f.when, head->bold, t.when, f.size.width / 2, std::max(y, wy), ink, f.size.width - 2 * t.margin);
  }
  // Tear-off tabs: dashed cuts, each with its text turned 90°.
  if (!f.tabs.empty()) {
    const int n = static_cast<int>(f.tabs.size());
    const int y0 = f.size.height - tab_h;
    for (int x = 0; x < f.size.width; x += 6) cv::line(img, {x, y0}, {std::min(x + 3, f.size.width), y0}, ink, 1);
    const float tw = static_cast<float>(f.size.width) / n;
    for (int k = 0; k < n; ++k) {
      const int x0 = static_cast<int>(std::lround(k * tw)), x1 = static_cast<int>(std::lround((k + 1) * tw));
      if (k > 0) cv::line(img, {x0, y0}, {x0, f.size.height}, ink, 1);
      cv::Mat strip(x1 - x0, tab_h, CV_8UC3, f.paper);  // text drawn along the strip, then turned
      const int th = FitHeight(font->regular, f.tabs[k], std::max(6, (x1 - x0) * 6 / 10), tab_h - 4);
      CenteredText(strip, f.tabs[k], font->regular, th, tab_h / 2, std::max(0, (x1 - x0 - th) / 2), ink, tab_h - 4);
      cv::Mat turned;
      cv::rotate(strip, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
      turned.copyTo(img(cv::Rect(x0, y0, turned.cols, turned.rows)));
    }
  }
  return img;
}

// Pastes `flyer` onto `board` turned by f.angle_deg about f.centre, over a soft shadow,
// and pins it. Works on the board region the turned flyer and its shadow cover.
void PinFlyer(cv::Mat& board, const cv::Mat& flyer, const FlyerLayout& f) {
  const cv::Point2f c_f(flyer.cols / 2.0f, flyer.rows / 2.0f);
  const int off = std::max(2, flyer.cols / 90);
  const cv::Rect reach = cv::RotatedRect(f.centre, cv::Size2f(flyer.size()), -f.angle_deg).boundingRect();
  const cv::Rect roi = cv::Rect(reach.x - 4 * off, reach.y - 4 * off, reach.width + 8 * off, reach.height + 8 * off) &
                       cv::Rect(0, 0, board.cols, board.rows);
  if (roi.empty()) return;
  // Flyer pixels -> region pixels.
  cv::Mat A = cv::getRotationMatrix2D(c_f, f.angle_deg, 1.0);
  A.at<double>(0, 2) += f.centre.x - c_f.x - roi.x;
  A.at<double>(1, 2) += f.centre.y - c_f.y - roi.y;
  cv::Mat warped, mask;
  cv::warpAffine(flyer, warped, A, roi.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT);
  cv::warpAffine(cv::Mat(flyer.size(), CV_32F, cv::Scalar(1.0f)), mask, A, roi.size(), cv::INTER_LINEAR,
                 cv::BORDER_CONSTANT, cv::Scalar(0.0f));
  // Shadow: the mask shifted down-right and blurred darkens the cork.
  cv::Mat shadow;
  const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, off, 0, 1, off);
  cv::warpAffine(mask, shadow, shift, roi.size());
  cv::GaussianBlur(shadow, shadow, cv::Size(0, 0), off);
  cv::Mat region = board(roi);
  for (int y = 0; y < roi.height; ++y) {
    cv::Vec3b* b = region.ptr<cv::Vec3b>(y);
    const cv::Vec3b* w = warped.ptr<cv::Vec3b>(y);
    const float* m = mask.ptr<float>(y);
    const float* s = shadow.ptr<float>(y);
    for (int x = 0; x < roi.width; ++x)
      for (int c = 0; c < 3; ++c)
        b[x][c] = cv::saturate_cast<uchar>(b[x][c] * (1.0f - 0.35f * s[x]) * (1.0f - m[x]) + w[x][c] * m[x]);
  }
  // The pin: a round head with a highlight, near the top centre of the turned flyer.
  const cv::Mat pin_f = (cv::Mat_<double>(3, 1) << c_f.x, PinDepth(f), 1.0);
  const cv::Mat top = A * pin_f;
  const cv::Point p(cvRound(top.at<double>(0)) + roi.x, cvRound(top.at<double>(1)) + roi.y);
  const int r = PinRadius(f);
  cv::circle(board, p + cv::Point(r / 3, r / 3), r, cv::Scalar(40, 40, 40), -1, cv::LINE_AA);
  cv::circle(board, p, r, f.pin, -1, cv::LINE_AA);
  cv::circle(board, p - cv::Point(r / 3, r / 3), std::max(1, r / 3), cv::Scalar(250, 250, 250), -1, cv::LINE_AA);
}

}  // namespace

BoardLayout MakeBoardLayout(uint64_t seed, int count, int width, int height, float px_per_m, const Corpus& corpus) {
  common::SplitMix64 rng(common::Mix(seed ^ 0xF1E2D3C4B5A69788ull));
  BoardLayout b;
  b.width = width;
  b.height = height;
  b.seed = seed;
  b.corpus = corpus.name;
  const int frame = std::max(4, width / 50);
  std::vector<cv::Point2f> centres;
  for (int i = 0; i < count; ++i) {
    FlyerLayout f;
    // Kind and paper size (m): letter, half letter (portrait) or an index card (landscape).
    const double kind = rng.Uniform();
    cv::Size2f m = kind < 0.35 ? cv::Size2f(0.216f, 0.279f) : kind < 0.75 ? cv::Size2f(0.140f, 0.216f) : cv::Size2f(0.127f, 0.076f);
    f.size = cv::Size(std::max(16, cvRound(m.width * px_per_m)), std::max(16, cvRound(m.height * px_per_m)));
    f.size.width = std::min(f.size.width, width - 2 * frame);
    f.size.height = std::min(f.size.height, height - 2 * frame);
    f.angle_deg = static_cast<float>(rng.Uniform(-4.0, 4.0));
    f.paper = Paper(rng);
    f.pin = PinColour(rng);
    f.font = Fonts()[rng.Below(Fonts().size())].name;
    f.headline_font = Fonts()[rng.Below(Fonts().size())].name;
    // Where: Mitchell's best candidate (of 8 draws, the farthest from the flyers so far), so
    // flyers spread over the board and still overlap.
    float best = -1.0f;
    for (int k = 0; k < 8; ++k) {
      const float half_w = f.size.width / 2.0f, half_h = f.size.height / 2.0f;
      const cv::Point2f c(static_cast<float>(rng.Uniform(frame + half_w, width - frame - half_w)),
                          static_cast<float>(rng.Uniform(frame + half_h, height - frame - half_h)));
      float d = 1e9f;
      for (const auto& q : centres) d = std::min(d, static_cast<float>(cv::norm(c - q)));
      if (d > best) best = d, f.centre = c;
    }
    centres.push_back(f.centre);
    // What it says.
    const FlyerType t = Sizes(f);
    const int usable = f.size.height - 2 * t.margin - 2 * PinRadius(f);
    if (kind < 0.75) {
      const Headline& h = Headlines()[rng.Below(Headlines().size())];
      f.headline = h.text;
      const bool with_photo = *h.photo && rng.Uniform() < 0.8;
      if (with_photo) f.photo = h.photo;
      if (rng.Uniform() < 0.6) f.when = When(rng);
      if (rng.Uniform() < 0.5) {
        const int n = 6 + static_cast<int>(rng.Below(5));
        const int number = 100 + static_cast<int>(rng.Below(90));  // 555-0100..0199: fictional numbers
        f.tabs.assign(n, "555-0" + std::to_string(number));
      }
      int room = usable - t.headline * 13 / 10 - (with_photo ? f.size.height * 36 / 100 + t.body / 2 : 0) -
                 (f.when.empty() ? 0 : t.when * 2) - (f.tabs.empty() ? 0 : f.size.height * 17 / 100);
      FillBody(f, corpus, rng, room);
    } else {
      FillBody(f, corpus, rng, usable);
    }
    b.flyers.push_back(std::move(f));
  }
  return b;
}

cv::Mat DrawBoard(const BoardLayout& layout) {
  cv::RNG rng(layout.seed);
  cv::Mat board = CorkBoard(rng, layout.width, layout.height);
  for (const FlyerLayout& f : layout.flyers) PinFlyer(board, DrawFlyer(f), f);
  // The frame again, over flyers that reach it.
  cv::rectangle(board, cv::Rect(0, 0, layout.width, layout.height), cv::Scalar(60, 80, 100),
                std::max(4, layout.width / 50));
  return board;
}

// ---------------------------------------------------------------------------------------
// Posters

PosterLayout MakePosterLayout(const std::string& title, const std::string& text, const std::string& photo,
                              const std::string& font, int logo_index, uint64_t seed, int width, int height,
                              const Corpus* corpus) {
  common::SplitMix64 rng(common::Mix(seed ^ 0x5A17E4C3B2A19080ull));
  PosterLayout p;
  p.width = width;
  p.height = height;
  p.title = title;
  p.photo = photo;
  p.logo_index = logo_index;
  p.seed = seed;
  p.font = font;
  // The band: a hue of the golden-ratio sequence, as the procedural posters.
  const double hue = std::fmod(0.61803398875 * logo_index + 0.5, 1.0);
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(hue * 180.0, 200, 150)), bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  const cv::Vec3b band = bgr.at<cv::Vec3b>(0, 0);
  p.band = cv::Scalar(band[0], band[1], band[2]);
  // Body text: as large as fits under the photograph, from 1/28 to 1/14 of the height.
  const FontInfo* f = FindFont(font);
  const int body = std::max(8, height / 28), margin = width / 14;
  const int room = height - (height / 6 + height / 30 + height * 46 / 100 + height / 30) - margin;
  std::vector<std::string> given;
  if (corpus) {
    p.body.entry = PickEntry(*corpus, rng, 200);
  } else {
    std::stringstream ss(text);
    for (std::string line; std::getline(ss, line, '|');) given.push_back(line);
  }
  p.body_px = body;
  for (int h = body * 2; h >= body; h = h * 9 / 10) {
    std::vector<std::string> lines = given;
    if (p.body.entry >= 0) lines = Wrap(corpus->entries[static_cast<size_t>(p.body.entry)], f->regular, h, width - 2 * margin, 1000);
    int widest = 0;
    for (const auto& l : lines) widest = std::max(widest, TextWidth(f->regular, l, h));
    if (static_cast<int>(lines.size()) * (h * 13 / 10) <= room && widest <= width - 2 * margin) {
      p.body_px = h;
      p.body.lines = std::move(lines);
      return p;
    }
    if (h == body) break;
  }
  p.body.lines = p.body.entry >= 0 ? Wrap(corpus->entries[static_cast<size_t>(p.body.entry)], f->regular, body,
                                          width - 2 * margin, std::max(1, room / (body * 13 / 10)))
                                   : given;
  return p;
}

cv::Mat DrawPoster(const PosterLayout& p) {
  cv::Mat img(p.height, p.width, CV_8UC3, cv::Scalar(238, 241, 244));
  const FontInfo* f = FindFont(p.font);
  const int band_h = p.height / 6, margin = p.width / 14, body = p.body_px;
  cv::rectangle(img, cv::Rect(0, 0, p.width, band_h), p.band, -1);
  const int th = FitHeight(f->bold, p.title, p.height / 11, p.width - 2 * margin);
  CenteredText(img, p.title, f->bold, th, p.width / 2, (band_h - th) / 2, cv::Scalar(255, 255, 255), p.width - 2 * margin);
  // The photograph (or the logo) under the band, framed.
  const cv::Rect pic(margin, band_h + p.height / 30, p.width - 2 * margin, p.height * 46 / 100);
  if (!p.photo.empty()) {
    FitPhoto(Photo(p.photo), pic.size()).copyTo(img(pic));
  } else {
    const int side = std::min(pic.width, pic.height);
    LogoTexture("", p.logo_index, p.seed, side).copyTo(img(cv::Rect(pic.x + (pic.width - side) / 2, pic.y, side, side)));
  }
  cv::rectangle(img, pic, cv::Scalar(60, 60, 60), 1);
  int y = pic.y + pic.height + p.height / 30;
  for (const std::string& line : p.body.lines) {
    CenteredText(img, line, f->regular, body, p.width / 2, y, cv::Scalar(40, 40, 40), p.width - 2 * margin);
    y += body * 13 / 10;
  }
  return img;
}

// ---------------------------------------------------------------------------------------
// Attribution

namespace {

void AttributeFont(const std::string& name, const std::string& prop, World* world) {
  const FontInfo* f = FindFont(name);
  if (!f) return;
  Attribute(world, {"font", f->family, f->author, f->licence,
                    std::string("Debian package ") + f->package + ": " + f->regular + ", " + f->bold, {prop}});
}

void AttributePhoto(const std::string& name, const std::string& prop, World* world) {
  const PhotoInfo* p = FindPhoto(name);
  if (!p) return;
  Attribute(world, {"photo", p->title, p->author, p->licence,
                    std::string("Debian package python3-skimage (scikit-image sample data): ") + kSkimageDataDir + p->file,
                    {prop}});
}

void AttributeCorpus(const std::string& name, const std::string& prop, World* world) {
  Attribute(world, {"text", std::string("fortune-mod corpus \"") + name + "\"", "the fortune-mod contributors",
                    "BSD licence (University of California), as in the package's copyright file",
                    std::string("Debian package fortunes-min: ") + kFortuneDir + name, {prop}});
}

}  // namespace

void AttributeBoard(const BoardLayout& layout, const std::string& prop, World* world) {
  for (const FlyerLayout& f : layout.flyers) {
    if (!f.photo.empty()) AttributePhoto(f.photo, prop, world);
  }
  for (const FlyerLayout& f : layout.flyers) {
    AttributeFont(f.headline_font, prop, world);
    AttributeFont(f.font, prop, world);
  }
  AttributeCorpus(layout.corpus, prop, world);
}

void AttributePoster(const PosterLayout& layout, const std::string& corpus, const std::string& prop, World* world) {
  if (!layout.photo.empty()) AttributePhoto(layout.photo, prop, world);
  AttributeFont(layout.font, prop, world);
  if (!corpus.empty()) AttributeCorpus(corpus, prop, world);
}

}  // namespace sim::internal

namespace sim {

std::vector<std::string> PhotoNames() {
  std::vector<std::string> names;
  for (const internal::PhotoInfo& p : internal::Photos()) names.push_back(p.name);
  return names;
}

std::vector<std::string> FontNames() {
  std::vector<std::string> names;
  for (const internal::FontInfo& f : internal::Fonts()) names.push_back(f.name);
  return names;
}

}  // namespace sim
