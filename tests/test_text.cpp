// Text: shaping, bidi, wrapping and alignment properties, colours and alpha, and agreement of the
// rendered text with the same layout rasterized by FreeType.
#include <doctest/doctest.h>

#include <chrono>
#include <cmath>

#include "glyphscan/font/freetype.hpp"
#include "glyphscan/raster/error.hpp"
#include "glyphscan/raster/utf8.hpp"
#include "glyphscan/text.hpp"
#include "glyphscan/tools/compare.hpp"
#include "test_support.hpp"

using namespace glyphscan;

TEST_SUITE_BEGIN("fast-text");

namespace {

std::vector<Font> bundled() {
  std::vector<Font> f;
  f.push_back(Font::open(test::font_path(test::kDejaVu)));
  return f;
}

std::u32string u(const char* s) { return decode_utf8(s).text; }

}  // namespace

TEST_CASE("the advance sum equals the line width, and lines start at the left margin") {
  auto fonts = bundled();
  TextOptions o;
  const TextLayout l = layout_text(fonts, u("Hamburgefonstiv"), o);
  REQUIRE(l.line_widths.size() == 1);
  CHECK(l.glyphs.front().x == doctest::Approx(o.margin[3]));
  // The last glyph's pen plus its advance is the line's end.
  fonts[0].set_pixel_size(o.size_px);
  double sum = 0;
  for (const PlacedGlyph& g : l.glyphs) {
    fonts[0].load_outline(g.glyph);
    sum += fonts[0].loaded_metrics().advance_px;
  }
  CHECK(l.line_widths[0] == doctest::Approx(sum).epsilon(0.01));
  CHECK(l.width == static_cast<int>(std::ceil(l.line_widths[0] + o.margin[1] + o.margin[3])));
}

TEST_CASE("kerning makes AV narrower; ligatures make fi one glyph") {
  auto fonts = bundled();
  TextOptions kern, nokern;
  nokern.features = "-kern";
  CHECK(layout_text(fonts, u("AV"), kern).line_widths[0] < layout_text(fonts, u("AV"), nokern).line_widths[0] - 0.5);
  std::vector<Font> cantarell;
  cantarell.push_back(Font::open(test::font_path(test::kCantarell)));
  TextOptions liga, noliga;
  noliga.features = "-liga";
  CHECK(layout_text(cantarell, u("fi"), liga).glyphs.size() == 1);
  CHECK(layout_text(cantarell, u("fi"), noliga).glyphs.size() == 2);
  CHECK_THROWS_AS(layout_text(fonts, u("x"), [] {
                    TextOptions bad;
                    bad.features = "+";
                    return bad;
                  }()),
                  Error);
}

TEST_CASE("wrapped lines never exceed the width, and alignment offsets are right") {
  auto fonts = bundled();
  const std::u32string text = u("The quick brown fox jumps over the lazy dog and keeps running through the field, "
                                "Pneumonoultramicroscopicsilicovolcanoconiosis included.");
  for (double width : {80.0, 150.0, 333.0}) {
    TextOptions o;
    o.width = width;
    o.size_px = 20;
    const TextLayout l = layout_text(fonts, text, o);
    CHECK(l.line_widths.size() > 1);
    for (double w : l.line_widths) CHECK(w <= width + 1e-6);
    for (Align a : {Align::Center, Align::Right}) {
      o.align = a;
      const TextLayout al = layout_text(fonts, text, o);
      for (std::size_t i = 0; i < al.line_widths.size(); ++i) {
        const double slack = width - al.line_widths[i];
        CHECK(al.line_x[i] == doctest::Approx(o.margin[3] + (a == Align::Center ? slack / 2 : slack)));
      }
    }
  }
}

TEST_CASE("wrapping text that holds U+FFFF (libunibreak's end sentinel) breaks it like any other character") {
  // Found by fuzz_text: libunibreak 1.1 asserted on U+FFFF inside a paragraph.
  auto fonts = bundled();
  TextOptions o;
  o.width = 60;
  const TextLayout l = layout_text(fonts, u("fi \uFFFF\uFFFF words \uFFFF after the sentinel"), o);
  CHECK(l.line_widths.size() > 2);
  for (double w : l.line_widths) CHECK(w <= 60 + 1e-6);
}

