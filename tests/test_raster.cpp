// The scanline filler: exact analytic values, fill rules, clipping, banding, and a randomized differential
// test against the brute-force reference.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "raster/resolve.hpp"
#include "glyphscan/font/glyph.hpp"
#include "glyphscan/raster/error.hpp"
#include "glyphscan/raster/overlap.hpp"
#include "glyphscan/raster/raster.hpp"
#include "reference.hpp"
#include "test_support.hpp"

using namespace glyphscan;

TEST_SUITE_BEGIN("fast-raster");
using namespace glyphscan::test;  // the filler tests' helpers: box, polygons, filled, ink, level

namespace {


}  // namespace

TEST_CASE("a half-covered pixel is 128") {
  const GrayImage img = filled(polygons({box(0, 0, 0.5, 1)}), FillRule::NonZero, 2, 1);
  CHECK(img.at(0, 0) == 128);
  CHECK(img.at(1, 0) == 0);
  const GrayImage diag = filled(polygons({{{0, 0}, {1, 0}, {0, 1}}}), FillRule::NonZero, 1, 1);
  CHECK(diag.at(0, 0) == 128);
}

TEST_CASE("a unit square at fractional offsets splits its area exactly over four pixels") {
  // Dyadic offsets keep the expected areas exact in floating point, rounding ties included.
  for (double fx : {0.0, 0.125, 0.25, 0.5, 0.75, 0.875}) {
    for (double fy : {0.0, 0.25, 0.375, 0.625, 0.9375}) {
      const GrayImage img = filled(polygons({box(1 + fx, 1 + fy, 2 + fx, 2 + fy)}), FillRule::NonZero, 4, 4);
      CHECK(img.at(1, 1) == level((1 - fx) * (1 - fy)));
      CHECK(img.at(2, 1) == level(fx * (1 - fy)));
      CHECK(img.at(1, 2) == level((1 - fx) * fy));
      CHECK(img.at(2, 2) == level(fx * fy));
      CHECK(img.at(0, 0) == 0);
      CHECK(img.at(3, 3) == 0);
    }
  }
}

TEST_CASE("a triangle's summed coverage equals its area") {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0, 40);
  for (int i = 0; i < 200; ++i) {
    const std::vector<Vec2> tri = {{u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)}};
    const GrayImage img = filled(polygons({tri}), FillRule::NonZero, 40, 40);
    const double area = std::fabs(reference::signed_area(tri));
    // Each pixel rounds to the nearest level: at most half a level per touched pixel.
    const double touched = 2 * 3 * 40 + area;
    CHECK(std::fabs(ink(img) - area) <= touched * 0.5 / 255);
  }
}

TEST_CASE("a circle's coverage is within 1e-3 of pi r^2") {
  for (double r : {5.0, 12.5, 40.0}) {
    std::vector<Vec2> circle;
    const int n = 4096;
    for (int i = 0; i < n; ++i) {
      const double a = 2 * std::numbers::pi * i / n;
      circle.push_back({50.3 + r * std::cos(a), 50.7 + r * std::sin(a)});
    }
    Polygons p = polygons({circle});
    GrayImage img(101, 102);
    Rasterizer raster;
    raster.fill(p, FillRule::NonZero, img);
    const double exact = std::numbers::pi * r * r;
    CHECK(std::fabs(ink(img) - exact) / exact < 1e-3);
  }
}

