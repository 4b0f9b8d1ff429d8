// The scanline filler: Rasterizer::fill, by accumulation (src/raster/accumulate.cpp) or by the exact
// sweep (src/raster/sweep.cpp), each ending in the resolve (src/raster/resolve.cpp).
//
// Invariants. The accumulator covers the polygons' bounding box clipped to the canvas, with two spare
// columns per row (rounded up to whole chunks) so that the piece at the right edge has somewhere to put
// its remainder, and a spare row below for the zero-height pieces of edges ending on the last boundary;
// it is all zeros between calls. Edges are clipped, never dropped: the parts above or below the band
// touch no visible row; the parts right of the region add nothing to any visible pixel (the exact path
// keeps them on x = width, in the spare column, so that its chains stay whole); the parts left of it are
// moved onto its left edge (x = 0), which keeps their full height, and so the winding, for every pixel to
// their right.
// This is exact, because a pixel's coverage depends on an edge only through clamp(x, column, column + 1).
// Boxes with more than kBandCells cells are filled in bands of rows, each band re-walking the edge list, so
// memory stays bounded for any glyph size.
//
// Known limits. Floats accumulate the deltas: the error stays far below half a level of 255 for any
// glyph-sized row. A fill whose sweep would take more than kExactBudget work (hostile outlines: thousands
// of edges crossing in a few rows) accumulates the rest of its band as it is, overlaps counted twice. The
// sweep fills the polygon, so curves that pass within the flattening's deviation of each other without
// meeting may be filled as polygons that do.
#include "glyphscan/raster/raster.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "glyphscan/raster/error.hpp"
#include "raster/accumulator.hpp"
#include "raster/sweep.hpp"

