#pragma once
// The text as SVG, the vector counterpart of compositing: each glyph a path of our own outline segments
// (lines, quadratic and cubic Beziers, as convert_outline gives them) at its exact pen position, filled
// in the foreground colour over the background, by the outline's own fill rule.
#include <string>
#include <vector>

#include "glyphscan/font/font.hpp"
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

}  // namespace glyphscan
