#pragma once
// The FreeType bridge: the one glyphscan header that includes FreeType's, for programs that hold FreeType's
// outline themselves (Font::load_outline) and for glyphscan's own tools.
//
// convert_outline() is the one place in glyphscan that knows FreeType's 26.6 fixed point and its y-up
// axis: it turns FreeType's outline into our Outline in pixel space (y down), placed at a GlyphOrigin.
// flatten_outline() walks the points the same way (src/font/outline_walk.hpp, shared) and flattens each
// segment as it is found, for the render paths that need no Outline. freetype_render() is the reference
// engine: FreeType's own smooth rasterizer on exactly the same outline and pixel grid as our pipeline.
#include <optional>

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H

#include "glyphscan/font/font.hpp"
#include "glyphscan/font/lcd.hpp"
#include "glyphscan/raster/image.hpp"
#include "glyphscan/raster/raster.hpp"

namespace glyphscan {

// The canvas frame both engines work in: 26.6, y up from the canvas's bottom edge, so a FreeType outline
// is translated by this offset before it is decomposed or rasterized. Decomposing in one frame matters:
// FreeType computes implied on-curve points as integer halves truncated toward zero, which depends on
// the sign of the coordinates, and a 1/64 px difference there can change FreeType's flattening.
FT_Vector canvas_frame_offset(GlyphOrigin origin, int canvas_height);

// FreeType outline (26.6, y up, relative to the pen) -> our Outline in pixels, y down, on the canvas
// `place` (pen at place.origin); the fill rule follows FT_OUTLINE_EVEN_ODD_FILL. `out` is cleared first
// and its storage reused. The segments are exactly those FT_Outline_Decompose gives for the outline
// translated into the canvas frame (tests/test_font.cpp checks it on every glyph), without the callbacks
// or the translation. Throws Error for tags or contour ends FreeType would refuse, or past the points.
void convert_outline(const FT_Outline& ft, const Placement& place, Outline& out);
// The fill rule convert_outline gives: FT_OUTLINE_EVEN_ODD_FILL's.
FillRule fill_rule_of(const FT_Outline& ft);
// convert_outline and flatten (flatten.hpp) in one pass, FreeType's points straight to polygons with no
// Outline between them: the same polygons, bit for bit (tests/test_flatten.cpp), for the pipeline's hot
// path (src/font/font.cpp). Throws as both do.
void flatten_outline(const FT_Outline& ft, const Placement& place, const Flattening& how, Polygons& out);
// Our pipeline on a FreeType outline: flatten_outline into the renderer's scratch, then Renderer::render with
// the outline's fill rule (or `rule`) and what is `known` of its overlaps.
void render_outline(Renderer& renderer, const FT_Outline& ft, const Placement& place, const Flattening& how, GrayImage& canvas,
                    Overlap known = Overlap::Unknown, std::optional<FillRule> rule = std::nullopt);

// Control box of a FreeType outline in pixels relative to the pen, y down.
Rect outline_box_px(const FT_Outline& ft);
// The glyph's pixel box (its control box rounded out to whole pixels, the pen at a whole pixel) with
// `margin_px` blank pixels around it; an empty outline gives a margin-only canvas with the pen in it.
Placement fit_canvas(const FT_Outline& ft, int margin_px);

// Renders `outline` (26.6, y up, pen-relative, as Font::load_outline returns it) into `canvas`, which is
// first cleared. `fill` overrides the outline's own fill rule when given. The outline is translated (and,
// oversampled, scaled) for the call and restored afterwards (integer arithmetic, so exactly). Throws
// Error when FreeType fails, or when the 4x4 path's canvas is wider than FreeType's spans reach.
void freetype_render(FT_Library library, FT_Outline& outline, GlyphOrigin origin, std::optional<FillRule> fill,
                     GrayImage& canvas, FreeTypeOverlap overlap = FreeTypeOverlap::Auto);

// FreeType's sdf renderer (FT_RENDER_MODE_SDF, `spread_px` from 2 to 32) on the glyph last loaded into the
// font's slot (Font::load_outline: the outline is consumed), checked to come out on `place`: the glyph's
// pixel box grown by the spread (fit_canvas with the spread as margin). Throws Error when FreeType fails
// or its bitmap lies elsewhere.
GrayImage freetype_sdf(Font& font, int spread_px, const Placement& place);
// FreeType's LCD rendering (FT_RENDER_MODE_LCD, or LCD_V, with FT_Library_SetLcdFilter) of the glyph last
// loaded into the font's slot (consumed), checked to come out on `place` (in whole pixels: the bitmap is
// three times as wide, or as tall): its sub-pixels, filtered.
GrayImage freetype_lcd(Font& font, LcdFilter filter, bool vertical, const Placement& place);

}  // namespace glyphscan
