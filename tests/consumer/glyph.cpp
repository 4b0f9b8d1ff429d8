// One glyph to a PNG (glyphscan::font: FreeType, libpng, zlib).
#include <glyphscan/font/glyph.hpp>
#include <glyphscan/font/png.hpp>

int main() {
  glyphscan::Font font = glyphscan::Font::open_default();  // or Font::open("/path/to/font.ttf")
  const glyphscan::GlyphImage g = glyphscan::render_character(font, U'g', 48);
  glyphscan::write_png("g.png", g.image);  // 0 = no ink, 255 = covered; g.origin is the pen on the image

  const glyphscan::Outline outline = glyphscan::glyph_outline(font, font.glyph_index(U'g'), 48);
  return g.image.width() > 0 && !outline.empty() ? 0 : 1;
}
