#pragma once
// The scanline filler: Polygons (closed polylines, pixels, y down) + fill rule -> 8-bit coverage in a
// GrayImage. Coverage is the exact area of the filled region inside each pixel square, quantised as
// round(255 * area); no supersampling. The design: src/raster/raster.cpp and the files it names.
#include <cstddef>
#include <memory>

#include "glyphscan/raster/flatten.hpp"
#include "glyphscan/raster/image.hpp"
#include "glyphscan/raster/outline.hpp"

namespace glyphscan {

// Cells of accumulator the filler keeps at once (4 MiB of floats); larger boxes are filled in bands.
inline constexpr std::size_t kBandCells = std::size_t{1} << 20;
// Work the exact sweep of one fill may take (a unit per chain per slab, and per pair of edges two
// neighbouring chains are compared on): glyphs use hundreds to tens of thousands; a hostile outline past
// it gets the rest of its band accumulated, overlaps counted twice, so that its time stays bounded.
inline constexpr double kExactBudget = 1 << 24;

// Pixels [x0, x1) x [y0, y1) of a canvas.
struct PixelBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x0 >= x1 || y0 >= y1; }
};

class Rasterizer {
 public:
  // Fills `polygons` with `rule` into `canvas`: every pixel of the polygons' bounding box clipped to the
  // canvas is overwritten with its coverage, the exact area of the region the rule calls inside, and that
  // box is returned; pixels outside it are left as they are. Geometry off the canvas is clipped without
  // losing winding. `overlap` says what the caller knows: None trusts the caller and accumulates only
  // (for overlapping polygons that is the classical result, overlaps counted twice and clamped); Unknown,
  // BetweenContours and Present sweep the band by chains and deposit only the filled region's boundary,
  // which is exact whether or not contours overlap (and cheaper than deciding first: see src/raster/sweep.cpp).
  // Throws Error for a non-finite coordinate or one beyond kMaxCoordinatePx. Allocates only when a box is
  // larger, or an outline has more edges, than any before it.
  PixelBox fill(const Polygons& polygons, FillRule rule, GrayImage& canvas, Overlap overlap = Overlap::Unknown);

  Rasterizer();
  ~Rasterizer();
  Rasterizer(Rasterizer&&) noexcept;
  Rasterizer& operator=(Rasterizer&&) noexcept;

 private:
  struct State;  // the accumulator and the sweep's scratch (src/raster/), kept between calls
  std::unique_ptr<State> state_;
};

// Outline -> polygons -> coverage, with its scratch kept between calls: the whole of our pipeline after
// outline conversion. Not thread-safe; use one per thread.
class Renderer {
 public:
  // Writes every pixel of `canvas` (the outline's coverage, 0 elsewhere): it needs no clearing first.
  // Exact unless outline.overlap is None (Rasterizer::fill).
  void render(const Outline& outline, const Flattening& how, GrayImage& canvas);
  void render(const Outline& outline, double tolerance_px, GrayImage& canvas) {
    render(outline, Flattening{FlattenMode::Exact, tolerance_px}, canvas);
  }
  // The same for polygons flattened elsewhere (flatten_outline, font.hpp: a FreeType outline straight to
  // polygons), with the fill rule and what is `known` of the overlaps, as the outline would carry them.
  void render(const Polygons& polygons, FillRule rule, Overlap known, GrayImage& canvas);
  // The polygons render(outline, ...) flattens into, for callers that flatten elsewhere into them
  // (render_outline, font.hpp).
  Polygons& scratch() { return polygons_; }

 private:
  Polygons polygons_;
  Rasterizer rasterizer_;
};

// The exact reference of --truth: our filler's exact path (the area of the filled region, overlaps
// included, whatever the classification says) on a flattening far finer than any pixel can show.
inline constexpr double kTruthTolerancePx = 0.0002;
// The exact reference of one outline (converted onto `canvas`'s placement): every pixel of the canvas.
// It marks the outline Overlap::Present, so that the truth never rests on the classification.
void render_truth(Renderer& renderer, Outline& outline, GrayImage& canvas);

}  // namespace glyphscan
