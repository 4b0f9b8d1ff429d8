// The whole pipeline against FreeType's rasterizer: every glyph of both bundled fonts, same outline, same
// grid. Differences on curves come from FreeType's coarse flattening (conics to 1/16 px, cubics to about
// 1/6 px), not from our filler; on straight edges the two agree within a level or so.
#include <algorithm>
#include <vector>
#include <doctest/doctest.h>

#include "glyphscan/font/font.hpp"
#include "glyphscan/font/freetype.hpp"
#include "glyphscan/font/glyph.hpp"
#include "glyphscan/raster/error.hpp"
#include "glyphscan/raster/flatten.hpp"
#include "glyphscan/raster/raster.hpp"
#include "glyphscan/tools/compare.hpp"
#include "test_support.hpp"

using namespace glyphscan;

TEST_SUITE_BEGIN("fast-pipeline");

namespace {

struct FontAgreement {
  int max_diff = 0;
  double mean_diff = 0;  // over inked pixels of all glyphs
  int glyphs = 0;
};

FontAgreement agreement(Font& font, double px, Hinting hinting = Hinting::None, Flattening flattening = {}) {
  font.set_pixel_size(px);
  Outline outline;
  Renderer renderer;
  GrayImage ours, theirs;
  FontAgreement a;
  double sum = 0;
  std::int64_t inked = 0;
  for (int g = 0; g < font.num_glyphs(); ++g) {
    FT_Outline& ft = font.load_outline(static_cast<unsigned>(g), hinting);
    if (ft.n_points == 0) continue;
    // A fractional origin exercises the sub-pixel placement both engines must share.
    Placement place = fit_canvas(ft, 2);
    place.origin.x64 += 21;
    place.origin.y64 += 13;
    ours.reset(place.width, place.height);
    theirs.reset(place.width, place.height);
    convert_outline(ft, place, outline);
    // FreeType accumulates overlapping contours (counts them twice and clamps); so does our filler when
    // told there are none, which makes this a test of conversion, placement, flattening and filling alike
    // on every glyph. Where contours do overlap our default is the exact area instead (test_compare.cpp).
    outline.overlap = Overlap::None;
    renderer.render(outline, flattening, ours);
    freetype_render(font.library(), ft, place.origin, std::nullopt, theirs);
    const DiffStats s = diff_stats(ours, theirs);
    a.max_diff = std::max(a.max_diff, s.max_diff);
    sum += s.mean_diff * s.inked;
    inked += s.inked;
    ++a.glyphs;
  }
  a.mean_diff = inked ? sum / inked : 0;
  return a;
}

}  // namespace

// Thresholds: what we achieve (FreeType 2.12.1), plus one level of max and 0.02 of mean. Our coverage is
// within a level of the exact area (test_compare.cpp), so these figures are FreeType's own flattening error.
struct Limit {
  double px;
  int max_diff;
  double mean_diff;
};

void check_font(const char* file, std::initializer_list<Limit> limits) {
  Font font = Font::open(test::font_path(file));
  for (const Limit& l : limits) {
    const FontAgreement a = agreement(font, l.px);
    MESSAGE(std::string(file) << " " << l.px << " px: " << a.glyphs << " glyphs, max " << a.max_diff << ", mean " << a.mean_diff);
    CHECK(a.max_diff <= l.max_diff);
    CHECK(a.mean_diff <= l.mean_diff);
  }
}

TEST_CASE("every glyph of DejaVu Sans (quadratic) agrees with FreeType at 8, 16, 32, 64 px") {
  check_font(test::kDejaVu, {{8, 27, 2.02}, {16, 23, 1.91}, {32, 30, 1.37}, {64, 29, 0.81}});
}

TEST_CASE("every glyph of Cantarell (cubic) agrees with FreeType at 8, 16, 32, 64 px") {
  check_font(test::kCantarell, {{8, 70, 4.64}, {16, 42, 4.65}, {32, 48, 3.49}, {64, 53, 1.98}});
}

