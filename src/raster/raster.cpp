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
// costs in proportion to its edges rather than its area. The resolve's row loop is src/raster/resolve_rows.hpp,
// with SSE2 steps here and AVX2 steps in src/raster/raster_avx2.cpp, chosen at run time (resolve_path()).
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
// rasterizer. The filled region is found exactly by sweeping, and the sweep needs no decision first:
//   1. An outline known not to overlap (Overlap::None: w is 0 or one sign's 1 everywhere, which
//      classify_overlap in overlap.hpp can prove) takes the accumulation above alone, untouched.
//      Rendering does not ask: deciding costs more than the sweep it would save, at every size on every
//      font measured (docs/performance.md, "Deciding or sweeping"), so every other fill sweeps.
//   2. The band is swept top to bottom (fill_band_exact), not by rows but by chains: maximal runs
//      of a contour's edges going one way in y, about 4 to 20 a glyph at any size. The sweep cuts the band
//      into slabs where a chain begins or ends and where two cross. In a slab no two chains cross, so they
//      keep one order by x, and walking them from the left with the winding (0 left of the band, whose
//      left edge holds what is left of it) tells which of them bound the filled region: +1 where it
//      begins, -1 where it ends; the others lie inside it or outside. Only the bounding parts are
//      deposited, with those directions: they enclose the filled region exactly, as a region of winding 0
//      or 1, which accumulation integrates exactly in every cell. A chain keeps its sign from slab to slab
//      as a run, deposited when the sign changes, so that a chain bounding the region from end to end (most
//      of a glyph's) is deposited once, through the same deposit_rows as the fast path; a chain inside the
//      region (the overlaps) is not deposited at all. Crossings are sought only between neighbours in the
//      order (the first crossing below a height is between two chains that are neighbours just above it),
//      by walking their edges together; each chain remembers how far it was found to keep its order with
//      its right neighbour, so that two chains side by side are walked once, not once per slab.
// Tested against Clipper's boolean union (tests/test_raster.cpp: random sets of crossing, coincident,
// nested, sliver and self-intersecting polygons, both rules, partly off the canvas; tests/test_overlap.cpp:
// exact values, every overlapping glyph of Inter at three weights and five sizes), within one level, and
// against accumulation, its twin, on random sets and glyphs where accumulation is exact.
// Known limits. Floats accumulate the deltas: the error stays far below half a level of 255 for any
// glyph-sized row. A fill whose sweep would take more than kExactBudget work (hostile outlines: thousands
// of edges crossing in a few rows) accumulates the rest of its band as it is, overlaps counted twice. The
// sweep fills the polygon, so curves that pass within the flattening's deviation of each other without
// meeting may be filled as polygons that do.
#include "glyphscan/raster/raster.hpp"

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

#include "glyphscan/raster/error.hpp"
#include "raster/resolve_rows.hpp"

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
// on both bundled fonts, and 128 lost at 256 px; again so with 16-cell chunks).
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
// clamps the outside parts as the essay above says, handing each part to rows(x0, y0, x1, y1, dir), in the
// order the edge runs (bottom first for dir = -1), so that the exact path's chains come end to end.
template <class Rows>
void clip_columns(double x0, double y0, double x1, double y1, double dir, double w, Rows& rows) {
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
  clip_columns(x0, y0, x1, y1, dir, w, rows);
}

}  // namespace

