// Accumulation: the filler's fast path, and the deposit every path ends in.
//
// Algorithm. Exact area coverage by signed-area accumulation, the technique of FreeType's ftgrays,
// stb_truetype v2 and font-rs. Every polygon edge is cut at pixel-row and pixel-column boundaries; a piece
// inside the square of cell (x, row) with signed height dy (positive going down, negative going up) and mean
// x offset f within the cell adds dy * (1 - f) to cell x (the part of the square to the right of the piece)
// and dy * f to cell x + 1. A running sum along the row then turns these deltas into the signed winding-
// weighted area of every pixel: a piece contributes its full height to every pixel right of it. Two phases,
// kept apart: deposit (all edges) and resolve (the running sum and the fill rule, non-zero min(|a|, 1),
// even-odd |a| folded mod 2), which also clears the cells for the next call.
#include <algorithm>
#include <cstddef>
#include <span>

#include "raster/accumulator.hpp"

namespace glyphscan::raster_detail {

int Accumulator::prepare(int width, int height, std::size_t band_cells) {
  width_ = width;
  stride_ = (width_ + 2 + kChunkCells - 1) / kChunkCells * kChunkCells;
  words_ = (stride_ / kChunkCells + 63) / 64;
  sparse_ = stride_ >= kSparseMinStride;
  const std::size_t stride = static_cast<std::size_t>(stride_);
  const int band_rows = static_cast<int>(std::clamp<std::size_t>(band_cells / stride, 1, height));
  // One spare row below the band takes the zero-height pieces of edges that end on its lower boundary.
  const std::size_t rows_kept = static_cast<std::size_t>(band_rows) + 1;
  if (cells_.size() < rows_kept * stride) cells_.resize(rows_kept * stride, 0.0f);
  if (touched_.size() < rows_kept * words_) touched_.resize(rows_kept * words_, 0);
  return band_rows;
}

// Every edge of every polygon, moved by (-x0, -y0) into the band. Without Clip the edges must lie inside
// it (the common case: a glyph inside its canvas); with Clip they are clipped as the essay says.
template <unsigned Mode, bool Clip>
void Accumulator::deposit_polygons(const Polygons& polygons, int x0, int y0) {
  const double dx = x0, dy = y0;
  for (std::size_t i = 0; i < polygons.count(); ++i) {
    const std::span<const Vec2> poly = polygons.polygon(i);
    if (poly.size() < 2) continue;  // encloses nothing (flatten makes none; a caller's Polygons might)
    Vec2 prev{poly.back().x - dx, poly.back().y - dy};
    if constexpr (Clip) {
      auto rows = [this](double xa, double ya, double xb, double yb, double dir) { deposit_rows<Mode>(xa, ya, xb, yb, dir); };
      for (Vec2 p : poly) {
        p = {p.x - dx, p.y - dy};
        clip_edge(prev.x, prev.y, p.x, p.y, width_, rows_, rows);
        prev = p;
      }
    } else {
      // Inside the band every coordinate is >= 0, so truncation gives rows and columns. Each vertex's row
      // and column are found once, for both of its edges, and no edge picks its upper end before the
      // one-row test: that pick was a data-dependent branch per edge, mispredicted about as often as the
      // test itself. The cells and the stride are locals: as members they were reloaded for every edge.
      float* const cells = cells_.data();
      std::uint64_t* const masks = touched_.data();
      const std::size_t stride = static_cast<std::size_t>(stride_), words = static_cast<std::size_t>(words_);
      int prev_row = static_cast<int>(prev.y), prev_column = static_cast<int>(prev.x);
      for (Vec2 p : poly) {
        p = {p.x - dx, p.y - dy};
        const int row = static_cast<int>(p.y), column = static_cast<int>(p.x);
        // An edge within one row needs neither ordering nor a direction: its signed height says both.
        if (row == prev_row) {
          if (column == prev_column)  // (a horizontal one adds zeros)
            deposit_cell<Mode>(cells + row * stride, masks + row * words, column, prev.x, p.x, p.y - prev.y);
          else if (p.y != prev.y)  // a horizontal edge adds nothing
            deposit_piece<Mode>(cells + row * stride, masks + row * words, prev.x, p.x, p.y - prev.y);
        } else if (prev_row < row) {
          deposit_across<Mode>(prev_row, row, prev.x, prev.y, p.x, p.y, 1);
        } else {
          deposit_across<Mode>(row, prev_row, p.x, p.y, prev.x, prev.y, -1);
        }
        prev = p;
        prev_row = row;
        prev_column = column;
      }
    }
  }
}

template void Accumulator::deposit_polygons<0, false>(const Polygons&, int, int);
template void Accumulator::deposit_polygons<0, true>(const Polygons&, int, int);
template void Accumulator::deposit_polygons<Accumulator::kSparse, false>(const Polygons&, int, int);
template void Accumulator::deposit_polygons<Accumulator::kSparse, true>(const Polygons&, int, int);

}  // namespace glyphscan::raster_detail
