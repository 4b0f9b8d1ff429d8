#pragma once
// The reference engine: FreeType's own smooth (anti-aliased) rasterizer on exactly the same FT_Outline and
// the same pixel grid as our pipeline (canvas W x H, pen at a GlyphOrigin, y down). Used by
// `--engine freetype` and by compare.
#include <optional>

#include "glyphscan/font.hpp"
#include "glyphscan/image.hpp"

namespace glyphscan {

// Renders `outline` (26.6, y up, pen-relative, as Font::load_outline returns it) into `canvas`, which is
// first cleared. `fill` overrides the outline's own fill rule when given. The outline is translated for
// the call and restored afterwards (integer arithmetic, so exactly). Throws Error when FreeType fails.
void freetype_render(FT_Library library, FT_Outline& outline, GlyphOrigin origin, std::optional<FillRule> fill,
                     GrayImage& canvas);

}  // namespace glyphscan
