#pragma once
// Comparing rasterizations: two coverage images of the same grid (ours against FreeType's, or either
// against an exact reference) give per-glyph difference statistics in levels of 255; compare_font sweeps a
// whole font over sizes, sub-pixel phases and options, in parallel; the picture helpers draw what differs.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "glyphscan/font/font.hpp"
#include "glyphscan/raster/flatten.hpp"
#include "glyphscan/raster/image.hpp"
#include "glyphscan/raster/raster.hpp"

namespace glyphscan {

struct DiffStats {
  int max_diff = 0;           // max |a - b| over all pixels
  double mean_diff = 0;       // mean |a - b| over inked pixels (either image non-zero)
  double rms = 0;             // root mean square of a - b over inked pixels
  double psnr = 0;            // 20 log10(255 / rms); infinite when identical
  std::int64_t pixels = 0;    // all pixels compared
  std::int64_t inked = 0;     // pixels where either image has ink
  std::int64_t within2 = 0;   // inked pixels with |a - b| <= 2
  std::int64_t over2 = 0, over8 = 0, over32 = 0;  // pixels with |a - b| > 2, 8, 32
  double ink_a = 0, ink_b = 0;  // total coverage of each, in pixels (sum / 255)
  std::int64_t sum_abs = 0, sum_sq = 0;  // sums behind mean_diff and rms, kept so that stats merge

  // Adds another comparison's pixels (another phase, another glyph) and recomputes the derived figures.
  void merge(const DiffStats& other);
};

// Throws Error when the images differ in size.
DiffStats diff_stats(const GrayImage& a, const GrayImage& b);

struct GlyphRender;

struct CompareOptions {
  std::vector<double> sizes = {8, 12, 16, 24, 32, 48, 64, 128};
  int phases = 1;  // sub-pixel phases k/phases of the origin, in x and y together
  Hinting hinting = Hinting::None;
  std::vector<unsigned> glyphs;     // empty: every glyph
  std::optional<FillRule> fill;     // overrides the outline's own rule in both engines
  Flattening flattening;
  FreeTypeOverlap freetype_overlap = FreeTypeOverlap::Auto;
  bool truth = false;
  int jobs = 1;
  // When set, called from the worker threads once per (size, glyph) item of CompareReport::glyphs with the
  // render of its worst phase, that phase's placement and the outline it came from (for report pages).
  std::function<void(std::size_t item, const FT_Outline_&, const Placement&, const GlyphRender&)> on_glyph;
};

// CompareOptions::fill as --fill takes it: "auto", "nonzero" or "evenodd".
const char* fill_name(const std::optional<FillRule>& fill);

struct GlyphComparison {
  unsigned glyph = 0;
  double px = 0;
  int worst_phase = 0;  // the phase whose max_diff is largest
  DiffStats stats;      // ours (a) against FreeType (b), over all phases
  DiffStats ours_truth, freetype_truth;  // with --truth: each engine (a) against the exact reference (b)
  bool overlapping = false;  // its contours overlap (classify_overlap): accumulation alone is not exact
  std::string error;    // non-empty when the glyph could not be loaded; it is then left out of the figures
};

// Figures merged over a set of glyphs of one size.
struct GlyphGroup {
  int glyphs = 0;
  DiffStats stats;  // ours against FreeType
  DiffStats ours_truth, freetype_truth;
  int ours_truth_over8 = 0, freetype_truth_over8 = 0;  // glyphs more than 8 levels from the truth somewhere
  void add(const GlyphComparison& g);
};

struct SizeSummary {
  double px = 0;
  int glyphs = 0;
  DiffStats stats;  // merged over every glyph of the size
  unsigned worst_glyph = 0;
  DiffStats ours_truth, freetype_truth;
  GlyphGroup overlapping;  // the same figures over the glyphs whose contours overlap
};

struct CompareReport {
  std::vector<GlyphComparison> glyphs;  // size-major, in the order of options.sizes then glyph index
  std::vector<SizeSummary> sizes;
  int failed_glyphs = 0;  // glyph renders left out: FreeType could not load them, or past kMaxCompareGlyphEms
  int color_glyphs = 0;   // glyphs with a colour form (COLR layers), compared by their outlines
};

// A glyph wider or taller than this many ems (plus the margins) is left out of a comparison, with the reason
// as its error: fonts draw within a few ems (deep Tibetan stacks about 3), and a hostile head (unitsPerEm
// 16) makes ordinary glyphs 128 ems tall, which took compare --sizes 8,24 --truth minutes.
inline constexpr int kMaxCompareGlyphEms = 16;
// Whether a glyph's compare placement at `px` is past kMaxCompareGlyphEms.
bool too_large_to_compare(const Placement& place, double px);

// The placement compare uses for a glyph at a phase: its pixel box with a 2 px margin, the origin moved
// by (phase / phases) px in x and y.
Placement compare_placement(const FT_Outline_& ft, int phase, int phases);

// Renders one loaded outline (Font::load_outline with options.hinting) at one placement through both
// engines, and the exact reference when options.truth is set.
struct GlyphRender {
  GrayImage ours, freetype, truth;
  Overlap overlap = Overlap::Unknown;  // what classify_overlap says of our flattened outline (for the report)
};
void render_glyph_both(Font& font, FT_Outline_& ft, const Placement& place, const CompareOptions& options,
                       GlyphRender& out);

// Sweeps the font. `progress(done, total)` is called from the calling thread now and then.
CompareReport compare_font(const Font& font, const CompareOptions& options,
                           const std::function<void(std::size_t, std::size_t)>& progress = {});

// The loaded glyph renders whose max difference passes `max_diff` or whose mean passes `mean_diff` (each
// when given), in the report's order: what `compare --max-diff/--mean-diff` fails on.
std::vector<const GlyphComparison*> glyphs_over_thresholds(const CompareReport& report, std::optional<long> max_diff,
                                                           std::optional<double> mean_diff);

// Pictures: ours | FreeType | signed difference (red where ours has more ink, blue where FreeType has),
// enlarged `scale` times, with a pixel grid from scale 6 up.
class JsonWriter;
// The report of one instance as the JSON object `compare --json` writes for it (the schema is in the README).
void compare_report_json(JsonWriter& j, const Font& font, const CompareOptions& options, const CompareReport& report);

RgbaImage diff_triptych(const GrayImage& ours, const GrayImage& freetype, int scale);
// The size of that picture for a glyph canvas of width x height, known before anything is rendered.
std::pair<std::int64_t, std::int64_t> diff_triptych_size(int width, int height, int scale);
// The first kSheetTiles tiles in rows of `columns`, each cell as large as the largest tile but at most
// kSheetCell (larger tiles are shrunk by a whole factor), on a light background.
inline constexpr int kSheetTiles = 100;
inline constexpr int kSheetCellWidth = 3 * 240 + 12, kSheetCellHeight = 240;
RgbaImage contact_sheet(const std::vector<RgbaImage>& tiles, int columns);

}  // namespace glyphscan
