// The lecture's toolkit, checked as properties over many random curves (fixed seeds, degrees 1-7).
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "glyphscan/raster/bezier.hpp"
#include "glyphscan/raster/intersect.hpp"
#include "glyphscan/tools/spline.hpp"

using namespace glyphscan;

TEST_SUITE_BEGIN("fast-curves");

namespace {

std::mt19937 rng(20261214);

Bezier random_bezier(int degree, double range = 100) {
  std::uniform_real_distribution<double> u(-range, range);
  Bezier b;
  for (int i = 0; i <= degree; ++i) b.points.push_back({u(rng), u(rng)});
  return b;
}

bool near(Vec2 a, Vec2 b, double eps = 1e-9) { return distance(a, b) <= eps * std::max(1.0, length(a) + length(b)); }

}  // namespace

TEST_CASE("end-point interpolation and end tangents n (P1 - P0)") {
  for (int n = 1; n <= 7; ++n)
    for (int trial = 0; trial < 50; ++trial) {
      const Bezier b = random_bezier(n);
      CHECK(near(eval(b, 0), b.points.front()));
      CHECK(near(eval(b, 1), b.points.back()));
      const Bezier d = derivative(b);
      CHECK(near(eval(d, 0), n * (b.points[1] - b.points[0])));
      CHECK(near(eval(d, 1), n * (b.points[n] - b.points[n - 1])));
    }
}

TEST_CASE("de Casteljau and Bernstein evaluation agree, and the pyramid ends in the point") {
  std::uniform_real_distribution<double> ut(0, 1);
  for (int n = 1; n <= 7; ++n)
    for (int trial = 0; trial < 50; ++trial) {
      const Bezier b = random_bezier(n);
      const double t = ut(rng);
      CHECK(near(eval(b, t), eval_bernstein(b, t)));
      const auto pyramid = de_casteljau_pyramid(b, t);
      REQUIRE(pyramid.size() == static_cast<std::size_t>(n + 1));
      CHECK(pyramid.back().size() == 1);
      CHECK(near(pyramid.back()[0], eval(b, t)));
    }
  CHECK(near(eval(QuadBezier{{0, 0}, {1, 2}, {2, 0}}, 0.5), Vec2{1, 1}));
  CHECK(near(eval(CubicBezier{{0, 0}, {0, 1}, {1, 1}, {1, 0}}, 0.5), Vec2{0.5, 0.75}));
}

TEST_CASE("Bernstein polynomials are a non-negative partition of unity on [0, 1]") {
  for (int n = 1; n <= 7; ++n)
    for (int k = 0; k <= 100; ++k) {
      const double t = k / 100.0;
      double sum = 0;
      for (int i = 0; i <= n; ++i) {
        const double b = bernstein(i, n, t);
        CHECK(b >= 0);
        sum += b;
      }
      CHECK(sum == doctest::Approx(1).epsilon(1e-12));
    }
}

TEST_CASE("sampled points lie inside the convex hull of the control points") {
  for (int n = 1; n <= 7; ++n)
    for (int trial = 0; trial < 30; ++trial) {
      const Bezier b = random_bezier(n);
      const std::vector<Vec2> hull = convex_hull(b.points);
      for (int k = 0; k <= 50; ++k) CHECK(inside_convex_polygon(hull, eval(b, k / 50.0), 1e-7));
    }
}

TEST_CASE("split halves reproduce the curve at the remapped parameters") {
  std::uniform_real_distribution<double> ut(0.01, 0.99);
  for (int n = 1; n <= 7; ++n)
    for (int trial = 0; trial < 30; ++trial) {
      const Bezier b = random_bezier(n);
      const double s = ut(rng);
      const auto [left, right] = split(b, s);
      for (int k = 0; k <= 20; ++k) {
        const double t = k / 20.0;
        CHECK(near(eval(left, t), eval(b, s * t), 1e-8));
        CHECK(near(eval(right, t), eval(b, s + (1 - s) * t), 1e-8));
      }
    }
  const auto [ql, qr] = split(QuadBezier{{0, 0}, {4, 8}, {8, 0}}, 0.25);
  CHECK(near(ql.p2, eval(QuadBezier{{0, 0}, {4, 8}, {8, 0}}, 0.25)));
  CHECK(near(qr.p0, ql.p2));
}

