// A line of text to a PNG (glyphscan::text: HarfBuzz, FriBiDi, ICU, fontconfig as well).
#include <glyphscan/font/png.hpp>
#include <glyphscan/text.hpp>

int main() {
  std::vector<glyphscan::Font> fonts;  // empty: the bundled font; Font::open("...") for others, in order
  glyphscan::TextOptions options;
  options.size_px = 32;
  const glyphscan::TextImage text = glyphscan::render_text("Hello, world!", fonts, options);
  glyphscan::write_png("hello.png", text.to_rgba());
  return text.coverage.width() > 0 ? 0 : 1;
}
