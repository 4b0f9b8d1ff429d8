#pragma once
// The scanline filler: Polygons (closed polylines, pixels, y down) + fill rule -> 8-bit coverage in a
// GrayImage. Coverage is the exact area of the filled region inside each pixel square, quantised as
// round(255 * area); no supersampling. See src/raster.cpp for the design.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "glyphscan/flatten.hpp"
#include "glyphscan/image.hpp"
#include "glyphscan/outline.hpp"

namespace glyphscan {

// Cells of accumulator the filler keeps at once (4 MiB of floats); larger boxes are filled in bands.
inline constexpr std::size_t kBandCells = std::size_t{1} << 20;
// The accumulator is resolved in chunks of this many cells: a chunk no edge touched holds only zeros, so
// its pixels all take the running sum's level and are written without reading a cell.
inline constexpr int kChunkCells = 8;

// Resolves `n` accumulator cells into levels of 255 under `rule`: `sum` enters as the running total left
// of the cells and leaves as the total right of them; the cells are left zero. resolve_cells uses SSE2
// where the target has it and then reads and clears cells up to n rounded up to eight (a row's spare cells,
// which therefore must exist; their values join `sum`), so that no cell takes the scalar path;
// resolve_cells_scalar is its reference (and the path elsewhere).
void resolve_cells(float* cells, int n, float& sum, FillRule rule, std::uint8_t* out);
void resolve_cells_scalar(float* cells, int n, float& sum, FillRule rule, std::uint8_t* out);
// The level of a running total under `rule`: round(255 min(|a|, 1)) for non-zero, |a| folded mod 2 for even-odd.
std::uint8_t coverage_level(float sum, FillRule rule);

// Pixels [x0, x1) x [y0, y1) of a canvas.
struct PixelBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x0 >= x1 || y0 >= y1; }
};

class Rasterizer {
 public:
  // Fills `polygons` with `rule` into `canvas`: every pixel of the polygons' bounding box clipped to the
  // canvas is overwritten with its coverage, and that box is returned; pixels outside it are left as they
  // are. Geometry off the canvas is clipped without losing winding. Throws Error for a non-finite
  // coordinate or one beyond kMaxCoordinatePx. Allocates only when a box is larger than any before it.
  PixelBox fill(const Polygons& polygons, FillRule rule, GrayImage& canvas);

 private:
  // Sparse: whether to mark touched chunks (a template parameter, so the dense path has no test for it).
  template <bool Sparse, bool Clip>
  void deposit_polygons(const Polygons& polygons, int x0, int y0);
  template <bool Sparse>
  void deposit_line(double x0, double y0, double x1, double y1);
  template <bool Sparse>
  void deposit_clipped(double x0, double y0, double x1, double y1, double dir);
  template <bool Sparse>
  void deposit_rows(double x0, double y0, double x1, double y1, double dir);
  template <bool Sparse>
  void deposit_across(int first, int last, double x0, double y0, double x1, double y1, double dir);
  template <bool Sparse>
  void deposit_column(int first, int last, double x, double y0, double y1, double dir);
  template <bool Sparse>
  void deposit_row(int row, double xa, double xb, double dy);
  template <bool Sparse>
  void deposit_cell(float* cell, std::uint64_t* mask, int column, double xa, double xb, double dy);
  template <bool Sparse>
  void deposit_piece(float* cell, std::uint64_t* mask, double xa, double xb, double dy);
  void mark_touched(std::uint64_t* mask, unsigned first, unsigned last);
  void resolve(FillRule rule, GrayImage& canvas, int x0, int y0);
  template <FillRule Rule>
  void resolve(GrayImage& canvas, int x0, int y0);

  std::vector<float> cells_;              // rows_ x stride_, all zero between calls
  std::vector<std::uint64_t> touched_;    // rows_ x words_: bit k set when chunk k of the row was written
  int width_ = 0;                         // columns of the region being filled
  int stride_ = 0;                        // cells per row: width_ + 2 spare, rounded up to whole chunks
  int words_ = 0;                         // touched_ words per row
  int rows_ = 0;                          // rows of the current band
  bool sparse_ = false;                   // whether touched_ is kept and resolve skips untouched chunks
};

// Outline -> polygons -> coverage, with its scratch kept between calls: the whole of our pipeline after
// outline conversion. Not thread-safe; use one per thread.
class Renderer {
 public:
  // Writes every pixel of `canvas` (the outline's coverage, 0 elsewhere): it needs no clearing first.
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
