#include "glyphscan/font/freetype.hpp"
#include "glyphscan/tools/report_html.hpp"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string_view>
#include <utility>

#include "glyphscan/font/json.hpp"
#include "glyphscan/font/parallel.hpp"
#include "glyphscan/font/png.hpp"
#include "glyphscan/raster/error.hpp"
#include "glyphscan/raster/outline.hpp"
#include "glyphscan/raster/raster.hpp"
#include "glyphscan/raster/utf8.hpp"

#ifndef GLYPHSCAN_REPORT_DIR
#error "GLYPHSCAN_REPORT_DIR must name the directory of the report page sources"
#endif

// The page sources (src/report), embedded as the default font is (.incbin, hidden symbols), each followed
// by a 0 byte.
#define GLYPHSCAN_EMBED(name, file)                                              \
  asm(".section .rodata\n"                                                       \
      ".global glyphscan_report_" #name "\n"                                     \
      ".hidden glyphscan_report_" #name "\n"                                     \
      "glyphscan_report_" #name ":\n"                                            \
      ".incbin \"" GLYPHSCAN_REPORT_DIR "/" file "\"\n"                          \
      ".byte 0\n"                                                                \
      ".previous\n");                                                            \
  extern "C" const char glyphscan_report_##name[];
GLYPHSCAN_EMBED(page, "page.html")
GLYPHSCAN_EMBED(css, "report.css")
GLYPHSCAN_EMBED(js, "report.js")
GLYPHSCAN_EMBED(compare_html, "compare.html")
GLYPHSCAN_EMBED(compare_css, "compare.css")
GLYPHSCAN_EMBED(compare_js, "compare.js")
GLYPHSCAN_EMBED(lint_html, "lint.html")
GLYPHSCAN_EMBED(lint_css, "lint.css")
GLYPHSCAN_EMBED(lint_js, "lint.js")
GLYPHSCAN_EMBED(diff_html, "diff.html")
GLYPHSCAN_EMBED(diff_css, "diff.css")
GLYPHSCAN_EMBED(diff_js, "diff.js")
GLYPHSCAN_EMBED(index_html, "index.html")
GLYPHSCAN_EMBED(index_css, "index.css")
GLYPHSCAN_EMBED(index_js, "index.js")
#undef GLYPHSCAN_EMBED

namespace glyphscan {

std::string html_escape(std::string_view s) {  // as ASCII
  std::string out;
  for (const char32_t c : decode_utf8(s).text) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else if (c == '"') out += "&quot;";
    else if (c < 0x80) out += static_cast<char>(c);
    else out += "&#" + std::to_string(static_cast<std::uint32_t>(c)) + ";";
  }
  return out;
}

