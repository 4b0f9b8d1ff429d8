// Flattening: the error bound on random curves, the closed-form piece counts, and the default tolerance
// being converged (finer flattening changes no pixel by more than one level).
#include <doctest/doctest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "glyphscan/font/font.hpp"
#include "glyphscan/font/freetype.hpp"
#include "glyphscan/raster/error.hpp"
#include "glyphscan/raster/flatten.hpp"
#include "glyphscan/raster/raster.hpp"
#include "glyphscan/tools/inspect.hpp"
#include "raster/polygon_builder.hpp"
#include "test_support.hpp"

using namespace glyphscan;

TEST_SUITE_BEGIN("fast-flatten");

namespace {

// The parameter of vertex i of n pieces: i / n for chords; end pieces of h / sqrt(2) for the balanced polygon.
double vertex_parameter(FlattenMode mode, int i, int n) {
  if (mode == FlattenMode::Chords || i == 0 || i == n) return static_cast<double>(i) / n;
  const double h = 1 / (n - 2 + std::sqrt(2.0));
  return h / std::sqrt(2.0) + (i - 1) * h;
}

Segment random_curve(std::mt19937& rng, bool cubic, double extent) {
  std::uniform_real_distribution<double> u(-extent, extent);
  Segment s;
  s.kind = cubic ? SegmentKind::Cubic : SegmentKind::Quad;
  for (int k = 0; k <= s.degree(); ++k) s.p[k] = {u(rng), u(rng)};
  return s;
}

Vec2 eval_segment(const Segment& s, double t) { return s.kind == SegmentKind::Cubic ? eval(s.cubic(), t) : eval(s.quad(), t); }

Outline outline_of(const Segment& s) {
  Outline o;
  o.move_to(s.p[0]);
  if (s.kind == SegmentKind::Cubic)
    o.cubic_to(s.p[1], s.p[2], s.p[3]);
  else
    o.quad_to(s.p[1], s.p[2]);
  return o;
}

double polygon_area(std::span<const Vec2> poly) {
  double a = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) a += cross(poly[i], poly[(i + 1) % poly.size()]);
  return a / 2;
}

}  // namespace

TEST_CASE("the polygon never strays more than the tolerance from the curve, parameter by parameter") {
  // Parametric distance |B(t) - polygon(t)| bounds the distance both ways (curve to polygon and back).
  std::mt19937 rng(11);
  Polygons polys;
  for (FlattenMode mode : {FlattenMode::Exact, FlattenMode::Chords}) {
    double worst_ratio = 0;
    // Glyph-sized curves, where the exact rule's area bound sets the count, and tiny curves at tiny
    // tolerances, where its distance bound does.
    for (auto [tol, extent] : {std::pair{0.005, 200.0}, {0.25, 200.0}, {3.0, 200.0}, {1e-4, 0.1}, {1e-4, 0.02}}) {
      for (int trial = 0; trial < 300; ++trial) {
        const Segment s = random_curve(rng, trial % 2, extent);
        const Flattening how{mode, tol};
        flatten(outline_of(s), how, polys);
        const int pieces = pieces_of(s, how);
        if (pieces == 1) {  // flat enough for one chord: the closed contour encloses nothing and is dropped
          REQUIRE(polys.count() == 0);
          continue;
        }
        const auto poly = polys.polygon(0);
        REQUIRE(poly.size() == static_cast<std::size_t>(pieces + 1));
        for (int i = 0; i < pieces; ++i) {
          const double t0 = vertex_parameter(mode, i, pieces), t1 = vertex_parameter(mode, i + 1, pieces);
          for (int k = 0; k <= 40; ++k) {
            const double u = k / 40.0;
            const Vec2 on_polygon = poly[i] + u * (poly[i + 1] - poly[i]);
            worst_ratio = std::max(worst_ratio, distance(eval_segment(s, t0 + u * (t1 - t0)), on_polygon) / tol);
          }
        }
      }
    }
    MESSAGE(std::string(mode == FlattenMode::Exact ? "exact" : "chords") << ": worst distance / tolerance " << worst_ratio);
    CHECK(worst_ratio <= 1 + 1e-9);
  }
}

