#pragma once
// Flattening: Outline (Bezier segments, pixels) -> Polygons (closed polylines, pixels), the filler's input.
// (flatten_outline, font.hpp, does the same from FreeType's points, with no Outline stored.)
//
// Three ways to cut a curve B(t), t in [0, 1], into n straight pieces, n in closed form per curve (no
// recursion, no stack, one evaluation per vertex):
//
// Chords (the classical rule): vertices on the curve at t = i / n. For |B''| <= M the chord over a
//   parameter interval h is within M h^2 / 8 of the curve (linear-interpolation error), so
//   quadratic (B'' = 2 (P0 - 2 P1 + P2)):  n = ceil(sqrt(|P0 - 2 P1 + P2| / (4 tol))),
//   cubic (B'' = 6 ((1 - t) D1 + t D2), D1 = P0 - 2 P1 + P2, D2 = P1 - 2 P2 + P3):
//                                          n = ceil(sqrt(3 max(|D1|, |D2|) / (4 tol))).
//   Every chord cuts off a lune of area (2/3) sagitta x length on the same side, so a pixel's coverage
//   is off by about (2/3) tol per pixel of curve in it: exact coverage needs a tiny tol and many pieces.
//
// Exact (the default): the area-balanced polygon. Vertex i sits at B(t_i) - (h^2 / 12) B''(t_i), moved
//   off the curve toward its convex side by 2/3 of the local sagitta, so that every piece encloses the
//   same area as the arc it replaces: exactly for quadratics (B'' constant), and for the inner pieces of
//   cubics (B'' linear, so the mean of the two vertex shifts is the shift at the middle); the two end
//   pieces, whose outer vertex stays on the curve, have parameter length h / sqrt(2), which balances
//   them too, so h = 1 / (n - 2 + sqrt(2)). What a pixel still sees is the lobes of each piece, the
//   curve weaving around it with zero net area: at most about 0.13 s L for a piece of sagitta s and
//   length L, and a pixel boundary tangent to the curve adds at most about 0.27 s L.
//   Two rules pick n, each in closed form, the larger wins:
//   distance: the polygon stays within tol of the curve. For quadratics the deviation is
//     h^2 |B''| |1/12 - u (1 - u) / 2| <= h^2 |B''| / 12; for cubics the linear part of B'' adds at most
//     a factor sqrt(2) (proof in src/raster/flatten.cpp), so n = ceil(sqrt(c max|B''| / tol)), c = 1/12, sqrt(2)/12.
//   area: a piece's sagitta s times its length L is |B' x B''| h^3 / 8 (the bend, B' x B'', measures
//     how fast the curve turns away from its chord), so n = ceil(cbrt(max|B' x B''| / (8 tol kAreaScalePx))).
//     For a quadratic B' x B'' = 4 (P1 - P0) x (P2 - P1) is constant and the rule exact; for a cubic,
//     with Xij = E_i x E_j of its control polygon's edges, B'(u) x B''(v) is a tensor-product Bernstein
//     polynomial with coefficients 18 {X01, X12, X02 - X01, X02 - X12} (and repeats), so their largest
//     magnitude bounds it for any two parameters in a piece (the convex-hull property). This is tighter
//     than max|B''| max|B'|, which counts the curve's speed along its chord as bending.
//   A curve is never a single chord (n >= 2 unless it is straight): a chord always loses area to one
//   side, and the many tiny curves of a small glyph put several such losses into one pixel.
//   At the default tolerance this is within one level of the exact coverage at 8-256 px on both bundled
//   fonts (glyphscan compare --truth), with a fraction of the chords' pieces.
//
// FreeType: reproduces FreeType 2.12's own smooth-rasterizer flattening, so that our filler can reproduce
//   its pixels: conics in 2^k equal pieces until |P0 - 2 P1 + P2| / 4^k <= 1/4 px (deviation 1/16 px),
//   cubics bisected until |2 P3 - 3 P2 + P0| and |P3 - 3 P1 + 2 P0| are within 1/2 px in x and y,
//   vertices on FreeType's 1/256 px grid. The tolerance is ignored there.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "glyphscan/raster/bezier.hpp"
#include "glyphscan/raster/outline.hpp"
#include "glyphscan/raster/uninitialized.hpp"

namespace glyphscan {

// Default tolerance of the exact flattening: flattening finer changes no pixel by more than one level of
// 255 on the bundled fonts at 8-256 px (tests/test_flatten.cpp "the default tolerance is converged"), and
// coverage is within one level of the exact area (glyphscan compare --truth).
inline constexpr double kDefaultTolerancePx = 0.1;
// The exact flattening's area rule: each piece's sagitta x length stays below tolerance x this.
inline constexpr double kAreaScalePx = 0.1;
inline constexpr double kMinTolerancePx = 1e-4;
inline constexpr double kMaxTolerancePx = 100;
// At most this many pieces per curve; only a curve of hostile size (second difference over 10^4 px at
// the default tolerance) hits it, and is then coarser than the tolerance.
inline constexpr int kMaxPiecesPerCurve = 4096;
// At most this many polygon vertices per flattened outline (bounded memory for hostile input).
inline constexpr std::size_t kMaxPolygonPoints = std::size_t{1} << 23;

// Closed polylines: the points of polygon i are points[ends[i-1] .. ends[i]) (the first starts at 0);
// each polygon closes from its last point back to its first.
struct Polygons {
  std::vector<Vec2, UninitializedAllocator<Vec2>> points;  // resize() leaves new points unspecified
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

// How curves become pieces: see the top of this file.
enum class FlattenMode { Exact, Chords, FreeType };
inline constexpr Named<FlattenMode> kFlattenModeNames[] = {
    {FlattenMode::Exact, "exact"}, {FlattenMode::Chords, "chords"}, {FlattenMode::FreeType, "freetype"}};
// "exact", "chords", "freetype": the names the command line and the JSON reports use.
const char* name_of(FlattenMode mode);

struct Flattening {
  FlattenMode mode = FlattenMode::Exact;
  double tolerance_px = kDefaultTolerancePx;
};
// "exact to 0.1 px", "chords to 0.001 px" or "freetype": for headers of reports.
std::string describe(const Flattening& how);

// Pieces of the chords rule.
int pieces_for(const QuadBezier& q, double tolerance_px);
int pieces_for(const CubicBezier& c, double tolerance_px);
// Pieces the exact and chords rules cut a segment into (1 for a line).
int pieces_of(const Segment& s, const Flattening& how);

// Clears `out` and fills it with the flattened outline. Throws Error when the tolerance is outside
// [kMinTolerancePx, kMaxTolerancePx] or the result would exceed kMaxPolygonPoints.
void flatten(const Outline& outline, double tolerance_px, Polygons& out);
void flatten(const Outline& outline, const Flattening& how, Polygons& out);

}  // namespace glyphscan
