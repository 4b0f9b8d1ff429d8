#include "reference.hpp"

#include <cmath>

namespace glyphscan::reference {

double signed_area(const std::vector<Vec2>& poly) {
  double a = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) a += cross(poly[i], poly[(i + 1) % poly.size()]);
  return a / 2;
}

namespace {

// Keep the part of `in` where side(p) >= 0; side is affine, so the crossing is found by interpolation.
template <class Side>
std::vector<Vec2> clip(const std::vector<Vec2>& in, Side side) {
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const Vec2 a = in[i], b = in[(i + 1) % in.size()];
    const double sa = side(a), sb = side(b);
    if (sa >= 0) out.push_back(a);
    if ((sa >= 0) != (sb >= 0)) out.push_back(lerp(a, b, sa / (sa - sb)));
  }
  return out;
}

}  // namespace

double pixel_coverage(const Polygons& polys, FillRule rule, int px, int py) {
  double w = 0;
  for (std::size_t i = 0; i < polys.count(); ++i) {
    const auto span = polys.polygon(i);
    std::vector<Vec2> p(span.begin(), span.end());
    p = clip(p, [&](Vec2 v) { return v.x - px; });
    p = clip(p, [&](Vec2 v) { return px + 1 - v.x; });
    p = clip(p, [&](Vec2 v) { return v.y - py; });
    p = clip(p, [&](Vec2 v) { return py + 1 - v.y; });
    if (p.size() >= 3) w += signed_area(p);
  }
  const double a = std::fabs(w);
  if (rule == FillRule::NonZero) return std::min(a, 1.0);
  const double f = a - 2 * std::floor(a / 2);
  return f > 1 ? 2 - f : f;
}

}  // namespace glyphscan::reference
