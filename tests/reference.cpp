#include "reference.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <polyclipping/clipper.hpp>

#include "glyphscan/font/freetype.hpp"
#include "glyphscan/raster/error.hpp"
#include "glyphscan/raster/geometry.hpp"
#include "glyphscan/raster/overlap.hpp"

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

int worst_level_difference(const GrayImage& image, const Polygons& region, FillRule rule) {
  int worst = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      worst = std::max(worst, std::abs(image.at(x, y) - static_cast<int>(std::lround(pixel_coverage(region, rule, x, y) * 255))));
  return worst;
}

Polygons filled_region(const Polygons& polys, FillRule rule) {
  constexpr double kScale = 4294967296.0;  // 2^32: Clipper works on 64-bit integers
  ClipperLib::Paths paths;
  for (std::size_t i = 0; i < polys.count(); ++i) {
    ClipperLib::Path path;
    for (Vec2 v : polys.polygon(i))
      path.push_back({static_cast<ClipperLib::cInt>(std::llround(v.x * kScale)), static_cast<ClipperLib::cInt>(std::llround(v.y * kScale))});
    paths.push_back(std::move(path));
  }
  ClipperLib::Clipper clipper;
  clipper.AddPaths(paths, ClipperLib::ptSubject, true);
  ClipperLib::Paths solution;
  const auto type = rule == FillRule::NonZero ? ClipperLib::pftNonZero : ClipperLib::pftEvenOdd;
  clipper.Execute(ClipperLib::ctUnion, solution, type, type);
  Polygons out;
  for (const ClipperLib::Path& path : solution) {
    for (const ClipperLib::IntPoint& q : path) out.points.push_back({static_cast<double>(q.X) / kScale, static_cast<double>(q.Y) / kScale});
    out.ends.push_back(static_cast<std::uint32_t>(out.points.size()));
  }
  return out;
}

std::vector<float> signed_distance(const Outline& outline, int width, int height, double spread_px) {
  Polygons chords;
  flatten(outline, Flattening{FlattenMode::Chords, 1e-4}, chords);
  const Polygons region = filled_region(chords, outline.fill_rule);
  std::vector<float> out(static_cast<std::size_t>(width) * height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const Vec2 p{x + 0.5, y + 0.5};
      double best = spread_px;
      int winding = 0;
      for (std::size_t i = 0; i < region.count(); ++i) {
        const std::span<const Vec2> poly = region.polygon(i);
        for (std::size_t k = 0; k < poly.size(); ++k) {
          const Vec2 a = poly[k], b = poly[(k + 1) % poly.size()], e = b - a;
          const double t = dot(e, e) > 0 ? std::clamp(dot(p - a, e) / dot(e, e), 0.0, 1.0) : 0.0;
          best = std::min(best, distance(p, a + t * e));
          if ((a.y <= p.y) != (b.y <= p.y) && a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x) > p.x) winding += b.y > a.y ? 1 : -1;
        }
      }
      out[static_cast<std::size_t>(y) * width + x] = static_cast<float>(winding != 0 ? best : -best);
    }
  return out;
}