namespace {

void put_varint(std::vector<std::uint8_t>& out, std::uint64_t v) {
  while (v >= 0x80) {
    out.push_back(static_cast<std::uint8_t>(v | 0x80));
    v >>= 7;
  }
  out.push_back(static_cast<std::uint8_t>(v));
}

void put_signed(std::vector<std::uint8_t>& out, std::int64_t v) {  // zigzag: small magnitudes, small bytes
  put_varint(out, (static_cast<std::uint64_t>(v) << 1) ^ static_cast<std::uint64_t>(v >> 63));
}

// Point tags as the page reads them: 0 on the curve, 1 conic control, 2 cubic control.
int tag_code(char tag) {
  switch (FT_CURVE_TAG(tag)) {
    case FT_CURVE_TAG_ON: return 0;
    case FT_CURVE_TAG_CONIC: return 1;
    default: return 2;
  }
}

// zlib's default level: level 9 makes the pages 5% smaller and takes 14 times as long.
std::vector<std::uint8_t> deflate(const std::vector<std::uint8_t>& bytes) {
  uLongf size = compressBound(static_cast<uLong>(bytes.size()));
  std::vector<std::uint8_t> out(size);
  if (compress2(out.data(), &size, bytes.data(), static_cast<uLong>(bytes.size()), Z_DEFAULT_COMPRESSION) != Z_OK)
    throw Error("report page: compressing its data failed");
  out.resize(size);
  return out;
}

// The pages are windows-1252, in which each of the 256 byte values is one character: the chunks of
// pictures go in as their own bytes, 1.6% larger, where base64 would be 33% larger (24 MB against 19 MB
// for the bundled font). Four bytes are escaped as '=' and the byte + 64: NUL and CR, which the HTML
// parser replaces, '<', which could end the script element, and '=' itself. Everything else in a page
// is ASCII: the sources are (page() checks), and text from the font is escaped (JSON \u, HTML &#N;).
std::string script_bytes(const std::vector<std::uint8_t>& bytes) {
  std::string out;
  out.reserve(bytes.size() + bytes.size() / 32);
  for (std::uint8_t b : bytes) {
    if (b == 0 || b == '\r' || b == '<' || b == '=') {
      out += '=';
      b = static_cast<std::uint8_t>(b + 64);
    }
    out += static_cast<char>(b);
  }
  return out;
}

// JSON as ASCII, safe inside a <script> element: non-ASCII as \u escapes, and '<' too, so that no "</script"
// or "<!--" in a font's names can end or change the element.
std::string script_json(std::string_view json) {
  std::string out;
  auto unit = [&](unsigned u) {
    char b[16];
    std::snprintf(b, sizeof b, "\\u%04x", u);
    out += b;
  };
  for (const char32_t c : decode_utf8(json).text) {
    if (c == '<') unit(c);
    else if (c < 0x80) out += static_cast<char>(c);
    else if (c < 0x10000) unit(static_cast<unsigned>(c));
    else {
      unit(0xd800 + ((static_cast<unsigned>(c) - 0x10000) >> 10));
      unit(0xdc00 + ((static_cast<unsigned>(c) - 0x10000) & 0x3ff));
    }
  }
  return out;
}


// The page template with its placeholders (/*@NAME@*/) filled in, in one pass over the template, so that
// no inserted text (a font's name) is ever taken for a placeholder.
std::string fill_template(std::string_view page, std::initializer_list<std::pair<std::string_view, std::string_view>> parts) {
  std::string out;
  std::size_t at = 0;
  for (std::size_t mark; (mark = page.find("/*@", at)) != std::string_view::npos;) {
    const std::size_t end = page.find("@*/", mark + 3);
    if (end == std::string_view::npos) throw Error("report page template: an unclosed placeholder");
    const std::string_view name = page.substr(mark + 3, end - mark - 3);
    const auto part = std::find_if(parts.begin(), parts.end(), [&](const auto& p) { return p.first == name; });
    if (part == parts.end()) throw Error("report page template: unknown placeholder " + std::string(name));
    out.append(page.substr(at, mark - at)).append(part->second);
    at = end + 3;
  }
  out.append(page.substr(at));
  if (out.size() > kMaxReportBytes) throw Error("report page would be larger than 1 GiB; select fewer glyphs or sizes");
  return out;
}

// One page's own parts, set into page.html around the shared report.css and report.js.
struct PageSources {
  const char* heading;
  const char* body;
  const char* css;
  const char* js;
};
constexpr PageSources kComparePage{"glyphscan compare", glyphscan_report_compare_html, glyphscan_report_compare_css, glyphscan_report_compare_js};
constexpr PageSources kLintPage{"glyphscan lint", glyphscan_report_lint_html, glyphscan_report_lint_css, glyphscan_report_lint_js};
constexpr PageSources kDiffPage{"glyphscan diff", glyphscan_report_diff_html, glyphscan_report_diff_css, glyphscan_report_diff_js};
constexpr PageSources kIndexPage{"glyphscan: fonts", glyphscan_report_index_html, glyphscan_report_index_css, glyphscan_report_index_js};

std::string page(const PageSources& sources, std::string_view title, const std::string& data, const std::string& head = "",
                 const std::string& chunks = "") {
  for (const char* text : {glyphscan_report_page, glyphscan_report_css, glyphscan_report_js, sources.body, sources.css, sources.js})
    for (const char* c = text; *c; ++c)
      if (static_cast<unsigned char>(*c) >= 0x80) throw Error("report page sources must be ASCII (see script_bytes)");
  return fill_template(glyphscan_report_page, {{"TITLE", html_escape(title)}, {"HEADING", sources.heading}, {"CSS", glyphscan_report_css},
                                               {"PAGE_CSS", sources.css}, {"DATA", script_json(data)}, {"HEAD", head},
                                               {"BODY", sources.body}, {"JS", glyphscan_report_js}, {"PAGE_JS", sources.js},
                                               {"CHUNKS", chunks}});
}

// The glyph list of the page: [index, name, code point or -1] each.
std::string glyph_table(const Font& font, const std::vector<unsigned>& glyphs) {
  std::string out = "[";
  for (std::size_t i = 0; i < glyphs.size(); ++i) {
    const std::optional<char32_t> u = font.unicode_of(glyphs[i]);
    out += (i ? ",[" : "[") + std::to_string(glyphs[i]) + "," + json_escape(font.glyph_name(glyphs[i])) + "," +
           (u ? std::to_string(static_cast<std::uint32_t>(*u)) : "-1") + "]";
  }
  return out + "]";
}

// A figure for the page, to `decimals` places (null when not finite: an identical picture's PSNR).
std::string number(double v, int decimals = 3) {
  if (!std::isfinite(v)) return "null";
  const double unit = std::pow(10.0, decimals);
  return exact_number(std::round(v * unit) / unit);
}

// Thumbnails for the grid: each glyph by our filler, at most kThumbEmPx and shrunk to fit its cell, dark
// ink on white (the page multiplies it with the cell's colour), in one gray PNG of kThumbColumns cells a row.
constexpr int kThumbCell = 36, kThumbEmPx = 26, kThumbColumns = 64;

std::string thumbnail_atlas(Font& font, const std::vector<unsigned>& glyphs, Hinting hinting) {
  const int rows = std::max<int>(1, static_cast<int>((glyphs.size() + kThumbColumns - 1) / kThumbColumns));
  GrayImage atlas(kThumbColumns * kThumbCell, rows * kThumbCell, 255);
  Outline outline;
  Renderer renderer;
  GrayImage coverage;
  for (std::size_t i = 0; i < glyphs.size(); ++i) {
    try {
      font.set_pixel_size(kThumbEmPx);
      FT_Outline* ft = &font.load_outline(glyphs[i], hinting);
      Placement place = fit_canvas(*ft, 0);
      if (const int largest = std::max(place.width, place.height); largest > kThumbCell - 2) {
        font.set_pixel_size(std::max(kMinPixelSize, double{kThumbEmPx} * (kThumbCell - 2) / largest));
        ft = &font.load_outline(glyphs[i], hinting);
        place = fit_canvas(*ft, 0);
      }
      if (place.width > kThumbCell || place.height > kThumbCell) continue;  // a glyph no size makes small
      convert_outline(*ft, place, outline);
      coverage.resize(place.width, place.height);
      renderer.render(outline, Flattening{}, coverage);
      const int x0 = static_cast<int>(i % kThumbColumns) * kThumbCell + (kThumbCell - place.width) / 2;
      const int y0 = static_cast<int>(i / kThumbColumns) * kThumbCell + (kThumbCell - place.height) / 2;
      for (int y = 0; y < place.height; ++y)
        for (int x = 0; x < place.width; ++x) atlas.at(x0 + x, y0 + y) = static_cast<std::uint8_t>(255 - coverage.at(x, y));
    } catch (const Error&) {
      // An unloadable glyph keeps an empty cell; the grid marks it as failed from its figures.
    }
  }
  return script_bytes(encode_png(atlas));
}

std::string run_fields(const Font& font, const ReportRun& run) {
  std::string out = "\"font\":" + json_escape(font.name()) + ",\"instance\":" + json_escape(font.instance_label()) +
                    ",\"format\":" + json_escape(font.format()) + ",\"units_per_em\":" + std::to_string(font.metrics().units_per_em) +
                    ",\"command\":" + json_escape(run.command_line);
  out += ",\"max_diff\":" + (run.max_diff ? std::to_string(*run.max_diff) : std::string("null"));
  out += ",\"mean_diff\":" + (run.mean_diff ? number(*run.mean_diff) : std::string("null"));
  return out;
}

}  // namespace

