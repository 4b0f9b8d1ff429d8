// Flattening: the error bound on random curves, the closed-form piece counts, and the default tolerance
// being converged (finer flattening changes no pixel by more than one level).
#include <doctest/doctest.h>

#include <random>

#include "glyphscan/error.hpp"
#include "glyphscan/flatten.hpp"
#include "glyphscan/font.hpp"
#include "glyphscan/raster.hpp"

using namespace glyphscan;

namespace {

double distance_to_polyline(Vec2 p, std::span<const Vec2> poly) {
  double best = distance(p, poly[0]);
  for (std::size_t i = 0; i + 1 < poly.size(); ++i) best = std::min(best, distance_to_segment(p, poly[i], poly[i + 1]));
  return best;
}

}  // namespace

TEST_CASE("the polyline never strays more than the tolerance from the curve") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-200, 200);
  Polygons polys;
  for (double tol : {0.005, 0.02, 0.25, 3.0}) {
    for (int trial = 0; trial < 300; ++trial) {
      Outline o;
      const Vec2 p0{u(rng), u(rng)};
      o.move_to(p0);
      const bool cubic = trial % 2;
      QuadBezier q{p0, {u(rng), u(rng)}, {u(rng), u(rng)}};
      CubicBezier c{p0, {u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)}};
      if (cubic)
        o.cubic_to(c.p1, c.p2, c.p3);
      else
        o.quad_to(q.p1, q.p2);
      flatten(o, tol, polys);
      const int pieces = cubic ? pieces_for(c, tol) : pieces_for(q, tol);
      if (pieces == 1) {  // flat enough for one chord: the closed contour encloses nothing and is dropped
        REQUIRE(polys.count() == 0);
        continue;
      }
      const auto poly = polys.polygon(0);
      REQUIRE(poly.size() == static_cast<std::size_t>(pieces + 1));
      for (int k = 0; k <= 400; ++k) {
        const double t = k / 400.0;
        const Vec2 p = cubic ? eval(c, t) : eval(q, t);
        REQUIRE(distance_to_polyline(p, poly) <= tol * (1 + 1e-9));
      }
    }
  }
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

TEST_CASE("flatten refuses a bad tolerance") {
  Outline o;
  o.move_to({0, 0});
  o.line_to({1, 1});
  Polygons p;
  CHECK_THROWS_AS(flatten(o, 0, p), Error);
  CHECK_THROWS_AS(flatten(o, -1, p), Error);
  CHECK_THROWS_AS(flatten(o, NAN, p), Error);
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
