#pragma once
// The text as SVG, the vector counterpart of compositing: each glyph a path of our own outline segments
// (lines, quadratic and cubic Beziers, as convert_outline gives them) at its exact pen position, filled
// in the foreground colour over the background, by the outline's own fill rule.
#include <string>
#include <vector>

#include "glyphscan/font/font.hpp"
#include "glyphscan/raster/distance.hpp"
#include "glyphscan/text/layout.hpp"
#include "glyphscan/text/options.hpp"

namespace glyphscan {

struct TextSvg {
  std::string svg;
  std::size_t failed_glyphs = 0;  // glyphs that could not be loaded, drawn as .notdef instead
  std::string first_failure;
  std::size_t uncolored_glyphs = 0;  // colour glyphs that could not be painted, drawn from their outlines instead
  std::string first_uncolored;
};
TextSvg text_svg(std::vector<Font>& fonts, const TextLayout& layout, const TextOptions& options);

// The text's signed distance field on the layout's canvas: the distance to the boundary of the union of
// every glyph's outline at its pen position (raster/distance.hpp; glyphs that touch or overlap are one
// region, the non-zero rule), as the whole text's outline. Colour glyphs count by their outlines.
DistanceField text_distance_field(std::vector<Font>& fonts, const TextLayout& layout, const TextOptions& options, double spread_px);

}  // namespace glyphscan