TEST_CASE("the area rule holds: every piece's arc has sagitta x length within tolerance x kAreaScalePx") {
  // The rule's bound max|B' x B''| h^3 / 8 is exact for quadratics (the cross product is constant) and an
  // upper bound for cubics (a tensor-product Bernstein bound of B'(u) x B''(v)), so the measured ratio
  // reaches 1 for quadratics and stays just below it for cubics.
  std::mt19937 rng(13);
  double worst[2] = {0, 0};
  for (double tol : {0.005, 0.1, 0.25, 3.0}) {
    for (double extent : {2.0, 20.0, 200.0}) {
      for (int trial = 0; trial < 400; ++trial) {
        const bool cubic = trial % 2;
        const Segment s = random_curve(rng, cubic, extent);
        const int n = pieces_of(s, Flattening{FlattenMode::Exact, tol});
        if (n < 2 || n >= kMaxPiecesPerCurve) continue;
        for (int i = 0; i < n; ++i) {
          const double t0 = vertex_parameter(FlattenMode::Exact, i, n), t1 = vertex_parameter(FlattenMode::Exact, i + 1, n);
          const Vec2 a = eval_segment(s, t0), chord = eval_segment(s, t1) - a;
          const double chord_length = length(chord);
          if (chord_length == 0) continue;
          double sagitta = 0;
          for (int k = 1; k < 64; ++k)
            sagitta = std::max(sagitta, std::abs(cross(chord, eval_segment(s, t0 + (t1 - t0) * k / 64.0) - a)) / chord_length);
          worst[cubic] = std::max(worst[cubic], sagitta * chord_length / (tol * kAreaScalePx));
        }
      }
    }
  }
  MESSAGE("worst sagitta x length / (tolerance x kAreaScalePx): quadratic " << worst[0] << ", cubic " << worst[1]);
  CHECK(worst[0] <= 1 + 1e-6);
  CHECK(worst[0] >= 0.99);  // the bound is tight: a looser one would spend pieces for nothing
  CHECK(worst[1] <= 1 + 1e-6);
}

TEST_CASE("each balanced piece encloses the area of its arc: a curve's polygon has the curve's area") {
  // The region between the curve and its chord, against the polygon closed by the same chord. Quadratics
  // balance exactly; cubics up to the change of B'' along the end pieces, far below a pixel's level.
  std::mt19937 rng(12);
  Polygons polys;
  double worst[2] = {0, 0}, chord_loss = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const bool cubic = trial % 2;
    const Segment s = random_curve(rng, cubic, 20);
    flatten(outline_of(s), Flattening{FlattenMode::Exact, kDefaultTolerancePx}, polys);
    if (polys.count() == 0) continue;
    const Outline o = outline_of(s);
    const double exact = signed_area(o.contour(0));  // Gauss-Legendre, exact for polynomials
    const double balanced = polygon_area(polys.polygon(0));
    const double length = distance(s.p[0], s.p[1]) + distance(s.p[1], s.p[2]) + (cubic ? distance(s.p[2], s.p[3]) : 0);
    worst[cubic] = std::max(worst[cubic], std::abs(balanced - exact) / length);
    // Chords at the same count all lose area to one side.
    Polygons chords;
    flatten(o, Flattening{FlattenMode::Chords, kDefaultTolerancePx}, chords);
    if (chords.count()) chord_loss = std::max(chord_loss, std::abs(polygon_area(chords.polygon(0)) - exact) / length);
  }
  MESSAGE("area error per px of control polygon: quadratic " << worst[0] << ", cubic " << worst[1] << "; chords " << chord_loss);
  CHECK(worst[0] <= 1e-12 * 400);  // rounding only: coordinates up to 20, areas up to 400
  CHECK(worst[1] <= 1e-4);
  CHECK(chord_loss > 10 * worst[1]);
}

