#include "glyphscan/font/freetype.hpp"
#include "glyphscan/text/font_info.hpp"

#include <hb-ft.h>
#include <hb-ot.h>
#include <unicode/uchar.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string_view>
#include <map>
#include <memory>
#include <set>

#include FT_COLOR_H
#include FT_MULTIPLE_MASTERS_H
#include FT_TYPE1_TABLES_H
#include FT_SFNT_NAMES_H
#include FT_TRUETYPE_IDS_H
#include FT_TRUETYPE_TABLES_H

#include "glyphscan/font/json.hpp"
#include "glyphscan/raster/error.hpp"
#include "glyphscan/raster/utf8.hpp"
#include "text/sfnt_tables.hpp"

namespace glyphscan {
namespace {

std::string tag_text(std::uint32_t tag) {
  std::string s;
  for (int shift = 24; shift >= 0; shift -= 8) s += static_cast<char>((tag >> shift) & 0xff);
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

std::uint32_t table_tag(const char (&t)[5]) { return FT_MAKE_TAG(t[0], t[1], t[2], t[3]); }

// An SFNT table's length, 0 when the font has none.
std::size_t table_bytes(FT_Face face, std::uint32_t tag) {
  FT_ULong length = 0;
  return FT_Load_Sfnt_Table(face, tag, 0, nullptr, &length) == 0 ? length : 0;
}

// A name table string, or "": Windows US English first, then any Windows or Unicode name, then a Mac one.
std::string sfnt_name(const std::vector<FontInfo::NameRecord>& names, unsigned id) {
  int best = -1;
  std::string best_text;
  for (const FontInfo::NameRecord& n : names) {
    if (n.name_id != static_cast<int>(id) || !n.text) continue;
    const int rank = n.platform == TT_PLATFORM_MICROSOFT && n.language == 0x409 ? 3 : n.platform == TT_PLATFORM_MACINTOSH ? 1 : 2;
    if (rank > best) {
      best = rank;
      best_text = *n.text;
    }
  }
  return best_text;
}

// OS/2 fsSelection's bits in words (OpenType 1.9).
std::vector<std::string> fs_selection_words(unsigned bits) {
  static const char* const kBits[] = {"italic", "underscore", "negative", "outlined", "strikeout", "bold",
                                      "regular", "use typo metrics", "WWS", "oblique"};
  std::vector<std::string> out;
  for (unsigned b = 0; b < std::size(kBits); ++b)
    if (bits & (1u << b)) out.push_back(kBits[b]);
  return out;
}

// A Type 1 font's ItalicAngle as written in its clear-text FontInfo (before the eexec section): FreeType
// reads it as an integer, and -9.5 would become -9.
std::optional<double> type1_italic_angle(std::span<const std::uint8_t> bytes) {
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  const std::string_view clear = text.substr(0, text.find("eexec"));
  const std::size_t at = clear.find("/ItalicAngle");
  if (at == std::string_view::npos) return std::nullopt;
  std::string number;
  for (std::size_t i = at + std::strlen("/ItalicAngle"); i < clear.size() && number.size() < 32; ++i) {
    const char c = clear[i];
    if (std::isspace(static_cast<unsigned char>(c)) && number.empty()) continue;
    if (!std::isdigit(static_cast<unsigned char>(c)) && c != '-' && c != '+' && c != '.' && c != 'e' && c != 'E') break;
    number += c;
  }
  char* end = nullptr;
  const double v = std::strtod(number.c_str(), &end);
  if (number.empty() || *end != '\0' || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::string charmap_name(const FT_CharMapRec& cm) {
  if (cm.platform_id == TT_PLATFORM_MICROSOFT) {
    switch (cm.encoding_id) {
      case TT_MS_ID_SYMBOL_CS: return "Windows symbol";
      case TT_MS_ID_UNICODE_CS: return "Unicode BMP (Windows)";
      case TT_MS_ID_UCS_4: return "Unicode full (Windows)";
      default: return "Windows encoding " + std::to_string(cm.encoding_id);
    }
  }
  if (cm.platform_id == TT_PLATFORM_APPLE_UNICODE)
    return cm.encoding_id == TT_APPLE_ID_VARIANT_SELECTOR ? "Unicode variation sequences"
           : cm.encoding_id >= TT_APPLE_ID_UNICODE_32 ? "Unicode full (Unicode platform)"
                                                      : "Unicode BMP (Unicode platform)";
  if (cm.platform_id == TT_PLATFORM_MACINTOSH) return cm.encoding_id == TT_MAC_ID_ROMAN ? "Mac Roman" : "Mac encoding " + std::to_string(cm.encoding_id);
  switch (cm.encoding) {
    case FT_ENCODING_UNICODE: return "Unicode";
    case FT_ENCODING_ADOBE_STANDARD: return "Adobe standard";
    case FT_ENCODING_ADOBE_EXPERT: return "Adobe expert";
    case FT_ENCODING_ADOBE_CUSTOM: return "Adobe custom";
    case FT_ENCODING_ADOBE_LATIN_1: return "Adobe Latin-1";
    default: return "platform " + std::to_string(cm.platform_id) + " encoding " + std::to_string(cm.encoding_id);
  }
}

// OS/2 fsType in words (OpenType spec: bits 0-3 are the usage permissions, 8 and 9 restrictions).
std::vector<std::string> embedding_words(int fs_type) {
  std::vector<std::string> out;
  const int usage = fs_type & 0xf;
  if (usage == 0) out.push_back("installable");
  if (usage & 2) out.push_back("restricted licence (no embedding)");
  if (usage & 4) out.push_back("preview and print");
  if (usage & 8) out.push_back("editable");
  if (fs_type & 0x100) out.push_back("no subsetting");
  if (fs_type & 0x200) out.push_back("bitmap embedding only");
  return out;
}

std::string hinting_of(FT_Face face, const std::string& format) {
  if (format == "TrueType") {
    const std::size_t fpgm = table_bytes(face, table_tag("fpgm")), prep = table_bytes(face, table_tag("prep")),
                      cvt = table_bytes(face, table_tag("cvt "));
    if (fpgm + prep + cvt == 0) return "none (no TrueType bytecode tables)";
    return "TrueType bytecode: fpgm " + std::to_string(fpgm) + " bytes, prep " + std::to_string(prep) + " bytes, cvt " +
           std::to_string(cvt) + " bytes";
  }
  if (format == "CFF") return "CFF hints in the charstrings (FreeType's CFF hinter)";
  if (format == "Type 1" || format == "CID Type 1") return "Type 1 hints in the charstrings";
  return "none";
}

}  // namespace

std::vector<MappedCharacter> mapped_characters(const Font& font) {
  FT_Face face = font.face();
  std::vector<MappedCharacter> out;
  if (!face->charmap || face->charmap->encoding != FT_ENCODING_UNICODE) return out;
  FT_UInt glyph = 0;
  for (FT_ULong c = FT_Get_First_Char(face, &glyph); glyph != 0; c = FT_Get_Next_Char(face, c, &glyph))
    out.push_back({static_cast<char32_t>(c), glyph});
  return out;
}

FontInfo font_info(Font& font) {
  FT_Face face = font.face();
  FontInfo info;
  info.names = sfnt::name_records(face);
  auto sfnt_name = [&](unsigned id) { return glyphscan::sfnt_name(info.names, id); };
  info.format = font.format();
  info.family = sfnt_name(TT_NAME_ID_TYPOGRAPHIC_FAMILY);
  if (info.family.empty()) info.family = sfnt_name(TT_NAME_ID_FONT_FAMILY);
  if (info.family.empty() && face->family_name) info.family = face->family_name;
  info.style = sfnt_name(TT_NAME_ID_TYPOGRAPHIC_SUBFAMILY);
  if (info.style.empty()) info.style = sfnt_name(TT_NAME_ID_FONT_SUBFAMILY);
  if (info.style.empty() && face->style_name) info.style = face->style_name;
  info.full_name = sfnt_name(TT_NAME_ID_FULL_NAME);
  info.version = sfnt_name(TT_NAME_ID_VERSION_STRING);
  if (const char* ps = FT_Get_Postscript_Name(face)) info.postscript_name = ps;
  info.face_index = font.face_index();
  info.face_count = font.face_count();
  info.num_glyphs = font.num_glyphs();

  const FaceMetrics m = font.metrics();
  info.units_per_em = m.units_per_em;
  info.ascender = m.ascender;
  info.descender = m.descender;
  info.line_gap = m.line_gap;
  info.underline_position = face->underline_position;
  info.underline_thickness = face->underline_thickness;
  info.bbox_x0 = static_cast<int>(face->bbox.xMin);
  info.bbox_y0 = static_cast<int>(face->bbox.yMin);
  info.bbox_x1 = static_cast<int>(face->bbox.xMax);
  info.bbox_y1 = static_cast<int>(face->bbox.yMax);
  if (const auto* os2 = static_cast<const TT_OS2*>(FT_Get_Sfnt_Table(face, FT_SFNT_OS2)); os2 && os2->version != 0xFFFF) {
    if (os2->version >= 2) {
      info.x_height = os2->sxHeight;
      info.cap_height = os2->sCapHeight;
    }
    info.fs_type = os2->fsType;
    info.embedding = embedding_words(os2->fsType);
    FontInfo::Os2 o;
    o.version = os2->version;
    o.x_avg_char_width = os2->xAvgCharWidth;
    o.weight_class = os2->usWeightClass;
    o.width_class = os2->usWidthClass;
    o.fs_selection = os2->fsSelection;
    o.fs_selection_words = fs_selection_words(os2->fsSelection);
    for (FT_Char c : os2->achVendID) o.vendor_id += static_cast<char>(c);
    for (int k = 0; k < 10; ++k) o.panose[k] = os2->panose[k];
    o.typo_ascender = os2->sTypoAscender;
    o.typo_descender = os2->sTypoDescender;
    o.typo_line_gap = os2->sTypoLineGap;
    o.win_ascent = os2->usWinAscent;
    o.win_descent = os2->usWinDescent;
    if (os2->version >= 2) {
      o.x_height = os2->sxHeight;
      o.cap_height = os2->sCapHeight;
    }
    info.os2 = o;
  }
  if (const auto* head = static_cast<const TT_Header*>(FT_Get_Sfnt_Table(face, FT_SFNT_HEAD))) {
    info.head = FontInfo::Head{head->Font_Revision / 65536.0, head->Flags, head->Mac_Style, head->Units_Per_EM,
                               static_cast<int>(head->xMin), static_cast<int>(head->yMin), static_cast<int>(head->xMax),
                               static_cast<int>(head->yMax), head->Lowest_Rec_PPEM, head->Index_To_Loc_Format};
  }
  if (const auto* hhea = static_cast<const TT_HoriHeader*>(FT_Get_Sfnt_Table(face, FT_SFNT_HHEA))) {
    info.hhea = FontInfo::Hhea{hhea->Ascender, hhea->Descender, hhea->Line_Gap, hhea->advance_Width_Max,
                               hhea->caret_Slope_Rise, hhea->caret_Slope_Run, hhea->number_Of_HMetrics};
  }
  if (const auto* post = static_cast<const TT_Postscript*>(FT_Get_Sfnt_Table(face, FT_SFNT_POST))) {
    info.post = FontInfo::Post{post->FormatType / 65536.0, post->italicAngle / 65536.0, post->underlinePosition,
                               post->underlineThickness, post->isFixedPitch != 0};
  }
  // The underline as post stores it: FreeType's face record moves it down by half its thickness.
  if (info.post) {
    info.underline_position = info.post->underline_position;
    info.underline_thickness = info.post->underline_thickness;
  }
  // A bitmap-only face has no scalable metrics in FreeType's face record (all zero): its tables have them.
  if (info.units_per_em == 0 && info.head) {
    info.units_per_em = info.head->units_per_em;
    info.bbox_x0 = info.head->x_min;
    info.bbox_y0 = info.head->y_min;
    info.bbox_x1 = info.head->x_max;
    info.bbox_y1 = info.head->y_max;
    if (info.hhea) {
      info.ascender = info.hhea->ascender;
      info.descender = info.hhea->descender;
      info.line_gap = info.hhea->line_gap;
    }
  }
  info.monospace = FT_IS_FIXED_WIDTH(face);
  if (FT_IS_SFNT(face)) info.tables = sfnt::table_directory(font.bytes(), font.face_index(), face);
  for (int i = 0; i < face->num_fixed_sizes; ++i) {
    const FT_Bitmap_Size& b = face->available_sizes[i];
    info.strikes.push_back({b.x_ppem / 64.0, b.y_ppem / 64.0, b.width, b.height});
  }
  if (PS_FontInfoRec ps; FT_Get_PS_Font_Info(face, &ps) == 0 && !FT_IS_SFNT(face)) {
    auto text = [](const FT_String* s) { return s ? std::string(s) : std::string(); };
    info.type1 = FontInfo::Type1{text(ps.version), text(ps.notice), text(ps.full_name), text(ps.family_name), text(ps.weight),
                                 static_cast<double>(ps.italic_angle), ps.is_fixed_pitch != 0, ps.underline_position,
                                 ps.underline_thickness};
    // The angle as written, when it reads back as what FreeType made of it.
    if (const auto angle = type1_italic_angle(font.bytes()); angle && static_cast<FT_Long>(*angle) == ps.italic_angle) info.type1->italic_angle = *angle;
  }

  for (int i = 0; i < face->num_charmaps; ++i) {
    const FT_CharMapRec& cm = *face->charmaps[i];
    info.charmaps.push_back({cm.platform_id, cm.encoding_id, FT_Get_CMap_Format(face->charmaps[i]), charmap_name(cm)});
  }
  const std::vector<MappedCharacter> chars = mapped_characters(font);
  info.mapped_characters = static_cast<int>(chars.size());
  if (!chars.empty()) {  // blocks: the mapped characters per ICU block, and each block's size
    std::map<int, int> mapped;
    for (const MappedCharacter& c : chars) ++mapped[ublock_getCode(static_cast<UChar32>(c.code))];
    std::map<int, std::pair<UChar32, int>> span;  // first code point and size of each block the font uses
    for (UChar32 c = 0; c <= 0x10FFFF; ++c)
      if (const int b = ublock_getCode(c); mapped.count(b)) {
        auto [it, fresh] = span.try_emplace(b, c, 0);
        ++it->second.second;
      }
    std::vector<std::pair<UChar32, int>> order;
    for (const auto& [block, s] : span) order.emplace_back(s.first, block);
    std::sort(order.begin(), order.end());
    for (const auto& [first, block] : order) {
      const char* name = u_getPropertyValueName(UCHAR_BLOCK, block, U_LONG_PROPERTY_NAME);
      std::string text = name ? name : "block " + std::to_string(block);
      std::replace(text.begin(), text.end(), '_', ' ');
      info.blocks.push_back({block == UBLOCK_NO_BLOCK ? "No block (unassigned)" : text, mapped[block], span[block].second});
    }
  }

  // OpenType layout, through HarfBuzz's view of the same face.
  std::unique_ptr<hb_face_t, decltype(&hb_face_destroy)> hb(hb_ft_face_create_referenced(face), hb_face_destroy);
  std::map<std::string, std::set<std::string>> scripts;
  std::set<std::string> features;
  for (hb_tag_t table : {HB_OT_TAG_GSUB, HB_OT_TAG_GPOS}) {
    hb_tag_t tags[64];
    for (unsigned start = 0;;) {
      unsigned count = 64;
      const unsigned total = hb_ot_layout_table_get_script_tags(hb.get(), table, start, &count, tags);
      for (unsigned i = 0; i < count; ++i) {
        auto& languages = scripts[tag_text(tags[i])];
        hb_tag_t langs[64];
        for (unsigned lstart = 0;;) {
          unsigned lcount = 64;
          const unsigned ltotal = hb_ot_layout_script_get_language_tags(hb.get(), table, start + i, lstart, &lcount, langs);
          for (unsigned k = 0; k < lcount; ++k) languages.insert(tag_text(langs[k]));
          lstart += lcount;
          if (lcount == 0 || lstart >= ltotal) break;
        }
      }
      start += count;
      if (count == 0 || start >= total) break;
    }
    for (unsigned start = 0;;) {
      unsigned count = 64;
      const unsigned total = hb_ot_layout_table_get_feature_tags(hb.get(), table, start, &count, tags);
      for (unsigned i = 0; i < count; ++i) features.insert(tag_text(tags[i]));
      start += count;
      if (count == 0 || start >= total) break;
    }
  }
  for (auto& [tag, languages] : scripts) info.scripts.push_back({tag, {languages.begin(), languages.end()}});
  info.features.assign(features.begin(), features.end());

  info.axes = font.axes();
  const std::vector<std::string> instance_names = font.named_instances();
  if (FT_MM_Var* mm = nullptr; FT_HAS_MULTIPLE_MASTERS(face) && FT_Get_MM_Var(face, &mm) == 0) {
    for (FT_UInt i = 0; i < mm->num_namedstyles && i < instance_names.size(); ++i) {
      FontInfo::Instance instance{instance_names[i], {}, {}};
      const FT_Var_Named_Style& style = mm->namedstyle[i];
      if (style.psid != 0xFFFF) instance.postscript_name = sfnt_name(style.psid);
      // 16.16 numbers that FreeType 2.12 hands out as unsigned 32-bit values (-10 reads 4294311936): the low
      // 32 bits, signed, are the Fixed number fvar stores.
      for (FT_UInt a = 0; a < mm->num_axis; ++a)
        instance.coordinates.push_back(static_cast<std::int32_t>(static_cast<std::uint32_t>(style.coords[a])) / 65536.0);
      info.named_instances.push_back(std::move(instance));
    }
    FT_Done_MM_Var(font.library(), mm);
  }
  if ((info.stat = sfnt::read_stat(face))) {
    for (FontInfo::StatAxis& a : info.stat->axes) a.name = sfnt_name(static_cast<unsigned>(a.name_id));
    for (FontInfo::StatValue& v : info.stat->values) v.name = sfnt_name(static_cast<unsigned>(v.name_id));
  }
  for (std::uint32_t tag : {table_tag("COLR"), table_tag("CPAL"), table_tag("CBDT"), table_tag("CBLC"), table_tag("sbix"), table_tag("SVG ")})
    if (const std::size_t bytes = table_bytes(face, tag)) info.color_tables.push_back({tag_text(tag), bytes});
  if (table_bytes(face, table_tag("COLR")) >= 2) {
    FT_Byte version[2];
    FT_ULong length = 2;
    if (FT_Load_Sfnt_Table(face, table_tag("COLR"), 0, version, &length) == 0) info.colr_version = version[0] << 8 | version[1];
  }
  if (FT_Palette_Data data; FT_Palette_Data_Get(face, &data) == 0) {
    info.palettes = data.num_palettes;
    info.palette_entries = data.num_palette_entries;
  }
  info.hinting = hinting_of(face, info.format);
  if (font.has_outlines())
    for (int g = 0; g < info.num_glyphs; ++g) {
      try {
        if (font.load_unscaled(static_cast<unsigned>(g)).flags & FT_OUTLINE_OVERLAP) ++info.overlap_flagged_glyphs;
      } catch (const Error&) {
        ++info.unloadable_glyphs;  // an empty or broken glyph: counted, the report goes on
      }
    }
  return info;
}

namespace {

template <class T>
void optional_field(JsonWriter& j, const char* name, const std::optional<T>& v) {
  if (v)
    j.field(name, *v);
  else
    j.key(name).null();
}

// The tables as stored, each absent (null) when the font has none.
// KEY: the table's object, or null when the font has none.
template <class T, class Write>
void table_or_null(JsonWriter& j, const char* key, const std::optional<T>& table, Write write) {
  j.key(key);
  if (!table) {
    j.null();
    return;
  }
  j.begin_object();
  write(*table);
  j.end_object();
}

void tables_json(JsonWriter& j, const FontInfo& info) {
  table_or_null(j, "head", info.head, [&](const FontInfo::Head& h) {
    j.field("font_revision", h.font_revision).field("flags", h.flags).field("mac_style", h.mac_style);
    j.field("units_per_em", h.units_per_em).field("x_min", h.x_min).field("y_min", h.y_min).field("x_max", h.x_max).field("y_max", h.y_max);
    j.field("lowest_rec_ppem", h.lowest_rec_ppem).field("index_to_loc_format", h.index_to_loc_format);
  });
  table_or_null(j, "hhea", info.hhea, [&](const FontInfo::Hhea& h) {
    j.field("ascender", h.ascender).field("descender", h.descender).field("line_gap", h.line_gap);
    j.field("advance_width_max", h.advance_width_max).field("caret_slope_rise", h.caret_slope_rise).field("caret_slope_run", h.caret_slope_run);
    j.field("number_of_hmetrics", h.number_of_hmetrics);
  });
  table_or_null(j, "os2", info.os2, [&](const FontInfo::Os2& o) {
    j.field("version", o.version).field("x_avg_char_width", o.x_avg_char_width).field("weight_class", o.weight_class);
    j.field("width_class", o.width_class).field("fs_selection", o.fs_selection).key("fs_selection_flags").begin_array();
    for (const std::string& w : o.fs_selection_words) j.value(w);
    j.end_array().field("vendor_id", o.vendor_id).key("panose").begin_array();
    for (int v : o.panose) j.value(v);
    j.end_array().field("typo_ascender", o.typo_ascender).field("typo_descender", o.typo_descender).field("typo_line_gap", o.typo_line_gap);
    j.field("win_ascent", o.win_ascent).field("win_descent", o.win_descent);
    optional_field(j, "x_height", o.x_height);
    optional_field(j, "cap_height", o.cap_height);
  });
  table_or_null(j, "post", info.post, [&](const FontInfo::Post& p) {
    j.field("format", p.format).field("italic_angle", p.italic_angle).field("underline_position", p.underline_position);
    j.field("underline_thickness", p.underline_thickness).field("is_fixed_pitch", p.fixed_pitch);
  });
  j.field("monospace", info.monospace);
  j.key("names").begin_array();
  for (const FontInfo::NameRecord& n : info.names) {
    j.begin_object().field("name_id", n.name_id).field("platform", n.platform).field("encoding", n.encoding).field("language", n.language);
    optional_field(j, "text", n.text);
    j.end_object();
  }
  j.end_array().key("tables").begin_array();
  for (const FontInfo::TableEntry& t : info.tables) {
    j.begin_object().field("tag", t.tag).field("checksum", static_cast<std::int64_t>(t.checksum));
    optional_field(j, "offset", t.offset ? std::optional<std::int64_t>(*t.offset) : std::nullopt);
    j.field("length", static_cast<std::int64_t>(t.length)).field("checksum_ok", t.checksum_ok).end_object();
  }
  j.end_array().key("strikes").begin_array();
  for (const FontInfo::Strike& k : info.strikes)
    j.begin_object().field("x_ppem", k.x_ppem).field("y_ppem", k.y_ppem).field("width", k.width).field("height", k.height).end_object();
  j.end_array();
  table_or_null(j, "stat", info.stat, [&](const FontInfo::Stat& st) {
    j.field("major_version", st.major).field("minor_version", st.minor);
    optional_field(j, "elided_fallback_name_id", st.elided_fallback_name_id);
    j.key("axes").begin_array();
    for (const FontInfo::StatAxis& a : st.axes)
      j.begin_object().field("tag", a.tag).field("name_id", a.name_id).field("name", a.name).field("ordering", a.ordering).end_object();
    j.end_array().key("values").begin_array();
    for (const FontInfo::StatValue& v : st.values) {
      j.begin_object().field("format", v.format).field("flags", v.flags).field("name_id", v.name_id).field("name", v.name);
      j.key("values").begin_array();
      for (const auto& [axis, value] : v.values) j.begin_object().field("axis_index", axis).field("value", value).end_object();
      j.end_array();
      optional_field(j, "nominal", v.nominal);
      optional_field(j, "range_min", v.range_min);
      optional_field(j, "range_max", v.range_max);
      optional_field(j, "linked", v.linked);
      j.end_object();
    }
    j.end_array();
  });
  table_or_null(j, "type1", info.type1, [&](const FontInfo::Type1& t) {
    j.field("version", t.version).field("notice", t.notice).field("full_name", t.full_name);
    j.field("family_name", t.family_name).field("weight", t.weight).field("italic_angle", t.italic_angle);
    j.field("is_fixed_pitch", t.fixed_pitch).field("underline_position", t.underline_position);
    j.field("underline_thickness", t.underline_thickness);
  });
}

}  // namespace

std::string font_info_json(const Font& font, const FontInfo& info, bool chars) {
  JsonWriter j;
  font_info_json(j, font, info, chars);
  return j.str() + "\n";
}

void font_info_json(JsonWriter& j, const Font& font, const FontInfo& info, bool chars) {
  j.begin_object().field("font", font.name()).field("face_index", info.face_index).field("face_count", info.face_count);
  j.field("family", info.family).field("style", info.style).field("full_name", info.full_name);
  j.field("postscript_name", info.postscript_name).field("version", info.version).field("format", info.format);
  j.field("num_glyphs", info.num_glyphs);
  j.key("metrics").begin_object().field("units_per_em", info.units_per_em).field("ascender", info.ascender);
  j.field("descender", info.descender).field("line_gap", info.line_gap).field("x_height", info.x_height).field("cap_height", info.cap_height);
  j.field("underline_position", info.underline_position).field("underline_thickness", info.underline_thickness);
  j.key("bbox").begin_array().value(info.bbox_x0).value(info.bbox_y0).value(info.bbox_x1).value(info.bbox_y1).end_array();
  j.end_object();
  j.key("charmaps").begin_array();
  for (const FontInfo::Charmap& c : info.charmaps)
    j.begin_object().field("name", c.name).field("platform", c.platform).field("encoding", c.encoding).field("format", static_cast<std::int64_t>(c.format)).end_object();
  j.end_array().field("mapped_characters", info.mapped_characters);
  j.key("blocks").begin_array();
  for (const FontInfo::Block& b : info.blocks) j.begin_object().field("name", b.name).field("mapped", b.mapped).field("size", b.size).end_object();
  j.end_array();
  j.key("scripts").begin_array();
  for (const FontInfo::Script& s : info.scripts) {
    j.begin_object().field("tag", s.tag).key("languages").begin_array();
    for (const std::string& l : s.languages) j.value(l);
    j.end_array().end_object();
  }
  j.end_array().key("features").begin_array();
  for (const std::string& f : info.features) j.value(f);
  j.end_array().key("axes").begin_array();
  for (const Font::Axis& a : info.axes)
    j.begin_object().field("tag", a.tag).field("min", a.minimum).field("default", a.default_value).field("max", a.maximum).end_object();
  j.end_array().key("named_instances").begin_array();
  for (const FontInfo::Instance& n : info.named_instances) {
    j.begin_object().field("name", n.name).field("postscript_name", n.postscript_name).key("coordinates").begin_object();
    for (std::size_t a = 0; a < n.coordinates.size() && a < info.axes.size(); ++a) j.field(info.axes[a].tag, n.coordinates[a]);
    j.end_object().end_object();
  }
  j.end_array();
  tables_json(j, info);
  j.key("color_tables").begin_array();
  for (const FontInfo::Table& t : info.color_tables) j.begin_object().field("tag", t.tag).field("bytes", static_cast<std::int64_t>(t.bytes)).end_object();
  j.end_array();
  if (info.colr_version >= 0)
    j.field("colr_version", info.colr_version);
  else
    j.key("colr_version").null();
  j.field("palettes", info.palettes).field("palette_entries", info.palette_entries).field("hinting", info.hinting);
  j.field("overlap_flagged_glyphs", info.overlap_flagged_glyphs).field("unloadable_glyphs", info.unloadable_glyphs);
  if (info.fs_type >= 0)
    j.field("fs_type", info.fs_type);
  else
    j.key("fs_type").null();
  j.key("embedding").begin_array();
  for (const std::string& e : info.embedding) j.value(e);
  j.end_array();
  if (chars) {
    j.key("characters").begin_array();
    for (const MappedCharacter& c : mapped_characters(font))
      j.begin_object().field("code", static_cast<std::int64_t>(c.code)).field("glyph", c.glyph).field("name", font.glyph_name(c.glyph)).end_object();
    j.end_array();
  }
  j.end_object();
}

}  // namespace glyphscan
