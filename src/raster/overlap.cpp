#include "glyphscan/raster/overlap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "glyphscan/raster/geometry.hpp"

namespace glyphscan {
namespace {

// -1, 0 or +1 as `to` is below, at or above `from`.
int step_sign(double from, double to) { return (to > from) - (to < from); }

// x of the line through a and b (not flat) at height y.
double x_at_height(Vec2 a, Vec2 b, double y) { return a.x + (y - a.y) / (b.y - a.y) * (b.x - a.x); }

// One half of OverlapClassifier::meet: every vertex of chain p from p[i] down to `bottom` against chain q
// at its height (q[j] is q's first vertex at or below p[i]), each gap, signed flip * (x of p - x of q),
// beyond kOverlapTouchPx on the side of all the others. With skip_levels, the vertices at a height where
// q has vertices too are left out: the first half tested them.
using Meeting = OverlapClassifier::Meeting;

Meeting vertices_apart(const Vec2* p, std::uint32_t i, std::uint32_t n, const Vec2* q, std::uint32_t j, std::uint32_t m,
                       double bottom, double flip, bool skip_levels, const Vec2 (&shared)[2], double& side, std::size_t& work) {
  // gap * (height of the edge it was measured on), and that height times the tolerance.
  auto apart = [&side](double gap, double touch) {
    if (side == 0) side = gap > touch ? 1 : gap < -touch ? -1 : 0;
    return gap * side > touch;
  };
  for (; i < n && p[i].y <= bottom; ++i) {
    if (++work > kMaxOverlapPairs) return Meeting::TooMuchWork;
    const Vec2 v = p[i];
    while (q[j].y < v.y) ++j;  // q reaches v's height: v.y <= bottom
    if (q[j].y > v.y) {        // inside q's edge j-1 -> j (j > 0: q starts at or above top)
      const Vec2 o = q[j - 1], d = q[j] - o;
      if (!apart(flip * ((v.x - o.x) * d.y - (v.y - o.y) * d.x), kOverlapTouchPx * d.y)) return Meeting::Meet;
      continue;
    }
    if (skip_levels) continue;
    for (std::uint32_t k = j; k < m && q[k].y == v.y; ++k)
      if (!(v == q[k] && (v == shared[0] || v == shared[1])) && !apart(flip * (v.x - q[k].x), kOverlapTouchPx))
        return Meeting::Meet;
  }
  return Meeting::Apart;
}

}  // namespace


// Cuts one polygon into chains. A chain starts where the walk turns back in y or in x: at the start of
// the first edge whose y direction is the opposite of the last non-horizontal edge's before it, or whose
// x direction is the opposite of the last non-vertical edge's in the chain. Repeated vertices are
// dropped and each flat run (consecutive edges on one horizontal line) is cut to its two ends: flat edges
// add no winding, so the region is the same, and a run folding back over itself is no meeting.
void OverlapClassifier::add_polygon(std::span<const Vec2> polygon) {
  const std::size_t size = polygon.size();
  std::size_t from = 0;  // a vertex reached by an edge that is not flat, so that no run wraps around
  while (from < size && polygon[from].y == polygon[from == 0 ? size - 1 : from - 1].y) ++from;
  if (from == size) return;  // all flat (or empty): no height, no winding, nothing to meet
  if (ring_.size() < 2 * size) ring_.resize(2 * size);
  Vec2* ring = ring_.data();
  std::size_t n = 0;
  auto keep = [&](Vec2 p) {
    if (n > 0 && p == ring[n - 1]) return;
    if (n >= 2 && ring[n - 1].y == p.y && ring[n - 2].y == p.y) {  // a run goes on: move its end
      ring[n - 1] = p;
      if (p == ring[n - 2]) --n;
      return;
    }
    ring[n++] = p;
  };
  for (std::size_t i = from; i < size; ++i) keep(polygon[i]);
  for (std::size_t i = 0; i < from; ++i) keep(polygon[i]);
  if (n < 3) return;  // a line there and back: no area, no winding anywhere
  const int s = step_sign(ring[n - 1].y, ring[0].y);  // the closing edge is not flat
  std::size_t start = 0;
  while (step_sign(ring[start].y, ring[start + 1 == n ? 0 : start + 1].y) != -s) ++start;  // a closed walk comes back
  std::copy(ring, ring + start + 1, ring + n);  // the walk from start round to it again, contiguous

  // Room for the walk and for the vertex each chain shares with the one before it (at most n chains).
  const std::size_t base = points_.size();
  points_.resize(base + 2 * n + 1);
  Vec2* out = points_.data() + base;
  const Vec2* walk = ring + start;
  const auto polygon_index = static_cast<std::uint32_t>(polygons_.size());
  const auto first_chain = static_cast<std::uint32_t>(chains_.size());
  Vec2* chain_begin = out;
  int dir = -s, xdir = 0;  // xdir: 0 until the chain's first edge that is not vertical
  auto close_chain = [&](Vec2* end) {
    const Vec2 first = *chain_begin, last = end[-1];
    if (dir < 0) std::reverse(chain_begin, end);
    chains_.push_back(Chain{static_cast<std::uint32_t>(chain_begin - points_.data()), static_cast<std::uint32_t>(end - points_.data()), polygon_index, static_cast<std::uint32_t>(chains_.size()) - first_chain, dir,
                            std::min(first.x, last.x), std::max(first.x, last.x), std::min(first.y, last.y),
                            std::max(first.y, last.y), first});
  };
  *out++ = walk[0];
  double area = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 a = walk[k], b = walk[k + 1];
    area += cross(a, b);
    const int sy = step_sign(a.y, b.y), sx = step_sign(a.x, b.x);
    if (sy == -dir || (sx != 0 && sx == -xdir)) {  // turns back in y or in x: a new chain from a
      close_chain(out);
      chain_begin = out;
      *out++ = a;
      if (sy != 0) dir = sy;
      xdir = 0;
    }
    if (sx != 0) xdir = sx;
    *out++ = b;
  }
  close_chain(out);
  points_.resize(static_cast<std::size_t>(out - points_.data()));
  polygons_.push_back(PolygonChains{static_cast<std::uint32_t>(chains_.size()) - first_chain, area / 2, ring[start]});
}

