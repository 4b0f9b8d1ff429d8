// The filler's resolve with AVX2 steps: this file alone is compiled with -mavx2 (CMakeLists.txt), and
// Rasterizer::resolve calls it only where the CPU has AVX2 (resolve_path(), raster.hpp). The row loops are
// src/raster/resolve_rows.hpp's, shared with the SSE2 path in resolve.cpp, which is this path's tested twin.
//
// What eight cells cost. The SSE2 step makes two four-cell prefix sums, carries the low half's total into
// the high half and adds the running total, then converts two registers to levels. Here the two prefix
// sums are one (AVX2 shifts within each 128-bit half, which is what a four-cell prefix needs), the carry
// is one permute of the low half's total into the high half, and the levels are one conversion of eight.
// The additions are the SSE2 step's, operand for operand, so the levels are the same bit for bit. The
// running total for the next eight is running + (the eight cells' total): one add on the chain from one
// step to the next, where the SSE2 step has an add and a shuffle. A gap between touched chunks is stored
// 32 bytes at a time.
#include <immintrin.h>

#include "raster/resolve_rows.hpp"

namespace glyphscan {
namespace {

// n bytes of v (32 equal bytes) from out: 32-byte stores, the last overlapping the one before; short
// runs as resolve_rows.hpp's 16-byte fill_vector does them.
inline void fill_vector(std::uint8_t* out, int n, __m256i v) {
  if (n < 32) return fill_vector(out, n, _mm256_castsi256_si128(v));
  for (int x = 0; x + 32 < n; x += 32) _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + x), v);
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + n - 32), v);
}

// The fill rule and the conversion to levels of eight running totals: resolve.cpp's levels_of, eight wide.
inline __m256i levels_of(__m256 v, FillRule rule) {
  const __m256 sign = _mm256_set1_ps(-0.0f), one = _mm256_set1_ps(1.0f), two = _mm256_set1_ps(2.0f), half = _mm256_set1_ps(0.5f),
               scale = _mm256_set1_ps(255.0f);
  __m256 a = _mm256_andnot_ps(sign, v);
  if (rule == FillRule::NonZero) {
    a = _mm256_min_ps(a, one);
  } else {  // a - 2 floor(a / 2), then fold above 1 (truncation is floor for a >= 0)
    a = _mm256_sub_ps(a, _mm256_mul_ps(two, _mm256_cvtepi32_ps(_mm256_cvttps_epi32(_mm256_mul_ps(a, half)))));
    a = _mm256_min_ps(a, _mm256_sub_ps(two, a));
  }
  return _mm256_cvttps_epi32(_mm256_add_ps(_mm256_mul_ps(a, scale), half));
}

// A four-cell prefix sum in each half: the SSE2 path's two shifted adds, on both halves at once.
inline __m256 prefix4_halves(__m256 v) {
  v = _mm256_add_ps(v, _mm256_castsi256_ps(_mm256_slli_si256(_mm256_castps_si256(v), 4)));
  return _mm256_add_ps(v, _mm256_castsi256_ps(_mm256_slli_si256(_mm256_castps_si256(v), 8)));
}

struct Avx2Lanes {
  using Running = __m256;  // in all eight lanes
  static Running running_from(float sum) { return _mm256_set1_ps(sum); }
  static float running_value(Running s) { return _mm256_cvtss_f32(s); }
  static void resolve8(float* cells, Running& running, FillRule rule, std::uint8_t* out) {
    const __m256 halves = prefix4_halves(_mm256_loadu_ps(cells));                     // lo | hi4
    const __m256 last = _mm256_permute_ps(halves, _MM_SHUFFLE(3, 3, 3, 3));           // each half's total
    const __m256 within = _mm256_add_ps(halves, _mm256_permute2f128_ps(last, last, 0x08));  // lo + 0 | hi4 + lo's total
    const __m256 total = _mm256_permute_ps(within, _MM_SHUFFLE(3, 3, 3, 3));
    const __m256 sums = _mm256_add_ps(within, running);
    running = _mm256_add_ps(running, _mm256_permute2f128_ps(total, total, 0x11));  // the eight cells' total, all lanes
    _mm256_storeu_ps(cells, _mm256_setzero_ps());
    const __m256i levels = levels_of(sums, rule);
    const __m128i q = _mm_packs_epi32(_mm256_castsi256_si128(levels), _mm256_extracti128_si256(levels, 1));
    _mm_storel_epi64(reinterpret_cast<__m128i*>(out), _mm_packus_epi16(q, q));
  }
  static void fill(std::uint8_t* out, int n, Running s, FillRule rule) {
    const __m256i level = levels_of(s, rule), q = _mm256_packs_epi32(level, level);
    fill_vector(out, n, _mm256_packus_epi16(q, q));
  }
};

}  // namespace

void resolve_rows_avx2(const ResolveGrid& grid, FillRule rule, GrayImage& canvas, int x0, int y0) noexcept {
  resolve_rows<Avx2Lanes>(grid, rule, canvas, x0, y0);
}

void resolve_cells_avx2(float* cells, int n, float& sum, FillRule rule, std::uint8_t* out) {
  resolve_cells_with<Avx2Lanes>(cells, n, sum, rule, out);
}

}  // namespace glyphscan