TEST_CASE("piece counts follow the closed form") {
  // |P0 - 2 P1 + P2| = 8 at tolerance 0.5: n = ceil(sqrt(8 / 2)) = 2.
  CHECK(pieces_for(QuadBezier{{0, 0}, {4, 4}, {8, 0}}, 0.5) == 2);
  // A straight quadratic needs one piece.
  CHECK(pieces_for(QuadBezier{{0, 0}, {1, 1}, {2, 2}}, 0.01) == 1);
  // |D1| = |D2| = 12 sqrt(2) at tolerance 1: ceil(sqrt(3 * 16.97 / 4)) = 4.
  CHECK(pieces_for(CubicBezier{{0, 0}, {0, 12}, {12, 12}, {12, 0}}, 1.0) == 4);
  const CubicBezier c{{0, 0}, {0, 12}, {12, 12}, {12, 0}};
  const double d1 = length(c.p0 - 2.0 * c.p1 + c.p2), d2 = length(c.p1 - 2.0 * c.p2 + c.p3);
  CHECK(pieces_for(c, 1.0) == static_cast<int>(std::ceil(std::sqrt(3 * std::max(d1, d2) / 4))));
  // Hostile sizes are capped rather than allocating without limit.
  CHECK(pieces_for(QuadBezier{{0, 0}, {1e7, 1e7}, {0, 2e7}}, kMinTolerancePx) == kMaxPiecesPerCurve);
}

TEST_CASE("differential: the SSE2 cubic bounds are the scalar reference's, to the bit") {
  std::mt19937 rng(77);
  int checked = 0;
  for (double extent : {1e-3, 0.5, 8.0, 300.0, 1e6}) {
    for (int i = 0; i < 4000; ++i) {
      const Segment s = random_curve(rng, true, extent);
      CubicBezier c{s.p[0], s.p[1], s.p[2], s.p[3]};
      if (i % 7 == 0) c.p2 = c.p1;                          // coincident control points
      if (i % 11 == 0) c.p3 = c.p0 + 3.0 * (c.p1 - c.p0);  // collinear (c.p2 aside)
      const flattening::CubicBounds fast = flattening::bounds_of_cubic(c.p0, c.p1, c.p2, c.p3),
                                    reference = flattening::scalar_bounds_of_cubic(c.p0, c.p1, c.p2, c.p3);
      CHECK(fast.second2 == reference.second2);
      CHECK(fast.bend2 == reference.bend2);
      ++checked;
    }
  }
  // Exact values for one cubic: E = (0, 12), (12, 0), (0, -12); D1 = (12, -12), D2 = (-12, -12), so
  // second2 = 36 * 288; X01 = -144, X12 = -144, X02 = 0, so the bend is 18 * 144.
  const flattening::CubicBounds b = flattening::bounds_of_cubic({0, 0}, {0, 12}, {12, 12}, {12, 0});
  CHECK(b.second2 == 36.0 * 288);
  CHECK(b.bend2 == (18.0 * 144) * (18.0 * 144));
  CHECK(checked == 20000);
}

TEST_CASE("flatten refuses a bad tolerance") {
  Outline o;
  o.move_to({0, 0});
  o.line_to({1, 1});
  Polygons p;
  CHECK_THROWS_AS(flatten(o, 0, p), Error);
  CHECK_THROWS_AS(flatten(o, -1, p), Error);
  CHECK_THROWS_AS(flatten(o, NAN, p), Error);
}

// flatten_outline, FreeType's points straight to polygons, against its twin: convert_outline, then flatten.
bool same_polygons(const Polygons& a, const Polygons& b) {
  return a.ends == b.ends && a.points.size() == b.points.size() &&
         std::equal(a.points.begin(), a.points.end(), b.points.begin(), [](Vec2 p, Vec2 q) { return p.x == q.x && p.y == q.y; });
}