TEST_CASE("extrapolation by the pyramid matches the power-basis polynomial") {
  std::uniform_real_distribution<double> ut(-1.5, 2.5);
  for (int n = 1; n <= 7; ++n)
    for (int trial = 0; trial < 30; ++trial) {
      const Bezier b = random_bezier(n, 10);
      const auto power = power_coefficients(b);
      const double t = ut(rng);
      CHECK(near(eval(b, t), eval_power(power, t), 1e-8));
      const Bezier ext = segment(b, -0.5, 1.5);
      CHECK(near(eval(ext, 0), eval(b, -0.5), 1e-7));
      CHECK(near(eval(ext, 0.75), eval(b, 1.0), 1e-7));
    }
}

TEST_CASE("degree elevation leaves every point unchanged") {
  for (int n = 1; n <= 6; ++n)
    for (int trial = 0; trial < 30; ++trial) {
      const Bezier b = random_bezier(n);
      const Bezier e = elevate(b);
      CHECK(e.degree() == n + 1);
      for (int k = 0; k <= 20; ++k) CHECK(near(eval(e, k / 20.0), eval(b, k / 20.0)));
    }
  const QuadBezier q{{0, 0}, {3, 9}, {6, 0}};
  const CubicBezier c = elevate(q);
  for (int k = 0; k <= 10; ++k) CHECK(near(eval(c, k / 10.0), eval(q, k / 10.0)));
}

TEST_CASE("Bernstein roots, including one exactly at a subdivision point") {
  const auto r = bernstein_roots({200, -200});
  REQUIRE(r.size() == 1);
  CHECK(r[0] == doctest::Approx(0.5));
  CHECK(bernstein_roots({1, 0, 1}).empty());      // touches zero nowhere: (1-t)^2 + t^2 > 0
  CHECK(bernstein_roots({1, -1, 1}).size() == 1);  // (1 - 2t)^2: a double root at 1/2
  CHECK(bernstein_roots({1, -2, 1}).size() == 2);  // 1 - 6t + 6t^2: two roots
}

TEST_CASE("tight boxes touch the curve and sit inside the control box") {
  for (int n = 2; n <= 7; ++n)
    for (int trial = 0; trial < 30; ++trial) {
      const Bezier b = random_bezier(n);
      const Rect tight = tight_box(b), loose = control_box(b);
      Rect sampled;
      for (int k = 0; k <= 2000; ++k) sampled.include(eval(b, k / 2000.0));
      CHECK(tight.x0 >= loose.x0 - 1e-9);
      CHECK(tight.x1 <= loose.x1 + 1e-9);
      CHECK(tight.x0 == doctest::Approx(sampled.x0).epsilon(1e-3));
      CHECK(tight.x1 == doctest::Approx(sampled.x1).epsilon(1e-3));
      CHECK(tight.y0 == doctest::Approx(sampled.y0).epsilon(1e-3));
      CHECK(tight.y1 == doctest::Approx(sampled.y1).epsilon(1e-3));
      CHECK(tight.x0 <= sampled.x0 + 1e-9);
      CHECK(tight.y1 >= sampled.y1 - 1e-9);
    }
}

TEST_CASE("Hermite: the basis matrix times its inverse is the identity; H0..H3 as in the lecture") {
  const Mat4 m = hermite_to_power_matrix();
  const Mat4 id = multiply(m, inverse(m));
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) CHECK(id[i][j] == doctest::Approx(i == j ? 1 : 0));
  // The lecture's H matrix [[0 0 0 1] [1 1 1 1] [0 0 1 0] [3 2 1 0]] is M's inverse.
  const Mat4 h = inverse(m);
  const Mat4 expected = {{{0, 0, 0, 1}, {1, 1, 1, 1}, {0, 0, 1, 0}, {3, 2, 1, 0}}};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) CHECK(h[i][j] == doctest::Approx(expected[i][j]));
  for (double t : {0.0, 0.3, 0.5, 1.0}) {
    const auto b = hermite_basis(t);
    CHECK(b[0] == doctest::Approx(2 * t * t * t - 3 * t * t + 1));
    CHECK(b[1] == doctest::Approx(-2 * t * t * t + 3 * t * t));
    CHECK(b[2] == doctest::Approx(t * t * t - 2 * t * t + t));
    CHECK(b[3] == doctest::Approx(t * t * t - t * t));
  }
}

