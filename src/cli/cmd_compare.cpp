// glyphscan compare: our rasterization against FreeType's over a whole font, with numbers and pictures.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "args.hpp"
#include "commands.hpp"
#include "glyphscan/font/file_io.hpp"
#include "glyphscan/font/freetype.hpp"
#include "glyphscan/font/json.hpp"
#include "glyphscan/font/png.hpp"
#include "glyphscan/raster/distance.hpp"
#include "glyphscan/raster/utf8.hpp"
#include "glyphscan/tools/compare.hpp"
#include "glyphscan/tools/compare_lcd.hpp"
#include "glyphscan/tools/compare_sdf.hpp"
#include "glyphscan/tools/report_html.hpp"
#include "corpus_run.hpp"
#include "progress.hpp"

namespace glyphscan::cli {
namespace {

constexpr OptionSpec kOptions[] = {
    GLYPHSCAN_FONT_OPTIONS,
    GLYPHSCAN_INSTANCES_OPTION,
    GLYPHSCAN_FREETYPE_OVERLAP_OPTION,
    {"--sizes", "LIST", "pixel sizes, comma-separated (default 8,12,16,24,32,48,64,128)"},
    {"--phases", "N", "also shift the origin by k/N px in x and y, k = 0..N-1 (default 1)"},
    {"--glyphs", "SEL", "all (default), index ranges like 0-99,200, or TEXT (its characters; text:TEXT forces)"},
    {"--fill", "RULE", "auto (default), nonzero or evenodd, in both engines", "auto,nonzero,evenodd"},
    GLYPHSCAN_FLATTEN_OPTIONS,
    {"--truth", nullptr, "also measure both engines against the exact coverage"},
    {"--mode", "MODE", "gray (default: coverage), lcd or lcd-v (sub-pixels, against FreeType's LCD rendering; sizes default 8,12,16,24) or sdf (FreeType's sdf renderer against the exact distance field; sizes default 16,32)", "gray,lcd,lcd-v,sdf"},
    {"--lcd-filter", "NAME", "with --mode lcd or lcd-v: FreeType's filter, default, light or none, in both engines", "default,light,none"},
    {"--spread", "PX", "with --mode sdf: the field's spread, 2 to 32 whole pixels (default 8)"},
    {"--jobs", "N", "threads (default: all cores)"},
    {"--worst", "N", "list (and draw) the N worst glyphs (default 10, at most 1000; the contact sheet shows the first 100)"},
    {"--json", "FILE", "write the whole report as JSON"},
    {"--html", "FILE", "write a report page to open in a browser: every glyph in a grid, and its pictures at every size (with --fonts: an index page of the fonts, worst first, each linking to its own page)"},
    {"--diff-dir", "DIR", "write ours | FreeType | difference pictures of the worst glyphs, and a contact sheet"},
    {"--max-diff", "N", "exit 1 when a glyph's max difference exceeds N levels"},
    {"--mean-diff", "X", "exit 1 when a glyph's mean difference over inked pixels exceeds X levels"},
    GLYPHSCAN_CORPUS_OPTIONS,
};

constexpr CommandSpec kSpec = {
    "compare",
    "Renders every selected glyph at every size through our pipeline and through FreeType's smooth\n"
    "rasterizer on the same outline and pixel grid, and reports the differences (levels of 255).",
    "glyphscan compare [--font F] [--sizes 8,16,...] [--phases N] [--json FILE] [--html FILE] [--diff-dir DIR] [--max-diff N]",
    kOptions,
};

std::string glyph_label(const Font& font, unsigned g) {
  const std::string name = printable(font.glyph_name(g));  // shown on the terminal
  return std::to_string(g) + (name.empty() ? "" : " (" + name + ")");
}

void write_pictures(const std::string& dir, Font& font, const CompareOptions& o,
                    const std::vector<const GlyphComparison*>& worst) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!std::filesystem::is_directory(dir)) throw Error("--diff-dir: cannot create directory '" + dir + "'");
  std::vector<RgbaImage> tiles;
  GlyphRender r;
  int rank = 0;
  for (const GlyphComparison* g : worst) {
    font.set_pixel_size(g->px);
    FT_Outline& ft = font.load_outline(g->glyph, o.hinting);
    const Placement place = compare_placement(ft, g->worst_phase, o.phases);
    constexpr int kTargetPx = 240, kMaxScale = 24;
    const int scale = std::clamp(kTargetPx / std::max(place.width, place.height), 1, kMaxScale);
    const auto [width, height] = diff_triptych_size(place.width, place.height, scale);
    check_canvas_size(width, height);  // before the glyph is rendered again
    render_glyph_both(font, ft, place, o, r);
    RgbaImage picture = diff_triptych(r.ours, r.freetype, scale);
    char name[96];
    std::snprintf(name, sizeof name, "worst-%02d-glyph-%u-%spx.png", ++rank, g->glyph, exact_number(g->px).c_str());
    write_png((std::filesystem::path(dir) / name).string(), picture);
    tiles.push_back(std::move(picture));
  }
  constexpr int kSheetColumns = 4;
  write_png((std::filesystem::path(dir) / "contact-sheet.png").string(), contact_sheet(tiles, kSheetColumns));
}

}  // namespace

