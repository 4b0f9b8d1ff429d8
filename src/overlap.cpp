#include "glyphscan/overlap.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "glyphscan/geometry.hpp"

namespace glyphscan {
namespace {

struct Edge {
  Vec2 a, b;
  double x0, x1, y0, y1;    // bounding box
  std::uint32_t polygon;    // index into the polygon table
  std::uint32_t index;      // position among its polygon's edges
};

struct PolygonEdges {
  std::uint32_t begin = 0, count = 0;  // its edges in the edge table
};

// Whether segments ab and cd cross or come within `touch` of each other. Most pairs that reach this test
// are neighbours along a curve, apart by far more than `touch`: when both ends of one segment lie on one
// side of the other's line, farther than `touch` from it, no point of the first is within `touch` of the
// second, and the four distances are not needed.
bool segments_meet(Vec2 a, Vec2 b, Vec2 c, Vec2 d, double touch) {
  const Vec2 cd = d - c, ab = b - a;
  const double v1 = cross(cd, a - c), v2 = cross(cd, b - c), v3 = cross(ab, c - a), v4 = cross(ab, d - a);
  if (((v1 > 0 && v2 < 0) || (v1 < 0 && v2 > 0)) && ((v3 > 0 && v4 < 0) || (v3 < 0 && v4 > 0))) return true;
  // |v| / |cd| is the distance to line cd: compared squared, without a square root.
  auto apart = [touch](double p, double q, Vec2 line) {
    const double near = std::min(std::fabs(p), std::fabs(q));
    return ((p > 0 && q > 0) || (p < 0 && q < 0)) && near * near > touch * touch * dot(line, line);
  };
  if (apart(v1, v2, cd) || apart(v3, v4, ab)) return false;
  return std::min({distance_to_segment(a, c, d), distance_to_segment(b, c, d), distance_to_segment(c, a, b),
                   distance_to_segment(d, a, b)}) <= touch;
}

// Consecutive edges of one polygon (its last and first included) share a vertex by construction.
bool adjacent(const Edge& e, const Edge& f, const std::vector<PolygonEdges>& polygons) {
  if (e.polygon != f.polygon) return false;
  const std::uint32_t n = polygons[e.polygon].count;
  return (e.index + 1) % n == f.index || (f.index + 1) % n == e.index;
}

// Winding number of q with respect to one polygon's edges, counted as the filler counts it: every edge
// crossing q's horizontal line left of q adds +1 going down (y growing) and -1 going up.
int winding_at(Vec2 q, const Edge* edges, std::uint32_t count) {
  int w = 0;
  for (std::uint32_t i = 0; i < count; ++i) {
    const Vec2 a = edges[i].a, b = edges[i].b;
    if ((a.y <= q.y) == (b.y <= q.y)) continue;
    const double x = a.x + (q.y - a.y) / (b.y - a.y) * (b.x - a.x);
    if (x < q.x) w += b.y > a.y ? 1 : -1;
  }
  return w;
}

}  // namespace

Overlap classify_overlap(const Polygons& polys) {
  std::vector<Edge> edges;
  std::vector<PolygonEdges> polygons;
  std::vector<double> areas;
  edges.reserve(polys.points.size());
  for (std::size_t i = 0; i < polys.count(); ++i) {
    const std::span<const Vec2> poly = polys.polygon(i);
    PolygonEdges pe{static_cast<std::uint32_t>(edges.size()), 0};
    double area = 0;
    Vec2 prev = poly.empty() ? Vec2{} : poly.back();
    for (Vec2 p : poly) {
      if (p != prev) {  // zero-length edges bound nothing and would make non-consecutive edges touch
        edges.push_back(Edge{prev, p, std::min(prev.x, p.x), std::max(prev.x, p.x), std::min(prev.y, p.y),
                             std::max(prev.y, p.y), static_cast<std::uint32_t>(polygons.size()), pe.count});
        ++pe.count;
        area += cross(prev, p);
      }
      prev = p;
    }
    if (pe.count < 3) {  // a point or a line there and back: no area, no winding anywhere
      edges.resize(pe.begin);
      continue;
    }
    polygons.push_back(pe);
    areas.push_back(area / 2);
  }
  if (edges.empty()) return Overlap::None;

  // 1. No two edges meet: sweep over the edges sorted by their left end; only pairs whose x ranges overlap
  // are examined.
  std::vector<std::uint32_t> order(edges.size());
  for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::uint32_t i, std::uint32_t j) { return edges[i].x0 < edges[j].x0; });
  std::size_t work = 0;
  bool contours_meet = false;
  for (std::size_t i = 0; i < order.size(); ++i) {
    const Edge& e = edges[order[i]];
    for (std::size_t j = i + 1; j < order.size(); ++j) {
      const Edge& f = edges[order[j]];
      if (f.x0 > e.x1 + kOverlapTouchPx) break;
      if (++work > kMaxOverlapPairs) return Overlap::Present;
      if (f.y0 > e.y1 + kOverlapTouchPx || e.y0 > f.y1 + kOverlapTouchPx || adjacent(e, f, polygons)) continue;
      if (contours_meet && e.polygon != f.polygon) continue;  // known already: only self-meetings matter now
      if (segments_meet(e.a, e.b, f.a, f.b, kOverlapTouchPx)) {
        if (e.polygon == f.polygon) return Overlap::Present;  // a contour meets itself
        contours_meet = true;
      }
    }
  }
  if (contours_meet) return Overlap::BetweenContours;

  // 2. The polygons are now disjoint simple curves: the winding just outside and just inside each one,
  // at its first vertex, must be 0 or s. Inside, the polygon adds its own orientation, which is the
  // opposite of its shoelace area's sign in this counting (a clockwise square on screen has area > 0 and
  // winding -1).
  if (polygons.size() > 1 && polygons.size() * edges.size() > kMaxOverlapPairs) return Overlap::Present;
  bool positive = false, negative = false;
  for (std::size_t p = 0; p < polygons.size(); ++p) {
    if (areas[p] == 0) continue;  // a simple polygon of no area is a segment folded on itself
    const Vec2 q = edges[polygons[p].begin].a;
    int outside = 0;
    for (std::size_t o = 0; o < polygons.size(); ++o)
      if (o != p) outside += winding_at(q, &edges[polygons[o].begin], polygons[o].count);
    const int inside = outside + (areas[p] > 0 ? -1 : 1);
    for (int w : {outside, inside}) {
      if (w > 1 || w < -1) return Overlap::BetweenContours;
      positive |= w > 0;
      negative |= w < 0;
    }
  }
  return positive && negative ? Overlap::BetweenContours : Overlap::None;
}

}  // namespace glyphscan
