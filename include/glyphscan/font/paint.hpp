#pragma once
// Paint: colour glyphs. CBDT/CBLC and sbix bitmaps (FreeType's premultiplied BGRA) scaled to the size by
// area averaging; COLR v0 layers, each layer's outline through our own filler in its CPAL colour (0xFFFF:
// the foreground), composited source-over; COLR v1 paint graphs (src/font/colr.cpp: gradients, transforms,
// composite modes). The result is premultiplied RGBA.
#include <optional>
#include <vector>

#include "glyphscan/font/font.hpp"
#include "glyphscan/raster/flatten.hpp"
#include "glyphscan/raster/geometry.hpp"
#include "glyphscan/raster/image.hpp"

namespace glyphscan {

struct PaintOptions {
  Rgba foreground{0, 0, 0, 255};  // for COLR layers in colour 0xFFFF
  int palette = 0;                // the CPAL palette
  Hinting hinting = Hinting::None;
  Flattening flattening;
};

struct ColorGlyph {
  RgbaImage pixels;       // premultiplied
  int left = 0, top = 0;  // where pixels(0, 0) lies from the pen's whole pixel, y down
};

// A COLR v0 layer: its glyph and its colour in the palette (nullopt for 0xFFFF, the foreground).
struct ColorLayer {
  unsigned glyph;
  unsigned palette_index;
  std::optional<Rgba> color;
};
// The glyph's layers, bottom first, with their colours from `palette` (empty: none). Throws Error for a
// palette the font does not have.
std::vector<ColorLayer> color_layers(Font& font, unsigned glyph, int palette);

// Whether the font's glyph has a colour form: a bitmap in a colour strike, COLR v0 layers or a COLR v1 paint.
bool has_color_glyph(const Font& font, unsigned glyph);

// The colour form at the font's current size, the pen at sub-pixel `phase` (in [0, 1) each way, y down);
// nullopt when the glyph has none (its outline is drawn as usual). Throws Error for a palette the font
// does not have.
std::optional<ColorGlyph> paint_color_glyph(Font& font, unsigned glyph, Vec2 phase, const PaintOptions& options);

// Premultiplied colours back to straight alpha (for a PNG or an SVG picture).
RgbaImage unpremultiplied(RgbaImage image);

// A premultiplied image resampled by area averaging: each destination pixel the mean of the source area it
// covers, the source scaled by `scale` and moved by `offset` (destination pixels). For colour bitmaps.
RgbaImage resample_area(const RgbaImage& source, double scale, Vec2 offset, int width, int height);

}  // namespace glyphscan
