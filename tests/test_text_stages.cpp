// The text layer's stages on their own: breaking (line ends, break opportunities, stream-safe text), bidi
// (levels and the visual order of runs) and fonts (names, families, fallback). Layout and compositing are tested in test_text.cpp.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <random>

#include "glyphscan/raster/error.hpp"
#include "glyphscan/text/bidi.hpp"
#include "glyphscan/text/breaking.hpp"
#include "glyphscan/text/font_info.hpp"
#include "glyphscan/text/fonts.hpp"

using namespace glyphscan;

TEST_SUITE_BEGIN("fast-text");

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

TEST_CASE("bidi: explicit embeddings and isolates nested past the limit are ignored, never handed to FriBiDi") {
  // 48 RLE then 48 RLI: FriBiDi 1.0.8 indexes its isolate stack at -1 past depth 125 (#33).
  const std::u32string deep = std::u32string(48, U'\u202B') + std::u32string(48, U'\u2067') + U"a";
  const BidiLevels levels = bidi_levels(deep, "");
  REQUIRE(levels.levels.size() == deep.size());
  for (std::uint8_t l : levels.levels) CHECK(l <= 122);  // 60 nestings of at most 2, and rule I2's at most 2
  // Shallow nesting is untouched: RLE raises alef to level 1 and Latin a to 2 (rule I2), PDF ends it.
  const BidiLevels shallow = bidi_levels(U"x\u202B\u05D0a\u202Cy", "ltr");
  CHECK(shallow.levels[2] == 1);
  CHECK(shallow.levels[3] == 2);
  CHECK(shallow.levels[5] == 0);
  // Every mix of the nine formatting characters, 400 long, over a few seeds: levels stay within the limit.
  const char32_t controls[] = {U'\u202A', U'\u202B', U'\u202C', U'\u202D', U'\u202E', U'\u2066', U'\u2067', U'\u2068', U'\u2069', U'a', U'\u05D0'};
  std::mt19937 rng(33);
  for (int round = 0; round < 50; ++round) {
    std::u32string text;
    for (int i = 0; i < 400; ++i) text += controls[rng() % (round % 2 ? 7 : 11)];  // openers only, or any mix
    for (std::uint8_t l : bidi_levels(text, round % 3 ? "" : "rtl").levels) REQUIRE(l <= 122);
  }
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

TEST_CASE("fonts: PATH:INDEX, generic families and styles, and the characters no font has") {
  const std::string ttc = "/usr/share/fonts/truetype/wqy/wqy-microhei.ttc";  // .ci/install-deps installs it
  REQUIRE(std::filesystem::exists(ttc));
  CHECK(parse_font_spec(ttc + ":1") == std::pair<std::string, int>{ttc, 1});
  CHECK(parse_font_spec(ttc) == std::pair<std::string, int>{ttc, 0});
  CHECK(parse_font_spec("no:such") == std::pair<std::string, int>{"no:such", 0});  // not an index: a path
  CHECK_THROWS_WITH_AS(parse_font_spec(ttc + ":99999999"), doctest::Contains("out of range"), Error);
  for (const char* generic : {"sans-serif", "serif", "monospace"}) CHECK_FALSE(find_font_family(generic).first.empty());
  CHECK(find_font_family("DejaVu Sans:bold").first.find("Bold") != std::string::npos);
  CHECK_THROWS_WITH_AS(find_font_family("No Such Family"), doctest::Contains("would substitute"), Error);
  std::vector<Font> fonts;
  fonts.push_back(Font::open_default());
  // Joiners, variation selectors and controls need no glyph; the CJK ideographs are missing, each once.
  CHECK(characters_without_font(fonts, U"a\u200D\uFE0F\t\u6F22b\u6F22\u5B57") == std::vector<char32_t>{0x6F22, 0x5B57});
  const Fallback fallback = fallback_fonts({0x6F22, 0x10FFFD});
  REQUIRE(fallback.fonts.size() == 1);
  CHECK(Font::open(fallback.fonts[0].first, fallback.fonts[0].second).glyph_index(0x6F22) != 0);
  CHECK(fallback.uncovered == std::vector<char32_t>{0x10FFFD});  // a private-use plane no font covers
  CHECK(describe_characters({0x6F22, 0x200D}) == "U+6F22 '\xE6\xBC\xA2', U+200D");
}

TEST_CASE("font_info: names, metrics, coverage, layout, axes, colour, hinting, overlap flags, licence") {
  Font dejavu = Font::open_default();
  const FontInfo d = font_info(dejavu);
  CHECK(d.family == "DejaVu Sans");
  CHECK(d.style == "Book");
  CHECK(d.format == "TrueType");
  CHECK(d.units_per_em == 2048);
  CHECK(d.num_glyphs == dejavu.num_glyphs());
  CHECK(d.mapped_characters == static_cast<int>(mapped_characters(dejavu).size()));
  REQUIRE(!d.blocks.empty());
  CHECK(d.blocks[0].name == "Basic Latin");
  CHECK(d.blocks[0].mapped == 95);  // U+0020..U+007E
  CHECK(d.blocks[0].size == 128);
  int in_blocks = 0;
  for (const FontInfo::Block& b : d.blocks) in_blocks += b.mapped;
  CHECK(in_blocks == d.mapped_characters);
  auto has_script = [&](const char* tag) {
    return std::any_of(d.scripts.begin(), d.scripts.end(), [&](const FontInfo::Script& s) { return s.tag == tag; });
  };
  CHECK(has_script("latn"));
  CHECK(has_script("arab"));
  CHECK(std::count(d.features.begin(), d.features.end(), "kern") == 1);
  CHECK(d.axes.empty());
  CHECK(d.color_tables.empty());
  CHECK(d.hinting.find("fpgm") != std::string::npos);
  CHECK(d.overlap_flagged_glyphs == 0);
  CHECK(d.fs_type == 0);
  CHECK(d.embedding == std::vector<std::string>{"installable"});
  const std::vector<MappedCharacter> chars = mapped_characters(dejavu);
  CHECK(std::is_sorted(chars.begin(), chars.end(), [](const MappedCharacter& a, const MappedCharacter& b) { return a.code < b.code; }));
  for (const MappedCharacter& c : chars) CHECK_MESSAGE(dejavu.glyph_index(c.code) == c.glyph, static_cast<unsigned>(c.code));

  const std::string data = std::string(GLYPHSCAN_SOURCE_DIR) + "/tests/data/";
  Font v1 = Font::open(data + "colr-v1.ttf", 0, FontNeeds::OutlinesOrColor);
  const FontInfo c = font_info(v1);
  CHECK(c.colr_version == 1);
  CHECK(c.palettes == 1);
  CHECK(c.palette_entries == 4);
  REQUIRE(c.color_tables.size() == 2);
  CHECK(c.color_tables[0].tag == "COLR");
  CHECK(c.color_tables[1].tag == "CPAL");
  CHECK(c.hinting.rfind("none", 0) == 0);

  Font flagged = Font::open(data + "overlap-flag.ttf");
  CHECK(font_info(flagged).overlap_flagged_glyphs == 1);  // "A" has OVERLAP_SIMPLE, "B" the same outline without

  const std::string inter = "/usr/share/fonts/truetype/inter-vf/Inter.var.ttf";
  if (std::filesystem::exists(inter)) {
    Font font = Font::open(inter);
    const FontInfo i = font_info(font);
    REQUIRE(i.axes.size() == 2);
    CHECK(i.axes[0].tag == "wght");
    CHECK(i.axes[0].minimum == 100);
    CHECK(i.axes[0].maximum == 900);
    CHECK(i.named_instances.size() == 18);
    CHECK(i.x_height > 0);
  }
}

TEST_SUITE_END();
