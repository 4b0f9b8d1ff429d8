// Signed distance fields: exact values for squares and circles, the union's boundary where contours
// overlap, the twin by Clipper's union on glyphs, FreeType's byte mapping, and FreeType's own field.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "glyphscan/font/glyph.hpp"
#include "glyphscan/raster/distance.hpp"
#include "glyphscan/raster/error.hpp"
#include "reference.hpp"
#include "test_support.hpp"

using namespace glyphscan;

TEST_SUITE_BEGIN("fast-raster");

namespace {

Outline rectangle(double x0, double y0, double x1, double y1, bool reversed = false) {
  Outline o;
  o.move_to({x0, y0});
  if (reversed) {
    o.line_to({x0, y1});
    o.line_to({x1, y1});
    o.line_to({x1, y0});
  } else {
    o.line_to({x1, y0});
    o.line_to({x1, y1});
    o.line_to({x0, y1});
  }
  o.line_to({x0, y0});
  return o;
}

void append(Outline& to, const Outline& from) {
  for (std::size_t c = 0; c < from.contour_count(); ++c) {
    const auto segments = from.contour(c);
    to.move_to(segments.front().start());
    for (const Segment& s : segments) to.line_to(s.end());
  }
}

// The exact signed distance of a point to an axis-aligned rectangle: inside, to its nearest side.
double rectangle_distance(Vec2 p, double x0, double y0, double x1, double y1) {
  const double dx = std::max({x0 - p.x, 0.0, p.x - x1}), dy = std::max({y0 - p.y, 0.0, p.y - y1});
  if (dx > 0 || dy > 0) return -std::hypot(dx, dy);
  return std::min({p.x - x0, x1 - p.x, p.y - y0, y1 - p.y});
}

}  // namespace

TEST_CASE("the distance field of a rectangle is the analytic one, clamped to the spread") {
  const double spread = 6;
  const DistanceField f = signed_distance(rectangle(5.25, 4.5, 27.75, 19.125), 33, 24, spread);
  REQUIRE(f.width == 33);
  for (int y = 0; y < f.height; ++y)
    for (int x = 0; x < f.width; ++x) {
      const double exact = std::clamp(rectangle_distance({x + 0.5, y + 0.5}, 5.25, 4.5, 27.75, 19.125), -spread, spread);
      CHECK(std::abs(f.at(x, y) - exact) <= 1e-6);
    }
}

TEST_CASE("a circle's field is its radius less the distance from the centre, to the curves' own deviation") {
  // Four cubics with the usual handle length k r deviate from the circle by at most 2.7e-4 r.
  const double r = 9, cx = 12.3, cy = 11.7, k = 0.5522847498307936;
  Outline o;
  o.move_to({cx + r, cy});
  o.cubic_to({cx + r, cy + k * r}, {cx + k * r, cy + r}, {cx, cy + r});
  o.cubic_to({cx - k * r, cy + r}, {cx - r, cy + k * r}, {cx - r, cy});
  o.cubic_to({cx - r, cy - k * r}, {cx - k * r, cy - r}, {cx, cy - r});
  o.cubic_to({cx + k * r, cy - r}, {cx + r, cy - k * r}, {cx + r, cy});
  const DistanceField f = signed_distance(o, 25, 24, 8);
  double worst = 0;
  for (int y = 0; y < f.height; ++y)
    for (int x = 0; x < f.width; ++x) {
      const double exact = std::clamp(r - std::hypot(x + 0.5 - cx, y + 0.5 - cy), -8.0, 8.0);
      worst = std::max(worst, std::abs(f.at(x, y) - exact));
    }
  CHECK(worst <= 2.8e-4 * r);
}

