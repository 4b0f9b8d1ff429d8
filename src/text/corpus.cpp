// corpus_record and its folders: one font's job, whatever runs it.
#include "glyphscan/text/corpus.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <new>

#include "glyphscan/font/file_io.hpp"
#include "glyphscan/font/json.hpp"
#include "glyphscan/raster/error.hpp"
#include "glyphscan/text/font_info.hpp"
#include "glyphscan/tools/report_html.hpp"

namespace glyphscan {
namespace fs = std::filesystem;
namespace {

bool is_font_file(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* e : {".ttf", ".otf", ".ttc", ".otc", ".woff", ".woff2", ".pfa", ".pfb"})
    if (ext == e) return true;
  return false;
}

// The fonts under `folder`, as paths relative to it, in order.
std::vector<std::string> fonts_under(const fs::path& folder) {
  std::vector<std::string> out;
  std::error_code ec;
  fs::recursive_directory_iterator it(folder, fs::directory_options::skip_permission_denied, ec), end;
  if (ec) throw Error("--fonts: cannot read folder '" + folder.string() + "': " + ec.message());
  for (; it != end; it.increment(ec)) {
    if (ec) throw Error("--fonts: cannot read folder '" + folder.string() + "': " + ec.message());
    if (it->is_regular_file(ec) && is_font_file(it->path())) out.push_back(fs::relative(it->path(), folder, ec).generic_string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string one_line(const std::string& message) {
  std::string s = message;
  std::replace(s.begin(), s.end(), '\n', ' ');
  return s;
}

// What one command finds in one font: its summary, score, failure and report, written into `j`.
struct Finding {
  double score = 0;
  bool failed = false;
  bool page = false;  // its page was written
};

Finding compare_finding(const CorpusFont& f, const CorpusOptions& o, JsonWriter& summary, JsonWriter& report, const std::string& page) {
  Font font = Font::open(f.path);
  CompareOptions co = o.compare;
  co.jobs = std::max(1, co.jobs);
  std::optional<CompareHtmlData> pictures;
  const std::size_t glyphs = co.glyphs.empty() ? static_cast<std::size_t>(font.num_glyphs()) : co.glyphs.size();
  if (!page.empty()) {
    pictures.emplace(co, glyphs);
    co.on_glyph = pictures->keeper();
  }
  const CompareReport r = compare_font(font, co);
  Finding out;
  double worst_mean = 0;
  int failed_renders = 0;
  for (const SizeSummary& s : r.sizes) {
    out.score = std::max<double>(out.score, s.stats.max_diff);
    worst_mean = std::max(worst_mean, s.stats.mean_diff);
  }
  for (const GlyphComparison& g : r.glyphs) failed_renders += !g.error.empty();
  const auto over = glyphs_over_thresholds(r, o.compare_max_diff, o.compare_mean_diff);
  out.failed = !over.empty();
  summary.field("glyphs", static_cast<std::int64_t>(glyphs)).field("max_diff", out.score);
  summary.field("mean_diff", std::round(worst_mean * 1000) / 1000).field("over_thresholds", static_cast<std::int64_t>(over.size()));
  summary.field("failed_renders", failed_renders);
  compare_report_json(report, font, co, r);
  if (!page.empty()) write_text_file(page, compare_html(font, co, r, *pictures, ReportRun{"", o.compare_max_diff, o.compare_mean_diff}));
  out.page = !page.empty();
  return out;
}

Finding lint_finding(const CorpusFont& f, const CorpusOptions& o, JsonWriter& summary, JsonWriter& report, const std::string& page) {
  Font font = Font::open(f.path);
  std::vector<unsigned> glyphs;
  for (int g = 0; g < font.num_glyphs(); ++g) glyphs.push_back(static_cast<unsigned>(g));
  const std::vector<LintResult> results = lint_font(font, glyphs, o.lint, std::max(1, o.compare.jobs), {});
  const LintSummary s = summarize(results);
  summary.field("glyphs", static_cast<std::int64_t>(glyphs.size())).field("errors", s.errors).field("warnings", s.warnings).field("info", s.info);
  lint_report_json(report, font, glyphs, o.lint, results);
  if (!page.empty()) write_text_file(page, lint_html(font, glyphs, o.lint, results, ReportRun{}));
  return {static_cast<double>(s.errors + s.warnings), s.errors > 0, !page.empty()};
}

Finding info_finding(const CorpusFont& f, const CorpusOptions& o, JsonWriter& summary, JsonWriter& report) {
  Font font = Font::open(f.path, 0, FontNeeds::OutlinesOrColor);
  const FontInfo info = font_info(font);
  summary.field("family", info.family).field("style", info.style).field("format", info.format).field("glyphs", info.num_glyphs);
  summary.field("unloadable_glyphs", info.unloadable_glyphs);
  font_info_json(report, font, info, o.info_chars);
  return {static_cast<double>(info.unloadable_glyphs), false};
}

Finding diff_finding(const CorpusFont& f, const CorpusOptions& o, JsonWriter& summary, JsonWriter& report, const std::string& page) {
  if (f.path.empty() || f.new_path.empty()) {  // a font added or removed: the largest change there is
    summary.field("only_in", f.path.empty() ? "new" : "old");
    return {255, true};
  }
  Font old_font = Font::open(f.path), new_font = Font::open(f.new_path);
  const FontDiffReport r = diff_fonts(old_font, new_font, o.diff);
  int glyphs_changed = static_cast<int>(r.changed.size()), words_changed = 0;
  for (const WordDiff& w : r.words) words_changed += w.changed();
  summary.field("glyphs_changed", glyphs_changed).field("words_changed", words_changed);
  summary.field("added_glyphs", static_cast<std::int64_t>(r.added.size())).field("removed_glyphs", static_cast<std::int64_t>(r.removed.size()));
  summary.field("worst_levels", r.worst_levels());
  font_diff_json(report, o.diff, r);
  if (!page.empty()) write_text_file(page, font_diff_html(old_font, new_font, o.diff, r, ""));
  return {static_cast<double>(r.worst_levels()), r.changed_past_thresholds(), !page.empty()};
}

}  // namespace

std::vector<std::string> corpus_fonts(const std::string& folder_or_list) {
  std::error_code ec;
  const fs::path p(folder_or_list);
  std::vector<std::string> out;
  if (fs::is_directory(p, ec)) {
    for (const std::string& rel : fonts_under(p)) out.push_back((p / rel).generic_string());
    if (out.empty()) throw Error("--fonts: no font files (.ttf .otf .ttc .otc .woff .woff2 .pfa .pfb) under '" + folder_or_list + "'");
    return out;
  }
  if (!fs::is_regular_file(p, ec)) throw Error("--fonts: '" + folder_or_list + "' is neither a folder nor a list file");
  const std::vector<std::uint8_t> bytes = read_file(folder_or_list, "font list");
  const fs::path base = p.parent_path();
  std::string line;
  auto take = [&] {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.pop_back();
    const std::size_t start = line.find_first_not_of(" \t");
    if (start != std::string::npos && line[start] != '#') {
      const fs::path font(line.substr(start));
      out.push_back((font.is_absolute() ? font : base / font).generic_string());
    }
    line.clear();
  };
  for (const std::uint8_t b : bytes) {
    if (b == '\n') take();
    else line += static_cast<char>(b);
  }
  take();
  if (out.empty()) throw Error("--fonts: the list '" + folder_or_list + "' names no fonts");
  return out;
}

std::vector<CorpusFont> corpus_pairs(const std::string& old_folder, const std::string& new_folder) {
  std::error_code ec;
  for (const std::string& folder : {old_folder, new_folder})
    if (!fs::is_directory(folder, ec)) throw Error("--fonts: '" + folder + "' is not a folder (diff pairs two folders' fonts by name)");
  const std::vector<std::string> a = fonts_under(old_folder), b = fonts_under(new_folder);
  std::vector<std::string> names = a;
  names.insert(names.end(), b.begin(), b.end());
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  if (names.empty()) throw Error("--fonts: no font files under '" + old_folder + "' or '" + new_folder + "'");
  std::vector<CorpusFont> out;
  for (const std::string& n : names) {
    CorpusFont f;
    if (std::binary_search(a.begin(), a.end(), n)) f.path = (fs::path(old_folder) / n).generic_string();
    if (std::binary_search(b.begin(), b.end(), n)) f.new_path = (fs::path(new_folder) / n).generic_string();
    out.push_back(std::move(f));
  }
  return out;
}

CorpusRecord corpus_record(CorpusCommand command, const CorpusFont& font, const CorpusOptions& options, const std::string& page_path,
                           const std::string& page_link) {
  JsonWriter summary(JsonWriter::Layout::OneLine), report(JsonWriter::Layout::OneLine);
  summary.begin_object();
  Finding finding;
  std::string error;
  try {
    switch (command) {
      case CorpusCommand::Compare: finding = compare_finding(font, options, summary, report, page_path); break;
      case CorpusCommand::Lint: finding = lint_finding(font, options, summary, report, page_path); break;
      case CorpusCommand::Info: finding = info_finding(font, options, summary, report); break;
      case CorpusCommand::Diff: finding = diff_finding(font, options, summary, report, page_path); break;
    }
  } catch (const std::bad_alloc&) {
    error = "out of memory";
  } catch (const std::exception& e) {
    error = one_line(e.what());
  }
  CorpusRecord out;
  out.error = !error.empty();
  out.failed = finding.failed;
  JsonWriter j(JsonWriter::Layout::OneLine);
  j.begin_object().field("font", command == CorpusCommand::Diff && font.path.empty() ? font.new_path : font.path);
  if (command == CorpusCommand::Diff) j.field("new_font", font.new_path);
  j.field("command", name_of(kCorpusCommandNames, command)).field("status", out.error ? "error" : "ok");
  if (out.error) j.field("error", error);
  j.field("failed", out.failed).field("score", out.error ? 0.0 : finding.score);
  if (finding.page) j.field("page", page_link);
  const std::string& line = j.str();  // the object left open, for the summary and the report
  summary.end_object();
  std::string summary_text = out.error ? "{}" : summary.str().substr(0, summary.str().size() - 1);
  std::string report_text = out.error || !options.reports || report.str().empty() ? "null" : report.str().substr(0, report.str().size() - 1);
  out.json = line + ",\"summary\":" + summary_text + ",\"report\":" + report_text + "}\n";
  return out;
}

std::string corpus_font_key(const CorpusFont& font) {
  return json_escape(font.path.empty() ? font.new_path : font.path);
}

std::optional<std::string> corpus_record_key(std::string_view line) {
  constexpr std::string_view kStart = "{\"font\":\"";
  if (line.substr(0, kStart.size()) != kStart || line.size() < 2 || line.substr(line.size() - 2) != "}\n") return std::nullopt;
  std::size_t i = kStart.size();
  for (; i < line.size() && line[i] != '"'; ++i)
    if (line[i] == '\\') ++i;
  if (i >= line.size()) return std::nullopt;
  return std::string(line.substr(kStart.size() - 1, i - kStart.size() + 2));
}

std::string corpus_record_head(std::string_view line) {
  if (!line.empty() && line.back() == '\n') line.remove_suffix(1);
  const std::size_t cut = line.find(",\"report\":");  // glyphscan's own key, after the summary
  return cut == std::string_view::npos ? std::string(line) : std::string(line.substr(0, cut)) + "}";
}

CorpusStatus corpus_record_status(std::string_view line) {
  // The fields before the summary are glyphscan's own; a quote inside a string is always escaped, so
  // these marks cannot occur inside the font's path.
  const std::string_view head = line.substr(0, line.find(",\"summary\":"));
  return {head.find(",\"status\":\"error\"") != std::string_view::npos, head.find(",\"failed\":true") != std::string_view::npos};
}

std::string corpus_index_html(CorpusCommand command, const std::vector<std::string>& records, const std::string& command_line) {
  // Each record without its report (the page lists fonts; each font's page has the details).
  std::string list = "[";
  for (const std::string& r : records) list += (list.size() > 1 ? "," : "") + corpus_record_head(r);
  list += "]";
  const std::string data = "{\"command\":" + json_escape(name_of(kCorpusCommandNames, command)) +
                           ",\"command_line\":" + json_escape(command_line) + ",\"records\":" + list + "}";
  return report_page(ReportPage::Index, std::string("glyphscan ") + name_of(kCorpusCommandNames, command) + ": " +
                                            std::to_string(records.size()) + " fonts", data);
}

}  // namespace glyphscan
