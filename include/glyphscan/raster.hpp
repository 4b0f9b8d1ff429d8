#pragma once
// The scanline filler: Polygons (closed polylines, pixels, y down) + fill rule -> 8-bit coverage in a
// GrayImage. Coverage is the exact area of the filled region inside each pixel square, quantised as
// round(255 * area); no supersampling. See src/raster.cpp for the design.
#include <cstddef>
#include <vector>

#include "glyphscan/flatten.hpp"
#include "glyphscan/image.hpp"
#include "glyphscan/outline.hpp"

namespace glyphscan {

// Cells of accumulator the filler keeps at once (4 MiB of floats); larger boxes are filled in bands.
inline constexpr std::size_t kBandCells = std::size_t{1} << 20;

class Rasterizer {
 public:
  // Fills `polygons` with `rule` into `canvas`: every pixel of the polygons' bounding box clipped to the
  // canvas is overwritten with its coverage; pixels outside that box are left as they are. Geometry off
  // the canvas is clipped without losing winding. Throws Error for a non-finite coordinate or one beyond
  // kMaxCoordinatePx. Allocates only when a box is larger than any before it.
  void fill(const Polygons& polygons, FillRule rule, GrayImage& canvas);

 private:
  void deposit_line(double x0, double y0, double x1, double y1);
  void deposit_clipped(double x0, double y0, double x1, double y1, double dir);
  void deposit_rows(double x0, double y0, double x1, double y1, double dir);
  void deposit_row(int row, double xa, double xb, double dy);
  void resolve(FillRule rule, GrayImage& canvas, int x0, int y0);

  std::vector<float> cells_;  // rows_ x (width_ + 2), all zero between calls
  int width_ = 0;             // columns of the region being filled
  int rows_ = 0;              // rows of the current band
};

// Outline -> polygons -> coverage, with its scratch kept between calls: the whole of our pipeline after
// outline conversion. Not thread-safe; use one per thread.
class Renderer {
 public:
  void render(const Outline& outline, const Flattening& how, GrayImage& canvas);
  void render(const Outline& outline, double tolerance_px, GrayImage& canvas) {
    render(outline, Flattening{FlattenMode::Exact, tolerance_px}, canvas);
  }
  const Polygons& polygons() const { return polygons_; }

 private:
  Polygons polygons_;
  Rasterizer rasterizer_;
};

}  // namespace glyphscan