CompareHtmlData::CompareHtmlData(const CompareOptions& o, std::size_t glyphs)
    : items_(o.sizes.size() * glyphs), glyphs_(glyphs), sizes_(o.sizes.size()), truth_(o.truth),
      outline_size_(o.hinting == Hinting::None ? static_cast<std::size_t>(std::max_element(o.sizes.begin(), o.sizes.end()) - o.sizes.begin())
                                               : o.sizes.size()) {}

namespace {
// The bytes keep() counts for one item.
std::size_t item_bytes(const FT_Outline& ft, const Placement& place, bool truth) {
  const std::size_t pixels = static_cast<std::size_t>(place.width) * static_cast<std::size_t>(place.height);
  return pixels * (truth ? 3 : 2) + 16 * static_cast<std::size_t>(ft.n_points);
}
}  // namespace

std::size_t CompareHtmlData::estimate_bytes(Font& font, const CompareOptions& o) {
  std::size_t total = 0;
  const std::size_t count = o.glyphs.empty() ? static_cast<std::size_t>(font.num_glyphs()) : o.glyphs.size();
  for (const double px : o.sizes) {
    font.set_pixel_size(px);
    for (std::size_t i = 0; i < count && total <= kMaxPictureBytes; ++i) {
      try {
        const FT_Outline& ft = font.load_outline(o.glyphs.empty() ? static_cast<unsigned>(i) : o.glyphs[i], o.hinting);
        const Placement place = compare_placement(ft, 0, o.phases);
        if (!too_large_to_compare(place, px)) total += item_bytes(ft, place, o.truth);
      } catch (const Error&) {  // left out of the comparison too
      }
    }
  }
  return total;
}

