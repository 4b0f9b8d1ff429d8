// The diff report written out: its JSON (docs/diff.md has the schema) and its page.
#include <algorithm>

#include "glyphscan/font/png.hpp"
#include "glyphscan/raster/utf8.hpp"
#include "glyphscan/text/font_diff.hpp"
#include "glyphscan/tools/report_html.hpp"

namespace glyphscan {
namespace {

void codepoints_json(JsonWriter& j, const std::vector<char32_t>& codepoints) {
  j.begin_array();
  for (const char32_t u : codepoints) j.value(codepoint_label(u));
  j.end_array();
}

void glyph_ref_json(JsonWriter& j, const DiffGlyphRef& g) {
  j.begin_object().field("glyph", g.glyph).field("name", g.name).key("codepoints");
  codepoints_json(j, g.codepoints);
  j.end_object();
}

void shape_json(JsonWriter& j, const OutlineShape& s) {
  j.begin_object().field("points", s.points).field("contours", s.contours).key("components").begin_array();
  for (const std::string& c : s.components) j.value(c);
  j.end_array().key("box").begin_array();
  for (const std::int64_t v : s.box) j.value(v);
  j.end_array().field("advance", s.advance).field("lsb", s.lsb).end_object();
}

void stats_json(JsonWriter& j, const DiffStats& s) {
  j.field("max_diff", s.max_diff).field("mean_diff", std::round(s.mean_diff * 1000) / 1000);
  j.field("over2", s.over2).field("over8", s.over8).field("over32", s.over32);
}

std::vector<std::string> glyph_changes(const GlyphDiff& g) {
  std::vector<std::string> out;
  if (g.outline_changed) out.emplace_back("outline");
  if (g.metrics_changed) out.emplace_back("metrics");
  if (g.render_changed) out.emplace_back("render");
  return out;
}

std::vector<std::string> word_changes(const WordDiff& w) {
  std::vector<std::string> out;
  if (w.kerning_changes) out.emplace_back("kerning");
  if (w.mark_changes) out.emplace_back("marks");
  if (w.substitution_changed) out.emplace_back("substitution");
  if (w.render_changed) out.emplace_back("render");
  return out;
}

void strings_json(JsonWriter& j, const std::vector<std::string>& list) {
  j.begin_array();
  for (const std::string& s : list) j.value(s);
  j.end_array();
}

// The difference as a picture: ink in both gray, ink only the old font has red, ink only the new has blue.
RgbaImage difference_picture(const GrayImage& a, const GrayImage& b) {
  RgbaImage out(a.width(), a.height());
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      const int o = a.at(x, y), n = b.at(x, y), common = std::min(o, n), removed = o - common, added = n - common;
      out.at(x, y) = Rgba{static_cast<std::uint8_t>(255 - common - added), static_cast<std::uint8_t>(255 - common - removed - added),
                          static_cast<std::uint8_t>(255 - common - removed), 255};
    }
  return out;
}

RgbaImage ink_picture(const GrayImage& coverage) {
  RgbaImage out(coverage.width(), coverage.height());
  for (int y = 0; y < coverage.height(); ++y)
    for (int x = 0; x < coverage.width(); ++x) {
      const auto v = static_cast<std::uint8_t>(255 - coverage.at(x, y));
      out.at(x, y) = Rgba{v, v, v, 255};
    }
  return out;
}

void pictures_json(JsonWriter& j, const DiffPictures& p) {
  j.begin_array().value(png_data_uri(ink_picture(p.old_image))).value(png_data_uri(ink_picture(p.new_image)));
  j.value(png_data_uri(difference_picture(p.old_image, p.new_image))).end_array();
}

}  // namespace

