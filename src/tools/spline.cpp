#include "glyphscan/tools/spline.hpp"

#include <cmath>
#include <numbers>

#include "glyphscan/raster/error.hpp"

namespace glyphscan {

Mat4 hermite_basis_matrix() { return {{{2, -3, 0, 1}, {-2, 3, 0, 0}, {1, -2, 1, 0}, {1, -1, 0, 0}}}; }
Mat4 hermite_to_power_matrix() { return {{{2, -2, 1, 1}, {-3, 3, -2, -1}, {0, 0, 1, 0}, {1, 0, 0, 0}}}; }
Mat4 identity4() { return {{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}}; }

Mat4 multiply(const Mat4& a, const Mat4& b) {
  Mat4 r{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) r[i][j] += a[i][k] * b[k][j];
  return r;
}

Mat4 inverse(const Mat4& m) {
  Mat4 a = m, inv = identity4();
  for (int col = 0; col < 4; ++col) {
    int pivot = col;
    for (int r = col + 1; r < 4; ++r)
      if (std::fabs(a[r][col]) > std::fabs(a[pivot][col])) pivot = r;
    if (std::fabs(a[pivot][col]) < 1e-12) throw Error("matrix is singular");
    std::swap(a[col], a[pivot]);
    std::swap(inv[col], inv[pivot]);
    const double d = a[col][col];
    for (int j = 0; j < 4; ++j) {
      a[col][j] /= d;
      inv[col][j] /= d;
    }
    for (int r = 0; r < 4; ++r) {
      if (r == col) continue;
      const double f = a[r][col];
      for (int j = 0; j < 4; ++j) {
        a[r][j] -= f * a[col][j];
        inv[r][j] -= f * inv[col][j];
      }
    }
  }
  return inv;
}

std::array<double, 4> hermite_basis(double t) {
  const Mat4 mh = hermite_basis_matrix();
  const double p[4] = {t * t * t, t * t, t, 1};
  std::array<double, 4> h{};
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 4; ++k) h[i] += mh[i][k] * p[k];
  return h;
}

std::array<double, 4> hermite_basis_derivative(double t) {
  const Mat4 mh = hermite_basis_matrix();
  const double p[4] = {3 * t * t, 2 * t, 1, 0};
  std::array<double, 4> h{};
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 4; ++k) h[i] += mh[i][k] * p[k];
  return h;
}

Vec2 eval(const Hermite& h, double t) {
  const auto b = hermite_basis(t);
  return b[0] * h.p0 + b[1] * h.p1 + b[2] * h.t0 + b[3] * h.t1;
}

Vec2 eval_derivative(const Hermite& h, double t) {
  const auto b = hermite_basis_derivative(t);
  return b[0] * h.p0 + b[1] * h.p1 + b[2] * h.t0 + b[3] * h.t1;
}

namespace {

// rows of m applied to the 4-vector of points v
std::array<Vec2, 4> apply(const Mat4& m, const std::array<Vec2, 4>& v) {
  std::array<Vec2, 4> r{};
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 4; ++k) r[i] += m[i][k] * v[k];
  return r;
}

}  // namespace

PowerCubic to_power(const Hermite& h) {
  const auto r = apply(hermite_to_power_matrix(), {h.p0, h.p1, h.t0, h.t1});
  return {r[0], r[1], r[2], r[3]};
}

Hermite to_hermite(const PowerCubic& p) {
  const auto r = apply(inverse(hermite_to_power_matrix()), {p.a, p.b, p.c, p.d});
  return {r[0], r[1], r[2], r[3]};
}

Vec2 eval(const PowerCubic& p, double t) { return ((p.a * t + p.b) * t + p.c) * t + p.d; }
Vec2 eval_derivative(const PowerCubic& p, double t) { return (3.0 * p.a * t + 2.0 * p.b) * t + p.c; }

PowerCubic to_power(const CubicBezier& c) { return to_power(to_hermite(c)); }
CubicBezier to_bezier(const Hermite& h) { return {h.p0, h.p0 + h.t0 / 3.0, h.p1 - h.t1 / 3.0, h.p1}; }
Hermite to_hermite(const CubicBezier& c) { return {c.p0, c.p3, 3.0 * (c.p1 - c.p0), 3.0 * (c.p3 - c.p2)}; }

