#include "glyphscan/bezier.hpp"

namespace glyphscan {

Vec2 eval(const QuadBezier& q, double t) {
  const Vec2 a = lerp(q.p0, q.p1, t);
  const Vec2 b = lerp(q.p1, q.p2, t);
  return lerp(a, b, t);
}

Vec2 eval(const CubicBezier& c, double t) {
  const Vec2 a = lerp(c.p0, c.p1, t);
  const Vec2 b = lerp(c.p1, c.p2, t);
  const Vec2 d = lerp(c.p2, c.p3, t);
  const Vec2 ab = lerp(a, b, t);
  const Vec2 bd = lerp(b, d, t);
  return lerp(ab, bd, t);
}

std::pair<QuadBezier, QuadBezier> split(const QuadBezier& q, double t) {
  const Vec2 a = lerp(q.p0, q.p1, t);
  const Vec2 b = lerp(q.p1, q.p2, t);
  const Vec2 m = lerp(a, b, t);
  return {{q.p0, a, m}, {m, b, q.p2}};
}

std::pair<CubicBezier, CubicBezier> split(const CubicBezier& c, double t) {
  const Vec2 a = lerp(c.p0, c.p1, t);
  const Vec2 b = lerp(c.p1, c.p2, t);
  const Vec2 d = lerp(c.p2, c.p3, t);
  const Vec2 ab = lerp(a, b, t);
  const Vec2 bd = lerp(b, d, t);
  const Vec2 m = lerp(ab, bd, t);
  return {{c.p0, a, ab, m}, {m, bd, d, c.p3}};
}

CubicBezier elevate(const QuadBezier& q) {
  return {q.p0, q.p0 + (q.p1 - q.p0) * (2.0 / 3.0), q.p2 + (q.p1 - q.p2) * (2.0 / 3.0), q.p2};
}

}  // namespace glyphscan