TEST_CASE("a Hebrew line and an Arabic line are ordered right to left") {
  auto fonts = bundled();
  TextOptions o;
  for (const char* line : {"\xd7\xa9\xd7\x9c\xd7\x95\xd7\x9d", "\xd9\x85\xd8\xb1\xd8\xad\xd8\xa8\xd8\xa7"}) {  // שלום, مرحبا
    const TextLayout l = layout_text(fonts, u(line), o);
    REQUIRE(l.glyphs.size() >= 2);
    // Visual order left to right is the reverse of the logical order: clusters decrease.
    CHECK(l.glyphs.front().cluster > l.glyphs.back().cluster);
    CHECK(l.glyphs.front().x < l.glyphs.back().x);
  }
  // Mixed: Latin inside an RTL paragraph keeps its own left-to-right order.
  const TextLayout mixed = layout_text(fonts, u("\xd7\xa9\xd7\x9c abc"), o);
  std::vector<std::uint32_t> latin;
  for (const PlacedGlyph& g : mixed.glyphs)
    if (g.cluster >= 3) latin.push_back(g.cluster);
  CHECK(std::is_sorted(latin.begin(), latin.end()));
}

TEST_CASE("the fallback chain draws missing characters from the next font, and counts the rest") {
  std::vector<Font> fonts;
  fonts.push_back(Font::open(test::font_path(test::kCantarell)));
  fonts.push_back(Font::open(test::font_path(test::kDejaVu)));
  TextOptions o;
  const TextLayout l = layout_text(fonts, u("a\xe2\x98\x83"), o);  // a, snowman (only DejaVu has it)
  REQUIRE(l.glyphs.size() == 2);
  CHECK(l.glyphs[0].font == 0);
  CHECK(l.glyphs[1].font == 1);
  CHECK(l.missing == 0);
  auto one = bundled();
  CHECK(layout_text(one, u("\xf0\x9f\x82\xa1\xf0\x9f\x82\xb1x"), o).missing == 0);  // playing cards: DejaVu has them
  CHECK(layout_text(one, u("\xe4\xb8\xad"), o).missing == 1);                          // a Han character: no font has it
}

TEST_CASE("emoji sequences stay whole in the font that has them in colour, text-default bases and keycaps too") {
  std::vector<Font> fonts;
  fonts.push_back(Font::open(test::font_path(test::kDejaVu)));  // has ✌, ✍, 1, # and ❤ in black and white
  fonts.push_back(Font::open("/usr/share/fonts/truetype/noto/NotoColorEmoji.ttf", 0, FontNeeds::OutlinesOrColor));
  TextOptions o;
  struct Case {
    const char* text;
    std::size_t glyphs;
  } cases[] = {
      {"\xe2\x9c\x8c\xf0\x9f\x8f\xbf", 1},              // ✌🏿 a modifier sequence on a text-default base
      {"\xe2\x9c\x8d\xf0\x9f\x8f\xbb", 1},              // ✍🏻
      {"1\xe2\x83\xa3", 1},                             // 1⃣ a keycap without VS16
      {"#\xe2\x83\xa3", 1},                             // #⃣
      {"\xe2\x9d\xa4\xe2\x80\x8d\xf0\x9f\x94\xa5", 1},  // ❤‍🔥 a ZWJ sequence without VS16
      {"\xf0\x9f\x91\xa9\xe2\x80\x8d\xf0\x9f\x92\xbb", 1},  // 👩‍💻
  };
  for (const Case& c : cases) {
    const TextLayout l = layout_text(fonts, u(c.text), o);
    CHECK_MESSAGE(l.glyphs.size() == c.glyphs, c.text);
    for (const PlacedGlyph& g : l.glyphs) CHECK_MESSAGE(g.font == 1, c.text);
  }
  // Text presentation stays with the text font: a plain ✌, a 1, and ✌ with VS15.
  for (const char* plain : {"\xe2\x9c\x8c", "1", "\xe2\x9c\x8c\xef\xb8\x8e"}) {
    const TextLayout l = layout_text(fonts, u(plain), o);
    REQUIRE(!l.glyphs.empty());
    for (const PlacedGlyph& g : l.glyphs) CHECK_MESSAGE(g.font == 0, plain);  // VS15 an invisible glyph of its own
  }
  // The emoji sequences that no font has in colour bring a colour font into the chain: ✌🏿 and 1⃣ ask for
  // one, the plain ✌ does not.
  auto text_font = bundled();
  CHECK(characters_without_font(text_font, u("1\xe2\x83\xa3"), true) == std::vector<char32_t>{U'1', 0x20E3});
  CHECK(characters_without_font(text_font, u("\xe2\x9c\x8c"), true).empty());
}

