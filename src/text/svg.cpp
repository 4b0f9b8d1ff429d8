#include "glyphscan/text/svg.hpp"

#include "glyphscan/draw.hpp"
#include "glyphscan/error.hpp"
#include "glyphscan/text/composite.hpp"

namespace glyphscan {

TextSvg text_svg(std::vector<Font>& fonts, const TextLayout& layout, const TextOptions& o) {
  TextSvg out;
  Scene scene(layout.width, layout.height, o.bg);
  for (Font& f : fonts) f.set_pixel_size(o.size_px);
  for (const PlacedGlyph& g : layout.glyphs) {
    const Placement place{layout.width, layout.height, GlyphOrigin::from_pixels({g.x, g.y})};
    auto add = [&](unsigned glyph) {
      const FT_Outline& ft = text_outline(fonts[g.font], glyph, o, g.rotated);
      if (ft.n_points == 0) return;
      Outline outline;
      convert_outline(ft, place, outline);
      scene.fill(std::move(outline), o.fg);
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
