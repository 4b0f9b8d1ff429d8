#pragma once
// compare --mode sdf: FreeType's sdf renderer (FT_RENDER_MODE_SDF) against the exact distance field
// (raster/distance.hpp) on the same outline, grid and spread, glyph by glyph and size by size.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "glyphscan/font/font.hpp"
#include "glyphscan/raster/distance.hpp"
#include "glyphscan/raster/image.hpp"

namespace glyphscan {

class JsonWriter;

struct SdfCompareOptions {
  std::vector<double> sizes = {16, 32};
  std::vector<unsigned> glyphs;  // empty: every glyph
  int spread_px = 8;             // FreeType's spread is whole pixels
  Hinting hinting = Hinting::None;
  int jobs = 1;
};

// One glyph at one size. Errors are in pixels, over the pixels within the spread of the exact boundary;
// FreeType's bytes are read as the middle of the distances each stands for (sdf_distance).
struct SdfGlyphComparison {
  unsigned glyph = 0;
  double px = 0;
  double freetype_max_px = 0, freetype_mean_px = 0;  // FreeType's field against the exact one
  double ours_max_px = 0;       // our bytes against the exact field: their rounding alone, within a step
  std::int64_t pixels = 0;      // within the spread
  std::int64_t sign_errors = 0;  // FreeType's byte on the wrong side of 128 where the exact field is a step or more from the edge
  double ours_ms = 0, freetype_ms = 0;
  std::string error;            // non-empty when the glyph could not be measured; left out of the figures
};

struct SdfSizeSummary {
  double px = 0;
  int glyphs = 0;
  double freetype_max_px = 0, freetype_mean_px = 0, ours_max_px = 0;
  std::int64_t sign_errors = 0;
  int glyphs_with_sign_errors = 0;
  unsigned worst_glyph = 0;  // FreeType's largest error
  double ours_ms = 0, freetype_ms = 0;  // summed over the glyphs (one thread's time each)
};

struct SdfReport {
  std::vector<SdfGlyphComparison> glyphs;  // size-major
  std::vector<SdfSizeSummary> sizes;
  int failed_glyphs = 0;
};

SdfReport compare_sdf(const Font& font, const SdfCompareOptions& options,
                      const std::function<void(std::size_t, std::size_t)>& progress = {});
// The field drawn `scale` times larger, sampled bilinearly: inside blue and outside sand, shading with the
// distance, an iso-line at every whole pixel of distance and the edge (0) in black.
RgbaImage iso_line_picture(const DistanceField& field, int scale);
// The report as a page to open in a browser: the figures per size, then the `worst` glyphs (FreeType's
// largest error first), each with the exact field, FreeType's and their difference as iso-line pictures.
// The fields are made again for the page, one glyph at a time.
std::string sdf_compare_html(Font& font, const SdfCompareOptions& options, const SdfReport& report, int worst, const std::string& command);
// The report as the JSON object `compare --mode sdf --json` writes (docs/compare.md has the schema).
void sdf_report_json(JsonWriter& j, const Font& font, const SdfCompareOptions& options, const SdfReport& report);

}  // namespace glyphscan
