#include "glyphscan/tools/compare_sdf.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "glyphscan/font/glyph.hpp"
#include "glyphscan/font/json.hpp"
#include "glyphscan/font/parallel.hpp"
#include "glyphscan/raster/distance.hpp"
#include "glyphscan/raster/error.hpp"

namespace glyphscan {
namespace {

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

}  // namespace glyphscan
