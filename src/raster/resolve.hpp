#pragma once
// The resolve (src/raster/resolve.cpp): accumulator cells to levels of 255, the running sum along each row
// and the fill rule, with its vector paths and the switch between them. Private to the library: the tests
// and `bench --simd` use it from the source tree.
#include <cstdint>

#include "glyphscan/raster/outline.hpp"

namespace glyphscan {

// Resolves `n` accumulator cells into levels of 255 under `rule`: `sum` enters as the running total left
// of the cells and leaves as the total right of them; the cells are left zero. resolve_cells uses SSE2
// where the target has it and then reads and clears cells up to n rounded up to eight (a row's spare cells,
// which therefore must exist; their values join `sum`), so that no cell takes the scalar path;
// resolve_cells_scalar is its reference (and the path elsewhere).
void resolve_cells(float* cells, int n, float& sum, FillRule rule, std::uint8_t* out) noexcept;
void resolve_cells_scalar(float* cells, int n, float& sum, FillRule rule, std::uint8_t* out) noexcept;
// The resolve's vector width. Baseline is SSE2 on x86-64 (scalar on targets without it); Avx2 is
// src/raster/raster_avx2.cpp, built on x86-64 and used where the CPU has AVX2. Both give the same pixels, bit for
// bit (the same additions in the same order). resolve_path() is the one fills use: the widest the CPU
// runs, or a narrower one chosen by set_resolve_path (process-wide; for tests and `bench --simd`).
enum class ResolvePath { Baseline, Avx2 };
ResolvePath widest_resolve_path() noexcept;
ResolvePath resolve_path() noexcept;
void set_resolve_path(ResolvePath path) noexcept;  // clamped to widest_resolve_path()
// resolve_cells with AVX2 steps, the same contract; only when widest_resolve_path() is Avx2.
void resolve_cells_avx2(float* cells, int n, float& sum, FillRule rule, std::uint8_t* out);
// The level of a running total under `rule`: round(255 min(|a|, 1)) for non-zero, |a| folded mod 2 for even-odd.
std::uint8_t coverage_level(float sum, FillRule rule) noexcept;

}  // namespace glyphscan
