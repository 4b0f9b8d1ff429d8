#include "glyphscan/font/freetype.hpp"
#include "glyphscan/font/paint.hpp"

#include FT_COLOR_H
#include FT_OUTLINE_H
#include FT_TRUETYPE_TABLES_H

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include "glyphscan/raster/error.hpp"
#include "glyphscan/raster/raster.hpp"
#include "font/colr.hpp"

namespace glyphscan {

namespace {

// Source-over of a colour of `coverage` (0..255) onto a premultiplied pixel.
void paint_over(Rgba& dst, Rgba straight, int coverage) {
  const int a = (straight.a * coverage + 127) / 255;
  auto channel = [&](std::uint8_t d, std::uint8_t s) { return static_cast<std::uint8_t>((s * a + 127) / 255 + (d * (255 - a) + 127) / 255); };
  dst = {channel(dst.r, straight.r), channel(dst.g, straight.g), channel(dst.b, straight.b),
         static_cast<std::uint8_t>(a + (dst.a * (255 - a) + 127) / 255)};
}

// One axis of the area average: for each destination cell [i, i + 1), the source cells it covers with
// their overlap, the source cell k spanning [offset + k * scale, offset + (k + 1) * scale).
struct Weights {
  std::vector<int> first;       // the first source cell of each destination cell
  std::vector<std::vector<double>> weight;
  Weights(int source, int destination, double scale, double offset) : first(static_cast<std::size_t>(destination)), weight(first.size()) {
    for (int i = 0; i < destination; ++i) {
      const double a = (i - offset) / scale, b = (i + 1 - offset) / scale;  // in source cells
      const int k0 = std::max(0, static_cast<int>(std::floor(a))), k1 = std::min(source, static_cast<int>(std::ceil(b)));
      first[static_cast<std::size_t>(i)] = k0;
      for (int k = k0; k < k1; ++k) weight[static_cast<std::size_t>(i)].push_back((std::min(b, k + 1.0) - std::max(a, double(k))) / (b - a));
    }
  }
};

// A colour bitmap may be this many ems of its strike on a side (emoji are about 1.2); a 64-ppem sbix strike
// can otherwise hold a 16384-square picture, scaled from there by the size.
constexpr int kMaxBitmapEms = 4;

// The size an sbix picture of the glyph declares in its PNG header, in the strike of `ppem`, read from the
// table without decoding it: FreeType takes an sbix picture's size from there (up to 32767 a side, 4 GiB
// decoded), where CBDT's sizes are bytes in its own metrics. Nothing for a font without sbix, a strike or
// glyph it lacks, or a picture that is not PNG.
std::optional<std::pair<std::uint32_t, std::uint32_t>> sbix_png_size(FT_Face face, unsigned glyph, unsigned ppem) {
  auto read = [&](FT_Long offset, FT_ULong size, std::uint8_t* out) {
    FT_ULong length = size;
    return FT_Load_Sfnt_Table(face, FT_MAKE_TAG('s', 'b', 'i', 'x'), offset, out, &length) == 0 && length == size;
  };
  auto be = [](const std::uint8_t* p, int n) {
    std::uint32_t v = 0;
    for (int k = 0; k < n; ++k) v = v << 8 | p[k];
    return v;
  };
  std::uint8_t header[8];
  if (!read(0, 8, header)) return std::nullopt;
  const std::uint32_t strikes = std::min<std::uint32_t>(be(header + 4, 4), 256);
  for (std::uint32_t i = 0; i < strikes; ++i) {
    std::uint8_t at[4], strike[4], offsets[8], image[32];
    if (!read(8 + 4 * i, 4, at)) return std::nullopt;
    const std::uint32_t s = be(at, 4);
    if (!read(s, 4, strike) || be(strike, 2) != ppem) continue;
    if (!read(s + 4 + 4 * glyph, 8, offsets)) return std::nullopt;
    const std::uint32_t begin = be(offsets, 4), end = be(offsets + 4, 4);
    if (end < begin + 32 || !read(s + begin, 32, image)) return std::nullopt;
    if (std::memcmp(image + 4, "png ", 4) != 0 || std::memcmp(image + 20, "IHDR", 4) != 0) return std::nullopt;
    return std::pair{be(image + 24, 4), be(image + 28, 4)};
  }
  return std::nullopt;
}

std::optional<ColorGlyph> paint_bitmap(Font& font, unsigned glyph, Vec2 phase) {
  FT_Face face = font.face();
  auto refuse = [&](const std::string& why) { return colour_glyph_refused(font, glyph, "colour bitmap " + why); };
  const unsigned ppem = face->size ? face->size->metrics.y_ppem : 0;
  const unsigned most = kMaxBitmapEms * std::max(ppem, 16u);
  auto check_size = [&](std::uint32_t width, std::uint32_t height, const char* from) {
    if (width > most || height > most)
      throw refuse("is " + std::to_string(width) + "x" + std::to_string(height) + " px in a " + std::to_string(ppem) + " ppem strike" + from +
                   ", over " + std::to_string(kMaxBitmapEms) + " ems a side");
  };
  // Before FreeType decodes it.
  if (const auto declared = sbix_png_size(face, glyph, ppem)) check_size(declared->first, declared->second, " (its PNG header)");
  // A glyph without a bitmap loads as an empty one; an error is a bitmap FreeType cannot decode (a cut or
  // corrupt PNG), which is said, never drawn as nothing.
  if (const FT_Error e = FT_Load_Glyph(face, glyph, FT_LOAD_COLOR))
    throw refuse("cannot be decoded (FreeType error " + std::to_string(e) + ")");
  const FT_GlyphSlot slot = face->glyph;
  const FT_Bitmap& bitmap = slot->bitmap;
  if (slot->format != FT_GLYPH_FORMAT_BITMAP || bitmap.pixel_mode != FT_PIXEL_MODE_BGRA || bitmap.width == 0 || bitmap.rows == 0)
    return std::nullopt;
  check_size(bitmap.width, bitmap.rows, "");
  RgbaImage source(static_cast<int>(bitmap.width), static_cast<int>(bitmap.rows));
  for (int y = 0; y < source.height(); ++y) {
    const std::uint8_t* row = bitmap.buffer + static_cast<std::ptrdiff_t>(y) * bitmap.pitch;
    for (int x = 0; x < source.width(); ++x) source.at(x, y) = {row[4 * x + 2], row[4 * x + 1], row[4 * x], row[4 * x + 3]};
  }
  // Where the scaled bitmap lies from the pen: its left and top edges in destination pixels.
  const double scale = font.bitmap_scale();
  const double x0 = slot->bitmap_left * scale + phase.x, y0 = -slot->bitmap_top * scale + phase.y;
  ColorGlyph out;
  out.left = static_cast<int>(std::floor(x0));
  out.top = static_cast<int>(std::floor(y0));
  const int width = static_cast<int>(std::ceil(x0 + source.width() * scale)) - out.left;
  const int height = static_cast<int>(std::ceil(y0 + source.height() * scale)) - out.top;
  check_canvas_size(width, height);  // before resample_area's rows of width x source height
  out.pixels = resample_area(source, scale, {x0 - out.left, y0 - out.top}, width, height);
  return out;
}

std::optional<ColorGlyph> paint_layers(Font& font, unsigned glyph, Vec2 phase, const PaintOptions& o) {
  const std::vector<ColorLayer> layers = color_layers(font, glyph, o.palette);
  if (layers.empty()) return std::nullopt;
  // The same bounds as COLR v1's: at most kMaxPaintNodes layers, each painted over the whole canvas, and
  // kMaxPaintPixels canvas pixels in all (65,535 layers a glyph would otherwise hang a text).
  auto refuse = [&](const std::string& why) { return colour_glyph_refused(font, glyph, "COLR layers " + why); };
  if (static_cast<long>(layers.size()) > kMaxPaintNodes)
    throw refuse("number " + std::to_string(layers.size()) + ", over the limit of " + std::to_string(kMaxPaintNodes));
  // The canvas: the union of the layers' control boxes, whole pixels around the pen at its phase.
  FT_BBox box{};
  bool any = false;
  for (const ColorLayer& l : layers) {
    FT_BBox b;
    FT_Outline_Get_CBox(&font.load_outline(l.glyph, o.hinting), &b);
    if (!any) box = b;
    box = {std::min(box.xMin, b.xMin), std::min(box.yMin, b.yMin), std::max(box.xMax, b.xMax), std::max(box.yMax, b.yMax)};
    any = true;
  }
  ColorGlyph out;
  out.left = static_cast<int>(std::floor(box.xMin / 64.0 + phase.x));
  out.top = static_cast<int>(std::floor(-box.yMax / 64.0 + phase.y));
  const int width = static_cast<int>(std::ceil(box.xMax / 64.0 + phase.x)) - out.left + 1;
  const int height = static_cast<int>(std::ceil(-box.yMin / 64.0 + phase.y)) - out.top + 1;
  check_canvas_size(width, height);
  if (static_cast<double>(width) * height * static_cast<double>(layers.size()) > static_cast<double>(kMaxPaintPixels))
    throw refuse("would paint " + std::to_string(layers.size()) + " x " + std::to_string(width) + "x" + std::to_string(height) +
                 " pixels, over the limit of 2^27");
  out.pixels = RgbaImage(width, height);
  const Placement place{width, height, GlyphOrigin::from_pixels({phase.x - out.left, phase.y - out.top})};
  Renderer renderer;
  GrayImage coverage(width, height);
  for (const ColorLayer& l : layers) {
    render_outline(renderer, font.load_outline(l.glyph, o.hinting), place, o.flattening, coverage);
    const Rgba c = l.color.value_or(o.foreground);
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x)
        if (const int cov = coverage.at(x, y)) paint_over(out.pixels.at(x, y), c, cov);
  }
  return out;
}

}  // namespace

