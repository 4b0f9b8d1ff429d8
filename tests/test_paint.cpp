// The paint stage: colour glyphs. COLR v0 layers with exact colours (a font made by
// tests/data/make-color-fonts.py), colour bitmaps from Noto Color Emoji (Debian's fonts-noto-color-emoji),
// the area-averaging resampler, and colour glyphs in a text.
#include <doctest/doctest.h>

#include <filesystem>
#include <memory>
#include <random>

#include "glyphscan/font/file_io.hpp"
#include "glyphscan/raster/error.hpp"
#include "glyphscan/text.hpp"
#include "test_support.hpp"

using namespace glyphscan;

TEST_SUITE_BEGIN("fast-paint");

namespace {

const std::string kColr = std::string(GLYPHSCAN_SOURCE_DIR) + "/tests/data/colr-v0.ttf";
const std::string kNotoEmoji = "/usr/share/fonts/truetype/noto/NotoColorEmoji.ttf";

// A table's offset and length in a font file, from its table directory (zeros when it has none).
std::pair<std::size_t, std::size_t> table_in(const std::vector<std::uint8_t>& font, const char* tag) {
  for (std::size_t i = 0; i < (std::size_t{font[4]} << 8 | font[5]); ++i) {
    const std::uint8_t* rec = &font[12 + 16 * i];
    auto be32 = [&](int at) { return std::size_t{rec[at]} << 24 | std::size_t{rec[at + 1]} << 16 | std::size_t{rec[at + 2]} << 8 | rec[at + 3]; };
    if (std::equal(rec, rec + 4, tag)) return {be32(8), be32(12)};
  }
  return {0, 0};
}

// The pixel of a painted glyph at a point in font units of a 1000-unit em at 100 px (y up from the baseline).
Rgba at_units(const ColorGlyph& g, double ux, double uy) {
  const int x = static_cast<int>(std::floor(ux / 10)) - g.left, y = static_cast<int>(std::floor(-uy / 10)) - g.top;
  return g.pixels.at(x, y);
}

}  // namespace

TEST_CASE("COLR v0: each layer through our filler in its palette colour, the foreground for 0xFFFF, later layers on top") {
  Font font = Font::open(kColr);
  font.set_pixel_size(100);
  PaintOptions o;
  o.foreground = {255, 0, 255, 255};
  const auto a = paint_color_glyph(font, font.glyph_index(U'A'), {0, 0}, o);
  REQUIRE(a);
  CHECK(a->pixels.width() >= 90);
  CHECK(at_units(*a, 150, 150) == Rgba{255, 0, 0, 255});   // red alone
  CHECK(at_units(*a, 450, 450) == Rgba{0, 0, 255, 255});   // blue over red
  CHECK(at_units(*a, 750, 750) == Rgba{255, 0, 255, 255});  // the foreground layer over blue
  CHECK(at_units(*a, 150, 850) == Rgba{0, 0, 0, 0});        // outside every layer
  // An edge half across a pixel: the layer's exact coverage, premultiplied.
  const auto shifted = paint_color_glyph(font, font.glyph_index(U'A'), {0.5, 0}, o);
  REQUIRE(shifted);
  const Rgba edge = shifted->pixels.at(-shifted->left, 80);  // the red square's left edge lies half into this pixel
  CHECK(std::abs(edge.a - 128) <= 1);
  CHECK(edge.r == edge.a);
  o.palette = 1;
  const auto green = paint_color_glyph(font, font.glyph_index(U'A'), {0, 0}, o);
  CHECK(at_units(*green, 150, 150) == Rgba{0, 255, 0, 255});
  o.palette = 2;
  CHECK_THROWS_WITH_AS(paint_color_glyph(font, font.glyph_index(U'A'), {0, 0}, o), doctest::Contains("has palettes 0..1"), Error);
  o.palette = 0;
  CHECK_FALSE(paint_color_glyph(font, font.glyph_index(U'B'), {0, 0}, o));  // no layers: drawn as an outline
  CHECK_FALSE(has_color_glyph(font, font.glyph_index(U'B')));
}