TEST_CASE("spaces and punctuation in a fallback run come from the run's font, as pango's do") {
  std::vector<Font> fonts;
  fonts.push_back(Font::open(test::font_path(test::kDejaVu)));
  fonts.push_back(Font::open("/usr/share/fonts/truetype/wqy/wqy-microhei.ttc"));
  TextOptions o;
  o.size_px = 100;
  const TextLayout l = layout_text(fonts, u("\xe6\xbc\xa2 \xe5\xad\x97, ok"), o);  // 漢 字, ok
  REQUIRE(l.glyphs.size() == 7);
  for (std::size_t i = 0; i < 4; ++i) CHECK(l.glyphs[i].font == 1);  // 漢, the space, 字, the comma: WenQuanYi's
  CHECK(l.glyphs[4].font == 1);                                      // the space after the comma stays too
  CHECK(l.glyphs[5].font == 0);                                      // "ok": Latin, the first font
  // The first font's space at the text's start, before any run: DejaVu's.
  const TextLayout lead = layout_text(fonts, u(" \xe6\xbc\xa2"), o);
  CHECK(lead.glyphs[0].font == 0);
  // So the run is as wide as in WenQuanYi alone.
  std::vector<Font> alone;
  alone.push_back(Font::open("/usr/share/fonts/truetype/wqy/wqy-microhei.ttc"));
  CHECK(layout_text(fonts, u("\xe6\xbc\xa2 \xe5\xad\x97"), o).line_widths[0] == layout_text(alone, u("\xe6\xbc\xa2 \xe5\xad\x97"), o).line_widths[0]);
  // Hindi after the default font: FreeSans's 0.25 em spaces between its words, not DejaVu's 0.318 em
  // (क ख ग घ at 100 px: 339 px wide, as pango-view sets it, where it was 360).
  std::vector<Font> hindi;
  hindi.push_back(Font::open(test::font_path(test::kDejaVu)));
  hindi.push_back(Font::open("/usr/share/fonts/truetype/freefont/FreeSans.ttf"));  // Debian's fonts-freefont-ttf
  std::vector<Font> free_sans;
  free_sans.push_back(Font::open("/usr/share/fonts/truetype/freefont/FreeSans.ttf"));
  const std::u32string ka = u("\xe0\xa4\x95 \xe0\xa4\x96 \xe0\xa4\x97 \xe0\xa4\x98");
  const double width = layout_text(hindi, ka, o).line_widths[0];
  CHECK(width == layout_text(free_sans, ka, o).line_widths[0]);
  CHECK(width == doctest::Approx(339).epsilon(0.003));
}

TEST_CASE("vertical text: UAX #50's Tr characters take the font's vert form, or are set sideways when it has none") {
  TextOptions o;
  o.direction = "ttb";
  const std::u32string text = u("\xe3\x80\x8c\xe7\xb8\xa6\xe3\x83\xbc\xe3\x80\x8d");  // 「縦ー」: Tr, U, Tr, Tr
  // WenQuanYi Micro Hei has no vert feature, but it maps the brackets' vertical presentation forms
  // (U+FE41, U+FE42), which HarfBuzz then uses; the long vowel mark has none: it is set sideways.
  std::vector<Font> without_vert;
  without_vert.push_back(Font::open("/usr/share/fonts/truetype/wqy/wqy-microhei.ttc"));
  const TextLayout a = layout_text(without_vert, text, o);
  REQUIRE(a.glyphs.size() == 4);
  CHECK(!a.glyphs[0].rotated);
  CHECK(a.glyphs[0].glyph == without_vert[0].glyph_index(0xFE41));
  CHECK(!a.glyphs[1].rotated);
  CHECK(a.glyphs[2].rotated);
  CHECK(!a.glyphs[3].rotated);
  std::vector<Font> with_vert;  // IPA Gothic has vertical forms for all three
  with_vert.push_back(Font::open("/usr/share/fonts/opentype/ipafont-gothic/ipag.ttf"));
  const TextLayout b = layout_text(with_vert, text, o);
  REQUIRE(b.glyphs.size() == 4);
  for (const PlacedGlyph& g : b.glyphs) CHECK(!g.rotated);
  CHECK(b.glyphs[0].glyph != with_vert[0].glyph_index(0x300C));  // the vert form, not the horizontal bracket
}