bool compare_instance(Font& font, const CompareOptions& o, const Args& args, JsonWriter& json, const std::optional<std::string>& diff_dir,
                      const std::optional<std::string>& html, const ReportRun& run, int worst_n);

constexpr int kMaxWorst = 1000;  // pictures that one command writes, all or none

// --mode lcd, lcd-v: the sub-pixels of both engines and the truth, a table per size; exit 0.
int run_compare_lcd(const Args& args) {
  refuse_options(args, {"--truth", "--phases", "--html", "--diff-dir", "--fill", "--freetype-overlap", "--instances", "--max-diff",
                        "--mean-diff", "--worst", "--spread", "--fonts", "--jsonl", "--resume", "--records"}, "--mode lcd or lcd-v");
  LcdCompareOptions o;
  if (const auto s = args.value("--sizes")) o.sizes = parse_number_list("--sizes", *s, kMinPixelSize, kMaxPixelSize);
  o.lcd.vertical = args.value("--mode") == "lcd-v";
  o.lcd.filter = parse_name(kLcdFilterNames, args.value("--lcd-filter").value_or("default"), "--lcd-filter");
  o.lcd.flattening = flattening_option(args);
  o.lcd.hinting = parse_hinting(args.value("--hinting").value_or("none"));
  o.jobs = jobs_option(args);
  Font font = open_font_option(args);
  o.glyphs = parse_glyphs(args.value("--glyphs").value_or("all"), font);
  LcdReport report;
  {
    Progress progress("compare");
    report = compare_lcd(font, o, [&](std::size_t done, std::size_t total) { progress.update(done, total); });
  }
  std::printf("glyphscan compare --mode %s: %s (%s), %s filter, ours %s: sub-pixels in levels of 255, max / mean over inked\n",
              o.lcd.vertical ? "lcd-v" : "lcd", printable(font.name()).c_str(), font.instance_label().c_str(), name_of(kLcdFilterNames, o.lcd.filter),
              describe(o.lcd.flattening).c_str());
  std::printf("%8s %7s %18s %18s %18s\n", "px", "glyphs", "ours / FreeType", "ours / truth", "FreeType / truth");
  for (const LcdSizeSummary& s : report.sizes) {
    auto cell = [](const DiffStats& d) { return std::to_string(d.max_diff) + " / " + exact_number(std::round(d.mean_diff * 1000) / 1000); };
    std::printf("%8s %7d %18s %18s %18s   worst: %s\n", exact_number(s.px).c_str(), s.glyphs, cell(s.ours_freetype).c_str(),
                cell(s.ours_truth).c_str(), cell(s.freetype_truth).c_str(), glyph_label(font, s.worst_glyph).c_str());
  }
  if (report.failed_glyphs > 0) std::printf("%d glyph renders left out (they could not be loaded)\n", report.failed_glyphs);
  if (const auto path = args.value("--json")) {
    JsonWriter json;
    lcd_report_json(json, font, o, report);
    write_text_file(*path, json.str());
  }
  return 0;
}

