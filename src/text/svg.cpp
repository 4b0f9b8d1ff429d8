#include "glyphscan/font/freetype.hpp"
#include "glyphscan/text/svg.hpp"

#include <cmath>

#include "glyphscan/font/draw.hpp"
#include "glyphscan/font/paint.hpp"
#include "glyphscan/raster/error.hpp"
#include "glyphscan/text/composite.hpp"

namespace glyphscan {

TextSvg text_svg(std::vector<Font>& fonts, const TextLayout& layout, const TextOptions& o) {
  TextSvg out;
  Scene scene(layout.width, layout.height, o.bg);
  for (Font& f : fonts) f.set_pixel_size(o.size_px);
  const PaintOptions paint = paint_options(o);
  for (const PlacedGlyph& g : layout.glyphs) {
    Font& font = fonts[g.font];
    const Placement place{layout.width, layout.height, GlyphOrigin::from_pixels({g.x, g.y})};
    auto fill = [&](unsigned glyph, Rgba color) {
      const FT_Outline& ft = text_outline(font, glyph, o, g.rotated);
      if (ft.n_points == 0) return;
      Outline outline;
      convert_outline(ft, place, outline);
      scene.fill(std::move(outline), color);
    };
    auto add = [&](unsigned glyph) {
      // Colour glyphs: COLR layers as paths in their colours, colour bitmaps as embedded PNG pictures.
      if (const std::vector<ColorLayer> layers = font.has_color() ? color_layers(font, glyph, o.palette) : std::vector<ColorLayer>{};
          !layers.empty()) {
        for (const ColorLayer& l : layers) fill(l.glyph, l.color.value_or(o.fg));
        return;
      }
      const double ix = std::floor(g.x), iy = std::floor(g.y);
      if (const auto bitmap = has_color_glyph(font, glyph) ? painted_or_outline(font, glyph, {g.x - ix, g.y - iy}, paint,
                                                                                 out.uncolored_glyphs, out.first_uncolored)
                                                           : std::nullopt) {
        scene.image(static_cast<int>(ix) + bitmap->left, static_cast<int>(iy) + bitmap->top, unpremultiplied(bitmap->pixels));
        return;
      }
      if (!font.has_outlines()) return;  // a colour-bitmap font's glyph without a bitmap (a space)
      fill(glyph, o.fg);
    };
    try {  // as in compositing: a glyph that cannot be loaded becomes .notdef, and the caller warns
      add(g.glyph);
    } catch (const Error& e) {
      if (out.failed_glyphs++ == 0) out.first_failure = e.what();
      try {
        if (g.glyph != 0) add(0);
      } catch (const Error&) {
      }
    }
  }
  out.svg = scene.svg();
  return out;
}

}  // namespace glyphscan
