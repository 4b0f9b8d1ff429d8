#include "glyphscan/tools/compare_sdf.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "glyphscan/font/glyph.hpp"
#include "glyphscan/font/json.hpp"
#include "glyphscan/font/parallel.hpp"
#include "glyphscan/font/png.hpp"
#include "glyphscan/raster/utf8.hpp"
#include "glyphscan/tools/report_html.hpp"
#include "glyphscan/raster/distance.hpp"
#include "glyphscan/raster/error.hpp"

namespace glyphscan {
namespace {

// Text for the page: a font's names and glyph names with their control characters shown, then escaped.
std::string page_text(const std::string& text) { return html_escape(printable(text)); }

double milliseconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

void measure(Font& font, const SdfCompareOptions& o, SdfGlyphComparison& g) {
  auto start = std::chrono::steady_clock::now();
  const GlyphField ours = render_glyph_sdf(font, g.glyph, g.px, o.spread_px, Engine::Ours, o.hinting);
  g.ours_ms = milliseconds_since(start);
  start = std::chrono::steady_clock::now();
  const GlyphField ft = render_glyph_sdf(font, g.glyph, g.px, o.spread_px, Engine::FreeType, o.hinting);
  g.freetype_ms = milliseconds_since(start);
  const double spread = o.spread_px, step = spread / 128;
  double sum = 0;
  for (std::size_t i = 0; i < ours.field.distances.size(); ++i) {
    const double exact = ours.field.distances[i];
    if (std::abs(exact) >= spread) continue;
    const std::uint8_t byte = ft.bytes.pixels()[i];
    const double error = std::abs(ft.field.distances[i] - exact);
    g.freetype_max_px = std::max(g.freetype_max_px, error);
    sum += error;
    g.ours_max_px = std::max(g.ours_max_px, std::abs(sdf_distance(ours.bytes.pixels()[i], spread) - exact));
    g.sign_errors += (byte > 128 && exact <= -step) || (byte < 128 && exact >= step);
    ++g.pixels;
  }
  g.freetype_mean_px = g.pixels > 0 ? sum / static_cast<double>(g.pixels) : 0;
}

}  // namespace

SdfReport compare_sdf(const Font& font, const SdfCompareOptions& o, const std::function<void(std::size_t, std::size_t)>& progress) {
  std::vector<unsigned> glyphs = o.glyphs;
  if (glyphs.empty())
    for (int g = 0; g < font.num_glyphs(); ++g) glyphs.push_back(static_cast<unsigned>(g));
  SdfReport report;
  for (double px : o.sizes)
    for (unsigned g : glyphs) {
      SdfGlyphComparison item;
      item.glyph = g;
      item.px = px;
      report.glyphs.push_back(item);
    }
  parallel_for_glyphs(font, report.glyphs.size(), o.jobs, [&](Font& f, std::size_t i) {
    SdfGlyphComparison& g = report.glyphs[i];
    try {
      measure(f, o, g);
    } catch (const Error& e) {
      g.error = e.what();
    }
  }, progress);
  for (std::size_t s = 0; s < o.sizes.size(); ++s) {
    SdfSizeSummary sum;
    sum.px = o.sizes[s];
    double weighted = 0;
    std::int64_t pixels = 0;
    for (std::size_t k = 0; k < glyphs.size(); ++k) {
      const SdfGlyphComparison& g = report.glyphs[s * glyphs.size() + k];
      if (!g.error.empty()) {
        ++report.failed_glyphs;
        continue;
      }
      ++sum.glyphs;
      if (g.freetype_max_px > sum.freetype_max_px || sum.glyphs == 1) {
        sum.freetype_max_px = std::max(sum.freetype_max_px, g.freetype_max_px);
        sum.worst_glyph = g.glyph;
      }
      sum.ours_max_px = std::max(sum.ours_max_px, g.ours_max_px);
      weighted += g.freetype_mean_px * static_cast<double>(g.pixels);
      pixels += g.pixels;
      sum.sign_errors += g.sign_errors;
      sum.glyphs_with_sign_errors += g.sign_errors > 0;
      sum.ours_ms += g.ours_ms;
      sum.freetype_ms += g.freetype_ms;
    }
    sum.freetype_mean_px = pixels > 0 ? weighted / static_cast<double>(pixels) : 0;
    report.sizes.push_back(sum);
  }
  return report;
}

void sdf_report_json(JsonWriter& j, const Font& font, const SdfCompareOptions& o, const SdfReport& report) {
  j.begin_object();
  j.field("font", font.name()).field("instance", font.instance_label()).field("mode", "sdf").field("spread_px", o.spread_px);
  j.field("hinting", name_of(o.hinting)).field("failed_glyphs", report.failed_glyphs);
  j.key("sizes").begin_array();
  for (const SdfSizeSummary& s : report.sizes) {
    j.begin_object().field("px", s.px).field("glyphs", s.glyphs).field("freetype_max_px", s.freetype_max_px);
    j.field("freetype_mean_px", s.freetype_mean_px).field("ours_max_px", s.ours_max_px).field("sign_errors", s.sign_errors);
    j.field("glyphs_with_sign_errors", s.glyphs_with_sign_errors).field("worst_glyph", s.worst_glyph);
    j.field("ours_ms", s.ours_ms).field("freetype_ms", s.freetype_ms).end_object();
  }
  j.end_array();
  j.key("glyphs").begin_array();
  for (const SdfGlyphComparison& g : report.glyphs) {
    j.begin_object().field("glyph", g.glyph).field("px", g.px);
    if (!g.error.empty()) {
      j.field("error", g.error).end_object();
      continue;
    }
    j.field("freetype_max_px", g.freetype_max_px).field("freetype_mean_px", g.freetype_mean_px).field("ours_max_px", g.ours_max_px);
    j.field("sign_errors", g.sign_errors).field("pixels", g.pixels).end_object();
  }
  j.end_array();
  j.end_object();
}

RgbaImage iso_line_picture(const DistanceField& f, int scale) {
  check_canvas_size(std::int64_t{f.width} * scale, std::int64_t{f.height} * scale);
  RgbaImage out(f.width * scale, f.height * scale);
  auto at = [&](int x, int y) { return f.at(std::clamp(x, 0, f.width - 1), std::clamp(y, 0, f.height - 1)); };
  for (int y = 0; y < out.height(); ++y)
    for (int x = 0; x < out.width(); ++x) {
      // Pixel centres of the field are at (i + 0.5) / 1: bilinear between the four around this point.
      const double fx = (x + 0.5) / scale - 0.5, fy = (y + 0.5) / scale - 0.5;
      const int x0 = static_cast<int>(std::floor(fx)), y0 = static_cast<int>(std::floor(fy));
      const double tx = fx - x0, ty = fy - y0;
      const double d = (1 - ty) * ((1 - tx) * at(x0, y0) + tx * at(x0 + 1, y0)) + ty * ((1 - tx) * at(x0, y0 + 1) + tx * at(x0 + 1, y0 + 1));
      const double shade = std::min(1.0, std::abs(d) / f.spread_px);
      Rgba c = d > 0 ? Rgba{static_cast<std::uint8_t>(200 - 150 * shade), static_cast<std::uint8_t>(215 - 130 * shade), 255, 255}
                     : Rgba{255, static_cast<std::uint8_t>(236 - 60 * shade), static_cast<std::uint8_t>(200 - 120 * shade), 255};
      const double to_line = std::abs(d - std::round(d)) * scale;  // output pixels to the nearest whole-pixel iso-line
      if (std::abs(d) * scale < 1.0) c = Rgba{0, 0, 0, 255};
      else if (to_line < 0.6 && std::abs(d) < f.spread_px - 0.5) c = Rgba{static_cast<std::uint8_t>(c.r * 0.55), static_cast<std::uint8_t>(c.g * 0.55), static_cast<std::uint8_t>(c.b * 0.55), 255};
      out.at(x, y) = c;
    }
  return out;
}

std::string sdf_compare_html(Font& font, const SdfCompareOptions& o, const SdfReport& report, int worst, const std::string& command) {
  std::string html = "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>glyphscan compare --mode sdf: " + page_text(font.name()) +
                     "</title>\n<style>body{font:14px sans-serif;margin:20px}table{border-collapse:collapse}td,th{padding:3px 8px;border-bottom:1px "
                     "solid #ddd;text-align:right}figure{display:inline-block;margin:0 12px 12px 0}figcaption{font-size:12px}"
                     "img{image-rendering:pixelated}.glyph{margin:18px 0}</style></head><body>\n";
  html += "<h1>Distance fields: FreeType's sdf renderer against the exact field</h1>\n<p>" + page_text(font.name()) + " (" +
          page_text(font.instance_label()) + "), spread " + std::to_string(o.spread_px) + " px. <code>" + page_text(command) + "</code></p>\n";
  html += "<table><tr><th>px</th><th>glyphs</th><th>FreeType max (px)</th><th>mean (px)</th><th>sign errors</th><th>in glyphs</th><th>ours (bytes) max (px)</th></tr>\n";
  for (const SdfSizeSummary& s : report.sizes)
    html += "<tr><td>" + exact_number(s.px) + "</td><td>" + std::to_string(s.glyphs) + "</td><td>" + exact_number(std::round(s.freetype_max_px * 1000) / 1000) +
            "</td><td>" + exact_number(std::round(s.freetype_mean_px * 10000) / 10000) + "</td><td>" + std::to_string(s.sign_errors) + "</td><td>" +
            std::to_string(s.glyphs_with_sign_errors) + "</td><td>" + exact_number(std::round(s.ours_max_px * 10000) / 10000) + "</td></tr>\n";
  html += "</table>\n<p>Each field drawn larger: inside blue, outside sand, a line at every whole pixel of distance, the edge black; "
          "then where FreeType's field differs from the exact one.</p>\n";
  std::vector<const SdfGlyphComparison*> order;
  for (const SdfGlyphComparison& g : report.glyphs)
    if (g.error.empty()) order.push_back(&g);
  std::stable_sort(order.begin(), order.end(), [](const SdfGlyphComparison* a, const SdfGlyphComparison* b) { return a->freetype_max_px > b->freetype_max_px; });
  if (order.size() > static_cast<std::size_t>(worst)) order.resize(static_cast<std::size_t>(worst));
  for (const SdfGlyphComparison* g : order) {
    const GlyphField ours = render_glyph_sdf(font, g->glyph, g->px, o.spread_px, Engine::Ours, o.hinting);
    const GlyphField ft = render_glyph_sdf(font, g->glyph, g->px, o.spread_px, Engine::FreeType, o.hinting);
    const int scale = std::clamp(static_cast<int>(480 / std::max(ours.field.width, ours.field.height)), 2, 12);
    // The difference: white where FreeType agrees, red where it reads further inside, blue further outside,
    // full at a pixel; a sign error (a step or more past the edge) in magenta.
    RgbaImage difference(ours.field.width, ours.field.height);
    for (int y = 0; y < difference.height(); ++y)
      for (int x = 0; x < difference.width(); ++x) {
        const double exact = ours.field.at(x, y), e = ft.field.at(x, y) - exact, k = std::min(1.0, std::abs(e));
        const auto fade = static_cast<std::uint8_t>(255 - 255 * k);
        const std::uint8_t byte = ft.bytes.at(x, y);
        const bool sign_error = (byte > 128 && exact <= -o.spread_px / 128.0) || (byte < 128 && exact >= o.spread_px / 128.0);
        difference.at(x, y) = sign_error ? Rgba{200, 0, 200, 255} : e > 0 ? Rgba{255, fade, fade, 255} : Rgba{fade, fade, 255, 255};
      }
    html += "<div class=\"glyph\"><h3>glyph " + std::to_string(g->glyph) + " " + page_text(font.glyph_name(g->glyph)) + " at " + exact_number(g->px) +
            " px: FreeType " + exact_number(std::round(g->freetype_max_px * 1000) / 1000) + " px off at most, " + std::to_string(g->sign_errors) +
            " sign errors</h3>\n";
    const std::pair<const char*, RgbaImage> pictures[] = {{"exact (ours)", iso_line_picture(ours.field, scale)},
                                                         {"FreeType sdf", iso_line_picture(ft.field, scale)},
                                                         {"FreeType less exact (red: more inside, blue: more outside, magenta: wrong sign)",
                                                          scale_nearest(difference, scale)}};
    for (const auto& picture : pictures)
      html += "<figure><img alt=\"" + std::string(picture.first) + "\" src=\"" + png_data_uri(picture.second) + "\"><figcaption>" +
              picture.first + "</figcaption></figure>";
    html += "</div>\n";
  }
  html += "</body></html>\n";
  return html;
}

}  // namespace glyphscan
