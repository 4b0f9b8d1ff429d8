#pragma once
// The text as one shape: every glyph's outline at its pen position, united (glyphs that touch or overlap
// are one region, the non-zero rule), for what is computed on the whole text at once rather than glyph by
// glyph: its signed distance field, and its rendering for an LCD's sub-pixels. Colour glyphs count by their
// outlines.
#include <vector>

#include "glyphscan/font/font.hpp"
#include "glyphscan/font/lcd.hpp"
#include "glyphscan/raster/distance.hpp"
#include "glyphscan/raster/image.hpp"
#include "glyphscan/raster/outline.hpp"
#include "glyphscan/text/layout.hpp"
#include "glyphscan/text/options.hpp"

namespace glyphscan {

// The outline of the whole text on the layout's canvas (pixels, y down).
Outline text_outline_union(std::vector<Font>& fonts, const TextLayout& layout, const TextOptions& options);

// The text's signed distance field on the layout's canvas (raster/distance.hpp).
DistanceField text_distance_field(std::vector<Font>& fonts, const TextLayout& layout, const TextOptions& options, double spread_px);

// The text for an LCD panel (font/lcd.hpp): the exact coverage of each sub-pixel of the whole text's
// outline, FreeType's filter, then options.fg over options.bg per sub-pixel, blended as options.blend says.
// The background must be opaque: sub-pixel colour over an unknown backdrop has no meaning (Error).
RgbaImage text_lcd(std::vector<Font>& fonts, const TextLayout& layout, const TextOptions& options, LcdFilter filter, bool vertical, bool bgr);

}  // namespace glyphscan
