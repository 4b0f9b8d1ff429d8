#include "glyphscan/tools/compare.hpp"

#include "glyphscan/font/paint.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

#include "glyphscan/font/freetype.hpp"
#include "glyphscan/font/json.hpp"
#include "glyphscan/font/parallel.hpp"
#include "glyphscan/raster/error.hpp"
#include "glyphscan/raster/overlap.hpp"
#include "glyphscan/raster/raster.hpp"

namespace glyphscan {
namespace {

void derive(DiffStats& s) {
  s.mean_diff = s.inked ? static_cast<double>(s.sum_abs) / s.inked : 0;
  s.rms = s.inked ? std::sqrt(static_cast<double>(s.sum_sq) / s.inked) : 0;
  s.psnr = s.rms > 0 ? 20 * std::log10(255.0 / s.rms) : std::numeric_limits<double>::infinity();
}

constexpr int kCompareMarginPx = 2;

}  // namespace

const char* fill_name(const std::optional<FillRule>& fill) {
  return !fill ? "auto" : *fill == FillRule::NonZero ? "nonzero" : "evenodd";
}

void DiffStats::merge(const DiffStats& o) {
  max_diff = std::max(max_diff, o.max_diff);
  pixels += o.pixels;
  inked += o.inked;
  within2 += o.within2;
  over2 += o.over2;
  over8 += o.over8;
  over32 += o.over32;
  ink_a += o.ink_a;
  ink_b += o.ink_b;
  sum_abs += o.sum_abs;
  sum_sq += o.sum_sq;
  derive(*this);
}

void GlyphGroup::add(const GlyphComparison& g) {
  ++glyphs;
  stats.merge(g.stats);
  ours_truth.merge(g.ours_truth);
  freetype_truth.merge(g.freetype_truth);
  ours_truth_over8 += g.ours_truth.max_diff > 8;
  freetype_truth_over8 += g.freetype_truth.max_diff > 8;
}

DiffStats diff_stats(const GrayImage& a, const GrayImage& b) {
  if (a.width() != b.width() || a.height() != b.height())
    throw Error("images differ in size: " + std::to_string(a.width()) + "x" + std::to_string(a.height()) + " and " +
                std::to_string(b.width()) + "x" + std::to_string(b.height()));
  DiffStats s;
  std::int64_t ink_a = 0, ink_b = 0;
  const auto pa = a.pixels(), pb = b.pixels();
  for (std::size_t i = 0; i < pa.size(); ++i) {
    const int va = pa[i], vb = pb[i];
    ink_a += va;
    ink_b += vb;
    if (va == 0 && vb == 0) continue;
    const int d = std::abs(va - vb);
    ++s.inked;
    s.sum_abs += d;
    s.sum_sq += d * d;
    s.max_diff = std::max(s.max_diff, d);
    s.within2 += d <= 2;
    s.over2 += d > 2;
    s.over8 += d > 8;
    s.over32 += d > 32;
  }
  s.pixels = static_cast<std::int64_t>(pa.size());
  s.ink_a = ink_a / 255.0;
  s.ink_b = ink_b / 255.0;
  derive(s);
  return s;
}

bool too_large_to_compare(const Placement& place, double px) {
  const double most = kMaxCompareGlyphEms * px + 2 * kCompareMarginPx + 2;
  return place.width > most || place.height > most;
}

Placement compare_placement(const FT_Outline& ft, int phase, int phases) {
  Placement place = fit_canvas(ft, kCompareMarginPx);
  const std::int64_t shift = std::llround(64.0 * phase / phases);
  place.origin.x64 += shift;
  place.origin.y64 += shift;
  return place;
}

void render_glyph_both(Font& font, FT_Outline& ft, const Placement& place, const CompareOptions& options,
                       GlyphRender& out) {
  thread_local Outline outline;
  thread_local Renderer renderer;
  thread_local OverlapClassifier classifier;
  convert_outline(ft, place, outline);
  if (options.fill) outline.fill_rule = *options.fill;
  out.ours.resize(place.width, place.height);
  renderer.render(outline, options.flattening, out.ours);
  out.overlap = classifier.classify(renderer.scratch());  // the render itself needs no decision
  out.freetype.reset(place.width, place.height);
  freetype_render(font.library(), ft, place.origin, options.fill, out.freetype, options.freetype_overlap);
  if (options.truth) {
    out.truth.resize(place.width, place.height);
    render_truth(renderer, outline, out.truth);
  }
}

namespace {

void compare_one(Font& font, std::size_t item, const CompareOptions& options, GlyphComparison& result) {
  thread_local GlyphRender r;
  int worst = -1;
  FT_Outline& ft = font.load_outline(result.glyph, options.hinting);
  for (int phase = 0; phase < options.phases; ++phase) {
    const Placement place = compare_placement(ft, phase, options.phases);
    // A glyph many ems across (a head of unitsPerEm 16 makes an ordinary font's glyphs 128 ems tall, 3000
    // px at "24 px") is left out with the reason, not rendered through three engines.
    if (phase == 0 && too_large_to_compare(place, result.px))
      throw Error("glyph " + std::to_string(result.glyph) + " is " + std::to_string(place.width) + "x" + std::to_string(place.height) + " px at " +
                  exact_number(result.px) + " px, over " + std::to_string(kMaxCompareGlyphEms) + " ems a side");
    render_glyph_both(font, ft, place, options, r);
    const DiffStats s = diff_stats(r.ours, r.freetype);
    if (s.max_diff > worst) {
      worst = s.max_diff;
      result.worst_phase = phase;
    }
    result.stats.merge(s);
    result.overlapping |= r.overlap != Overlap::None;
    if (options.truth) {
      result.ours_truth.merge(diff_stats(r.ours, r.truth));
      result.freetype_truth.merge(diff_stats(r.freetype, r.truth));
    }
  }
  if (options.on_glyph) {
    const Placement place = compare_placement(ft, result.worst_phase, options.phases);
    if (result.worst_phase != options.phases - 1) render_glyph_both(font, ft, place, options, r);
    options.on_glyph(item, ft, place, r);
  }
}

}  // namespace

CompareReport compare_font(const Font& font, const CompareOptions& options,
                           const std::function<void(std::size_t, std::size_t)>& progress) {
  if (options.sizes.empty()) throw Error("no sizes to compare");
  if (options.phases < 1 || options.phases > 64) throw Error("phases " + std::to_string(options.phases) + " out of range (valid: 1 to 64)");
  std::vector<unsigned> glyphs = options.glyphs;
  if (glyphs.empty())
    for (int g = 0; g < font.num_glyphs(); ++g) glyphs.push_back(static_cast<unsigned>(g));
  for (unsigned g : glyphs) font.check_glyph_index(g);

  CompareReport report;
  if (font.has_color())
    for (unsigned g : glyphs) report.color_glyphs += has_color_glyph(font, g);
  report.glyphs.resize(options.sizes.size() * glyphs.size());
  for (std::size_t s = 0; s < options.sizes.size(); ++s)
    for (std::size_t i = 0; i < glyphs.size(); ++i) {
      report.glyphs[s * glyphs.size() + i].glyph = glyphs[i];
      report.glyphs[s * glyphs.size() + i].px = options.sizes[s];
    }

  // Progress is told in work, not items: items come size by size, small sizes first, and a glyph at 128 px
  // costs about 25 times one at 8 px (16 + px + px^2 / 32 units), so a count of items said "0 s left" at
  // 70% of a run.
  std::vector<std::size_t> work_before(report.glyphs.size() + 1, 0);
  for (std::size_t i = 0; i < report.glyphs.size(); ++i) {
    const double px = report.glyphs[i].px;
    work_before[i + 1] = work_before[i] + static_cast<std::size_t>(std::lround(16 + px + px * px / 32));
  }
  const std::function<void(std::size_t, std::size_t)> work_progress = [&](std::size_t done, std::size_t total) {
    if (progress) progress(work_before[std::min(done, total)], work_before[total]);
  };
  // Work items are (size, glyph) pairs in size-major order, so a worker mostly keeps its font's size.
  parallel_for_glyphs(
      font, report.glyphs.size(), options.jobs,
      [&](Font& local, std::size_t i) {
        GlyphComparison& result = report.glyphs[i];
        try {
          if (local.pixel_size() != result.px) local.set_pixel_size(result.px);
          compare_one(local, i, options, result);
        } catch (const Error& e) {
          result.error = e.what();
        }
      },
      progress ? work_progress : nullptr);

  for (std::size_t s = 0; s < options.sizes.size(); ++s) {
    SizeSummary sum;
    sum.px = options.sizes[s];
    int worst = -1;
    for (std::size_t i = 0; i < glyphs.size(); ++i) {
      const GlyphComparison& g = report.glyphs[s * glyphs.size() + i];
      if (!g.error.empty()) {
        ++report.failed_glyphs;
        continue;
      }
      ++sum.glyphs;
      if (g.overlapping) sum.overlapping.add(g);
      sum.stats.merge(g.stats);
      if (options.truth) {
        sum.ours_truth.merge(g.ours_truth);
        sum.freetype_truth.merge(g.freetype_truth);
      }
      if (g.stats.max_diff > worst) {
        worst = g.stats.max_diff;
        sum.worst_glyph = g.glyph;
      }
    }
    report.sizes.push_back(sum);
  }
  return report;
}

namespace {

constexpr Rgba kWhite{255, 255, 255, 255};
constexpr Rgba kGrid{205, 205, 215, 255};
constexpr Rgba kSheetBackground{238, 238, 238, 255};
constexpr int kPanelGapPx = 6;
constexpr int kMinGridScale = 6;
// Differences are amplified so that a few levels show: colour strength = min(255, 40 + 6 |d|).
Rgba heat(int d) {
  if (d == 0) return kWhite;
  const int k = std::min(255, 40 + 6 * std::abs(d));
  const auto fade = static_cast<std::uint8_t>(255 - k);
  return d > 0 ? Rgba{255, fade, fade, 255} : Rgba{fade, fade, 255, 255};
}

}  // namespace

std::pair<std::int64_t, std::int64_t> diff_triptych_size(int width, int height, int scale) {
  return {3 * std::int64_t{width} * scale + 2 * kPanelGapPx, std::int64_t{height} * scale};
}

RgbaImage diff_triptych(const GrayImage& ours, const GrayImage& freetype, int scale) {
  if (ours.width() != freetype.width() || ours.height() != freetype.height()) throw Error("images differ in size");
  const int w = ours.width() * scale, h = ours.height() * scale;
  const auto [width, height] = diff_triptych_size(ours.width(), ours.height(), scale);
  RgbaImage out(static_cast<int>(width), static_cast<int>(height), kSheetBackground);
  for (int panel = 0; panel < 3; ++panel) {
    const int x0 = panel * (w + kPanelGapPx);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const int sx = x / scale, sy = y / scale;
        Rgba c;
        if (panel == 2) {
          c = heat(ours.at(sx, sy) - freetype.at(sx, sy));
        } else {
          const auto v = static_cast<std::uint8_t>(255 - (panel == 0 ? ours : freetype).at(sx, sy));
          c = {v, v, v, 255};
        }
        if (scale >= kMinGridScale && (x % scale == 0 || y % scale == 0)) c = kGrid;
        out.at(x0 + x, y) = c;
      }
  }
  return out;
}

