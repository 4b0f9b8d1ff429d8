#pragma once
// Compositing: every glyph rasterized once per (font, glyph, sub-pixel phase) through our pipeline (or
// FreeType's), their coverages united on the canvas, and the colour of every coverage level blended once.
#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "glyphscan/font/font.hpp"
#include "glyphscan/font/paint.hpp"
#include "glyphscan/raster/image.hpp"
#include "glyphscan/text/layout.hpp"
#include "glyphscan/text/options.hpp"

namespace glyphscan {

// The rendered text as coverage plus the colour of every coverage level: fg over bg, blended once per
// level. That is exactly a 256-colour palette image, which is how the CLI writes it (1 byte per pixel).
struct TextImage {
  GrayImage coverage;             // the ink, 0 = none
  std::array<Rgba, 256> palette;  // colour of each coverage level
  RgbaImage color;                // colour glyphs, premultiplied, over the rest; empty when the text has none
  std::size_t rasterized = 0;     // distinct (font, glyph, phase) rendered: the cache's misses
  double rasterize_ms = 0;        // time the engine (ours or FreeType) took for them, glyph loading excluded
  std::size_t failed_glyphs = 0;  // glyphs that could not be loaded or drawn, drawn as .notdef instead
  std::string first_failure;      // the first one's error
  std::size_t uncolored_glyphs = 0;  // colour glyphs that could not be painted, drawn from their outlines instead
  std::string first_uncolored;       // the first one's error
  RgbaImage to_rgba() const;  // the whole picture, straight alpha
};
// Stem darkening (--darken), after FreeType's CFF engine: a stem of `stem_px` pixels is darkened by this
// many pixels in all (0.4 up to half a pixel, 0.275 from 1 to 1.667 px, none from 2.333 px, linear between),
// so that text blended in linear light is not thin at small sizes.
double stem_darkening_px(double stem_px);
// The outline grown by that amount (half on each side) for the font's dominant stems at `size_px`: the
// vertical ones taken as 75/1000 em and the horizontal ones as 110/1000 em, the CFF engine's defaults
// when a font has no StdVW. The advance is not changed.
void darken_outline(FT_Outline_& outline, double size_px);

// A glyph's outline as a text draws it: loaded at the font's size with the options' hinting, darkened
// with --darken, and turned a quarter clockwise when `rotated` (sideways in vertical text).
FT_Outline_& text_outline(Font& font, unsigned glyph, const TextOptions& options, bool rotated);

// The bytes of colour glyph images a text keeps for reuse (each distinct glyph and phase); past it they are
// painted each time they are placed.
inline constexpr std::size_t kMaxCachedColorBytes = std::size_t{256} << 20;

// The options colour glyphs are painted with in a text: its foreground, palette, hinting and flattening.
PaintOptions paint_options(const TextOptions& options);
// paint_color_glyph, except that a colour glyph that cannot be painted (a corrupt bitmap, a paint past the
// limits) in a font with outlines gives nullopt, so that its outline is drawn, and is counted in
// `uncolored` (`first` its error); without outlines the Error is thrown on.
std::optional<ColorGlyph> painted_or_outline(Font& font, unsigned glyph, Vec2 phase, const PaintOptions& paint, std::size_t& uncolored,
                                             std::string& first);

TextImage render_text(std::vector<Font>& fonts, const TextLayout& layout, const TextOptions& options);

// Text to an image in one call: `utf8` (invalid bytes read as U+FFFD) laid out with `fonts` (each character
// from the first font that has it) and rendered; TextImage::to_rgba() gives the picture. `fonts` gets the
// bundled font when it is empty. For fonts found by family or for the system's fallback, see fonts.hpp.
TextImage render_text(std::string_view utf8, std::vector<Font>& fonts, const TextOptions& options = {});

}  // namespace glyphscan
