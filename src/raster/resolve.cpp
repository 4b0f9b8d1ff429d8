// The resolve: the running sum along each row, the fill rule, and the levels.
//
// Dense cells, sparse resolve. The cells are a dense array (no sorting, no cell lists: a deposit is two
// adds), and each row keeps a bitmask of the chunks of kChunkCells cells that deposits wrote. Resolve
// reads only those chunks; between them the running sum is constant and the pixels are a memset. Small
// glyphs cost what a dense resolve costs; a 256 px glyph, whose rows are mostly empty or inside a stem,
// costs in proportion to its edges rather than its area. The resolve's row loop is src/raster/resolve_rows.hpp,
// with SSE2 steps here and AVX2 steps in src/raster/raster_avx2.cpp, chosen at run time (resolve_path()).
#include "raster/resolve.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "glyphscan/raster/error.hpp"
#include "raster/accumulator.hpp"
#include "raster/resolve_rows.hpp"

namespace glyphscan {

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

std::uint8_t coverage_level(float sum, FillRule rule) noexcept { return level_of(sum, rule); }

void resolve_cells_scalar(float* cells, int n, float& sum, FillRule rule, std::uint8_t* out) noexcept {
  for (int x = 0; x < n; ++x) {
    sum += cells[x];
    cells[x] = 0;
    out[x] = level_of(sum, rule);
  }
}

void resolve_cells(float* cells, int n, float& sum, FillRule rule, std::uint8_t* out) noexcept {
  resolve_cells_with<BaselineLanes>(cells, n, sum, rule, out);
}

ResolvePath widest_resolve_path() noexcept {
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

ResolvePath resolve_path() noexcept { return std::min(requested_path.load(std::memory_order_relaxed), widest_resolve_path()); }
void set_resolve_path(ResolvePath path) noexcept { requested_path.store(path, std::memory_order_relaxed); }

void raster_detail::Accumulator::resolve(FillRule rule, GrayImage& canvas, int x0, int y0) noexcept {
  const ResolveGrid grid{cells_.data(), touched_.data(), width_, stride_, words_, rows_, sparse_};
#if defined(GLYPHSCAN_HAVE_AVX2)
  if (resolve_path() == ResolvePath::Avx2) return resolve_rows_avx2(grid, rule, canvas, x0, y0);
#endif
  resolve_rows<BaselineLanes>(grid, rule, canvas, x0, y0);
}

}  // namespace glyphscan
