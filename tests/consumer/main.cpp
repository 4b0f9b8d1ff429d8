// Renders 'g' from the installed library's built-in font and checks that some ink came out.
#include <glyphscan/font.hpp>
#include <glyphscan/raster.hpp>

int main() {
  glyphscan::Font font = glyphscan::Font::open_default();
  font.set_pixel_size(24);
  FT_Outline& ft = font.load_outline(font.glyph_index(U'g'));
  const glyphscan::Placement place = glyphscan::fit_canvas(ft, 1);
  glyphscan::Outline outline;
  glyphscan::convert_outline(ft, place, outline);
  glyphscan::GrayImage image(place.width, place.height);
  glyphscan::Renderer().render(outline, 0.01, image);
  int ink = 0;
  for (auto v : image.pixels()) ink += v;
  return ink > 0 ? 0 : 1;
}