// 0 <= x <= width, 0 <= y0 < y1 <= rows: cut at row boundaries. Inline, since most edges of a finely
// flattened outline stay within one row.
template <unsigned Mode>
GLYPHSCAN_HOT_INLINE void Rasterizer::deposit_rows(double x0, double y0, double x1, double y1, double dir) {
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
GLYPHSCAN_HOT_INLINE void Rasterizer::deposit_across(int first, int last, double x0, double y0, double x1, double y1, double dir) {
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
void Rasterizer::deposit_column(int first, int last, double x, double y0, double y1, double dir) {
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
inline void Rasterizer::mark_touched(std::uint64_t* mask, unsigned first, unsigned last) {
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
GLYPHSCAN_HOT_INLINE void Rasterizer::deposit_cell(float* cell, std::uint64_t* mask, int column, double xa, double xb, double dy) {
  if constexpr (Mode & kSparse) mark_touched(mask, static_cast<unsigned>(column), static_cast<unsigned>(column) + 1);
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

// The resolve's steps (src/raster/resolve_rows.hpp). The running total is in all four lanes of a register, so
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
// it (the common case: a glyph inside its canvas); with Clip they are clipped as the essay says.
template <unsigned Mode, bool Clip>
void Rasterizer::deposit_polygons(const Polygons& polygons, int x0, int y0) {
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

// ---- Overlaps: the exact path -----------------------------------------------------------------------

namespace {

inline bool inside(int winding, FillRule rule) { return rule == FillRule::NonZero ? winding != 0 : (winding & 1) != 0; }

// Insertion sort for the few chains of a slab (nearly in order from the slab before); std::sort past
// kSmallSort.
constexpr std::ptrdiff_t kSmallSort = 24;
template <class It, class Less>
void sort_small(It first, It last, Less less) {
  if (last - first > kSmallSort) return std::sort(first, last, less);
  for (It i = first; i != last; ++i)
    for (It j = i; j != first && less(*j, *(j - 1)); --j) std::iter_swap(j, j - 1);
}

}  // namespace

// x of the edge at height y within it: by the share of its height, clamped with NaN going to 0, never by
// a slope (an edge a denormal high has an infinite one, and an infinite per_y: 0 * inf is NaN).
inline double Rasterizer::SweepEdge::x_at(double y) const {
  const double t = (y - ya) * per_y;
  return xa + (t > 0 ? (t < 1 ? t : 1.0) : 0.0) * (xb - xa);
}

// x of chain c at height y, from its edge `at` on (y is at or below that edge's top).
inline double Rasterizer::chain_x(const Chain& c, double y) const {
  std::uint32_t i = c.at;
  while (i + 1 < c.end && sweep_edges_[i].yb < y) ++i;
  return sweep_edges_[i].x_at(y);
}

// The band's edges, clipped as the fast path clips them (unless `clip` is false: the edges are inside the
// band), joined into chains: maximal runs of edges one after another in a contour going one way in y,
// each chain's edges top to bottom in sweep_edges_. A horizontal edge ends a chain: its x jumps there.
void Rasterizer::build_chains(const Polygons& polygons, int x0, int y0, bool clip) {
  sweep_edges_.clear();
  chains_.clear();
  const double dx = x0, dy = y0;
  auto finish = [&] {  // the chain being built: its edges top to bottom, its heights
    if (chains_.empty() || chains_.back().end != kOpenChain) return;
    Chain& c = chains_.back();
    c.end = static_cast<std::uint32_t>(sweep_edges_.size());
    if (c.dir < 0) std::reverse(sweep_edges_.begin() + c.first, sweep_edges_.end());
    c.ya = sweep_edges_[c.first].ya;
    c.yb = sweep_edges_[c.end - 1].yb;
    c.x_lo = c.x_hi = sweep_edges_[c.first].xa;
    for (std::uint32_t k = c.first; k < c.end; ++k) {
      c.x_lo = ordered_min(c.x_lo, sweep_edges_[k].xb);
      c.x_hi = ordered_max(c.x_hi, sweep_edges_[k].xb);
    }
  };
  auto begin = [&](int dir) {
    finish();
    Chain c{};
    c.first = static_cast<std::uint32_t>(sweep_edges_.size());
    c.end = kOpenChain;
    c.dir = dir;
    chains_.push_back(c);
  };
  auto push = [&](double xa, double ya, double xb, double yb) { sweep_edges_.push_back(SweepEdge{xa, ya, xb, yb, 1.0 / (yb - ya)}); };
  // A clipped part of an edge, after the last (in the order the contour runs): it continues the chain
  // when it goes the same way from where the chain's last part ended.
  auto add = [&](double xa, double ya, double xb, double yb, double dir) {
    const int d = static_cast<int>(dir);
    bool joins = false;
    if (!chains_.empty() && chains_.back().end == kOpenChain && chains_.back().dir == d) {
      const SweepEdge& q = sweep_edges_.back();
      joins = d > 0 ? ya == q.yb && xa == q.xb : yb == q.ya && xb == q.xa;
    }
    if (!joins) begin(d);
    push(xa, ya, xb, yb);
  };
  for (std::size_t i = 0; i < polygons.count(); ++i) {
    const std::span<const Vec2> poly = polygons.polygon(i);
    if (poly.size() < 2) continue;
    Vec2 prev{poly.back().x - dx, poly.back().y - dy};
    if (clip) {
      for (Vec2 p : poly) {
        p = {p.x - dx, p.y - dy};
        clip_edge(prev.x, prev.y, p.x, p.y, width_, rows_, add);
        prev = p;
      }
    } else {
      int sense = 0;  // of the chain being built; 0 after a horizontal edge
      for (Vec2 p : poly) {
        p = {p.x - dx, p.y - dy};
        const int d = (p.y > prev.y) - (p.y < prev.y);
        if (d != sense && d != 0) begin(d);
        if (d > 0) push(prev.x, prev.y, p.x, p.y);
        if (d < 0) push(p.x, p.y, prev.x, prev.y);
        sense = d;
        prev = p;
      }
    }
    finish();  // a chain ends with its contour
  }
}

// The first height below `top` and above `until` where chains a and b change their order (one strictly
// right of the other on one side of it, not on the other), or `until` when they keep it from `from` (>= top)
// on: both chains' edges walked from `from`, from their edges i and j (at or above it), the difference of
// their x piecewise linear between the edges' ends. Leaves i and j at the edges holding the height
// returned, and says in `in_order` whether a is not right of b above it.
double Rasterizer::first_crossing(const Chain& a, const Chain& b, double from, double top, double until, std::uint32_t& i, std::uint32_t& j,
                                  bool& in_order) {
  auto advance = [&](std::uint32_t& k, const Chain& c, double y) {
    while (k + 1 < c.end && sweep_edges_[k].yb <= y) ++k;
  };
  advance(i, a, from);
  advance(j, b, from);
  double y = from, d = sweep_edges_[i].x_at(from) - sweep_edges_[j].x_at(from);
  // Going on from where the two were last found in order, they are in order there, whatever the rounding
  // of x at that height says (it may be a crossing, reached then by other edges).
  if (from > top) d = std::min(d, 0.0);
  bool exact = true;  // whether d is the difference at y, or only its sign (d > 0 or not)
  const std::uint32_t i0 = i, j0 = j;
  auto charged = [&](double height) {  // the budget pays a unit per edge walked
    exact_budget_ -= 1.0 + (i - i0) + (j - j0);
    return height;
  };
  while (y < until) {
    const SweepEdge &u = sweep_edges_[i], &v = sweep_edges_[j];
    const double y_next = ordered_min(ordered_min(u.yb, v.yb), until);
    // Most steps are of edges apart in x, one wholly on the side of the other where it already is: the
    // order holds through the step, with no x computed.
    const bool right = d > 0;
    if (right ? ordered_min(u.xa, u.xb) > ordered_max(v.xa, v.xb) : ordered_max(u.xa, u.xb) <= ordered_min(v.xa, v.xb)) {
      exact = false;
    } else {
      if (!exact) d = right ? std::max(u.x_at(y) - v.x_at(y), std::numeric_limits<double>::min()) : std::min(u.x_at(y) - v.x_at(y), 0.0);
      exact = true;
      const double d_next = u.x_at(y_next) - v.x_at(y_next);
      if (right != (d_next > 0)) {
        const double yc = d == 0 ? y : d_next == 0 ? y_next : std::clamp(y + (y_next - y) * (d / (d - d_next)), y, y_next);
        if (yc > top) {
          in_order = !right;
          return charged(std::min(yc, until));
        }
      }
      d = d_next;
    }
    y = y_next;
    // On to the next edge of a chain whose edge ends here (a chain's edges meet end to end).
    if (u.yb <= y && i + 1 < a.end) ++i;
    if (v.yb <= y && j + 1 < b.end) ++j;
  }
  in_order = !(d > 0);
  return charged(until);
}

// Deposits chain c's run from run_top down to `bottom` (its edges clipped to those heights) with the run's
// sign as direction: +1 where the chain enters the filled region going right, -1 where it leaves it.
template <unsigned Mode>
void Rasterizer::deposit_run(Chain& c, double bottom) {
  if (c.run_sign != 0 && bottom > c.run_top) {
    const double top = c.run_top, sign = c.run_sign;
    std::uint32_t i = c.run_at;
    while (sweep_edges_[i].yb <= top) ++i;  // the edge holding top
    const SweepEdge& first = sweep_edges_[i];
    const double x_top = top == first.ya ? first.xa : first.x_at(top);
    if (bottom <= first.yb) {  // the run within one edge
      deposit_rows<Mode>(x_top, top, bottom == first.yb ? first.xb : first.x_at(bottom), bottom, sign);
    } else {  // the first edge from top, whole edges, then the one holding bottom cut there
      deposit_rows<Mode>(x_top, top, first.xb, first.yb, sign);
      for (++i; i < c.end && sweep_edges_[i].yb <= bottom; ++i) {
        const SweepEdge& e = sweep_edges_[i];
        deposit_rows<Mode>(e.xa, e.ya, e.xb, e.yb, sign);
      }
      if (i < c.end && sweep_edges_[i].ya < bottom) {
        const SweepEdge& e = sweep_edges_[i];
        deposit_rows<Mode>(e.xa, e.ya, e.x_at(bottom), bottom, sign);
      }
    }
    c.run_at = std::min(i, c.end - 1);  // at or above the edge holding bottom, where the next run begins
  }
  c.run_top = bottom;
}

// The exact path for a band: the sweep by chains of the essay above ("Overlaps", step 2), then one resolve.
// Past the budget (hostile outlines) the rest of the band is accumulated as it is, overlaps counted twice.
template <unsigned Mode>
void Rasterizer::fill_band_exact(const Polygons& polygons, FillRule rule, GrayImage& canvas, int x0, int y0, bool clip) {
  build_chains(polygons, x0, y0, clip);
  const std::size_t n = chains_.size();
  by_top_.resize(n);
  for (std::size_t i = 0; i < n; ++i) by_top_[i] = static_cast<std::uint32_t>(i);
  std::sort(by_top_.begin(), by_top_.end(), [&](std::uint32_t a, std::uint32_t b) { return chains_[a].ya < chains_[b].ya; });
  active_.clear();
  auto reach = [&](Chain& c, int run_sign) {  // a chain the sweep reaches, its run from its top
    c.at = c.run_at = c.first;
    c.run_top = c.ya;
    c.run_sign = run_sign;
    c.kept_with = kOpenChain;
  };
  std::size_t next = 0;  // by_top_[next] is the first chain not yet reached
  double y = n > 0 ? chains_[by_top_[0]].ya : 0;
  while (next < n || !active_.empty()) {
    // The chains that end here leave, with their runs deposited; those that begin here join. The slab
    // reaches down to the next end or beginning of a chain, then to the first crossing of neighbours in
    // the order at its mid-height, until no neighbours cross inside it.
    double y_end = std::numeric_limits<double>::infinity();
    std::size_t kept = 0;
    for (const std::uint32_t k : active_) {
      Chain& c = chains_[k];
      if (c.yb <= y) {
        deposit_run<Mode>(c, c.yb);
        continue;
      }
      while (sweep_edges_[c.at].yb <= y) ++c.at;
      y_end = ordered_min(y_end, c.yb);
      active_[kept++] = k;
    }
    active_.resize(kept);
    for (; next < n && chains_[by_top_[next]].ya <= y; ++next) {
      Chain& c = chains_[by_top_[next]];
      reach(c, 0);
      y_end = ordered_min(y_end, c.yb);
      active_.push_back(by_top_[next]);
    }
    if (active_.empty()) {
      if (next < n) y = chains_[by_top_[next]].ya;
      continue;
    }
    if (exact_budget_ < 0) break;
    if (next < n) y_end = ordered_min(y_end, chains_[by_top_[next]].ya);
    bool sort = true;
    while (exact_budget_ >= 0) {
      if (sort) {
        const double y_mid = (y + y_end) * 0.5;
        for (const std::uint32_t k : active_) chains_[k].key = chain_x(chains_[k], y_mid);
        sort_small(active_.begin(), active_.end(), [&](std::uint32_t a, std::uint32_t b) { return chains_[a].key < chains_[b].key; });
        exact_budget_ -= static_cast<double>(active_.size());
      }
      // Each chain remembers the neighbour on its right it was last found to keep its order with, and down to
      // where: the walk goes on from there, so that two chains side by side are walked once, not per slab.
      // Two found the wrong way round all through the slab (equal at mid-height, apart by rounding at the
      // edges' ends) are swapped, and their new neighbours walked in turn.
      double cut = y_end;
      bool swapped = false;
      for (std::size_t i = 0; i + 1 < active_.size(); ++i) {
        Chain& a = chains_[active_[i]];
        const std::uint32_t b = active_[i + 1];
        const bool known = a.kept_with == b && a.kept_until > y;
        if (known && a.kept_until >= cut) continue;
        if (a.x_hi <= chains_[b].x_lo) continue;  // apart all along: b never left of a
        bool in_order = false;
        std::uint32_t i_a = known ? a.kept_edge : a.at, i_b = known ? a.kept_edge_right : chains_[b].at;
        const double crossing = first_crossing(a, chains_[b], known ? a.kept_until : y, y, cut, i_a, i_b, in_order);
        if (crossing < cut) {
          cut = crossing;
        } else if (in_order) {
          a.kept_with = b;
          a.kept_until = cut;
          a.kept_edge = i_a;
          a.kept_edge_right = i_b;
        } else {
          std::swap(active_[i], active_[i + 1]);
          swapped = true;
        }
      }
      if (cut < y_end) {
        y_end = cut;
        sort = true;
      } else if (swapped) {
        sort = false;  // the keys are those of this slab still; sorting them again would undo the swaps
      } else {
        break;
      }
    }
    int w = 0;
    for (const std::uint32_t k : active_) {
      Chain& c = chains_[k];
      const bool was = inside(w, rule);
      w += c.dir;
      const int sign = static_cast<int>(inside(w, rule)) - static_cast<int>(was);
      if (sign != c.run_sign) {
        deposit_run<Mode>(c, y);
        c.run_sign = sign;
      }
    }
    y = y_end;
  }
  if (next < n || !active_.empty()) {  // past the budget: the runs so far, then the rest accumulated
    for (const std::uint32_t k : active_) {
      Chain& c = chains_[k];
      deposit_run<Mode>(c, y);
      c.run_sign = c.dir;
      deposit_run<Mode>(c, c.yb);
    }
    for (; next < n; ++next) {
      Chain& c = chains_[by_top_[next]];
      reach(c, c.dir);
      deposit_run<Mode>(c, c.yb);
    }
  }
  resolve(rule, canvas, x0, y0);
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
    if (exact) {  // sweeps the band, deposits the region's boundary and resolves
      if (sparse_)
        fill_band_exact<kSparse>(polygons, rule, canvas, rx0, band_y, !unclipped);
      else
        fill_band_exact<0>(polygons, rule, canvas, rx0, band_y, !unclipped);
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
      fill_level(canvas.row(y), box.x0, 0);
      fill_level(canvas.row(y) + box.x1, w - box.x1, 0);
    }
  if (box.y1 < h) std::memset(canvas.row(box.y1), 0, static_cast<std::size_t>(h - box.y1) * w);
}

void render_truth(Renderer& renderer, Outline& outline, GrayImage& canvas) {
  outline.overlap = Overlap::Present;
  renderer.render(outline, Flattening{FlattenMode::Chords, kTruthTolerancePx}, canvas);
}

}  // namespace glyphscan
