#pragma once
// Glyph atlases for GPU text: the glyphs of a character set (and any glyph indices) at one size, as coverage
// or as signed distance fields, packed into one image by a skyline packer, with the layout a text renderer
// reads: each glyph's rectangle, its placement against the pen and its advance, the font's line metrics and
// the kerning of every pair of the set (HarfBuzz's shaping of the pair against the two glyphs alone, so
// GPOS kerning counts as well as a kern table).
#include <string>
#include <vector>

#include "glyphscan/font/font.hpp"
#include "glyphscan/raster/image.hpp"

namespace glyphscan {

struct AtlasOptions {
  double size_px = 32;
  std::u32string characters;     // each mapped to its glyph; a character the font lacks is left out
  std::vector<unsigned> glyphs;  // glyph indices besides, with no code point of their own
  bool sdf = false;              // signed distance fields (FreeType's bytes) instead of coverage
  double spread_px = 8;          // with sdf
  int padding_px = 1;            // blank pixels between glyphs and around the edge
  bool power_of_two = false;     // width and height powers of two
  int max_width_px = 4096;       // the widest the atlas may be
  Hinting hinting = Hinting::None;
};

struct AtlasGlyph {
  unsigned glyph = 0;
  std::vector<char32_t> codepoints;  // the characters of the set that map to it
  int x = 0, y = 0, width = 0, height = 0;  // its rectangle in the atlas, pixels, y down
  double left = 0, top = 0;  // the rectangle's top left corner against the pen: pixels, y down (top < 0 above the baseline)
  double advance = 0;        // pixels
};

struct AtlasKerning {
  unsigned left = 0, right = 0;  // glyph indices
  double amount = 0;             // pixels added to the left glyph's advance
};

struct Atlas {
  GrayImage image;
  std::vector<AtlasGlyph> glyphs;  // in the order of the set, each glyph once
  std::vector<AtlasKerning> kerning;
  double ascender = 0, descender = 0, line_height = 0;  // pixels (descender negative below the baseline)
  double size_px = 0;
  bool sdf = false;
  double spread_px = 0;
};

// Throws Error for options out of range, a set with no glyph the font has, or glyphs that do not fit in
// max_width_px x max_width_px.
Atlas build_atlas(Font& font, const AtlasOptions& options);
// The layout as JSON (docs/atlas.md has the schema), naming `image_file`.
std::string atlas_json(const Atlas& atlas, const Font& font, const std::string& image_file);
// The layout as an AngelCode BMFont text file (.fnt), integers rounded, naming `image_file`.
std::string atlas_bmfont(const Atlas& atlas, const Font& font, const std::string& image_file);

}  // namespace glyphscan
