#include "glyphscan/font/freetype.hpp"
#include "glyphscan/font/glyph.hpp"

#include <cmath>
#include <string>

#include "glyphscan/raster/error.hpp"
#include "glyphscan/raster/names.hpp"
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

GlyphField render_glyph_sdf(Font& font, unsigned glyph, double size_px, double spread_px, Engine engine, Hinting hinting) {
  if (engine == Engine::Truth) throw Error("a distance field's engine is ours (the exact field) or freetype: truth is ours");
  check_spread(spread_px);
  font.set_pixel_size(size_px);
  FT_Outline& ft = font.load_outline(glyph, hinting);
  const Placement place = fit_canvas(outline_box_px(ft), static_cast<int>(std::ceil(spread_px)));
  GlyphField out;
  out.origin = place.origin.pixels();
  if (engine == Engine::FreeType) {
    if (spread_px != std::floor(spread_px)) throw Error("FreeType's sdf renderer takes a whole number of pixels as its spread, not " + exact_number(spread_px));
    out.bytes = freetype_sdf(font, static_cast<int>(spread_px), place);
    out.field = DistanceField{place.width, place.height, spread_px, std::vector<float>(out.bytes.pixels().size())};
    for (std::size_t i = 0; i < out.field.distances.size(); ++i)
      out.field.distances[i] = static_cast<float>(sdf_distance(out.bytes.pixels()[i], spread_px));
    return out;
  }
  Outline outline;
  convert_outline(ft, place, outline);
  out.field = signed_distance(outline, place.width, place.height, spread_px);
  out.bytes = sdf_bytes(out.field);
  return out;
}

LcdGlyph render_glyph_lcd(Font& font, unsigned glyph, double size_px, const LcdOptions& options) {
  font.set_pixel_size(size_px);
  FT_Outline& ft = font.load_outline(glyph, options.hinting);
  Rect box = outline_box_px(ft);
  const double pad = lcd_padding_64(options.filter) / 64.0;
  if (!box.empty()) {
    if (options.vertical) {
      box.y0 -= pad;
      box.y1 += pad;
    } else {
      box.x0 -= pad;
      box.x1 += pad;
    }
  }
  const Placement place = fit_canvas(box, 0);
  LcdGlyph out;
  out.origin = place.origin.pixels();
  const int sub_w = options.vertical ? place.width : 3 * place.width, sub_h = options.vertical ? 3 * place.height : place.height;
  check_canvas_size(sub_w, sub_h);
  if (options.engine == Engine::FreeType) {
    out.subpixels = freetype_lcd(font, options.filter, options.vertical, place);
  } else {
    Outline outline;
    convert_outline(ft, place, outline);
    Outline sub = subpixel_outline(outline, options.vertical);
    out.subpixels.resize(sub_w, sub_h);
    Renderer renderer;
    if (options.engine == Engine::Truth)
      render_truth(renderer, sub, out.subpixels);
    else
      renderer.render(sub, options.flattening, out.subpixels);
    apply_lcd_filter(out.subpixels, options.filter, options.vertical);
  }
  out.image = pack_lcd(out.subpixels, options.vertical, options.bgr);
  return out;
}

Outline glyph_outline(Font& font, unsigned glyph, double size_px, Hinting hinting) {
  font.set_pixel_size(size_px);
  const FT_Outline& ft = font.load_outline(glyph, hinting);
  Outline outline;
  convert_outline(ft, Placement{}, outline);  // the pen at the canvas's (0, 0)
  return outline;
}

}  // namespace glyphscan
