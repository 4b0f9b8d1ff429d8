#include "glyphscan/glyph.hpp"

#include "glyphscan/raster.hpp"

namespace glyphscan {

GlyphImage render_glyph(Font& font, unsigned glyph, double size_px, const GlyphOptions& options) {
  font.set_pixel_size(size_px);
  const FT_Outline& ft = font.load_outline(glyph, options.hinting);
  const Placement place = fit_canvas(ft, options.margin_px);
  Outline outline;
  convert_outline(ft, place, outline);
  if (options.fill) outline.fill_rule = *options.fill;
  GlyphImage out{GrayImage(place.width, place.height), place.origin.pixels()};
  Renderer().render(outline, options.flattening, out.image);
  return out;
}

GlyphImage render_character(Font& font, char32_t character, double size_px, const GlyphOptions& options) {
  return render_glyph(font, font.glyph_index(character), size_px, options);
}

Outline glyph_outline(Font& font, unsigned glyph, double size_px, Hinting hinting) {
  font.set_pixel_size(size_px);
  const FT_Outline& ft = font.load_outline(glyph, hinting);
  Outline outline;
  convert_outline(ft, Placement{}, outline);  // the pen at the canvas's (0, 0)
  return outline;
}

}  // namespace glyphscan
