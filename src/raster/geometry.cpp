#include "glyphscan/raster/geometry.hpp"

namespace glyphscan {

double distance_to_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = dot(ab, ab);
  if (len2 == 0) return distance(p, a);
  const double t = std::clamp(dot(p - a, ab) / len2, 0.0, 1.0);
  return distance(p, a + ab * t);
}

Rect bounds_of(std::span<const Vec2> points) {
  Rect r;
  for (Vec2 p : points) r.include(p);
  return r;
}

}  // namespace glyphscan