TEST_CASE("rendered text matches the same layout rasterized by FreeType") {
  auto fonts = bundled();
  TextOptions o;
  o.size_px = 18;
  const TextLayout l = layout_text(fonts, u("Sphinx of black quartz, judge my vow."), o);
  const TextImage ours = render_text(fonts, l, o);
  TextOptions ft = o;
  ft.engine = Engine::FreeType;
  const TextImage theirs = render_text(fonts, l, ft);
  CHECK(ours.rasterized == theirs.rasterized);  // the same cache misses, each engine timed on them
  CHECK(ours.rasterized > 20);
  CHECK(ours.rasterize_ms > 0);
  CHECK(theirs.rasterize_ms > 0);
  const DiffStats s = diff_stats(ours.coverage, theirs.coverage);
  MESSAGE("text vs FreeType: max " << s.max_diff << ", mean " << s.mean_diff);
  CHECK(s.max_diff <= 37);  // the compare thresholds for DejaVu Sans
  CHECK(s.mean_diff <= 2.46);  // measured 2.44: curve-heavy lowercase at 18 px, FreeType's coarse flattening
  TextOptions ftflat = o;
  ftflat.flattening.mode = FlattenMode::FreeType;
  CHECK(diff_stats(render_text(fonts, l, ftflat).coverage, theirs.coverage).max_diff <= 2);
}

TEST_CASE("long text is shaped and composited the same with any number of threads" * doctest::test_suite("fast-threads")) {
  auto fonts = bundled();
  TextOptions o;
  o.size_px = 13;
  o.width = 300;
  o.line_height = 0.8;  // lines overlap, so that glyphs straddle the compositing bands
  std::u32string text;  // in many paragraphs
  for (int i = 0; i < 400; ++i) text += u("fjord quiz gypsy BOX ") + std::u32string(1, static_cast<char32_t>(U'a' + i % 26)) + (i % 9 ? u(" ") : u("\n"));
  text += u("\u05e9\u05dc\u05d5\u05dd \u0645\u0631\u062d\u0628\u0627 \U0010FFFD");  // right-to-left runs and a character no font has
  REQUIRE(text.size() > kParallelTextChars);  // shaped in parallel
  const TextLayout one = layout_text(fonts, text, o);
  REQUIRE(one.height > 200);  // several bands of 64 rows
  const TextImage image = render_text(fonts, one, o);
  for (int jobs : {2, 3}) {
    TextOptions p = o;
    p.jobs = jobs;
    const TextLayout many = layout_text(fonts, text, p);
    CHECK(many.missing == one.missing);
    CHECK(many.line_widths == one.line_widths);
    REQUIRE(many.glyphs.size() == one.glyphs.size());
    int moved = 0;
    for (std::size_t g = 0; g < one.glyphs.size(); ++g)
      moved += many.glyphs[g].glyph != one.glyphs[g].glyph || many.glyphs[g].x != one.glyphs[g].x || many.glyphs[g].y != one.glyphs[g].y;
    CHECK(moved == 0);
    const TextImage composited = render_text(fonts, one, p);
    CHECK(composited.rasterized == image.rasterized);
    CHECK(diff_stats(composited.coverage, image.coverage).max_diff == 0);
  }
  CHECK(one.missing >= 1);
  std::size_t ink = 0;
  for (std::uint8_t v : image.coverage.pixels()) ink += v;
  CHECK(ink > 0);
}

