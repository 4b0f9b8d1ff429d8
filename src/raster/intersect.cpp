#include "glyphscan/raster/intersect.hpp"

#include <algorithm>
#include <cmath>

namespace glyphscan {
namespace {

struct Piece {
  Bezier curve;
  double t0, t1;
};

void merge_close(std::vector<Intersection>& hits, double tolerance) {
  std::sort(hits.begin(), hits.end(), [](const Intersection& a, const Intersection& b) { return a.t < b.t; });
  std::vector<Intersection> out;
  const double merge = std::max(1e3 * tolerance, kIntersectionMergeParam);
  for (const Intersection& h : hits) {
    bool dup = false;
    for (const Intersection& o : out)
      if (std::fabs(o.t - h.t) <= merge && std::fabs(o.u - h.u) <= merge) dup = true;
    if (!dup) out.push_back(h);
  }
  hits = std::move(out);
}

// Intersections of a over [0, 1] with b over [0, 1], refined by subdivision; each pair examined takes one
// unit of `work`, and the search stops when it runs out. Each step halves both pieces when they are of a
// size (by their control boxes, within a factor of two), else only the larger: halving both, a long line
// against a tiny curve kept every piece of the curve beside the line's one piece until the line's pieces
// were as small, more pairs than kMaxIntersectionPairs, and the thinning below could drop the crossing's.
std::vector<Intersection> intersect_pieces(const Piece& first, const Piece& second, double tolerance, long& work) {
  std::vector<std::pair<Piece, Piece>> level{{first, second}};
  std::vector<Intersection> hits;
  const Rect whole = [&] {
    Rect r = control_box(first.curve);
    r.include(control_box(second.curve));
    return r;
  }();
  const double slack = 1e-12 * std::max({1.0, whole.width(), whole.height()});
  const int max_depth = 2 * kMaxIntersectionDepth;  // one piece halved per step: twice the steps of both at once
  auto halves = [](const Piece& p) {
    const auto [l, r] = split(p.curve, 0.5);
    const double m = (p.t0 + p.t1) / 2;
    return std::pair<Piece, Piece>{{l, p.t0, m}, {r, m, p.t1}};
  };
  for (int depth = 0; depth <= max_depth && !level.empty(); ++depth) {
    std::vector<std::pair<Piece, Piece>> next;
    for (auto& [a, b] : level) {
      if (--work < 0) break;
      const Rect box_a = control_box(a.curve), box_b = control_box(b.curve);
      if (!box_a.meets(box_b, slack)) continue;
      const bool a_done = a.t1 - a.t0 <= tolerance, b_done = b.t1 - b.t0 <= tolerance;
      if ((a_done && b_done) || depth == max_depth) {
        const double t = (a.t0 + a.t1) / 2, u = (b.t0 + b.t1) / 2;
        hits.push_back({t, u, lerp(eval(a.curve, 0.5), eval(b.curve, 0.5), 0.5)});
        continue;
      }
      const double size_a = box_a.width() + box_a.height(), size_b = box_b.width() + box_b.height();
      const bool split_a = !a_done && (b_done || size_a * 2 >= size_b), split_b = !b_done && (a_done || size_b * 2 >= size_a);
      const std::pair<Piece, Piece> as = split_a ? halves(a) : std::pair<Piece, Piece>{a, a};
      const std::pair<Piece, Piece> bs = split_b ? halves(b) : std::pair<Piece, Piece>{b, b};
      for (const Piece* x : {&as.first, &as.second}) {
        if (!split_a && x == &as.second) break;
        for (const Piece* y : {&bs.first, &bs.second}) {
          if (!split_b && y == &bs.second) break;
          next.emplace_back(*x, *y);
        }
      }
    }
    if (next.size() > static_cast<std::size_t>(kMaxIntersectionPairs)) {
      // Tangent or overlapping curves: keep an even spread of the candidate pairs.
      std::vector<std::pair<Piece, Piece>> thinned;
      const double stride = static_cast<double>(next.size()) / kMaxIntersectionPairs;
      for (int i = 0; i < kMaxIntersectionPairs; ++i) thinned.push_back(next[static_cast<std::size_t>(i * stride)]);
      next = std::move(thinned);
    }
    level = std::move(next);
  }
  merge_close(hits, tolerance);
  return hits;
}

// Whether the curve's tangent stays inside an open half-plane (the hodograph's control vectors all within
// 90 degrees of their sum): then it never turns back and cannot cross itself.
bool turns_less_than_half(const Bezier& c) {
  const Bezier d = derivative(c);
  Vec2 sum{};
  for (Vec2 v : d.points) sum += v;
  if (length(sum) == 0) return false;
  for (Vec2 v : d.points)
    if (dot(v, sum) <= 0.5 * length(v) * length(sum)) return false;  // beyond 60 degrees: split further
  return true;
}

}  // namespace

std::vector<Intersection> intersect_by_subdivision(const Bezier& a, const Bezier& b, double tolerance) {
  long work = kMaxIntersectionWork;
  return intersect_pieces({a, 0, 1}, {b, 0, 1}, tolerance, work);
}

std::vector<Intersection> intersect(const Bezier& a, const Bezier& b, double tolerance) {
  long budget = kMaxIntersectionWork;
  return intersect(a, b, tolerance, budget);
}

std::vector<Intersection> intersect(const Bezier& a, const Bezier& b, double tolerance, long& budget) {
  // Two straight segments are solved directly: most segments of a CJK glyph are lines, and subdividing
  // down to the end point that neighbours share took most of lint's time.
  if (a.degree() == 1 && b.degree() == 1) {
    const Vec2 p = a.points[0], d = a.points[1] - p, q = b.points[0], e = b.points[1] - q;
    const double denom = cross(d, e);
    if (denom != 0) {  // not parallel: at most one point
      const double t = cross(q - p, e) / denom, u = cross(q - p, d) / denom;
      if (t < 0 || t > 1 || u < 0 || u > 1) return {};
      return {{t, u, lerp(p + d * t, q + e * u, 0.5)}};
    }
    // Parallel: apart by more than the tolerance, they never meet; on one line, they meet along the overlap
    // of their parameter ranges, given by its two ends. (The subdivision never separates such a pair and
    // spent its whole budget on each: a contour folding 300 times along one line took lint 14 s.)
    const double dd = dot(d, d), ee = dot(e, e);
    if (dd > 0 && ee > 0) {
      if (std::fabs(cross(d, q - p)) > tolerance * std::sqrt(dd)) return {};
      const double t0 = dot(q - p, d) / dd, t1 = dot(q + e - p, d) / dd;
      const double lo = std::max(0.0, std::min(t0, t1)), hi = std::min(1.0, std::max(t0, t1));
      if (lo > hi) return {};
      std::vector<Intersection> out;
      for (const double t : {lo, hi}) {
        if (!out.empty() && t - out.back().t < kIntersectionMergeParam) break;
        const Vec2 at = p + d * t;
        out.push_back({t, std::clamp(dot(at - q, e) / ee, 0.0, 1.0), at});
      }
      return out;
    }
  }
  if (budget <= 0) return {};
  long work = std::min(budget, kMaxIntersectionWork);
  budget -= work;
  std::vector<Intersection> hits = intersect_pieces({a, 0, 1}, {b, 0, 1}, tolerance, work);
  budget += std::max(work, 0L);  // what this call left unused
  return hits;
}

std::vector<Intersection> self_intersections(const Bezier& c, double tolerance) {
  // Cut the curve into pieces that cannot cross themselves, then intersect every pair of pieces;
  // neighbours share an end point, which is not a crossing and is dropped.
  std::vector<Piece> pieces, todo{{c, 0, 1}};
  constexpr int kMaxPieces = 16;  // a cubic turns back at most twice: a few pieces suffice; degenerate ones stop here
  while (!todo.empty()) {
    Piece p = std::move(todo.back());
    todo.pop_back();
    if (turns_less_than_half(p.curve) || p.t1 - p.t0 < 1e-6 || static_cast<int>(pieces.size() + todo.size()) >= kMaxPieces) {
      pieces.push_back(std::move(p));
      continue;
    }
    const auto [l, r] = split(p.curve, 0.5);
    const double m = (p.t0 + p.t1) / 2;
    todo.push_back({r, m, p.t1});
    todo.push_back({l, p.t0, m});
  }
  std::sort(pieces.begin(), pieces.end(), [](const Piece& x, const Piece& y) { return x.t0 < y.t0; });
  // One work budget for all pairs: a degenerate cubic (fuzz_curves: every point at the origin) makes 16
  // pieces that all overlap, and 120 pairs each at the full budget took seconds.
  std::vector<Intersection> hits;
  long work = kMaxIntersectionWork;
  for (std::size_t i = 0; i < pieces.size(); ++i)
    for (std::size_t j = i + 1; j < pieces.size(); ++j) {
      for (Intersection h : intersect_pieces({pieces[i].curve, 0, 1}, {pieces[j].curve, 0, 1}, tolerance, work)) {
        const double t = pieces[i].t0 + h.t * (pieces[i].t1 - pieces[i].t0);
        const double u = pieces[j].t0 + h.u * (pieces[j].t1 - pieces[j].t0);
        if (u - t < kIntersectionMergeParam * 10) continue;  // a shared end point or a cusp, not a crossing
        hits.push_back({t, u, h.point});
      }
    }
  merge_close(hits, tolerance);
  return hits;
}

std::vector<Intersection> intersect_line(Vec2 p0, Vec2 p1, const Bezier& c, double tolerance) {
  // f(t) = n . (P(t) - p0) with n normal to the line; its Bernstein coefficients are n . (P_i - p0).
  const Vec2 d = p1 - p0;
  const Vec2 n{-d.y, d.x};
  std::vector<double> coeffs;
  for (Vec2 p : c.points) coeffs.push_back(dot(n, p - p0));
  std::vector<Intersection> hits;
  const double len2 = dot(d, d);
  for (double t : bernstein_roots(coeffs, tolerance)) {
    const Vec2 p = eval(c, t);
    hits.push_back({t, len2 > 0 ? dot(p - p0, d) / len2 : 0, p});
  }
  return hits;
}

}  // namespace glyphscan