TEST_CASE("fill rules: donut, overlapping squares, bow-tie") {
  // Pixel-aligned shapes: every pixel is fully in or out, so areas are exact.
  SUBCASE("donut with opposite inner contour: a hole under both rules") {
    const Polygons p = polygons({box(0, 0, 10, 10), box(3, 3, 7, 7, true)});
    CHECK(ink(filled(p, FillRule::NonZero, 12, 12)) == 84);
    CHECK(ink(filled(p, FillRule::EvenOdd, 12, 12)) == 84);
  }
  SUBCASE("donut with same-direction inner contour: a hole only under even-odd") {
    const Polygons p = polygons({box(0, 0, 10, 10), box(3, 3, 7, 7)});
    CHECK(ink(filled(p, FillRule::NonZero, 12, 12)) == 100);
    CHECK(ink(filled(p, FillRule::EvenOdd, 12, 12)) == 84);
  }
  SUBCASE("two overlapping squares") {
    const Polygons same = polygons({box(0, 0, 6, 6), box(3, 3, 9, 9)});
    CHECK(ink(filled(same, FillRule::NonZero, 10, 10)) == 63);
    CHECK(ink(filled(same, FillRule::EvenOdd, 10, 10)) == 54);
    const Polygons opposite = polygons({box(0, 0, 6, 6), box(3, 3, 9, 9, true)});
    CHECK(ink(filled(opposite, FillRule::NonZero, 10, 10)) == 54);
  }
  SUBCASE("bow-tie: two triangles of opposite winding") {
    // The crossing is at a pixel corner, so no pixel holds both windings; the 20 pixels on the diagonals
    // are half covered (128, half a level over 127.5 each).
    const Polygons p = polygons({{{0, 0}, {10, 10}, {10, 0}, {0, 10}}});
    for (FillRule rule : {FillRule::NonZero, FillRule::EvenOdd}) {
      const GrayImage img = filled(p, rule, 10, 10);
      CHECK(std::fabs(ink(img) - 50) <= 20 * 0.5 / 255 + 1e-9);
      CHECK(img.at(4, 4) == 128);
      CHECK(img.at(5, 4) == 128);
      CHECK(img.at(2, 5) == 255);
      CHECK(img.at(5, 2) == 0);
    }
  }
}

TEST_CASE("geometry off the canvas is clipped without losing winding") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-30, 50);
  for (int i = 0; i < 100; ++i) {
    std::vector<Vec2> poly;
    for (int k = 0; k < 7; ++k) poly.push_back({u(rng), u(rng)});
    const Polygons p = polygons({poly});
    Polygons shifted = p;
    for (Vec2& v : shifted.points) v += Vec2{40, 40};
    for (FillRule rule : {FillRule::NonZero, FillRule::EvenOdd}) {
      const GrayImage small = filled(p, rule, 20, 20);
      const GrayImage big = filled(shifted, rule, 120, 120);  // everything on canvas
      for (int y = 0; y < 20; ++y)
        for (int x = 0; x < 20; ++x) REQUIRE(small.at(x, y) == big.at(x + 40, y + 40));
    }
  }
}

TEST_CASE("nothing is written outside the polygons' box or the canvas") {
  GrayImage img(20, 20, 77);
  Rasterizer r;
  r.fill(polygons({box(5.5, 6.5, 9.25, 8)}), FillRule::NonZero, img);
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 20; ++x)
      if (x < 5 || x > 9 || y < 6 || y > 7) CHECK(img.at(x, y) == 77);
  for (const auto& off_canvas : {box(-50, -50, -1, 5), box(11, 0, 30, 30), box(0, 20, 10, 40), box(2, -9, 5, -0.5)}) {
    GrayImage untouched(10, 10, 9);
    r.fill(polygons({off_canvas}), FillRule::NonZero, untouched);
    for (auto v : untouched.pixels()) CHECK(v == 9);
  }
}

