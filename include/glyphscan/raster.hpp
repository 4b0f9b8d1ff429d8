#pragma once
// The scanline filler: Polygons (closed polylines, pixels, y down) + fill rule -> 8-bit coverage in a
// GrayImage. Coverage is the exact area of the filled region inside each pixel square, quantised as
// round(255 * area); no supersampling. See src/raster.cpp for the design.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "glyphscan/flatten.hpp"
#include "glyphscan/image.hpp"
#include "glyphscan/outline.hpp"
#include "glyphscan/overlap.hpp"

namespace glyphscan {

// Cells of accumulator the filler keeps at once (4 MiB of floats); larger boxes are filled in bands.
inline constexpr std::size_t kBandCells = std::size_t{1} << 20;
// The accumulator is resolved in chunks of this many cells: a chunk no edge touched holds only zeros, so
// its pixels all take the running sum's level and are written without reading a cell.
inline constexpr int kChunkCells = 8;
// Row pieces the exact path keeps at once (32 bytes each); a band with more has the pieces of its shared
// rows gathered again from the edges, a group of rows at a time, so that memory stays bounded for any outline.
inline constexpr std::size_t kMaxSweepPieces = std::size_t{1} << 19;
// Work the exact cells of one fill may take (one unit per row piece examined per shared cell): glyphs use a
// few hundred to a few thousand; a hostile outline past it gets its remaining shared cells accumulated, with
// overlaps counted twice, so that its time stays bounded.
inline constexpr double kExactBudget = 1 << 26;

// Resolves `n` accumulator cells into levels of 255 under `rule`: `sum` enters as the running total left
// of the cells and leaves as the total right of them; the cells are left zero. resolve_cells uses SSE2
// where the target has it and then reads and clears cells up to n rounded up to eight (a row's spare cells,
// which therefore must exist; their values join `sum`), so that no cell takes the scalar path;
// resolve_cells_scalar is its reference (and the path elsewhere).
void resolve_cells(float* cells, int n, float& sum, FillRule rule, std::uint8_t* out);
void resolve_cells_scalar(float* cells, int n, float& sum, FillRule rule, std::uint8_t* out);
// The resolve's vector width. Baseline is SSE2 on x86-64 (scalar on targets without it); Avx2 is
// src/raster_avx2.cpp, built on x86-64 and used where the CPU has AVX2. Both give the same pixels, bit for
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
  // losing winding. `overlap` says what the caller knows: Unknown classifies the polygons first
  // (classify_overlap); None trusts the caller and accumulates only (for overlapping polygons that is the
  // classical result, overlaps counted twice and clamped); Present sweeps where pieces of different
  // contours meet. Throws Error for a non-finite coordinate or one beyond kMaxCoordinatePx. Allocates
  // only when a box is larger than any before it (and for the classification).
  PixelBox fill(const Polygons& polygons, FillRule rule, GrayImage& canvas, Overlap overlap = Overlap::Unknown);
  // The classification fill makes when told Overlap::Unknown, with this rasterizer's scratch.
  Overlap classify(const Polygons& polygons) { return classifier_.classify(polygons); }
  // Tests only: compute every cell of the exact path by exact_cell_area, not only the cells where two
  // contours (or chains) meet: the reference of the proof that the others are exact by accumulation.
  void use_every_cell_exact(bool on) { every_cell_exact_ = on; }

 private:
  // The deposit's mode, a template parameter so that the plain dense path tests for neither: kSparse marks
  // the touched chunks, kTagged tags cells by chain or contour (the exact path's first pass).
  static constexpr unsigned kSparse = 1, kTagged = 2;
  template <unsigned Mode, bool Clip>
  void deposit_polygons(const Polygons& polygons, int x0, int y0, Overlap overlap = Overlap::None);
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
  void tag_cell(const float* cell);
  void record_piece(int row, double xa, double ya, double xb, double yb, double dir);
  bool touches_shared_row(double ya, double yb) const;

  // The exact path (src/raster.cpp, "Overlaps"): the band's edges cut into row pieces.
  static constexpr std::uint32_t kNoPiece = 0xffffffff;
  struct RowPiece {
    double xa, ya, xb, yb;  // ya < yb within one row of the band; x at ya and at yb
    int dir;                // +1 for an edge going down, -1 up
    std::uint32_t previous; // the first pass: the piece kept before it in its row, or kNoPiece
  };
  template <class Visit>
  void for_each_row_piece(const Polygons& polygons, int x0, int y0, Visit&& visit);
  template <unsigned Mode>
  void fill_band_exact(const Polygons& polygons, FillRule rule, GrayImage& canvas, int x0, int y0, bool clip, Overlap overlap);
  struct Step {  // the winding on a cell's left side changes by delta at height y
    double y;
    int delta;
  };
  void write_shared_row(int row, std::span<const RowPiece> pieces, std::span<const std::uint32_t> cells, FillRule rule, GrayImage& canvas,
                        int x0, int y0);
  double exact_cell_area(std::span<const RowPiece> touching, std::span<const Step> left_of_cell, int column, FillRule rule);
  void resolve(FillRule rule, GrayImage& canvas, int x0, int y0);

