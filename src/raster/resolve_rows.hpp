#pragma once
// The filler's resolve row by row (src/raster/resolve.cpp, "Dense cells, sparse resolve"), written once for every
// vector width. A Lanes class gives the steps: a running total (Running, running_from, running_value),
// resolve8 (eight cells to eight levels, the cells left zero) and fill (n pixels of the running total's
// level). resolve.cpp instantiates the loops with SSE2 steps (scalar ones where the target has no SSE2),
// raster_avx2.cpp with AVX2 ones, that file alone compiled for AVX2 and chosen at run time. The templates
// here have internal linkage, so that the linker never takes one file's instance, compiled for its
// instruction set, for the other's.
#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "glyphscan/raster/image.hpp"
#include "raster/accumulator.hpp"

namespace glyphscan {

using raster_detail::kChunkCells;

// The accumulator as the resolve sees it (Rasterizer's fields).
struct ResolveGrid {
  float* cells;            // rows x stride
  std::uint64_t* touched;  // (rows + 1) x words: the chunks written, when sparse
  int width, stride, words, rows;
  bool sparse;
};

// resolve_rows with AVX2 steps (raster_avx2.cpp): only where the CPU has AVX2 (resolve_path()).
void resolve_rows_avx2(const ResolveGrid& grid, FillRule rule, GrayImage& canvas, int x0, int y0) noexcept;

namespace {

#if defined(__SSE2__)
// n bytes of v (16 equal bytes) from out: a few wide stores, the last one overlapping the one before
// rather than a byte loop, and no libc call.
inline void fill_vector(std::uint8_t* out, int n, __m128i v) {
  if (n >= 16) {
    for (int x = 0; x + 16 < n; x += 16) _mm_storeu_si128(reinterpret_cast<__m128i*>(out + x), v);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + n - 16), v);
  } else if (n >= 8) {
    _mm_storel_epi64(reinterpret_cast<__m128i*>(out), v);
    _mm_storel_epi64(reinterpret_cast<__m128i*>(out + n - 8), v);
  } else {
    const int word = _mm_cvtsi128_si32(v);
    if (n >= 4) {
      std::memcpy(out, &word, 4);
      std::memcpy(out + n - 4, &word, 4);
    } else {
      for (int x = 0; x < n; ++x) out[x] = static_cast<std::uint8_t>(word);
    }
  }
}
#endif

// n cells, n rounded up to eight read and cleared: eight at a time, the last 1 to 7 pixels resolved as
// eight and stored by two overlapping copies.
template <class Lanes>
inline void resolve_span(float* cells, int n, typename Lanes::Running& running, FillRule rule, std::uint8_t* out) {
  int x = 0;
  for (; x + 8 <= n; x += 8) Lanes::resolve8(cells + x, running, rule, out + x);
  if (const int rest = n - x; rest > 0) {
    std::uint8_t levels[8];
    Lanes::resolve8(cells + x, running, rule, levels);
    if (rest >= 4) {
      std::memcpy(out + x, levels, 4);
      std::memcpy(out + x + rest - 4, levels + rest - 4, 4);
    } else if (rest >= 2) {
      std::memcpy(out + x, levels, 2);
      std::memcpy(out + x + rest - 2, levels + rest - 2, 2);
    } else {
      out[x] = levels[0];
    }
  }
}

// Row by row, only the touched chunks are read (and cleared); between them the running total is constant,
// so the pixels there are wide stores of its level. Big glyphs are mostly such gaps: outside the ink and
// inside the stems. The fill rule is a template parameter so that no eight-cell step tests it
// (GCC does not hoist the test out of the row loops by itself).
template <class Lanes, FillRule rule>
void resolve_rows(const ResolveGrid& g, GrayImage& canvas, int x0, int y0) {
  if (!g.sparse) {
    for (int row = 0; row < g.rows; ++row) {
      float* cell = g.cells + static_cast<std::size_t>(row) * g.stride;
      typename Lanes::Running running = Lanes::running_from(0);
      resolve_span<Lanes>(cell, g.width, running, rule, canvas.row(y0 + row) + x0);
      cell[g.width] = 0;
      cell[g.width + 1] = 0;
    }
    return;
  }
  for (int row = 0; row < g.rows; ++row) {
    float* cell = g.cells + static_cast<std::size_t>(row) * g.stride;
    std::uint64_t* mask = g.touched + static_cast<std::size_t>(row) * g.words;
    std::uint8_t* out = canvas.row(y0 + row) + x0;
    typename Lanes::Running running = Lanes::running_from(0);
    int x = 0;  // pixels left of x are written
    for (int w = 0; w < g.words; ++w) {
      std::uint64_t bits = mask[w];
      mask[w] = 0;
      // Chunk by chunk, not run by run: most runs are one chunk (an edge's crossing of the row), and
      // finding a run's length cost more than the chunk's own resolve.
      while (bits) {
        const int begin = (w * 64 + std::countr_zero(bits)) * kChunkCells;
        bits &= bits - 1;
        if (begin + kChunkCells <= g.width) {
          if (begin > x) Lanes::fill(out + x, begin - x, running, rule);
          resolve_span<Lanes>(cell + begin, kChunkCells, running, rule, out + begin);
          x = begin + kChunkCells;
        } else if (begin < g.width) {  // the row's last pixels; the rest of the chunk's cells hold remainders
          Lanes::fill(out + x, begin - x, running, rule);
          resolve_span<Lanes>(cell + begin, g.width - begin, running, rule, out + begin);
          std::fill_n(cell + begin, kChunkCells, 0.0f);  // that no pixel shows: cleared with the cells read
          x = g.width;
        } else {  // spare cells right of the region hold remainders that no pixel shows
          std::fill_n(cell + begin, kChunkCells, 0.0f);
        }
      }
    }
    Lanes::fill(out + x, g.width - x, running, rule);
  }
  // The spare row's cells only ever receive zeros; its marks are cleared here.
  std::fill_n(g.touched + static_cast<std::size_t>(g.rows) * g.words, g.words, 0);
}

template <class Lanes>
void resolve_rows(const ResolveGrid& grid, FillRule rule, GrayImage& canvas, int x0, int y0) {
  if (rule == FillRule::NonZero)
    resolve_rows<Lanes, FillRule::NonZero>(grid, canvas, x0, y0);
  else
    resolve_rows<Lanes, FillRule::EvenOdd>(grid, canvas, x0, y0);
}

// resolve_cells with the given steps: the running total enters and leaves as a float.
template <class Lanes>
void resolve_cells_with(float* cells, int n, float& sum, FillRule rule, std::uint8_t* out) {
  typename Lanes::Running running = Lanes::running_from(sum);
  resolve_span<Lanes>(cells, n, running, rule, out);
  sum = Lanes::running_value(running);
}

}  // namespace
}  // namespace glyphscan