TEST_CASE("Hermite <-> Bezier <-> power basis round trips, and Hermite interpolates its data") {
  std::uniform_real_distribution<double> u(-50, 50);
  for (int trial = 0; trial < 100; ++trial) {
    const Hermite h{{u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)}};
    CHECK(near(eval(h, 0), h.p0));
    CHECK(near(eval(h, 1), h.p1));
    CHECK(near(eval_derivative(h, 0), h.t0));
    CHECK(near(eval_derivative(h, 1), h.t1));
    const CubicBezier c = to_bezier(h);
    const Hermite back = to_hermite(c);
    CHECK(near(back.t0, h.t0));
    CHECK(near(back.t1, h.t1));
    const PowerCubic p = to_power(h);
    const Hermite again = to_hermite(p);
    CHECK(near(again.p0, h.p0));
    CHECK(near(again.t1, h.t1));
    for (int k = 0; k <= 10; ++k) {
      const double t = k / 10.0;
      CHECK(near(eval(c, t), eval(h, t), 1e-9));
      CHECK(near(eval(p, t), eval(h, t), 1e-9));
      CHECK(near(eval(to_power(c), t), eval(c, t), 1e-9));
    }
  }
}

TEST_CASE("Catmull-Rom passes through its points and is C1 at its joins") {
  std::uniform_real_distribution<double> u(-100, 100);
  for (bool closed : {false, true})
    for (double tension : {0.0, 0.5}) {
      std::vector<Vec2> pts;
      for (int i = 0; i < 7; ++i) pts.push_back({u(rng), u(rng)});
      const auto segs = catmull_rom(pts, tension, closed);
      CHECK(segs.size() == (closed ? pts.size() : pts.size() - 1));
      for (std::size_t i = 0; i < segs.size(); ++i) {
        CHECK(near(eval(segs[i], 0), pts[i]));
        CHECK(near(eval(segs[i], 1), pts[(i + 1) % pts.size()]));
        if (i + 1 < segs.size()) {
          const JoinReport j = join_continuity(to_bezier(to_bezier(segs[i])), to_bezier(to_bezier(segs[i + 1])));
          CHECK(j.level >= Continuity::C1);
        }
      }
      if (!closed && tension == 0) CHECK(near(segs[0].t0, pts[1] - pts[0]));
    }
}

TEST_CASE("Chaikin's limit approaches the uniform quadratic B-spline of the polygon") {
  std::uniform_real_distribution<double> u(-100, 100);
  for (bool closed : {true, false}) {
    std::vector<Vec2> poly;
    for (int i = 0; i < 6; ++i) poly.push_back({u(rng), u(rng)});
    const auto spline = quadratic_bspline(poly, closed);
    std::vector<Vec2> dense;
    for (const QuadBezier& q : spline)
      for (int k = 0; k <= 400; ++k) dense.push_back(eval(q, k / 400.0));
    double previous = 1e300;
    for (int it : {1, 3, 6}) {
      const auto cut = chaikin(poly, it, closed);
      double worst = 0;
      for (Vec2 p : cut) {
        double best = 1e300;
        for (Vec2 d : dense) best = std::min(best, distance(p, d));
        worst = std::max(worst, best);
      }
      CHECK(worst < previous);
      previous = worst;
    }
    CHECK(previous < 0.5);
  }
  CHECK(chaikin({{0, 0}, {4, 0}}, 1, false) == std::vector<Vec2>{{0, 0}, {1, 0}, {3, 0}, {4, 0}});
}

TEST_CASE("continuity classes of joins") {
  const Bezier a{{{0, 0}, {1, 0}, {2, 0}, {3, 0}}};
  CHECK(join_continuity(a, Bezier{{{3, 0}, {4, 0}, {5, 0}, {6, 0}}}).level == Continuity::C2);
  CHECK(join_continuity(a, Bezier{{{3, 0}, {4, 0}, {5, 1}, {6, 0}}}).level == Continuity::C1);
  CHECK(join_continuity(a, Bezier{{{3, 0}, {5, 0}, {6, 1}, {7, 0}}}).level == Continuity::G1);
  const JoinReport kink = join_continuity(a, Bezier{{{3, 0}, {4, 1}, {5, 1}, {6, 0}}});
  CHECK(kink.level == Continuity::C0);
  CHECK(kink.angle_deg == doctest::Approx(45));
  CHECK(join_continuity(a, Bezier{{{3.5, 0}, {4, 0}}}).level == Continuity::None);
  CHECK(std::string(continuity_name(Continuity::G1)) == "G1");
}

