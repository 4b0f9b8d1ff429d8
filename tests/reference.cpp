#include "reference.hpp"

#include <cmath>

#include <polyclipping/clipper.hpp>

#include "glyphscan/error.hpp"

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

}  // namespace glyphscan::reference