TEST_CASE("solid colours are exact, transparent backgrounds carry coverage as alpha, and blending is linear") {
  auto fonts = bundled();
  TextOptions o;
  o.size_px = 40;
  o.fg = parse_color("#1a1a80");
  o.bg = parse_color("#ffeedd");
  const TextLayout l = layout_text(fonts, u("IH"), o);
  const TextImage img = render_text(fonts, l, o);
  const RgbaImage rgba = img.to_rgba();
  int full = 0, empty = 0;
  for (std::size_t i = 0; i < img.coverage.pixels().size(); ++i) {
    const std::uint8_t c = img.coverage.pixels()[i];
    const Rgba p = rgba.pixels()[i];
    if (c == 255) {
      CHECK(p == Rgba{0x1a, 0x1a, 0x80, 255});
      ++full;
    }
    if (c == 0) {
      CHECK(p == Rgba{0xff, 0xee, 0xdd, 255});
      ++empty;
    }
  }
  CHECK(full > 100);
  CHECK(empty > 100);
  o.bg = parse_color("none");
  const TextImage clear = render_text(fonts, l, o);
  const RgbaImage clear_rgba = clear.to_rgba();
  for (std::size_t i = 0; i < clear.coverage.pixels().size(); ++i)
    CHECK(std::abs(clear_rgba.pixels()[i].a - clear.coverage.pixels()[i]) <= 1);
  // Half coverage of black on white: linear light gives sRGB 188, the naive blend 128.
  CHECK(std::lround(255 * linear_to_srgb(0.5)) == 188);
  CHECK(srgb_to_linear(linear_to_srgb(0.25)) == doctest::Approx(0.25));
}

TEST_CASE("colours parse, and bad ones are refused with the value named") {
  CHECK(parse_color("#fff") == Rgba{255, 255, 255, 255});
  CHECK(parse_color("#102030") == Rgba{0x10, 0x20, 0x30, 255});
  CHECK(parse_color("#10203040") == Rgba{0x10, 0x20, 0x30, 0x40});
  CHECK(parse_color("none").a == 0);
  CHECK_THROWS_WITH_AS(parse_color("red"), doctest::Contains("'red'"), Error);
  CHECK_THROWS_AS(parse_color("#12345"), Error);
  CHECK_THROWS_AS(parse_color("#ggg"), Error);
}

TEST_CASE("empty text lays out as one empty line; the cache rasterizes each glyph and phase once") {
  auto fonts = bundled();
  TextOptions o;
  const TextLayout empty = layout_text(fonts, U"", o);
  CHECK(empty.glyphs.empty());
  CHECK(empty.line_widths.size() == 1);
  CHECK(empty.height > 0);
  o.subpixel = 1;
  const TextLayout l = layout_text(fonts, u("aaaa aaaa aaaa"), o);
  CHECK(render_text(fonts, l, o).rasterized <= 3);  // a, space: whole-pixel positions may still differ... at most a few
}

TEST_CASE("variable fonts take variations and named instances, and refuse unknown axes") {
  std::vector<Font> vf;
  vf.push_back(Font::open("/usr/share/fonts/truetype/inter-vf/Inter-roman.var.ttf"));
  TextOptions o;
  const double regular = layout_text(vf, u("Bold"), o).line_widths[0];
  vf[0].set_variations("wght=900");
  const double black = layout_text(vf, u("Bold"), o).line_widths[0];
  CHECK(black > regular);
  // Clones (one per thread, for long texts) keep the instance: the same long text lays out the same.
  std::vector<Font> clones;
  clones.push_back(vf[0].clone());
  CHECK(layout_text(clones, u("Bold"), o).line_widths[0] == black);
  std::u32string many;
  for (int i = 0; i < 600; ++i) many += u("Bold weight\n");
  TextOptions two = o;
  two.jobs = 2;
  CHECK(layout_text(vf, many, two).line_widths == layout_text(vf, many, o).line_widths);
  CHECK_THROWS_WITH_AS(vf[0].set_variations("wxyz=1"), doctest::Contains("no axis 'wxyz'"), Error);
  CHECK_THROWS_WITH_AS(vf[0].set_variations("wght=5000"), doctest::Contains("out of the axis range"), Error);
  CHECK_NOTHROW(vf[0].set_named_instance(1));
  auto plain = bundled();
  CHECK_THROWS_WITH_AS(plain[0].set_variations("wght=700"), doctest::Contains("not a variable font"), Error);
}