TEST_CASE("every reported intersection lies on both curves, and dense sampling finds no missed crossing") {
  int total = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Bezier a = random_bezier(1 + trial % 4), b = random_bezier(1 + (trial / 4) % 4);
    const auto hits = intersect(a, b);
    for (const Intersection& h : hits) {
      CHECK(distance(eval(a, h.t), h.point) < 1e-6);
      CHECK(distance(eval(b, h.u), h.point) < 1e-6);
    }
    // Count sign changes of crossings between dense polylines: each must be near a reported hit.
    const int n = 400;
    for (int i = 0; i < n; ++i) {
      const Vec2 a0 = eval(a, double(i) / n), a1 = eval(a, double(i + 1) / n);
      for (int j = 0; j < n; ++j) {
        const Vec2 b0 = eval(b, double(j) / n), b1 = eval(b, double(j + 1) / n);
        const double d1 = cross(a1 - a0, b0 - a0), d2 = cross(a1 - a0, b1 - a0);
        const double d3 = cross(b1 - b0, a0 - b0), d4 = cross(b1 - b0, a1 - b0);
        if ((d1 > 0) != (d2 > 0) && (d3 > 0) != (d4 > 0)) {
          bool found = false;
          for (const Intersection& h : hits) found |= std::fabs(h.t - (i + 0.5) / n) < 3.0 / n && std::fabs(h.u - (j + 0.5) / n) < 3.0 / n;
          CHECK(found);
          ++total;
        }
      }
    }
  }
  CHECK(total > 20);  // the random curves do cross often enough for this to mean something
}

TEST_CASE("two lines: the closed form agrees with the subdivision, shared end points and grid-aligned lines included") {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coord(0, 6);  // a small grid: shared ends, touching and axis-aligned lines are common
  int met = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    auto point = [&] { return Vec2{double(coord(rng)), double(coord(rng))}; };
    const Bezier a{{point(), point()}}, b{{point(), point()}};
    if (cross(a.points[1] - a.points[0], b.points[1] - b.points[0]) == 0) continue;  // parallel: both take the subdivision
    const auto exact = intersect(a, b, 1e-7), reference = intersect_by_subdivision(a, b, 1e-7);
    REQUIRE(exact.size() == reference.size());
    for (std::size_t i = 0; i < exact.size(); ++i) {
      CHECK(distance(exact[i].point, reference[i].point) < 1e-5);
      CHECK(std::fabs(exact[i].t - reference[i].t) < 1e-5);
      CHECK(std::fabs(exact[i].u - reference[i].u) < 1e-5);
    }
    met += !exact.empty();
  }
  CHECK(met > 500);
}

TEST_CASE("two parallel lines: apart they never meet; on one line they meet along their overlap, given by its ends") {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> coord(-4, 4), scale(-3, 3);
  int overlapping = 0, touching = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const Vec2 p{double(coord(rng)), double(coord(rng))}, d{double(coord(rng)), double(coord(rng))};
    if (d == Vec2{}) continue;
    // b on a's line (or shifted off it by a unit normal's worth), from p + s0 d / 2 to p + s1 d / 2.
    const double s0 = scale(rng) / 2.0, s1 = scale(rng) / 2.0;
    if (s0 == s1) continue;
    const Vec2 shift = trial % 4 == 0 ? Vec2{-d.y, d.x} : Vec2{};
    const Bezier a{{p, p + d}}, b{{p + d * s0 + shift, p + d * s1 + shift}};
    const auto hits = intersect(a, b, 1e-7);
    if (trial % 4 == 0) {
      CHECK(hits.empty());
      continue;
    }
    const double lo = std::max(0.0, std::min(s0, s1)), hi = std::min(1.0, std::max(s0, s1));
    if (lo > hi) {
      CHECK(hits.empty());
      continue;
    }
    REQUIRE(hits.size() == (hi - lo < kIntersectionMergeParam ? 1u : 2u));
    CHECK(hits.front().t == doctest::Approx(lo));
    CHECK(hits.back().t == doctest::Approx(hi));
    for (const Intersection& h : hits) {  // each on both segments, at the parameters given
      CHECK(distance(h.point, eval(a, h.t)) < 1e-9);
      CHECK(distance(h.point, eval(b, h.u)) < 1e-9);
    }
    // The subdivision's points (its bounded spread) all lie within that overlap.
    for (const Intersection& h : intersect_by_subdivision(a, b, 1e-7)) {
      CHECK(h.t >= lo - 1e-6);
      CHECK(h.t <= hi + 1e-6);
    }
    (hi - lo < kIntersectionMergeParam ? touching : overlapping)++;
  }
  CHECK(overlapping > 300);
  CHECK(touching > 30);
}

