#pragma once
// One call from a font to pixels or to our outline, for library users: the pipeline glyph, compare and
// inspect assemble from Font, fit_canvas, convert_outline and Renderer, without FreeType's types.
#include <optional>

#include "glyphscan/flatten.hpp"
#include "glyphscan/font.hpp"
#include "glyphscan/image.hpp"
#include "glyphscan/outline.hpp"

namespace glyphscan {

struct GlyphOptions {
  Flattening flattening;          // exact to 0.1 px by default
  std::optional<FillRule> fill;   // the outline's own rule unless given
  Hinting hinting = Hinting::None;
  int margin_px = 1;              // blank pixels around the glyph's box
};

struct GlyphImage {
  GrayImage image;  // the exact coverage, 0 = no ink; the glyph's pixel box and the margin
  Vec2 origin;      // where the pen sits on the image: pixels, y down (the baseline is at origin.y)
};

// The glyph at `size_px` (pixels per em) through our flattening and filler. Sets the font's pixel size.
// Throws Error for a glyph index the font does not have or cannot load.
GlyphImage render_glyph(Font& font, unsigned glyph, double size_px, const GlyphOptions& options = {});
// The same for the glyph the font maps `character` to (its .notdef when it maps none).
GlyphImage render_character(Font& font, char32_t character, double size_px, const GlyphOptions& options = {});

// The glyph's outline at `size_px`: our segments in pixels, y down, the pen at (0, 0).
Outline glyph_outline(Font& font, unsigned glyph, double size_px, Hinting hinting = Hinting::None);

}  // namespace glyphscan
