#pragma once
// The options every stage of the text layer reads: from the CLI's flags or a library user.
#include <optional>
#include <string>
#include <utility>

#include "glyphscan/font/font.hpp"
#include "glyphscan/raster/flatten.hpp"
#include "glyphscan/raster/image.hpp"

namespace glyphscan {

// Start and End: the side a line's base direction starts or ends on (left and right for left-to-right).
enum class Align { Start, End, Left, Center, Right };
enum class Blend { Linear, Srgb };

struct TextOptions {
  double size_px = 32;
  std::string features;   // HarfBuzz syntax: "-liga,kern,+smcp"
  std::string script;     // ISO 15924, e.g. "Arab"; empty: guessed per run
  std::string direction;  // "ltr", "rtl" or "ttb" (vertical: columns right to left); empty: from the text (bidi)
  std::string language;   // BCP 47; empty: HarfBuzz's default
  std::optional<double> width;   // wrap lines to this many pixels
  std::optional<double> height;  // wrap the columns of vertical text to this many pixels
  Align align = Align::Start;
  double line_height = 1.0;     // factor of the font's line spacing
  double tab_width = 8;         // tab stops every this many widths of the first font's space
  double margin[4] = {16, 16, 16, 16};  // top, right, bottom, left
  std::optional<std::pair<int, int>> canvas;
  int subpixel = 4;             // phases per pixel for glyph origins (1: whole pixels)
  Hinting hinting = Hinting::None;
  Engine engine = Engine::Ours;
  FreeTypeOverlap freetype_overlap = FreeTypeOverlap::Auto;  // with Engine::FreeType
  Flattening flattening;
  Rgba fg{0, 0, 0, 255}, bg{255, 255, 255, 255};
  Blend blend = Blend::Srgb;     // as hb-view, pango-view and browsers blend (README: ink)
  int palette = 0;              // CPAL palette of colour (COLR) glyphs
  bool darken = false;          // stem darkening (darken_outline), for linear-light blending
  int jobs = 1;                 // threads for shaping long texts and for compositing
};

}  // namespace glyphscan
