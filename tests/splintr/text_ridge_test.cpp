#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>

#include "splintr/bytes.h"
#include "splintr/text_ridge.h"

namespace splintr {
namespace {

TEST_CASE("Levenshtein distance") {
  CHECK(Levenshtein("kitten", "sitting") == 3);
  CHECK(Levenshtein("", "abc") == 3);
  CHECK(Levenshtein("515", "515") == 0);
  CHECK(Levenshtein("CIO", "C10") == 2);
}

TEST_CASE("Eq. 4.3 on hand-made sentence lists") {
  CHECK(TextSimilarity({"515"}, {"515"}) == Approx(1.0));
  // One substitution in three characters.
  CHECK(TextSimilarity({"515"}, {"516"}) == Approx(1.0 - 1.0 / 3));
  // The larger ridge {"515", "ABC"} is compared against {"515"}: "515" -> 0 of 3, and
  // "ABC" -> best match "515" at distance 3 of 3: 1 - 3/6.
  CHECK(TextSimilarity({"515", "ABC"}, {"515"}) == Approx(0.5));
  CHECK(TextSimilarity({"515"}, {"515", "ABC"}) == Approx(0.5));
  // Against nothing, everything is an edit.
  CHECK(TextSimilarity({"ROBOTICS LAB"}, {}) == 0.0);
  // The pair's max is the longer string: "LAB" vs "ROBOTICS LAB" is 9 edits of 12.
  CHECK(TextSimilarity({"ROBOTICS LAB"}, {"LAB"}) == Approx(1.0 - 9.0 / 12));
}

TEST_CASE("Text ridge data round-trips through serialisation") {
  TextRidge ridge;
  TextRidgeData d({"CONFERENCE ROOM 210", "412B"});
  ByteWriter w;
  d.Serialize(w);
  ByteReader r(w.bytes());
  auto back = ridge.Deserialize(r);
  CHECK(static_cast<const TextRidgeData&>(*back).sentences() == d.sentences());
  CHECK(r.done());
  CHECK(ridge.Compare(d, *back).value == 1.0);
}

TEST_CASE("Text data describes its sentences as a quoted list") {
  nlohmann::json d;
  TextRidgeData({"CONFERENCE ROOM 210", "412B"}).Describe(&d);
  CHECK(d["summary"] == "2 sentence(s)");
  CHECK(d["empty"] == false);
  REQUIRE(d["parts"].size() == 1);
  CHECK(d["parts"][0]["kind"] == "list");
  CHECK(d["parts"][0]["quoted"] == true);
  CHECK(d["parts"][0]["items"] == std::vector<std::string>{"CONFERENCE ROOM 210", "412B"});
  nlohmann::json none;
  TextRidgeData({}).Describe(&none);
  CHECK(none["summary"] == "no text read");
  CHECK(none["empty"] == true);
}

TEST_CASE("Identifiers are digit words compared exactly: 1101 vs 1103 is a mismatch, not 0.75") {
  CHECK(Identifiers("ROOM 412B, B-210 EXIT 12", 3) == std::vector<std::string>{"412B", "B-210"});
  CHECK(Identifiers("ROOM 12", 2) == std::vector<std::string>{"12"});
  // Eq. 4.3 scores one different digit as nearly the same sign.
  CHECK(TextSimilarity({"1101"}, {"1103"}) == Approx(0.75));
  CHECK(TextSimilarity({"ROOM 1101"}, {"ROOM 1103"}) == Approx(8.0 / 9));
  TextSimilarityOptions exact;
  exact.identifiers_exact = true;
  CHECK(TextSimilarity({"1101"}, {"1103"}, exact) == 0.0);
  CHECK(TextSimilarity({"ROOM 1101"}, {"ROOM 1103"}, exact) == 0.0);
  // The same number read with other words around it is compared as eq. 4.3 does.
  CHECK(TextSimilarity({"ROOM 1101"}, {"RM 1101"}, exact) == Approx(TextSimilarity({"ROOM 1101"}, {"RM 1101"})));
  // A sentence without identifiers is unaffected: "EXIT" vs "EXTT".
  CHECK(TextSimilarity({"EXIT"}, {"EXTT"}, exact) == Approx(0.75));
  // Each sentence of the larger ridge finds its best match: 1103 finds 1103 (0 of 4), 1101
  // finds no equal number (4 of 4, where eq. 4.3 counts 1 of 4 and says 0.875).
  CHECK(TextSimilarity({"1103"}, {"1101", "1103"}) == Approx(0.875));
  CHECK(TextSimilarity({"1103"}, {"1101", "1103"}, exact) == Approx(0.5));

  // The conflict: both read identifiers and share none.
  CHECK(IdentifierConflict({"1101"}, {"1103"}, 3) == "identifiers 1101 / 1103");
  CHECK(IdentifierConflict({"ROOM 1101", "EXIT"}, {"1101"}, 3).empty());
  CHECK(IdentifierConflict({"1101"}, {"EXIT"}, 3).empty());  // one side read no number
  CHECK(IdentifierConflict({}, {"1103"}, 3).empty());

  // The ridge: the option changes the similarity; the conflict is reported either way
  // (compare.conflicts decides what it does, ignore by default).
  TextRidge thesis;
  const RidgeSimilarity s = thesis.Compare(TextRidgeData({"ROOM 1101"}), TextRidgeData({"ROOM 1103"}));
  CHECK(s.value == Approx(8.0 / 9));
  CHECK(s.conflict == "identifiers 1101 / 1103");
  TextRidge ours(TextRidgeOptions{.identifiers_exact = true});
  CHECK(ours.Compare(TextRidgeData({"ROOM 1101"}), TextRidgeData({"ROOM 1103"})).value == 0.0);
  CHECK(TextRidgeOptions{.identifier_min_digits = 0}.Validate().find("identifier_min_digits") != std::string::npos);
}

TEST_CASE("IDF: a word on every node's signs weighs 1, a rare one more, and its mismatch counts more") {
  DocumentFrequencies df;
  df.documents = 3;
  for (int i = 0; i < 3; ++i) df.Add("EXIT");
  df.Add("1101");
  CHECK(df.Idf("EXIT") == Approx(1.0));
  CHECK(df.Idf("1101") == Approx(std::log(4.0 / 2) + 1));
  CHECK(df.Idf("NEVER") == Approx(std::log(4.0) + 1));
  CHECK(DocumentFrequencies{}.Idf("ANY") == Approx(1.0));
  df.Remove("1101");
  CHECK(df.counts.count("1101") == 0);
  df.Add("1101");

  // "EXIT" matches exactly; "1101" vs "1103" is 1 edit of 4. Eq. 4.3: 1 - 1/8.
  CHECK(TextSimilarity({"EXIT", "1101"}, {"EXIT", "1103"}) == Approx(0.875));
  TextSimilarityOptions weighted;
  weighted.frequencies = &df;
  const double w = std::log(2.0) + 1;
  CHECK(TextSimilarity({"EXIT", "1101"}, {"EXIT", "1103"}, weighted) == Approx(1 - w / (4 + 4 * w)));
  // A mismatch of the common word costs less than eq. 4.3 says.
  CHECK(TextSimilarity({"EXIT", "1101"}, {"EXTT", "1101"}, weighted) > TextSimilarity({"EXIT", "1101"}, {"EXTT", "1101"}));

  // The ridge uses the context's frequencies only with its idf option.
  TextRidge ours(TextRidgeOptions{.idf = true}), thesis;
  const auto input = std::make_shared<TextRidgeData>(std::vector<std::string>{"EXIT", "1101"});
  const TextRidgeData map({"EXIT", "1103"});
  const ViewLayout none;
  const std::vector<ViewOrder> orders = {IdentityOrder(1)};
  CompareContext cc;
  cc.word_frequencies = &df;
  const RidgeComparison how{none, none, orders, cc};
  CHECK(ours.CompareArranged(input, map, how)[0].value == Approx(1 - w / (4 + 4 * w)));
  CHECK(thesis.CompareArranged(input, map, how)[0].value == Approx(0.875));
  // Terms: the words, upper case, each once.
  CHECK(TextRidgeData({"Exit here", "EXIT 1101"}).Terms() == std::vector<std::string>{"1101", "EXIT", "HERE"});
}

}  // namespace
}  // namespace splintr
