#include "text/sfnt_tables.hpp"

#include FT_TRUETYPE_IDS_H
#include FT_TRUETYPE_TABLES_H

#include "glyphscan/font/freetype.hpp"
#include "glyphscan/raster/utf8.hpp"

namespace glyphscan::sfnt {
namespace {

// Big-endian reads that answer nothing past the end of their bytes.
struct Reader {
  std::span<const std::uint8_t> bytes;
  bool has(std::size_t at, std::size_t n) const { return at <= bytes.size() && n <= bytes.size() - at; }
  std::optional<std::uint32_t> u16(std::size_t at) const {
    if (!has(at, 2)) return std::nullopt;
    return std::uint32_t{bytes[at]} << 8 | bytes[at + 1];
  }
  std::optional<std::uint32_t> u32(std::size_t at) const {
    if (!has(at, 4)) return std::nullopt;
    return std::uint32_t{bytes[at]} << 24 | std::uint32_t{bytes[at + 1]} << 16 | std::uint32_t{bytes[at + 2]} << 8 | bytes[at + 3];
  }
  // A 16.16 Fixed number, exactly.
  std::optional<double> fixed(std::size_t at) const {
    const auto v = u32(at);
    if (!v) return std::nullopt;
    return static_cast<std::int32_t>(*v) / 65536.0;
  }
};

constexpr std::uint32_t tag_of(const char (&t)[5]) {
  return std::uint32_t(std::uint8_t(t[0])) << 24 | std::uint32_t(std::uint8_t(t[1])) << 16 | std::uint32_t(std::uint8_t(t[2])) << 8 |
         std::uint8_t(t[3]);
}

std::string tag_string(std::uint32_t tag) {
  std::string s;
  for (int shift = 24; shift >= 0; shift -= 8) s += static_cast<char>((tag >> shift) & 0xff);
  return s;
}

// The OpenType table checksum: the sum of the table's big-endian 32-bit words, zero-padded to a whole word;
// head's is taken with its checkSumAdjustment (bytes 8 to 11) as zero, as the specification says.
std::uint32_t table_checksum(std::span<const std::uint8_t> table, bool is_head) {
  std::uint32_t sum = 0;
  for (std::size_t i = 0; i < table.size(); i += 4) {
    std::uint32_t word = 0;
    for (std::size_t k = 0; k < 4; ++k) {
      const bool adjustment = is_head && i + k >= 8 && i + k < 12;
      word = word << 8 | (i + k < table.size() && !adjustment ? table[i + k] : 0);
    }
    sum += word;
  }
  return sum;
}

// Mac Roman's upper half (0x80 to 0xFF) in Unicode, as Python's mac_roman codec (and fontTools) read it.
constexpr char16_t kMacRomanHigh[128] = {
    0x00C4, 0x00C5, 0x00C7, 0x00C9, 0x00D1, 0x00D6, 0x00DC, 0x00E1, 0x00E0, 0x00E2, 0x00E4, 0x00E3, 0x00E5, 0x00E7, 0x00E9, 0x00E8,
    0x00EA, 0x00EB, 0x00ED, 0x00EC, 0x00EE, 0x00EF, 0x00F1, 0x00F3, 0x00F2, 0x00F4, 0x00F6, 0x00F5, 0x00FA, 0x00F9, 0x00FB, 0x00FC,
    0x2020, 0x00B0, 0x00A2, 0x00A3, 0x00A7, 0x2022, 0x00B6, 0x00DF, 0x00AE, 0x00A9, 0x2122, 0x00B4, 0x00A8, 0x2260, 0x00C6, 0x00D8,
    0x221E, 0x00B1, 0x2264, 0x2265, 0x00A5, 0x00B5, 0x2202, 0x2211, 0x220F, 0x03C0, 0x222B, 0x00AA, 0x00BA, 0x03A9, 0x00E6, 0x00F8,
    0x00BF, 0x00A1, 0x00AC, 0x221A, 0x0192, 0x2248, 0x2206, 0x00AB, 0x00BB, 0x2026, 0x00A0, 0x00C0, 0x00C3, 0x00D5, 0x0152, 0x0153,
    0x2013, 0x2014, 0x201C, 0x201D, 0x2018, 0x2019, 0x00F7, 0x25CA, 0x00FF, 0x0178, 0x2044, 0x20AC, 0x2039, 0x203A, 0xFB01, 0xFB02,
    0x2021, 0x00B7, 0x201A, 0x201E, 0x2030, 0x00C2, 0x00CA, 0x00C1, 0x00CB, 0x00C8, 0x00CD, 0x00CE, 0x00CF, 0x00CC, 0x00D3, 0x00D4,
    0xF8FF, 0x00D2, 0x00DA, 0x00DB, 0x00D9, 0x0131, 0x02C6, 0x02DC, 0x00AF, 0x02D8, 0x02D9, 0x02DA, 0x00B8, 0x02DD, 0x02DB, 0x02C7,
};

}  // namespace

std::optional<std::string> decode_name(int platform, int encoding, std::span<const std::uint8_t> bytes) {
  const bool utf16 = platform == TT_PLATFORM_APPLE_UNICODE ||
                     (platform == TT_PLATFORM_MICROSOFT && (encoding == TT_MS_ID_SYMBOL_CS || encoding == TT_MS_ID_UNICODE_CS ||
                                                            encoding == TT_MS_ID_UCS_4));
  std::string out;
  if (utf16) {
    for (std::size_t k = 0; k + 1 < bytes.size(); k += 2) {
      char32_t u = static_cast<char32_t>(bytes[k] << 8 | bytes[k + 1]);
      if (u >= 0xD800 && u < 0xDC00 && k + 3 < bytes.size()) {  // a surrogate pair
        const char32_t low = static_cast<char32_t>(bytes[k + 2] << 8 | bytes[k + 3]);
        if (low >= 0xDC00 && low < 0xE000) {
          u = 0x10000 + ((u - 0xD800) << 10) + (low - 0xDC00);
          k += 2;
        }
      }
      out += encode_utf8((u >= 0xD800 && u < 0xE000) ? U'\uFFFD' : u);
    }
    return out;
  }
  if (platform == TT_PLATFORM_MACINTOSH && encoding == TT_MAC_ID_ROMAN) {
    for (std::uint8_t b : bytes) out += encode_utf8(b < 0x80 ? char32_t{b} : char32_t{kMacRomanHigh[b - 0x80]});
    return out;
  }
  return std::nullopt;
}

std::vector<FontInfo::NameRecord> name_records(FT_Face face) {
  // Read from the table's bytes, not FreeType's name entries: FT_Get_Postscript_Name empties an entry whose
  // PostScript name it finds invalid ("Inter Display" has a space), and FT_Get_Sfnt_Name then gives "".
  std::vector<FontInfo::NameRecord> out;
  const std::vector<std::uint8_t> bytes = load_table(face, tag_of("name"));
  const Reader r{bytes};
  const auto count = r.u16(2), strings = r.u16(4);
  if (!count || !strings) return out;
  for (std::uint32_t i = 0; i < *count; ++i) {
    const std::size_t at = 6 + 12 * std::size_t{i};
    const auto platform = r.u16(at), encoding = r.u16(at + 2), language = r.u16(at + 4), id = r.u16(at + 6), length = r.u16(at + 8),
               offset = r.u16(at + 10);
    if (!platform || !encoding || !language || !id || !length || !offset) break;  // the records that are there
    const std::size_t from = std::size_t{*strings} + *offset;
    FontInfo::NameRecord record{static_cast<int>(*platform), static_cast<int>(*encoding), static_cast<int>(*language), static_cast<int>(*id), {}};
    if (r.has(from, *length)) record.text = decode_name(record.platform, record.encoding, std::span(bytes).subspan(from, *length));
    out.push_back(std::move(record));
  }
  return out;
}

std::vector<std::uint8_t> load_table(FT_Face face, std::uint32_t tag) {
  FT_ULong length = 0;
  if (FT_Load_Sfnt_Table(face, tag, 0, nullptr, &length) != 0 || length == 0) return {};
  std::vector<std::uint8_t> bytes(length);
  if (FT_Load_Sfnt_Table(face, tag, 0, bytes.data(), &length) != 0) return {};
  return bytes;
}

std::vector<FontInfo::TableEntry> table_directory(std::span<const std::uint8_t> file, int face_index, FT_Face face) {
  std::vector<FontInfo::TableEntry> out;
  const Reader r{file};
  const auto signature = r.u32(0);
  if (!signature) return out;
  if (*signature == tag_of("wOFF") || *signature == tag_of("wOF2")) {
    // FreeType has rebuilt the SFNT: its tables are what the font holds. WOFF keeps each table's checksum.
    const bool woff1 = *signature == tag_of("wOFF");
    const std::uint32_t stored_tables = woff1 ? r.u16(12).value_or(0) : 0;
    for (FT_UInt i = 0;; ++i) {
      FT_ULong tag = 0, length = 0;
      if (FT_Sfnt_Table_Info(face, i, &tag, &length) != 0) break;
      const std::vector<std::uint8_t> bytes = load_table(face, static_cast<std::uint32_t>(tag));
      const std::uint32_t computed = table_checksum(bytes, tag == tag_of("head"));
      FontInfo::TableEntry e{tag_string(static_cast<std::uint32_t>(tag)), computed, std::nullopt, static_cast<std::uint32_t>(length), true};
      for (std::uint32_t k = 0; k < stored_tables; ++k)
        if (r.u32(44 + 20 * std::size_t{k}) == tag)
          if (const auto stored = r.u32(44 + 20 * std::size_t{k} + 16)) {
            e.checksum = *stored;
            e.checksum_ok = *stored == computed;
          }
      out.push_back(std::move(e));
    }
    return out;
  }
  std::size_t base = 0;
  if (*signature == tag_of("ttcf")) {
    const auto fonts = r.u32(8);
    if (!fonts || face_index < 0 || static_cast<std::uint32_t>(face_index) >= *fonts) return out;
    const auto at = r.u32(12 + 4 * std::size_t(face_index));
    if (!at) return out;
    base = *at;
  }
  const auto count = r.u16(base + 4);
  if (!count) return out;
  for (std::uint32_t i = 0; i < *count; ++i) {
    const std::size_t record = base + 12 + 16 * std::size_t{i};
    const auto tag = r.u32(record), checksum = r.u32(record + 4), offset = r.u32(record + 8), length = r.u32(record + 12);
    if (!tag || !checksum || !offset || !length) break;  // a directory running past the file: what is there
    const bool inside = r.has(*offset, *length);
    const bool ok = inside && table_checksum(file.subspan(*offset, *length), *tag == tag_of("head")) == *checksum;
    out.push_back({tag_string(*tag), *checksum, *offset, *length, ok});
  }
  return out;
}

std::optional<FontInfo::Stat> read_stat(FT_Face face) {
  const std::vector<std::uint8_t> bytes = load_table(face, tag_of("STAT"));
  if (bytes.empty()) return std::nullopt;
  const Reader r{bytes};
  const auto major = r.u16(0), minor = r.u16(2), axis_size = r.u16(4), axis_count = r.u16(6), axes_at = r.u32(8),
             value_count = r.u16(12), values_at = r.u32(14);
  if (!major || !minor || !axis_size || !axis_count || !axes_at || !value_count || !values_at) return std::nullopt;
  FontInfo::Stat stat;
  stat.major = static_cast<int>(*major);
  stat.minor = static_cast<int>(*minor);
  if (*major > 1 || (*major == 1 && *minor >= 1))
    if (const auto elided = r.u16(18)) stat.elided_fallback_name_id = static_cast<int>(*elided);
  for (std::uint32_t i = 0; i < *axis_count; ++i) {
    const std::size_t at = std::size_t{*axes_at} + std::size_t{i} * *axis_size;
    const auto tag = r.u32(at), name_id = r.u16(at + 4), ordering = r.u16(at + 6);
    if (!tag || !name_id || !ordering) return std::nullopt;
    stat.axes.push_back({tag_string(*tag), {}, static_cast<int>(*name_id), static_cast<int>(*ordering)});
  }
  for (std::uint32_t i = 0; i < *value_count; ++i) {
    const auto offset = r.u16(std::size_t{*values_at} + 2 * std::size_t{i});
    if (!offset) return std::nullopt;
    const std::size_t at = std::size_t{*values_at} + *offset;
    const auto format = r.u16(at);
    if (!format) return std::nullopt;
    FontInfo::StatValue v;
    v.format = static_cast<int>(*format);
    if (*format == 4) {
      const auto count = r.u16(at + 2), flags = r.u16(at + 4), name_id = r.u16(at + 6);
      if (!count || !flags || !name_id) return std::nullopt;
      v.flags = *flags;
      v.name_id = static_cast<int>(*name_id);
      for (std::uint32_t k = 0; k < *count; ++k) {
        const auto axis = r.u16(at + 8 + 6 * std::size_t{k});
        const auto value = r.fixed(at + 10 + 6 * std::size_t{k});
        if (!axis || !value) return std::nullopt;
        v.values.emplace_back(static_cast<int>(*axis), *value);
      }
    } else if (*format >= 1 && *format <= 3) {
      const auto axis = r.u16(at + 2), flags = r.u16(at + 4), name_id = r.u16(at + 6);
      const auto value = r.fixed(at + 8);
      if (!axis || !flags || !name_id || !value) return std::nullopt;
      v.flags = *flags;
      v.name_id = static_cast<int>(*name_id);
      v.values.emplace_back(static_cast<int>(*axis), *value);  // format 2: its nominal value
      if (*format == 2) {
        v.nominal = value;
        v.range_min = r.fixed(at + 12);
        v.range_max = r.fixed(at + 16);
        if (!v.range_min || !v.range_max) return std::nullopt;
      }
      if (*format == 3) {
        v.linked = r.fixed(at + 12);
        if (!v.linked) return std::nullopt;
      }
    } else {
      continue;  // a format this reader does not know: left out
    }
    stat.values.push_back(std::move(v));
  }
  return stat;
}

}  // namespace glyphscan::sfnt
