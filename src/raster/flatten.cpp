#include "glyphscan/raster/flatten.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <string>

#include "raster/polygon_builder.hpp"

namespace glyphscan {

using namespace flattening;

// sqrt of the dot product rather than hypot: the count needs no protection from overflow here (coordinates
// are bounded by kMaxCoordinatePx) and hypot costs several times more.
int pieces_for(const QuadBezier& q, double tol) {
  const Vec2 d = q.p0 - 2.0 * q.p1 + q.p2;
  return clamp_pieces(std::sqrt(std::sqrt(dot(d, d)) / (4 * tol)));
}

int pieces_for(const CubicBezier& c, double tol) {
  const Vec2 d1 = c.p0 - 2.0 * c.p1 + c.p2, d2 = c.p1 - 2.0 * c.p2 + c.p3;
  return clamp_pieces(std::sqrt(3 * std::sqrt(std::max(dot(d1, d1), dot(d2, d2))) / (4 * tol)));
}

const char* name_of(FlattenMode mode) { return name_of(kFlattenModeNames, mode); }

std::string describe(const Flattening& how) {
  if (how.mode == FlattenMode::FreeType) return name_of(how.mode);
  return std::string(name_of(how.mode)) + " to " + exact_number(how.tolerance_px) + " px";
}

int pieces_of(const Segment& s, const Flattening& how) {
  if (s.kind == SegmentKind::Line) return 1;
  const bool quad = s.kind == SegmentKind::Quad;
  if (how.mode == FlattenMode::Chords) return quad ? pieces_for(s.quad(), how.tolerance_px) : pieces_for(s.cubic(), how.tolerance_px);
  const BalancedRule rule(how.tolerance_px);
  return quad ? rule.pieces(s.p[0], s.p[1], s.p[2]) : rule.pieces(s.p[0], s.p[1], s.p[2], s.p[3]);
}


void flatten(const Outline& outline, double tol, Polygons& out) { flatten(outline, Flattening{FlattenMode::Exact, tol}, out); }

void flatten(const Outline& outline, const Flattening& how, Polygons& out) {
  flatten_by_mode(how, out, [&](auto& builder) {
    for (std::size_t c = 0; c < outline.contour_count(); ++c) {
      const std::span<const Segment> segments = outline.contour(c);
      if (segments.empty()) continue;
      builder.move_to(segments.front().start());
      for (const Segment& s : segments) {
        const Vec2* p = s.p;
        switch (s.kind) {
          case SegmentKind::Line: builder.line_to(p[1]); break;
          case SegmentKind::Quad: builder.quad_to(p[1], p[2]); break;
          case SegmentKind::Cubic: builder.cubic_to(p[1], p[2], p[3]); break;
        }
      }
    }
  });
}

}  // namespace glyphscan
