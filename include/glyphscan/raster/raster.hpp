#pragma once
// The scanline filler: Polygons (closed polylines, pixels, y down) + fill rule -> 8-bit coverage in a
// GrayImage. Coverage is the exact area of the filled region inside each pixel square, quantised as
// round(255 * area); no supersampling. See src/raster/raster.cpp for the design.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "glyphscan/raster/flatten.hpp"
#include "glyphscan/raster/image.hpp"
#include "glyphscan/raster/outline.hpp"

namespace glyphscan {

// Cells of accumulator the filler keeps at once (4 MiB of floats); larger boxes are filled in bands.
inline constexpr std::size_t kBandCells = std::size_t{1} << 20;
// The accumulator is resolved in chunks of this many cells: a chunk no edge touched holds only zeros, so
// its pixels all take the running sum's level and are written without reading a cell. 16 rather than 8:
// two eight-cell steps per chunk, but half the chunks to find and gaps to fill (pinned, ratios to FreeType:
// 128 px 0.78 -> 0.75 on DejaVu Sans, 0.84-0.86 -> 0.82-0.83 on Cantarell, 256 px 2-3% faster, 16-64 px
// unchanged; 32 cells lost at 128 and 256 px).
inline constexpr int kChunkCells = 16;
// Work the exact sweep of one fill may take (a unit per chain per slab, and per pair of edges two
// neighbouring chains are compared on): glyphs use hundreds to tens of thousands; a hostile outline past
// it gets the rest of its band accumulated, overlaps counted twice, so that its time stays bounded.
inline constexpr double kExactBudget = 1 << 24;

// Resolves `n` accumulator cells into levels of 255 under `rule`: `sum` enters as the running total left
// of the cells and leaves as the total right of them; the cells are left zero. resolve_cells uses SSE2
// where the target has it and then reads and clears cells up to n rounded up to eight (a row's spare cells,
// which therefore must exist; their values join `sum`), so that no cell takes the scalar path;
// resolve_cells_scalar is its reference (and the path elsewhere).
void resolve_cells(float* cells, int n, float& sum, FillRule rule, std::uint8_t* out);
void resolve_cells_scalar(float* cells, int n, float& sum, FillRule rule, std::uint8_t* out);
// The resolve's vector width. Baseline is SSE2 on x86-64 (scalar on targets without it); Avx2 is
// src/raster/raster_avx2.cpp, built on x86-64 and used where the CPU has AVX2. Both give the same pixels, bit for
// bit (the same additions in the same order). resolve_path() is the one fills use: the widest the CPU
// runs, or a narrower one chosen by set_resolve_path (process-wide; for tests and `bench --simd`).
enum class ResolvePath { Baseline, Avx2 };
ResolvePath widest_resolve_path();
ResolvePath resolve_path();
void set_resolve_path(ResolvePath path);  // clamped to widest_resolve_path()
// resolve_cells with AVX2 steps, the same contract; only when widest_resolve_path() is Avx2.
void resolve_cells_avx2(float* cells, int n, float& sum, FillRule rule, std::uint8_t* out);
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
  // canvas is overwritten with its coverage, the exact area of the region the rule calls inside, and that
  // box is returned; pixels outside it are left as they are. Geometry off the canvas is clipped without
  // losing winding. `overlap` says what the caller knows: None trusts the caller and accumulates only
  // (for overlapping polygons that is the classical result, overlaps counted twice and clamped); Unknown,
  // BetweenContours and Present sweep the band by chains and deposit only the filled region's boundary,
  // which is exact whether or not contours overlap (and cheaper than deciding first: see src/raster/raster.cpp).
  // Throws Error for a non-finite coordinate or one beyond kMaxCoordinatePx. Allocates only when a box is
  // larger, or an outline has more edges, than any before it.
  PixelBox fill(const Polygons& polygons, FillRule rule, GrayImage& canvas, Overlap overlap = Overlap::Unknown);

 private:
  // The deposit's mode, a template parameter so that the plain dense path does not test for it: kSparse
  // marks the touched chunks.
  static constexpr unsigned kSparse = 1;
  template <unsigned Mode, bool Clip>
  void deposit_polygons(const Polygons& polygons, int x0, int y0);
  template <unsigned Mode>
  void deposit_rows(double x0, double y0, double x1, double y1, double dir);
  template <unsigned Mode>
  void deposit_across(int first, int last, double x0, double y0, double x1, double y1, double dir);
  template <unsigned Mode>
  void deposit_column(int first, int last, double x, double y0, double y1, double dir);
  template <unsigned Mode>
  void deposit_row(int row, double xa, double xb, double dy);
  template <unsigned Mode>
  void deposit_cell(float* cell, std::uint64_t* mask, int column, double xa, double xb, double dy);
  template <unsigned Mode>
  void deposit_piece(float* cell, std::uint64_t* mask, double xa, double xb, double dy);
  void mark_touched(std::uint64_t* mask, unsigned first, unsigned last);
  void resolve(FillRule rule, GrayImage& canvas, int x0, int y0);

