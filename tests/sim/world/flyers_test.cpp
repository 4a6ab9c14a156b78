// Photo posters and flyer boards (sim/world/src/flyers.cpp): the seeded layouts hold what
// was drawn (corpus entries, fonts, photographs), so the text is checked against the corpus
// itself rather than read back by OCR; plans that ask for them build JPEG textures and an
// ATTRIBUTION; plans that do not keep their textures.
#include <catch2/catch.hpp>

#include <set>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "../../support/corridor_plan.h"
#include "../../support/temp_dir.h"
#include "common/errors.h"
#include "flyers.h"
#include "sim/world/build.h"

namespace {

std::vector<std::string> Words(const std::string& text) {
  std::vector<std::string> w;
  std::stringstream ss(text);
  for (std::string x; ss >> x;) w.push_back(x);
  return w;
}

// The words of `lines` are the first words of corpus entry `entry`, in order.
bool FromCorpus(const sim::internal::Corpus& corpus, const sim::internal::WrappedText& body) {
  if (body.entry < 0 || body.entry >= static_cast<int>(corpus.entries.size())) return false;
  std::string joined;
  for (const std::string& l : body.lines) joined += l + " ";
  const std::vector<std::string> drawn = Words(joined), entry = Words(corpus.entries[body.entry]);
  if (drawn.empty() || drawn.size() > entry.size()) return false;
  return std::equal(drawn.begin(), drawn.end(), entry.begin());
}

constexpr int kFlyers = 14;
constexpr float kPxPerM = 1280.0f;

}  // namespace

TEST_CASE("flyers: the corpus is fortune-mod's, split into entries", "[world][flyers]") {
  const sim::internal::Corpus& c = sim::internal::LoadCorpus("fortunes");
  CHECK(c.entries.size() > 300);  // fortunes-min's "fortunes" holds 432
  for (const std::string& e : c.entries) {
    CHECK(e.find('\n') == std::string::npos);
    CHECK(e.find("  ") == std::string::npos);
  }
  CHECK_THROWS_AS(sim::internal::LoadCorpus("no_such_corpus"), std::runtime_error);
}

TEST_CASE("flyers: a board holds the flyers asked for, with real text, photographs and several fonts",
          "[world][flyers]") {
  const sim::internal::Corpus& corpus = sim::internal::LoadCorpus("fortunes");
  const auto layout = sim::internal::MakeBoardLayout(77, kFlyers, 1536, 1152, kPxPerM, corpus);
  REQUIRE(layout.flyers.size() == static_cast<size_t>(kFlyers));
  std::set<std::string> fonts;
  int with_text = 0, with_photo = 0, with_headline = 0, with_tabs = 0;
  size_t words = 0;
  for (const auto& f : layout.flyers) {
    CHECK(std::abs(f.angle_deg) <= 4.0f);
    CHECK(f.centre.x > 0);
    CHECK(f.centre.x < layout.width);
    CHECK(f.centre.y > 0);
    CHECK(f.centre.y < layout.height);
    fonts.insert(f.font);
    fonts.insert(f.headline_font);
    if (!f.body.lines.empty()) {
      ++with_text;
      CHECK(FromCorpus(corpus, f.body));
      for (const auto& l : f.body.lines) words += Words(l).size();
    }
    with_photo += !f.photo.empty();
    with_headline += !f.headline.empty();
    with_tabs += !f.tabs.empty();
    if (!f.photo.empty()) CHECK(sim::internal::FindPhoto(f.photo) != nullptr);
  }
  CHECK(with_text >= kFlyers * 3 / 4);
  CHECK(words >= 100);
  CHECK(fonts.size() >= 4);
  CHECK(with_photo >= 1);
  CHECK(with_headline >= 3);
  CHECK(with_tabs >= 1);
}

TEST_CASE("flyers: the same seed draws the same board, another seed another", "[world][flyers]") {
  const sim::internal::Corpus& corpus = sim::internal::LoadCorpus("fortunes");
  const cv::Mat a = sim::internal::DrawBoard(sim::internal::MakeBoardLayout(5, 10, 768, 576, 640, corpus));
  const cv::Mat b = sim::internal::DrawBoard(sim::internal::MakeBoardLayout(5, 10, 768, 576, 640, corpus));
  const cv::Mat c = sim::internal::DrawBoard(sim::internal::MakeBoardLayout(6, 10, 768, 576, 640, corpus));
  REQUIRE(a.size() == cv::Size(768, 576));
  CHECK(cv::norm(a, b, cv::NORM_INF) == 0);
  CHECK(cv::norm(a, c, cv::NORM_L1) > 0);
}