std::vector<ColorLayer> color_layers(Font& font, unsigned glyph, int palette_index) {
  FT_Face face = font.face();
  std::vector<ColorLayer> layers;
  FT_LayerIterator it{};
  FT_UInt layer_glyph = 0, color = 0;
  while (FT_Get_Color_Glyph_Layer(face, glyph, &layer_glyph, &color, &it)) layers.push_back({layer_glyph, color, std::nullopt});
  if (layers.empty()) return layers;
  const Palette palette(font, palette_index);
  for (ColorLayer& l : layers) l.color = palette.at(l.palette_index);
  return layers;
}

bool has_color_glyph(const Font& font, unsigned glyph) {
  if (!font.has_color()) return false;
  FT_LayerIterator it{};
  FT_UInt layer_glyph = 0, color = 0;
  if (FT_Get_Color_Glyph_Layer(font.face(), glyph, &layer_glyph, &color, &it) || has_colr_v1(font, glyph)) return true;
  return FT_HAS_FIXED_SIZES(font.face()) && !font.has_outlines();
}

std::optional<ColorGlyph> paint_color_glyph(Font& font, unsigned glyph, Vec2 phase, const PaintOptions& options) {
  if (!font.has_color()) return std::nullopt;
  font.check_glyph_index(glyph);
  if (auto graph = paint_colr_v1(font, glyph, phase, options)) return graph;
  if (auto layered = paint_layers(font, glyph, phase, options)) return layered;
  return paint_bitmap(font, glyph, phase);
}

