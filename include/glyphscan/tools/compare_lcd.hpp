#pragma once
// compare --mode lcd (or lcd-v): our LCD sub-pixels against FreeType's LCD rendering on the same outline
// and grid, and both against the exact coverage of the sub-pixels (filtered alike), glyph by glyph.
#include <functional>
#include <vector>

#include "glyphscan/font/glyph.hpp"
#include "glyphscan/tools/compare.hpp"

namespace glyphscan {

struct LcdCompareOptions {
  std::vector<double> sizes = {8, 12, 16, 24};
  std::vector<unsigned> glyphs;  // empty: every glyph
  LcdOptions lcd;                // its engine is ignored: both engines, and the truth, are rendered
  int jobs = 1;
};

struct LcdSizeSummary {
  double px = 0;
  int glyphs = 0;
  DiffStats ours_freetype, ours_truth, freetype_truth;  // sub-pixels, levels of 255
  unsigned worst_glyph = 0;  // ours against FreeType
};

struct LcdReport {
  std::vector<LcdSizeSummary> sizes;
  int failed_glyphs = 0;
};

LcdReport compare_lcd(const Font& font, const LcdCompareOptions& options,
                      const std::function<void(std::size_t, std::size_t)>& progress = {});
// The report as the JSON object `compare --mode lcd --json` writes (docs/compare.md has the schema).
void lcd_report_json(JsonWriter& j, const Font& font, const LcdCompareOptions& options, const LcdReport& report);

}  // namespace glyphscan