// Whether two chains meet. In their common range of y, between two consecutive heights of vertices of
// either, each is one straight edge, so they stay apart there if and only if they are apart, on the same
// side, at both heights: every vertex of each is tested against the other at its height (against the
// edge there, or every vertex of the other at that very height). Consecutive chains of one polygon share
// the vertex where one was cut from the other, at an end of both, and touch there.
OverlapClassifier::Meeting OverlapClassifier::meet(const Chain& a, const Chain& b) {
  const double top = std::max(a.y0, b.y0), bottom = std::min(a.y1, b.y1);
  const Vec2* pa = points_.data() + a.begin;
  const Vec2* pb = points_.data() + b.begin;
  const std::uint32_t na = a.end - a.begin, nb = b.end - b.begin;
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  Vec2 shared[2] = {{nan, nan}, {nan, nan}};  // equal to no point
  if (a.polygon == b.polygon) {
    // Consecutive round the polygon (without a division: this runs for most pairs a glyph has).
    const std::uint32_t m = polygons_[a.polygon].count;
    auto follows = [m](std::uint32_t r, std::uint32_t next) { return r + 1 == next || (r + 1 == m && next == 0); };
    if (follows(a.rank, b.rank)) shared[0] = b.start;
    if (follows(b.rank, a.rank)) shared[1] = a.start;
    for (const Vec2 v : shared) {
      // Cut where the walk turned in x: v ends one and starts the other, their only common height, and
      // each has no other vertex there.
      if ((v == pa[na - 1] && v == pb[0] && pa[na - 2].y != v.y && pb[1].y != v.y) ||
          (v == pa[0] && v == pb[nb - 1] && pa[1].y != v.y && pb[nb - 2].y != v.y))
        return Meeting::Apart;
      // Cut where it turned in y, at the top or the bottom of both, with a vertical line through v that
      // has one on each side (the top of an arch): a chain monotone in x whose edge from v leaves that
      // line meets it at v alone, and so do the two chains.
      Vec2 an, bn;  // v's neighbours in a and in b
      if (v == pa[0] && v == pb[0]) {
        an = pa[1], bn = pb[1];
      } else if (v == pa[na - 1] && v == pb[nb - 1]) {
        an = pa[na - 2], bn = pb[nb - 2];
      } else {
        continue;
      }
      if ((a.x1 <= v.x && b.x0 >= v.x && (an.x < v.x || bn.x > v.x)) ||
          (b.x1 <= v.x && a.x0 >= v.x && (bn.x < v.x || an.x > v.x)))
        return Meeting::Apart;
    }
  }
  // Where both start testing (one of them starts at the top), and the x range of each between the top and
  // the bottom: a chain monotone in x spans it between its positions there, and two chains apart in x
  // there do not meet.
  // The first vertex at or below y, and the last one at or above it (chains are short: a scan
  // below 8 vertices, which a binary search does not beat).
  auto first_at_or_below = [](const Vec2* p, std::uint32_t n, double y) {
    if (p[0].y >= y) return std::uint32_t{0};
    if (n <= 8) {
      std::uint32_t k = 1;
      while (k < n && p[k].y < y) ++k;
      return k;
    }
    return static_cast<std::uint32_t>(std::partition_point(p, p + n, [y](Vec2 v) { return v.y < y; }) - p);
  };
  auto last_at_bottom = [&](const Vec2* p, std::uint32_t n) {  // the vertex at or below the bottom where the chain leaves it
    std::uint32_t k = p[n - 1].y <= bottom ? n - 1 : first_at_or_below(p, n, bottom);
    while (k + 1 < n && p[k + 1].y == bottom) ++k;
    return k;
  };
  const std::uint32_t ia = first_at_or_below(pa, na, top), ib = first_at_or_below(pb, nb, top);
  const std::uint32_t ka = last_at_bottom(pa, na), kb = last_at_bottom(pb, nb);
  // Between the vertex before (or at) the top and the one at or below the bottom, a chain monotone in x
  // stays between their x: ranges apart there are apart, with no division.
  auto loose = [](const Vec2* p, std::uint32_t first, double top_y, std::uint32_t k) {
    const double xa = p[first].y == top_y ? p[first].x : p[first - 1].x;
    return std::pair{std::min(xa, p[k].x), std::max(xa, p[k].x)};
  };
  {
    const auto [a0, a1] = loose(pa, ia, top, ka);
    const auto [b0, b1] = loose(pb, ib, top, kb);
    if (a1 + kOverlapTouchPx < b0 || b1 + kOverlapTouchPx < a0) return Meeting::Apart;
  }
  // The same with the chains' x at the top and the bottom themselves.
  auto x_at = [](const Vec2* p, std::uint32_t k, double y) {  // p[k] the first vertex at or below y
    return p[k].y == y ? p[k].x : x_at_height(p[k - 1], p[k], y);
  };
  auto x_range = [&](const Vec2* p, std::uint32_t first, std::uint32_t k) {
    const double x_top = x_at(p, first, top);
    const double x_bottom = p[k].y == bottom ? p[k].x : x_at(p, k, bottom);
    return std::pair{std::min(x_top, x_bottom), std::max(x_top, x_bottom)};
  };
  const auto [a0, a1] = x_range(pa, ia, ka);
  const auto [b0, b1] = x_range(pb, ib, kb);
  if (a1 + kOverlapTouchPx < b0 || b1 + kOverlapTouchPx < a0) return Meeting::Apart;
  double side = 0;  // +1: a is right of b
  Meeting m = vertices_apart(pa, ia, na, pb, ib, nb, bottom, 1, false, shared, side, work_);
  if (m == Meeting::Apart) m = vertices_apart(pb, ib, nb, pa, ia, na, bottom, -1, true, shared, side, work_);
  return m;
}