namespace {

// Random polygon sets on a w x h canvas, vertices in [-margin, w + margin] x [-margin, h + margin], of the
// kinds where accumulation and the exact area part: random polygons (self-intersecting in general), boxes
// on a half-pixel grid (so that edges coincide and vertices are shared), triangles sharing a vertex with
// the polygon before, slivers 0.01 px wide at any angle, each in either direction; 1 to 4 of them, so that
// overlaps are two- and three-fold.
Polygons random_overlaps(std::mt19937& rng, int w, int h, double margin) {
  std::uniform_real_distribution<double> ux(-margin, w + margin), uy(-margin, h + margin), turn(0, 2 * std::numbers::pi);
  std::uniform_int_distribution<int> count(1, 4), kind(0, 3), nvert(3, 12), coin(0, 1);
  auto grid = [](double v) { return std::round(v * 2) / 2; };
  Polygons p;
  const int n = count(rng);
  for (int i = 0; i < n; ++i) {
    std::vector<Vec2> poly;
    switch (kind(rng)) {
      case 0:
        for (int k = nvert(rng); k > 0; --k) poly.push_back({ux(rng), uy(rng)});
        break;
      case 1: {
        const double x0 = grid(ux(rng)), y0 = grid(uy(rng)), x1 = grid(ux(rng)), y1 = grid(uy(rng));
        poly = box(std::min(x0, x1), std::min(y0, y1), std::max(x0, x1) + 0.5, std::max(y0, y1) + 0.5);
        break;
      }
      case 2: {
        const Vec2 shared = p.points.empty() ? Vec2{ux(rng), uy(rng)} : p.points[std::uniform_int_distribution<std::size_t>(0, p.points.size() - 1)(rng)];
        poly = {shared, {ux(rng), uy(rng)}, {ux(rng), uy(rng)}};
        break;
      }
      default: {
        const Vec2 a{ux(rng), uy(rng)}, b{ux(rng), uy(rng)};
        const double t = turn(rng);
        const Vec2 off{0.01 * std::cos(t), 0.01 * std::sin(t)};
        poly = {a, b, b + off, a + off};
      }
    }
    if (coin(rng)) std::reverse(poly.begin(), poly.end());
    p.points.insert(p.points.end(), poly.begin(), poly.end());
    p.ends.push_back(static_cast<std::uint32_t>(p.points.size()));
  }
  return p;
}

// The largest difference in levels, over `trials` random sets and both fill rules, between the filler
// (told `overlap`) and the reference: the exact area of the filled region (Clipper's union) by default,
// or, with Overlap::None (accumulation only), the brute-force integral of the winding number. Told
// BetweenContours (a promise that no contour crosses itself), sets that break the promise are skipped.
int worst_difference_from_reference(int w, int h, double margin, int trials, unsigned seed, Overlap overlap = Overlap::Unknown) {
  std::mt19937 rng(seed);
  Rasterizer raster;
  int worst = 0;
  for (int trial = 0; trial < trials; ++trial) {
    const Polygons p = random_overlaps(rng, w, h, margin);
    if (overlap == Overlap::BetweenContours && classify_overlap(p) == Overlap::Present) continue;
    for (FillRule rule : {FillRule::NonZero, FillRule::EvenOdd}) {
      GrayImage img(w, h);
      raster.fill(p, rule, img, overlap);
      const Polygons region = overlap == Overlap::None ? p : reference::filled_region(p, rule);
      const FillRule region_rule = overlap == Overlap::None ? rule : FillRule::NonZero;
      worst = std::max(worst, reference::worst_level_difference(img, region, region_rule));
    }
  }
  return worst;
}

}  // namespace

TEST_CASE("differential: the filler is the exact area of the filled region (Clipper's union) within one level") {
  for (Overlap overlap : {Overlap::Unknown, Overlap::BetweenContours, Overlap::Present}) {
    const int worst = worst_difference_from_reference(24, 20, 4, 600, 2024, overlap);
    MESSAGE("worst difference from the union: " << worst << " levels");
    CHECK(worst <= 1);
  }
}

TEST_CASE("differential: accumulation alone (Overlap::None) matches the brute-force winding integral within one level") {
  CHECK(worst_difference_from_reference(24, 20, 4, 300, 2024, Overlap::None) <= 1);
}

TEST_CASE("differential: wide regions (the sparse resolve, chunk by chunk) match the reference within one level") {
  // Widths around the sparse threshold and not multiples of a chunk, so that rows end inside a chunk and
  // have spare chunks right of the region; polygons inside the canvas (no clipping) and crossing it.
  for (int w : {61, 86, 87, 93, 95, 97, 131, 200}) {
    for (double margin : {0.0, 5.0}) {
      for (Overlap overlap : {Overlap::Unknown, Overlap::None}) {
        CAPTURE(w);
        CAPTURE(margin);
        CHECK(worst_difference_from_reference(w, 9, margin, 40, static_cast<unsigned>(w), overlap) <= 1);
      }
    }
  }
}

TEST_CASE("boxes larger than one band are filled in bands with the same result") {
  // 1500 x 1000 cells is over kBandCells, so this takes several bands.
  const int w = 1500, h = 1000;
  static_assert(std::size_t{1500 + 2} * 1000 > kBandCells);
  const Polygons p = polygons({{{-20.3, 3.7}, {1490.2, 500.1}, {700.6, 995.9}}, box(100.5, 100.25, 300.75, 900.5, true)});
  GrayImage img(w, h);
  Rasterizer raster;
  raster.fill(p, FillRule::NonZero, img);
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> ux(0, w - 1), uy(0, h - 1);
  for (int i = 0; i < 3000; ++i) {
    const int x = ux(rng), y = uy(rng);
    REQUIRE(std::abs(img.at(x, y) - level(reference::pixel_coverage(p, FillRule::NonZero, x, y))) <= 1);
  }
  // Rows at every band boundary agree with the reference too.
  const int band = static_cast<int>(kBandCells / (w + 2));
  for (int y = band - 1; y < h; y += band)
    for (int x = 0; x < w; x += 7) REQUIRE(std::abs(img.at(x, y) - level(reference::pixel_coverage(p, FillRule::NonZero, x, y))) <= 1);
}

