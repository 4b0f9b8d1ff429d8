#pragma once
// The walk of a FreeType outline's points that convert_outline (src/font/font.cpp) and flatten_outline
// (src/raster/flatten.cpp) share: FreeType's 26.6 points, y up, to segments in pixels, y down, on the canvas
// `place`, handed to a builder (Outline's interface: move_to, line_to, quad_to, cubic_to) as they are
// found. A template, so that each builder's steps are inlined into the walk: the glyph's segments then
// need not be stored at all when they are flattened at once.
#include <cstdint>
#include <string>

#include "glyphscan/font/freetype.hpp"
#include "glyphscan/raster/error.hpp"

namespace glyphscan::outline_walk {

// A point of the FreeType outline in the canvas frame (26.6, y up from the canvas's bottom): what
// FT_Outline_Translate by canvas_frame_offset would make of it, without writing to the outline. Unsigned
// addition: a hostile outline's coordinates wrap rather than overflow.
struct FramePoint {
  std::int64_t x, y;
};

inline FramePoint midpoint(FramePoint a, FramePoint b) { return {(a.x + b.x) / 2, (a.y + b.y) / 2}; }  // truncates, as FreeType does

[[noreturn, gnu::cold, gnu::noinline]] inline void malformed(const char* why) {
  throw Error(std::string("malformed glyph outline: ") + why);
}

// The contour walk of FreeType's FT_Outline_Decompose (2.12), point for point: a contour starting at a
// conic control point starts at its last point if that is on the curve (which then is not visited
// again), else at the midpoint of its first and last points; two conic control points in a row imply an
// on-curve point at their midpoint; a pair of cubic control points makes a cubic; every contour closes
// back to its start, with a line when it ends on the curve. Unlike FreeType, contour ends are checked
// against the point count.
template <class Builder>
void walk(const FT_Outline& ft, const Placement& place, Builder& out) {
  if (ft.n_points <= 0 || ft.n_contours <= 0) return;
  const FT_Vector offset = canvas_frame_offset(place.origin, place.height);
  const std::int64_t height64 = std::int64_t{place.height} * 64;
  auto frame = [&](int k) {
    return FramePoint{static_cast<std::int64_t>(static_cast<std::uint64_t>(ft.points[k].x) + static_cast<std::uint64_t>(offset.x)),
                      static_cast<std::int64_t>(static_cast<std::uint64_t>(ft.points[k].y) + static_cast<std::uint64_t>(offset.y))};
  };
  auto pixel = [&](FramePoint p) { return Vec2{static_cast<double>(p.x) / 64.0, static_cast<double>(height64 - p.y) / 64.0}; };
  auto tag = [&](int k) { return FT_CURVE_TAG(ft.tags[k]); };
  int last = -1;
  for (int c = 0; c < ft.n_contours; ++c) {
    const int first = last + 1;
    last = ft.contours[c];
    if (last < first || last >= ft.n_points) malformed("contour ends out of order or past the last point");
    if (tag(first) == FT_CURVE_TAG_CUBIC) malformed("a contour starts at a cubic control point");
    FramePoint start = frame(first);
    int limit = last, k = first;  // k: the last point consumed
    if (tag(first) == FT_CURVE_TAG_CONIC) {
      if (tag(last) == FT_CURVE_TAG_ON) {
        start = frame(last);
        --limit;
      } else {
        start = midpoint(start, frame(last));
      }
      k = first - 1;
    }
    const Vec2 start_px = pixel(start);
    out.move_to(start_px);
    bool closed = false;
    while (k < limit && !closed) {
      ++k;
      const int t = tag(k);
      if (t == FT_CURVE_TAG_ON) {
        out.line_to(pixel(frame(k)));
      } else if (t == FT_CURVE_TAG_CONIC) {
        FramePoint control = frame(k);
        for (;;) {
          if (k >= limit) {
            out.quad_to(pixel(control), start_px);
            closed = true;
            break;
          }
          const FramePoint next = frame(++k);
          if (tag(k) == FT_CURVE_TAG_ON) {
            out.quad_to(pixel(control), pixel(next));
            break;
          }
          if (tag(k) != FT_CURVE_TAG_CONIC) malformed("a cubic control point follows a conic one");
          out.quad_to(pixel(control), pixel(midpoint(control, next)));
          control = next;
        }
      } else {
        if (k + 1 > limit || tag(k + 1) != FT_CURVE_TAG_CUBIC) malformed("a cubic control point without its pair");
        const Vec2 c1 = pixel(frame(k)), c2 = pixel(frame(k + 1));
        k += 2;
        if (k <= limit) {
          out.cubic_to(c1, c2, pixel(frame(k)));
        } else {
          out.cubic_to(c1, c2, start_px);
          closed = true;
        }
      }
    }
    if (!closed) out.line_to(start_px);
  }
}

}  // namespace glyphscan::outline_walk
