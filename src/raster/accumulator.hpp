#pragma once
// The accumulator of one band (src/raster/accumulate.cpp): signed-area cells, the touched-chunk masks, and
// the deposit's steps, which both the accumulation and the exact sweep (src/raster/sweep.cpp) cut their
// edges with. The steps are defined here, so that each caller's loop inlines them. Private to the library.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "glyphscan/raster/flatten.hpp"
#include "glyphscan/raster/image.hpp"
#include "glyphscan/raster/outline.hpp"

// The deposit's steps are inlined into its loops whatever the compiler's budget says: called from the
// exact path too, GCC 12 stopped inlining them into the fast path's vertex loop.
#if defined(__GNUC__)
#define GLYPHSCAN_HOT_INLINE inline __attribute__((always_inline))
#else
#define GLYPHSCAN_HOT_INLINE inline
#endif

namespace glyphscan::raster_detail {

// The accumulator is resolved in chunks of this many cells: a chunk no edge touched holds only zeros, so
// its pixels all take the running sum's level and are written without reading a cell (the measurements
// behind 16: docs/performance.md, "Choices measured").
inline constexpr int kChunkCells = 16;
// Regions at least this many cells wide keep the touched-chunk masks and resolve sparsely; narrower
// ones resolve every cell, which is cheaper than the bookkeeping (docs/performance.md, "Choices measured").
inline constexpr int kSparseMinStride = 96;

// min and max of two finite doubles as one minsd or maxsd each: std::min and std::max compile to a
// compare and branch here.
#if defined(__SSE2__)
inline double ordered_min(double a, double b) { return _mm_cvtsd_f64(_mm_min_sd(_mm_set_sd(a), _mm_set_sd(b))); }
inline double ordered_max(double a, double b) { return _mm_cvtsd_f64(_mm_max_sd(_mm_set_sd(a), _mm_set_sd(b))); }
#else
inline double ordered_min(double a, double b) { return std::min(a, b); }
inline double ordered_max(double a, double b) { return std::max(a, b); }
#endif

// y0 < y1, both within the band [0, h]: splits the edge where it crosses x = 0 or x = w and drops or
// clamps the outside parts as the essay above says, handing each part to rows(x0, y0, x1, y1, dir), in the
// order the edge runs (bottom first for dir = -1), so that the exact path's chains come end to end.
template <class Rows>
inline void clip_columns(double x0, double y0, double x1, double y1, double dir, double w, Rows& rows) {
  if (x0 >= w && x1 >= w) return;
  if (x0 <= 0 && x1 <= 0) {
    rows(0.0, y0, 0.0, y1, dir);
    return;
  }
  auto split_at = [&](double xc) {
    const double yc = std::clamp(y0 + std::clamp((xc - x0) / (x1 - x0), 0.0, 1.0) * (y1 - y0), y0, y1);
    if (dir > 0) clip_columns(x0, y0, xc, yc, dir, w, rows);
    clip_columns(xc, yc, x1, y1, dir, w, rows);
    if (dir < 0) clip_columns(x0, y0, xc, yc, dir, w, rows);
  };
  if ((x0 < 0) != (x1 < 0)) return split_at(0);
  if ((x0 > w) != (x1 > w)) return split_at(w);
  rows(x0, y0, x1, y1, dir);
}

// An edge of the band's frame, clipped to the band (rows [0, h), columns [0, w)): each part that can
// change a pixel goes to rows(x0, y0, x1, y1, dir) with y0 < y1 and dir = +1 for an edge going down.
template <class Rows>
inline void clip_edge(double x0, double y0, double x1, double y1, double w, double h, Rows&& rows) {
  if (y0 == y1) return;  // horizontal edges add no height anywhere
  double dir = 1;
  if (y0 > y1) {
    std::swap(x0, x1);
    std::swap(y0, y1);
    dir = -1;
  }
  if (y1 <= 0 || y0 >= h) return;
  // Clip by interpolating with a parameter in [0, 1], never with a slope: a nearly horizontal edge
  // (dy of 1e-300) has an infinite slope, and inf * 0 would poison the cells with NaN.
  const double xa = x0, ya = y0, dx = x1 - x0, dy = y1 - y0;
  if (y0 < 0) {
    x0 = xa + std::clamp(-ya / dy, 0.0, 1.0) * dx;
    y0 = 0;
  }
  if (y1 > h) {
    x1 = xa + std::clamp((h - ya) / dy, 0.0, 1.0) * dx;
    y1 = h;
  }
  clip_columns(x0, y0, x1, y1, dir, w, rows);
}

class Accumulator {
 public:
  // The deposit's mode, a template parameter so that the plain dense path does not test for it: kSparse
  // marks the touched chunks.
  static constexpr unsigned kSparse = 1;