// --mode sdf: the distance fields, a table per size; exit 0 (a measurement of FreeType, no thresholds).
int run_compare_sdf(const Args& args, std::span<const std::string> argv) {
  refuse_options(args, {"--truth", "--phases", "--diff-dir", "--flatten", "--tolerance", "--fill", "--freetype-overlap", "--lcd-filter",
                            "--instances", "--max-diff", "--mean-diff", "--fonts", "--jsonl", "--resume", "--records"}, "--mode sdf");
  SdfCompareOptions o;
  if (const auto s = args.value("--sizes")) o.sizes = parse_number_list("--sizes", *s, kMinPixelSize, kMaxPixelSize);
  o.spread_px = static_cast<int>(integer_option(args, "--spread", static_cast<long>(kDefaultSpreadPx), static_cast<long>(kMinSpreadPx),
                                                static_cast<long>(kMaxSpreadPx)));
  o.hinting = parse_hinting(args.value("--hinting").value_or("none"));
  o.jobs = jobs_option(args);
  Font font = open_font_option(args);
  o.glyphs = parse_glyphs(args.value("--glyphs").value_or("all"), font);
  SdfReport report;
  {
    Progress progress("compare");
    report = compare_sdf(font, o, [&](std::size_t done, std::size_t total) { progress.update(done, total); });
  }
  std::printf("glyphscan compare --mode sdf: %s (%s), spread %d px: FreeType's sdf renderer against the exact field\n",
              printable(font.name()).c_str(), font.instance_label().c_str(), o.spread_px);
  std::printf("%8s %7s %14s %15s %12s %14s %14s %10s %10s\n", "px", "glyphs", "FT max (px)", "FT mean (px)", "sign errors",
              "in glyphs", "ours max (px)", "ours ms", "FT ms");
  for (const SdfSizeSummary& s : report.sizes)
    std::printf("%8s %7d %14.3f %15.4f %12lld %14d %14.4f %10.1f %10.1f   worst: %s\n", exact_number(s.px).c_str(), s.glyphs, s.freetype_max_px,
                s.freetype_mean_px, static_cast<long long>(s.sign_errors), s.glyphs_with_sign_errors, s.ours_max_px, s.ours_ms, s.freetype_ms,
                glyph_label(font, s.worst_glyph).c_str());
  if (report.failed_glyphs > 0) std::printf("%d glyph renders left out (they could not be loaded or measured)\n", report.failed_glyphs);
  if (const auto path = args.value("--json")) {
    JsonWriter json;
    sdf_report_json(json, font, o, report);
    write_text_file(*path, json.str());
  }
  if (const auto html = args.value("--html"))
    write_text_file(*html, sdf_compare_html(font, o, report, static_cast<int>(integer_option(args, "--worst", 10, 0, kMaxWorst)),
                                            command_line("compare", argv)));
  return 0;
}

int run_compare(std::span<const std::string> argv) {
  const std::optional<Args> parsed = parse_command(argv, kSpec);
  if (!parsed) return 0;
  const Args& args = *parsed;
  if (!args.positional.empty()) throw Error("unexpected argument '" + args.positional[0] + "' (see glyphscan compare --help)");
  const std::string mode = args.value("--mode").value_or("gray");
  if (mode == "sdf") return run_compare_sdf(args, argv);
  if (mode == "lcd" || mode == "lcd-v") return run_compare_lcd(args);
  if (args.value("--spread")) throw Error("--spread goes with --mode sdf");
  if (args.value("--lcd-filter")) throw Error("--lcd-filter goes with --mode lcd or lcd-v");
  CompareOptions o;
  if (const auto s = args.value("--sizes")) o.sizes = parse_number_list("--sizes", *s, kMinPixelSize, kMaxPixelSize);
  o.phases = static_cast<int>(integer_option(args, "--phases", 1, 1, 64));
  o.hinting = parse_hinting(args.value("--hinting").value_or("none"));
  o.fill = parse_fill(args.value("--fill").value_or("auto"));
  o.flattening = flattening_option(args);
  o.freetype_overlap = freetype_overlap_option(args);
  o.truth = args.flag("--truth");
  o.jobs = jobs_option(args);
  const int worst_n = static_cast<int>(integer_option(args, "--worst", 10, 0, kMaxWorst));
  // Thresholds; a glyph fails when it exceeds either.
  const long max_diff = integer_option(args, "--max-diff", 255, 0, 255);
  const double mean_diff = number_option(args, "--mean-diff", 255, 0, 255);
  ReportRun run{command_line("compare", argv), {}, {}};
  if (args.value("--max-diff")) run.max_diff = max_diff;
  if (args.value("--mean-diff")) run.mean_diff = mean_diff;
  if (const std::vector<CorpusFont> fonts = corpus_option(args); !fonts.empty()) {
    CorpusOptions options;
    options.compare = o;
    options.compare_max_diff = run.max_diff;
    options.compare_mean_diff = run.mean_diff;
    return run_corpus(CorpusCommand::Compare, args, options, argv, fonts);
  }
  refuse_corpus_options(args);

  Font font = open_font_option(args);
  o.glyphs = parse_glyphs(args.value("--glyphs").value_or("all"), font);
  const bool several = args.value("--instances").has_value();
  OutputBatch outputs;  // the JSON and the pictures: all of them or none
  const bool failed = run_instances(args, font, [&](std::size_t k, JsonWriter& json) {
    std::optional<std::string> diff_dir = args.value("--diff-dir");
    if (diff_dir && several) diff_dir = (std::filesystem::path(*diff_dir) / ("instance-" + std::to_string(k + 1))).string();
    std::optional<std::string> html = args.value("--html");
    if (html) html = instance_path(*html, k, several);
    return compare_instance(font, o, args, json, diff_dir, html, run, worst_n);
  });
  report_written("compare", args, outputs.commit());
  return failed ? 1 : 0;
}

