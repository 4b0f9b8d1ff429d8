#include "glyphscan/text/whole_text.hpp"

#include <cmath>

#include "glyphscan/font/color.hpp"
#include "glyphscan/font/freetype.hpp"
#include "glyphscan/raster/error.hpp"
#include "glyphscan/raster/raster.hpp"
#include "glyphscan/text/composite.hpp"

namespace glyphscan {

Outline text_outline_union(std::vector<Font>& fonts, const TextLayout& layout, const TextOptions& o) {
  for (Font& f : fonts) f.set_pixel_size(o.size_px);
  Outline all, glyph;
  for (const PlacedGlyph& g : layout.glyphs) {
    if (!fonts[g.font].has_outlines()) continue;
    const FT_Outline& ft = text_outline(fonts[g.font], g.glyph, o, g.rotated);
    if (ft.n_points == 0) continue;
    convert_outline(ft, Placement{layout.width, layout.height, GlyphOrigin::from_pixels({g.x, g.y})}, glyph);
    append_mapped(all, glyph, [](Vec2 p) { return p; });
  }
  return all;
}

DistanceField text_distance_field(std::vector<Font>& fonts, const TextLayout& layout, const TextOptions& o, double spread_px) {
  return signed_distance(text_outline_union(fonts, layout, o), layout.width, layout.height, spread_px);
}

RgbaImage text_lcd(std::vector<Font>& fonts, const TextLayout& layout, const TextOptions& o, LcdFilter filter, bool vertical, bool bgr) {
  if (o.bg.a != 255)
    throw Error("LCD text needs an opaque background: its sub-pixels' colours over an unknown backdrop mean nothing (give --bg a colour)");
  const Outline text = text_outline_union(fonts, layout, o);
  const Outline tripled = subpixel_outline(text, vertical);
  const int w = vertical ? layout.width : 3 * layout.width, h = vertical ? 3 * layout.height : layout.height;
  check_canvas_size(w, h);
  GrayImage sub(w, h);
  Renderer().render(tripled, o.flattening, sub);
  apply_lcd_filter(sub, filter, vertical);
  const RgbaImage coverage = pack_lcd(sub, vertical, bgr);  // each channel its sub-pixel's coverage
  RgbaImage out(layout.width, layout.height);
  const double alpha = o.fg.a / 255.0;
  auto blend = [&](std::uint8_t fg, std::uint8_t bg, std::uint8_t cover) {
    const double a = alpha * cover / 255.0;
    if (o.blend == Blend::Linear)
      return static_cast<std::uint8_t>(std::lround(255 * linear_to_srgb(srgb_to_linear(fg / 255.0) * a + srgb_to_linear(bg / 255.0) * (1 - a))));
    return static_cast<std::uint8_t>(std::lround(fg * a + bg * (1 - a)));
  };
  for (int y = 0; y < layout.height; ++y)
    for (int x = 0; x < layout.width; ++x) {
      const Rgba c = coverage.at(x, y);
      out.at(x, y) = Rgba{blend(o.fg.r, o.bg.r, c.r), blend(o.fg.g, o.bg.g, c.g), blend(o.fg.b, o.bg.b, c.b), 255};
    }
  return out;
}

}  // namespace glyphscan