RgbaImage unpremultiplied(RgbaImage image) {
  for (Rgba& p : image.pixels())
    if (p.a) {
      auto straight = [&](std::uint8_t c) { return static_cast<std::uint8_t>(std::min(255, (c * 255 + p.a / 2) / p.a)); };
      p = {straight(p.r), straight(p.g), straight(p.b), p.a};
    }
  return image;
}

RgbaImage resample_area(const RgbaImage& source, double scale, Vec2 offset, int width, int height) {
  const Weights wx(source.width(), width, scale, offset.x), wy(source.height(), height, scale, offset.y);
  // Horizontally into floating point, then vertically, in premultiplied values.
  std::vector<std::array<double, 4>> rows(static_cast<std::size_t>(width) * source.height());
  for (int y = 0; y < source.height(); ++y)
    for (int x = 0; x < width; ++x) {
      std::array<double, 4> sum{};
      const auto& w = wx.weight[static_cast<std::size_t>(x)];
      for (std::size_t k = 0; k < w.size(); ++k) {
        const Rgba p = source.at(wx.first[static_cast<std::size_t>(x)] + static_cast<int>(k), y);
        sum[0] += w[k] * p.r, sum[1] += w[k] * p.g, sum[2] += w[k] * p.b, sum[3] += w[k] * p.a;
      }
      rows[static_cast<std::size_t>(y) * width + x] = sum;
    }
  RgbaImage out(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      std::array<double, 4> sum{};
      const auto& w = wy.weight[static_cast<std::size_t>(y)];
      for (std::size_t k = 0; k < w.size(); ++k) {
        const auto& r = rows[static_cast<std::size_t>(wy.first[static_cast<std::size_t>(y)] + static_cast<int>(k)) * width + x];
        for (int c = 0; c < 4; ++c) sum[static_cast<std::size_t>(c)] += w[k] * r[static_cast<std::size_t>(c)];
      }
      auto byte = [](double v) { return static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L)); };
      out.at(x, y) = {byte(sum[0]), byte(sum[1]), byte(sum[2]), byte(sum[3])};
    }
  return out;
}

}  // namespace glyphscan