std::vector<Hermite> catmull_rom(const std::vector<Vec2>& p, double tension, bool closed) {
  std::vector<Hermite> out;
  const std::size_t n = p.size();
  if (n < 2) return out;
  auto at = [&](long i) -> Vec2 {
    if (closed) return p[static_cast<std::size_t>((i % static_cast<long>(n) + static_cast<long>(n)) % static_cast<long>(n))];
    if (i < 0) return 2.0 * p[0] - p[1];
    if (i >= static_cast<long>(n)) return 2.0 * p[n - 1] - p[n - 2];
    return p[static_cast<std::size_t>(i)];
  };
  const double k = (1 - tension) / 2;
  const long segments = closed ? static_cast<long>(n) : static_cast<long>(n) - 1;
  for (long i = 0; i < segments; ++i)
    out.push_back({at(i), at(i + 1), k * (at(i + 1) - at(i - 1)), k * (at(i + 2) - at(i))});
  return out;
}

std::vector<Vec2> chaikin(const std::vector<Vec2>& points, int iterations, bool closed) {
  std::vector<Vec2> cur = points;
  for (int it = 0; it < iterations && cur.size() >= 2; ++it) {
    std::vector<Vec2> next;
    const std::size_t n = cur.size();
    const std::size_t edges = closed ? n : n - 1;
    if (!closed) next.push_back(cur.front());
    for (std::size_t i = 0; i < edges; ++i) {
      const Vec2 a = cur[i], b = cur[(i + 1) % n];
      next.push_back(0.75 * a + 0.25 * b);
      next.push_back(0.25 * a + 0.75 * b);
    }
    if (!closed) next.push_back(cur.back());
    cur = std::move(next);
  }
  return cur;
}

std::vector<QuadBezier> quadratic_bspline(const std::vector<Vec2>& p, bool closed) {
  std::vector<QuadBezier> out;
  const std::size_t n = p.size();
  if (n < 3) return out;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 prev = closed ? p[(i + n - 1) % n] : p[i == 0 ? 0 : i - 1];
    const Vec2 next = closed ? p[(i + 1) % n] : p[std::min(i + 1, n - 1)];
    out.push_back({lerp(prev, p[i], 0.5), p[i], lerp(p[i], next, 0.5)});
  }
  return out;
}

const char* continuity_name(Continuity c) {
  switch (c) {
    case Continuity::None: return "none";
    case Continuity::C0: return "C0";
    case Continuity::G1: return "G1";
    case Continuity::C1: return "C1";
    case Continuity::C2: return "C2";
  }
  return "?";
}

JoinReport join_continuity(const Bezier& a, const Bezier& b, const ContinuityTolerance& tol) {
  JoinReport r;
  r.gap = distance(a.points.back(), b.points.front());
  const Vec2 da = eval(derivative(a), 1), db = eval(derivative(b), 0);
  const double la = length(da), lb = length(db);
  // atan2 of cross and dot keeps full precision near 0 degrees, where acos would not.
  if (la > 0 && lb > 0) r.angle_deg = std::atan2(std::fabs(cross(da, db)), dot(da, db)) * 180 / std::numbers::pi;
  if (r.gap > tol.position) return r;
  r.level = Continuity::C0;
  if (la == 0 || lb == 0 || r.angle_deg > tol.angle_deg) return r;
  r.level = Continuity::G1;
  const double scale = std::max(la, lb);
  if (distance(da, db) > tol.relative * scale) return r;
  r.level = Continuity::C1;
  if (a.degree() < 2 || b.degree() < 2) return r;  // C2 is defined where both have second derivatives
  const Vec2 dda = eval(derivative(derivative(a)), 1), ddb = eval(derivative(derivative(b)), 0);
  if (distance(dda, ddb) <= tol.relative * std::max({length(dda), length(ddb), scale})) r.level = Continuity::C2;
  return r;
}

}  // namespace glyphscan
