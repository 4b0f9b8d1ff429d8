#pragma once
// COLR v1 (private to the paint stage), read by glyphscan itself: Debian 12's FreeType 2.12.1 has no COLR v1
// paint service (FT_Get_Color_Glyph_Paint finds no paint in any font). The paint graph of a glyph is read
// from the COLR table with every offset and length checked, and evaluated on a canvas of pixels in
// premultiplied floating point: glyph paints clip through our own filler (the outline transformed into the
// canvas, then filled exactly); linear, two-point conical radial and sweep gradients are evaluated at each
// pixel centre through the inverse transform, with their extend modes; transforms compose; composites
// combine by the Porter-Duff operators and the W3C blend modes. Variable paints take their default values.
// Depth and work are bounded for hostile fonts (cycles through PaintColrGlyph, deep nesting).
#include <ft2build.h>
#include FT_COLOR_H

#include <optional>
#include <string>

#include "glyphscan/font/font.hpp"
#include "glyphscan/font/freetype.hpp"
#include "glyphscan/font/paint.hpp"
#include "glyphscan/raster/error.hpp"
#include "glyphscan/raster/geometry.hpp"

namespace glyphscan {

inline constexpr int kMaxPaintDepth = 64;
inline constexpr long kMaxPaintNodes = 4096;
inline constexpr long kMaxPaintPixels = long{1} << 27;      // canvas pixels over all the nodes of one glyph
inline constexpr long kMaxPaintLivePixels = long{1} << 22;  // canvas pixels times depth: the surfaces held at once (256 MB at most)

// The error of a colour glyph refused by a limit or a fault: "font 'F': glyph N's <what>: not drawn".
Error colour_glyph_refused(const Font& font, unsigned glyph, const std::string& what);

// The font's CPAL palette `index` (COLR v0 and v1 both colour from it): the entry's colour, or nullopt for
// an index past the palette (and for 0xFFFF, the foreground). Throws Error for a palette the font lacks.
class Palette {
 public:
  Palette(Font& font, int index);
  std::optional<Rgba> at(unsigned entry) const;

 private:
  FT_Color* colors_ = nullptr;
  unsigned entries_ = 0;
};

// Whether the font's COLR table gives the glyph a v1 paint graph.
bool has_colr_v1(const Font& font, unsigned glyph);
// The glyph's COLR v1 form at the font's size, the pen at `phase`; nullopt when it has none.
std::optional<ColorGlyph> paint_colr_v1(Font& font, unsigned glyph, Vec2 phase, const PaintOptions& options);

}  // namespace glyphscan
