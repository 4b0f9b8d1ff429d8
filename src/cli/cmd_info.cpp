// glyphscan info: what a font holds, as text or JSON.
#include <cmath>
#include <cstdio>
#include <string>

#include "args.hpp"
#include "commands.hpp"
#include "glyphscan/font/file_io.hpp"
#include "corpus_run.hpp"
#include "glyphscan/font/json.hpp"
#include "glyphscan/raster/utf8.hpp"
#include "glyphscan/text/font_info.hpp"

namespace glyphscan::cli {
namespace {

constexpr OptionSpec kOptions[] = {
    GLYPHSCAN_FONT_OPTIONS,
    {"--chars", nullptr, "also list every mapped character with its glyph index and name"},
    {"--names", nullptr, "also list every name table record (platform, encoding, language, name ID, text)"},
    {"--json", "FILE", "write the report as JSON ('-' for standard output)"},
    GLYPHSCAN_CORPUS_OPTIONS,
    {"--html", "FILE", "with --fonts: an index page of the fonts' records"},
};

constexpr CommandSpec kSpec = {
    "info",
    "Reports what a font holds: names, format, metrics, the head, hhea, OS/2 and post tables apart, the\n"
    "table directory with checksums, bitmap strikes, character maps and the Unicode blocks they cover,\n"
    "OpenType scripts, languages and features, variation axes, named instances with their coordinates and\n"
    "the STAT axis values, a Type 1 font's FontInfo, colour tables and palettes, hinting, TrueType overlap\n"
    "flags and the embedding licence bits (OS/2 fsType). --names lists every name record; --json gives all\n"
    "of it (the schema: docs/info.md).",
    "glyphscan info [--font F] [--chars] [--names] [--json FILE]",
    kOptions,
};

std::string join(const std::vector<std::string>& items, const char* separator) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : separator) + s;
  return out.empty() ? "none" : out;
}

// What the name IDs below 26 stand for (OpenType's name table).
const char* name_id_label(int id) {
  static const char* const kNames[] = {"copyright",          "family",           "subfamily",          "unique ID",
                                       "full name",          "version",          "PostScript name",    "trademark",
                                       "manufacturer",       "designer",         "description",        "vendor URL",
                                       "designer URL",       "licence",          "licence URL",        "reserved",
                                       "typographic family", "typographic subfamily", "Mac full name", "sample text",
                                       "PostScript CID name", "WWS family",      "WWS subfamily",      "light background palette",
                                       "dark background palette", "variations PostScript prefix"};
  return id >= 0 && id < static_cast<int>(std::size(kNames)) ? kNames[id] : "font-specific";
}

void print_tables(const FontInfo& info) {
  if (info.head)
    std::printf("head        revision %s, flags 0x%04x, macStyle 0x%04x, lowest size %d px, loca format %d\n",
                exact_number(std::round(info.head->font_revision * 1000) / 1000).c_str(), info.head->flags, info.head->mac_style, info.head->lowest_rec_ppem,
                info.head->index_to_loc_format);
  if (info.hhea)
    std::printf("hhea        ascender %d, descender %d, line gap %d; widest advance %d, caret slope %d/%d, %d metrics\n",
                info.hhea->ascender, info.hhea->descender, info.hhea->line_gap, info.hhea->advance_width_max, info.hhea->caret_slope_rise,
                info.hhea->caret_slope_run, info.hhea->number_of_hmetrics);
  if (info.os2) {
    const FontInfo::Os2& o = *info.os2;
    std::string panose;
    for (int v : o.panose) panose += (panose.empty() ? "" : " ") + std::to_string(v);
    std::printf("OS/2        version %d, weight %d, width %d, vendor '%s', fsSelection 0x%04x (%s), PANOSE %s\n", o.version,
                o.weight_class, o.width_class, printable(o.vendor_id).c_str(), o.fs_selection, join(o.fs_selection_words, ", ").c_str(),
                panose.c_str());
    std::printf("            typo ascender %d, descender %d, line gap %d; win ascent %u, descent %u; average width %d\n",
                o.typo_ascender, o.typo_descender, o.typo_line_gap, o.win_ascent, o.win_descent, o.x_avg_char_width);
  }
  if (info.post)
    std::printf("post        format %s, italic angle %s, underline at %d, %d thick, %s\n", exact_number(info.post->format).c_str(),
                exact_number(info.post->italic_angle).c_str(), info.post->underline_position, info.post->underline_thickness,
                info.post->fixed_pitch ? "fixed pitch" : "proportional");
  if (info.type1) {
    const FontInfo::Type1& t = *info.type1;
    std::printf("FontInfo    %s, family %s, weight %s, version %s, italic angle %s, %s\n", printable(t.full_name).c_str(),
                printable(t.family_name).c_str(), printable(t.weight).c_str(), printable(t.version).c_str(),
                exact_number(t.italic_angle).c_str(), t.fixed_pitch ? "fixed pitch" : "proportional");
    if (!t.notice.empty()) std::printf("            notice: %s\n", printable(t.notice).c_str());
  }
  std::printf("monospace   %s\n", info.monospace ? "yes" : "no");
  const std::pair<int, const char*> kNamed[] = {{0, "copyright"}, {13, "licence"}, {14, "licence URL"}, {9, "designer"}, {8, "made by"}};
  for (const auto& [id, label] : kNamed) {
    for (const FontInfo::NameRecord& n : info.names)
      if (n.name_id == id && n.text) {
        std::printf("%-11s %s\n", label, printable(*n.text).c_str());
        break;
      }
  }
  if (!info.strikes.empty()) {
    std::vector<std::string> items;
    for (const FontInfo::Strike& k : info.strikes) items.push_back(exact_number(k.y_ppem) + " ppem");
    std::printf("strikes     %s\n", join(items, ", ").c_str());
  }
  if (!info.tables.empty()) {
    std::printf("tables      %zu:", info.tables.size());
    for (const FontInfo::TableEntry& t : info.tables) std::printf(" %s%s", printable(t.tag).c_str(), t.checksum_ok ? "" : " (bad checksum)");
    std::printf("\n");
  }
}

