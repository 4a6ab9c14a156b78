// Posters with real photographs and real text, and cork bulletin boards covered in
// overlapping flyers, all laid out from a seed and drawn at build time: the photographs
// (python3-skimage's sample images), the glyphs (fonts-* packages) and the text (fortune-mod's
// fortunes-min corpus) end up as pixels of the world's textures.
//
// Each texture is made in two steps so tests can check what was drawn without OCR: a Make*Layout
// function returns every choice (rectangles, angles, fonts, photo, the corpus entry and the
// lines it was wrapped into), and Draw* renders that layout.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "sim/world/world.h"

namespace sim::internal {

// ---- Photographs (python3-skimage 0.19, skimage/data; licences from the docstrings of
// skimage/data/_fetchers.py). Only those with a stated free licence are listed. ----
struct PhotoInfo {
  const char* name;      // plan name, e.g. "chelsea"
  const char* file;      // in kSkimageDataDir
  const char* title;     // e.g. "Chelsea the cat"
  const char* author;    // photographer or agency
  const char* licence;   // as skimage states it
};
constexpr const char* kSkimageDataDir = "/usr/lib/python3/dist-packages/skimage/data/";
const std::vector<PhotoInfo>& Photos();
const PhotoInfo* FindPhoto(const std::string& name);  // nullptr when unknown
// The photograph as 8-bit BGR. Throws std::runtime_error naming the file.
cv::Mat LoadPhoto(const PhotoInfo& photo);

// ---- Fonts: a regular and a bold face per family, each from a Debian fonts-* package. ----
struct FontInfo {
  const char* name;      // plan name, e.g. "liberation_serif"
  const char* family;    // e.g. "Liberation Serif"
  const char* regular;   // absolute path of the regular face
  const char* bold;      // absolute path of the bold face
  const char* package;   // Debian package
  const char* author;    // the foundry, as the package's copyright file names it
  const char* licence;   // the package's copyright file, in short
};
const std::vector<FontInfo>& Fonts();
const FontInfo* FindFont(const std::string& name);  // nullptr when unknown

// ---- Text corpora: fortune-mod's data files (fortunes-min), entries split on "%" lines,
// whitespace collapsed to single spaces; entries that are not printable ASCII are left out
// (not every font has every glyph). ----
constexpr const char* kFortuneDir = "/usr/share/games/fortunes/";
struct Corpus {
  std::string name;                  // "fortunes", "literature" or "riddles"
  std::string path;
  std::vector<std::string> entries;
};
// Loaded once per process. Throws std::runtime_error when the file cannot be read.
const Corpus& LoadCorpus(const std::string& name);

// ---- Layouts ----
// A block of text wrapped to a width: the corpus entry it came from and its lines, in order
// (the lines' words are the entry's first words).
struct WrappedText {
  int entry = -1;                    // index into Corpus::entries; -1 = the plan's own text
  std::vector<std::string> lines;
};

struct FlyerLayout {
  cv::Point2f centre;                // on the board texture, px
  cv::Size size;                     // upright, px
  float angle_deg = 0.0f;            // counter-clockwise tilt, a few degrees
  cv::Scalar paper;                  // BGR
  cv::Scalar pin;                    // BGR of the push pin at the top centre
  std::string font;                  // FontInfo::name of the body text
  std::string headline_font;         // FontInfo::name of the headline (bold face)
  std::string headline;              // e.g. "LOST CAT"; "" on a note card
  std::string photo;                 // PhotoInfo::name; "" = none
  WrappedText body;                  // from the corpus
  int body_px = 0;                   // its text height, px
  std::string when;                  // e.g. "Thursday 4:30 pm, Room 1107"; may be ""
  std::vector<std::string> tabs;     // tear-off tabs along the bottom edge; may be empty
};

struct BoardLayout {
  int width = 0, height = 0;         // texture size, px
  uint64_t seed = 0;                 // of the cork texture
  std::string corpus;                // Corpus::name
  std::vector<FlyerLayout> flyers;   // in drawing order (later ones on top)
};

// `count` flyers, pinned at random over a width x height px board (1 px = 1 / px_per_m m),
// each a few degrees off, overlapping: event flyers with a headline, a photograph for some,
// body text from `corpus`, a when/where line and tear-off tabs; index cards with a corpus
// entry alone.
BoardLayout MakeBoardLayout(uint64_t seed, int count, int width, int height, float px_per_m, const Corpus& corpus);
cv::Mat DrawBoard(const BoardLayout& layout);

struct PosterLayout {
  int width = 0, height = 0;         // px
  std::string title;                 // in the header band
  cv::Scalar band;                   // BGR of the header band
  std::string photo;                 // PhotoInfo::name; "" = the procedural logo
  int logo_index = 0;                // of the logo when there is no photo
  uint64_t seed = 0;                 // of the logo
  std::string font;                  // FontInfo::name
  WrappedText body;                  // the plan's lines (entry -1) or a corpus entry
  int body_px = 0;                   // its text height, px
};

// A poster with the plan's title, a photograph (or the procedural logo) and body text: the
// plan's '|'-separated lines when `corpus` is null, else a seeded corpus entry wrapped.
PosterLayout MakePosterLayout(const std::string& title, const std::string& text, const std::string& photo,
                              const std::string& font, int logo_index, uint64_t seed, int width, int height,
                              const Corpus* corpus);
cv::Mat DrawPoster(const PosterLayout& layout);

// Adds what a layout shows (photographs, fonts, the corpus) to world->attributions, used by
// prop `prop`.
void AttributeBoard(const BoardLayout& layout, const std::string& prop, World* world);
void AttributePoster(const PosterLayout& layout, const std::string& corpus, const std::string& prop, World* world);

}  // namespace sim::internal