TEST_CASE("tangent and overlapping curves end with bounded work") {
  const Bezier a{{{0, 0}, {50, 100}, {100, 0}}};
  const auto same = intersect(a, a);  // overlapping everywhere
  CHECK(!same.empty());
  CHECK(same.size() <= static_cast<std::size_t>(kMaxIntersectionPairs));
  const Bezier line{{{0, 50}, {100, 50}}};  // tangent to the parabola's apex
  const auto touch = intersect(a, line, 1e-6);
  REQUIRE(!touch.empty());
  for (const Intersection& h : touch) CHECK(std::fabs(h.point.y - 50) < 1e-3);
}

TEST_CASE("the self-intersection of a looping cubic, and none for a plain one") {
  const Bezier loop{{{0, 0}, {150, 100}, {-50, 100}, {100, 0}}};
  const auto hits = self_intersections(loop);
  REQUIRE(hits.size() == 1);
  CHECK(hits[0].t < hits[0].u);
  CHECK(distance(eval(loop, hits[0].t), eval(loop, hits[0].u)) < 1e-6);
  CHECK(hits[0].point.x == doctest::Approx(50).epsilon(1e-6));
  CHECK(self_intersections(Bezier{{{0, 0}, {30, 100}, {70, 100}, {100, 0}}}).empty());
  CHECK(self_intersections(Bezier{{{0, 0}, {100, 100}, {0, 100}, {100, 0}}}).empty());  // a cusp, no crossing
}

TEST_CASE("regression (fuzz_curves): degenerate and retracing cubics end with real coincidences only") {
  // Every point at the origin (denormals, from tests/fuzz/corpus/curves/regression-degenerate-cubic-timeout)
  // made 16 overlapping pieces whose 120 pairs each spent the full work budget: 29 s under the fuzzer's
  // sanitizers. The pairs now share one budget; the corpus input replays in CI's fuzz smoke under its
  // timeout. Whatever is reported must still be a real coincidence with t < u.
  const Bezier point{{{0, 0}, {5.333806864e-315, 3.4766779039182e-310}, {0, 0}, {3.4945026685616e-310, 3.49216847319155e-310}}};
  const Bezier retrace{{{0, 0}, {100, 0}, {0, 0}, {100, 0}}};  // back and forth along one line
  CHECK(self_intersections(point).empty());  // a point does not cross itself
  const auto hits = self_intersections(retrace);
  CHECK(hits.size() <= static_cast<std::size_t>(kMaxIntersectionPairs));
  for (const Intersection& h : hits) {
    CHECK(h.t < h.u);
    CHECK(distance(eval(retrace, h.t), eval(retrace, h.u)) < 1e-6);
  }
}

TEST_CASE("line x curve") {
  const Bezier arc{{{0, 0}, {50, 100}, {100, 0}}};  // y = 50 at t = 1/2 (apex)
  const auto hits = intersect_line({0, 25}, {100, 25}, arc);
  REQUIRE(hits.size() == 2);
  for (const Intersection& h : hits) {
    CHECK(eval(arc, h.t).y == doctest::Approx(25));
    CHECK(h.point.y == doctest::Approx(25));
  }
  CHECK(intersect_line({0, 80}, {100, 80}, arc).empty());
}

TEST_SUITE_END();
