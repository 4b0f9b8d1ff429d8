#pragma once
// Splines from the lecture: cubic Hermite interpolation in matrix form, Catmull-Rom through points,
// Chaikin's corner cutting, and the continuity of two joined segments.
//
// Hermite data h = (P0, P1, T0, T1): end points and end tangents. With the power basis
// P(t) = a t^3 + b t^2 + c t + d the conditions P(0) = h0, P(1) = h1, P'(0) = h2, P'(1) = h3 give
//   [a b c d]^T = M [h0 h1 h2 h3]^T,   M = [[2 -2 1 1] [-3 3 -2 -1] [0 0 1 0] [1 0 0 0]]   (hermite_to_power)
// and the Hermite basis H(t) = M_H [t^3 t^2 t 1]^T with M_H = M^T, so P(t) = sum h_i H_i(t):
//   H0 = 2t^3 - 3t^2 + 1, H1 = -2t^3 + 3t^2, H2 = t^3 - 2t^2 + t, H3 = t^3 - t^2.
// Bezier <-> Hermite: P0 = B0, P1 = B3, T0 = 3 (B1 - B0), T1 = 3 (B3 - B2).
#include <array>
#include <vector>

#include "glyphscan/raster/bezier.hpp"
#include "glyphscan/raster/geometry.hpp"

namespace glyphscan {

using Mat4 = std::array<std::array<double, 4>, 4>;

Mat4 hermite_basis_matrix();        // M_H
Mat4 hermite_to_power_matrix();     // M (= M_H transposed): power coefficients from Hermite data
Mat4 multiply(const Mat4& a, const Mat4& b);
Mat4 inverse(const Mat4& m);        // Gauss-Jordan with partial pivoting; throws Error when singular
Mat4 identity4();

struct Hermite {
  Vec2 p0, p1, t0, t1;
};

// Power-basis cubic P(t) = a t^3 + b t^2 + c t + d.
struct PowerCubic {
  Vec2 a, b, c, d;
};

std::array<double, 4> hermite_basis(double t);   // H0..H3
std::array<double, 4> hermite_basis_derivative(double t);
Vec2 eval(const Hermite& h, double t);           // sum h_i H_i(t)
Vec2 eval_derivative(const Hermite& h, double t);
PowerCubic to_power(const Hermite& h);           // through M
Hermite to_hermite(const PowerCubic& p);         // through M^-1
Vec2 eval(const PowerCubic& p, double t);        // Horner
Vec2 eval_derivative(const PowerCubic& p, double t);
PowerCubic to_power(const CubicBezier& c);
CubicBezier to_bezier(const Hermite& h);
Hermite to_hermite(const CubicBezier& c);

// Catmull-Rom (cardinal) spline through `points`: segment i runs from P[i] to P[i+1] with tangents
// T_i = (1 - tension) (P[i+1] - P[i-1]) / 2; tension 0 is Catmull-Rom, 1 gives zero tangents.
// Ends of an open spline use phantom points mirrored through the end points (P[-1] = 2 P0 - P1), so the
// end tangent is (1 - tension) (P1 - P0); a closed spline wraps around and has one segment more.
std::vector<Hermite> catmull_rom(const std::vector<Vec2>& points, double tension = 0, bool closed = false);

// Chaikin's corner cutting: each edge (P, Q) is replaced by the points 3/4 P + 1/4 Q and 1/4 P + 3/4 Q.
// An open polyline keeps its two end points. The limit is the uniform quadratic B-spline of the polygon.
std::vector<Vec2> chaikin(const std::vector<Vec2>& points, int iterations, bool closed);
// The uniform quadratic B-spline of a polygon as quadratic Beziers: segment i has control points
// mid(P[i-1], P[i]), P[i], mid(P[i], P[i+1]); an open polygon has its end points doubled (so the curve
// starts and ends there, with a straight piece to the first and last edge midpoints, as Chaikin keeps them).
std::vector<QuadBezier> quadratic_bspline(const std::vector<Vec2>& points, bool closed);

// Continuity at the join of a curve ending at a and one starting at b (a.end should be b.start).
enum class Continuity { None, C0, G1, C1, C2 };
const char* continuity_name(Continuity c);
struct ContinuityTolerance {
  double position = 1e-9;    // |a(1) - b(0)|, in the curves' units
  double angle_deg = 1e-6;   // between a'(1) and b'(0) for G1
  double relative = 1e-9;    // |a'(1) - b'(0)| relative to their size for C1 (and C2 for a'', b'')
};
struct JoinReport {
  Continuity level = Continuity::None;
  double gap = 0;        // |a(1) - b(0)|
  double angle_deg = 0;  // angle between the end tangents (0 = the same direction)
};
JoinReport join_continuity(const Bezier& a, const Bezier& b, const ContinuityTolerance& tol = {});

}  // namespace glyphscan
