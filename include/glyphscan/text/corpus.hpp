#pragma once
// Whole font libraries: one record per font (or per pair of fonts, for diff), as JSON Lines, so that a run
// over thousands of fonts can be followed, stopped and resumed, and its records made anywhere (the
// command line, or Python on a Dask cluster: glyphscan.corpus) are the same. docs/corpus.md describes the
// records.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "glyphscan/raster/names.hpp"
#include "glyphscan/text/font_diff.hpp"
#include "glyphscan/tools/compare.hpp"
#include "glyphscan/tools/lint.hpp"

namespace glyphscan {

enum class CorpusCommand { Compare, Lint, Info, Diff };
inline constexpr Named<CorpusCommand> kCorpusCommandNames[] = {
    {CorpusCommand::Compare, "compare"}, {CorpusCommand::Lint, "lint"}, {CorpusCommand::Info, "info"}, {CorpusCommand::Diff, "diff"}};

struct CorpusOptions {
  CompareOptions compare;
  std::optional<long> compare_max_diff;    // a font fails when a glyph render passes these
  std::optional<double> compare_mean_diff;
  LintOptions lint;                        // a font fails when lint finds an error
  FontDiffOptions diff;                    // a pair fails when something changed past its thresholds
  bool info_chars = false;                 // info: every mapped character too
  bool reports = true;                     // each record with its report; false: the summary alone (report null)
};

// One font, or for diff the old font and the new one (either empty when the pair has only the other).
struct CorpusFont {
  std::string path;
  std::string new_path;
};

// The font files of a folder (searched through its subfolders, following no links: .ttf .otf .ttc .otc
// .woff .woff2 .pfa .pfb, any case), or of a list file (one path a line, relative to the list's folder;
// blank lines and lines starting with # skipped), in path order. Throws Error naming the path when it
// is neither, or holds no font.
std::vector<std::string> corpus_fonts(const std::string& folder_or_list);
// Two folders' fonts paired by their path inside each folder; a font in one folder only is a pair with
// the other side empty.
std::vector<CorpusFont> corpus_pairs(const std::string& old_folder, const std::string& new_folder);

// One font's record: a JSON object on one line, ending in a newline, that starts
//   {"font":PATH,"command":"compare","status":"ok","failed":false,"score":N,"summary":{...}
// (with "new_font" after "font" for diff, "error":MESSAGE when the font could not be read or checked, and
// "page" when `page_path` is given), and ends with "report", what the command's --json writes for the
// font. "score" ranks fonts, worst first: compare's largest difference in levels, lint's errors and
// warnings, diff's largest rendered difference (255 for a font in one folder only, whose summary says
// "only_in" which), info's glyphs FreeType cannot load. Never throws for a bad font: its error is in the
// record, and its report is null.
// With `page_path`, the font's own report page is written there (compare, lint and diff; info has none).
struct CorpusRecord {
  std::string json;
  bool error = false, failed = false;
};
CorpusRecord corpus_record(CorpusCommand command, const CorpusFont& font, const CorpusOptions& options,
                           const std::string& page_path = "", const std::string& page_link = "");

// The key a record line starts with (its "font", as JSON text), or nullopt for a line that is not a
// complete record (the end of an interrupted run); corpus_font_key is the same key for a font to run.
std::optional<std::string> corpus_record_key(std::string_view line);
std::string corpus_font_key(const CorpusFont& font);
// What a record line says of its font: whether it could not be read or checked, whether it failed.
struct CorpusStatus {
  bool error = false, failed = false;
};
CorpusStatus corpus_record_status(std::string_view line);

// The record without its report (for the index, and to keep thousands of records in memory): its fields
// up to the summary, closed.
std::string corpus_record_head(std::string_view line);

// The index page of a run (its records, or their heads): every record's font, status and summary, worst first, each linking to its page.
std::string corpus_index_html(CorpusCommand command, const std::vector<std::string>& records, const std::string& command_line);

}  // namespace glyphscan