// One instance: the comparison, its tables and pictures, its JSON object added to `json`; whether a glyph
// failed the thresholds.
bool compare_instance(Font& font, const CompareOptions& options, const Args& args, JsonWriter& json, const std::optional<std::string>& diff_dir,
                      const std::optional<std::string>& html, const ReportRun& run, int worst_n) {
  CompareReport report;
  CompareOptions o = options;
  const std::size_t glyph_count = o.glyphs.empty() ? static_cast<std::size_t>(font.num_glyphs()) : o.glyphs.size();
  std::optional<CompareHtmlData> pictures;  // for --html: every glyph's pictures, kept as they are made
  if (html) {
    // The page's pictures are counted from the glyphs' boxes before any work (a glyph load each), so that
    // a page past the budget is refused at once, not after the whole comparison.
    const std::size_t bytes = CompareHtmlData::estimate_bytes(font, o);
    if (bytes > CompareHtmlData::kMaxPictureBytes)
      throw Error("--html: the page's pictures would pass the " + std::to_string(CompareHtmlData::kMaxPictureBytes >> 20) +
                  " MiB a page holds (counted from the glyphs' boxes, before any work); select fewer glyphs (--glyphs) or sizes");
    pictures.emplace(o, glyph_count);
    o.on_glyph = pictures->keeper();
  }
  {
    Progress progress("compare");
    report = compare_font(font, o, [&](std::size_t done, std::size_t total) { progress.update(done, total); });
  }

  std::printf("glyphscan compare: %s (%s), flatten %s, %d phase%s, hinting %s, FreeType overlap %s\n\n", printable(font.name()).c_str(),
              font.instance_label().c_str(), describe(o.flattening).c_str(), o.phases, o.phases == 1 ? "" : "s",
              args.value("--hinting").value_or("none").c_str(), name_of(o.freetype_overlap));
  std::printf("%8s %8s %12s %5s %8s %9s  %s\n", "px", "glyphs", "pixels", "max", "mean", "within2", "worst glyph");
  for (const SizeSummary& s : report.sizes)
    std::printf("%8g %8d %12lld %5d %8.3f %8.2f%%  %s\n", s.px, s.glyphs, static_cast<long long>(s.stats.pixels),
                s.stats.max_diff, s.stats.mean_diff, s.stats.inked ? 100.0 * s.stats.within2 / s.stats.inked : 100.0,
                glyph_label(font, s.worst_glyph).c_str());
  if (o.truth) {
    std::printf("\nagainst the exact coverage (chords to %s px):\n", exact_number(kTruthTolerancePx).c_str());
    std::printf("%8s %10s %10s %10s %10s  %s\n", "px", "ours max", "ours mean", "FT max", "FT mean", "closer");
    for (const SizeSummary& s : report.sizes)
      std::printf("%8g %10d %10.3f %10d %10.3f  %s\n", s.px, s.ours_truth.max_diff, s.ours_truth.mean_diff,
                  s.freetype_truth.max_diff, s.freetype_truth.mean_diff,
                  s.ours_truth.mean_diff <= s.freetype_truth.mean_diff ? "ours" : "FreeType");
  }
  const bool any_overlapping = std::any_of(report.sizes.begin(), report.sizes.end(), [](const SizeSummary& s) { return s.overlapping.glyphs > 0; });
  if (any_overlapping) {
    std::printf("\nglyphs whose contours overlap (FreeType counts the overlaps twice; we do not):\n");
    std::printf("%8s %8s %5s %8s", "px", "glyphs", "max", "mean");
    if (o.truth) std::printf(" %10s %10s %10s %10s %10s %10s", "ours max", "ours mean", "ours >8", "FT max", "FT mean", "FT >8");
    std::printf("%s", o.truth ? "   (>8: glyphs more than 8 levels off somewhere)" : "");
    std::printf("\n");
    for (const SizeSummary& s : report.sizes) {
      const GlyphGroup& v = s.overlapping;
      std::printf("%8g %8d %5d %8.3f", s.px, v.glyphs, v.stats.max_diff, v.stats.mean_diff);
      if (o.truth)
        std::printf(" %10d %10.3f %10d %10d %10.3f %10d", v.ours_truth.max_diff, v.ours_truth.mean_diff, v.ours_truth_over8,
                    v.freetype_truth.max_diff, v.freetype_truth.mean_diff, v.freetype_truth_over8);
      std::printf("\n");
    }
  }

  std::vector<const GlyphComparison*> ranked;
  for (const GlyphComparison& g : report.glyphs)
    if (g.error.empty()) ranked.push_back(&g);
  std::sort(ranked.begin(), ranked.end(), [](const GlyphComparison* a, const GlyphComparison* b) {
    if (a->stats.max_diff != b->stats.max_diff) return a->stats.max_diff > b->stats.max_diff;
    return a->stats.mean_diff > b->stats.mean_diff;
  });
  if (ranked.size() > static_cast<std::size_t>(worst_n)) ranked.resize(worst_n);
  if (!ranked.empty()) {
    std::printf("\nworst %zu:\n%8s %22s %5s %8s %8s %7s %7s %7s\n", ranked.size(), "px", "glyph", "max", "mean", "psnr",
                ">2", ">8", ">32");
    for (const GlyphComparison* g : ranked)
      std::printf("%8g %22s %5d %8.3f %8.1f %7lld %7lld %7lld\n", g->px, glyph_label(font, g->glyph).c_str(),
                  g->stats.max_diff, g->stats.mean_diff, g->stats.psnr, static_cast<long long>(g->stats.over2),
                  static_cast<long long>(g->stats.over8), static_cast<long long>(g->stats.over32));
  }
  if (report.failed_glyphs) {
    const auto first = std::find_if(report.glyphs.begin(), report.glyphs.end(), [](const GlyphComparison& g) { return !g.error.empty(); });
    std::printf("\n%d glyph renders could not be compared and were left out (the first: %s; each in the JSON).\n", report.failed_glyphs,
                printable(first->error).c_str());
  }
  if (report.color_glyphs)
    std::printf("\n%d glyph%s a colour form (COLR layers): compared by %s outlines; render and glyph --color draw %s in colour.\n",
                report.color_glyphs, report.color_glyphs == 1 ? " has" : "s have", report.color_glyphs == 1 ? "its" : "their",
                report.color_glyphs == 1 ? "it" : "them");

  if (args.value("--json")) compare_report_json(json, font, o, report);
  if (diff_dir) write_pictures(*diff_dir, font, o, ranked);
  if (html) write_text_file(*html, compare_html(font, o, report, *pictures, run));

  const std::vector<const GlyphComparison*> offenders = glyphs_over_thresholds(report, run.max_diff, run.mean_diff);
  if (!offenders.empty()) {
    constexpr std::size_t kListed = 20;
    std::printf("\nFAIL: %zu glyph render%s over the thresholds", offenders.size(), offenders.size() == 1 ? "" : "s");
    if (run.max_diff) std::printf(" --max-diff %ld", *run.max_diff);
    if (run.mean_diff) std::printf(" --mean-diff %s", exact_number(*run.mean_diff).c_str());
    std::printf(":\n");
    for (std::size_t i = 0; i < std::min(kListed, offenders.size()); ++i)
      std::printf("  glyph %s at %s px: max %d, mean %.3f\n", glyph_label(font, offenders[i]->glyph).c_str(),
                  exact_number(offenders[i]->px).c_str(), offenders[i]->stats.max_diff, offenders[i]->stats.mean_diff);
    if (offenders.size() > kListed) std::printf("  ... and %zu more\n", offenders.size() - kListed);
    return true;
  }
  return false;
}

}  // namespace glyphscan::cli