void CompareHtmlData::keep(std::size_t index, const FT_Outline& ft, const Placement& place, const GlyphRender& render) {
  Item& item = items_.at(index);
  if ((kept_bytes_ += item_bytes(ft, place, truth_)) > kMaxPictureBytes) return;
  item.kept = true;
  item.width = place.width;
  item.height = place.height;
  item.x64 = place.origin.x64;
  item.y64 = place.origin.y64;
  const auto ours = render.ours.pixels();
  item.planes.assign(ours.begin(), ours.end());
  // The others as differences from ours, modulo 256: mostly zero, so they deflate to almost nothing.
  for (const GrayImage* other : {&render.freetype, &render.truth}) {
    if (other == &render.truth && !truth_) continue;
    const auto pixels = other->pixels();
    if (pixels.size() != ours.size()) throw Error("report page: images of one glyph differ in size");
    for (std::size_t k = 0; k < ours.size(); ++k) item.planes.push_back(static_cast<std::uint8_t>(pixels[k] - ours[k]));
  }
  item.outline.clear();
  const std::size_t size = index / glyphs_;
  if (outline_size_ != sizes_ && size != outline_size_) return;
  // The outline relative to the pen (26.6, y down), each point a delta from the one before.
  put_varint(item.outline, static_cast<std::uint64_t>(ft.n_contours));
  std::int64_t last_x = 0, last_y = 0;
  int first = 0;
  for (int c = 0; c < ft.n_contours; ++c) {
    const int end = ft.contours[c];
    put_varint(item.outline, static_cast<std::uint64_t>(end - first + 1));
    for (int k = first; k <= end; ++k) {
      const std::int64_t x = ft.points[k].x, y = -std::int64_t{ft.points[k].y};
      item.outline.push_back(static_cast<std::uint8_t>(tag_code(ft.tags[k])));
      put_signed(item.outline, x - last_x);
      put_signed(item.outline, y - last_y);
      last_x = x;
      last_y = y;
    }
    first = end + 1;
  }
}

decltype(CompareOptions::on_glyph) CompareHtmlData::keeper() {
  return [this](std::size_t item, const FT_Outline& ft, const Placement& place, const GlyphRender& render) {
    keep(item, ft, place, render);
  };
}

std::vector<std::uint8_t> CompareHtmlData::chunk(std::size_t c) const {
  // Glyph-major within the chunk; items_ is size-major, as CompareReport::glyphs.
  std::vector<const Item*> items;
  for (std::size_t g = c * kChunkGlyphs; g < std::min(glyphs_, (c + 1) * kChunkGlyphs); ++g)
    for (std::size_t s = 0; s < sizes_; ++s) items.push_back(&items_[s * glyphs_ + g]);
  std::vector<std::uint8_t> bytes;
  for (const Item* i : items) {
    put_varint(bytes, i->kept);
    if (!i->kept) continue;
    put_varint(bytes, static_cast<std::uint64_t>(i->width));
    put_varint(bytes, static_cast<std::uint64_t>(i->height));
    put_signed(bytes, i->x64);
    put_signed(bytes, i->y64);
    put_varint(bytes, !i->outline.empty());
  }
  // Plane by plane: deflate's codes fit coverage, then differences, then outlines, 13% smaller than mixed.
  const int planes = truth_ ? 3 : 2;
  for (int p = 0; p < planes; ++p)
    for (const Item* i : items) {
      const std::size_t n = static_cast<std::size_t>(i->width) * static_cast<std::size_t>(i->height);
      if (i->kept) bytes.insert(bytes.end(), i->planes.begin() + static_cast<std::ptrdiff_t>(p * n), i->planes.begin() + static_cast<std::ptrdiff_t>((p + 1) * n));
    }
  for (const Item* i : items) bytes.insert(bytes.end(), i->outline.begin(), i->outline.end());
  return deflate(bytes);
}

