#pragma once
// What a font file holds, in one report (what ftdump, fc-query and hb-info give): names, format, metrics,
// character maps and the Unicode blocks they cover, OpenType scripts, languages and features (HarfBuzz),
// variation axes and named instances, colour tables and palettes, hinting, overlap flags and the embedding
// licence bits. glyphscan info prints it.
#include <cstdint>
#include <string>
#include <vector>

#include "glyphscan/font.hpp"

namespace glyphscan {

struct FontInfo {
  std::string family, style, full_name, version, postscript_name, format;
  int face_index = 0, face_count = 1, num_glyphs = 0;
  // Font units, y up; x_height and cap_height are 0 when the OS/2 table has none.
  int units_per_em = 0, ascender = 0, descender = 0, line_gap = 0, x_height = 0, cap_height = 0;
  int underline_position = 0, underline_thickness = 0;
  int bbox_x0 = 0, bbox_y0 = 0, bbox_x1 = 0, bbox_y1 = 0;
  struct Charmap {
    int platform = 0, encoding = 0;
    long format = 0;  // the cmap subtable format, -1 when not an SFNT cmap
    std::string name;  // "Unicode BMP", "Unicode full", "Mac Roman", ...
  };
  std::vector<Charmap> charmaps;
  int mapped_characters = 0;  // by the Unicode charmap
  struct Block {
    std::string name;  // ICU's long name: "Basic Latin"
    int mapped = 0;    // characters of it the font maps
    int size = 0;      // code points assigned to it
  };
  std::vector<Block> blocks;  // in code point order
  struct Script {
    std::string tag;                     // OpenType script tag: "latn"
    std::vector<std::string> languages;  // its language systems, besides the default
  };
  std::vector<Script> scripts;        // of GSUB and GPOS together, in tag order
  std::vector<std::string> features;  // GSUB and GPOS feature tags, each once, sorted
  std::vector<Font::Axis> axes;
  std::vector<std::string> named_instances;
  struct Table {
    std::string tag;
    std::size_t bytes = 0;
  };
  std::vector<Table> color_tables;  // COLR, CPAL, CBDT, CBLC, sbix, SVG, when present
  int colr_version = -1;            // -1 without COLR
  int palettes = 0, palette_entries = 0;
  std::string hinting;              // what hinting the font carries
  int overlap_flagged_glyphs = 0;   // glyphs with TrueType's OVERLAP_SIMPLE or OVERLAP_COMPOUND flag
  int unloadable_glyphs = 0;        // glyphs FreeType cannot load as outlines (bitmap-only fonts: not counted)
  int fs_type = -1;                 // OS/2 fsType, -1 without OS/2
  std::vector<std::string> embedding;  // fsType in words
};

// The report for the font's face and instance. Loads every glyph once (unscaled) for the overlap flags.
FontInfo font_info(Font& font);

struct MappedCharacter {
  char32_t code;
  unsigned glyph;
};
// Every character the Unicode charmap maps, in code point order.
std::vector<MappedCharacter> mapped_characters(const Font& font);

}  // namespace glyphscan