TEST_CASE("combining marks: stream-safe (a CGJ after 30 non-starters), and more than 256 in a row refused") {
  const std::u32string thirty_one = U"a" + std::u32string(31, U'\u0301');
  const std::u32string safe = stream_safe(thirty_one);
  CHECK(safe.size() == thirty_one.size() + 1);
  CHECK(safe[31] == U'\u034F');
  CHECK(stream_safe(U"e\u0301 a\u0308") == U"e\u0301 a\u0308");
  std::vector<Font> fonts;
  fonts.push_back(Font::open_default());
  TextOptions o;
  CHECK_NOTHROW(layout_text(fonts, U"a" + std::u32string(256, U'\u0301'), o));
  CHECK_THROWS_WITH_AS(layout_text(fonts, U"a" + std::u32string(257, U'\u0301'), o), doctest::Contains("combining marks in a row"), Error);
}

TEST_CASE("regression: a regional-indicator flag with --width no longer aborts in libunibreak 1.1") {
  std::vector<Font> fonts;
  fonts.push_back(Font::open_default());
  TextOptions o;
  o.width = 700;
  CHECK_NOTHROW(layout_text(fonts, U"\U0001F1EF\U0001F1F5 and \U0001F1E8\U0001F1ED, flags", o));
  o.width = 60;  // one flag wide: the lines break at the space, never between a flag's two indicators
  const TextLayout layout = layout_text(fonts, U"\U0001F1EF\U0001F1F5 \U0001F1E8\U0001F1ED", o);
  CHECK(layout.line_widths.size() == 2);
}

TEST_CASE("every character a user types: tabs to tab stops, Unicode's line ends, controls not drawn") {
  std::vector<Font> fonts;
  fonts.push_back(Font::open_default());
  TextOptions o;
  o.size_px = 20;
  fonts[0].set_pixel_size(o.size_px);
  // Tab stops every 8 spaces from the line's start: "ab\tc" puts c on the first stop, "\tc" too.
  const TextLayout tabbed = layout_text(fonts, U"ab\tc\n\tc", o);
  REQUIRE(tabbed.line_widths.size() == 2);
  const unsigned c = fonts[0].glyph_index(U'c');
  std::vector<double> c_x;
  for (const PlacedGlyph& g : tabbed.glyphs) {
    CHECK(g.glyph != 0);  // no .notdef box for the tab
    if (g.glyph == c) c_x.push_back(g.x);
  }
  REQUIRE(c_x.size() == 2);
  CHECK(c_x[0] == doctest::Approx(c_x[1]));
  CHECK(tabbed.line_widths[1] > 8 * 0.3 * o.size_px);  // at least eight spaces' width (DejaVu's is 0.32 em)
  // CR LF, CR, VT, FF, NEL, U+2028 and U+2029 each end a line; BEL is not drawn, and counted.
  const TextLayout lines = layout_text(fonts, U"a\r\nb\rc\vd\fe\u0085f\u2028g\u2029h\u0007i", o);
  CHECK(lines.line_widths.size() == 8);
  CHECK(lines.controls == 1);
  for (const PlacedGlyph& g : lines.glyphs) CHECK(g.glyph != 0);
}

TEST_CASE("alignment: start and end follow each paragraph's direction; a right-to-left paragraph starts at the right") {
  std::vector<Font> fonts;
  fonts.push_back(Font::open_default());
  TextOptions o;
  o.width = 400;
  const std::u32string text = U"Hello\n\u05E9\u05DC\u05D5\u05DD";  // a Latin line, then a Hebrew one
  const TextLayout start = layout_text(fonts, text, o);
  REQUIRE(start.line_x.size() == 2);
  CHECK(start.line_x[0] == doctest::Approx(o.margin[3]));  // left
  CHECK(start.line_x[1] == doctest::Approx(o.margin[3] + 400 - start.line_widths[1]));  // right
  o.align = Align::End;
  const TextLayout end = layout_text(fonts, text, o);
  CHECK(end.line_x[0] == doctest::Approx(o.margin[3] + 400 - end.line_widths[0]));
  CHECK(end.line_x[1] == doctest::Approx(o.margin[3]));
  o.align = Align::Left;
  CHECK(layout_text(fonts, text, o).line_x[1] == doctest::Approx(o.margin[3]));
}