TEST_CASE("colour bitmaps (CBDT): scaled to the size by area averaging, premultiplied, placed on the baseline") {
  REQUIRE(std::filesystem::exists(kNotoEmoji));  // .ci/install-deps installs fonts-noto-color-emoji
  CHECK_THROWS_WITH_AS(Font::open(kNotoEmoji), doctest::Contains("has no outlines (colour-bitmap font)"), Error);
  Font font = Font::open(kNotoEmoji, 0, FontNeeds::OutlinesOrColor);
  CHECK_FALSE(font.has_outlines());
  font.set_pixel_size(32);
  CHECK(font.bitmap_scale() == doctest::Approx(32.0 / 109));
  const auto smile = paint_color_glyph(font, font.glyph_index(0x1F600), {0.25, 0}, PaintOptions{});
  REQUIRE(smile);
  CHECK(smile->pixels.width() == doctest::Approx(40).epsilon(0.1));
  CHECK(smile->top < -20);  // above the baseline
  bool colourful = false;
  for (const Rgba p : smile->pixels.pixels()) {
    CHECK((p.r <= p.a && p.g <= p.a && p.b <= p.a));
    colourful |= p.a == 255 && p.r > p.b + 100;  // the yellow face
  }
  CHECK(colourful);
}

TEST_CASE("area averaging keeps the total of every channel (times the scale squared) and is the identity at scale 1") {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 40; ++trial) {
    RgbaImage src(1 + static_cast<int>(rng() % 30), 1 + static_cast<int>(rng() % 30));
    for (Rgba& p : src.pixels()) {
      const auto a = static_cast<std::uint8_t>(rng());
      p = {static_cast<std::uint8_t>(rng() % (a + 1)), static_cast<std::uint8_t>(rng() % (a + 1)), 0, a};
    }
    const double scale = trial ? 0.1 + (rng() % 1000) / 500.0 : 1.0;
    const Vec2 offset = trial ? Vec2{(rng() % 100) / 100.0, (rng() % 100) / 100.0} : Vec2{};
    const int w = static_cast<int>(std::ceil(offset.x + src.width() * scale)), h = static_cast<int>(std::ceil(offset.y + src.height() * scale));
    const RgbaImage out = resample_area(src, scale, offset, w, h);
    double in_sum = 0, out_sum = 0;
    for (const Rgba p : src.pixels()) in_sum += p.a;
    for (const Rgba p : out.pixels()) {
      out_sum += p.a;
      CHECK(p.r <= p.a);
    }
    CAPTURE(scale);
    CHECK(out_sum == doctest::Approx(in_sum * scale * scale).epsilon(0.01).scale(out.pixels().size()));
    if (trial == 0) CHECK(std::equal(out.pixels().begin(), out.pixels().end(), src.pixels().begin()));
  }
}

TEST_CASE("colour glyphs in a text: an emoji comes from the colour font even after a font that has it in black") {
  std::vector<Font> fonts;
  fonts.push_back(Font::open_default());  // DejaVu Sans has a monochrome U+1F600
  fonts.push_back(Font::open(kNotoEmoji, 0, FontNeeds::OutlinesOrColor));
  REQUIRE(fonts[0].glyph_index(0x1F600) != 0);
  TextOptions o;
  o.size_px = 24;
  const TextLayout layout = layout_text(fonts, U"a\U0001F600b\U0001F44D\U0001F3FD", o);
  int from_color = 0;
  for (const PlacedGlyph& g : layout.glyphs) from_color += g.font == 1;
  CHECK(from_color == 2);  // the smile, and the thumb with its skin tone as one glyph
  const TextImage image = render_text(fonts, layout, o);
  REQUIRE(image.color.width() == layout.width);
  const RgbaImage rgba = image.to_rgba();
  bool yellow = false;
  for (const Rgba p : rgba.pixels()) yellow |= p.r > 200 && p.g > 150 && p.b < 80;
  CHECK(yellow);
}

