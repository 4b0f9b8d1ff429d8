// glyphscan info: what a font holds, as text or JSON.
#include <cstdio>
#include <string>

#include "args.hpp"
#include "commands.hpp"
#include "glyphscan/file_io.hpp"
#include "glyphscan/json.hpp"
#include "glyphscan/text/font_info.hpp"
#include "glyphscan/utf8.hpp"

namespace glyphscan::cli {
namespace {

constexpr OptionSpec kOptions[] = {
    GLYPHSCAN_FONT_OPTIONS,
    {"--chars", nullptr, "also list every mapped character with its glyph index and name"},
    {"--json", "FILE", "write the report as JSON ('-' for standard output)"},
};

constexpr CommandSpec kSpec = {
    "info",
    "Reports what a font holds: names, format, metrics, character maps and the Unicode blocks they cover,\n"
    "OpenType scripts, languages and features, variation axes and named instances, colour tables and\n"
    "palettes, hinting, TrueType overlap flags and the embedding licence bits (OS/2 fsType).",
    "glyphscan info [--font F] [--chars] [--json FILE]",
    kOptions,
};

std::string join(const std::vector<std::string>& items, const char* separator) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : separator) + s;
  return out.empty() ? "none" : out;
}

std::string code_point(char32_t c) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "U+%04X", static_cast<unsigned>(c));
  return buffer;
}

// Every string from the font goes through printable(): names can hold terminal escape sequences.
void print_text(const Font& font, const FontInfo& info, bool chars) {
  std::printf("font        %s (face %d of %d)\n", printable(font.name()).c_str(), info.face_index, info.face_count);
  std::printf("family      %s\nstyle       %s\n", printable(info.family).c_str(), printable(info.style).c_str());
  if (!info.full_name.empty()) std::printf("full name   %s\n", printable(info.full_name).c_str());
  if (!info.postscript_name.empty()) std::printf("PostScript  %s\n", printable(info.postscript_name).c_str());
  if (!info.version.empty()) std::printf("version     %s\n", printable(info.version).c_str());
  std::printf("format      %s, %d glyph%s\n", info.format.c_str(), info.num_glyphs, info.num_glyphs == 1 ? "" : "s");
  std::printf("metrics     %d units per em; ascender %d, descender %d, line gap %d", info.units_per_em, info.ascender, info.descender,
              info.line_gap);
  if (info.x_height || info.cap_height) std::printf("; x-height %d, cap height %d", info.x_height, info.cap_height);
  std::printf("\n            box (%d, %d) to (%d, %d); underline at %d, %d thick\n", info.bbox_x0, info.bbox_y0, info.bbox_x1, info.bbox_y1,
              info.underline_position, info.underline_thickness);
  std::vector<std::string> items;
  for (const FontInfo::Charmap& c : info.charmaps)
    items.push_back(c.name + " (" + std::to_string(c.platform) + "/" + std::to_string(c.encoding) +
                    (c.format >= 0 ? ", format " + std::to_string(c.format) : "") + ")");
  std::printf("charmaps    %s\n", printable(join(items, "; ")).c_str());
  std::printf("characters  %d mapped, in %zu Unicode block%s (mapped of the block's code points)\n", info.mapped_characters,
              info.blocks.size(), info.blocks.size() == 1 ? "" : "s");
  for (const FontInfo::Block& b : info.blocks) std::printf("            %-40s %5d of %d\n", b.name.c_str(), b.mapped, b.size);
  items.clear();
  for (const FontInfo::Script& s : info.scripts) items.push_back(s.tag + (s.languages.empty() ? "" : " (" + join(s.languages, " ") + ")"));
  std::printf("scripts     %s\n", printable(join(items, "; ")).c_str());
  std::printf("features    %s\n", printable(join(info.features, " ")).c_str());
  items.clear();
  for (const Font::Axis& a : info.axes)
    items.push_back(a.tag + " " + exact_number(a.minimum) + ".." + exact_number(a.maximum) + " (default " + exact_number(a.default_value) + ")");
  std::printf("variations  %s\n", printable(join(items, "; ")).c_str());
  for (std::size_t i = 0; i < info.named_instances.size(); ++i) std::printf("            instance %zu: %s\n", i + 1, printable(info.named_instances[i]).c_str());
  items.clear();
  for (const FontInfo::Table& t : info.color_tables) items.push_back(t.tag + " (" + std::to_string(t.bytes) + " bytes)");
  if (info.colr_version >= 0) items.push_back("COLR version " + std::to_string(info.colr_version));
  if (info.palettes)
    items.push_back(std::to_string(info.palettes) + (info.palettes == 1 ? " palette of " : " palettes of ") + std::to_string(info.palette_entries) +
                    " colours");
  std::printf("colour      %s\n", printable(join(items, "; ")).c_str());
  std::printf("hinting     %s\n", info.hinting.c_str());
  std::printf("overlaps    %d glyph%s flagged OVERLAP_SIMPLE or OVERLAP_COMPOUND\n", info.overlap_flagged_glyphs,
              info.overlap_flagged_glyphs == 1 ? "" : "s");
  if (info.unloadable_glyphs) std::printf("broken      %d glyph%s FreeType cannot load\n", info.unloadable_glyphs, info.unloadable_glyphs == 1 ? "" : "s");
  if (info.fs_type >= 0) std::printf("embedding   %s (fsType 0x%04x)\n", join(info.embedding, ", ").c_str(), static_cast<unsigned>(info.fs_type));
  if (chars)
    for (const MappedCharacter& c : mapped_characters(font))
      std::printf("%-9s glyph %5u  %s\n", code_point(c.code).c_str(), c.glyph, printable(font.glyph_name(c.glyph)).c_str());
}

std::string info_json(const Font& font, const FontInfo& info, bool chars) {
  JsonWriter j;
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
  for (const std::string& n : info.named_instances) j.value(n);
  j.end_array().key("color_tables").begin_array();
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
  return j.str() + "\n";
}

}  // namespace

int run_info(std::span<const std::string> argv) {
  const std::optional<Args> parsed = parse_command(argv, kSpec);
  if (!parsed) return 0;
  const Args& args = *parsed;
  if (!args.positional.empty()) throw Error("unexpected argument '" + args.positional[0] + "' (info takes only options)");
  const auto json = args.value("--json");
  Font font = open_font_option(args, FontNeeds::OutlinesOrColor);
  const FontInfo info = font_info(font);
  const bool chars = args.flag("--chars");
  if (!json) {
    print_text(font, info, chars);
  } else if (*json == "-") {
    std::fputs(info_json(font, info, chars).c_str(), stdout);
  } else {
    write_text_file(*json, info_json(font, info, chars));
    std::printf("glyphscan info: %s -> %s\n", printable(font.name()).c_str(), printable(*json).c_str());
  }
  return 0;
}

}  // namespace glyphscan::cli
