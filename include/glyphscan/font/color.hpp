#pragma once
// Colours as users write them, and the sRGB transfer function that compositing blends through.
#include <string>

#include "glyphscan/raster/image.hpp"

namespace glyphscan {

// "#rgb", "#rrggbb", "#rrggbbaa" or "none" (transparent); throws Error naming the value.
Rgba parse_color(const std::string& text);

// sRGB <-> linear light (the sRGB transfer function), for compositing.
double srgb_to_linear(double v);
double linear_to_srgb(double v);

}  // namespace glyphscan