RgbaImage contact_sheet(const std::vector<RgbaImage>& tiles, int columns) {
  if (tiles.empty()) return RgbaImage(1, 1, kSheetBackground);
  const std::size_t count = std::min(tiles.size(), std::size_t{kSheetTiles});
  // Each tile's whole shrink factor to fit a cell (nearest pixel: the pictures are already enlarged).
  std::vector<int> shrink(count);
  int cw = 0, ch = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const RgbaImage& t = tiles[i];
    shrink[i] = std::max((t.width() + kSheetCellWidth - 1) / kSheetCellWidth, (t.height() + kSheetCellHeight - 1) / kSheetCellHeight);
    cw = std::max(cw, t.width() / shrink[i]);
    ch = std::max(ch, t.height() / shrink[i]);
  }
  columns = std::clamp(columns, 1, static_cast<int>(count));
  const int rows = (static_cast<int>(count) + columns - 1) / columns;
  const int gap = 2 * kPanelGapPx;
  RgbaImage sheet(columns * (cw + gap) + gap, rows * (ch + gap) + gap, kSheetBackground);
  for (std::size_t i = 0; i < count; ++i) {
    const int x0 = gap + static_cast<int>(i % columns) * (cw + gap), y0 = gap + static_cast<int>(i / columns) * (ch + gap);
    const int f = shrink[i];
    for (int y = 0; y < tiles[i].height() / f; ++y)
      for (int x = 0; x < tiles[i].width() / f; ++x) sheet.at(x0 + x, y0 + y) = tiles[i].at(x * f, y * f);
  }
  return sheet;
}