TEST_CASE("a text whose canvas would pass libpng's limit is refused naming its real size") {
  std::vector<Font> fonts;
  fonts.push_back(Font::open_default());
  TextOptions o;
  o.size_px = 10000;
  CHECK_THROWS_WITH_AS(layout_text(fonts, std::u32string(200, U'W'), o), doctest::Contains("px, is over the limit of 1000000 pixels per side"), Error);
}

TEST_CASE("a text too large for a PNG is refused before it is shaped, or as soon as its lines overflow the canvas") {
  std::vector<Font> fonts = bundled();
  TextOptions o;
  o.size_px = 40;
  auto refused = [&](const std::u32string& text, const char* says) {
    CHECK_THROWS_WITH_AS(layout_text(fonts, text, o), doctest::Contains(says), Error);
  };
  refused(std::u32string(kMaxTextChars + 1, U'a'), "over the limit of 8388608 (kMaxTextChars)");
  refused(U"ab\n" + std::u32string(kMaxParagraphChars + 1, U'a'), "paragraph 2 (from character 4) has 1048577 characters");
  // Line ends alone overflow the canvas's height: refused from their count, before any shaping.
  refused(std::u32string(30000, U'\n'), "the text's canvas, at least 32x");
  // A wrapped paragraph: refused at the first line past the limit ("at least"), not after the whole text.
  o.width = 800;
  std::u32string words;
  while (words.size() < kMaxParagraphChars - 16) words += U"glyph scan ";
  refused(words, "the text's canvas, at least 832x");
  // Without a wrap, one line wider than the limit is refused with the width it has so far.
  o.width.reset();
  refused(words.substr(0, 50000) + U"\n" + words.substr(0, 10), "the text's canvas, at least");
}

TEST_CASE("a word longer than the width is cut between grapheme clusters: no flag or base and mark cut in two") {
  std::vector<Font> fonts = bundled();
  TextOptions o;
  o.size_px = 20;
  for (const std::u32string& text : {std::u32string(U"\U0001F1EF\U0001F1F5\U0001F1E8\U0001F1ED\U0001F1EB\U0001F1F7"),
                                     std::u32string(U"e\u0301e\u0301e\u0301e\u0301e\u0301e\u0301"), std::u32string(U"abcdefghij")})
  for (double width : {10, 20, 30, 40, 50}) {  // cuts after every count of characters
    o.width = width;
    const TextLayout layout = layout_text(fonts, text, o);
    const std::vector<bool> starts = grapheme_starts(text);
    CHECK(layout.line_widths.size() >= 2);
    // Each line's first glyph (a new baseline) begins at a grapheme cluster's start.
    double baseline = -1;
    for (const PlacedGlyph& g : layout.glyphs) {
      if (g.y != baseline) CHECK(starts.at(g.cluster));
      baseline = g.y;
    }
  }
}

