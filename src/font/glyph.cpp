#include "glyphscan/font/freetype.hpp"
#include "glyphscan/font/glyph.hpp"

#include "glyphscan/raster/raster.hpp"

namespace glyphscan {

GlyphImage GlyphRenderer::render(Font& font, unsigned glyph, double size_px, const GlyphOptions& options) {
  font.set_pixel_size(size_px);
  FT_Outline& ft = font.load_outline(glyph, options.hinting);
  const Rect box = outline_box_px(ft);
  Placement place = fit_canvas(box, options.margin_px);
  if (options.canvas) {
    check_canvas_size(options.canvas->first, options.canvas->second);
    place.width = options.canvas->first;
    place.height = options.canvas->second;
    place.origin = GlyphOrigin::from_pixels(options.origin);
  }
  GlyphImage out{GrayImage(), place.origin.pixels(), {}, font.loaded_metrics().advance_px};
  out.image.resize(place.width, place.height);  // every engine below writes every pixel: no clearing first
  if (ft.n_points > 0) {
    out.ink_box = Rect{out.origin.x + box.x0, out.origin.y + box.y0, out.origin.x + box.x1, out.origin.y + box.y1};
  }
  if (options.engine == Engine::FreeType) {
    freetype_render(font.library(), ft, place.origin, options.fill, out.image, options.freetype_overlap);
    return out;
  }
  if (options.engine == Engine::Truth) {
    convert_outline(ft, place, outline_);
    if (options.fill) outline_.fill_rule = *options.fill;
    render_truth(renderer_, outline_, out.image);
  } else {
    render_outline(renderer_, ft, place, options.flattening, out.image, Overlap::Unknown, options.fill);
  }
  return out;
}

GlyphImage render_glyph(Font& font, unsigned glyph, double size_px, const GlyphOptions& options) {
  GlyphRenderer renderer;
  return renderer.render(font, glyph, size_px, options);
}

std::vector<GlyphImage> render_glyphs(Font& font, std::span<const unsigned> glyphs, double size_px, const GlyphOptions& options) {
  GlyphRenderer renderer;
  std::vector<GlyphImage> out;
  out.reserve(glyphs.size());
  for (unsigned g : glyphs) out.push_back(renderer.render(font, g, size_px, options));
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