std::string compare_html(Font& font, const CompareOptions& o, const CompareReport& report, const CompareHtmlData& data,
                         const ReportRun& run) {
  if (data.over_budget())
    throw Error("report page: the pictures of every glyph at every size would take more than 2 GiB; select fewer "
                "glyphs (--glyphs) or sizes (--sizes)");
  const std::size_t sizes = o.sizes.size();
  std::vector<unsigned> glyphs;  // report.glyphs is size-major: its first size lists them all
  for (std::size_t i = 0; i < report.glyphs.size() / sizes; ++i) glyphs.push_back(report.glyphs[i].glyph);

  std::string json = "{" + run_fields(font, run);
  json += ",\"flatten\":" + json_escape(describe(o.flattening)) + ",\"hinting\":" + json_escape(name_of(o.hinting)) +
          ",\"phases\":" + std::to_string(o.phases) +
          ",\"fill\":" + json_escape(fill_name(o.fill)) +
          ",\"freetype_overlap\":" + json_escape(name_of(o.freetype_overlap)) + ",\"truth\":" + (o.truth ? "true" : "false") +
          ",\"truth_tolerance_px\":" + exact_number(kTruthTolerancePx);
  json += ",\"thumb\":{\"cell\":" + std::to_string(kThumbCell) + ",\"columns\":" + std::to_string(kThumbColumns) + "}";
  json += ",\"summary\":[";
  for (std::size_t s = 0; s < report.sizes.size(); ++s) {
    const SizeSummary& v = report.sizes[s];
    json += (s ? ",{" : "{") + std::string("\"px\":") + exact_number(v.px) + ",\"glyphs\":" + std::to_string(v.glyphs) +
            ",\"max\":" + std::to_string(v.stats.max_diff) + ",\"mean\":" + number(v.stats.mean_diff) +
            ",\"within2\":" + number(v.stats.inked ? 100.0 * v.stats.within2 / v.stats.inked : 100.0) +
            ",\"worst_glyph\":" + std::to_string(v.worst_glyph) + ",\"overlapping\":" + std::to_string(v.overlapping.glyphs);
    if (o.truth)
      json += ",\"ours_truth_max\":" + std::to_string(v.ours_truth.max_diff) + ",\"ours_truth_mean\":" + number(v.ours_truth.mean_diff) +
              ",\"ft_truth_max\":" + std::to_string(v.freetype_truth.max_diff) +
              ",\"ft_truth_mean\":" + number(v.freetype_truth.mean_diff);
    json += "}";
  }
  json += "],\"sizes\":[";
  for (std::size_t s = 0; s < sizes; ++s) json += (s ? "," : "") + exact_number(o.sizes[s]);
  json += "],\"glyphs\":" + glyph_table(font, glyphs);
  // Per glyph, per size: [max, mean, psnr, ours-truth max, mean, FreeType-truth max, mean, overlapping,
  // worst phase], or the error message of a glyph FreeType could not load.
  json += ",\"stats\":[";
  for (std::size_t i = 0; i < glyphs.size(); ++i) {
    json += i ? ",[" : "[";
    for (std::size_t s = 0; s < sizes; ++s) {
      const GlyphComparison& g = report.glyphs[s * glyphs.size() + i];
      json += s ? "," : "";
      if (!g.error.empty()) {
        json += json_escape(g.error);
        continue;
      }
      json += "[" + std::to_string(g.stats.max_diff) + "," + number(g.stats.mean_diff) + "," + number(g.stats.psnr, 1);
      if (o.truth)
        json += "," + std::to_string(g.ours_truth.max_diff) + "," + number(g.ours_truth.mean_diff) + "," +
                std::to_string(g.freetype_truth.max_diff) + "," + number(g.freetype_truth.mean_diff);
      else
        json += ",null,null,null,null";
      json += std::string(",") + (g.overlapping ? "1" : "0") + "," + std::to_string(g.worst_phase) + "]";
    }
    json += "]";
  }
  json += "],\"chunk_glyphs\":" + std::to_string(CompareHtmlData::kChunkGlyphs) + "}";

  // The pictures, deflated chunk by chunk in parallel.
  std::vector<std::string> encoded(data.chunks());
  parallel_for(encoded.size(), o.jobs, [&](std::size_t c) { encoded[c] = script_bytes(data.chunk(c)); });
  std::string scripts;
  std::size_t total = 0;
  for (const std::string& e : encoded) total += e.size() + 64;
  if (total > kMaxReportBytes) throw Error("report page would be larger than 1 GiB; select fewer glyphs or sizes");
  scripts.reserve(total);
  for (std::size_t c = 0; c < encoded.size(); ++c)
    scripts += "<script type=\"application/octet-stream\" id=\"chunk-" + std::to_string(c) + "\">" + encoded[c] + "</script>\n";
  const std::string thumbnails =
      "<script type=\"application/octet-stream\" id=\"thumbnails\">" + thumbnail_atlas(font, glyphs, o.hinting) + "</script>";
  return page(kComparePage, font.name() + " — glyphscan compare", json, thumbnails, scripts);
}

