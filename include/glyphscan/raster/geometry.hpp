#pragma once
// Plain 2-D value types: points and vectors in pixels (x right, y down) unless a function says otherwise.
// Doubles throughout: curve maths needs the headroom; the filler narrows to float only inside its buffers.
#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

namespace glyphscan {

struct Vec2 {
  double x = 0;
  double y = 0;
  friend constexpr bool operator==(Vec2, Vec2) = default;
};

constexpr Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
constexpr Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
constexpr Vec2 operator-(Vec2 a) { return {-a.x, -a.y}; }
constexpr Vec2 operator*(Vec2 a, double s) { return {a.x * s, a.y * s}; }
constexpr Vec2 operator*(double s, Vec2 a) { return {a.x * s, a.y * s}; }
constexpr Vec2 operator/(Vec2 a, double s) { return {a.x / s, a.y / s}; }
constexpr Vec2& operator+=(Vec2& a, Vec2 b) { return a = a + b; }
constexpr Vec2& operator-=(Vec2& a, Vec2 b) { return a = a - b; }

constexpr double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
// z component of the 3-D cross product: positive when b turns counter-clockwise from a (in y-up terms).
constexpr double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double length(Vec2 a) { return std::hypot(a.x, a.y); }
inline double distance(Vec2 a, Vec2 b) { return length(a - b); }
constexpr Vec2 lerp(Vec2 a, Vec2 b, double t) { return a + (b - a) * t; }
inline bool is_finite(Vec2 a) { return std::isfinite(a.x) && std::isfinite(a.y); }

// Distance from p to the closed segment [a, b].
double distance_to_segment(Vec2 p, Vec2 a, Vec2 b);

// Axis-aligned box; an empty box has x0 > x1.
struct Rect {
  double x0 = std::numeric_limits<double>::infinity();
  double y0 = std::numeric_limits<double>::infinity();
  double x1 = -std::numeric_limits<double>::infinity();
  double y1 = -std::numeric_limits<double>::infinity();

  bool empty() const { return x0 > x1 || y0 > y1; }
  double width() const { return empty() ? 0 : x1 - x0; }
  double height() const { return empty() ? 0 : y1 - y0; }
  void include(Vec2 p) {
    x0 = std::min(x0, p.x);
    y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x);
    y1 = std::max(y1, p.y);
  }
  void include(const Rect& r) {
    if (r.empty()) return;
    include(Vec2{r.x0, r.y0});
    include(Vec2{r.x1, r.y1});
  }
  // Whether the boxes share a point (touching counts), each grown by slack.
  bool meets(const Rect& r, double slack = 0) const {
    return x0 <= r.x1 + slack && r.x0 <= x1 + slack && y0 <= r.y1 + slack && r.y0 <= y1 + slack;
  }
  bool contains(Vec2 p, double slack = 0) const {
    return p.x >= x0 - slack && p.x <= x1 + slack && p.y >= y0 - slack && p.y <= y1 + slack;
  }
};

Rect bounds_of(std::span<const Vec2> points);

}  // namespace glyphscan