  std::vector<float> cells_;              // rows_ x stride_, all zero between calls
  std::vector<std::uint64_t> touched_;    // rows_ x words_: bit k set when chunk k of the row was written
  int width_ = 0;                         // columns of the region being filled
  int stride_ = 0;                        // cells per row: width_ + 2 spare, rounded up to whole chunks
  int words_ = 0;                         // touched_ words per row
  int rows_ = 0;                          // rows of the current band
  bool sparse_ = false;                   // whether touched_ is kept and resolve skips untouched chunks
  // Scratch of the exact path, kept between calls.
  static constexpr std::uint32_t kSharedTag = 0xffffffff;  // a cell listed in shared_cells_
  std::vector<RowPiece> pieces_;          // the first pass's pieces, in the order of the edges
  std::vector<std::uint32_t> row_last_;   // rows_ + 1: the last piece kept in each row, or kNoPiece
  bool pieces_overflow_ = false;          // more than kMaxSweepPieces: gathered again from the edges
  std::vector<std::uint32_t> tags_;       // like cells_: the chain or contour whose piece was last there
  std::uint32_t tag_base_ = 1;            // tags below it are stale (earlier fills or bands)
  std::uint32_t tag_ = 0;                 // the current one
  std::vector<std::uint32_t> shared_cells_;   // cells (places in cells_) where two tags met
  std::vector<std::uint8_t> shared_rows_;     // rows_: whether the row has a shared cell
  std::vector<std::uint32_t> shared_before_;  // rows_ + 1: shared rows above each row, to skip edges
  std::vector<RowPiece> row_pieces_;      // past kMaxSweepPieces: a group of shared rows' pieces, row by row
  std::vector<std::uint32_t> row_starts_; // where each row's pieces begin
  std::vector<std::uint32_t> cursor_;
  // write_shared_row's: the row's pieces by right end, the steps of the pieces left of the cell, the pieces
  // touching it; exact_cell_area's: the parts inside the square, the steps of its touching pieces' parts
  // left of it (those of the pieces wholly left are write_shared_row's), the slabs' heights and the parts
  // crossing one slab, in x order.
  std::vector<std::uint32_t> row_order_;
  std::vector<Step> left_steps_;
  std::vector<RowPiece> cell_pieces_;
  struct Crossing {  // a part across one slab
    double mean_x;
    int dir;
  };
  struct Part {  // a straight part inside a cell, from (xa, ya) to (xb, yb), ya < yb
    double ya, yb, xa, xb, per_y;  // per_y: 1 / (yb - ya), infinite for a part a denormal high
    int dir;
    static Part between(double xa, double ya, double xb, double yb, int dir) { return {ya, yb, xa, xb, 1.0 / (yb - ya), dir}; }
    // By the share of the height, clamped with NaN going to 0, never by a slope: a part a denormal high
    // has an infinite slope, and 0 * inf at its top is NaN (fuzz_outline found it).
    double x_at(double y) const {
      const double t = (y - ya) * per_y;
      return xa + (t > 0 ? (t < 1 ? t : 1.0) : 0.0) * (xb - xa);
    }
  };
  std::vector<Part> cell_parts_;
  std::vector<Step> cell_steps_;
  std::vector<double> slab_ys_;
  std::vector<std::uint32_t> cell_active_;
  std::vector<Crossing> cell_order_;
  double exact_budget_ = kExactBudget;    // left for this fill
  bool every_cell_exact_ = false;         // tests: exact_cell_area for every cell of the exact path
  OverlapClassifier classifier_;          // for fills told Overlap::Unknown
};

// Outline -> polygons -> coverage, with its scratch kept between calls: the whole of our pipeline after
// outline conversion. Not thread-safe; use one per thread.
class Renderer {
 public:
  // Writes every pixel of `canvas` (the outline's coverage, 0 elsewhere): it needs no clearing first.
  // Returns how the overlaps were treated: outline.overlap, or when that is Unknown, the classification of
  // the flattened outline (None or Present).
  Overlap render(const Outline& outline, const Flattening& how, GrayImage& canvas);
  Overlap render(const Outline& outline, double tolerance_px, GrayImage& canvas) {
    return render(outline, Flattening{FlattenMode::Exact, tolerance_px}, canvas);
  }
  const Polygons& polygons() const { return polygons_; }

 private:
  Polygons polygons_;
  Rasterizer rasterizer_;
};

}  // namespace glyphscan
