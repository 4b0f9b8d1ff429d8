#pragma once
// Bezier curves. QuadBezier and CubicBezier are the fixed-degree segments outlines are made of;
// Bezier is a curve of any degree n >= 1 (n + 1 control points). Everything follows the lecture:
//   de Casteljau's pyramid  P_i^k(t) = (1 - t) P_i^(k-1)(t) + t P_(i+1)^(k-1)(t), the point is P_0^n;
//   Bernstein form          P(t) = sum_i B_i^n(t) P_i,  B_i^n(t) = C(n, i) t^i (1 - t)^(n - i);
//   hodograph               P'(t) = n sum_i B_i^(n-1)(t) (P_(i+1) - P_i);
//   subdivision at t        the left edge of the pyramid (P_0^0 .. P_0^n) and its right edge (P_0^n .. P_n^0);
//   extrapolation           the same pyramid with t outside [0, 1];
//   degree elevation        Q_i = i/(n+1) P_(i-1) + (1 - i/(n+1)) P_i, the same curve with one more point.
// Coordinates are whatever the caller uses (pixels in glyphscan's pipeline).
#include <utility>
#include <vector>

#include "glyphscan/raster/geometry.hpp"

namespace glyphscan {

struct QuadBezier {
  Vec2 p0, p1, p2;
};

struct CubicBezier {
  Vec2 p0, p1, p2, p3;
};

// de Casteljau: repeated linear interpolation of the control polygon; the last level is the point.
Vec2 eval(const QuadBezier& q, double t);
Vec2 eval(const CubicBezier& c, double t);

// Subdivision at t: the left curve covers [0, t], the right one [t, 1], both re-parameterised to [0, 1].
// The inner points of de Casteljau's pyramid are the new control points.
std::pair<QuadBezier, QuadBezier> split(const QuadBezier& q, double t);
std::pair<CubicBezier, CubicBezier> split(const CubicBezier& c, double t);

// A quadratic as the exactly equal cubic (degree elevation): P1' = P0 + 2/3 (P1 - P0), P2' = P2 + 2/3 (P1 - P2).
CubicBezier elevate(const QuadBezier& q);

// A Bezier curve of any degree (points.size() - 1). Precondition for every function: at least 2 points.
struct Bezier {
  std::vector<Vec2> points;
  int degree() const { return static_cast<int>(points.size()) - 1; }
};

inline constexpr int kMaxBezierDegree = 64;

Bezier to_bezier(const QuadBezier& q);
Bezier to_bezier(const CubicBezier& c);
CubicBezier to_cubic(const Bezier& b);  // precondition: degree 3

// The whole pyramid: level 0 is the control polygon, level n the single point P(t).
std::vector<std::vector<Vec2>> de_casteljau_pyramid(const Bezier& b, double t);
Vec2 eval(const Bezier& b, double t);            // de Casteljau
Vec2 eval_bernstein(const Bezier& b, double t);  // sum of B_i^n(t) P_i
double bernstein(int i, int n, double t);
double binomial(int n, int k);
Bezier derivative(const Bezier& b);  // the hodograph, degree n - 1 (a degree-1 curve gives a constant)
Bezier elevate(const Bezier& b);
std::pair<Bezier, Bezier> split(const Bezier& b, double t);
// The part of the curve over [t0, t1] (either may lie outside [0, 1]: extrapolation), re-parameterised.
Bezier segment(const Bezier& b, double t0, double t1);
// Power basis: P(t) = sum_k c_k t^k, returned as c_0 .. c_n.
std::vector<Vec2> power_coefficients(const Bezier& b);
Vec2 eval_power(const std::vector<Vec2>& coefficients, double t);  // Horner

// Convex-hull property: the curve lies inside the hull of its control points.
Rect control_box(const Bezier& b);
// The exact bounding box: endpoints plus the curve at the roots of P'(t) in (0, 1).
Rect tight_box(const Bezier& b);
// Roots in [0, 1] of the scalar polynomial with these Bernstein coefficients, found by subdivision
// (no root where all coefficients share a sign, by the convex-hull property), to `tolerance` in t.
std::vector<double> bernstein_roots(const std::vector<double>& coefficients, double tolerance = 1e-12);

// Convex hull of a point set (Andrew's monotone chain), counter-clockwise in y-up terms, no repeated points.
std::vector<Vec2> convex_hull(std::vector<Vec2> points);
bool inside_convex_polygon(const std::vector<Vec2>& hull, Vec2 p, double slack = 1e-9);

}  // namespace glyphscan
