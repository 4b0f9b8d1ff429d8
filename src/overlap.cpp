#include "glyphscan/overlap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "glyphscan/geometry.hpp"

namespace glyphscan {
namespace {

int y_sign(Vec2 a, Vec2 b) { return (b.y > a.y) - (b.y < a.y); }

// One half of OverlapClassifier::merge: every vertex of chain p from p[i] down to `bottom` against chain q
// at its height (q[j] is q's first vertex at or below p[i]), each gap, signed flip * (x of p - x of q),
// beyond kOverlapTouchPx on the side of all the others. With skip_levels, the vertices at a height where
// q has vertices too are left out: the first half tested them.
enum class Meeting { Apart, Meet, TooMuchWork };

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
  if (ring_.size() < size) ring_.resize(size);
  std::size_t n = 0;
  auto keep = [&](Vec2 p) {
    if (n > 0 && p == ring_[n - 1]) return;
    if (n >= 2 && ring_[n - 1].y == p.y && ring_[n - 2].y == p.y) {  // a run goes on: move its end
      ring_[n - 1] = p;
      if (p == ring_[n - 2]) --n;
      return;
    }
    ring_[n++] = p;
  };
  for (std::size_t i = from; i < size; ++i) keep(polygon[i]);
  for (std::size_t i = 0; i < from; ++i) keep(polygon[i]);
  if (n < 3) return;  // a line there and back: no area, no winding anywhere
  double area = cross(ring_[n - 1], ring_[0]);
  for (std::size_t i = 1; i < n; ++i) area += cross(ring_[i - 1], ring_[i]);
  auto next = [n](std::size_t i) { return i + 1 == n ? 0 : i + 1; };
  const int s = y_sign(ring_[n - 1], ring_[0]);  // the closing edge is not flat
  std::size_t start = 0;
  while (y_sign(ring_[start], ring_[next(start)]) != -s) start = next(start);  // a closed walk comes back

  const auto polygon_index = static_cast<std::uint32_t>(polygons_.size());
  std::uint32_t rank = 0;
  auto open_chain = [&](Vec2 v, int dir) {
    chains_.push_back(Chain{static_cast<std::uint32_t>(points_.size()), 0, polygon_index, rank++, dir, v.x, v.x, v.y, v.y, v});
    points_.push_back(v);
  };
  auto close_chain = [&]() {
    Chain& c = chains_.back();
    c.end = static_cast<std::uint32_t>(points_.size());
    if (c.dir < 0) std::reverse(points_.begin() + c.begin, points_.end());
    c.y0 = points_[c.begin].y;
    c.y1 = points_[c.end - 1].y;
  };
  int dir = -s, xdir = 0;  // xdir: 0 until the chain's first edge that is not vertical
  Vec2 a = ring_[start];
  open_chain(a, dir);
  for (std::size_t k = 0, i = start; k < n; ++k) {
    i = next(i);
    const Vec2 b = ring_[i];
    const int sy = y_sign(a, b), sx = (b.x > a.x) - (b.x < a.x);
    if (sy == -dir || (sx != 0 && sx == -xdir)) {  // turns back in y or in x: a new chain from a
      close_chain();
      if (sy != 0) dir = sy;
      open_chain(a, dir);
      xdir = 0;
    }
    if (sx != 0) xdir = sx;
    points_.push_back(b);
    Chain& c = chains_.back();
    c.x0 = std::min(c.x0, b.x);
    c.x1 = std::max(c.x1, b.x);
    a = b;
  }
  close_chain();
  polygons_.push_back(PolygonChains{rank, area / 2, ring_[start]});
}

// Whether two chains meet. In their common range of y, between two consecutive heights of vertices of
// either, each is one straight edge, so they stay apart there if and only if they are apart, on the same
// side, at both heights: every vertex of each is tested against the other at its height (against the
// edge there, or every vertex of the other at that very height). Consecutive chains of one polygon share
// the vertex where one was cut from the other, at an end of both, and touch there.
bool OverlapClassifier::meet(const Chain& a, const Chain& b) {
  const double top = std::max(a.y0, b.y0), bottom = std::min(a.y1, b.y1);
  const Vec2* pa = points_.data() + a.begin;
  const Vec2* pb = points_.data() + b.begin;
  const std::uint32_t na = a.end - a.begin, nb = b.end - b.begin;
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  Vec2 shared[2] = {{nan, nan}, {nan, nan}};  // equal to no point
  if (a.polygon == b.polygon) {
    const std::uint32_t m = polygons_[a.polygon].count;
    if ((a.rank + 1) % m == b.rank) shared[0] = b.start;
    if ((b.rank + 1) % m == a.rank) shared[1] = a.start;
    for (const Vec2 v : shared) {
      // Cut where the walk turned in x: v ends one and starts the other, their only common height, and
      // each has no other vertex there.
      if ((v == pa[na - 1] && v == pb[0] && pa[na - 2].y != v.y && pb[1].y != v.y) ||
          (v == pa[0] && v == pb[nb - 1] && pa[1].y != v.y && pb[nb - 2].y != v.y))
        return false;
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
        return false;
    }
  }
  // Where both start testing: one of them starts at the top.
  auto first_at_or_below = [top](const Vec2* p, std::uint32_t n) {
    return p[0].y == top ? 0 : static_cast<std::uint32_t>(std::partition_point(p, p + n, [top](Vec2 v) { return v.y < top; }) - p);
  };
  const std::uint32_t ia = first_at_or_below(pa, na), ib = first_at_or_below(pb, nb);
  double side = 0;  // +1: a is right of b
  Meeting m = vertices_apart(pa, ia, na, pb, ib, nb, bottom, 1, false, shared, side, work_);
  if (m == Meeting::Apart) m = vertices_apart(pb, ib, nb, pa, ia, na, bottom, -1, true, shared, side, work_);
  if (m == Meeting::TooMuchWork) out_of_work_ = true;
  return m != Meeting::Apart;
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
    const Vec2 a = k[-1], b = k[0];
    if (a.x + (q.y - a.y) / (b.y - a.y) * (b.x - a.x) < q.x) w += c.dir;
  }
  return w;
}

Overlap OverlapClassifier::classify(const Polygons& polys) {
  points_.clear();
  chains_.clear();
  polygons_.clear();
  work_ = 0;
  out_of_work_ = false;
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
      if (!meet(a, b)) continue;
      if (out_of_work_ || a.polygon == b.polygon) return Overlap::Present;  // a contour meets itself
      contours_meet = true;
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