TEST_CASE("COLR v1 (read by glyphscan): every paint kind against its value worked out by hand") {
  Font font = Font::open(std::string(GLYPHSCAN_SOURCE_DIR) + "/tests/data/colr-v1.ttf");
  font.set_pixel_size(100);  // 10 font units a pixel: (10k + 5, 10m + 5) are pixel centres
  const char* const kinds = "abcdefghijklmnop";  // solid linear radial sweep pad repeat reflect translate scale
                                                 // rotate skew transform multiply srcin layers colrglyph
  auto paint = [&](char c) {
    const auto g = paint_color_glyph(font, font.glyph_index(static_cast<char32_t>(c)), {0, 0}, PaintOptions{});
    REQUIRE(g);
    return *g;
  };
  auto near = [](Rgba got, Rgba want) {
    CAPTURE(int(got.r));
    CAPTURE(int(got.g));
    CAPTURE(int(got.b));
    CAPTURE(int(got.a));
    return std::abs(got.r - want.r) <= 1 && std::abs(got.g - want.g) <= 1 && std::abs(got.b - want.b) <= 1 && std::abs(got.a - want.a) <= 1;
  };
  const Rgba red{255, 0, 0, 255}, blue{0, 0, 255, 255}, clear{0, 0, 0, 0};
  CHECK(near(at_units(paint('a'), 505, 505), red));
  CHECK(near(at_units(paint('b'), 255, 505), {190, 0, 65, 255}));   // linear: t = 0.255
  CHECK(near(at_units(paint('c'), 755, 505), {125, 0, 130, 255}));  // radial: t = |(255, 5)| / 500
  CHECK(near(at_units(paint('d'), 505, 755), {129, 0, 126, 255}));  // sweep from +x: t = 88.88 / 180
  CHECK(near(at_units(paint('e'), 305, 505), blue));                // pad past the end: t = 1.22
  CHECK(near(at_units(paint('f'), 305, 505), {199, 0, 56, 255}));   // repeat: 0.22
  CHECK(near(at_units(paint('g'), 305, 505), {56, 0, 199, 255}));   // reflect: 0.78
  CHECK(near(at_units(paint('h'), 405, 205), red));                 // translated by (300, 100)
  CHECK(near(at_units(paint('h'), 105, 105), clear));
  CHECK(near(at_units(paint('i'), 255, 55), red));                  // scaled 1.5 x 0.5
  CHECK(near(at_units(paint('i'), 255, 155), clear));
  CHECK(near(at_units(paint('j'), 505, 905), red));                 // the bar turned upright about the centre
  CHECK(near(at_units(paint('j'), 905, 505), clear));
  CHECK(near(at_units(paint('k'), 305, 155), red));                 // skewed: x' = x + y
  CHECK(near(at_units(paint('k'), 105, 155), clear));
  CHECK(near(at_units(paint('l'), 605, 105), red));                 // the affine's translation by 500
  CHECK(near(at_units(paint('l'), 105, 105), clear));
  CHECK(near(at_units(paint('m'), 255, 505), {128, 128, 0, 255}));  // grey multiply yellow
  CHECK(near(at_units(paint('m'), 755, 505), {255, 255, 0, 255}));
  CHECK(near(at_units(paint('n'), 255, 505), blue));                // source in: blue where the red backdrop is
  CHECK(near(at_units(paint('n'), 755, 505), clear));
  CHECK(near(at_units(paint('o'), 255, 505), red));                 // layers: red, then a small blue square
  CHECK(near(at_units(paint('o'), 105, 105), blue));
  CHECK(near(at_units(paint('p'), 505, 505), red));                 // PaintColrGlyph of the solid one
  CHECK(std::string(kinds).size() == 16);
  // An edge of a PaintGlyph clip is the exact coverage: half a pixel at a half-pixel phase.
  const auto half = paint_color_glyph(font, font.glyph_index(U'a'), {0.5, 0}, PaintOptions{});
  REQUIRE(half);
  CHECK(std::abs(half->pixels.at(-half->left, 50).a - 128) <= 1);
}

TEST_CASE("COLR v1: 20 nested skews of 90 degrees (a map that overflows to NaN) are refused, with no undefined behaviour") {
  Font font = Font::open(std::string(GLYPHSCAN_SOURCE_DIR) + "/tests/data/colr-v1-skew.ttf", 0, FontNeeds::OutlinesOrColor);
  for (double px : {8.0, 64.0, 300.0}) {
    font.set_pixel_size(px);
    CHECK_THROWS_WITH_AS(paint_color_glyph(font, font.glyph_index(U'a'), {0.25, 0.5}, PaintOptions{}),
                         doctest::Contains("passes the limits"), Error);
  }
}

TEST_CASE("corrupt CBDT pictures are refused with the reason, never drawn as nothing (#33)") {
  const std::vector<std::uint8_t> whole = read_file(kNotoEmoji, "font");
  const auto [cbdt, cbdt_size] = table_in(whole, "CBDT");
  REQUIRE(cbdt_size > 1000);
  std::vector<std::uint8_t> bytes = whole;
  for (std::size_t at = cbdt + 64; at < cbdt + cbdt_size; at += 97) bytes[at] ^= 0xff;  // every PNG's data flipped here and there
  Font good = Font::open(kNotoEmoji, 0, FontNeeds::OutlinesOrColor);
  Font bad = Font::from_memory(std::make_shared<const std::vector<std::uint8_t>>(bytes), "corrupt-cbdt", 0, FontNeeds::OutlinesOrColor);
  good.set_pixel_size(16);
  bad.set_pixel_size(16);
  int painted = 0, refused = 0;
  for (unsigned g = 100; g < 3900; g += 37) {
    const auto original = paint_color_glyph(good, g, {0, 0}, PaintOptions{});
    if (!original) continue;
    ++painted;
    try {
      const auto damaged = paint_color_glyph(bad, g, {0, 0}, PaintOptions{});
      bool inked = false;
      if (damaged)
        for (const auto& p : damaged->pixels.pixels()) inked |= p.a > 0;
      CHECK(inked);  // drawn (libpng let a flip pass) or refused; never blank without a word
    } catch (const Error& e) {
      ++refused;
      CHECK(std::string(e.what()).find("cannot be decoded") != std::string::npos);
    }
  }
  CHECK(painted > 50);
  CHECK(refused > painted / 2);
}

