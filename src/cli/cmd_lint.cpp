// glyphscan lint: outline checks for one glyph or a whole font.
#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>

#include "args.hpp"
#include "commands.hpp"
#include "glyphscan/font/file_io.hpp"
#include "glyphscan/font/json.hpp"
#include "glyphscan/raster/utf8.hpp"
#include "glyphscan/tools/lint.hpp"
#include "glyphscan/tools/report_html.hpp"
#include "corpus_run.hpp"
#include "progress.hpp"

namespace glyphscan::cli {
namespace {

constexpr OptionSpec kOptions[] = {
    {"--index", "N", "glyph index instead of a character (without either: the whole font)"},
    {"--glyphs", "SEL", "the glyphs to check, as compare takes them: all (default), index ranges like 0-99,200, or TEXT"},
    GLYPHSCAN_FONT_OPTIONS,
    GLYPHSCAN_INSTANCES_OPTION,
    {"--checks", "LIST", "comma-separated checks (default: all; see below)"},
    {"--kink-angle", "DEG", "joins whose tangents differ by less than this (and more than --kink-min) are kinks (default 10)"},
    {"--kink-min", "DEG", "joins within this angle are smooth, not kinks (default 2: smaller ones are hard to see)"},
    {"--jobs", "N", "threads for a whole font (default: all cores)"},
    {"--json", "FILE", "write every issue as JSON"},
    {"--html", "FILE", "write a report page to open in a browser: each glyph drawn with its issues marked (with --fonts: an index page of the fonts, worst first, each linking to its own page)"},
    {"--worst,--max-issues", "N", "list the N worst issues on stdout, errors first (default 50; all go to --json)"},
    GLYPHSCAN_CORPUS_OPTIONS,
};

constexpr CommandSpec kSpec = {
    "lint",
    "Checks outlines and reports each issue with its check, severity, glyph and place (font units). Checks:\n"
    "direction, kink, self-intersection, overlap, touching, missing-extremum, zero-length, duplicate-point,\n"
    "retracted-handle, tiny-contour, short-contour, and fontbakery's outline checks with its rules and\n"
    "thresholds: alignment-miss, short-segment, colinear, jaggy, semi-vertical (the last four are information\n"
    "in a variable font, semi-vertical is not run on an italic one, and the first three are information past\n"
    "100 in a font, as fontbakery passes those). Severities: error (self-intersection), warning, info\n"
    "(retracted handles, single-point contours, which TrueType anchors are; in a variable font, crossings,\n"
    "which it has by design). docs/lint.md gives each rule and its source. Exit status 1 when an error is found.",
    "glyphscan lint [CHAR | --index N] [--font F] [--checks LIST] [--json FILE] [--html FILE]",
    kOptions,
};

}  // namespace

bool lint_instance(Font& font, const std::vector<unsigned>& glyphs, const LintOptions& options, int jobs, long max_listed,
                   const Args& args, JsonWriter& j, const std::optional<std::string>& html, const ReportRun& run);

int run_lint(std::span<const std::string> argv) {
  const std::optional<Args> parsed = parse_command(argv, kSpec);
  if (!parsed) return 0;
  const Args& args = *parsed;
  LintOptions options;
  if (const auto list = args.value("--checks")) {
    options.checks.clear();
    std::stringstream in(*list);
    std::string check;
    while (std::getline(in, check, ',')) {
      if (!kLintChecks.count(check)) throw Error("--checks: '" + check + "' is not a check (see glyphscan lint --help)");
      options.checks.insert(check);
    }
  }
  options.kink_min_deg = number_option(args, "--kink-min", options.kink_min_deg, 0, 45);
  options.kink_max_deg = number_option(args, "--kink-angle", options.kink_max_deg, options.kink_min_deg, 90);
  const int jobs = jobs_option(args);
  const long max_listed = integer_option(args, "--worst", 50, 0, 1000000000);
  if (const std::vector<CorpusFont> fonts = corpus_option(args); !fonts.empty()) {
    if (!args.positional.empty()) throw Error("a character goes with one font, not with --fonts");
    CorpusOptions corpus;
    corpus.lint = options;
    corpus.compare.jobs = jobs;
    return run_corpus(CorpusCommand::Lint, args, corpus, argv, fonts);
  }
  refuse_corpus_options(args);
  Font font = open_font_option(args);

  std::vector<unsigned> glyphs;
  if (!args.positional.empty() || args.value("--index")) {
    if (args.value("--glyphs")) throw Error("--glyphs goes instead of a character or --index, not with them");
    glyphs.push_back(glyph_option(args, font));
  } else {
    glyphs = parse_glyphs(args.value("--glyphs").value_or("all"), font);
    if (glyphs.empty())
      for (int g = 0; g < font.num_glyphs(); ++g) glyphs.push_back(static_cast<unsigned>(g));
  }

  const ReportRun run{command_line("lint", argv), {}, {}};
  const bool several = args.value("--instances").has_value();
  OutputBatch outputs;  // the JSON and the pages: all of them or none
  const bool failed = run_instances(args, font, [&](std::size_t k, JsonWriter& json) {
    std::optional<std::string> html = args.value("--html");
    if (html) html = instance_path(*html, k, several);
    return lint_instance(font, glyphs, options, jobs, max_listed, args, json, html, run);
  });
  report_written("lint", args, outputs.commit());
  return failed ? 1 : 0;
}

// One instance: its checks, summary and listing on stdout, its JSON object added to `j`; whether a check of
// error severity fired.
bool lint_instance(Font& font, const std::vector<unsigned>& glyphs, const LintOptions& options, int jobs, long max_listed,
                   const Args& args, JsonWriter& j, const std::optional<std::string>& html, const ReportRun& run) {
  std::vector<LintResult> results;
  {
    Progress progress("lint");
    results = lint_font(font, glyphs, options, jobs, [&](std::size_t d, std::size_t t) { progress.update(d, t); });
  }

  LintSummary summary = summarize(results);
  const int errors = summary.errors, warnings = summary.warnings, notes = summary.info;
  std::vector<std::pair<int, unsigned>> per_glyph;
  for (std::size_t i = 0; i < results.size(); ++i)
    if (!results[i].issues.empty()) per_glyph.emplace_back(static_cast<int>(results[i].issues.size()), glyphs[i]);
  std::printf("glyphscan lint: %s, %zu glyph%s, %d error%s, %d warning%s, %d info\n", printable(font.name()).c_str(), glyphs.size(),
              glyphs.size() == 1 ? "" : "s", errors, errors == 1 ? "" : "s", warnings, warnings == 1 ? "" : "s", notes);
  std::printf("joins at on-curve points: %d C0 (corners), %d G1, %d C1\n", summary.joins_c0, summary.joins_g1, summary.joins_c1);
  for (const std::string& check : kLintChecks)
    if (options.checks.count(check)) std::printf("  %-18s %d\n", check.c_str(), summary.per_check[check]);
  std::sort(per_glyph.rbegin(), per_glyph.rend());
  if (per_glyph.size() > 1) {
    std::printf("most issues:");
    for (std::size_t i = 0; i < std::min<std::size_t>(10, per_glyph.size()); ++i)
      std::printf(" %u (%s) %d;", per_glyph[i].second, printable(font.glyph_name(per_glyph[i].second)).c_str(), per_glyph[i].first);
    std::printf("\n");
  }
  // Errors first, then warnings, then notes, each in glyph order.
  std::vector<const LintIssue*> ranked;
  for (const LintResult& r : results)
    for (const LintIssue& i : r.issues) ranked.push_back(&i);
  const auto rank = [](const LintIssue* i) { return i->severity == "error" ? 0 : i->severity == "warning" ? 1 : 2; };
  std::stable_sort(ranked.begin(), ranked.end(), [&](const LintIssue* a, const LintIssue* b) { return rank(a) < rank(b); });
  long listed = 0;
  for (const LintIssue* issue : ranked) {
    const LintIssue& i = *issue;
    if (listed++ >= max_listed) continue;
    const std::string name = font.glyph_name(i.glyph);
    std::printf("%-7s %-18s glyph %u%s contour %d point %d at (%s, %s): %s\n", i.severity.c_str(), i.check.c_str(), i.glyph,
                name.empty() ? "" : (" (" + printable(name) + ")").c_str(), i.contour, i.point, exact_number(i.at.x).c_str(),
                exact_number(i.at.y).c_str(), i.message.c_str());
  }
  if (listed > max_listed) std::printf("... %ld more (see --json)\n", listed - max_listed);

  if (args.value("--json")) lint_report_json(j, font, glyphs, options, results);
  if (html) write_text_file(*html, lint_html(font, glyphs, options, results, run));
  return errors > 0;
}

}  // namespace glyphscan::cli