void compare_report_json(JsonWriter& j, const Font& font, const CompareOptions& o, const CompareReport& r) {
  j.begin_object();
  j.field("font", font.name());
  j.field("flatten", name_of(o.flattening.mode));
  j.field("tolerance_px", o.flattening.tolerance_px);
  j.field("hinting", name_of(o.hinting));
  j.field("phases", o.phases);
  j.field("fill", fill_name(o.fill));
  j.field("instance", font.instance_label()).field("freetype_overlap", name_of(o.freetype_overlap));
  j.field("color_glyphs", r.color_glyphs);
  j.key("sizes").begin_array();
  for (const SizeSummary& s : r.sizes) {
    j.begin_object();
    j.field("px", s.px).field("glyphs", s.glyphs).field("pixels", s.stats.pixels);
    j.field("max_diff", s.stats.max_diff).field("mean_diff", s.stats.mean_diff);
    j.field("within2_share", s.stats.inked ? static_cast<double>(s.stats.within2) / s.stats.inked : 1.0);
    j.field("worst_glyph", s.worst_glyph);
    if (o.truth) {
      j.key("truth").begin_object();
      j.field("ours_max_diff", s.ours_truth.max_diff).field("ours_mean_diff", s.ours_truth.mean_diff);
      j.field("freetype_max_diff", s.freetype_truth.max_diff).field("freetype_mean_diff", s.freetype_truth.mean_diff);
      j.field("closer", s.ours_truth.mean_diff <= s.freetype_truth.mean_diff ? "ours" : "freetype");
      j.end_object();
    }
    // The glyphs whose contours overlap, apart: where accumulation (FreeType's) counts overlaps twice.
    const GlyphGroup& v = s.overlapping;
    j.key("overlapping").begin_object();
    j.field("glyphs", v.glyphs).field("max_diff", v.stats.max_diff).field("mean_diff", v.stats.mean_diff);
    j.field("over8", v.stats.over8);
    if (o.truth) {
      j.field("ours_truth_max_diff", v.ours_truth.max_diff).field("ours_truth_mean_diff", v.ours_truth.mean_diff);
      j.field("ours_truth_glyphs_over8", v.ours_truth_over8).field("freetype_truth_max_diff", v.freetype_truth.max_diff);
      j.field("freetype_truth_mean_diff", v.freetype_truth.mean_diff).field("freetype_truth_glyphs_over8", v.freetype_truth_over8);
    }
    j.end_object();
    j.end_object();
  }
  j.end_array();
  j.key("glyphs").begin_array();
  for (const GlyphComparison& g : r.glyphs) {
    j.begin_object();
    j.field("index", g.glyph).field("px", g.px);
    if (!g.error.empty()) {
      j.field("error", g.error).end_object();
      continue;
    }
    j.field("max_diff", g.stats.max_diff).field("mean_diff", g.stats.mean_diff).field("rms", g.stats.rms);
    j.field("psnr", g.stats.psnr).field("over2", g.stats.over2).field("over8", g.stats.over8);
    j.field("over32", g.stats.over32).field("ink_ours", g.stats.ink_a / o.phases);
    j.field("ink_freetype", g.stats.ink_b / o.phases).field("worst_phase", g.worst_phase).field("overlapping", g.overlapping);
    if (o.truth) {
      j.field("ours_truth_max_diff", g.ours_truth.max_diff).field("ours_truth_mean_diff", g.ours_truth.mean_diff);
      j.field("freetype_truth_max_diff", g.freetype_truth.max_diff);
      j.field("freetype_truth_mean_diff", g.freetype_truth.mean_diff);
    }
    j.end_object();
  }
  j.end_array();
  j.end_object();
}

std::vector<const GlyphComparison*> glyphs_over_thresholds(const CompareReport& report, std::optional<long> max_diff,
                                                           std::optional<double> mean_diff) {
  std::vector<const GlyphComparison*> over;
  for (const GlyphComparison& g : report.glyphs)
    if (g.error.empty() && ((max_diff && g.stats.max_diff > *max_diff) || (mean_diff && g.stats.mean_diff > *mean_diff))) over.push_back(&g);
  return over;
}

}  // namespace glyphscan