TEST_CASE("flyers: a photo poster shows its photograph and a corpus entry", "[world][flyers]") {
  const sim::internal::Corpus& corpus = sim::internal::LoadCorpus("literature");
  const auto cat = sim::internal::MakePosterLayout("OPEN HOUSE", "", "chelsea", "p052", 0, 3, 600, 900, &corpus);
  CHECK(FromCorpus(corpus, cat.body));
  const auto plan_text = sim::internal::MakePosterLayout("T", "first line|second", "coffee", "free_sans", 0, 3, 600, 900, nullptr);
  CHECK(plan_text.body.entry == -1);
  CHECK(plan_text.body.lines == std::vector<std::string>{"first line", "second"});
  // The photograph fills the area under the header band: its mean colour is the photo's
  // (a crop of it; 25 levels of 255 allow for the crop).
  const cv::Mat drawn = sim::internal::DrawPoster(cat);
  const cv::Rect pic(600 / 14, 900 / 6 + 30, 600 - 2 * (600 / 14), 900 * 46 / 100);
  const cv::Scalar in_poster = cv::mean(drawn(pic)), in_photo = cv::mean(sim::internal::LoadPhoto(*sim::internal::FindPhoto("chelsea")));
  for (int k = 0; k < 3; ++k) CHECK(std::abs(in_poster[k] - in_photo[k]) < 25);
}

TEST_CASE("flyers: plans ask for photo posters and flyer boards by key", "[world][flyers][plan]") {
  const std::string props =
      "  - {kind: poster, corridor: hall, side: left, at: 2.0, name: cat, title: LOST CAT, photo: chelsea,"
      " text_source: fortunes, font: auto}\n"
      "  - {kind: bulletin_board, corridor: hall, side: right, at: 5.0, name: board, flyers: 12}\n"
      "  - {kind: poster, corridor: hall, side: left, at: 8.0, name: plain, title: HELLO}\n";
  const sim::World w = sim::BuildWorldFromPlanText(splintr::testing::CorridorPlan("f", 2, "#d0d0c0", "  []\n", props), "p.yaml");
  std::map<std::string, std::string> path_of;
  for (const sim::Mesh& m : w.meshes)
    if (m.label > 0 && m.material >= 0) path_of[w.truth.props.at(m.label - 1).name] = w.materials[m.material].texture_path;
  CHECK_THAT(path_of["cat"], Catch::EndsWith(".jpg"));
  CHECK_THAT(path_of["board"], Catch::EndsWith(".jpg"));
  CHECK_THAT(path_of["plain"], Catch::EndsWith(".png"));  // no new key: the procedural poster
  std::set<std::string> kinds;
  bool chelsea = false, corpus = false;
  for (const sim::Attribution& a : w.attributions) {
    kinds.insert(a.kind);
    chelsea |= a.title == "Chelsea the cat" && a.licence == "CC0" && a.author == "Stefan van der Walt";
    corpus |= a.kind == "text" && a.source.find("/usr/share/games/fortunes/fortunes") != std::string::npos;
  }
  CHECK(kinds == std::set<std::string>{"font", "photo", "text"});
  CHECK(chelsea);
  CHECK(corpus);
  // The same plan without the new keys has no attribution: the old worlds write no ATTRIBUTION.
  const sim::World old = sim::BuildWorldFromPlanText(
      splintr::testing::CorridorPlan("f", 2, "#d0d0c0", "  []\n",
                                     "  - {kind: bulletin_board, corridor: hall, side: right, at: 5.0, name: board}\n"),
      "p.yaml");
  CHECK(old.attributions.empty());
  splintr::testing::TempDir dir;
  sim::WriteWorld(old, dir.path());
  CHECK_FALSE(std::filesystem::exists(dir / "ATTRIBUTION"));
}

TEST_CASE("flyers: bad photo, font, text_source and flyers keys name the line and key", "[world][flyers][plan]") {
  auto error = [](const std::string& prop) {
    try {
      sim::BuildWorldFromPlanText(splintr::testing::CorridorPlan("f", 2, "#d0d0c0", "  []\n", prop), "p.yaml");
    } catch (const common::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string poster = "  - {kind: poster, corridor: hall, side: left, at: 2.0, ";
  const std::string board = "  - {kind: bulletin_board, corridor: hall, side: left, at: 2.0, ";
  CHECK_THAT(error(poster + "photo: lena}\n"), Catch::Contains("p.yaml:13") && Catch::Contains("props[0].photo = lena: must be auto or one of"));
  CHECK_THAT(error(poster + "font: comic_sans}\n"), Catch::Contains("props[0].font = comic_sans"));
  CHECK_THAT(error(poster + "text_source: bible}\n"), Catch::Contains("field 'props[0].text_source' = 'bible'"));
  CHECK_THAT(error(board + "flyers: 61}\n"), Catch::Contains("props[0].flyers = 61"));
  CHECK_THAT(error(board + "flyers: many}\n"), Catch::Contains("field 'props[0].flyers' = 'many'"));
  CHECK_THAT(error(poster + "flyers: 3}\n"), Catch::Contains("props[0].flyers = 3: only for kind bulletin_board"));
  CHECK_THAT(error(board + "photo: chelsea}\n"), Catch::Contains("props[0].photo = chelsea: only for kind poster"));
  CHECK_THAT(error(board + "text_source: riddles}\n"), Catch::Contains("props[0].text_source = riddles: a bulletin board's"));
  CHECK_THAT(error(poster + "text: \"a|b\", text_source: fortunes}\n"), Catch::Contains("props[0].text = a|b: text_source"));
}
