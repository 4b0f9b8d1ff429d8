#pragma once
// One call from a font to pixels or to our outline, for library users (and the glyph command, and the Python
// module): the pipeline that compare and inspect assemble from Font, fit_canvas, convert_outline and
// Renderer, without FreeType's types.
#include <optional>
#include <span>
#include <vector>

#include "glyphscan/font/font.hpp"
#include "glyphscan/font/lcd.hpp"
#include "glyphscan/raster/distance.hpp"
#include "glyphscan/raster/flatten.hpp"
#include "glyphscan/raster/image.hpp"
#include "glyphscan/raster/outline.hpp"
#include "glyphscan/raster/raster.hpp"

namespace glyphscan {

// Blank pixels around the glyph's box when no canvas is given.
inline constexpr int kGlyphMarginPx = 2;

struct GlyphOptions {
  Engine engine = Engine::Ours;
  Flattening flattening;          // ours: exact to 0.1 px by default
  std::optional<FillRule> fill;   // the outline's own rule unless given
  Hinting hinting = Hinting::None;
  FreeTypeOverlap freetype_overlap = FreeTypeOverlap::Auto;
  int margin_px = kGlyphMarginPx;
  // A canvas of this size with the pen at `origin` (pixels, y down, quantised to 1/64 px), instead of the
  // glyph's box and the margin.
  std::optional<std::pair<int, int>> canvas;
  Vec2 origin;
};

struct GlyphImage {
  GrayImage image;  // the coverage, 0 = no ink
  Vec2 origin;      // where the pen sits on the image: pixels, y down (the baseline is at origin.y)
  Rect ink_box;     // the outline's control box on the image (pixels, y down); empty for an empty glyph
  double advance = 0;  // the pen's horizontal advance, pixels (unrounded unless hinted)
};

// The glyph at `size_px` (pixels per em). Sets the font's pixel size. Throws Error for a glyph index the
// font does not have or cannot load, or a canvas past the limits.
GlyphImage render_glyph(Font& font, unsigned glyph, double size_px, const GlyphOptions& options = {});

// render_glyph with its scratch (our outline, polygons and cells) kept between calls, for many glyphs:
// the same pixels, with no allocation per glyph but the image returned. Not thread-safe; one per thread.
class GlyphRenderer {
 public:
  GlyphImage render(Font& font, unsigned glyph, double size_px, const GlyphOptions& options = {});

 private:
  Outline outline_;  // the truth's
  Renderer renderer_;
};

// The glyphs at one size, in order, through one GlyphRenderer (a whole font for render_many, bench's
// batch column). Throws as render_glyph does, at the first glyph that fails.
std::vector<GlyphImage> render_glyphs(Font& font, std::span<const unsigned> glyphs, double size_px, const GlyphOptions& options = {});
// The same for the glyph the font maps `character` to (its .notdef when it maps none).
GlyphImage render_character(Font& font, char32_t character, double size_px, const GlyphOptions& options = {});

// A glyph's signed distance field at `size_px`, on FreeType's sdf grid: the glyph's pixel box grown by
// ceil(spread) pixels on every side (glyphscan/raster/distance.hpp has the field and the byte mapping).
// Engine::Ours is the exact field; Engine::FreeType is FreeType's sdf renderer (FT_RENDER_MODE_SDF, whose
// spread is a whole number of pixels), its bytes decoded by sdf_distance. Throws Error for Engine::Truth
// (ours is exact), a spread out of range, or a glyph the font cannot load.
struct GlyphField {
  DistanceField field;
  GrayImage bytes;  // FreeType's 8-bit form: 128 at the edge, more inside
  Vec2 origin;      // where the pen sits on the field: pixels, y down
};
GlyphField render_glyph_sdf(Font& font, unsigned glyph, double size_px, double spread_px, Engine engine = Engine::Ours,
                            Hinting hinting = Hinting::None);

// A glyph rendered for an LCD's sub-pixels, as FT_RENDER_MODE_LCD (LCD_V: vertical) renders it, on
// FreeType's grid: the glyph's control box grown by the filter's reach across the sub-pixels
// (lcd_padding_64) and rounded out to whole pixels. Ours is the exact coverage of each sub-pixel (the
// outline three times wider, or taller, through our filler; Engine::Truth on chords of kTruthTolerancePx),
// then FreeType's filter (font/lcd.hpp); Engine::FreeType is FreeType's own LCD rendering.
struct LcdOptions {
  bool vertical = false;  // LCD_V: sub-pixels stacked top to bottom
  LcdFilter filter = LcdFilter::Default;
  bool bgr = false;       // the panel's order: blue first
  Engine engine = Engine::Ours;
  Flattening flattening;  // ours
  Hinting hinting = Hinting::None;
};
struct LcdGlyph {
  GrayImage subpixels;  // filtered: 3W x H (3H tall for vertical), 0 = no ink
  RgbaImage image;      // W x H, each pixel's three sub-pixels as red, green, blue (or blue, green, red), opaque
  Vec2 origin;          // where the pen sits on the image: pixels, y down
};
LcdGlyph render_glyph_lcd(Font& font, unsigned glyph, double size_px, const LcdOptions& options = {});

// The glyph's outline at `size_px`: our segments in pixels, y down, the pen at (0, 0).
Outline glyph_outline(Font& font, unsigned glyph, double size_px, Hinting hinting = Hinting::None);

}  // namespace glyphscan