  // Ready for a region of width x height cells, in bands of at most band_cells cells: the rows' stride and
  // masks, and the storage (grown, never shrunk; all zero between fills). Returns the rows of a band.
  int prepare(int width, int height, std::size_t band_cells);
  void set_rows(int rows) { rows_ = rows; }  // of the band being filled
  int width() const { return width_; }
  int rows() const { return rows_; }
  bool sparse() const { return sparse_; }

  // Every edge of every polygon, moved by (-x0, -y0) into the band (src/raster/accumulate.cpp).
  template <unsigned Mode, bool Clip>
  void deposit_polygons(const Polygons& polygons, int x0, int y0);
  // The band's cells to levels of 255 on the canvas at (x0, y0), the cells left zero (src/raster/resolve.cpp).
  void resolve(FillRule rule, GrayImage& canvas, int x0, int y0) noexcept;

  template <unsigned Mode>
  void deposit_rows(double x0, double y0, double x1, double y1, double dir) noexcept;
  template <unsigned Mode>
  void deposit_across(int first, int last, double x0, double y0, double x1, double y1, double dir) noexcept;
  template <unsigned Mode>
  void deposit_column(int first, int last, double x, double y0, double y1, double dir) noexcept;
  template <unsigned Mode>
  void deposit_row(int row, double xa, double xb, double dy) noexcept;
  template <unsigned Mode>
  void deposit_cell(float* cell, std::uint64_t* mask, int column, double xa, double xb, double dy) noexcept;
  template <unsigned Mode>
  void deposit_piece(float* cell, std::uint64_t* mask, double xa, double xb, double dy) noexcept;

 private:
  void mark_touched(std::uint64_t* mask, unsigned first, unsigned last) noexcept;

