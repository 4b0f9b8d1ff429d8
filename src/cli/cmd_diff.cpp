// glyphscan diff: two fonts (or two instances or hinting modes of one) glyph by glyph and word by word.
#include <cstdio>
#include <filesystem>

#include "args.hpp"
#include "commands.hpp"
#include "corpus_run.hpp"
#include "glyphscan/font/file_io.hpp"
#include "glyphscan/raster/utf8.hpp"
#include "glyphscan/text/font_diff.hpp"
#include "progress.hpp"

namespace glyphscan::cli {
namespace {

constexpr OptionSpec kOptions[] = {
    {"--face-index", "N", "face in a collection, for both fonts (or name each face as PATH:INDEX)"},
    {"--variations", "AXES", "both fonts at this instance of their axes: \"wght=700\""},
    {"--old-variations", "AXES", "the old font at this instance (with one font: the instance to compare from)"},
    {"--new-variations", "AXES", "the new font at this instance"},
    {"--hinting", "MODE", "none (default), light or normal, for both", "none,light,normal"},
    {"--old-hinting", "MODE", "the old font's hinting (with one font: compare hinting modes)", "none,light,normal"},
    {"--new-hinting", "MODE", "the new font's hinting", "none,light,normal"},
    {"--sizes", "LIST", "pixel sizes of the glyph renders, comma-separated (default 16,32)"},
    {"--text", "TEXT", "a string to shape and render in both fonts instead of the built-in words (repeatable)"},
    {"--text-file", "FILE", "strings to shape and render, one a line"},
    {"--word-size", "PX", "pixel size of the shaped strings (default 32)"},
    {"--max-diff", "N", "a render changed when its max difference passes N levels (default 0: any pixel)"},
    {"--mean-diff", "X", "or when its mean difference over inked pixels passes X levels"},
    {"--worst", "N", "list the N most changed glyphs and words (default 20)"},
    {"--json", "FILE", "write the report as JSON ('-' for standard output; docs/diff.md has the schema)"},
    {"--html", "FILE", "write a report page: changed glyphs first, old | new | difference, a flicker toggle, filters"},
    {"--pictured", "N", "glyphs drawn on the page, most changed first (default 200, at most 5000)"},
    {"--fonts", "DIR", "twice: an old folder and a new one, their fonts paired by file name (or give two folders)"},
    {"--jsonl", "FILE", "with --fonts: one JSON record per pair, written as each pair finishes"},
    {"--resume", nullptr, "with --jsonl: skip the pairs already in the file"},
    {"--records", "WHAT", "with --fonts: full (default: each record with its report) or summary (without it)", "full,summary"},
};

constexpr CommandSpec kSpec = {
    "diff",
    "Compares two fonts, as a release against the previous one: glyphs paired by name (by code point when\n"
    "either has no names), glyphs and code points added, removed and re-mapped, each glyph's outline\n"
    "(points, contours, components) and metrics (advance, bearing, box), its renders at every size, and\n"
    "words shaped by HarfBuzz in both (built-in words of each script the fonts have, or --text), all through\n"
    "our exact filler so that a difference is the fonts'. Exit status 0 when nothing changed past the\n"
    "thresholds, 1 when something did, 2 on bad input.",
    "glyphscan diff OLD [NEW] [--sizes 16,32] [--text TEXT] [--json FILE] [--html FILE] [--max-diff N]\n"
    "       glyphscan diff --fonts OLD_DIR --fonts NEW_DIR --jsonl FILE [--resume] [--html index.html]",
    kOptions,
};

Hinting hinting_of(const Args& args, const char* side) {
  if (const auto h = args.value(side)) return parse_hinting(*h);
  return parse_hinting(args.value("--hinting").value_or("none"));
}

void apply_variations(const Args& args, Font& font, const char* side) {
  if (const auto v = args.value(side)) font.set_variations(*v);
  else if (const auto both = args.value("--variations")) font.set_variations(*both);
}

FontDiffOptions diff_options(const Args& args) {
  FontDiffOptions o;
  if (const auto s = args.value("--sizes")) o.sizes = parse_number_list("--sizes", *s, kMinPixelSize, kMaxPixelSize);
  o.old_hinting = hinting_of(args, "--old-hinting");
  o.new_hinting = hinting_of(args, "--new-hinting");
  o.word_size_px = number_option(args, "--word-size", o.word_size_px, kMinPixelSize, kMaxPixelSize);
  o.max_diff = static_cast<int>(integer_option(args, "--max-diff", 0, 0, 255));
  if (args.value("--mean-diff")) o.mean_diff = number_option(args, "--mean-diff", 0, 0, 255);
  constexpr std::size_t kMaxWords = 10000;
  for (const std::string& t : args.values("--text")) {
    if (t.empty()) throw Error("--text: an empty string");
    o.words.push_back(decode_utf8(t).text);
  }
  if (const auto file = args.value("--text-file")) {
    const std::vector<std::uint8_t> bytes = read_file(*file, "text");
    std::string line;
    for (std::size_t i = 0; i <= bytes.size(); ++i) {
      if (i < bytes.size() && bytes[i] != '\n') {
        line += static_cast<char>(bytes[i]);
        continue;
      }
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (!line.empty()) o.words.push_back(decode_utf8(line).text);
      line.clear();
    }
    if (o.words.empty()) throw Error("--text-file: '" + *file + "' holds no text");
  }
  if (o.words.size() > kMaxWords) throw Error("--text, --text-file: more than " + std::to_string(kMaxWords) + " strings");
  return o;
}

std::string glyph_label(const DiffGlyphRef& g) {
  std::string s = printable(g.name);
  for (std::size_t i = 0; i < g.codepoints.size() && i < 3; ++i) s += (i ? " " : " (") + codepoint_label(g.codepoints[i]);
  return g.codepoints.empty() ? s : s + ")";
}

void print_report(const FontDiffReport& r, const FontDiffOptions& o, std::size_t worst) {
  std::printf("glyphscan diff: %s -> %s, glyphs paired by %s, sizes", printable(r.old_label).c_str(), printable(r.new_label).c_str(),
              r.matched_by_name ? "name" : "code point");
  for (std::size_t i = 0; i < o.sizes.size(); ++i) std::printf("%s%s", i ? "," : " ", exact_number(o.sizes[i]).c_str());
  std::printf(" px, renders changed past %d levels%s\n\n", o.max_diff,
              o.mean_diff ? (" or a mean of " + exact_number(*o.mean_diff)).c_str() : "");
  int outline = 0, metrics = 0, render = 0;
  for (const GlyphDiff& g : r.changed) outline += g.outline_changed, metrics += g.metrics_changed, render += g.render_changed;
  std::printf("glyphs       %d and %d: %d compared, %zu added, %zu removed; %d outlines, %d metrics, %d renders changed\n", r.old_glyph_count,
              r.new_glyph_count, r.glyphs_compared, r.added.size(), r.removed.size(), outline, metrics, render);
  std::printf("code points  %zu added, %zu removed, %zu re-mapped\n", r.added_codepoints.size(), r.removed_codepoints.size(), r.remapped.size());
  if (r.failed_glyphs) std::printf("broken       %d glyph pair%s: one font cannot load or draw the glyph\n", r.failed_glyphs, r.failed_glyphs == 1 ? "" : "s");
  if (r.unloadable_in_both) std::printf("broken       %d glyph pair%s neither font can load (not a change)\n", r.unloadable_in_both, r.unloadable_in_both == 1 ? "" : "s");
  if (r.failed_words) std::printf("words        %d left out: too large to lay out\n", r.failed_words);
  auto list_glyphs = [&](const char* what, const std::vector<DiffGlyphRef>& glyphs) {
    if (glyphs.empty()) return;
    std::printf("%-12s", what);
    for (std::size_t i = 0; i < std::min(worst, glyphs.size()); ++i) std::printf(" %s", glyph_label(glyphs[i]).c_str());
    std::printf(glyphs.size() > worst ? " ... and %zu more\n" : "\n", glyphs.size() - std::min(worst, glyphs.size()));
  };
  list_glyphs("added", r.added);
  list_glyphs("removed", r.removed);
  auto list_codepoints = [&](const char* what, const std::vector<char32_t>& list) {
    if (list.empty()) return;
    std::printf("%-12s", what);
    for (std::size_t i = 0; i < std::min(worst, list.size()); ++i) std::printf(" %s", codepoint_label(list[i]).c_str());
    std::printf(list.size() > worst ? " ... and %zu more\n" : "\n", list.size() - std::min(worst, list.size()));
  };
  list_codepoints("unmapped", r.removed_codepoints);
  list_codepoints("mapped", r.added_codepoints);
  for (std::size_t i = 0; i < std::min(worst, r.remapped.size()); ++i)
    std::printf("re-mapped    %s %s -> %s\n", codepoint_label(r.remapped[i].codepoint).c_str(), printable(r.remapped[i].old_name).c_str(),
                printable(r.remapped[i].new_name).c_str());
  if (!r.changed.empty()) std::printf("\nchanged glyphs, most rendered difference first:\n");
  for (std::size_t i = 0; i < std::min(worst, r.changed.size()); ++i) {
    const GlyphDiff& g = r.changed[i];
    std::printf("  %-28s", glyph_label(g.new_glyph).c_str());
    if (g.outline_changed) {
      if (g.moved_points) std::printf(" outline: %d point%s moved, up to %s units;", g.moved_points, g.moved_points == 1 ? "" : "s",
                                      exact_number(std::round(g.max_move * 10) / 10).c_str());
      else std::printf(" outline: %d -> %d points, %d -> %d contours;", g.old_shape.points, g.new_shape.points, g.old_shape.contours,
                       g.new_shape.contours);
    }
    if (g.metrics_changed)
      std::printf(" advance %s -> %s, lsb %s -> %s;", exact_number(g.old_shape.advance).c_str(), exact_number(g.new_shape.advance).c_str(),
                  exact_number(g.old_shape.lsb).c_str(), exact_number(g.new_shape.lsb).c_str());
    for (std::size_t k = 0; k < g.renders.size(); ++k)
      std::printf(" %s px: max %d mean %.2f;", exact_number(o.sizes[k]).c_str(), g.renders[k].max_diff, g.renders[k].mean_diff);
    std::printf("\n");
  }
  if (r.changed.size() > worst) std::printf("  ... and %zu more (see --json, --html)\n", r.changed.size() - worst);
  int words_changed = 0;
  for (const WordDiff& w : r.words) words_changed += w.changed();
  std::printf("\nwords        %zu shaped at %s px, %d changed\n", r.words.size(), exact_number(o.word_size_px).c_str(), words_changed);
  for (std::size_t i = 0; i < std::min<std::size_t>(worst, r.words.size()) && r.words[i].changed(); ++i) {
    const WordDiff& w = r.words[i];
    std::printf("  \"%s\"%s%s:", printable(encode_utf8(w.text)).c_str(), w.script.empty() ? "" : " ", w.script.c_str());
    if (w.substitution_changed) std::printf(" other glyphs (%d -> %d);", w.old_glyphs, w.new_glyphs);
    if (w.kerning_changes) std::printf(" kerning at %d glyph%s;", w.kerning_changes, w.kerning_changes == 1 ? "" : "s");
    if (w.mark_changes) std::printf(" marks at %d glyph%s;", w.mark_changes, w.mark_changes == 1 ? "" : "s");
    std::printf(" max %d mean %.2f\n", w.render.max_diff, w.render.mean_diff);
  }
  std::printf("\n%s\n", r.changed_past_thresholds() ? "CHANGED: the fonts differ past the thresholds" : "no changes past the thresholds");
}

}  // namespace

int run_diff(std::span<const std::string> argv) {
  const std::optional<Args> parsed = parse_command(argv, kSpec);
  if (!parsed) return 0;
  const Args& args = *parsed;
  const FontDiffOptions o = diff_options(args);
  std::vector<std::string> folders = args.values("--fonts");
  std::error_code ec;
  if (folders.empty() && args.positional.size() == 2 && std::filesystem::is_directory(args.positional[0], ec) &&
      std::filesystem::is_directory(args.positional[1], ec))
    folders = args.positional;
  if (!folders.empty()) {
    if (folders.size() != 2) throw Error("--fonts: diff pairs two folders, so give it twice (the old folder, then the new one)");
    if (!args.values("--fonts").empty() && !args.positional.empty()) throw Error("give two folders with --fonts, or two as arguments, not both");
    refuse_options(args, {"--face-index", "--variations", "--old-variations", "--new-variations", "--json", "--pictured"}, "folders of fonts");
    CorpusOptions options;
    options.diff = o;
    return run_corpus(CorpusCommand::Diff, args, options, argv, corpus_pairs(folders[0], folders[1]));
  }
  refuse_corpus_options(args);
  if (args.positional.empty() || args.positional.size() > 2)
    throw Error(args.positional.empty() ? "name the old font and the new one (see glyphscan diff --help)"
                                        : "unexpected argument '" + args.positional[2] + "' (diff takes two fonts)");
  const std::string& old_spec = args.positional[0];
  const std::string& new_spec = args.positional.size() == 2 ? args.positional[1] : args.positional[0];
  if (args.positional.size() == 1 && !args.value("--old-variations") && !args.value("--new-variations") && !args.value("--old-hinting") &&
      !args.value("--new-hinting"))
    throw Error("one font: compare it with itself at two instances or hinting modes (--old-variations/--new-variations, "
                "--old-hinting/--new-hinting), or name a second font");
  const auto json = args.value("--json");
  const auto html = args.value("--html");
  Font old_font = open_font_spec(args, old_spec), new_font = open_font_spec(args, new_spec);
  apply_variations(args, old_font, "--old-variations");
  apply_variations(args, new_font, "--new-variations");
  const auto worst = static_cast<std::size_t>(integer_option(args, "--worst", 20, 0, 1000000));
  const auto pictured = static_cast<std::size_t>(integer_option(args, "--pictured", 200, 0, 5000));
  FontDiffReport report;
  {
    Progress progress("diff");
    report = diff_fonts(old_font, new_font, o, [&](std::size_t d, std::size_t t) { progress.update(d, t); });
  }
  if (!json || *json != "-") print_report(report, o, worst);
  OutputBatch outputs;  // the JSON and the page: both or none
  if (json) {
    JsonWriter j;
    font_diff_json(j, o, report);
    if (*json == "-") std::fputs(j.str().c_str(), stdout);
    else write_text_file(*json, j.str());
  }
  if (html) write_text_file(*html, font_diff_html(old_font, new_font, o, report, command_line("diff", argv), pictured));
  report_written("diff", args, outputs.commit());
  return report.changed_past_thresholds() ? 1 : 0;
}

}  // namespace glyphscan::cli
