#include "glyphscan/font/color.hpp"

#include <cctype>
#include <cmath>

#include "glyphscan/raster/error.hpp"

namespace glyphscan {

Rgba parse_color(const std::string& text) {
  if (text == "none") return {0, 0, 0, 0};
  auto bad = [&] { return Error("colour '" + text + "' is not #rgb, #rrggbb, #rrggbbaa or none"); };
  if (text.empty() || text[0] != '#') throw bad();
  std::string hex = text.substr(1);
  for (char c : hex)
    if (!std::isxdigit(static_cast<unsigned char>(c))) throw bad();
  if (hex.size() == 3) hex = {hex[0], hex[0], hex[1], hex[1], hex[2], hex[2]};
  if (hex.size() == 6) hex += "ff";
  if (hex.size() != 8) throw bad();
  auto byte = [&](int i) { return static_cast<std::uint8_t>(std::stoi(hex.substr(2 * i, 2), nullptr, 16)); };
  return {byte(0), byte(1), byte(2), byte(3)};
}

double srgb_to_linear(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }
double linear_to_srgb(double v) { return v <= 0.0031308 ? v * 12.92 : 1.055 * std::pow(v, 1 / 2.4) - 0.055; }

}  // namespace glyphscan