namespace glyphscan {

using raster_detail::Accumulator;

struct Rasterizer::State {
  Accumulator accumulator;
  raster_detail::ExactSweep sweep;
};

Rasterizer::Rasterizer() : state_(std::make_unique<State>()) {}
Rasterizer::~Rasterizer() = default;
Rasterizer::Rasterizer(Rasterizer&&) noexcept = default;
Rasterizer& Rasterizer::operator=(Rasterizer&&) noexcept = default;

namespace {

[[noreturn]] void refuse_point(Vec2 p) {
  throw Error("polygon point (" + std::to_string(p.x) + ", " + std::to_string(p.y) + ") is not finite or beyond the limit of " +
              std::to_string(static_cast<long>(kMaxCoordinatePx)) + " px");
}

// The points' bounding box; throws Error naming the first point that is not finite or beyond
// kMaxCoordinatePx. One pass of packed min, max and sum (a NaN or infinity poisons the sum), then the
// slow search only when something is wrong.
Rect checked_bounds(std::span<const Vec2> points) {
  Rect box;
  double sum = 0;
#if defined(__SSE2__)
  __m128d lo = _mm_set1_pd(INFINITY), hi = _mm_set1_pd(-INFINITY), total = _mm_setzero_pd();
  for (const Vec2& p : points) {
    const __m128d v = _mm_loadu_pd(&p.x);
    lo = _mm_min_pd(lo, v);  // a NaN lane can leave lo and hi wrong; the sum catches it
    hi = _mm_max_pd(hi, v);
    total = _mm_add_pd(total, v);
  }
  double l[2], h[2], t[2];
  _mm_storeu_pd(l, lo);
  _mm_storeu_pd(h, hi);
  _mm_storeu_pd(t, total);
  if (!points.empty()) box = Rect{l[0], l[1], h[0], h[1]};
  sum = t[0] + t[1];
#else
  for (const Vec2& p : points) {
    box.include(p);
    sum += p.x + p.y;
  }
#endif
  const bool fine = std::isfinite(sum) && (points.empty() || (box.x0 >= -kMaxCoordinatePx && box.y0 >= -kMaxCoordinatePx &&
                                                              box.x1 <= kMaxCoordinatePx && box.y1 <= kMaxCoordinatePx));
  if (!fine)
    for (const Vec2& p : points)
      if (!is_finite(p) || std::abs(p.x) > kMaxCoordinatePx || std::abs(p.y) > kMaxCoordinatePx) refuse_point(p);
  return box;
}

}  // namespace

PixelBox Rasterizer::fill(const Polygons& polygons, FillRule rule, GrayImage& canvas, Overlap overlap) {
  const Rect box = checked_bounds(polygons.points);
  if (box.empty()) return {};
  // floor and ceil by truncation (the box is within kMaxCoordinatePx): no libm call per glyph.
  auto floor_int = [](double v) { const int i = static_cast<int>(v); return i - (v < i); };
  auto ceil_int = [](double v) { const int i = static_cast<int>(v); return i + (v > i); };
  const int rx0 = std::max(0, floor_int(box.x0));
  const int rx1 = std::min(canvas.width(), ceil_int(box.x1));
  const int ry0 = std::max(0, floor_int(box.y0));
  const int ry1 = std::min(canvas.height(), ceil_int(box.y1));
  if (rx0 >= rx1 || ry0 >= ry1) return {};

  Accumulator& acc = state_->accumulator;
  const int band_rows = acc.prepare(rx1 - rx0, ry1 - ry0, kBandCells);

  const bool exact = overlap != Overlap::None;
  state_->sweep.start_fill(kExactBudget);
  // The common case, a glyph inside its canvas and one band: no edge needs clipping.
  const bool unclipped = box.x0 >= 0 && box.y0 >= 0 && box.x1 <= canvas.width() && box.y1 <= canvas.height() && band_rows == ry1 - ry0;
  if (unclipped && !exact) {
    acc.set_rows(band_rows);
    if (acc.sparse())
      acc.deposit_polygons<Accumulator::kSparse, false>(polygons, rx0, ry0);
    else
      acc.deposit_polygons<0, false>(polygons, rx0, ry0);
    acc.resolve(rule, canvas, rx0, ry0);
    return {rx0, ry0, rx1, ry1};
  }

  for (int band_y = ry0; band_y < ry1; band_y += band_rows) {
    acc.set_rows(std::min(band_rows, ry1 - band_y));
    if (exact) {  // sweeps the band, deposits the region's boundary and resolves
      if (acc.sparse())
        state_->sweep.fill_band<Accumulator::kSparse>(polygons, rule, acc, canvas, rx0, band_y, !unclipped);
      else
        state_->sweep.fill_band<0>(polygons, rule, acc, canvas, rx0, band_y, !unclipped);
      continue;
    }
    if (acc.sparse())
      acc.deposit_polygons<Accumulator::kSparse, true>(polygons, rx0, band_y);
    else
      acc.deposit_polygons<0, true>(polygons, rx0, band_y);
    acc.resolve(rule, canvas, rx0, band_y);
  }
  return {rx0, ry0, rx1, ry1};
}

void Renderer::render(const Outline& outline, const Flattening& how, GrayImage& canvas) {
  flatten(outline, how, polygons_);
  render(polygons_, outline.fill_rule, outline.overlap, canvas);
}

void Renderer::render(const Polygons& polygons, FillRule rule, Overlap known, GrayImage& canvas) {
  const PixelBox box = rasterizer_.fill(polygons, rule, canvas, known);
  // Every other pixel is blank: written here once, so that the canvas needs no clearing beforehand.
  const int w = canvas.width(), h = canvas.height();
  if (box.empty()) {
    canvas.fill(0);
    return;
  }
  if (box.y0 > 0) std::memset(canvas.row(0), 0, static_cast<std::size_t>(box.y0) * w);
  if (box.x0 > 0 || box.x1 < w)  // usually not: a glyph's canvas is its box
    for (int y = box.y0; y < box.y1; ++y) {
      std::memset(canvas.row(y), 0, static_cast<std::size_t>(box.x0));
      std::memset(canvas.row(y) + box.x1, 0, static_cast<std::size_t>(w - box.x1));
    }
  if (box.y1 < h) std::memset(canvas.row(box.y1), 0, static_cast<std::size_t>(h - box.y1) * w);
}

void render_truth(Renderer& renderer, Outline& outline, GrayImage& canvas) {
  outline.overlap = Overlap::Present;
  renderer.render(outline, Flattening{FlattenMode::Chords, kTruthTolerancePx}, canvas);
}

}  // namespace glyphscan
