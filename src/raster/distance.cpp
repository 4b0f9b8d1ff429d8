// Signed distance fields (raster/distance.hpp has the method).
#include "glyphscan/raster/distance.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "glyphscan/raster/bezier.hpp"
#include "glyphscan/raster/error.hpp"
#include "glyphscan/raster/intersect.hpp"
#include "glyphscan/raster/names.hpp"

namespace glyphscan {
namespace {

// Curves a field is made from at most (after cubics become quadratics): every pair is intersected once,
// so the work grows with the square; glyphs have tens to a few thousand.
constexpr std::size_t kMaxDistanceCurves = 20000;
// How far off a piece's middle its two sides are tested, in pixels.
constexpr double kSideOffsetPx = 1e-6;

// A line (p1 unused: kind Line) or a quadratic, the only curves a field measures.
struct Curve {
  bool quad = false;
  Vec2 p0, p1, p2;
  Vec2 at(double t) const {
    if (!quad) return p0 + t * (p2 - p0);
    const double s = 1 - t;
    return s * s * p0 + 2 * s * t * p1 + t * t * p2;
  }
  Vec2 tangent(double t) const { return quad ? 2 * (1 - t) * (p1 - p0) + 2 * t * (p2 - p1) : p2 - p0; }
  Bezier bezier() const { return quad ? to_bezier(QuadBezier{p0, p1, p2}) : Bezier{{p0, p2}}; }
};

// The cubic as quadratics within `tol`: the midpoint quadratic (control point (3 (P1 + P2) - P0 - P3) / 4)
// is within sqrt(3)/36 |P3 - 3 P2 + 3 P1 - P0| of the cubic; each halving divides that by 8.
void add_cubic(const CubicBezier& c, double tol, std::vector<Curve>& out, int depth = 0) {
  const Vec2 d = c.p3 - 3.0 * c.p2 + 3.0 * c.p1 - c.p0;
  if (depth >= 16 || std::sqrt(3.0) / 36 * length(d) <= tol) {
    out.push_back({true, c.p0, 0.25 * (3.0 * (c.p1 + c.p2) - c.p0 - c.p3), c.p3});
    return;
  }
  const auto [left, right] = split(c, 0.5);
  add_cubic(left, tol, out, depth + 1);
  add_cubic(right, tol, out, depth + 1);
}

std::vector<Curve> curves_of(const Outline& outline) {
  std::vector<Curve> curves;
  auto add = [&](const Curve& c) {
    if (curves.size() >= kMaxDistanceCurves)
      throw Error("outline of more than " + std::to_string(kMaxDistanceCurves) + " curves: too complex for a distance field");
    curves.push_back(c);
  };
  for (std::size_t k = 0; k < outline.contour_count(); ++k) {
    const auto segments = outline.contour(k);
    if (segments.empty()) continue;
    for (const Segment& s : segments) {
      switch (s.kind) {
        case SegmentKind::Line: add({false, s.p[0], {}, s.p[1]}); break;
        case SegmentKind::Quad: add({true, s.p[0], s.p[1], s.p[2]}); break;
        case SegmentKind::Cubic: {
          std::vector<Curve> quads;
          add_cubic(s.cubic(), kDistanceCubicTolerancePx, quads);
          for (const Curve& q : quads) add(q);
          break;
        }
      }
    }
    if (segments.back().end() != segments.front().start()) add({false, segments.back().end(), {}, segments.front().start()});
  }
  return curves;
}

// The winding number of the outline's curves around p: crossings of the ray from p to +x, each monotonic
// piece of a curve counted on [lower end, upper end), so that a crossing at a shared end counts once.
int winding_at(const std::vector<Curve>& curves, Vec2 p) {
  int w = 0;
  auto piece = [&](const Curve& c, double ta, double tb) {
    const Vec2 a = c.at(ta), b = c.at(tb);
    if (a.y == b.y) return;
    const bool down = b.y > a.y;
    const double lo = down ? a.y : b.y, hi = down ? b.y : a.y;
    if (p.y < lo || p.y >= hi) return;
    double x;
    if (p.y == a.y) {
      x = a.x;
    } else if (!c.quad) {
      x = a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x);
    } else {  // y(t) = p.y on [ta, tb], where y is monotonic: bisection to the last bit
      double t0 = ta, t1 = tb;
      for (int i = 0; i < 64 && t0 != t1; ++i) {
        const double tm = 0.5 * (t0 + t1);
        if (tm == t0 || tm == t1) break;
        ((c.at(tm).y < p.y) == down ? t0 : t1) = tm;
      }
      x = c.at(0.5 * (t0 + t1)).x;
    }
    if (x > p.x) w += down ? 1 : -1;
  };
  for (const Curve& c : curves) {
    if (!c.quad) {
      piece(c, 0, 1);
      continue;
    }
    // The quadratic's y turns at most once, where y'(t) = 0.
    const double d = c.p0.y - 2 * c.p1.y + c.p2.y;
    const double t = d != 0 ? (c.p0.y - c.p1.y) / d : -1;
    if (t > 0 && t < 1) {
      piece(c, 0, t);
      piece(c, t, 1);
    } else {
      piece(c, 0, 1);
    }
  }
  return w;
}

bool inside(int winding, FillRule rule) { return rule == FillRule::NonZero ? winding != 0 : (winding & 1) != 0; }

// A part [t0, t1] of a curve on the region's boundary, with its control box.
struct Piece {
  Curve curve;
  double t0, t1;
  Rect box;
};

std::vector<Piece> boundary_of(const std::vector<Curve>& curves, FillRule rule) {
  std::vector<std::vector<double>> cuts(curves.size(), std::vector<double>{0.0, 1.0});
  std::vector<Rect> boxes(curves.size());
  for (std::size_t i = 0; i < curves.size(); ++i) {
    boxes[i].include(curves[i].p0);
    boxes[i].include(curves[i].p2);
    if (curves[i].quad) boxes[i].include(curves[i].p1);
  }
  // Each pair has its own allowance, so that one pair of curves that never separate (tangent where they meet,
  // as a contour's smooth joins are, or coincident) cannot leave the others unsearched; all of them
  // together draw on one more, so that a hostile outline's time stays bounded.
  long total = kMaxIntersectionWork * 4096;
  for (std::size_t i = 0; i < curves.size(); ++i)
    for (std::size_t j = i + 1; j < curves.size(); ++j) {
      const Rect &a = boxes[i], &b = boxes[j];
      if (a.x1 < b.x0 || b.x1 < a.x0 || a.y1 < b.y0 || b.y1 < a.y0) continue;
      long budget = std::min<long>(kMaxIntersectionWork, total);
      const long before = budget;
      const std::vector<Intersection> hits = intersect(curves[i].bezier(), curves[j].bezier(), 1e-12, budget);
      total -= before - budget;
      for (const Intersection& hit : hits) {
        cuts[i].push_back(hit.t);
        cuts[j].push_back(hit.u);
      }
    }
  std::vector<Piece> pieces;
  for (std::size_t i = 0; i < curves.size(); ++i) {
    std::vector<double>& t = cuts[i];
    std::sort(t.begin(), t.end());
    for (std::size_t k = 0; k + 1 < t.size(); ++k) {
      const double t0 = std::clamp(t[k], 0.0, 1.0), t1 = std::clamp(t[k + 1], 0.0, 1.0);
      if (!(t1 > t0)) continue;
      const double tm = 0.5 * (t0 + t1);
      const Vec2 m = curves[i].at(tm), tangent = curves[i].tangent(tm);
      const double len = length(tangent);
      if (!(len > 0)) continue;
      const Vec2 n{-tangent.y / len * kSideOffsetPx, tangent.x / len * kSideOffsetPx};
      if (inside(winding_at(curves, m + n), rule) == inside(winding_at(curves, m - n), rule)) continue;
      Piece piece{curves[i], t0, t1, boxes[i]};
      pieces.push_back(piece);
    }
  }
  return pieces;
}

// The real roots of c3 t^3 + c2 t^2 + c1 t + c0 (Cardano's formula, trigonometric for three real roots),
// each polished by a Newton step. Returns how many.
int cubic_roots(double c3, double c2, double c1, double c0, double roots[3]) {
  const double scale = std::abs(c2) + std::abs(c1) + std::abs(c0);
  if (std::abs(c3) <= 1e-14 * scale) {  // a quadratic (or less)
    if (std::abs(c2) <= 1e-14 * (std::abs(c1) + std::abs(c0))) {
      if (c1 == 0) return 0;
      roots[0] = -c0 / c1;
      return 1;
    }
    const double disc = c1 * c1 - 4 * c2 * c0;
    if (disc < 0) return 0;
    const double q = -0.5 * (c1 + std::copysign(std::sqrt(disc), c1));
    roots[0] = q / c2;
    if (q == 0) return 1;
    roots[1] = c0 / q;
    return 2;
  }
  const double a = c2 / c3, b = c1 / c3, c = c0 / c3;
  const double p = b - a * a / 3, q = 2 * a * a * a / 27 - a * b / 3 + c;
  const double disc = q * q / 4 + p * p * p / 27;
  int n;
  if (disc > 0) {
    const double s = std::sqrt(disc);
    roots[0] = std::cbrt(-q / 2 + s) + std::cbrt(-q / 2 - s) - a / 3;
    n = 1;
  } else if (p == 0) {
    roots[0] = -a / 3;
    n = 1;
  } else {
    const double r = 2 * std::sqrt(-p / 3);
    const double phi = std::acos(std::clamp(3 * q / (p * r), -1.0, 1.0));
    for (int k = 0; k < 3; ++k) roots[k] = r * std::cos((phi - 2 * std::numbers::pi * k) / 3) - a / 3;
    n = 3;
  }
  for (int k = 0; k < n; ++k) {
    const double t = roots[k], f = ((c3 * t + c2) * t + c1) * t + c0, df = (3 * c3 * t + 2 * c2) * t + c1;
    if (df != 0) roots[k] = t - f / df;
  }
  return n;
}

// The squared distance from p to the piece.
double squared_distance(const Piece& piece, Vec2 p) {
  const Curve& c = piece.curve;
  auto at = [&](double t) {
    const Vec2 d = c.at(t) - p;
    return dot(d, d);
  };
  double best = std::min(at(piece.t0), at(piece.t1));
  if (!c.quad) {
    const Vec2 e = c.p2 - c.p0;
    const double ee = dot(e, e);
    if (ee > 0) {
      const double t = dot(p - c.p0, e) / ee;
      if (t > piece.t0 && t < piece.t1) best = std::min(best, at(t));
    }
    return best;
  }
  // B(t) = A t^2 + B t + C; d/dt |B(t) - p|^2 / 2 = (2 A t + B) . (A t^2 + B t + C - p), a cubic.
  const Vec2 A = c.p0 - 2.0 * c.p1 + c.p2, B = 2.0 * (c.p1 - c.p0), C = c.p0 - p;
  double roots[3];
  const int n = cubic_roots(2 * dot(A, A), 3 * dot(A, B), dot(B, B) + 2 * dot(A, C), dot(B, C), roots);
  for (int k = 0; k < n; ++k)
    if (roots[k] > piece.t0 && roots[k] < piece.t1) best = std::min(best, at(roots[k]));
  return best;
}

double squared_box_distance(const Rect& box, Vec2 p) {
  const double dx = std::max({box.x0 - p.x, 0.0, p.x - box.x1}), dy = std::max({box.y0 - p.y, 0.0, p.y - box.y1});
  return dx * dx + dy * dy;
}

}  // namespace