TEST_CASE("ink: the default blend is sRGB's (half coverage of black on white is 128); --darken follows FreeType's curve and adds ink") {
  std::vector<Font> fonts = bundled();
  TextOptions o;
  o.size_px = 12;
  const TextLayout l = layout_text(fonts, u("Hello, world"), o);
  const TextImage srgb = render_text(fonts, l, o);
  CHECK(srgb.palette[128].r == 127);  // 255 - 128: blended in sRGB values
  o.blend = Blend::Linear;
  const TextImage linear = render_text(fonts, l, o);
  CHECK(linear.palette[128].r == 187);  // linear light: about half the light (128/255 covered)
  // FreeType's CFF darkening curve at its corners and between them.
  CHECK(stem_darkening_px(0.2) == doctest::Approx(0.4));
  CHECK(stem_darkening_px(0.75) == doctest::Approx(0.3375));
  CHECK(stem_darkening_px(1.3) == doctest::Approx(0.275));
  CHECK(stem_darkening_px(2.0) == doctest::Approx(0.1375).epsilon(0.01));
  CHECK(stem_darkening_px(3.0) == 0);
  // Darkening adds ink at small sizes and none from where the stems reach 2.333 px; the layout is the same.
  auto ink_of = [&](double size, bool darken) {
    TextOptions t = o;
    t.size_px = size;
    t.darken = darken;
    const TextLayout layout = layout_text(fonts, u("Hello, world"), t);
    const TextImage image = render_text(fonts, layout, t);  // kept: a range-for over a temporary's member reads freed memory
    long sum = 0;
    for (std::uint8_t v : image.coverage.pixels()) sum += v;
    return std::pair{sum, layout.line_widths[0]};
  };
  const auto [plain, width] = ink_of(12, false);
  const auto [dark, dark_width] = ink_of(12, true);
  CHECK(dark > plain * 1.2);
  CHECK(dark_width == width);
  CHECK(ink_of(48, true).first == ink_of(48, false).first);  // 0.075 em at 48 px is 3.6 px: no darkening
}

TEST_CASE("vertical text: columns from the right, CJK upright and Latin sideways (UAX #50), wrapped by --height") {
  std::vector<Font> fonts = bundled();
  fonts.push_back(Font::open("/usr/share/fonts/truetype/wqy/wqy-microhei.ttc"));  // .ci/install-deps installs it
  TextOptions o;
  o.size_px = 32;
  o.direction = "ttb";
  const std::u32string text = U"\u6F22\u5B57ll\u6F22";
  const TextLayout one = layout_text(fonts, text, o);
  CHECK(one.height > 2 * one.width);  // a column
  REQUIRE(one.glyphs.size() == 5);
  for (std::size_t i = 0; i < one.glyphs.size(); ++i) {
    CHECK(one.glyphs[i].rotated == (text[one.glyphs[i].cluster] == U'l'));
    // Down the column (an upright glyph's origin lies below its pen, a sideways one's on it: like with like).
    if (i > 1 && one.glyphs[i].rotated == one.glyphs[i - 2].rotated) CHECK(one.glyphs[i].y > one.glyphs[i - 2].y);
  }
  CHECK(one.glyphs[4].y > one.glyphs[1].y);
  // Sideways, an "l" is wider than tall: its ink turned a quarter.
  TextOptions h = o;
  h.direction.clear();
  auto ink_box = [&](const TextOptions& t) {
    const TextLayout l = layout_text(fonts, U"l", t);
    const TextImage img = render_text(fonts, l, t);
    int x0 = img.coverage.width(), x1 = -1, y0 = img.coverage.height(), y1 = -1;
    for (int y = 0; y < img.coverage.height(); ++y)
      for (int x = 0; x < img.coverage.width(); ++x)
        if (img.coverage.at(x, y) > 128) x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    return std::pair{x1 - x0 + 1, y1 - y0 + 1};
  };
  const auto [hw, hh] = ink_box(h);
  const auto [vw, vh] = ink_box(o);
  CHECK(hh > 3 * hw);
  CHECK(vw == hh);
  CHECK(vh == hw);
  // Wrapped by a height: the second column lies left of the first.
  o.height = 80;
  const TextLayout wrapped = layout_text(fonts, U"\u6F22\u5B57\u6F22\u5B57\u6F22\u5B57", o);
  REQUIRE(wrapped.line_widths.size() >= 2);
  CHECK(wrapped.glyphs.back().x < wrapped.glyphs.front().x);
  CHECK(wrapped.height <= 80 + o.margin[0] + o.margin[2]);
  // The options that do not fit.
  o.width = 100;
  CHECK_THROWS_WITH_AS(layout_text(fonts, U"x", o), doctest::Contains("wraps its columns with --height"), Error);
  o.width.reset();
  o.height.reset();
  o.direction = "btt";
  CHECK_THROWS_WITH_AS(layout_text(fonts, U"x", o), doctest::Contains("no script is written bottom to top"), Error);
  o.direction.clear();
  o.height = 80;
  CHECK_THROWS_WITH_AS(layout_text(fonts, U"x", o), doctest::Contains("give --direction ttb"), Error);
}

TEST_SUITE_END();