void print_text(const Font& font, const FontInfo& info, bool chars, bool names) {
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
  for (std::size_t i = 0; i < info.named_instances.size(); ++i) {
    std::string at;
    for (std::size_t a = 0; a < info.named_instances[i].coordinates.size() && a < info.axes.size(); ++a)
      at += (at.empty() ? "" : ",") + info.axes[a].tag + "=" + exact_number(info.named_instances[i].coordinates[a]);
    std::printf("            instance %zu: %s (%s)\n", i + 1, printable(info.named_instances[i].name).c_str(), at.c_str());
  }
  if (info.stat) {
    std::printf("STAT        version %d.%d, %zu axes, %zu values\n", info.stat->major, info.stat->minor, info.stat->axes.size(),
                info.stat->values.size());
    for (const FontInfo::StatValue& v : info.stat->values) {
      std::string at;
      for (const auto& [axis, value] : v.values)
        at += (at.empty() ? "" : ",") + (axis >= 0 && axis < static_cast<int>(info.stat->axes.size()) ? info.stat->axes[axis].tag : "axis " + std::to_string(axis)) +
              "=" + exact_number(value);
      std::printf("            %s %s%s\n", at.c_str(), printable(v.name).c_str(), v.flags & 2 ? " (elidable)" : "");
    }
  }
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
  print_tables(info);
  if (names)
    for (const FontInfo::NameRecord& n : info.names)
      std::printf("name %3d %-22s platform %d encoding %d language 0x%04x: %s\n", n.name_id, name_id_label(n.name_id), n.platform, n.encoding,
                  static_cast<unsigned>(n.language), n.text ? printable(*n.text).c_str() : "(an encoding info does not decode)");
  if (chars)
    for (const MappedCharacter& c : mapped_characters(font))
      std::printf("%-9s glyph %5u  %s\n", codepoint_label(c.code).c_str(), c.glyph, printable(font.glyph_name(c.glyph)).c_str());
}

}  // namespace

int run_info(std::span<const std::string> argv) {
  const std::optional<Args> parsed = parse_command(argv, kSpec);
  if (!parsed) return 0;
  const Args& args = *parsed;
  if (!args.positional.empty()) throw Error("unexpected argument '" + args.positional[0] + "' (info takes only options)");
  if (const std::vector<CorpusFont> fonts = corpus_option(args); !fonts.empty()) {
    refuse_options(args, {"--names"}, "--fonts (the records hold every name)");
    CorpusOptions options;
    options.info_chars = args.flag("--chars");
    return run_corpus(CorpusCommand::Info, args, options, argv, fonts);
  }
  refuse_corpus_options(args);
  if (args.value("--html")) throw Error("--html goes with --fonts (an index page of many fonts)");
  const auto json = args.value("--json");
  Font font = open_font_option(args, FontNeeds::OutlinesOrColor);
  const FontInfo info = font_info(font);
  const bool chars = args.flag("--chars");
  if (!json) {
    print_text(font, info, chars, args.flag("--names"));
  } else if (*json == "-") {
    std::fputs(font_info_json(font, info, chars).c_str(), stdout);
  } else {
    write_text_file(*json, font_info_json(font, info, chars));
    std::printf("glyphscan info: %s -> %s\n", printable(font.name()).c_str(), printable(*json).c_str());
  }
  return 0;
}

}  // namespace glyphscan::cli