TEST_CASE("non-finite and out-of-range coordinates are refused, not drawn") {
  GrayImage img(4, 4);
  Rasterizer r;
  CHECK_THROWS_AS(r.fill(polygons({{{0, 0}, {NAN, 1}, {1, 1}}}), FillRule::NonZero, img), Error);
  CHECK_THROWS_AS(r.fill(polygons({{{0, 0}, {INFINITY, 1}, {1, 1}}}), FillRule::NonZero, img), Error);
  CHECK_THROWS_AS(r.fill(polygons({{{0, 0}, {1e30, 1}, {1, 1}}}), FillRule::NonZero, img), Error);
  for (auto v : img.pixels()) CHECK(v == 0);
}

TEST_CASE("regression (fuzz_outline): a nearly horizontal edge clipped at the band does not poison cells with NaN") {
  // dy = 1e-310 (denormal) and dx = 100 made the slope infinite; clipping then computed inf * 0.
  Polygons p = polygons({{{-50, -1e-310}, {50, 0}, {4, 6}}, {{2, 1}, {8, 1 + 1e-310}, {7, 9}}});
  for (FillRule rule : {FillRule::NonZero, FillRule::EvenOdd}) {
    const GrayImage img = filled(p, rule, 10, 10);
    const Polygons region = reference::filled_region(p, rule);
    for (int y = 0; y < 10; ++y)
      for (int x = 0; x < 10; ++x) CHECK(std::abs(img.at(x, y) - level(reference::pixel_coverage(region, FillRule::NonZero, x, y))) <= 1);
  }
  // And straddling a column boundary by a denormal width.
  const Polygons thin = polygons({{{3 - 1e-320, 0}, {3 + 1e-320, 5}, {6, 5}, {6, 0}}});
  const GrayImage t = filled(thin, FillRule::NonZero, 8, 6);
  CHECK(t.at(4, 2) == 255);
  CHECK(t.at(2, 2) == 0);
}

TEST_CASE("differential: the SSE2 resolve gives the scalar reference's levels, cells and running sums") {
  std::mt19937 rng(77);
  std::uniform_real_distribution<float> delta(-1.5f, 1.5f);
  for (FillRule rule : {FillRule::NonZero, FillRule::EvenOdd}) {
    for (int n = 0; n <= 41; ++n) {
      for (int trial = 0; trial < 50; ++trial) {
        std::vector<float> a((n + 7) / 8 * 8, 0.0f), b;  // resolve_cells may read up to n rounded up to 8
        for (int i = 0; i < n; ++i) a[i] = delta(rng);
        b = a;
        std::vector<std::uint8_t> out_a(n), out_b(n);
        float sum_a = delta(rng), sum_b = sum_a;
        resolve_cells(a.data(), n, sum_a, rule, out_a.data());
        resolve_cells_scalar(b.data(), n, sum_b, rule, out_b.data());
        // Summation order differs (a prefix sum in registers), so a level may differ by one where the
        // area sits on a rounding boundary; sums agree to float rounding.
        for (int i = 0; i < n; ++i) CHECK(std::abs(out_a[i] - out_b[i]) <= 1);
        CHECK(sum_a == doctest::Approx(sum_b).epsilon(1e-5));
        for (int i = 0; i < n; ++i) CHECK(a[i] == 0.0f);
      }
    }
  }
  CHECK(coverage_level(0.5f, FillRule::NonZero) == 128);
  CHECK(coverage_level(-1.25f, FillRule::NonZero) == 255);
  CHECK(coverage_level(1.5f, FillRule::EvenOdd) == 128);
  CHECK(coverage_level(2.0f, FillRule::EvenOdd) == 0);
}

// Runs f with the resolve's path set to `path`, then back to the widest.
template <class F>
auto with_resolve_path(ResolvePath path, F&& f) {
  set_resolve_path(path);
  auto result = f();
  set_resolve_path(ResolvePath::Avx2);
  return result;
}

