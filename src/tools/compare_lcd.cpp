#include "glyphscan/tools/compare_lcd.hpp"

#include "glyphscan/font/json.hpp"
#include "glyphscan/font/parallel.hpp"
#include "glyphscan/raster/error.hpp"

namespace glyphscan {
namespace {

struct LcdGlyphComparison {
  DiffStats ours_freetype, ours_truth, freetype_truth;
  bool failed = false;
};

}  // namespace

LcdReport compare_lcd(const Font& font, const LcdCompareOptions& o, const std::function<void(std::size_t, std::size_t)>& progress) {
  std::vector<unsigned> glyphs = o.glyphs;
  if (glyphs.empty())
    for (int g = 0; g < font.num_glyphs(); ++g) glyphs.push_back(static_cast<unsigned>(g));
  std::vector<LcdGlyphComparison> items(o.sizes.size() * glyphs.size());
  parallel_for_glyphs(font, items.size(), o.jobs, [&](Font& f, std::size_t i) {
    const double px = o.sizes[i / glyphs.size()];
    const unsigned glyph = glyphs[i % glyphs.size()];
    try {
      LcdOptions lcd = o.lcd;
      lcd.engine = Engine::Ours;
      const LcdGlyph ours = render_glyph_lcd(f, glyph, px, lcd);
      lcd.engine = Engine::FreeType;
      const LcdGlyph ft = render_glyph_lcd(f, glyph, px, lcd);
      lcd.engine = Engine::Truth;
      const LcdGlyph truth = render_glyph_lcd(f, glyph, px, lcd);
      items[i] = {diff_stats(ours.subpixels, ft.subpixels), diff_stats(ours.subpixels, truth.subpixels), diff_stats(ft.subpixels, truth.subpixels)};
    } catch (const Error&) {
      items[i].failed = true;
    }
  }, progress);
  LcdReport report;
  for (std::size_t s = 0; s < o.sizes.size(); ++s) {
    LcdSizeSummary sum;
    sum.px = o.sizes[s];
    int worst = -1;
    for (std::size_t k = 0; k < glyphs.size(); ++k) {
      const LcdGlyphComparison& g = items[s * glyphs.size() + k];
      if (g.failed) {
        ++report.failed_glyphs;
        continue;
      }
      ++sum.glyphs;
      if (g.ours_freetype.max_diff > worst) {
        worst = g.ours_freetype.max_diff;
        sum.worst_glyph = glyphs[k];
      }
      sum.ours_freetype.merge(g.ours_freetype);
      sum.ours_truth.merge(g.ours_truth);
      sum.freetype_truth.merge(g.freetype_truth);
    }
    report.sizes.push_back(sum);
  }
  return report;
}

void lcd_report_json(JsonWriter& j, const Font& font, const LcdCompareOptions& o, const LcdReport& report) {
  j.begin_object();
  j.field("font", font.name()).field("instance", font.instance_label()).field("mode", o.lcd.vertical ? "lcd-v" : "lcd");
  j.field("lcd_filter", name_of(kLcdFilterNames, o.lcd.filter)).field("flatten", describe(o.lcd.flattening));
  j.field("hinting", name_of(o.lcd.hinting)).field("failed_glyphs", report.failed_glyphs);
  j.key("sizes").begin_array();
  for (const LcdSizeSummary& s : report.sizes) {
    j.begin_object().field("px", s.px).field("glyphs", s.glyphs).field("worst_glyph", s.worst_glyph);
    for (const auto& [name, stats] : {std::pair{"ours_freetype", &s.ours_freetype}, std::pair{"ours_truth", &s.ours_truth},
                                      std::pair{"freetype_truth", &s.freetype_truth}})
      j.key(name).begin_object().field("max_diff", stats->max_diff).field("mean_diff", stats->mean_diff).field("over8", stats->over8).end_object();
    j.end_object();
  }
  j.end_array();
  j.end_object();
}

}  // namespace glyphscan
