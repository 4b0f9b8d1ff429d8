#include "glyphscan/flatten.hpp"

#include <cmath>
#include <string>

#include "glyphscan/error.hpp"

namespace glyphscan {
namespace {

int clamp_pieces(double n) {
  // n is finite and non-negative for validated outlines; NaN compares false and yields 1.
  if (!(n > 1)) return 1;
  if (n >= kMaxPiecesPerCurve) return kMaxPiecesPerCurve;
  return static_cast<int>(std::ceil(n));
}

void reserve_or_throw(const Polygons& out, std::size_t more) {
  if (out.points.size() + more > kMaxPolygonPoints)
    throw Error("flattened outline exceeds the limit of " + std::to_string(kMaxPolygonPoints) + " points");
}

}  // namespace

int pieces_for(const QuadBezier& q, double tol) {
  return clamp_pieces(std::sqrt(length(q.p0 - 2.0 * q.p1 + q.p2) / (4 * tol)));
}

int pieces_for(const CubicBezier& c, double tol) {
  const double d1 = length(c.p0 - 2.0 * c.p1 + c.p2);
  const double d2 = length(c.p1 - 2.0 * c.p2 + c.p3);
  return clamp_pieces(std::sqrt(3 * std::max(d1, d2) / (4 * tol)));
}

void flatten(const Outline& outline, double tol, Polygons& out) {
  if (!(tol >= kMinTolerancePx && tol <= kMaxTolerancePx))
    throw Error("flattening tolerance " + std::to_string(tol) + " px is out of range (valid: " +
                std::to_string(kMinTolerancePx) + " to " + std::to_string(kMaxTolerancePx) + ")");
  out.clear();
  for (std::size_t c = 0; c < outline.contour_count(); ++c) {
    const std::span<const Segment> segments = outline.contour(c);
    if (segments.empty()) continue;
    const std::size_t first = out.points.size();
    reserve_or_throw(out, 1);
    out.points.push_back(segments.front().start());
    for (const Segment& s : segments) {
      switch (s.kind) {
        case SegmentKind::Line:
          reserve_or_throw(out, 1);
          out.points.push_back(s.p[1]);
          break;
        case SegmentKind::Quad: {
          // Power basis P(t) = P0 + t (B + t A), A = P0 - 2 P1 + P2, B = 2 (P1 - P0).
          const int n = pieces_for(s.quad(), tol);
          reserve_or_throw(out, n);
          const Vec2 a = s.p[0] - 2.0 * s.p[1] + s.p[2];
          const Vec2 b = 2.0 * (s.p[1] - s.p[0]);
          for (int i = 1; i < n; ++i) {
            const double t = static_cast<double>(i) / n;
            out.points.push_back(s.p[0] + t * (b + t * a));
          }
          out.points.push_back(s.p[2]);
          break;
        }
        case SegmentKind::Cubic: {
          // Power basis P(t) = P0 + t (C + t (B + t A)).
          const int n = pieces_for(s.cubic(), tol);
          reserve_or_throw(out, n);
          const Vec2 a = s.p[3] - s.p[0] + 3.0 * (s.p[1] - s.p[2]);
          const Vec2 b = 3.0 * (s.p[0] - 2.0 * s.p[1] + s.p[2]);
          const Vec2 cc = 3.0 * (s.p[1] - s.p[0]);
          for (int i = 1; i < n; ++i) {
            const double t = static_cast<double>(i) / n;
            out.points.push_back(s.p[0] + t * (cc + t * (b + t * a)));
          }
          out.points.push_back(s.p[3]);
          break;
        }
      }
    }
    if (out.points.size() - first < 3) {  // a point or a back-and-forth line encloses nothing
      out.points.resize(first);
      continue;
    }
    out.ends.push_back(static_cast<std::uint32_t>(out.points.size()));
  }
}

}  // namespace glyphscan
