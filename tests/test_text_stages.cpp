// The text layer's stages on their own: breaking (line ends, break opportunities, stream-safe text) and
// bidi (levels and the visual order of runs). Layout and compositing are tested in test_text.cpp.
#include <doctest/doctest.h>

#include "glyphscan/text/bidi.hpp"
#include "glyphscan/text/breaking.hpp"

using namespace glyphscan;

namespace {

// The break opportunities as the text with a '|' where a line may end.
std::u32string marked(const std::u32string& text) {
  const std::vector<bool> allowed = line_break_opportunities(text, "");
  REQUIRE(allowed.size() == text.size());
  std::u32string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    out += text[i];
    if (allowed[i] && i + 1 < text.size()) out += U'|';
  }
  return out;
}

}  // namespace

TEST_CASE("breaking: opportunities after spaces and hyphens, none inside words or before punctuation") {
  CHECK(marked(U"a bc d") == U"a |bc |d");
  CHECK(marked(U"well-known") == U"well-|known");
  CHECK(marked(U"end. Next") == U"end. |Next");
  CHECK(marked(U"(x)") == U"(x)");
  CHECK(line_break_opportunities(U"", "").empty());
}

TEST_CASE("bidi: levels and the base direction of a paragraph, and runs in visual order") {
  const BidiLevels latin = bidi_levels(U"abc", "");
  CHECK_FALSE(latin.right_to_left);
  CHECK(latin.levels == std::vector<std::uint8_t>{0, 0, 0});
  const BidiLevels hebrew = bidi_levels(U"\u05D0\u05D1 ab", "");
  CHECK(hebrew.right_to_left);
  CHECK(hebrew.levels[0] == 1);
  CHECK(hebrew.levels[3] == 2);  // Latin inside a right-to-left paragraph
  CHECK_FALSE(bidi_levels(U"\u05D0\u05D1", "ltr").right_to_left);  // the base direction as asked
  std::vector<BidiRun> runs{{0, 2, 0}, {2, 4, 1}, {4, 6, 1}, {6, 8, 2}, {8, 9, 0}};
  reorder_runs(runs);
  // L2: level 2 alone reversed (a single run), then the level 1 and 2 sequence reversed.
  std::vector<std::size_t> begins;
  for (const BidiRun& r : runs) begins.push_back(r.begin);
  CHECK(begins == std::vector<std::size_t>{0, 6, 4, 2, 8});
}

TEST_CASE("breaking on Unicode 15 (ICU): emoji sequences, flags, keycaps and modifiers stay whole") {
  const std::u32string family = U"\U0001F468\u200D\U0001F469\u200D\U0001F467";  // man ZWJ woman ZWJ girl
  CHECK(marked(family) == family);
  // Two flags: a break may fall between them (LB30a pairs the regional indicators), never inside one.
  CHECK(marked(U"\U0001F1EF\U0001F1F5\U0001F1E8\U0001F1ED") == U"\U0001F1EF\U0001F1F5|\U0001F1E8\U0001F1ED");
  CHECK(marked(U"\U0001F44D\U0001F3FD") == U"\U0001F44D\U0001F3FD");  // thumbs up, skin tone 4
  CHECK(marked(U"1\uFE0F\u20E3") == U"1\uFE0F\u20E3");                  // keycap one
  CHECK(marked(U"\u2764\uFE0F x") == U"\u2764\uFE0F |x");               // heart with VS16
  CHECK(marked(U"a\uFFFFb c") == U"a\uFFFFb |c");  // U+FFFF, libunibreak's end sentinel, is a character like others
}

TEST_CASE("grapheme clusters: a base with its marks, a flag, an emoji ZWJ sequence") {
  const std::u32string text = U"e\u0301\U0001F1EF\U0001F1F5\U0001F468\u200D\U0001F469x";
  const std::vector<bool> starts = grapheme_starts(text);
  REQUIRE(starts.size() == text.size());
  CHECK(starts == std::vector<bool>{true, false, true, false, true, false, false, true});
}