void font_diff_json(JsonWriter& j, const FontDiffOptions& o, const FontDiffReport& r) {
  int outline = 0, metrics = 0, render = 0, words_changed = 0;
  for (const GlyphDiff& g : r.changed) outline += g.outline_changed, metrics += g.metrics_changed, render += g.render_changed;
  for (const WordDiff& w : r.words) words_changed += w.changed();
  j.begin_object();
  j.key("old").begin_object().field("font", r.old_label).field("glyphs", r.old_glyph_count).end_object();
  j.key("new").begin_object().field("font", r.new_label).field("glyphs", r.new_glyph_count).end_object();
  j.key("options").begin_object().key("sizes").begin_array();
  for (const double px : o.sizes) j.value(px);
  j.end_array().field("word_size", o.word_size_px).field("max_diff", o.max_diff).key("mean_diff");
  if (o.mean_diff) j.value(*o.mean_diff);
  else j.null();
  j.field("old_hinting", name_of(o.old_hinting)).field("new_hinting", name_of(o.new_hinting)).end_object();
  j.field("matched_by", r.matched_by_name ? "name" : "codepoint");
  j.field("changed", r.changed_past_thresholds()).field("worst_levels", r.worst_levels());
  j.key("summary").begin_object().field("glyphs_compared", r.glyphs_compared);
  j.field("added_glyphs", static_cast<std::int64_t>(r.added.size())).field("removed_glyphs", static_cast<std::int64_t>(r.removed.size()));
  j.field("added_codepoints", static_cast<std::int64_t>(r.added_codepoints.size()));
  j.field("removed_codepoints", static_cast<std::int64_t>(r.removed_codepoints.size()));
  j.field("remapped_codepoints", static_cast<std::int64_t>(r.remapped.size()));
  j.field("outline_changed", outline).field("metrics_changed", metrics).field("render_changed", render);
  j.field("words", static_cast<std::int64_t>(r.words.size())).field("words_changed", words_changed).field("failed_glyphs", r.failed_glyphs);
  j.field("unloadable_in_both", r.unloadable_in_both).field("failed_words", r.failed_words);
  j.end_object();
  j.key("added_glyphs").begin_array();
  for (const DiffGlyphRef& g : r.added) glyph_ref_json(j, g);
  j.end_array().key("removed_glyphs").begin_array();
  for (const DiffGlyphRef& g : r.removed) glyph_ref_json(j, g);
  j.end_array().key("added_codepoints");
  codepoints_json(j, r.added_codepoints);
  j.key("removed_codepoints");
  codepoints_json(j, r.removed_codepoints);
  j.key("remapped_codepoints").begin_array();
  for (const Remap& m : r.remapped)
    j.begin_object().field("codepoint", codepoint_label(m.codepoint)).field("old", m.old_name).field("new", m.new_name).end_object();
  j.end_array();
  j.key("glyphs").begin_array();
  for (const GlyphDiff& g : r.changed) {
    j.begin_object().field("name", g.new_glyph.name).field("old_glyph", g.old_glyph.glyph).field("new_glyph", g.new_glyph.glyph);
    j.key("codepoints");
    codepoints_json(j, g.new_glyph.codepoints);
    j.key("changes");
    strings_json(j, glyph_changes(g));
    j.field("moved_points", g.moved_points).field("max_move", g.max_move);
    j.key("old");
    shape_json(j, g.old_shape);
    j.key("new");
    shape_json(j, g.new_shape);
    j.key("renders").begin_array();
    for (std::size_t k = 0; k < g.renders.size(); ++k) {
      j.begin_object().field("px", o.sizes[k]);
      stats_json(j, g.renders[k]);
      j.end_object();
    }
    j.end_array().end_object();
  }
  j.end_array().key("words").begin_array();
  for (const WordDiff& w : r.words) {
    j.begin_object().field("text", encode_utf8(w.text)).field("script", w.script).key("changes");
    strings_json(j, word_changes(w));
    j.field("old_glyphs", w.old_glyphs).field("new_glyphs", w.new_glyphs).field("kerning_changes", w.kerning_changes);
    j.field("mark_changes", w.mark_changes);
    stats_json(j, w.render);
    j.end_object();
  }
  j.end_array().end_object();
}

std::string font_diff_html(Font& old_font, Font& new_font, const FontDiffOptions& o, const FontDiffReport& r,
                           const std::string& command_line, std::size_t pictured) {
  JsonWriter j;
  j.begin_object().field("command", command_line).key("report");
  font_diff_json(j, o, r);
  // Pictures of the most changed glyphs at every size, and of every word: old, new, difference.
  j.key("glyph_pictures").begin_array();
  for (std::size_t i = 0; i < std::min(pictured, r.changed.size()); ++i) {
    const GlyphDiff& g = r.changed[i];
    std::vector<DiffPictures> shots;
    try {
      if (!g.renders.empty())
        for (const double px : o.sizes) shots.push_back(glyph_pictures(old_font, new_font, g.old_glyph.glyph, g.new_glyph.glyph, px, o));
    } catch (const Error&) {
      shots.clear();  // a size neither font can draw: the card has its figures and no pictures
    }
    j.begin_array();
    for (const DiffPictures& p : shots) pictures_json(j, p);
    j.end_array();
  }
  j.end_array().key("word_pictures").begin_array();
  for (const WordDiff& w : r.words) pictures_json(j, word_pictures(old_font, new_font, w.text, o));
  j.end_array().end_object();
  return report_page(ReportPage::Diff, r.old_label + " \u2192 " + r.new_label + " \u2014 glyphscan diff", j.str());
}

}  // namespace glyphscan
