// Fuzz target (a): font bytes -> open, the first glyphs through both engines at two sizes, their colour forms
// (COLR v0 and v1, colour bitmaps), inspect, lint, and info's own table readers (name, directory, STAT).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "glyphscan/font/freetype.hpp"
#include "glyphscan/font/paint.hpp"
#include "glyphscan/raster/error.hpp"
#include "glyphscan/tools/compare.hpp"
#include "glyphscan/tools/inspect.hpp"
#include "glyphscan/tools/lint.hpp"
#include "text/sfnt_tables.hpp"

using namespace glyphscan;

namespace {
constexpr int kMaxGlyphs = 12;
constexpr double kSizes[] = {9, 37};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto bytes = std::make_shared<const std::vector<std::uint8_t>>(data, data + size);
  try {
    Font font = Font::from_memory(bytes, "fuzz");
    (void)sfnt::name_records(font.face());
    (void)sfnt::table_directory(font.bytes(), font.face_index(), font.face());
    (void)sfnt::read_stat(font.face());
    CompareOptions options;
    GlyphRender render;
    const int glyphs = std::min(font.num_glyphs(), kMaxGlyphs);
    for (double px : kSizes) {
      try {
        font.set_pixel_size(px);
      } catch (const Error&) {
        continue;
      }
      for (int g = 0; g < glyphs; ++g) {
        try {
          FT_Outline& ft = font.load_outline(static_cast<unsigned>(g));
          const Placement place = compare_placement(ft, 0, 1);
          render_glyph_both(font, ft, place, options, render);
          (void)diff_stats(render.ours, render.freetype);
          if (font.has_color()) (void)paint_color_glyph(font, static_cast<unsigned>(g), {0.25, 0.5}, PaintOptions{});
        } catch (const Error&) {
        }
      }
    }
    for (int g = 0; g < std::min(glyphs, 4); ++g) {
      try {
        const GlyphInfo info = inspect_glyph(font, static_cast<unsigned>(g), 20, Hinting::None, kDefaultTolerancePx);
        (void)inspect_json(info);
        (void)lint_glyph(font, static_cast<unsigned>(g), {});
      } catch (const Error&) {
      }
    }
  } catch (const Error&) {
  }
  return 0;
}