// Winding number of q with respect to every polygon but one, counted as the filler counts it: every edge
// crossing q's horizontal line left of q adds +1 going down and -1 going up. A chain crosses the line
// once when its first vertex is at or above it and its last below.
int OverlapClassifier::winding_at(Vec2 q, std::uint32_t skip_polygon) const {
  int w = 0;
  for (const Chain& c : chains_) {
    if (c.polygon == skip_polygon || c.x0 >= q.x) continue;
    if (!(c.y0 <= q.y && q.y < c.y1)) continue;
    const Vec2* p = points_.data() + c.begin;
    const std::uint32_t n = c.end - c.begin;
    if (c.x1 < q.x) {
      w += c.dir;
      continue;
    }
    const Vec2* k = std::upper_bound(p, p + n, q.y, [](double t, Vec2 v) { return t < v.y; });
    if (x_at_height(k[-1], k[0], q.y) < q.x) w += c.dir;
  }
  return w;
}

Overlap OverlapClassifier::classify(const Polygons& polys) {
  points_.clear();
  chains_.clear();
  polygons_.clear();
  work_ = 0;
  for (std::size_t i = 0; i < polys.count(); ++i) add_polygon(polys.polygon(i));
  if (chains_.empty()) return Overlap::None;

  // 1. No two chains meet: swept in x by their left sides; pairs whose boxes meet are merged in y.
  std::sort(chains_.begin(), chains_.end(), [](const Chain& a, const Chain& b) { return a.x0 < b.x0; });
  bool contours_meet = false;
  for (std::size_t i = 0; i < chains_.size(); ++i) {
    const Chain& a = chains_[i];
    for (std::size_t j = i + 1; j < chains_.size(); ++j) {
      const Chain& b = chains_[j];
      if (b.x0 > a.x1 + kOverlapTouchPx) break;
      if (++work_ > kMaxOverlapPairs) return Overlap::Present;
      if (b.y0 > a.y1 || a.y0 > b.y1) continue;  // no common height: a chain is within its box
      if (contours_meet && a.polygon != b.polygon) continue;  // known already: only self-meetings matter now
      switch (meet(a, b)) {
        case Meeting::Apart: break;
        case Meeting::TooMuchWork: return Overlap::Present;
        case Meeting::Meet:
          if (a.polygon == b.polygon) return Overlap::Present;  // a contour meets itself
          contours_meet = true;
      }
    }
  }
  if (contours_meet) return Overlap::BetweenContours;

  // 2. The polygons are now disjoint simple curves: the winding just outside and just inside each one,
  // at one of its vertices, must be 0 or s. Inside, the polygon adds its own orientation, which is the
  // opposite of its shoelace area's sign in this counting (a clockwise square on screen has area > 0 and
  // winding -1).
  if (polygons_.size() > 1 && polygons_.size() * chains_.size() > kMaxOverlapPairs - work_) return Overlap::Present;
  bool positive = false, negative = false;
  for (std::uint32_t p = 0; p < polygons_.size(); ++p) {
    if (polygons_[p].area == 0) continue;  // a simple polygon of no area is a segment folded on itself
    const int outside = polygons_.size() > 1 ? winding_at(polygons_[p].probe, p) : 0;
    const int inside = outside + (polygons_[p].area > 0 ? -1 : 1);
    for (int w : {outside, inside}) {
      if (w > 1 || w < -1) return Overlap::BetweenContours;
      positive |= w > 0;
      negative |= w < 0;
    }
  }
  return positive && negative ? Overlap::BetweenContours : Overlap::None;
}

Overlap classify_overlap(const Polygons& polygons) {
  OverlapClassifier classifier;
  return classifier.classify(polygons);
}

}  // namespace glyphscan