  // The exact path (src/raster/raster.cpp, "Overlaps"): the band's edges joined into chains, swept in slabs.
  struct SweepEdge {
    double xa, ya, xb, yb;  // ya < yb; x at ya and at yb
    double per_y;           // 1 / (yb - ya), infinite for an edge a denormal high
    double x_at(double y) const;
  };
  static constexpr std::uint32_t kOpenChain = 0xffffffff;
  struct Chain {  // edges of a contour end to end, going one way: sweep_edges_[first, end), top to bottom
    std::uint32_t first, end;  // end is kOpenChain while the chain is being built
    double ya, yb;             // its heights
    double x_lo, x_hi;         // its x span
    int dir;                   // +1 going down, -1 up
    std::uint32_t at;          // the sweep: its first edge reaching below the slab's top
    std::uint32_t run_at;      // its first edge not wholly above run_top
    double run_top;            // where its current run (of one sign) began
    int run_sign;              // +1 where it enters the filled region going right, -1 where it leaves, 0 neither
    double key;                // its x at the slab's mid-height
    // The neighbour on its right it was last found to keep its order with (kOpenChain: none), down to
    // kept_until, where its edge kept_edge and the neighbour's kept_edge_right are.
    std::uint32_t kept_with;
    double kept_until;
    std::uint32_t kept_edge, kept_edge_right;
  };
  void build_chains(const Polygons& polygons, int x0, int y0, bool clip);
  double chain_x(const Chain& c, double y) const;
  double first_crossing(const Chain& a, const Chain& b, double from, double top, double until, std::uint32_t& i, std::uint32_t& j,
                        bool& in_order);
  template <unsigned Mode>
  void deposit_run(Chain& c, double bottom);
  template <unsigned Mode>
  void fill_band_exact(const Polygons& polygons, FillRule rule, GrayImage& canvas, int x0, int y0, bool clip);

  std::vector<float> cells_;              // rows_ x stride_, all zero between calls
  std::vector<std::uint64_t> touched_;    // rows_ x words_: bit k set when chunk k of the row was written
  int width_ = 0;                         // columns of the region being filled
  int stride_ = 0;                        // cells per row: width_ + 2 spare, rounded up to whole chunks
  int words_ = 0;                         // touched_ words per row
  int rows_ = 0;                          // rows of the current band
  bool sparse_ = false;                   // whether touched_ is kept and resolve skips untouched chunks
  // Scratch of the exact path, kept between calls.
  std::vector<SweepEdge> sweep_edges_;    // the band's edges by chain
  std::vector<Chain> chains_;
  std::vector<std::uint32_t> by_top_;     // the chains by their tops
  std::vector<std::uint32_t> active_;     // the chains spanning the slab, in x order
  double exact_budget_ = kExactBudget;    // left for this fill
};

// Outline -> polygons -> coverage, with its scratch kept between calls: the whole of our pipeline after
// outline conversion. Not thread-safe; use one per thread.
class Renderer {
 public:
  // Writes every pixel of `canvas` (the outline's coverage, 0 elsewhere): it needs no clearing first.
  // Exact unless outline.overlap is None (Rasterizer::fill).
  void render(const Outline& outline, const Flattening& how, GrayImage& canvas);
  void render(const Outline& outline, double tolerance_px, GrayImage& canvas) {
    render(outline, Flattening{FlattenMode::Exact, tolerance_px}, canvas);
  }
  // The same for polygons flattened elsewhere (flatten_outline, font.hpp: a FreeType outline straight to
  // polygons), with the fill rule and what is `known` of the overlaps, as the outline would carry them.
  void render(const Polygons& polygons, FillRule rule, Overlap known, GrayImage& canvas);
  // The polygons render(outline, ...) flattens into, for callers that flatten elsewhere into them
  // (render_outline, font.hpp).
  Polygons& scratch() { return polygons_; }

 private:
  Polygons polygons_;
  Rasterizer rasterizer_;
};

// The exact reference of --truth: our filler's exact path (the area of the filled region, overlaps
// included, whatever the classification says) on a flattening far finer than any pixel can show.
inline constexpr double kTruthTolerancePx = 0.0002;
// The exact reference of one outline (converted onto `canvas`'s placement): every pixel of the canvas.
// It marks the outline Overlap::Present, so that the truth never rests on the classification.
void render_truth(Renderer& renderer, Outline& outline, GrayImage& canvas);

}  // namespace glyphscan
