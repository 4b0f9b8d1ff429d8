// The scanline filler.
//
// Algorithm. Exact area coverage by signed-area accumulation, the technique of FreeType's ftgrays,
// stb_truetype v2 and font-rs. Every polygon edge is cut at pixel-row and pixel-column boundaries; a piece
// inside the square of cell (x, row) with signed height dy (positive going down, negative going up) and mean
// x offset f within the cell adds dy * (1 - f) to cell x (the part of the square to the right of the piece)
// and dy * f to cell x + 1. A running sum along the row then turns these deltas into the signed winding-
// weighted area of every pixel: a piece contributes its full height to every pixel right of it. Two phases,
// kept apart: deposit (all edges) and resolve (the running sum and the fill rule, non-zero min(|a|, 1),
// even-odd |a| folded mod 2), which also clears the cells for the next call.
//
// Dense cells, sparse resolve. The cells are a dense array (no sorting, no cell lists: a deposit is two
// adds), and each row keeps a bitmask of the chunks of kChunkCells cells that deposits wrote. Resolve
// reads only those chunks; between them the running sum is constant and the pixels are a memset. Small
// glyphs cost what a dense resolve costs; a 256 px glyph, whose rows are mostly empty or inside a stem,
// costs in proportion to its edges rather than its area. The resolve's row loop is src/resolve_rows.hpp,
// with SSE2 steps here and AVX2 steps in src/raster_avx2.cpp, chosen at run time (resolve_path()).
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
// Overlaps. Accumulation integrates the winding number w over each pixel and applies the rule to the
// integral, so it is the exact area of the filled region only where w takes two values in the pixel that
// the rule tells apart as accumulation does: {c, c + 1} (even-odd), or {0, +-1} or values of one sign
// (non-zero). Two contours of the same direction overlapping inside a pixel ({0, 1, 2}) come out too
// dark, a +1 and a -1 region sharing one ({-1, 0, 1}) too light, as in FreeType and every accumulation
// rasterizer. The filled region is found exactly in three steps:
//   1. classify_overlap (overlap.hpp) proves, once per outline, that w is 0 or one sign's 1 everywhere
//      (no two edges meet, and the contours nest with alternating directions): then this is the fast path
//      above, untouched. Static fonts are nearly all there (DejaVu Sans: 82-102 of 6190 glyphs are not).
//   2. Otherwise every edge is accumulated and resolved as on the fast path, and each cell is tagged with the
//      contour its pieces belong to (or the chain, a maximal run of edges going one way in y, when a contour
//      crosses itself; horizontal edges tag too: they bound regions without adding height). A cell whose
//      pieces all carry one tag is exact: the other contours are constant across it, and one simple contour
//      (or one y-monotone chain) splits it into two winding values c and c + s, for which the rule applied
//      to the integral is the integral of the rule (accumulation integrates w exactly in every cell). A cell
//      that a second tag reaches is listed, once, as shared.
//   3. Each shared cell's pixel is then written again with its exact area (exact_cell_area), from the pieces
//      of its row: the winding on the cell's left side w_left(y) changes only where a piece crosses that
//      side, so the pieces wholly left of the cell enter only as steps of w_left summed by height (where
//      two of them join, the steps cancel); the pieces reaching into the cell are cut at its sides, and the
//      cell is swept in slabs between their ends and crossings, the parts ordered by x in each slab and
//      the winding counted from w_left across them: exact trapezoids. The cells right of a shared cell are
//      untouched, since the running sum is the exact integral of w whatever the rule makes of it.
//      A row's shared cells are done left to right, moving each piece into the steps once it is left of
//      the cell, so a row costs about its pieces plus the pieces touching each shared cell.
// Tested against Clipper's boolean union (tests/test_raster.cpp: random sets of crossing, coincident,
// nested, sliver and self-intersecting polygons, both rules, partly off the canvas; tests/test_overlap.cpp:
// exact values, every overlapping glyph of Inter at three weights and five sizes, and the differential test
// of shared cells only against every cell of the box computed by exact_cell_area), within one level.
// Known limits. Floats accumulate the deltas: the error stays far below half a level of 255 for any
// glyph-sized row. A fill whose shared cells would take more than kExactBudget work (hostile outlines:
// thousands of edges through one row) keeps the accumulated level in the rest of them. The classification tests the polygon being filled, so an outline whose curves pass
// within the flattening's deviation of each other without meeting may be classified by polygons that do.
#include "glyphscan/raster.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "glyphscan/error.hpp"
#include "glyphscan/overlap.hpp"
#include "resolve_rows.hpp"

// The deposit's steps are inlined into its loops whatever the compiler's budget says: called from the
// exact path too, GCC 12 stopped inlining them into the fast path's vertex loop (+4-10% there).
#if defined(__GNUC__)
#define GLYPHSCAN_HOT_INLINE inline __attribute__((always_inline))
#else
#define GLYPHSCAN_HOT_INLINE inline
#endif