TEST_CASE("COLR v1: 255 layers of 256-stop sweeps are charged by pixels and stop searches, and refused at the budget (#33)") {
  Font font = Font::open(std::string(GLYPHSCAN_SOURCE_DIR) + "/tests/data/colr-v1-stops.ttf", 0, FontNeeds::OutlinesOrColor);
  font.set_pixel_size(300);  // 5.3 s a glyph when the budget counted nodes; refused at 2^27 units of work now
  CHECK_THROWS_WITH_AS(paint_color_glyph(font, font.glyph_index(U'a'), {0, 0}, PaintOptions{}), doctest::Contains("passes the limits"), Error);
  font.set_pixel_size(16);  // small enough to be drawn whole
  const auto small = paint_color_glyph(font, font.glyph_index(U'a'), {0, 0}, PaintOptions{});
  REQUIRE(small);
  CHECK(small->pixels.at(8, 8).a == 255);
}

TEST_CASE("COLR v0: 65535 layers a glyph are refused with the reason, before they are painted (#33)") {
  Font font = Font::open(std::string(GLYPHSCAN_SOURCE_DIR) + "/tests/data/colr-v0-layers.ttf", 0, FontNeeds::OutlinesOrColor);
  font.set_pixel_size(64);
  CHECK_THROWS_WITH_AS(paint_color_glyph(font, font.glyph_index(U'A'), {0, 0}, PaintOptions{}), doctest::Contains("COLR layers number 65535"),
                       Error);
}

TEST_CASE("COLR v1 at sizes past the limits is refused with the reason, never drawn blank (#33)") {
  Font font = Font::open(std::string(GLYPHSCAN_SOURCE_DIR) + "/tests/data/colr-v1.ttf", 0, FontNeeds::OutlinesOrColor);
  font.set_pixel_size(16000);  // the canvas alone is past the limit: refused before any surface is made
  CHECK_THROWS_WITH_AS(paint_color_glyph(font, font.glyph_index(U'a'), {0, 0}, PaintOptions{}), doctest::Contains("over the limit"), Error);
  for (char32_t c : {U'a', U'h', U'o'}) {  // at 1200 px each glyph is drawn whole or refused ("o"), never blank
    font.set_pixel_size(1200);
    try {
      const auto image = paint_color_glyph(font, font.glyph_index(c), {0, 0}, PaintOptions{});
      REQUIRE(image);
      bool inked = false;
      for (const auto& p : image->pixels.pixels()) inked |= p.a > 0;
      CHECK(inked);
    } catch (const Error& e) {
      CHECK(std::string(e.what()).find("passes the limits") != std::string::npos);
    }
  }
}

TEST_CASE("COLR v1 from hostile bytes: cut tables and cycles draw nothing or a part, never crash or run away") {
  const std::vector<std::uint8_t> whole = read_file(std::string(GLYPHSCAN_SOURCE_DIR) + "/tests/data/colr-v1.ttf", "font");
  const auto [colr, colr_size] = table_in(whole, "COLR");
  REQUIRE(colr_size > 34);
  std::mt19937 rng(11);
  for (int trial = 0; trial < 120; ++trial) {
    std::vector<std::uint8_t> bytes = whole;
    for (int k = 0; k < 4; ++k) bytes[colr + 34 + rng() % (colr_size - 34)] = static_cast<std::uint8_t>(rng());
    if (trial % 3 == 0) bytes.resize(colr + 34 + rng() % (colr_size - 34));  // cut inside the table
    try {
      Font font = Font::from_memory(std::make_shared<const std::vector<std::uint8_t>>(bytes), "mutated");
      font.set_pixel_size(trial % 2 ? 12 : 48);
      for (char32_t c = U'a'; c <= U'p'; ++c) (void)paint_color_glyph(font, font.glyph_index(c), {0.25, 0.5}, PaintOptions{});
    } catch (const Error&) {
    }
  }
}

TEST_SUITE_END();
