#pragma once
// Reports as web pages: `compare --html` and `lint --html` write one self-contained HTML file each (styles,
// script, data and pictures inline; it opens from a file, with no network), for people who would rather
// look at glyphs than read figures.
//
// The compare page keeps, for every glyph at every size, the three images of its worst phase (ours,
// FreeType's, the exact truth with --truth) and the outline that made them (once per glyph when unhinted). They go in as deflated chunks
// of 16 glyphs (ours as coverage, the others as differences from ours, which are mostly zero), decoded in
// the page only when a glyph is opened, so a whole-font report loads as fast as its grid of thumbnails.
// The pages' sources are in src/tools/report (page.html around each page's body, styles and script, and the
// shared report.css and report.js), embedded in the library at build time.
#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "glyphscan/tools/compare.hpp"
#include "glyphscan/tools/lint.hpp"

namespace glyphscan {

// What compare_font shows a report page: give it to CompareOptions::on_glyph through keeper().
class CompareHtmlData {
 public:
  // For a compare_font run with `options` over `glyphs` glyphs (CompareReport::glyphs holds sizes x glyphs).
  CompareHtmlData(const CompareOptions& options, std::size_t glyphs);
  // Keeps one item's images and outline; safe from several threads for distinct items. Past
  // kMaxPictureBytes in all, it keeps nothing more, and compare_html refuses the page.
  void keep(std::size_t item, const FT_Outline_& ft, const Placement& place, const GlyphRender& render);
  decltype(CompareOptions::on_glyph) keeper();
  static constexpr std::size_t kChunkGlyphs = 16;
  std::size_t chunks() const { return (glyphs_ + kChunkGlyphs - 1) / kChunkGlyphs; }
  // Chunk c (glyphs c x kChunkGlyphs on, at every size), deflated: each item's header (kept, width, height,
  // origin, whether an outline follows), then the planes of every item (ours; FreeType - ours; truth -
  // ours), then the outlines. src/tools/report/report.js reads it.
  std::vector<std::uint8_t> chunk(std::size_t c) const;
  bool over_budget() const { return kept_bytes_ > kMaxPictureBytes; }
  // What keep() would count for a whole comparison, from each glyph's box at each size (its phase-0
  // placement), without rendering; it stops counting past kMaxPictureBytes. Sets the font's size.
  static std::size_t estimate_bytes(Font& font, const CompareOptions& options);
  static constexpr std::size_t kMaxPictureBytes = std::size_t{2} << 30;  // the bundled font: 240 MB

 private:
  struct Item {
    bool kept = false;
    int width = 0, height = 0;
    std::int64_t x64 = 0, y64 = 0;       // the pen on the canvas, 26.6, y down
    std::vector<std::uint8_t> planes;   // ours, then the others as differences from ours, modulo 256
    std::vector<std::uint8_t> outline;  // empty when another size's outline stands for this one
  };
  std::vector<Item> items_;
  std::size_t glyphs_, sizes_;
  bool truth_;
  // Unhinted outlines are one outline scaled: only the largest size's is kept. Hinted ones each differ.
  std::size_t outline_size_;  // the size index whose outline is kept, or sizes_ for all of them
  std::atomic<std::size_t> kept_bytes_{0};
};

// Text for an HTML page, as ASCII: HTML's special characters as entities, other characters as numeric
// references, invalid UTF-8 as U+FFFD.
std::string html_escape(std::string_view s);

// How the run was made, for the page's header and its failure marks.
struct ReportRun {
  std::string command_line;
  std::optional<long> max_diff;    // --max-diff
  std::optional<double> mean_diff;  // --mean-diff
};

// The compare page of one instance (font at its current instance). Throws Error when the pictures passed
// CompareHtmlData::kMaxPictureBytes or the page would pass kMaxReportBytes.
std::string compare_html(Font& font, const CompareOptions& options, const CompareReport& report,
                         const CompareHtmlData& data, const ReportRun& run);

// The lint page: every glyph with issues, drawn in font units with each issue's spot marked.
std::string lint_html(Font& font, const std::vector<unsigned>& glyphs, const LintOptions& options,
                      const std::vector<LintResult>& results, const ReportRun& run);

// The pages that other libraries fill with their own data (a JSON document, read by the page's script as
// GS.data): diff's (glyphscan/text/font_diff.hpp) and the index page of a run over many fonts
// (glyphscan/text/corpus.hpp). Throws Error past kMaxReportBytes.
enum class ReportPage { Diff, Index };
std::string report_page(ReportPage page, std::string_view title, const std::string& data_json);

// No page larger than this is written (a font of 65,535 large glyphs at many sizes would reach gigabytes).
inline constexpr std::size_t kMaxReportBytes = std::size_t{1} << 30;

}  // namespace glyphscan