namespace {

struct Sink {
  Outline* out;
  std::int64_t height64;
  Vec2 pixel(const FT_Vector* v) const { return {static_cast<double>(v->x) / 64.0, static_cast<double>(height64 - v->y) / 64.0}; }
};

int on_move(const FT_Vector* to, void* user) {
  auto* s = static_cast<Sink*>(user);
  s->out->move_to(s->pixel(to));
  return 0;
}
int on_line(const FT_Vector* to, void* user) {
  auto* s = static_cast<Sink*>(user);
  s->out->line_to(s->pixel(to));
  return 0;
}
int on_conic(const FT_Vector* control, const FT_Vector* to, void* user) {
  auto* s = static_cast<Sink*>(user);
  s->out->quad_to(s->pixel(control), s->pixel(to));
  return 0;
}
int on_cubic(const FT_Vector* c1, const FT_Vector* c2, const FT_Vector* to, void* user) {
  auto* s = static_cast<Sink*>(user);
  s->out->cubic_to(s->pixel(c1), s->pixel(c2), s->pixel(to));
  return 0;
}

Outline decompose_with_freetype(FT_Outline& ft, const Placement& place) {
  Outline out;
  out.fill_rule = (ft.flags & FT_OUTLINE_EVEN_ODD_FILL) ? FillRule::EvenOdd : FillRule::NonZero;
  if (ft.n_points == 0) return out;
  static const FT_Outline_Funcs funcs = {on_move, on_line, on_conic, on_cubic, 0, 0};
  const FT_Vector offset = canvas_frame_offset(place.origin, place.height);
  Sink sink{&out, std::int64_t{place.height} * 64};
  FT_Outline_Translate(&ft, offset.x, offset.y);
  const FT_Error e = FT_Outline_Decompose(&ft, &funcs, &sink);
  FT_Outline_Translate(&ft, -offset.x, -offset.y);
  if (e) throw Error("FreeType refuses the outline");
  return out;
}


bool same_outline(const Outline& a, const Outline& b) {
  if (a.contour_count() != b.contour_count() || a.fill_rule != b.fill_rule) return false;
  for (std::size_t c = 0; c < a.contour_count(); ++c) {
    if (!(a.contour_start(c) == b.contour_start(c))) return false;
    const auto sa = a.contour(c), sb = b.contour(c);
    if (sa.size() != sb.size()) return false;
    for (std::size_t i = 0; i < sa.size(); ++i) {
      if (sa[i].kind != sb[i].kind) return false;
      for (int k = 0; k <= sa[i].degree(); ++k)
        if (!(sa[i].p[k] == sb[i].p[k])) return false;
    }
  }
  return true;
}

}  // namespace

Agreement convert_like_freetype(FT_Outline& ft, const Placement& place) {
  Outline ours, theirs;
  bool ours_ok = true, theirs_ok = true;
  try {
    convert_outline(ft, place, ours);
  } catch (const Error&) {
    ours_ok = false;
  }
  try {
    theirs = decompose_with_freetype(ft, place);
  } catch (const Error&) {
    theirs_ok = false;
  }
  if (ours_ok != theirs_ok) return Agreement::Differ;
  if (!ours_ok) return Agreement::BothRefuse;
  return same_outline(ours, theirs) ? Agreement::Same : Agreement::Differ;
}


// The overlap classification as it was before chains (overlap.hpp's twin): every pair of edges whose
// boxes meet, swept by their left ends, tested by distance (Euclidean, within kOverlapTouchPx), then the
// windings. No work budget: for tests only.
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

// The polygon with every repeated vertex, and every vertex between two neighbours on its horizontal line,
// removed until none is left: flat edges add no winding, so this is the same region.
std::vector<Vec2> without_flat_runs(std::span<const Vec2> poly) {
  std::vector<Vec2> v(poly.begin(), poly.end());
  for (std::size_t i = 0; v.size() >= 3 && i < v.size();) {
    const Vec2 prev = v[(i + v.size() - 1) % v.size()], next = v[(i + 1) % v.size()];
    if (v[i] == prev || (prev.y == v[i].y && v[i].y == next.y)) {
      v.erase(v.begin() + static_cast<std::ptrdiff_t>(i));
      i = 0;  // its neighbours may now be removable
    } else {
      ++i;
    }
  }
  return v;
}

}  // namespace

Overlap classify_overlap(const Polygons& polys) {
  std::vector<Edge> edges;
  std::vector<PolygonEdges> polygons;
  std::vector<double> areas;
  edges.reserve(polys.points.size());
  for (std::size_t i = 0; i < polys.count(); ++i) {
    const std::vector<Vec2> poly = without_flat_runs(polys.polygon(i));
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
  bool contours_meet = false;
  for (std::size_t i = 0; i < order.size(); ++i) {
    const Edge& e = edges[order[i]];
    for (std::size_t j = i + 1; j < order.size(); ++j) {
      const Edge& f = edges[order[j]];
      if (f.x0 > e.x1 + kOverlapTouchPx) break;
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

}  // namespace glyphscan::reference
