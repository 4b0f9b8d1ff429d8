#pragma once
// Bezier segments of degree 1-3 as plain aggregates (control points in pixels, any space works), with
// evaluation by de Casteljau's construction and subdivision at any parameter t.
// Outlines and the flattener use these; t outside [0, 1] extrapolates by the same construction.
#include <utility>

#include "glyphscan/geometry.hpp"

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

}  // namespace glyphscan