std::string lint_html(Font& font, const std::vector<unsigned>& glyphs, const LintOptions& options,
                      const std::vector<LintResult>& results, const ReportRun& run) {
  std::vector<unsigned> shown;  // the glyphs with issues, each with its font-unit outline
  std::string outlines = "[", issues = "[";
  for (std::size_t i = 0; i < results.size(); ++i) {
    if (results[i].issues.empty()) continue;
    std::string contours = "[";
    try {
      const FT_Outline& ft = font.load_unscaled(glyphs[i]);
      int first = 0;
      for (int c = 0; c < ft.n_contours; ++c) {
        contours += c ? ",[" : "[";
        for (int k = first; k <= ft.contours[c]; ++k)
          contours += (k > first ? "," : "") + std::to_string(ft.points[k].x) + "," + std::to_string(ft.points[k].y) + "," +
                      std::to_string(tag_code(ft.tags[k]));
        contours += "]";
        first = ft.contours[c] + 1;
      }
    } catch (const Error&) {
      contours = "[";  // drawn as an empty glyph, its issues still listed
    }
    const auto [advance, lsb] = font.unscaled_advance_lsb();
    outlines += (shown.empty() ? "" : ",") + std::string("{\"contours\":") + contours + "],\"advance\":" + exact_number(advance) + "}";
    issues += shown.empty() ? "[" : ",[";
    for (std::size_t k = 0; k < results[i].issues.size(); ++k) {
      const LintIssue& is = results[i].issues[k];
      issues += (k ? ",[" : "[") + json_escape(is.check) + "," + json_escape(is.severity) + "," + std::to_string(is.contour) + "," +
                std::to_string(is.point) + "," + exact_number(is.at.x) + "," + exact_number(is.at.y) + "," + json_escape(is.message) + "]";
    }
    issues += "]";
    shown.push_back(glyphs[i]);
  }
  const LintSummary summary = summarize(results);
  std::string json = "{" + run_fields(font, run) + ",\"glyphs_checked\":" + std::to_string(glyphs.size());
  json += ",\"errors\":" + std::to_string(summary.errors) + ",\"warnings\":" + std::to_string(summary.warnings) +
          ",\"info\":" + std::to_string(summary.info) + ",\"joins\":[" + std::to_string(summary.joins_c0) + "," +
          std::to_string(summary.joins_g1) + "," + std::to_string(summary.joins_c1) + "]";
  json += ",\"checks\":[";
  bool first = true;
  for (const std::string& c : kLintChecks) {
    if (!options.checks.count(c)) continue;
    json += (first ? "" : ",") + json_escape(c);
    first = false;
  }
  json += "],\"metrics\":{\"ascender\":" + std::to_string(font.metrics().ascender) +
          ",\"descender\":" + std::to_string(font.metrics().descender) + "}";
  json += ",\"glyphs\":" + glyph_table(font, shown) + ",\"outlines\":" + outlines + "],\"issues\":" + issues + "]}";
  return page(kLintPage, font.name() + " — glyphscan lint", json);
}

std::string report_page(ReportPage kind, std::string_view title, const std::string& data_json) {
  return page(kind == ReportPage::Diff ? kDiffPage : kIndexPage, title, data_json);
}

}  // namespace glyphscan
