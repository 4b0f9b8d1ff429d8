#pragma once
// What a font file holds, in one report (what ftdump, fc-query, hb-info and ttx -l give): names, format,
// metrics, the head, hhea, OS/2 and post tables, every name record, the table directory, bitmap strikes,
// character maps and the Unicode blocks they cover, OpenType scripts, languages and features (HarfBuzz),
// variation axes, named instances with their coordinates and the STAT axis values, a Type 1 font's
// FontInfo, colour tables and palettes, hinting, overlap flags and the embedding licence bits. glyphscan
// info prints it; docs/info.md gives the JSON schema. Every table value is the table's own (the tests hold
// them against fontTools' reading of the same fonts).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "glyphscan/font/font.hpp"
#include "glyphscan/font/json.hpp"

namespace glyphscan {

struct FontInfo {
  std::string family, style, full_name, version, postscript_name, format;
  int face_index = 0, face_count = 1, num_glyphs = 0;
  // Font units, y up; x_height and cap_height are 0 when the OS/2 table has none. FreeType's face values
  // (where a bitmap-only face leaves them empty, the head and hhea tables' own), but the underline as post
  // stores it (FreeType's face record moves it down by half its thickness).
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
  struct Instance {
    std::string name;                 // its subfamily name
    std::string postscript_name;      // empty when fvar gives none
    std::vector<double> coordinates;  // one per axis, in axes' order
  };
  std::vector<Instance> named_instances;

  // The SFNT tables as stored (absent for a Type 1 font, or a font without the table). Font units, y up.
  struct Head {
    double font_revision = 0;  // the Fixed number, exactly
    unsigned flags = 0, mac_style = 0;
    int units_per_em = 0, x_min = 0, y_min = 0, x_max = 0, y_max = 0;
    int lowest_rec_ppem = 0, index_to_loc_format = 0;
  };
  std::optional<Head> head;
  struct Hhea {
    int ascender = 0, descender = 0, line_gap = 0, advance_width_max = 0;
    int caret_slope_rise = 0, caret_slope_run = 0, number_of_hmetrics = 0;
  };
  std::optional<Hhea> hhea;
  struct Os2 {
    int version = 0, x_avg_char_width = 0, weight_class = 0, width_class = 0;
    unsigned fs_selection = 0;
    std::vector<std::string> fs_selection_words;  // "italic", "bold", "use typo metrics", ...
    std::string vendor_id;                        // achVendID, trailing spaces kept as stored
    std::array<int, 10> panose{};
    int typo_ascender = 0, typo_descender = 0, typo_line_gap = 0;
    unsigned win_ascent = 0, win_descent = 0;
    std::optional<int> x_height, cap_height;  // from version 2 on
  };
  std::optional<Os2> os2;
  struct Post {
    double format = 0, italic_angle = 0;  // Fixed numbers, exactly
    int underline_position = 0, underline_thickness = 0;
    bool fixed_pitch = false;  // isFixedPitch: the font says it is monospaced
  };
  std::optional<Post> post;
  bool monospace = false;  // FreeType's FT_IS_FIXED_WIDTH (post's isFixedPitch, or a Type 1 font's)
  struct NameRecord {
    int platform = 0, encoding = 0, language = 0, name_id = 0;
    std::optional<std::string> text;  // UTF-8; absent when the encoding is not one info decodes (see docs/info.md)
  };
  std::vector<NameRecord> names;  // every record of the name table, in its order
  struct TableEntry {
    std::string tag;  // as stored, trailing spaces kept ("cvt ")
    std::uint32_t checksum = 0;
    std::optional<std::uint32_t> offset;  // in the file; absent for WOFF2, whose tables FreeType rebuilds
    std::uint32_t length = 0;             // uncompressed
    bool checksum_ok = true;              // the stored checksum is the table's (head: checkSumAdjustment as zero)
  };
  std::vector<TableEntry> tables;  // the table directory, in its order
  struct Strike {
    double x_ppem = 0, y_ppem = 0;  // pixels per em
    int width = 0, height = 0;      // FreeType's nominal size of the strike, pixels
  };
  std::vector<Strike> strikes;  // bitmap strikes (CBDT, EBDT, sbix), as FreeType lists them
  struct StatAxis {
    std::string tag, name;
    int name_id = 0, ordering = 0;
  };
  struct StatValue {
    int format = 0;
    unsigned flags = 0;
    int name_id = 0;
    std::string name;
    std::vector<std::pair<int, double>> values;  // (axis index, value); format 4 has several, the others one
    std::optional<double> nominal, range_min, range_max;  // format 2
    std::optional<double> linked;                         // format 3
  };
  struct Stat {
    int major = 0, minor = 0;
    std::vector<StatAxis> axes;
    std::vector<StatValue> values;
    std::optional<int> elided_fallback_name_id;  // from version 1.1 on
  };
  std::optional<Stat> stat;
  struct Type1 {  // a Type 1 font's FontInfo dictionary
    std::string version, notice, full_name, family_name, weight;
    double italic_angle = 0;
    bool fixed_pitch = false;
    int underline_position = 0, underline_thickness = 0;
  };
  std::optional<Type1> type1;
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
// The report as the JSON `glyphscan info --json` writes (docs/info.md), with every mapped character when
// `chars` is set.
std::string font_info_json(const Font& font, const FontInfo& info, bool chars);
void font_info_json(JsonWriter& j, const Font& font, const FontInfo& info, bool chars);  // into a document

struct MappedCharacter {
  char32_t code;
  unsigned glyph;
};
// Every character the Unicode charmap maps, in code point order.
std::vector<MappedCharacter> mapped_characters(const Font& font);

}  // namespace glyphscan