TEST_CASE("where contours overlap, the field is the union's: edges inside the region do not count") {
  // Two rectangles overlapping in x (both one way round) are one rectangle; a third, reversed inside the
  // union, is a hole under the non-zero rule only where it leaves winding 0.
  Outline two = rectangle(4, 4, 20, 16);
  append(two, rectangle(12, 4, 28, 16));
  const DistanceField merged = signed_distance(two, 32, 20, 8);
  const DistanceField one = signed_distance(rectangle(4, 4, 28, 16), 32, 20, 8);
  CHECK(merged.distances == one.distances);
  // The same shape drawn as a square with a hole whose edges coincide with a second square's edges
  // (opposite directions): the shared edges are interior.
  Outline ring = rectangle(2, 2, 22, 22);
  append(ring, rectangle(8, 8, 16, 16, true));
  append(ring, rectangle(8, 8, 16, 16));  // the hole filled again: the whole square
  const DistanceField filled = signed_distance(ring, 24, 24, 8);
  CHECK(filled.distances == signed_distance(rectangle(2, 2, 22, 22), 24, 24, 8).distances);
  // A square inside another, both one way round: under non-zero the inner one's edges lie inside the
  // region (winding 1 and 2 on their sides), under even-odd they bound a hole.
  Outline nested = rectangle(2, 2, 22, 22);
  append(nested, rectangle(8, 8, 16, 16));
  CHECK(signed_distance(nested, 24, 24, 8).distances == filled.distances);
  nested.fill_rule = FillRule::EvenOdd;
  const DistanceField even = signed_distance(nested, 24, 24, 8);
  CHECK(even.at(12, 12) == -3.5f);  // the hole's centre pixel (12.5, 12.5): 3.5 px from its nearest side
  CHECK(even.at(6, 12) == 1.5f);    // between the squares: 1.5 px from the inner one
}

TEST_CASE("the field equals its twin by Clipper's union on glyphs, overlapping ones included") {
  Font dejavu = Font::open(test::font_path(test::kDejaVu));
  Font cantarell = Font::open(test::font_path(test::kCantarell));
  Font inter = Font::open("/usr/share/fonts/truetype/inter-vf/Inter.var.ttf");
  struct Case {
    Font* font;
    char32_t ch;
  };
  int glyphs = 0;
  for (const Case& c : {Case{&dejavu, U'g'}, Case{&dejavu, U'@'}, Case{&cantarell, U'S'}, Case{&cantarell, U'&'}, Case{&inter, U'A'},
                        Case{&inter, U'\u0283'}, Case{&inter, U'}'}, Case{&inter, U'\u00e6'}})
    for (double px : {9.0, 24.0}) {
      CAPTURE(static_cast<unsigned>(c.ch));
      CAPTURE(px);
      Font& font = *c.font;
      font.set_pixel_size(px);
      FT_Outline& ft = font.load_outline(font.glyph_index(c.ch));
      const Placement place = fit_canvas(outline_box_px(ft), 4);
      Outline outline;
      convert_outline(ft, place, outline);
      const DistanceField f = signed_distance(outline, place.width, place.height, 4);
      const std::vector<float> twin = reference::signed_distance(outline, place.width, place.height, 4);
      double worst = 0;
      for (std::size_t i = 0; i < twin.size(); ++i) worst = std::max(worst, std::abs(double(f.distances[i]) - twin[i]));
      CHECK(worst <= 2e-4);
      ++glyphs;
    }
  CHECK(glyphs == 16);
}

