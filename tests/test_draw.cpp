// The drawing layer: the stroker's geometry, dots, dashes, and the two back ends (PNG and SVG).
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "glyphscan/font/draw.hpp"
#include "glyphscan/raster/error.hpp"
#include "glyphscan/raster/raster.hpp"
#include "glyphscan/raster/utf8.hpp"
#include "reference.hpp"

using namespace glyphscan;

TEST_SUITE_BEGIN("fast-draw");

namespace {

double ink(const GrayImage& g) {
  double s = 0;
  for (auto v : g.pixels()) s += v;
  return s / 255;
}

// Area of the union of a stroke's capsules, by filling each and keeping the max per pixel.
double stroke_area(const Polygons& p, int w, int h) {
  GrayImage uni(w, h), one(w, h);
  Rasterizer r;
  for (std::size_t i = 0; i < p.count(); ++i) {
    Polygons single;
    single.points.assign(p.polygon(i).begin(), p.polygon(i).end());
    single.ends.push_back(static_cast<std::uint32_t>(single.points.size()));
    one.fill(0);
    r.fill(single, FillRule::NonZero, one);
    for (std::size_t k = 0; k < one.pixels().size(); ++k) uni.pixels()[k] = std::max(uni.pixels()[k], one.pixels()[k]);
  }
  return ink(uni);
}

}  // namespace

TEST_CASE("a stroked segment covers its rectangle and two round caps") {
  const Polygons p = stroke_polyline({{10, 10}, {50, 10}}, 4, false);
  REQUIRE(p.count() == 1);
  CHECK(std::fabs(reference::signed_area(std::vector<Vec2>(p.polygon(0).begin(), p.polygon(0).end()))) ==
        doctest::Approx(40 * 4 + std::numbers::pi * 4).epsilon(2e-3));
  CHECK(stroke_area(p, 64, 24) == doctest::Approx(40 * 4 + std::numbers::pi * 4).epsilon(5e-3));
}

TEST_CASE("a right-angle polyline has a round join, not a doubled corner") {
  const Polygons p = stroke_polyline({{10, 10}, {40, 10}, {40, 40}}, 6, false);
  CHECK(p.count() == 2);
  // Two capsules of 30 x 6 + pi 9 each; they share the join's disc and the 3 x 3 corner square outside it:
  // union = 2 (180 + 9 pi) - (9 pi + 9 - 9 pi / 4).
  const double expected = 2 * (180 + 9 * std::numbers::pi) - (9 * std::numbers::pi + 9 - 9 * std::numbers::pi / 4);
  CHECK(stroke_area(p, 56, 56) == doctest::Approx(expected).epsilon(1e-2));
}

TEST_CASE("circle polygons stay within the drawing tolerance of the circle") {
  for (double r : {0.5, 3.0, 40.0, 500.0}) {
    const auto poly = circle_polygon({0, 0}, r);
    const double area = std::fabs(reference::signed_area(poly));
    CHECK(area <= std::numbers::pi * r * r);
    CHECK(area >= std::numbers::pi * (r - kDrawTolerancePx) * (r - kDrawTolerancePx) - 1e-9);
  }
}

TEST_CASE("dashes alternate on and off along the path") {
  const auto dashes = dash_polyline({{0, 0}, {10, 0}, {10, 10}}, 3, 1);
  REQUIRE(dashes.size() == 5);  // arc lengths 0-3, 4-7, 8-11 (around the corner), 12-15, 16-19
  CHECK(distance(dashes[0].front(), Vec2{0, 0}) < 1e-12);
  CHECK(distance(dashes[0].back(), Vec2{3, 0}) < 1e-12);
  CHECK(dashes[2].size() == 3);  // this one turns the corner
  CHECK(distance(dashes[2][1], Vec2{10, 0}) < 1e-12);
  CHECK(distance(dashes[4].back(), Vec2{10, 9}) < 1e-12);
}

TEST_CASE("a scene renders to PNG with our filler and writes matching SVG") {
  Scene s(60, 40, {255, 255, 255, 255});
  s.stroke({{5, 20}, {55, 20}}, 4, {255, 0, 0, 255});
  s.dot({30, 10}, 5, {0, 0, 255, 255});
  Outline square;
  square.move_to({40, 25});
  square.line_to({50, 25});
  square.line_to({50, 35});
  square.line_to({40, 35});
  s.fill(square, {0, 128, 0, 255});
  s.label({2, 38}, "Hi", 10, {0, 0, 0, 255});
  const RgbaImage img = s.render();
  CHECK(img.at(30, 20) == Rgba{255, 0, 0, 255});
  CHECK(img.at(30, 10) == Rgba{0, 0, 255, 255});
  CHECK(img.at(45, 30) == Rgba{0, 128, 0, 255});
  CHECK(img.at(20, 5) == Rgba{255, 255, 255, 255});
  int dark = 0;  // the label's glyphs
  for (int y = 28; y < 40; ++y)
    for (int x = 0; x < 16; ++x) dark += img.at(x, y).r < 128;
  CHECK(dark > 5);
  const std::string svg = s.svg();
  for (const char* part : {"<svg", "<polyline", "<circle", "<path", "<text", "Hi</text>", "</svg>"})
    CHECK(svg.find(part) != std::string::npos);
}

TEST_CASE("labels from hostile bytes make well-formed SVG: invalid UTF-8 and control characters become U+FFFD (#33)") {
  Scene s(60, 40, {255, 255, 255, 255});
  // (The literal is split where a hex escape would swallow the letter after it.)
  const char hostile[] = "a\x1b[2Jb\xff\xc0\x80" "c\x01<&>\xef\xbf\xbe";
  s.label({2, 38}, std::string(hostile, sizeof hostile - 1), 10, {0, 0, 0, 255});
  const std::string svg = s.svg();
  const std::size_t at = svg.find("a\xef\xbf\xbd[2Jb");  // ESC replaced
  REQUIRE(at != std::string::npos);
  for (unsigned char c : svg) CHECK((c >= 0x20 || c == '\n' || c == '\t' || c == '\r'));
  CHECK(svg.find("&lt;&amp;&gt;") != std::string::npos);
  CHECK(decode_utf8(svg).invalid_count == 0);
}

TEST_CASE("an SVG past its size budget is refused as it grows, not after (#33)") {
  Scene s(60, 40, {255, 255, 255, 255});
  for (int i = 0; i < 200; ++i) s.label({2, 38}, "Budget", 10, {0, 0, 0, 255});
  CHECK(s.svg().size() > 4096);
  CHECK_THROWS_WITH_AS(s.svg(4096), doctest::Contains("would be larger than"), Error);
}

TEST_SUITE_END();
