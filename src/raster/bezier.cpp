#include "glyphscan/raster/bezier.hpp"

#include <algorithm>
#include <cmath>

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

namespace glyphscan {

Bezier to_bezier(const QuadBezier& q) { return {{q.p0, q.p1, q.p2}}; }
Bezier to_bezier(const CubicBezier& c) { return {{c.p0, c.p1, c.p2, c.p3}}; }
CubicBezier to_cubic(const Bezier& b) { return {b.points[0], b.points[1], b.points[2], b.points[3]}; }

std::vector<std::vector<Vec2>> de_casteljau_pyramid(const Bezier& b, double t) {
  std::vector<std::vector<Vec2>> levels{b.points};
  while (levels.back().size() > 1) {
    const std::vector<Vec2>& prev = levels.back();
    std::vector<Vec2> next(prev.size() - 1);
    for (std::size_t i = 0; i + 1 < prev.size(); ++i) next[i] = lerp(prev[i], prev[i + 1], t);
    levels.push_back(std::move(next));
  }
  return levels;
}

Vec2 eval(const Bezier& b, double t) {
  std::vector<Vec2> p = b.points;
  for (std::size_t n = p.size(); n > 1; --n)
    for (std::size_t i = 0; i + 1 < n; ++i) p[i] = lerp(p[i], p[i + 1], t);
  return p[0];
}

double binomial(int n, int k) {
  if (k < 0 || k > n) return 0;
  double r = 1;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

double bernstein(int i, int n, double t) { return binomial(n, i) * std::pow(t, i) * std::pow(1 - t, n - i); }

Vec2 eval_bernstein(const Bezier& b, double t) {
  Vec2 sum{};
  const int n = b.degree();
  for (int i = 0; i <= n; ++i) sum += bernstein(i, n, t) * b.points[i];
  return sum;
}

Bezier derivative(const Bezier& b) {
  const int n = b.degree();
  Bezier d;
  for (int i = 0; i < n; ++i) d.points.push_back(n * (b.points[i + 1] - b.points[i]));
  if (d.points.size() == 1) d.points.push_back(d.points[0]);  // a constant, kept as a degree-1 curve
  return d;
}

Bezier elevate(const Bezier& b) {
  const int n = b.degree();
  Bezier e;
  e.points.push_back(b.points[0]);
  for (int i = 1; i <= n; ++i) {
    const double a = static_cast<double>(i) / (n + 1);
    e.points.push_back(a * b.points[i - 1] + (1 - a) * b.points[i]);
  }
  e.points.push_back(b.points[n]);
  return e;
}

std::pair<Bezier, Bezier> split(const Bezier& b, double t) {
  // The pyramid's two edges, computed in one scratch row (subdivision is hot in intersection).
  const std::size_t n = b.points.size();
  Bezier left, right;
  left.points.resize(n);
  right.points.resize(n);
  std::vector<Vec2> p = b.points;
  for (std::size_t k = 0; k < n; ++k) {
    left.points[k] = p[0];
    right.points[n - 1 - k] = p[n - 1 - k];
    for (std::size_t i = 0; i + 1 < n - k; ++i) p[i] = lerp(p[i], p[i + 1], t);
  }
  return {left, right};
}

Bezier segment(const Bezier& b, double t0, double t1) {
  // Two splits: keep [t0, 1] then cut it at the remapped t1, or keep [0, t1] then cut at the remapped t0,
  // whichever remap divides by the larger number (t0 = 1 or t1 = 0 would divide by zero).
  if (std::fabs(1 - t0) >= std::fabs(t1)) return split(split(b, t0).second, (t1 - t0) / (1 - t0)).first;
  return split(split(b, t1).first, t0 / t1).second;
}

std::vector<Vec2> power_coefficients(const Bezier& b) {
  // c_k = C(n, k) sum_{i <= k} (-1)^(k - i) C(k, i) P_i
  const int n = b.degree();
  std::vector<Vec2> c(n + 1);
  for (int k = 0; k <= n; ++k) {
    Vec2 s{};
    for (int i = 0; i <= k; ++i) s += (((k - i) % 2) ? -1.0 : 1.0) * binomial(k, i) * b.points[i];
    c[k] = binomial(n, k) * s;
  }
  return c;
}

Vec2 eval_power(const std::vector<Vec2>& c, double t) {
  Vec2 r{};
  for (std::size_t k = c.size(); k-- > 0;) r = r * t + c[k];
  return r;
}

Rect control_box(const Bezier& b) { return bounds_of(b.points); }

std::vector<double> bernstein_roots(const std::vector<double>& coefficients, double tolerance) {
  std::vector<double> roots;
  struct Interval {
    std::vector<double> c;
    double t0, t1;
    int depth;
  };
  constexpr int kMaxDepth = 60;
  constexpr std::size_t kMaxRoots = 64;
  std::vector<Interval> stack{{coefficients, 0, 1, 0}};
  while (!stack.empty() && roots.size() < kMaxRoots) {
    Interval iv = std::move(stack.back());
    stack.pop_back();
    double lo = iv.c[0], hi = iv.c[0];
    for (double v : iv.c) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    // The hull stays strictly on one side of zero: no root here. A zero coefficient keeps the interval,
    // since a root may sit exactly on its end (a split point).
    if (lo > 0 || hi < 0) continue;
    const bool all_zero = lo == 0 && hi == 0;
    if (iv.t1 - iv.t0 <= tolerance || iv.depth == kMaxDepth || all_zero) {
      const double t = (iv.t0 + iv.t1) / 2;
      if (roots.empty() || t - roots.back() > 10 * tolerance) roots.push_back(t);
      continue;
    }
    // Split the scalar curve at 1/2 by de Casteljau (in Bernstein coefficients).
    std::vector<double> p = iv.c, left, right;
    const std::size_t n = p.size();
    left.push_back(p[0]);
    right.push_back(p[n - 1]);
    for (std::size_t k = 1; k < n; ++k) {
      for (std::size_t i = 0; i + k < n; ++i) p[i] = (p[i] + p[i + 1]) / 2;
      left.push_back(p[0]);
      right.push_back(p[n - 1 - k]);
    }
    std::reverse(right.begin(), right.end());
    const double mid = (iv.t0 + iv.t1) / 2;
    stack.push_back({std::move(right), mid, iv.t1, iv.depth + 1});  // popped second: roots come out sorted
    stack.push_back({std::move(left), iv.t0, mid, iv.depth + 1});
  }
  return roots;
}

Rect tight_box(const Bezier& b) {
  Rect r;
  r.include(b.points.front());
  r.include(b.points.back());
  const Bezier d = derivative(b);
  for (int axis = 0; axis < 2; ++axis) {
    std::vector<double> c;
    for (Vec2 p : d.points) c.push_back(axis == 0 ? p.x : p.y);
    for (double t : bernstein_roots(c, 1e-10)) r.include(eval(b, t));
  }
  return r;
}

std::vector<Vec2> convex_hull(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(), [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  std::vector<Vec2> hull(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {  // lower chain
    while (k >= 2 && cross(hull[k - 1] - hull[k - 2], p[i] - hull[k - 2]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {  // upper chain
    while (k >= lower && cross(hull[k - 1] - hull[k - 2], p[i] - hull[k - 2]) <= 0) --k;
    hull[k++] = p[i];
  }
  hull.resize(k - 1);
  return hull;
}

bool inside_convex_polygon(const std::vector<Vec2>& hull, Vec2 p, double slack) {
  if (hull.size() == 1) return distance(hull[0], p) <= slack;
  if (hull.size() == 2) return distance_to_segment(p, hull[0], hull[1]) <= slack;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Vec2 a = hull[i], b = hull[(i + 1) % hull.size()];
    if (cross(b - a, p - a) < -slack * length(b - a)) return false;
  }
  return true;
}

}  // namespace glyphscan