  std::vector<float> cells_;            // rows_ x stride_, all zero between calls
  std::vector<std::uint64_t> touched_;  // rows_ x words_: bit k set when chunk k of the row was written
  int width_ = 0;                       // columns of the region being filled
  int stride_ = 0;                      // cells per row: width_ + 2 spare, rounded up to whole chunks
  int words_ = 0;                       // touched_ words per row
  int rows_ = 0;                        // rows of the current band
  bool sparse_ = false;                 // whether touched_ is kept and resolve skips untouched chunks
};

// 0 <= x <= width, 0 <= y0 < y1 <= rows: cut at row boundaries. Inline, since most edges of a finely
// flattened outline stay within one row.
template <unsigned Mode>
GLYPHSCAN_HOT_INLINE void Accumulator::deposit_rows(double x0, double y0, double x1, double y1, double dir) noexcept {
  const int first = static_cast<int>(y0);
  // The row holding the end; when y1 is a row boundary the row below gets a piece of height zero, which
  // for the band's last row is the spare row below it (no test for it here).
  const int last = static_cast<int>(y1);
  if (first == last) {
    deposit_row<Mode>(first, x0, x1, (y1 - y0) * dir);
  } else
    deposit_across<Mode>(first, last, x0, y0, x1, y1, dir);
}

// An edge from row `first` to row `last` (first < last). The slope is finite: an edge that crosses a row
// boundary k >= 1 has y1 - y0 of at least one ulp of k.
template <unsigned Mode>
GLYPHSCAN_HOT_INLINE void Accumulator::deposit_across(int first, int last, double x0, double y0, double x1, double y1, double dir) noexcept {
  if (x0 == x1) {  // stems: one column, the same two deltas on every whole row
    deposit_column<Mode>(first, last, x0, y0, y1, dir);
    return;
  }
  const double dxdy = (x1 - x0) / (y1 - y0), lo = std::min(x0, x1), hi = std::max(x0, x1);
  // The first row, from y0 down to its lower boundary.
  double xa = x0, xb = std::clamp(x0 + (first + 1 - y0) * dxdy, lo, hi);
  deposit_row<Mode>(first, xa, xb, (first + 1 - y0) * dir);
  // Whole rows: each of height dir, with x stepping by dxdy (clamped, so that rounding cannot carry it
  // off the edge's span) and the row's cells and mask by one stride: the long edges of large glyphs.
  float* cell = cells_.data() + static_cast<std::size_t>(first + 1) * stride_;
  std::uint64_t* mask = touched_.data() + static_cast<std::size_t>(first + 1) * words_;
  for (int row = first + 1; row < last; ++row) {
    xa = xb;
    xb = std::clamp(xa + dxdy, lo, hi);
    deposit_piece<Mode>(cell, mask, xa, xb, dir);
    cell += stride_;
    mask += words_;
  }
  deposit_row<Mode>(last, xb, x1, (y1 - last) * dir);
}

// A vertical edge at x from y0 in row `first` to y1 in row `last` (first < last).
template <unsigned Mode>
inline void Accumulator::deposit_column(int first, int last, double x, double y0, double y1, double dir) noexcept {
  const int c = static_cast<int>(x);
  const double f = x - c;
  float* cell = cells_.data() + static_cast<std::size_t>(first) * stride_ + c;
  std::uint64_t* mask = touched_.data() + static_cast<std::size_t>(first) * words_;
  auto add = [&](double dy) {
    if constexpr (Mode & kSparse) mark_touched(mask, static_cast<unsigned>(c), static_cast<unsigned>(c) + 1);
    cell[0] += static_cast<float>(dy * (1 - f));
    cell[1] += static_cast<float>(dy * f);
    cell += stride_;
    mask += words_;
  };
  add((first + 1 - y0) * dir);
  const float left = static_cast<float>(dir * (1 - f)), right = static_cast<float>(dir * f);
  for (int row = first + 1; row < last; ++row) {
    if constexpr (Mode & kSparse) mark_touched(mask, static_cast<unsigned>(c), static_cast<unsigned>(c) + 1);
    cell[0] += left;
    cell[1] += right;
    cell += stride_;
    mask += words_;
  }
  add((y1 - last) * dir);
}

// Marks the chunks of cells first .. last of a row (its mask words) as written. Most pieces stay in one
// chunk: one OR.
inline void Accumulator::mark_touched(std::uint64_t* mask, unsigned first, unsigned last) noexcept {
  unsigned k = first / kChunkCells;
  const unsigned k1 = last / kChunkCells;
  mask[k / 64] |= std::uint64_t{1} << (k % 64);
  while (k < k1) {
    ++k;
    mask[k / 64] |= std::uint64_t{1} << (k % 64);
  }
}

// A piece within the cell of `column` of a row (given by its cells and mask words): most pieces of a
// small glyph.
template <unsigned Mode>
GLYPHSCAN_HOT_INLINE void Accumulator::deposit_cell(float* cell, std::uint64_t* mask, int column, double xa, double xb, double dy) noexcept {
  if constexpr (Mode & kSparse) mark_touched(mask, static_cast<unsigned>(column), static_cast<unsigned>(column) + 1);
  const double right = dy * ((xa + xb) * 0.5 - column);  // dy times the mean offset within the cell
  cell[column] += static_cast<float>(dy - right);
  cell[column + 1] += static_cast<float>(right);
}

// One straight piece inside a row, from x = xa to x = xb, with signed height dy.
template <unsigned Mode>
GLYPHSCAN_HOT_INLINE void Accumulator::deposit_row(int row, double xa, double xb, double dy) noexcept {
  deposit_piece<Mode>(cells_.data() + static_cast<std::size_t>(row) * stride_, touched_.data() + static_cast<std::size_t>(row) * words_,
                        xa, xb, dy);
}

// The same, given the row's cells and mask words: cut at column boundaries.
template <unsigned Mode>
GLYPHSCAN_HOT_INLINE void Accumulator::deposit_piece(float* cell, std::uint64_t* mask, double xa, double xb, double dy) noexcept {
  int c0 = static_cast<int>(xa);
  int c1 = static_cast<int>(xb);
  if (c0 == c1) return deposit_cell<Mode>(cell, mask, c0, xa, xb, dy);
  // The area right of a straight piece does not depend on its direction: order its ends, without a
  // branch (which way a piece runs is data, and a mispredicted swap costs more than the ordering).
  const double lo = ordered_min(xa, xb), hi = ordered_max(xa, xb);
  xa = lo;
  xb = hi;
  const int c_lo = std::min(c0, c1), c_hi = std::max(c0, c1);  // truncation keeps the order
  c0 = c_lo;
  c1 = c_hi;
  if constexpr (Mode & kSparse) mark_touched(mask, static_cast<unsigned>(c0), static_cast<unsigned>(c1) + 1);
  // Height per unit of x. Finite: xb - xa spans a column boundary k >= 1, so it is at least one ulp of k;
  // each part below is that times an x extent no longer than xb - xa.
  const double per_x = dy / (xb - xa);
  // First, partial cell: from xa to c0 + 1, mean offset ((xa - c0) + 1) / 2.
  double part = per_x * (c0 + 1 - xa);
  double right = part * ((xa - c0 + 1) * 0.5);
  cell[c0] += static_cast<float>(part - right);
  cell[c0 + 1] += static_cast<float>(right);
  // Whole cells (only when the piece spans more than one column, so xb - xa > 1): mean offset 1/2.
  const float half = static_cast<float>(per_x * 0.5);
  for (int c = c0 + 1; c < c1; ++c) {
    cell[c] += half;
    cell[c + 1] += half;
  }
  // Last, partial cell: from c1 to xb.
  part = per_x * (xb - c1);
  right = part * ((xb - c1) * 0.5);
  cell[c1] += static_cast<float>(part - right);
  cell[c1 + 1] += static_cast<float>(right);
}

}  // namespace glyphscan::raster_detail
