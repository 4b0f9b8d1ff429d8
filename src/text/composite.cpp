#include "glyphscan/text/composite.hpp"

#include "glyphscan/font/freetype.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <unordered_map>

#include "glyphscan/font/color.hpp"
#include "glyphscan/font/freetype.hpp"
#include "glyphscan/font/paint.hpp"
#include "glyphscan/font/parallel.hpp"
#include "glyphscan/raster/error.hpp"
#include "glyphscan/raster/raster.hpp"
#include "glyphscan/raster/utf8.hpp"

namespace glyphscan {

double stem_darkening_px(double stem_px) {
  struct Point {
    double stem, amount;
  };
  static constexpr Point kCurve[] = {{0.5, 0.4}, {1.0, 0.275}, {1.667, 0.275}, {2.333, 0}};  // FreeType's defaults
  if (!(stem_px > kCurve[0].stem)) return kCurve[0].amount;
  for (std::size_t i = 1; i < std::size(kCurve); ++i)
    if (stem_px < kCurve[i].stem) {
      const Point a = kCurve[i - 1], b = kCurve[i];
      return a.amount + (b.amount - a.amount) * (stem_px - a.stem) / (b.stem - a.stem);
    }
  return 0;
}

void darken_outline(FT_Outline& outline, double size_px) {
  constexpr double kVerticalStemEm = 0.075, kHorizontalStemEm = 0.110;
  const double x = stem_darkening_px(kVerticalStemEm * size_px), y = stem_darkening_px(kHorizontalStemEm * size_px);
  if (x > 0 || y > 0) FT_Outline_EmboldenXY(&outline, std::lround(64 * x), std::lround(64 * y));
}

FT_Outline& text_outline(Font& font, unsigned glyph, const TextOptions& o, bool rotated) {
  FT_Outline& ft = font.load_outline(glyph, o.hinting);
  if (o.darken) darken_outline(ft, o.size_px);
  if (rotated) {
    FT_Matrix quarter_clockwise{0, 0x10000, -0x10000, 0};  // (x, y) -> (y, -x), y up
    FT_Outline_Transform(&ft, &quarter_clockwise);
  }
  return ft;
}

std::optional<ColorGlyph> painted_or_outline(Font& font, unsigned glyph, Vec2 phase, const PaintOptions& paint, std::size_t& uncolored,
                                             std::string& first) {
  try {
    return paint_color_glyph(font, glyph, phase, paint);
  } catch (const Error& e) {
    if (!font.has_outlines()) throw;  // nothing else to draw: the caller's .notdef
    if (uncolored++ == 0) first = e.what();
    return std::nullopt;
  }
}

PaintOptions paint_options(const TextOptions& o) {
  PaintOptions paint;
  paint.foreground = o.fg;
  paint.palette = o.palette;
  paint.hinting = o.hinting;
  paint.flattening = o.flattening;
  return paint;
}

TextImage render_text(std::vector<Font>& fonts, const TextLayout& layout, const TextOptions& o) {
  if (o.subpixel < 1 || o.subpixel > 64) throw Error("--subpixel must be 1 to 64");
  TextImage out;
  out.coverage.resize(layout.width, layout.height);  // uncleared: each band below clears its rows first
  struct Cached {
    GrayImage bitmap;
    RgbaImage color;        // a colour glyph (premultiplied) instead of a coverage bitmap
    int left = 0, top = 0;  // canvas offset of the bitmap from the glyph's whole-pixel pen position
  };
  std::unordered_map<std::uint64_t, Cached> cache;  // node-based: the stamps' pointers stay valid
  // Where each glyph's bitmap goes, filed under every band of kBandRows canvas rows it touches.
  struct Stamp {
    const GrayImage* bitmap;
    std::int64_t x0, y0;
  };
  // Colour glyphs go over the text in their own layer, source-over in premultiplied values in layout order,
  // clipped to the canvas, as each is placed. Their images are kept for reuse up to kMaxCachedColorBytes
  // (a COLR v1 image is the font's whole box: 16 MB at 2048 px, times every phase of every glyph); past it
  // each is painted, placed and let go.
  std::size_t cached_color_bytes = 0;
  auto place_color = [&](const RgbaImage& pixels, std::int64_t x0, std::int64_t y0) {
    if (out.color.width() == 0) out.color = RgbaImage(layout.width, layout.height);
    for (int y = 0; y < pixels.height(); ++y) {
      const std::int64_t cy = y0 + y;
      if (cy < 0 || cy >= layout.height) continue;
      for (int x = 0; x < pixels.width(); ++x) {
        const std::int64_t cx = x0 + x;
        if (cx < 0 || cx >= layout.width) continue;
        const Rgba src = pixels.at(x, y);
        Rgba& dst = out.color.at(static_cast<int>(cx), static_cast<int>(cy));
        auto over = [&](std::uint8_t sc, std::uint8_t dc) { return static_cast<std::uint8_t>(sc + (dc * (255 - src.a) + 127) / 255); };
        dst = {over(src.r, dst.r), over(src.g, dst.g), over(src.b, dst.b), over(src.a, dst.a)};
      }
    }
  };
  const PaintOptions paint = paint_options(o);
  constexpr int kBandRows = 64;
  std::vector<std::vector<Stamp>> bands(static_cast<std::size_t>((layout.height + kBandRows - 1) / kBandRows));
  Renderer renderer;
  for (Font& f : fonts) f.set_pixel_size(o.size_px);
  const int n = o.subpixel;
  for (const PlacedGlyph& g : layout.glyphs) {
    // The pen's whole pixel and its sub-pixel phase (rounded to 1/n px) in x and y.
    const double sx = std::round(g.x * n), sy = std::round(g.y * n);
    if (!std::isfinite(sx) || std::fabs(sx) > kMaxCoordinatePx * n || std::fabs(sy) > kMaxCoordinatePx * n) continue;
    const auto ix = static_cast<std::int64_t>(std::floor(sx / n)), iy = static_cast<std::int64_t>(std::floor(sy / n));
    const int px = static_cast<int>(static_cast<std::int64_t>(sx) - ix * n), py = static_cast<int>(static_cast<std::int64_t>(sy) - iy * n);
    const std::uint64_t key = (std::uint64_t(g.font) << 56) | (std::uint64_t(g.rotated) << 48) | (std::uint64_t(g.glyph) << 16) |
                              (std::uint64_t(px) << 8) | std::uint64_t(py);
    auto it = cache.find(key);
    if (it == cache.end()) {
      Cached c;
      // A glyph that cannot be loaded or drawn becomes the font's .notdef (and, failing that, nothing),
      // so that one corrupt glyph costs its own place, not the text; the caller warns.
      auto draw = [&](unsigned glyph) {
      if (auto colored = painted_or_outline(fonts[g.font], glyph, {double(px) / n, double(py) / n}, paint, out.uncolored_glyphs,
                                            out.first_uncolored)) {
        c.color = std::move(colored->pixels);
        c.left = colored->left;
        c.top = colored->top;
        return;
      }
      if (!fonts[g.font].has_outlines()) return;  // a colour-bitmap font's glyph without a bitmap (a space) is blank
      FT_Outline& ft = text_outline(fonts[g.font], glyph, o, g.rotated);
      if (ft.n_points > 0) {
        Placement place = fit_canvas(ft, 1);
        const std::int64_t ox = place.origin.x64 / 64, oy = place.origin.y64 / 64;
        place.origin.x64 += std::llround(64.0 * px / n);
        place.origin.y64 += std::llround(64.0 * py / n);
        c.bitmap.reset(place.width + 1, place.height + 1);
        place.width += 1;
        place.height += 1;
        // Timed apart, so that the engines can be compared on this workload: the rest is the same for both.
        const auto start = std::chrono::steady_clock::now();
        if (o.engine == Engine::FreeType) {
          freetype_render(fonts[g.font].library(), ft, place.origin, std::nullopt, c.bitmap, o.freetype_overlap);
        } else {
          render_outline(renderer, ft, place, o.engine == Engine::Truth ? Flattening{FlattenMode::Chords, kTruthTolerancePx} : o.flattening,
                         c.bitmap);
        }
        out.rasterize_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        c.left = static_cast<int>(-ox);
        c.top = static_cast<int>(-oy);
      }
      };
      try {
        draw(g.glyph);
      } catch (const Error& e) {
        if (out.failed_glyphs++ == 0) out.first_failure = e.what();
        c = Cached{};
        try {
          if (g.glyph != 0) draw(0);
        } catch (const Error&) {
          c = Cached{};
        }
      }
      ++out.rasterized;
      const std::size_t color_bytes = c.color.pixels().size() * sizeof(Rgba);
      if (color_bytes > 0 && cached_color_bytes + color_bytes > kMaxCachedColorBytes) {  // placed once, not kept
        place_color(c.color, ix + c.left, iy + c.top);
        continue;
      }
      cached_color_bytes += color_bytes;
      it = cache.emplace(key, std::move(c)).first;
    }
    const Cached& c = it->second;
    if (c.color.width() > 0) {
      place_color(c.color, ix + c.left, iy + c.top);
      continue;
    }
    if (c.bitmap.width() == 0) continue;
    const std::int64_t x0 = ix + c.left, y0 = iy + c.top;
    if (y0 >= layout.height || y0 + c.bitmap.height() <= 0 || x0 >= layout.width || x0 + c.bitmap.width() <= 0) continue;
    const Stamp stamp{&c.bitmap, x0, y0};
    const std::int64_t first = std::max<std::int64_t>(0, y0) / kBandRows, last = std::min<std::int64_t>(layout.height - 1, y0 + c.bitmap.height() - 1) / kBandRows;
    for (std::int64_t b = first; b <= last; ++b) bands[static_cast<std::size_t>(b)].push_back(stamp);
  }
  // Each band of rows takes its glyphs in layout order, so every pixel sees the same sequence of unions as
  // it would in one pass, whatever the number of threads.
  parallel_for(bands.size(), o.jobs, [&](std::size_t b) {
    const std::int64_t band_y0 = static_cast<std::int64_t>(b) * kBandRows, band_y1 = std::min<std::int64_t>(band_y0 + kBandRows, layout.height);
    std::memset(out.coverage.row(static_cast<int>(band_y0)), 0, static_cast<std::size_t>(band_y1 - band_y0) * layout.width);
    for (const Stamp& s : bands[b]) {
      const GrayImage& bitmap = *s.bitmap;
      const int xa = static_cast<int>(std::max<std::int64_t>(0, -s.x0)), xb = static_cast<int>(std::min<std::int64_t>(bitmap.width(), layout.width - s.x0));
      const int ya = static_cast<int>(std::max(band_y0 - s.y0, std::int64_t{0})), yb = static_cast<int>(std::min<std::int64_t>(bitmap.height(), band_y1 - s.y0));
      for (int y = ya; y < yb; ++y) {
        const std::uint8_t* src = bitmap.row(y) + xa;
        std::uint8_t* dst = out.coverage.row(static_cast<int>(s.y0 + y)) + (s.x0 + xa);
        for (int x = 0; x < xb - xa; ++x) {
          const int a = dst[x], c = src[x];
          dst[x] = static_cast<std::uint8_t>(a + c - (a * c + 127) / 255);  // union of coverages
        }
      }
    }
  });

  // Colour once per coverage level: a 256-entry table of fg over bg, blended in linear light (or sRGB).
  auto& table = out.palette;
  const bool linear = o.blend == Blend::Linear;
  auto decode = [&](std::uint8_t v) { return linear ? srgb_to_linear(v / 255.0) : v / 255.0; };
  auto encode = [&](double v) { return static_cast<std::uint8_t>(std::lround(std::clamp(linear ? linear_to_srgb(v) : v, 0.0, 1.0) * 255)); };
  const double fa = o.fg.a / 255.0, ba = o.bg.a / 255.0;
  for (int cov = 0; cov < 256; ++cov) {
    const double a = fa * cov / 255.0;
    const double out_a = a + ba * (1 - a);
    auto mix = [&](std::uint8_t f, std::uint8_t b) {
      if (out_a <= 0) return std::uint8_t{0};
      return encode((decode(f) * a + decode(b) * ba * (1 - a)) / out_a);
    };
    table[cov] = out_a <= 0 ? Rgba{o.fg.r, o.fg.g, o.fg.b, 0}
                            : Rgba{mix(o.fg.r, o.bg.r), mix(o.fg.g, o.bg.g), mix(o.fg.b, o.bg.b), static_cast<std::uint8_t>(std::lround(out_a * 255))};
  }
  return out;
}

RgbaImage TextImage::to_rgba() const {
  RgbaImage rgba(coverage.width(), coverage.height());
  const auto cov = coverage.pixels();
  const auto px = rgba.pixels();
  for (std::size_t i = 0; i < cov.size(); ++i) px[i] = palette[cov[i]];
  if (color.width() == 0) return rgba;
  // The colour glyphs (premultiplied) over the text (straight alpha), back to straight alpha.
  const auto top = color.pixels();
  for (std::size_t i = 0; i < px.size(); ++i) {
    const Rgba c = top[i];
    if (c.a == 0) continue;
    const Rgba b = px[i];
    const double ca = c.a / 255.0, ba = b.a / 255.0 * (1 - ca), a = ca + ba;
    auto mix = [&](std::uint8_t cc, std::uint8_t bc) { return static_cast<std::uint8_t>(std::lround(std::clamp((cc + bc * ba) / a, 0.0, 255.0))); };
    px[i] = {mix(c.r, b.r), mix(c.g, b.g), mix(c.b, b.b), static_cast<std::uint8_t>(std::lround(a * 255))};
  }
  return rgba;
}

TextImage render_text(std::string_view utf8, std::vector<Font>& fonts, const TextOptions& options) {
  if (fonts.empty()) fonts.push_back(Font::open_default());
  const TextLayout layout = layout_text(fonts, decode_utf8(utf8).text, options);
  return render_text(fonts, layout, options);
}

}  // namespace glyphscan