void check_spread(double spread_px) {
  if (!(spread_px >= kMinSpreadPx && spread_px <= kMaxSpreadPx))
    throw Error("spread " + exact_number(spread_px) + " px is out of range (valid: " + exact_number(kMinSpreadPx) + " to " +
                exact_number(kMaxSpreadPx) + ")");
}

DistanceField signed_distance(const Outline& outline, int width, int height, double spread_px) {
  check_spread(spread_px);
  check_canvas_size(width, height);
  outline.validate();
  const std::vector<Curve> curves = curves_of(outline);
  const std::vector<Piece> pieces = boundary_of(curves, outline.fill_rule);
  DistanceField field;
  field.width = width;
  field.height = height;
  field.spread_px = spread_px;
  field.distances.assign(static_cast<std::size_t>(width) * height, static_cast<float>(-spread_px));
  const double spread2 = spread_px * spread_px;
  std::size_t nearest = 0;  // the piece nearest the pixel before: usually nearest this one too
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const Vec2 p{x + 0.5, y + 0.5};
      double best = spread2;
      if (!pieces.empty()) best = std::min(best, squared_distance(pieces[nearest], p));
      for (std::size_t k = 0; k < pieces.size(); ++k) {
        if (squared_box_distance(pieces[k].box, p) >= best) continue;
        const double d = squared_distance(pieces[k], p);
        if (d < best) {
          best = d;
          nearest = k;
        }
      }
      const double d = std::min(std::sqrt(best), spread_px);
      field.distances[static_cast<std::size_t>(y) * width + x] =
          static_cast<float>(inside(winding_at(curves, p), outline.fill_rule) ? d : -d);
    }
  return field;
}

std::uint8_t sdf_byte(double distance_px, double spread_px) {
  const double steps = std::min(std::trunc(std::abs(distance_px) / spread_px * 128), distance_px > 0 ? 127.0 : 128.0);
  return static_cast<std::uint8_t>(distance_px < 0 ? 128 - steps : 128 + steps);
}

GrayImage sdf_bytes(const DistanceField& field) {
  GrayImage out(field.width, field.height);
  for (int y = 0; y < field.height; ++y)
    for (int x = 0; x < field.width; ++x) out.at(x, y) = sdf_byte(field.at(x, y), field.spread_px);
  return out;
}

double sdf_distance(std::uint8_t byte, double spread_px) {
  const double step = spread_px / 128;
  if (byte == 128) return 0;
  return byte > 128 ? (byte - 127.5) * step : (byte - 128.5) * step;
}

}  // namespace glyphscan
