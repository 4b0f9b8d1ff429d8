#pragma once
// The reference engine: FreeType's own smooth (anti-aliased) rasterizer on exactly the same FT_Outline and
// the same pixel grid as our pipeline (canvas W x H, pen at a GlyphOrigin, y down). Used by
// `--engine freetype` and by compare.
#include <optional>

#include "glyphscan/font/font.hpp"
#include "glyphscan/raster/image.hpp"

namespace glyphscan {

// How FreeType treats overlapping contours. Auto is what applications get from FT_Render_Glyph: glyphs
// whose outline carries FT_OUTLINE_OVERLAP (TrueType's OVERLAP_SIMPLE / OVERLAP_COMPOUND flags) are
// rendered 4x4 oversampled, each sub-pixel row still accumulated and clamped, and averaged; others
// plainly. Off is always plain FT_Outline_Render (overlaps counted twice and clamped); Force always 4x4.
enum class FreeTypeOverlap { Auto, Off, Force };
// "auto", "off", "force", as the command line spells them.
const char* name_of(FreeTypeOverlap mode);

// Renders `outline` (26.6, y up, pen-relative, as Font::load_outline returns it) into `canvas`, which is
// first cleared. `fill` overrides the outline's own fill rule when given. The outline is translated (and,
// oversampled, scaled) for the call and restored afterwards (integer arithmetic, so exactly). Throws
// Error when FreeType fails, or when the 4x4 path's canvas is wider than FreeType's spans reach.
void freetype_render(FT_Library library, FT_Outline& outline, GlyphOrigin origin, std::optional<FillRule> fill,
                     GrayImage& canvas, FreeTypeOverlap overlap = FreeTypeOverlap::Auto);

}  // namespace glyphscan