namespace glyphscan {

// Regions at least this many cells wide keep the touched-chunk masks and resolve sparsely; narrower
// ones resolve every cell, which is cheaper than the bookkeeping (measured: 96 beat 64 at 64 and 128 px
// on both bundled fonts, and 128 lost at 256 px).
constexpr int kSparseMinStride = 96;

namespace {

// min and max of two finite doubles as one minsd or maxsd each: std::min and std::max compile to a
// compare and branch here.
#if defined(__SSE2__)
inline double ordered_min(double a, double b) { return _mm_cvtsd_f64(_mm_min_sd(_mm_set_sd(a), _mm_set_sd(b))); }
inline double ordered_max(double a, double b) { return _mm_cvtsd_f64(_mm_max_sd(_mm_set_sd(a), _mm_set_sd(b))); }
#else
inline double ordered_min(double a, double b) { return std::min(a, b); }
inline double ordered_max(double a, double b) { return std::max(a, b); }
#endif

}  // namespace

namespace {

// y0 < y1, both within the band [0, h]: splits the edge where it crosses x = 0 or x = w and drops or
// clamps the outside parts as the essay above says, handing each part to rows(x0, y0, x1, y1, dir). With
// KeepRight the parts right of the region are moved onto x = w instead of dropped (they touch only the
// spare column), so that every chain of the exact path stays whole.
template <bool KeepRight = false, class Rows>
void clip_columns(double x0, double y0, double x1, double y1, double dir, double w, Rows& rows) {
  if (x0 >= w && x1 >= w) {
    if (KeepRight) rows(w, y0, w, y1, dir);
    return;
  }
  if (x0 <= 0 && x1 <= 0) {
    rows(0.0, y0, 0.0, y1, dir);
    return;
  }
  auto split_at = [&](double xc) {
    const double yc = std::clamp(y0 + std::clamp((xc - x0) / (x1 - x0), 0.0, 1.0) * (y1 - y0), y0, y1);
    clip_columns<KeepRight>(x0, y0, xc, yc, dir, w, rows);
    clip_columns<KeepRight>(xc, yc, x1, y1, dir, w, rows);
  };
  if ((x0 < 0) != (x1 < 0)) return split_at(0);
  if ((x0 > w) != (x1 > w)) return split_at(w);
  rows(x0, y0, x1, y1, dir);
}

// An edge of the band's frame, clipped to the band (rows [0, h), columns [0, w)): each part that can
// change a pixel goes to rows(x0, y0, x1, y1, dir) with y0 < y1 and dir = +1 for an edge going down.
template <bool KeepRight = false, class Rows>
void clip_edge(double x0, double y0, double x1, double y1, double w, double h, Rows&& rows) {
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
  clip_columns<KeepRight>(x0, y0, x1, y1, dir, w, rows);
}

}  // namespace

// 0 <= x <= width, 0 <= y0 < y1 <= rows: cut at row boundaries. Inline, since most edges of a finely
// flattened outline stay within one row.
template <unsigned Mode>
inline void Rasterizer::deposit_rows(double x0, double y0, double x1, double y1, double dir) {
  const int first = static_cast<int>(y0);
  // The row holding the end; when y1 is a row boundary the row below gets a piece of height zero, which
  // for the band's last row is the spare row below it (no test for it here).
  const int last = static_cast<int>(y1);
  if (first == last) {
    if constexpr (Mode & kTagged) record_piece(first, x0, y0, x1, y1, dir);
    deposit_row<Mode>(first, x0, x1, (y1 - y0) * dir);
  } else
    deposit_across<Mode>(first, last, x0, y0, x1, y1, dir);
}

// An edge from row `first` to row `last` (first < last). The slope is finite: an edge that crosses a row
// boundary k >= 1 has y1 - y0 of at least one ulp of k.
template <unsigned Mode>
GLYPHSCAN_HOT_INLINE void Rasterizer::deposit_across(int first, int last, double x0, double y0, double x1, double y1, double dir) {
  if (x0 == x1) {  // stems: one column, the same two deltas on every whole row
    deposit_column<Mode>(first, last, x0, y0, y1, dir);
    return;
  }
  const double dxdy = (x1 - x0) / (y1 - y0), lo = std::min(x0, x1), hi = std::max(x0, x1);
  // The first row, from y0 down to its lower boundary.
  double xa = x0, xb = std::clamp(x0 + (first + 1 - y0) * dxdy, lo, hi);
  if constexpr (Mode & kTagged) record_piece(first, xa, y0, xb, first + 1, dir);
  deposit_row<Mode>(first, xa, xb, (first + 1 - y0) * dir);
  // Whole rows: each of height dir, with x stepping by dxdy (clamped, so that rounding cannot carry it
  // off the edge's span) and the row's cells and mask by one stride: the long edges of large glyphs.
  float* cell = cells_.data() + static_cast<std::size_t>(first + 1) * stride_;
  std::uint64_t* mask = touched_.data() + static_cast<std::size_t>(first + 1) * words_;
  for (int row = first + 1; row < last; ++row) {
    xa = xb;
    xb = std::clamp(xa + dxdy, lo, hi);
    if constexpr (Mode & kTagged) record_piece(row, xa, row, xb, row + 1, dir);
    deposit_piece<Mode>(cell, mask, xa, xb, dir);
    cell += stride_;
    mask += words_;
  }
  if constexpr (Mode & kTagged) record_piece(last, xb, last, x1, y1, dir);
  deposit_row<Mode>(last, xb, x1, (y1 - last) * dir);
}

// A vertical edge at x from y0 in row `first` to y1 in row `last` (first < last).
template <unsigned Mode>
void Rasterizer::deposit_column(int first, int last, double x, double y0, double y1, double dir) {
  const int c = static_cast<int>(x);
  const double f = x - c;
  float* cell = cells_.data() + static_cast<std::size_t>(first) * stride_ + c;
  std::uint64_t* mask = touched_.data() + static_cast<std::size_t>(first) * words_;
  auto add = [&](double dy) {
    if constexpr (Mode & kSparse) mark_touched(mask, static_cast<unsigned>(c), static_cast<unsigned>(c) + 1);
    if constexpr (Mode & kTagged) tag_cell(cell);
    cell[0] += static_cast<float>(dy * (1 - f));
    cell[1] += static_cast<float>(dy * f);
    cell += stride_;
    mask += words_;
  };
  if constexpr (Mode & kTagged) record_piece(first, x, y0, x, first + 1, dir);
  add((first + 1 - y0) * dir);
  const float left = static_cast<float>(dir * (1 - f)), right = static_cast<float>(dir * f);
  for (int row = first + 1; row < last; ++row) {
    if constexpr (Mode & kSparse) mark_touched(mask, static_cast<unsigned>(c), static_cast<unsigned>(c) + 1);
    if constexpr (Mode & kTagged) {
      tag_cell(cell);
      record_piece(row, x, row, x, row + 1, dir);
    }
    cell[0] += left;
    cell[1] += right;
    cell += stride_;
    mask += words_;
  }
  if constexpr (Mode & kTagged) record_piece(last, x, last, x, y1, dir);
  add((y1 - last) * dir);
}

// Marks the chunks of cells first .. last of a row (its mask words) as written. Most pieces stay in one
// chunk: one OR.
inline void Rasterizer::mark_touched(std::uint64_t* mask, unsigned first, unsigned last) {
  unsigned k = first / kChunkCells;
  const unsigned k1 = last / kChunkCells;
  mask[k / 64] |= std::uint64_t{1} << (k % 64);
  while (k < k1) {
    ++k;
    mask[k / 64] |= std::uint64_t{1} << (k % 64);
  }
}

// Tags a cell (given by its place in cells_) as holding a piece of the current chain or contour; when a
// piece of another one of this fill is there already, the cell is shared: it is listed once, for
// exact_cell_area, and keeps kSharedTag until then. Only the exact path's first pass.
GLYPHSCAN_HOT_INLINE void Rasterizer::tag_cell(const float* cell) {
  const std::size_t i = static_cast<std::size_t>(cell - cells_.data());
  std::uint32_t& t = tags_[i];
  if (t == tag_) return;
  if (t < tag_base_) {
    t = tag_;
  } else if (t != kSharedTag) {
    t = kSharedTag;
    shared_cells_.push_back(static_cast<std::uint32_t>(i));
  }
}

// Keeps a piece of the exact path's first pass (ya <= yb within `row`, x at each end) for the shared
// cells, linked to the one kept before it in its row; past kMaxSweepPieces they are gathered again from the
// edges instead.
GLYPHSCAN_HOT_INLINE void Rasterizer::record_piece(int row, double xa, double ya, double xb, double yb, double dir) {
  if (ya == yb) return;  // no height: it changes no winding
  if (pieces_.size() < kMaxSweepPieces) {
    std::uint32_t& last = row_last_[static_cast<std::size_t>(row)];
    pieces_.push_back(RowPiece{xa, ya, xb, yb, static_cast<int>(dir), last});
    last = static_cast<std::uint32_t>(pieces_.size() - 1);
  } else
    pieces_overflow_ = true;
}

// A piece within the cell of `column` of a row (given by its cells and mask words): most pieces of a
// small glyph.
template <unsigned Mode>
GLYPHSCAN_HOT_INLINE void Rasterizer::deposit_cell(float* cell, std::uint64_t* mask, int column, double xa, double xb, double dy) {
  if constexpr (Mode & kSparse) mark_touched(mask, static_cast<unsigned>(column), static_cast<unsigned>(column) + 1);
  if constexpr (Mode & kTagged) tag_cell(cell + column);
  const double right = dy * ((xa + xb) * 0.5 - column);  // dy times the mean offset within the cell
  cell[column] += static_cast<float>(dy - right);
  cell[column + 1] += static_cast<float>(right);
}

// One straight piece inside a row, from x = xa to x = xb, with signed height dy.
template <unsigned Mode>
GLYPHSCAN_HOT_INLINE void Rasterizer::deposit_row(int row, double xa, double xb, double dy) {
  deposit_piece<Mode>(cells_.data() + static_cast<std::size_t>(row) * stride_, touched_.data() + static_cast<std::size_t>(row) * words_,
                        xa, xb, dy);
}

// The same, given the row's cells and mask words: cut at column boundaries.
template <unsigned Mode>
GLYPHSCAN_HOT_INLINE void Rasterizer::deposit_piece(float* cell, std::uint64_t* mask, double xa, double xb, double dy) {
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
  if constexpr (Mode & kTagged)
    for (int c = c0; c <= c1; ++c) tag_cell(cell + c);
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

namespace {

inline std::uint8_t level_of(float sum, FillRule rule) {
  float a = std::fabs(sum);
  if (rule == FillRule::NonZero) {
    a = std::min(a, 1.0f);
  } else {
    a -= 2.0f * std::floor(a * 0.5f);
    a = std::min(a, 2.0f - a);
  }
  return static_cast<std::uint8_t>(a * 255.0f + 0.5f);
}

#if defined(__SSE2__)
inline void fill_level(std::uint8_t* out, int n, std::uint8_t level) { fill_vector(out, n, _mm_set1_epi8(static_cast<char>(level))); }

// The fill rule and the conversion to levels of four running totals, the same operations as level_of.
inline __m128i levels_of(__m128 v, FillRule rule) {
  const __m128 sign = _mm_set1_ps(-0.0f), one = _mm_set1_ps(1.0f), two = _mm_set1_ps(2.0f), half = _mm_set1_ps(0.5f),
               scale = _mm_set1_ps(255.0f);
  __m128 a = _mm_andnot_ps(sign, v);
  if (rule == FillRule::NonZero) {
    a = _mm_min_ps(a, one);
  } else {  // a - 2 floor(a / 2), then fold above 1 (truncation is floor for a >= 0)
    a = _mm_sub_ps(a, _mm_mul_ps(two, _mm_cvtepi32_ps(_mm_cvttps_epi32(_mm_mul_ps(a, half)))));
    a = _mm_min_ps(a, _mm_sub_ps(two, a));
  }
  return _mm_cvttps_epi32(_mm_add_ps(_mm_mul_ps(a, scale), half));
}

// Four cells' in-register prefix sum: two shifted adds.
inline __m128 prefix4(__m128 v) {
  v = _mm_add_ps(v, _mm_castsi128_ps(_mm_slli_si128(_mm_castps_si128(v), 4)));
  return _mm_add_ps(v, _mm_castsi128_ps(_mm_slli_si128(_mm_castps_si128(v), 8)));
}

// The resolve's steps (src/resolve_rows.hpp). The running total is in all four lanes of a register, so
// that neither the eight-cell steps nor the gaps between touched chunks move it to and from a scalar. A
// gap's pixels take the level of the running total: 16 copies of it by two packs, rather than a scalar
// level and a byte broadcast (which was an eighth of the resolve at 256 px).
struct Sse2Lanes {
  using Running = __m128;
  static Running running_from(float sum) { return _mm_set1_ps(sum); }
  static float running_value(Running s) { return _mm_cvtss_f32(s); }
  // Eight cells to eight levels. Both halves' prefix sums, and the low half's total carried into the high
  // half, are independent of the row's running total (in all four lanes): only one add and one broadcast
  // per eight cells wait for the cells before them, half the chain of two four-cell steps. Leaves the
  // cells zero and the running total in all lanes for the next eight.
  static void resolve8(float* cells, Running& running, FillRule rule, std::uint8_t* out) {
    const __m128 lo = prefix4(_mm_loadu_ps(cells)), hi4 = prefix4(_mm_loadu_ps(cells + 4));
    const __m128 hi = _mm_add_ps(hi4, _mm_shuffle_ps(lo, lo, _MM_SHUFFLE(3, 3, 3, 3)));
    const __m128 lo_sum = _mm_add_ps(lo, running), hi_sum = _mm_add_ps(hi, running);
    running = _mm_shuffle_ps(hi_sum, hi_sum, _MM_SHUFFLE(3, 3, 3, 3));
    _mm_storeu_ps(cells, _mm_setzero_ps());
    _mm_storeu_ps(cells + 4, _mm_setzero_ps());
    const __m128i q = _mm_packs_epi32(levels_of(lo_sum, rule), levels_of(hi_sum, rule));
    _mm_storel_epi64(reinterpret_cast<__m128i*>(out), _mm_packus_epi16(q, q));
  }
  static void fill(std::uint8_t* out, int n, Running s, FillRule rule) {
    const __m128i level = levels_of(s, rule), q = _mm_packs_epi32(level, level);
    fill_vector(out, n, _mm_packus_epi16(q, q));
  }
};
using BaselineLanes = Sse2Lanes;
#else
inline void fill_level(std::uint8_t* out, int n, std::uint8_t level) { std::memset(out, level, static_cast<std::size_t>(n)); }

struct ScalarLanes {
  using Running = float;
  static Running running_from(float sum) { return sum; }
  static float running_value(Running s) { return s; }
  static void resolve8(float* cells, Running& running, FillRule rule, std::uint8_t* out) { resolve_cells_scalar(cells, 8, running, rule, out); }
  static void fill(std::uint8_t* out, int n, Running s, FillRule rule) { fill_level(out, n, level_of(s, rule)); }
};
using BaselineLanes = ScalarLanes;
#endif

}  // namespace

std::uint8_t coverage_level(float sum, FillRule rule) { return level_of(sum, rule); }

void resolve_cells_scalar(float* cells, int n, float& sum, FillRule rule, std::uint8_t* out) {
  for (int x = 0; x < n; ++x) {
    sum += cells[x];
    cells[x] = 0;
    out[x] = level_of(sum, rule);
  }
}

void resolve_cells(float* cells, int n, float& sum, FillRule rule, std::uint8_t* out) {
  resolve_cells_with<BaselineLanes>(cells, n, sum, rule, out);
}

ResolvePath widest_resolve_path() {
#if defined(GLYPHSCAN_HAVE_AVX2)
  static const ResolvePath widest = [] {
    __builtin_cpu_init();  // the CPU's features, also when first asked from a static initialiser
    return __builtin_cpu_supports("avx2") ? ResolvePath::Avx2 : ResolvePath::Baseline;
  }();
  return widest;
#else
  return ResolvePath::Baseline;
#endif
}

#if !defined(GLYPHSCAN_HAVE_AVX2)
void resolve_cells_avx2(float*, int, float&, FillRule, std::uint8_t*) { throw Error("resolve_cells_avx2: this build has no AVX2 path"); }
#endif

namespace {
std::atomic<ResolvePath> requested_path{ResolvePath::Avx2};  // the widest, unless asked for less
}  // namespace

ResolvePath resolve_path() { return std::min(requested_path.load(std::memory_order_relaxed), widest_resolve_path()); }
void set_resolve_path(ResolvePath path) { requested_path.store(path, std::memory_order_relaxed); }

void Rasterizer::resolve(FillRule rule, GrayImage& canvas, int x0, int y0) {
  const ResolveGrid grid{cells_.data(), touched_.data(), width_, stride_, words_, rows_, sparse_};
#if defined(GLYPHSCAN_HAVE_AVX2)
  if (resolve_path() == ResolvePath::Avx2) return resolve_rows_avx2(grid, rule, canvas, x0, y0);
#endif
  resolve_rows<BaselineLanes>(grid, rule, canvas, x0, y0);
}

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

// Every edge of every polygon, moved by (-x0, -y0) into the band. Without Clip the edges must lie inside
// it (the common case: a glyph inside its canvas); with Clip they are clipped as the essay says. Tagged,
// each chain (Overlap::Present) or each contour (Overlap::BetweenContours, whose contours are simple) tags
// the cells its pieces pass through, horizontal edges included: they add no height, but they bound regions.
template <unsigned Mode, bool Clip>
void Rasterizer::deposit_polygons(const Polygons& polygons, int x0, int y0, Overlap overlap) {
  const double dx = x0, dy = y0;
  [[maybe_unused]] int sense = 0;  // of the current chain, when tagging chains
  for (std::size_t i = 0; i < polygons.count(); ++i) {
    const std::span<const Vec2> poly = polygons.polygon(i);
    if (poly.size() < 2) continue;  // encloses nothing (flatten makes none; a caller's Polygons might)
    Vec2 prev{poly.back().x - dx, poly.back().y - dy};
    if constexpr (Mode & kTagged) {
      ++tag_;
      sense = 0;
    }
    // Tagging: a new chain where the edge turns in y; a horizontal edge tags the cells along it.
    [[maybe_unused]] auto tag_edge = [&](Vec2 a, Vec2 b) {
      if (const int v = (b.y > a.y) - (b.y < a.y); v != 0 && v != sense) {
        if (sense != 0 && overlap == Overlap::Present) ++tag_;
        sense = v;
      }
      if (a.y == b.y && a.y > 0 && a.y < rows_ && a.y != std::floor(a.y)) {
        const double lo = std::clamp(std::min(a.x, b.x), 0.0, static_cast<double>(width_)),
                     hi = std::clamp(std::max(a.x, b.x), 0.0, static_cast<double>(width_));
        float* row = cells_.data() + static_cast<std::size_t>(a.y) * stride_;
        for (int c = static_cast<int>(lo); c <= static_cast<int>(hi); ++c) tag_cell(row + c);
      }
    };
    if constexpr (Clip) {
      auto rows = [this](double xa, double ya, double xb, double yb, double dir) { deposit_rows<Mode>(xa, ya, xb, yb, dir); };
      for (Vec2 p : poly) {
        p = {p.x - dx, p.y - dy};
        if constexpr (Mode & kTagged) tag_edge(prev, p);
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
        if constexpr (Mode & kTagged) tag_edge(prev, p);
        const int row = static_cast<int>(p.y), column = static_cast<int>(p.x);
        // An edge within one row needs neither ordering nor a direction: its signed height says both.
        if (row == prev_row) {
          if constexpr (Mode & kTagged) {
            if (prev.y < p.y) record_piece(row, prev.x, prev.y, p.x, p.y, 1);
            if (prev.y > p.y) record_piece(row, p.x, p.y, prev.x, prev.y, -1);
          }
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

// ---- Overlaps: the exact path -----------------------------------------------------------------------

template <class Visit>
void Rasterizer::for_each_row_piece(const Polygons& polygons, int x0, int y0, Visit&& visit) {
  const double dx = x0, dy = y0;
  for (std::size_t i = 0; i < polygons.count(); ++i) {
    const std::span<const Vec2> poly = polygons.polygon(i);
    if (poly.size() < 2) continue;
    Vec2 prev{poly.back().x - dx, poly.back().y - dy};
    for (Vec2 p : poly) {
      p = {p.x - dx, p.y - dy};
      const Vec2 a = prev;
      prev = p;
      if (a.y == p.y || !touches_shared_row(a.y, p.y)) continue;
      clip_edge<true>(a.x, a.y, p.x, p.y, width_, rows_, [&](double xa, double ya, double xb, double yb, double dir) {
        // Cut at row boundaries; x by interpolation, clamped to the part's span.
        const double lo = std::min(xa, xb), hi = std::max(xa, xb), per_y = (xb - xa) / (yb - ya);
        auto x_at = [&](double y) { return std::clamp(xa + (y - ya) * per_y, lo, hi); };
        const int last = std::min(static_cast<int>(yb), rows_ - 1);
        for (int row = static_cast<int>(ya); row <= last; ++row) {
          const double top = std::max(ya, static_cast<double>(row)), bottom = std::min(yb, row + 1.0);
          if (bottom > top && shared_rows_[row]) visit(row, RowPiece{x_at(top), top, x_at(bottom), bottom, static_cast<int>(dir), kNoPiece});
        }
      });
    }
  }
}

// Whether an edge from height ya to yb (band rows) reaches a row with a shared cell.
bool Rasterizer::touches_shared_row(double ya, double yb) const {
  const double top = std::min(ya, yb), bottom = std::max(ya, yb);
  if (bottom <= 0 || top >= rows_) return false;
  const int first = top <= 0 ? 0 : static_cast<int>(top), last = bottom >= rows_ ? rows_ - 1 : static_cast<int>(bottom);
  return shared_before_[static_cast<std::size_t>(last) + 1] > shared_before_[static_cast<std::size_t>(first)];
}

namespace {

inline bool inside(int winding, FillRule rule) { return rule == FillRule::NonZero ? winding != 0 : (winding & 1) != 0; }

// Insertion sort for the few parts of a cell; std::sort past kSmallSort.
constexpr std::ptrdiff_t kSmallSort = 24;
template <class It, class Less>
void sort_small(It first, It last, Less less) {
  if (last - first > kSmallSort) return std::sort(first, last, less);
  for (It i = first; i != last; ++i)
    for (It j = i; j != first && less(*j, *(j - 1)); --j) std::iter_swap(j, j - 1);
}

}  // namespace

// The exact area inside the rule in the square of `column` of a row. `touching` are the row pieces that
// reach into the square (the others are left or right of it), `left_of_cell` the steps of the winding on its
// left side, w_left, from the pieces left of it, in height order. Each touching piece is cut where it crosses
// the square's sides x = column and x = column + 1 (the cut's x is the side's): a part left of the square is
// a step of w_left over its heights, a part right of it changes nothing inside, and the parts inside are
// kept. The square is then cut into slabs at every part's ends and steps and at every crossing of two
// parts, so that in each slab the parts inside are straight and keep one x order: walking them from w_left,
// the area right of each part where the rule's inside begins is added, where it ends taken away (a
// trapezoid: height times the distance from its x at mid-height to the right side), and a slab whose w_left
// is inside starts with its whole width. The steps of `left_of_cell` are merged into the slabs as they
// come, not sorted again with the square's own.
double Rasterizer::exact_cell_area(std::span<const RowPiece> touching, std::span<const Step> left_of_cell, int column, FillRule rule) {
  const double left = column, right = column + 1.0;
  cell_parts_.clear();
  cell_steps_.clear();
  slab_ys_.clear();
  // A stretch of a piece from (xt, top) to (xb, bottom) that no side of the square crosses.
  auto keep = [&](double xt, double top, double xb, double bottom, int dir) {
    if (!(bottom > top)) return;
    const double mid = (xt + xb) * 0.5;
    if (mid >= right) return;
    if (slab_ys_.empty() || slab_ys_.back() != top) slab_ys_.push_back(top);  // (the cut a piece's stretches share)
    slab_ys_.push_back(bottom);
    if (mid <= left) {
      cell_steps_.push_back({top, dir});
      cell_steps_.push_back({bottom, -dir});
    } else {
      cell_parts_.push_back(Part::between(std::clamp(xt, left, right), top, std::clamp(xb, left, right), bottom, dir));
    }
  };
  for (const RowPiece& p : touching) {
    const double lo = ordered_min(p.xa, p.xb), hi = ordered_max(p.xa, p.xb);
    if (lo >= left && hi <= right) {
      keep(p.xa, p.ya, p.xb, p.yb, p.dir);
      continue;
    }
    // It crosses a side (so xa != xb): the points where it does, in y order (the order in which a piece
    // going right meets the left side first).
    auto y_at = [&](double x) { return std::clamp(p.ya + (x - p.xa) / (p.xb - p.xa) * (p.yb - p.ya), p.ya, p.yb); };
    const double first_side = p.xa < p.xb ? left : right, second_side = p.xa < p.xb ? right : left;
    double xs[4] = {p.xa}, ys[4] = {p.ya};
    int n = 1;
    for (double side : {first_side, second_side})
      if (lo < side && side < hi) {
        xs[n] = side;
        ys[n] = std::max(y_at(side), ys[n - 1]);  // rounding cannot put the second cut above the first
        ++n;
      }
    xs[n] = p.xb;
    ys[n++] = p.yb;
    for (int k = 0; k + 1 < n; ++k) keep(xs[k], ys[k], xs[k + 1], ys[k + 1], p.dir);
  }
  // Crossings of two parts inside the square: with the parts by top, only pairs that share heights.
  sort_small(cell_parts_.begin(), cell_parts_.end(), [](const Part& a, const Part& b) { return a.ya < b.ya; });
  for (std::size_t i = 0; i < cell_parts_.size(); ++i)
    for (std::size_t j = i + 1; j < cell_parts_.size() && cell_parts_[j].ya < cell_parts_[i].yb; ++j) {
      const Part &a = cell_parts_[i], &b = cell_parts_[j];
      const double top = b.ya, bottom = std::min(a.yb, b.yb);
      const double d0 = a.x_at(top) - b.xa, d1 = a.x_at(bottom) - b.x_at(bottom);
      if ((d0 < 0 && d1 > 0) || (d0 > 0 && d1 < 0)) slab_ys_.push_back(top + (bottom - top) * (d0 / (d0 - d1)));
    }
  sort_small(slab_ys_.begin(), slab_ys_.end(), std::less<double>());
  sort_small(cell_steps_.begin(), cell_steps_.end(), [](const Step& a, const Step& b) { return a.y < b.y; });
  // The slabs top to bottom, their heights those of the square and of the left side's steps merged; the
  // parts spanning each (cell_active_) kept as the heights pass.
  constexpr double kEnd = std::numeric_limits<double>::infinity();
  const std::size_t n_slab = slab_ys_.size(), n_left = left_of_cell.size(), n_own = cell_steps_.size(), n_parts = cell_parts_.size();
  std::size_t k = 0, a = 0, s = 0, next_part = 0;
  auto next_height = [&] { return std::min(k < n_slab ? slab_ys_[k] : kEnd, a < n_left ? left_of_cell[a].y : kEnd); };
  double area = 0, y0 = next_height();
  int w_left = 0;
  // The parts spanning the slab are cell_active_[0, active), and cell_order_[0, active) their crossings.
  cell_active_.resize(n_parts);
  cell_order_.resize(n_parts);
  std::size_t active = 0;
  while (y0 < kEnd) {
    for (; a < n_left && left_of_cell[a].y <= y0; ++a) w_left += left_of_cell[a].delta;
    for (; s < n_own && cell_steps_[s].y <= y0; ++s) w_left += cell_steps_[s].delta;
    while (k < n_slab && slab_ys_[k] <= y0) ++k;
    const double y1 = next_height();
    if (y1 == kEnd) break;
    const double h = y1 - y0, y_mid = (y0 + y1) * 0.5;
    std::size_t kept = 0;
    for (std::size_t j = 0; j < active; ++j)
      if (cell_parts_[cell_active_[j]].yb > y0) cell_active_[kept++] = cell_active_[j];
    active = kept;
    for (; next_part < n_parts && cell_parts_[next_part].ya <= y0; ++next_part) cell_active_[active++] = static_cast<std::uint32_t>(next_part);
    if (inside(w_left, rule)) area += h;
    if (active > 0) {
      for (std::size_t j = 0; j < active; ++j) {  // no two cross inside the slab: x at mid-height orders them
        const Part& p = cell_parts_[cell_active_[j]];
        cell_order_[j] = {p.x_at(y_mid), p.dir};
      }
      const auto order = cell_order_.begin(), order_end = order + static_cast<std::ptrdiff_t>(active);
      sort_small(order, order_end, [](const Crossing& c, const Crossing& d) { return c.mean_x < d.mean_x; });
      int w = w_left;
      for (auto c = order; c != order_end; ++c) {
        const bool was = inside(w, rule);
        w += c->dir;
        if (inside(w, rule) != was) area += (was ? -h : h) * (right - c->mean_x);
      }
    }
    y0 = y1;
  }
  return std::clamp(area, 0.0, 1.0);
}

// The shared cells `cells` of one row (places in cells_, in column order), written with their exact areas
// from the row's pieces, which row_order_ holds (their places in `pieces`). Left to right: the pieces by
// their right end, each moved into left_steps_ once the cells reached are right of it. Its steps there are
// summed by height, so that where two pieces left of the cell join (at a vertex inside the row) they cancel
// and the list stays short: it holds the ends joining pieces not yet left of the cell.
void Rasterizer::write_shared_row(int row, std::span<const RowPiece> pieces, std::span<const std::uint32_t> cells, FillRule rule,
                                  GrayImage& canvas, int x0, int y0) {
  const std::size_t n = row_order_.size();
  auto hi = [&](std::uint32_t i) { return std::max(pieces[i].xa, pieces[i].xb); };
  sort_small(row_order_.begin(), row_order_.end(), [&](std::uint32_t a, std::uint32_t b) { return hi(a) < hi(b); });
  left_steps_.clear();
  auto add_step = [&](double y, int delta) {
    auto at = std::lower_bound(left_steps_.begin(), left_steps_.end(), y, [](const Step& s, double v) { return s.y < v; });
    if (at != left_steps_.end() && at->y == y) {
      if ((at->delta += delta) == 0) left_steps_.erase(at);
    } else {
      left_steps_.insert(at, Step{y, delta});
    }
  };
  std::size_t k = 0;  // pieces left of the current cell: row_order_[0, k)
  for (std::uint32_t i : cells) {
    const int column = static_cast<int>(i % stride_);
    for (; k < n && hi(row_order_[k]) <= column; ++k) {
      const RowPiece& p = pieces[row_order_[k]];
      exact_budget_ -= static_cast<double>(left_steps_.size()) + 1;
      add_step(p.ya, p.dir);
      add_step(p.yb, -p.dir);
    }
    cell_pieces_.clear();
    for (std::size_t j = k; j < n; ++j)
      if (const RowPiece& p = pieces[row_order_[j]]; std::min(p.xa, p.xb) < column + 1.0) cell_pieces_.push_back(p);
    // exact_cell_area's work: at most 3 parts per touching piece, each slab visiting them all.
    const double t = static_cast<double>(cell_pieces_.size()), l = static_cast<double>(left_steps_.size());
    const double cost = static_cast<double>(n - k) + (l + 3 * t) * (3 * t + 1) + 9 * t * t;
    if (cost > exact_budget_) return;  // past the budget (hostile outlines only): overlaps counted twice
    exact_budget_ -= cost;
    const double area = exact_cell_area(cell_pieces_, left_steps_, column, rule);
    canvas.row(y0 + row)[x0 + column] = level_of(static_cast<float>(area), FillRule::NonZero);
  }
}

// The exact path for a band: every edge accumulated and resolved as on the fast path, tagging the cells;
// then each cell where two tags met is written again with its exact area (exact_cell_area). Every other
// cell is exact as it is (the essay's proof).
template <unsigned Mode>
void Rasterizer::fill_band_exact(const Polygons& polygons, FillRule rule, GrayImage& canvas, int x0, int y0, bool clip, Overlap overlap) {
  if (tags_.size() < cells_.size()) tags_.resize(cells_.size(), 0);
  if (tag_base_ > kSharedTag - polygons.points.size() - polygons.count() - 2) {
    std::fill(tags_.begin(), tags_.end(), 0);  // the tags would wrap around: forget them all
    tag_base_ = 1;
  }
  tag_ = tag_base_;
  shared_cells_.clear();
  pieces_.clear();
  pieces_overflow_ = false;
  row_last_.assign(static_cast<std::size_t>(rows_) + 1, kNoPiece);
  if (clip)
    deposit_polygons<Mode | kTagged, true>(polygons, x0, y0, overlap);
  else
    deposit_polygons<Mode | kTagged, false>(polygons, x0, y0, overlap);
  tag_base_ = tag_ + 1;
  resolve(rule, canvas, x0, y0);
  if (every_cell_exact_) {  // the reference: every cell of the band, not only the shared ones
    for (std::uint32_t i : shared_cells_) tags_[i] = 0;
    shared_cells_.clear();
    for (int row = 0; row < rows_; ++row)
      for (int column = 0; column < width_; ++column) shared_cells_.push_back(static_cast<std::size_t>(row) * stride_ + column);
  }
  if (shared_cells_.empty()) return;

  // The shared cells in row order, cells of the spare row and columns dropped (no pixel shows them).
  std::sort(shared_cells_.begin(), shared_cells_.end());
  shared_rows_.assign(static_cast<std::size_t>(rows_), 0);
  std::size_t kept = 0;
  for (std::uint32_t i : shared_cells_) {
    tags_[i] = 0;
    const int row = static_cast<int>(i / stride_), column = static_cast<int>(i % stride_);
    if (row >= rows_ || column >= width_) continue;
    shared_rows_[row] = 1;
    shared_cells_[kept++] = i;
  }
  shared_cells_.resize(kept);
  std::size_t next = 0;  // the first shared cell not yet written
  // Writes the shared cells of the rows before `end`, with the pieces that row_of(row) puts in row_order_
  // (their places in `pieces`).
  auto write_rows = [&](int end, std::span<const RowPiece> pieces, auto&& row_of) {
    while (next < shared_cells_.size()) {
      const int row = static_cast<int>(shared_cells_[next] / stride_);
      if (row >= end) break;
      std::size_t last = next + 1;
      while (last < shared_cells_.size() && static_cast<int>(shared_cells_[last] / stride_) == row) ++last;
      row_order_.clear();
      row_of(row);
      write_shared_row(row, pieces, std::span<const std::uint32_t>(shared_cells_).subspan(next, last - next), rule, canvas, x0, y0);
      next = last;
    }
  };
  if (!pieces_overflow_) {  // the pieces the first pass kept, each row's linked from its last
    write_rows(rows_, pieces_, [&](int row) {
      for (std::uint32_t i = row_last_[static_cast<std::size_t>(row)]; i != kNoPiece; i = pieces_[i].previous) row_order_.push_back(i);
    });
    return;
  }
  // Too many pieces to keep: the shared rows' pieces are gathered again from the edges, a group of rows at
  // a time.
  row_starts_.assign(static_cast<std::size_t>(rows_) + 1, 0);
  shared_before_.assign(static_cast<std::size_t>(rows_) + 1, 0);
  for (int row = 0; row < rows_; ++row) shared_before_[row + 1] = shared_before_[row] + shared_rows_[row];
  for_each_row_piece(polygons, x0, y0, [&](int row, const RowPiece&) { ++row_starts_[static_cast<std::size_t>(row) + 1]; });
  for (int row = 0; row < rows_; ++row) row_starts_[row + 1] += row_starts_[row];
  for (int first = 0; first < rows_;) {
    int end = first + 1;  // rows [first, end) form the group
    while (end < rows_ && row_starts_[end + 1] - row_starts_[first] <= kMaxSweepPieces) ++end;
    const std::uint32_t base = row_starts_[first];
    row_pieces_.resize(row_starts_[end] - base);
    cursor_.assign(row_starts_.begin() + first, row_starts_.begin() + end);
    for_each_row_piece(polygons, x0, y0, [&](int row, const RowPiece& p) {
      if (row >= first && row < end) row_pieces_[cursor_[row - first]++ - base] = p;
    });
    write_rows(end, row_pieces_, [&](int row) {
      for (std::uint32_t i = row_starts_[row]; i < row_starts_[row + 1]; ++i) row_order_.push_back(i - base);
    });
    first = end;
  }
}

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

  width_ = rx1 - rx0;
  stride_ = (width_ + 2 + kChunkCells - 1) / kChunkCells * kChunkCells;
  words_ = (stride_ / kChunkCells + 63) / 64;
  sparse_ = stride_ >= kSparseMinStride;
  const std::size_t stride = static_cast<std::size_t>(stride_);
  const int band_rows = static_cast<int>(std::clamp<std::size_t>(kBandCells / stride, 1, ry1 - ry0));
  // One spare row below the band takes the zero-height pieces of edges that end on its lower boundary.
  const std::size_t rows_kept = static_cast<std::size_t>(band_rows) + 1;
  if (cells_.size() < rows_kept * stride) cells_.resize(rows_kept * stride, 0.0f);
  if (touched_.size() < rows_kept * words_) touched_.resize(rows_kept * words_, 0);

  if (overlap == Overlap::Unknown) overlap = classify(polygons);
  const bool exact = overlap != Overlap::None;
  exact_budget_ = kExactBudget;
  // The common case, a glyph inside its canvas and one band: no edge needs clipping.
  const bool unclipped = box.x0 >= 0 && box.y0 >= 0 && box.x1 <= canvas.width() && box.y1 <= canvas.height() && band_rows == ry1 - ry0;
  if (unclipped && !exact) {
    rows_ = band_rows;
    if (sparse_)
      deposit_polygons<kSparse, false>(polygons, rx0, ry0);
    else
      deposit_polygons<0, false>(polygons, rx0, ry0);
    resolve(rule, canvas, rx0, ry0);
    return {rx0, ry0, rx1, ry1};
  }

  for (int band_y = ry0; band_y < ry1; band_y += band_rows) {
    rows_ = std::min(band_rows, ry1 - band_y);
    if (exact) {  // deposits, resolves and writes the shared cells again
      if (sparse_)
        fill_band_exact<kSparse>(polygons, rule, canvas, rx0, band_y, !unclipped, overlap);
      else
        fill_band_exact<0>(polygons, rule, canvas, rx0, band_y, !unclipped, overlap);
      continue;
    }
    if (sparse_)
      deposit_polygons<kSparse, true>(polygons, rx0, band_y);
    else
      deposit_polygons<0, true>(polygons, rx0, band_y);
    resolve(rule, canvas, rx0, band_y);
  }
  return {rx0, ry0, rx1, ry1};
}

Overlap Renderer::render(const Outline& outline, const Flattening& how, GrayImage& canvas) {
  flatten(outline, how, polygons_);
  const Overlap overlap = outline.overlap == Overlap::Unknown ? rasterizer_.classify(polygons_) : outline.overlap;
  const PixelBox box = rasterizer_.fill(polygons_, outline.fill_rule, canvas, overlap);
  // Every other pixel is blank: written here once, so that the canvas needs no clearing beforehand.
  const int w = canvas.width(), h = canvas.height();
  if (box.empty()) {
    canvas.fill(0);
    return overlap;
  }
  if (box.y0 > 0) std::memset(canvas.row(0), 0, static_cast<std::size_t>(box.y0) * w);
  if (box.x0 > 0 || box.x1 < w)  // usually not: a glyph's canvas is its box
    for (int y = box.y0; y < box.y1; ++y) {
      fill_level(canvas.row(y), box.x0, 0);
      fill_level(canvas.row(y) + box.x1, w - box.x1, 0);
    }
  if (box.y1 < h) std::memset(canvas.row(box.y1), 0, static_cast<std::size_t>(h - box.y1) * w);
  return overlap;
}

}  // namespace glyphscan
