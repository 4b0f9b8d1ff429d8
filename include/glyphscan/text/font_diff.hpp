#pragma once
// Two fonts side by side, as a font engineer compares a release with the previous one (diffenator2,
// fontdiff): which glyphs and code points came and went, which glyphs changed their outline or metrics,
// and how each change looks rendered, glyph by glyph and in shaped words. Every picture is made by our
// exact filler from both fonts' outlines on one pixel grid, so a difference is the fonts', never the
// rasterizer's. docs/diff.md describes the command, its JSON and its page.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "glyphscan/font/font.hpp"
#include "glyphscan/font/json.hpp"
#include "glyphscan/raster/flatten.hpp"
#include "glyphscan/raster/image.hpp"
#include "glyphscan/tools/compare.hpp"

namespace glyphscan {

struct FontDiffOptions {
  std::vector<double> sizes{16, 32};  // pixels per em of the glyph renders
  Hinting old_hinting = Hinting::None, new_hinting = Hinting::None;
  Flattening flattening;
  // The words to shape and render in both fonts; empty: the built-in words of every script the fonts have
  // (builtin_words).
  std::vector<std::u32string> words;
  double word_size_px = 32;
  // What counts as a rendered change (levels of 255): a glyph or word whose max difference passes
  // max_diff, or whose mean over inked pixels passes mean_diff.
  int max_diff = 0;
  std::optional<double> mean_diff;
};

// A glyph in one font: its index, name and the code points that map to it.
struct DiffGlyphRef {
  unsigned glyph = 0;
  std::string name;
  std::vector<char32_t> codepoints;
};

// One glyph's outline in font units, as the comparison sees it.
struct OutlineShape {
  int points = 0, contours = 0;
  std::vector<std::string> components;  // a composite's components by name (or "#index")
  std::int64_t box[4] = {0, 0, 0, 0};    // xMin, yMin, xMax, yMax of the control points
  double advance = 0, lsb = 0;
};

struct GlyphDiff {
  DiffGlyphRef old_glyph, new_glyph;
  OutlineShape old_shape, new_shape;
  bool outline_changed = false;  // points, contours, on/off flags, components or any point's place
  int moved_points = 0;          // with the same structure: points at another place
  double max_move = 0;           // and the farthest one moved, font units
  bool metrics_changed = false;  // advance or left side bearing
  std::vector<DiffStats> renders;  // per size: old against new
  bool render_changed = false;     // past the thresholds at some size
  int max_levels() const;          // the largest max difference over the sizes
};

// A code point whose glyph is another one in the new font (by name).
struct Remap {
  char32_t codepoint;
  std::string old_name, new_name;
};

// One word shaped by HarfBuzz in both fonts (compared in font units: shaped at one pixel per unit) and
// rendered by our filler at word_size_px.
struct WordDiff {
  std::u32string text;
  std::string script;              // the built-in list it came from, or "" for the user's text
  int old_glyphs = 0, new_glyphs = 0;
  int kerning_changes = 0;         // glyphs whose kerning changed: their advance, less their own (hmtx), by half a unit or more
  int mark_changes = 0;            // glyphs whose offset changed by half a unit or more (mark positioning)
  bool substitution_changed = false;  // other glyphs (by name), or another count
  DiffStats render;
  bool render_changed = false;
  bool changed() const { return render_changed || kerning_changes || mark_changes || substitution_changed; }
};

struct FontDiffReport {
  std::string old_label, new_label;  // the fonts' names and instances
  int old_glyph_count = 0, new_glyph_count = 0;
  bool matched_by_name = true;       // both fonts have glyph names; otherwise glyphs are paired by code point
  std::vector<DiffGlyphRef> added, removed;  // glyphs only in the new font, only in the old
  std::vector<char32_t> added_codepoints, removed_codepoints;
  std::vector<Remap> remapped;
  int glyphs_compared = 0;
  std::vector<GlyphDiff> changed;    // the paired glyphs with any change, most rendered difference first
  std::vector<WordDiff> words;       // every word, changed ones first
  int failed_glyphs = 0;             // pairs one of whose glyphs could not be loaded or drawn (counted as changed)
  int unloadable_in_both = 0;        // pairs neither font can load (broken alike: not a change)
  int failed_words = 0;              // words left out: too large to lay out in either font

  // Whether something changed past the thresholds: glyphs or code points added, removed or remapped,
  // metrics changed, a glyph or a word rendered differently past them, or a glyph that failed.
  bool changed_past_thresholds() const;
  int worst_levels() const;  // the largest rendered difference of a glyph or word
};

// Compares `old_font` and `new_font` at their current instances. Glyphs are paired by name when both fonts
// have names, else by the code points that map to them. Sets both fonts' sizes. `progress(done, total)`
// is called as glyphs are compared.
FontDiffReport diff_fonts(Font& old_font, Font& new_font, const FontDiffOptions& options,
                          const std::function<void(std::size_t, std::size_t)>& progress = {});

// Built-in words, a few per script, for the scripts whose letters both fonts map (either, for words whose
// letters only one maps: a code point removed is a change to see). Each word with its script's ISO 15924 tag.
struct ScriptWord {
  std::string script;
  std::u32string text;
};
std::vector<ScriptWord> builtin_words(const Font& old_font, const Font& new_font);

// Old and new on one canvas, for the report's pictures: the glyph at `size_px`, or the word, through our
// filler (both the same size). Sets the fonts' sizes.
struct DiffPictures {
  GrayImage old_image, new_image;
};
DiffPictures glyph_pictures(Font& old_font, Font& new_font, unsigned old_glyph, unsigned new_glyph, double size_px,
                            const FontDiffOptions& options);
DiffPictures word_pictures(Font& old_font, Font& new_font, const std::u32string& text, const FontDiffOptions& options);

// The report as `glyphscan diff --json` writes it (docs/diff.md: the schema).
void font_diff_json(JsonWriter& j, const FontDiffOptions& options, const FontDiffReport& report);
// The report page: changed glyphs first, old | new | difference with a flicker toggle, filters by kind of
// change, the words. `pictured` glyphs (the most changed) carry pictures at every size.
std::string font_diff_html(Font& old_font, Font& new_font, const FontDiffOptions& options, const FontDiffReport& report,
                           const std::string& command_line, std::size_t pictured = 200);

}  // namespace glyphscan