TEST_CASE("random overlapping contours of lines, quadratics and cubics: the field equals its twin, both rules") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> coord(2, 22), wobble(-4, 4);
  int cases = 0;
  for (int trial = 0; trial < 60; ++trial) {
    Outline o;
    o.fill_rule = trial % 2 ? FillRule::EvenOdd : FillRule::NonZero;
    const int contours = 1 + static_cast<int>(rng() % 3);
    for (int c = 0; c < contours; ++c) {
      const int sides = 3 + static_cast<int>(rng() % 3);
      Vec2 first{coord(rng), coord(rng)}, at = first;
      o.move_to(first);
      for (int s = 0; s < sides; ++s) {
        const Vec2 to = s + 1 == sides ? first : Vec2{coord(rng), coord(rng)};
        const Vec2 mid = 0.5 * (at + to);
        switch (rng() % 3) {
          case 0: o.line_to(to); break;
          case 1: o.quad_to({mid.x + wobble(rng), mid.y + wobble(rng)}, to); break;
          default: o.cubic_to({mid.x + wobble(rng), mid.y + wobble(rng)}, {mid.x + wobble(rng), mid.y + wobble(rng)}, to); break;
        }
        at = to;
      }
    }
    CAPTURE(trial);
    const DistanceField f = signed_distance(o, 24, 24, 5);
    const std::vector<float> twin = reference::signed_distance(o, 24, 24, 5);
    double worst = 0;
    std::size_t at = 0;
    for (std::size_t i = 0; i < twin.size(); ++i)
      if (std::abs(double(f.distances[i]) - twin[i]) > worst) {
        worst = std::abs(double(f.distances[i]) - twin[i]);
        at = i;
      }
    CAPTURE(at % 24);
    CAPTURE(at / 24);
    // The twin's chords move a crossing of two curves by their 1e-4 px over the sine of the angle between
    // them, and the field near a corner of the region moves with it (4e-4 px seen at shallow crossings):
    // the bound is the field's own target, 1e-3 px.
    CHECK(worst <= 1e-3);
    ++cases;
  }
  CHECK(cases == 60);
}

TEST_CASE("the byte mapping is FreeType's, and each byte's middle is within a step of its distances") {
  CHECK(sdf_byte(0, 8) == 128);
  CHECK(sdf_byte(8, 8) == 255);   // clamped: 128 + 127
  CHECK(sdf_byte(-8, 8) == 0);    // 128 - 128
  CHECK(sdf_byte(0.0624, 8) == 128);
  CHECK(sdf_byte(0.0626, 8) == 129);
  CHECK(sdf_byte(-0.0626, 8) == 127);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> d(-8, 8);
  for (int i = 0; i < 10000; ++i) {
    const double v = d(rng);
    const std::uint8_t b = sdf_byte(v, 8);
    CHECK(std::abs(sdf_distance(b, 8) - v) <= (b == 128 ? 8.0 / 128 : 8.0 / 256) + 1e-12);
  }
}

TEST_CASE("FreeType's sdf renderer: on our grid, within 0.11 px of the exact field on plain glyphs") {
  Font font = Font::open(test::font_path(test::kDejaVu));
  for (char32_t ch : {U'g', U'S', U'@'}) {
    CAPTURE(static_cast<unsigned>(ch));
    const GlyphField ours = render_glyph_sdf(font, font.glyph_index(ch), 32, 8);
    const GlyphField ft = render_glyph_sdf(font, font.glyph_index(ch), 32, 8, Engine::FreeType);
    REQUIRE(ours.field.width == ft.field.width);
    REQUIRE(ours.field.height == ft.field.height);
    CHECK(ours.origin.x == ft.origin.x);
    double worst = 0;
    for (std::size_t i = 0; i < ours.field.distances.size(); ++i)
      if (std::abs(ours.field.distances[i]) < 7.5) worst = std::max(worst, double(std::abs(ours.field.distances[i] - ft.field.distances[i])));
    CHECK(worst < 0.11);
    CHECK(worst > 0.03);  // not the same field: FreeType's is its own
  }
  CHECK_THROWS_AS(render_glyph_sdf(font, 5, 32, 7.5, Engine::FreeType), Error);  // FreeType's spread is whole pixels
  CHECK_THROWS_AS(render_glyph_sdf(font, 5, 32, 8, Engine::Truth), Error);
  CHECK_THROWS_AS(render_glyph_sdf(font, 5, 32, 1, Engine::Ours), Error);
}

TEST_SUITE_END();
