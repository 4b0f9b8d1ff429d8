// Font opening errors, character and glyph lookup, and the conversion of FreeType outlines into ours.
#include <doctest/doctest.h>

#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "glyphscan/font/font.hpp"
#include "glyphscan/font/freetype.hpp"
#include "glyphscan/raster/error.hpp"
#include "glyphscan/raster/flatten.hpp"
#include "reference.hpp"
#include "test_support.hpp"

using namespace glyphscan;

TEST_SUITE_BEGIN("fast-font");
using glyphscan::test::font_path;

namespace {

std::string error_of(auto&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

using test::HandOutline;
using test::kConic;
using test::kCubic;
using test::kOn;

}  // namespace

TEST_CASE("fonts open from a path, from memory and from the built-in copy") {
  Font dejavu = Font::open(font_path(test::kDejaVu));
  CHECK(dejavu.num_glyphs() > 5000);
  CHECK(dejavu.glyph_index(U'g') != 0);
  CHECK(dejavu.glyph_name(dejavu.glyph_index(U'g')) == "g");
  Font builtin = Font::open_default();
  CHECK(builtin.num_glyphs() == dejavu.num_glyphs());
  Font cantarell = Font::open(font_path(test::kCantarell));
  CHECK(cantarell.glyph_index(U'a') != 0);
  CHECK(cantarell.metrics().units_per_em == 1000);
  Font copy = cantarell.clone();
  CHECK(copy.num_glyphs() == cantarell.num_glyphs());
}

TEST_CASE("bad font files give one-line errors naming the file") {
  test::TempDir tmp;
  CHECK(contains(error_of([&] { Font::open(tmp.path("missing.ttf")); }), "missing.ttf' does not exist"));
  CHECK(contains(error_of([&] { Font::open(tmp.dir().string()); }), "is a directory"));
  std::ofstream(tmp.path("empty.ttf")).flush();
  CHECK(contains(error_of([&] { Font::open(tmp.path("empty.ttf")); }), "empty.ttf' is empty"));
  std::ofstream(tmp.path("text.ttf")) << "this is not a font at all, just some words";
  CHECK(contains(error_of([&] { Font::open(tmp.path("text.ttf")); }), "text.ttf' is not a font"));
  CHECK(contains(error_of([&] { Font::open(font_path(test::kDejaVu), 3); }), "face index 3 is out of range (valid: 0..0)"));
  Font f = Font::open(font_path(test::kDejaVu));
  CHECK(contains(error_of([&] { f.check_glyph_index(99999); }), "glyph index 99999 is out of range"));
  CHECK(contains(error_of([&] { f.check_glyph_index(99999); }), "(valid: 0..6252)"));
  CHECK(contains(error_of([&] { f.set_pixel_size(0); }), "pixel size 0"));
  CHECK(contains(error_of([&] { f.set_pixel_size(-3); }), "out of range"));
  CHECK(contains(error_of([&] { f.set_pixel_size(1e9); }), "out of range"));
}

TEST_CASE("26.6 outlines become pixel-space segments placed at the origin, y down") {
  HandOutline h({{{0, 0, kOn}, {640, 0, kOn}, {640, 1280, kOn}}});
  Outline o;
  convert_outline(h.ft, Placement{40, 30, GlyphOrigin::from_pixels({10.5, 20.25})}, o);
  REQUIRE(o.contour_count() == 1);
  const auto c = o.contour(0);
  REQUIRE(c.size() == 3);  // two lines and the closing one FreeType emits
  CHECK(c[0].start() == Vec2{10.5, 20.25});
  CHECK(c[0].end() == Vec2{20.5, 20.25});
  CHECK(c[1].end() == Vec2{20.5, 0.25});  // 20 px up is y smaller
  CHECK(c[2].end() == Vec2{10.5, 20.25});
  CHECK(o.fill_rule == FillRule::NonZero);
  h.ft.flags = FT_OUTLINE_EVEN_ODD_FILL;
  convert_outline(h.ft, Placement{}, o);
  CHECK(o.fill_rule == FillRule::EvenOdd);
}

TEST_CASE("a contour that starts off-curve starts at its last on-curve point") {
  HandOutline h({{{0, 0, kConic}, {640, 0, kOn}, {640, 640, kOn}}});
  Outline o;
  convert_outline(h.ft, Placement{}, o);
  REQUIRE(o.contour_count() == 1);
  const auto c = o.contour(0);
  CHECK(c.front().start() == Vec2{10, -10});
  CHECK(c.front().kind == SegmentKind::Quad);
  CHECK(c.front().p[1] == Vec2{0, 0});
  CHECK(c.back().end() == Vec2{10, -10});
}

TEST_CASE("an all-off-curve quadratic contour gets implied on-curve midpoints") {
  HandOutline h({{{0, 0, kConic}, {640, 0, kConic}, {640, 640, kConic}, {0, 640, kConic}}});
  Outline o;
  convert_outline(h.ft, Placement{}, o);
  const auto c = o.contour(0);
  REQUIRE(c.size() == 4);
  for (const Segment& s : c) CHECK(s.kind == SegmentKind::Quad);
  CHECK(c[0].start() == Vec2{0, -5});  // midpoint of the last and first points
  CHECK(c[0].end() == Vec2{5, 0});
}

TEST_CASE("cubic points become cubic segments") {
  HandOutline h({{{0, 0, kOn}, {0, 640, kCubic}, {640, 640, kCubic}, {640, 0, kOn}}});
  Outline o;
  convert_outline(h.ft, Placement{}, o);
  const auto c = o.contour(0);
  REQUIRE(c.size() == 2);
  CHECK(c[0].kind == SegmentKind::Cubic);
  CHECK(c[0].p[1] == Vec2{0, -10});
  CHECK(c[1].kind == SegmentKind::Line);
}

TEST_CASE("a single-point contour keeps its place but encloses nothing") {
  HandOutline h({{{64, 64, kOn}}, {{0, 0, kOn}, {640, 0, kOn}, {640, 640, kOn}}});
  Outline o;
  convert_outline(h.ft, Placement{}, o);
  REQUIRE(o.contour_count() == 2);
  // FreeType closes it with one zero-length line.
  for (const Segment& s : o.contour(0)) CHECK(s.start() == s.end());
  CHECK(o.contour_start(0) == Vec2{1, -1});
  Polygons p;
  flatten(o, kDefaultTolerancePx, p);
  CHECK(p.count() == 1);
}

TEST_CASE("an empty glyph (space) is an empty outline, not an error") {
  Font f = Font::open(font_path(test::kDejaVu));
  f.set_pixel_size(32);
  FT_Outline& ft = f.load_outline(f.glyph_index(U' '));
  CHECK(ft.n_points == 0);
  Outline o;
  convert_outline(ft, Placement{}, o);
  CHECK(o.empty());
  CHECK(f.loaded_metrics().advance_px > 5);
  CHECK(f.loaded_metrics().bbox_px.empty());
}

TEST_CASE("hinted outlines differ from unhinted ones and land on the pixel grid more") {
  Font f = Font::open(font_path(test::kDejaVu));
  f.set_pixel_size(12);
  const unsigned g = f.glyph_index(U'H');
  const Rect unhinted = outline_box_px(f.load_outline(g, Hinting::None));
  const Rect hinted = outline_box_px(f.load_outline(g, Hinting::Normal));
  CHECK(hinted.y0 == std::floor(hinted.y0));  // cap height snapped to a whole pixel
  CHECK(unhinted.y0 != hinted.y0);
}

TEST_CASE("fonts without outlines are refused: bitmap-only (BDF) and colour-bitmap (CBDT)") {
  test::TempDir tmp;
  std::ofstream(tmp.path("tiny.bdf")) << "STARTFONT 2.1\nFONT -test-tiny-medium-r-normal--8-80-75-75-c-80-iso10646-1\n"
                                          "SIZE 8 75 75\nFONTBOUNDINGBOX 8 8 0 0\nSTARTPROPERTIES 2\nFONT_ASCENT 8\n"
                                          "FONT_DESCENT 0\nENDPROPERTIES\nCHARS 1\nSTARTCHAR A\nENCODING 65\n"
                                          "SWIDTH 1000 0\nDWIDTH 8 0\nBBX 8 8 0 0\nBITMAP\nFF\n81\n81\n81\n81\n81\n81\nFF\n"
                                          "ENDCHAR\nENDFONT\n";
  CHECK(contains(error_of([&] { Font::open(tmp.path("tiny.bdf")); }), "tiny.bdf' has no outlines (bitmap-only font)"));
  // From Debian's fonts-noto-color-emoji, which .ci/install-deps installs.
  CHECK(contains(error_of([&] { Font::open("/usr/share/fonts/truetype/noto/NotoColorEmoji.ttf"); }),
                 "has no outlines (colour-bitmap font)"));
}

TEST_CASE("convert_outline makes exactly FreeType's decomposition: every glyph of both fonts, several frames") {
  for (const char* file : {test::kDejaVu, test::kCantarell}) {
    Font font = Font::open(font_path(file));
    int glyphs = 0;
    for (double px : {7.0, 33.0}) {
      font.set_pixel_size(px);
      for (int g = 0; g < font.num_glyphs(); ++g) {
        FT_Outline& ft = font.load_outline(static_cast<unsigned>(g));
        // The glyph's own canvas, and one that puts it across the frame's axes (negative coordinates).
        Placement fitted = fit_canvas(ft, 1), across = fitted;
        across.origin.x64 -= 64 * fitted.width / 2 + 13;
        across.origin.y64 -= 64 * fitted.height / 2 + 29;
        for (const Placement& place : {fitted, across})
          if (reference::convert_like_freetype(ft, place) != reference::Agreement::Same)
            FAIL_CHECK(file << " glyph " << g << " at " << px << " px");
        ++glyphs;
      }
    }
    MESSAGE(std::string(file) << ": " << glyphs << " outlines, each in two frames");
  }
}

TEST_CASE("convert_outline agrees with FreeType on random tag soups, refusals included") {
  std::mt19937 rng(5);
  int refused = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    test::TagSoup soup(rng, false);
    const reference::Agreement agreement = reference::convert_like_freetype(soup.ft, soup.place);
    REQUIRE(agreement != reference::Agreement::Differ);
    if (agreement == reference::Agreement::BothRefuse) ++refused;
  }
  MESSAGE(refused << " of 20000 refused by both");
  CHECK(refused > 1000);
}

TEST_SUITE_END();
