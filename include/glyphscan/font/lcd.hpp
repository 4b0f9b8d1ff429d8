#pragma once
// LCD sub-pixel rendering as FreeType does it (FT_RENDER_MODE_LCD and LCD_V with FT_Library_SetLcdFilter):
// coverage on a grid three times finer across the sub-pixels, then a five-tap FIR filter over the
// sub-pixels (weights in 256ths, each result shifted down 8 bits and saturated at 255, as FreeType's
// ft_lcd_filter_fir computes it), packed three sub-pixels to a pixel.
#include <array>
#include <cstdint>

#include "glyphscan/raster/image.hpp"
#include "glyphscan/raster/names.hpp"
#include "glyphscan/raster/outline.hpp"

namespace glyphscan {

// FreeType's filters: default 8 77 86 77 8, light 0 85 86 85 0, none (no filtering).
enum class LcdFilter { Default, Light, None };
inline constexpr Named<LcdFilter> kLcdFilterNames[] = {{LcdFilter::Default, "default"}, {LcdFilter::Light, "light"}, {LcdFilter::None, "none"}};
std::array<std::uint8_t, 5> lcd_filter_weights(LcdFilter filter);
// What FreeType adds to a glyph's control box on each side, across the sub-pixels, before rounding it out
// to whole pixels (26.6 units: about 2/3 px for a filter whose outer taps are set, 1/3 for one whose
// second ones are, none for none).
int lcd_padding_64(LcdFilter filter);

// The outline three times wider (or taller, for vertical): on the sub-pixels' grid.
Outline subpixel_outline(const Outline& outline, bool vertical);

// The filter over the sub-pixels of `sub` in place: along its rows (vertical false: sub is 3W x H) or its
// columns (vertical true: W x 3H). No filtering for LcdFilter::None.
void apply_lcd_filter(GrayImage& sub, LcdFilter filter, bool vertical);
// Three sub-pixels to a pixel: red, green, blue from the left (or from the top for vertical), or blue,
// green, red with `bgr`; opaque.
RgbaImage pack_lcd(const GrayImage& sub, bool vertical, bool bgr);

}  // namespace glyphscan
