// The host's program: one glyph of the bundled font through glyphscan's public path, its ink counted.
#include <cstdio>

#include "glyphscan/font/glyph.hpp"

int main() {
  glyphscan::Font font = glyphscan::Font::open_default();
  const glyphscan::GlyphImage g = glyphscan::render_glyph(font, font.glyph_index(U'g'), 32);
  long ink = 0;
  for (std::uint8_t v : g.image.pixels()) ink += v;
  std::printf("g at 32 px: %dx%d, ink %ld\n", g.image.width(), g.image.height(), ink);
  return ink > 0 ? 0 : 1;
}
