// Our rasterization against FreeType's, glyph by glyph (glyphscan::tools: compare, inspect, lint).
#include <cstdio>

#include <glyphscan/tools/compare.hpp>

int main() {
  const glyphscan::Font font = glyphscan::Font::open_default();
  glyphscan::CompareOptions options;
  options.sizes = {16};
  options.glyphs = {font.glyph_index(U'g'), font.glyph_index(U'&')};
  options.truth = true;  // both against the exact coverage too
  const glyphscan::CompareReport report = glyphscan::compare_font(font, options);
  const glyphscan::SizeSummary& at16 = report.sizes[0];
  std::printf("16 px: ours and FreeType at most %d levels apart; from the truth, ours %d, FreeType %d\n",
              at16.stats.max_diff, at16.ours_truth.max_diff, at16.freetype_truth.max_diff);
  return report.failed_glyphs == 0 ? 0 : 1;
}
