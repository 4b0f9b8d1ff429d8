#pragma once
// Readers of SFNT tables that FreeType does not parse for us, for font_info (src/text/font_info.cpp): the
// table directory with its checksums, the name table's strings in their encodings, and STAT. Every read
// is bounds-checked against the table's length: fonts can be hostile, and a record past the end is left
// out, never read.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <ft2build.h>
#include FT_FREETYPE_H

#include "glyphscan/font/freetype.hpp"
#include "glyphscan/text/font_info.hpp"

namespace glyphscan::sfnt {

// A name record's bytes as UTF-8: UTF-16BE for the Unicode and Windows platforms (Windows encodings 0, 1
// and 10), Mac Roman for Macintosh encoding 0; nothing for the encodings info does not decode (Shift-JIS,
// Big5, the other Mac scripts). Unpaired surrogates become U+FFFD.
std::optional<std::string> decode_name(int platform, int encoding, std::span<const std::uint8_t> bytes);

// Every record of the face's name table, in its order.
std::vector<FontInfo::NameRecord> name_records(FT_Face face);

// The directory of the face's tables: from the file for an SFNT or a collection's face (tags, checksums,
// offsets and lengths as stored, each checksum verified against the table's bytes), and for WOFF and WOFF2
// from the tables FreeType rebuilt (WOFF's stored checksums; WOFF2 stores none, so its are computed).
std::vector<FontInfo::TableEntry> table_directory(std::span<const std::uint8_t> file, int face_index, FT_Face face);

// The STAT table (axis and value names left for the caller to find in the name table), if the face has one
// that reads whole.
std::optional<FontInfo::Stat> read_stat(FT_Face face);

// An SFNT table's bytes, empty when the face has none.
std::vector<std::uint8_t> load_table(FT_Face face, std::uint32_t tag);

}  // namespace glyphscan::sfnt
