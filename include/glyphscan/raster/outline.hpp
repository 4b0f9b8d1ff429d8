#pragma once
// glyphscan's own outline: closed contours made of Line / Quad / Cubic segments, in pixel space (y down),
// with the fill rule that decides which regions are inside. Every contour is implicitly closed: the
// flattener joins its last point back to its first. Storage is flat (one segment array plus the end index
// of each contour) so that re-filling an Outline for the next glyph allocates nothing once warm.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "glyphscan/raster/bezier.hpp"
#include "glyphscan/raster/geometry.hpp"
#include "glyphscan/raster/names.hpp"

namespace glyphscan {

enum class FillRule : std::uint8_t { NonZero, EvenOdd };
inline constexpr Named<FillRule> kFillRuleNames[] = {{FillRule::NonZero, "nonzero"}, {FillRule::EvenOdd, "evenodd"}};

// Whether a shape's contours may overlap, which decides how the filler finds its coverage (see
// src/raster/sweep.cpp): None, accumulation alone is exact (no two contours meet, and the winding number is 0 or
// one sign's 1 everywhere), and the filler trusts it; BetweenContours, contours meet or nest the same way
// round but each is simple; Present, something may cross itself; Unknown, nothing is known. All but None
// are filled by the exact sweep. classify_overlap (overlap.hpp) tells them apart, for reports.
enum class Overlap : std::uint8_t { Unknown, None, BetweenContours, Present };

enum class SegmentKind : std::uint8_t { Line = 1, Quad = 2, Cubic = 3 };  // value = degree

struct Segment {
  SegmentKind kind = SegmentKind::Line;
  Vec2 p[4] = {};  // p[0] is the start; p[degree] the end; unused points are zero

  int degree() const { return static_cast<int>(kind); }
  Vec2 start() const { return p[0]; }
  Vec2 end() const { return p[degree()]; }
  QuadBezier quad() const { return {p[0], p[1], p[2]}; }
  CubicBezier cubic() const { return {p[0], p[1], p[2], p[3]}; }
};

// Limits that keep hostile outlines bounded in memory and time; Outline::validate enforces them.
inline constexpr std::size_t kMaxOutlineSegments = 1u << 20;
// Beyond this FreeType's own 26.6 coordinates (32-bit) would overflow; well past any canvas.
inline constexpr double kMaxCoordinatePx = 1 << 24;

class Outline {
 public:
  FillRule fill_rule = FillRule::NonZero;
  // What the caller knows of this outline's overlaps; clear() forgets it.
  Overlap overlap = Overlap::Unknown;

  // Builder: move_to starts a contour; each *_to appends a segment from the current point.
  void move_to(Vec2 p);
  void line_to(Vec2 p) { append(SegmentKind::Line, p, {}, {}, p); }
  void quad_to(Vec2 c, Vec2 p) { append(SegmentKind::Quad, c, p, {}, p); }
  void cubic_to(Vec2 c1, Vec2 c2, Vec2 p) { append(SegmentKind::Cubic, c1, c2, p, p); }

  void clear();
  bool empty() const { return segments_.empty(); }
  std::size_t contour_count() const { return contour_begins_.size(); }
  // The segments of contour i; a contour with a single point (move_to only) has none.
  std::span<const Segment> contour(std::size_t i) const;
  std::span<const Segment> segments() const { return segments_; }
  // Start point of contour i (meaningful even when it has no segments).
  Vec2 contour_start(std::size_t i) const { return starts_[i]; }

  // Bounding box of every control point: contains the outline by the convex-hull property.
  Rect control_box() const;
  void translate(Vec2 d);
  // Throws Error when a coordinate is not finite or beyond kMaxCoordinatePx, or the outline is too large.
  void validate() const;

 private:
  // Inline: converting a glyph is mostly appending segments. A segment joins the last contour with no
  // bookkeeping of the contour's own, since contours are kept by where they begin (a count per contour
  // was a read-modify-write of one word per segment, a chain of store-to-load forwards through every
  // glyph's conversion). A segment before any move_to starts a contour at the current point (the origin
  // at first): forgiving builders keep them simple and the result well defined.
  void append(SegmentKind kind, Vec2 a, Vec2 b, Vec2 c, Vec2 end) {
    if (contour_begins_.empty()) [[unlikely]] {
      contour_begins_.push_back(0);
      starts_.push_back(current_);
    }
    segments_.push_back(Segment{kind, {current_, a, b, c}});
    current_ = end;
  }

  std::vector<Segment> segments_;
  std::vector<std::uint32_t> contour_begins_;  // the first segment of each contour; the next one's, or the end, ends it
  std::vector<Vec2> starts_;
  Vec2 current_{};
};

// Appends `from`'s contours to `to`, each point p as map(p) (an affine map keeps the segments exact: a
// Bezier's image is the Bezier of its control points' images).
template <class Map>
void append_mapped(Outline& to, const Outline& from, Map map) {
  for (std::size_t c = 0; c < from.contour_count(); ++c) {
    const auto segments = from.contour(c);
    if (segments.empty()) continue;
    to.move_to(map(segments.front().start()));
    for (const Segment& s : segments) {
      switch (s.kind) {
        case SegmentKind::Line: to.line_to(map(s.p[1])); break;
        case SegmentKind::Quad: to.quad_to(map(s.p[1]), map(s.p[2])); break;
        case SegmentKind::Cubic: to.cubic_to(map(s.p[1]), map(s.p[2]), map(s.p[3])); break;
      }
    }
  }
}

}  // namespace glyphscan
