// LCD sub-pixel rendering: the filter and grid are FreeType's (its LCD output is its own gray rasterizer on
// the tripled outline, then our filter, bit for bit), our sub-pixels are the exact coverage, and the
// packing follows the panel's order.
#include <doctest/doctest.h>

#include <cstring>

#include "glyphscan/font/freetype.hpp"
#include "glyphscan/font/glyph.hpp"
#include "glyphscan/font/lcd.hpp"
#include "glyphscan/tools/compare_lcd.hpp"
#include "reference.hpp"
#include "test_support.hpp"

using namespace glyphscan;

TEST_SUITE_BEGIN("fast-font");

TEST_CASE("FreeType's LCD rendering is its gray rasterizer on the tripled outline and our filter, bit for bit") {
  int compared = 0;
  for (const char* file : {test::kDejaVu, test::kCantarell}) {
    Font font = Font::open(test::font_path(file));
    for (double px : {11.0, 16.0})
      for (int g = 1; g < font.num_glyphs(); g += 97)
        for (bool vertical : {false, true})
          for (LcdFilter filter : {LcdFilter::Default, LcdFilter::Light, LcdFilter::None}) {
            CAPTURE(file);
            CAPTURE(g);
            LcdOptions o;
            o.vertical = vertical;
            o.filter = filter;
            o.engine = Engine::FreeType;
            const LcdGlyph ft = render_glyph_lcd(font, g, px, o);
            // The same glyph through FreeType's gray rasterizer, three times wider (or taller), on the
            // grid render_glyph_lcd chose, then filtered by apply_lcd_filter.
            FT_Outline& outline = font.load_outline(g);
            for (int i = 0; i < outline.n_points; ++i) (vertical ? outline.points[i].y : outline.points[i].x) *= 3;
            GlyphOrigin origin = GlyphOrigin::from_pixels(ft.origin);
            (vertical ? origin.y64 : origin.x64) *= 3;
            GrayImage sub(ft.subpixels.width(), ft.subpixels.height());
            freetype_render(font.library(), outline, origin, std::nullopt, sub, FreeTypeOverlap::Off);
            apply_lcd_filter(sub, filter, vertical);
            REQUIRE(sub.pixels().size() == ft.subpixels.pixels().size());
            CHECK(std::memcmp(sub.pixels().data(), ft.subpixels.pixels().data(), sub.pixels().size()) == 0);
            ++compared;
          }
  }
  CHECK(compared > 300);
}

TEST_CASE("our LCD sub-pixels are the exact coverage of the tripled outline, filtered; truth within a level") {
  Font font = Font::open(test::font_path(test::kDejaVu));
  for (char32_t ch : {U'g', U'W', U'@'})
    for (bool vertical : {false, true}) {
      LcdOptions o;
      o.vertical = vertical;
      o.filter = LcdFilter::None;  // unfiltered: the sub-pixels are coverage itself
      const LcdGlyph ours = render_glyph_lcd(font, font.glyph_index(ch), 16, o);
      o.engine = Engine::Truth;
      const LcdGlyph truth = render_glyph_lcd(font, font.glyph_index(ch), 16, o);
      int worst = 0;
      for (std::size_t i = 0; i < ours.subpixels.pixels().size(); ++i)
        worst = std::max(worst, std::abs(int(ours.subpixels.pixels()[i]) - int(truth.subpixels.pixels()[i])));
      CHECK(worst <= 1);
      // The ink: three sub-pixels to a pixel hold the glyph's area three times over (255 per full one).
      double ink = 0;
      for (std::uint8_t v : truth.subpixels.pixels()) ink += v / 255.0;
      const GlyphImage gray = render_glyph(font, font.glyph_index(ch), 16, GlyphOptions{Engine::Truth});
      double gray_ink = 0;
      for (std::uint8_t v : gray.image.pixels()) gray_ink += v / 255.0;
      CHECK(ink == doctest::Approx(3 * gray_ink).epsilon(0.002));
    }
}

TEST_CASE("the filters keep a flat field flat and spread a lone sub-pixel by their weights; RGB and BGR") {
  GrayImage sub(15, 1, 0);
  sub.at(7, 0) = 255;
  apply_lcd_filter(sub, LcdFilter::Default, false);
  // (w * 255) >> 8 for the weights 8 77 86 77 8.
  CHECK(sub.at(5, 0) == 7);
  CHECK(sub.at(6, 0) == 76);
  CHECK(sub.at(7, 0) == 85);
  CHECK(sub.at(8, 0) == 76);
  CHECK(sub.at(9, 0) == 7);
  CHECK(sub.at(4, 0) == 0);
  GrayImage flat(15, 3, 200);
  apply_lcd_filter(flat, LcdFilter::Light, true);
  CHECK(flat.at(5, 1) == (256 * 200) >> 8);  // light's weights sum to 256
  const RgbaImage rgb = pack_lcd(sub, false, false), bgr = pack_lcd(sub, false, true);
  CHECK(rgb.width() == 5);
  CHECK(rgb.at(2, 0) == Rgba{76, 85, 76, 255});
  CHECK(rgb.at(1, 0) == Rgba{0, 0, 7, 255});
  CHECK(bgr.at(1, 0) == Rgba{7, 0, 0, 255});
}

TEST_CASE("FreeType's LCD rendering on plain Latin letters: within its measured distance of the truth; ours within a level") {
  // Measured (compare --mode lcd --sizes 8,16,24 on these letters): FreeType 9-15 levels from the truth's
  // sub-pixels on DejaVu Sans, 18-28 on Cantarell (CFF: its flattening is coarser on cubics).
  for (const std::pair<const char*, int> font_bound : {std::pair{test::kDejaVu, 16}, std::pair{test::kCantarell, 30}}) {
    const char* file = font_bound.first;
    const int freetype_bound = font_bound.second;
    CAPTURE(file);
    Font font = Font::open(test::font_path(file));
    LcdCompareOptions o;
    o.sizes = {8, 16, 24};
    for (char32_t c = U'a'; c <= U'z'; ++c) o.glyphs.push_back(font.glyph_index(c));
    const LcdReport report = compare_lcd(font, o);
    REQUIRE(report.sizes.size() == 3);
    for (const LcdSizeSummary& s : report.sizes) {
      CHECK(s.glyphs == 26);
      CHECK(s.ours_truth.max_diff <= 1);
      CHECK(s.freetype_truth.max_diff <= freetype_bound);
      CHECK(s.freetype_truth.max_diff > 4);  // FreeType's own flattening, not ours
    }
  }
}

TEST_SUITE_END();
