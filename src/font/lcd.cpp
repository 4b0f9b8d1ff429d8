#include "glyphscan/font/lcd.hpp"

#include <vector>

namespace glyphscan {

std::array<std::uint8_t, 5> lcd_filter_weights(LcdFilter filter) {
  switch (filter) {
    case LcdFilter::Default: return {8, 77, 86, 77, 8};
    case LcdFilter::Light: return {0, 85, 86, 85, 0};
    case LcdFilter::None: break;
  }
  return {0, 0, 255, 0, 0};
}

int lcd_padding_64(LcdFilter filter) {
  if (filter == LcdFilter::None) return 0;
  const auto w = lcd_filter_weights(filter);
  return w[0] ? 43 : w[1] ? 22 : 0;
}

Outline subpixel_outline(const Outline& outline, bool vertical) {
  Outline out;
  out.fill_rule = outline.fill_rule;
  append_mapped(out, outline, [vertical](Vec2 p) { return vertical ? Vec2{p.x, 3 * p.y} : Vec2{3 * p.x, p.y}; });
  return out;
}

void apply_lcd_filter(GrayImage& sub, LcdFilter filter, bool vertical) {
  if (filter == LcdFilter::None) return;
  const auto w = lcd_filter_weights(filter);
  const int lines = vertical ? sub.width() : sub.height(), n = vertical ? sub.height() : sub.width();
  if (n < 2) return;
  std::vector<std::uint8_t> in(static_cast<std::size_t>(n));
  for (int line = 0; line < lines; ++line) {
    auto at = [&](int k) -> std::uint8_t& { return vertical ? sub.at(line, k) : sub.at(k, line); };
    for (int k = 0; k < n; ++k) in[k] = at(k);
    // out[k] = (w0 in[k + 2] + w1 in[k + 1] + w2 in[k] + w3 in[k - 1] + w4 in[k - 2]) >> 8, saturated; the
    // sub-pixels past either end count as 0.
    for (int k = 0; k < n; ++k) {
      unsigned sum = 0;
      for (int tap = 0; tap < 5; ++tap) {
        const int from = k + 2 - tap;
        if (from >= 0 && from < n) sum += w[tap] * in[from];
      }
      sum >>= 8;
      at(k) = static_cast<std::uint8_t>(sum > 255 ? 255 : sum);
    }
  }
}

RgbaImage pack_lcd(const GrayImage& sub, bool vertical, bool bgr) {
  const int w = vertical ? sub.width() : sub.width() / 3, h = vertical ? sub.height() / 3 : sub.height();
  RgbaImage out(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t c[3];
      for (int k = 0; k < 3; ++k) c[k] = vertical ? sub.at(x, 3 * y + k) : sub.at(3 * x + k, y);
      out.at(x, y) = bgr ? Rgba{c[2], c[1], c[0], 255} : Rgba{c[0], c[1], c[2], 255};
    }
  return out;
}

}  // namespace glyphscan
