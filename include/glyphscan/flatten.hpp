#pragma once
// Flattening: Outline (Bezier segments, pixels) -> Polygons (closed polylines, pixels), the filler's input.
//
// Each curve is subdivided into n pieces of equal parameter length, n chosen per curve from its second
// differences so that the curve never strays more than `tolerance_px` from the polyline:
//   For B with |B''| <= M on [0, 1], the chord over a parameter interval of length h differs from the curve
//   by at most M h^2 / 8 (linear-interpolation error, valid for vectors through the Green's function).
//   Quadratic: B'' = 2 (P0 - 2 P1 + P2), so n = ceil(sqrt(|P0 - 2 P1 + P2| / (4 tol))).
//   Cubic: B''(t) = 6 ((1 - t) D1 + t D2) with D1 = P0 - 2 P1 + P2, D2 = P1 - 2 P2 + P3,
//          so n = ceil(sqrt(3 max(|D1|, |D2|) / (4 tol))).
// The count is closed form: no recursion, no stack, one evaluation per vertex.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "glyphscan/bezier.hpp"
#include "glyphscan/outline.hpp"

namespace glyphscan {

// Default tolerance: flattening finer than this changes no pixel by more than one level of 255 on the
// bundled fonts at 8-256 px (measured by tests/test_flatten.cpp "default tolerance is converged").
inline constexpr double kDefaultTolerancePx = 0.003;
inline constexpr double kMinTolerancePx = 1e-4;
inline constexpr double kMaxTolerancePx = 100;
// At most this many pieces per curve; only a curve whose second difference exceeds
// 4 tol kMaxPiecesPerCurve^2 (over 10^5 px at the default tolerance) hits it, and is then coarser.
inline constexpr int kMaxPiecesPerCurve = 4096;
// At most this many polygon vertices per flattened outline (bounded memory for hostile input).
inline constexpr std::size_t kMaxPolygonPoints = std::size_t{1} << 23;

// Closed polylines: the points of polygon i are points[ends[i-1] .. ends[i]) (the first starts at 0);
// each polygon closes from its last point back to its first.
struct Polygons {
  std::vector<Vec2> points;
  std::vector<std::uint32_t> ends;

  void clear() {
    points.clear();
    ends.clear();
  }
  std::size_t count() const { return ends.size(); }
  std::span<const Vec2> polygon(std::size_t i) const {
    const std::size_t begin = i == 0 ? 0 : ends[i - 1];
    return std::span<const Vec2>(points).subspan(begin, ends[i] - begin);
  }
};

// How curves become chords. Exact (the default) follows the bound above at `tolerance_px`. FreeType
// reproduces FreeType 2.12's own smooth-rasterizer flattening, so that our filler can reproduce its
// pixels: conics in 2^k equal pieces until |P0 - 2 P1 + P2| / 4^k <= 1/4 px (deviation 1/16 px), cubics
// bisected until |2 P3 - 3 P2 + P0| and |P3 - 3 P1 + 2 P0| are within 1/2 px in x and y, vertices on
// FreeType's 1/256 px grid. The tolerance is ignored there.
enum class FlattenMode { Exact, FreeType };

struct Flattening {
  FlattenMode mode = FlattenMode::Exact;
  double tolerance_px = kDefaultTolerancePx;
};

int pieces_for(const QuadBezier& q, double tolerance_px);
int pieces_for(const CubicBezier& c, double tolerance_px);

// Clears `out` and fills it with the flattened outline. Throws Error when the tolerance is outside
// [kMinTolerancePx, kMaxTolerancePx] or the result would exceed kMaxPolygonPoints.
void flatten(const Outline& outline, double tolerance_px, Polygons& out);
void flatten(const Outline& outline, const Flattening& how, Polygons& out);

}  // namespace glyphscan