TEST_CASE("differential: flatten_outline gives convert_outline + flatten's polygons, to the bit, every glyph of both fonts") {
  const Flattening ways[] = {{}, {FlattenMode::Chords, 0.01}, {FlattenMode::FreeType, kDefaultTolerancePx}, {FlattenMode::Exact, 0.003}};
  Outline outline;
  Polygons direct, twin;
  for (const char* file : {"DejaVuSans.ttf", "Cantarell-Regular.otf"}) {
    Font font = Font::open(std::string(GLYPHSCAN_SOURCE_DIR) + "/fonts/" + file);
    std::size_t points = 0;
    for (double px : {7.0, 61.0}) {
      font.set_pixel_size(px);
      for (int g = 0; g < font.num_glyphs(); ++g) {
        FT_Outline& ft = font.load_outline(static_cast<unsigned>(g));
        Placement fitted = fit_canvas(ft, 1), across = fitted;  // across: negative coordinates too
        across.origin.x64 -= 64 * fitted.width / 2 + 13;
        across.origin.y64 -= 64 * fitted.height / 2 + 29;
        for (const Placement& place : {fitted, across})
          for (const Flattening& how : ways) {
            convert_outline(ft, place, outline);
            flatten(outline, how, twin);
            flatten_outline(ft, place, how, direct);
            if (!same_polygons(direct, twin)) FAIL_CHECK(file << " glyph " << g << " at " << px << " px, " << describe(how));
            points += direct.points.size();
          }
      }
    }
    MESSAGE(std::string(file) << ": " << points << " points compared");
    CHECK(points > 100000);
  }
}

TEST_CASE("differential: flatten_outline refuses what convert_outline refuses, and agrees elsewhere, on random tag soups") {
  std::mt19937 rng(11);
  Outline outline;
  Polygons direct, twin;
  int refused = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const test::TagSoup soup(rng, true);
    std::string twin_error, direct_error;
    try {
      convert_outline(soup.ft, soup.place, outline);
      flatten(outline, Flattening{}, twin);
    } catch (const Error& e) {
      twin_error = e.what();
    }
    try {
      flatten_outline(soup.ft, soup.place, Flattening{}, direct);
    } catch (const Error& e) {
      direct_error = e.what();
    }
    REQUIRE(direct_error == twin_error);
    if (!twin_error.empty())
      ++refused;
    else
      REQUIRE(same_polygons(direct, twin));
  }
  MESSAGE(refused << " of 20000 refused by both");
  CHECK(refused > 1000);
}

TEST_CASE("the default tolerance is converged: flattening 8x finer changes no pixel by more than one level") {
  for (const char* file : {"DejaVuSans.ttf", "Cantarell-Regular.otf"}) {
    Font font = Font::open(std::string(GLYPHSCAN_SOURCE_DIR) + "/fonts/" + file);
    Outline outline;
    Renderer coarse, fine;
    GrayImage a, b;
    for (double px : {8.0, 32.0, 128.0, 256.0}) {
      font.set_pixel_size(px);
      int worst = 0;
      // Every 7th glyph keeps the test fast; the measured figure is the same over all glyphs.
      for (int g = 0; g < font.num_glyphs(); g += 7) {
        FT_Outline& ft = font.load_outline(static_cast<unsigned>(g));
        const Placement place = fit_canvas(ft, 1);
        convert_outline(ft, place, outline);
        a.reset(place.width, place.height);
        b.reset(place.width, place.height);
        coarse.render(outline, kDefaultTolerancePx, a);
        fine.render(outline, kDefaultTolerancePx / 8, b);
        for (std::size_t i = 0; i < a.pixels().size(); ++i) worst = std::max(worst, std::abs(a.pixels()[i] - b.pixels()[i]));
      }
      MESSAGE(std::string(file) << " at " << px << " px: worst change " << worst);
      CHECK(worst <= 1);
    }
  }
}

TEST_SUITE_END();