TEST_CASE("differential: the AVX2 resolve gives the SSE2 resolve's levels, cells and running sums, bit for bit") {
  if (widest_resolve_path() != ResolvePath::Avx2) {
    MESSAGE("this CPU or build has no AVX2: only the baseline resolve runs here");
    CHECK(with_resolve_path(ResolvePath::Avx2, [] { return resolve_path(); }) == ResolvePath::Baseline);  // clamped
    return;
  }
  CHECK(with_resolve_path(ResolvePath::Baseline, [] { return resolve_path(); }) == ResolvePath::Baseline);
  CHECK(resolve_path() == ResolvePath::Avx2);
  std::mt19937 rng(78);
  std::uniform_real_distribution<float> delta(-1.5f, 1.5f);
  std::uniform_int_distribution<int> kind(0, 9);
  for (FillRule rule : {FillRule::NonZero, FillRule::EvenOdd}) {
    for (int n = 0; n <= 41; ++n) {
      for (int trial = 0; trial < 50; ++trial) {
        std::vector<float> a((n + 7) / 8 * 8, 0.0f), b;
        for (int i = 0; i < n; ++i) {  // some exact zeros, negative zeros and whole steps among the deltas
          const int k = kind(rng);
          a[i] = k == 0 ? 0.0f : k == 1 ? -0.0f : k == 2 ? std::round(delta(rng)) : delta(rng);
        }
        b = a;
        std::vector<std::uint8_t> out_a(n), out_b(n);
        float sum_a = trial % 5 == 0 ? -0.0f : delta(rng), sum_b = sum_a;
        resolve_cells_avx2(a.data(), n, sum_a, rule, out_a.data());
        resolve_cells(b.data(), n, sum_b, rule, out_b.data());
        CHECK(out_a == out_b);
        CHECK(sum_a == sum_b);
        CHECK(std::all_of(a.begin(), a.end(), [](float c) { return c == 0.0f; }));
      }
    }
  }
  // Whole fills, dense (narrow) and sparse (96 cells wide or more) regions, both rules: random polygons
  // crossing each other and the canvas's sides.
  std::uniform_real_distribution<double> coordinate(-20, 320);
  for (int trial = 0; trial < 400; ++trial) {
    Polygons p;
    const int count = 1 + trial % 3;
    for (int c = 0; c < count; ++c) {
      for (int v = 0; v < 3 + trial % 7; ++v) p.points.push_back({coordinate(rng) * (trial % 2 ? 1.0 : 0.2), coordinate(rng) / 4});
      p.ends.push_back(static_cast<std::uint32_t>(p.points.size()));
    }
    for (FillRule rule : {FillRule::NonZero, FillRule::EvenOdd}) {
      const GrayImage wide = with_resolve_path(ResolvePath::Avx2, [&] { return filled(p, rule, 300, 80); });
      const GrayImage narrow = with_resolve_path(ResolvePath::Baseline, [&] { return filled(p, rule, 300, 80); });
      CHECK(std::equal(wide.pixels().begin(), wide.pixels().end(), narrow.pixels().begin()));
    }
  }
  // Every glyph of both bundled fonts, small (dense resolve) and large (sparse).
  for (const char* file : {kDejaVu, kCantarell}) {
    Font font = Font::open(font_path(file));
    std::vector<unsigned> glyphs(static_cast<std::size_t>(font.num_glyphs()));
    for (std::size_t g = 0; g < glyphs.size(); ++g) glyphs[g] = static_cast<unsigned>(g);
    for (double px : {8.0, 64.0, 256.0}) {
      const auto wide = with_resolve_path(ResolvePath::Avx2, [&] { return render_glyphs(font, glyphs, px); });
      const auto narrow = with_resolve_path(ResolvePath::Baseline, [&] { return render_glyphs(font, glyphs, px); });
      int differ = 0;
      for (std::size_t g = 0; g < glyphs.size(); ++g)
        differ += !std::equal(wide[g].image.pixels().begin(), wide[g].image.pixels().end(), narrow[g].image.pixels().begin(),
                              narrow[g].image.pixels().end());
      CHECK_MESSAGE(differ == 0, file << " at " << px << " px");
    }
  }
}

TEST_SUITE_END();