TEST_CASE("straight edges agree within one level") {
  Font font = Font::open(test::font_path(test::kDejaVu));
  Outline outline;
  Renderer renderer;
  for (double px : {8.0, 13.0, 32.0}) {
    font.set_pixel_size(px);
    for (char32_t c : {U'H', U'T', U'l', U'E', U'L', U'I', U'-'}) {
      FT_Outline& ft = font.load_outline(font.glyph_index(c));
      Placement place = fit_canvas(ft, 2);
      place.origin.x64 += 37;
      place.origin.y64 += 5;
      GrayImage ours(place.width, place.height), theirs(place.width, place.height);
      convert_outline(ft, place, outline);
      renderer.render(outline, kDefaultTolerancePx, ours);
      freetype_render(font.library(), ft, place.origin, std::nullopt, theirs);
      CHECK(diff_stats(ours, theirs).max_diff <= 1);
    }
  }
}

TEST_CASE("hinted outlines reach both engines alike") {
  Font font = Font::open(test::font_path(test::kDejaVu));
  const FontAgreement a = agreement(font, 12, Hinting::Normal);
  MESSAGE("DejaVu Sans hinted 12 px: max " << a.max_diff << ", mean " << a.mean_diff);
  CHECK(a.max_diff <= 34);
}

TEST_CASE("FreeType-matching flattening reproduces FreeType within 2 levels on every pixel") {
  for (const char* file : {test::kDejaVu, test::kCantarell}) {
    Font font = Font::open(test::font_path(file));
    for (double px : {8.0, 16.0, 32.0, 64.0, 128.0}) {
      const FontAgreement a = agreement(font, px, Hinting::None, Flattening{FlattenMode::FreeType});
      MESSAGE(std::string(file) << " " << px << " px, --flatten freetype: max " << a.max_diff);
      CHECK(a.max_diff <= 2);
    }
  }
}

TEST_CASE("the renderer writes every pixel: a dirty canvas gives what a cleared one gives") {
  Font font = Font::open(test::font_path(test::kDejaVu));
  font.set_pixel_size(24);
  Outline outline;
  Renderer renderer;
  for (char32_t c : {U'g', U'.', U' ', U'W'}) {
    FT_Outline& ft = font.load_outline(font.glyph_index(c));
    Placement place = fit_canvas(ft, 3);
    convert_outline(ft, place, outline);
    GrayImage clean(place.width, place.height), dirty(place.width, place.height, 77);
    renderer.render(outline, Flattening{}, clean);
    renderer.render(outline, Flattening{}, dirty);
    CHECK(std::equal(clean.pixels().begin(), clean.pixels().end(), dirty.pixels().begin()));
    CHECK(clean.at(0, 0) == 0);
  }
}

TEST_CASE("render_glyphs (one set of scratch for a whole font) gives what render_glyph gives glyph by glyph") {
  for (const char* file : {test::kDejaVu, test::kCantarell}) {
    Font font = Font::open(test::font_path(file));
    std::vector<unsigned> glyphs;
    for (int g = 0; g < font.num_glyphs(); g += 7) glyphs.push_back(static_cast<unsigned>(g));
    for (Engine engine : {Engine::Ours, Engine::Truth, Engine::FreeType}) {
      GlyphOptions options;
      options.engine = engine;
      for (double px : {8.0, 33.5}) {
        const std::vector<GlyphImage> batch = render_glyphs(font, glyphs, px, options);
        REQUIRE(batch.size() == glyphs.size());
        int differ = 0;
        for (std::size_t i = 0; i < glyphs.size(); ++i) {
          const GlyphImage one = render_glyph(font, glyphs[i], px, options);
          const bool same = one.image.width() == batch[i].image.width() && one.image.height() == batch[i].image.height() &&
                            std::equal(one.image.pixels().begin(), one.image.pixels().end(), batch[i].image.pixels().begin()) &&
                            one.origin == batch[i].origin && one.ink_box.x0 == batch[i].ink_box.x0 && one.ink_box.y1 == batch[i].ink_box.y1;
          differ += !same;
        }
        CHECK(differ == 0);
      }
    }
  }
  Font font = Font::open(test::font_path(test::kDejaVu));
  const std::vector<unsigned> with_a_bad_index = {36, 99999, 37};
  CHECK_THROWS_AS(render_glyphs(font, with_a_bad_index, 16), Error);
}

TEST_SUITE_END();
