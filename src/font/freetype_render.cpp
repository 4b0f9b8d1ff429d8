#include "glyphscan/font/freetype.hpp"

#include FT_LCD_FILTER_H
#include FT_MODULE_H

#include <cstdint>
#include <cstring>
#include <string>

#include "glyphscan/raster/error.hpp"
#include "glyphscan/raster/names.hpp"

namespace glyphscan {
namespace {

// FreeType's oversampling factor for overlapping glyphs (ftsmooth.c, 2.12), per axis.
constexpr int kOverlapScale = 4;
// FT_Span's x is 16 bits: FreeType refuses oversampled bitmaps wider than this.
constexpr int kMaxOverlapSpanX = 0x7FFF;

// Receives the spans of the oversampled outline (rows y up, 4x the canvas's) and averages them as
// FreeType's ft_smooth_overlap_spans does: each sub-pixel's coverage rounded to 1/16 of a level step and
// added to its pixel, so that 16 fully covered sub-pixels give 256, which is then taken to 255.
void add_oversampled_spans(int y, int count, const FT_Span* spans, void* user) {
  auto& canvas = *static_cast<GrayImage*>(user);
  std::uint8_t* row = canvas.row(canvas.height() - 1 - y / kOverlapScale);
  for (; count-- > 0; ++spans) {
    const unsigned cover = (spans->coverage + kOverlapScale * kOverlapScale / 2) / (kOverlapScale * kOverlapScale);
    for (int x = 0; x < spans->len; ++x) {
      std::uint8_t& pixel = row[(spans->x + x) / kOverlapScale];
      const unsigned sum = pixel + cover;
      pixel = static_cast<std::uint8_t>(sum - (sum >> 8));
    }
  }
}

void scale_points(FT_Outline& outline, bool up) {
  for (int i = 0; i < outline.n_points; ++i) {
    FT_Vector& v = outline.points[i];
    if (up) {
      v.x *= kOverlapScale;
      v.y *= kOverlapScale;
    } else {
      v.x /= kOverlapScale;
      v.y /= kOverlapScale;
    }
  }
}

}  // namespace


void freetype_render(FT_Library library, FT_Outline& outline, GlyphOrigin origin, std::optional<FillRule> fill,
                     GrayImage& canvas, FreeTypeOverlap overlap) {
  canvas.fill(0);
  if (outline.n_points == 0) return;
  FT_Bitmap target;
  std::memset(&target, 0, sizeof target);
  target.rows = static_cast<unsigned>(canvas.height());
  target.width = static_cast<unsigned>(canvas.width());
  target.pitch = canvas.width();  // positive pitch: the first row in memory is the top one
  target.buffer = canvas.pixels().data();
  target.num_grays = 256;
  target.pixel_mode = FT_PIXEL_MODE_GRAY;

  // FreeType's bitmap has y up from its bottom row: the canvas frame of convert_outline.
  const FT_Vector offset = canvas_frame_offset(origin, canvas.height());
  const FT_Pos dx = offset.x, dy = offset.y;
  const int saved_flags = outline.flags;
  if (fill) {
    if (*fill == FillRule::EvenOdd)
      outline.flags |= FT_OUTLINE_EVEN_ODD_FILL;
    else
      outline.flags &= ~FT_OUTLINE_EVEN_ODD_FILL;
  }
  const bool oversample =
      overlap == FreeTypeOverlap::Force || (overlap == FreeTypeOverlap::Auto && (saved_flags & FT_OUTLINE_OVERLAP));
  if (oversample && canvas.width() * kOverlapScale > kMaxOverlapSpanX) {
    outline.flags = saved_flags;
    throw Error("FreeType's 4x4 overlap rendering refuses a canvas " + std::to_string(canvas.width()) + " px wide (at most " +
                std::to_string(kMaxOverlapSpanX / kOverlapScale) + ")");
  }
  FT_Outline_Translate(&outline, dx, dy);
  FT_Raster_Params params;
  std::memset(&params, 0, sizeof params);
  params.source = &outline;
  if (oversample) {  // ftsmooth.c's overlap path, through the public API: direct spans into the canvas
    scale_points(outline, true);
    params.flags = FT_RASTER_FLAG_AA | FT_RASTER_FLAG_DIRECT | FT_RASTER_FLAG_CLIP;
    params.gray_spans = add_oversampled_spans;
    params.user = &canvas;
    params.clip_box = {0, 0, canvas.width() * kOverlapScale, canvas.height() * kOverlapScale};
  } else {
    params.target = &target;
    params.flags = FT_RASTER_FLAG_AA;
  }
  const FT_Error error = FT_Outline_Render(library, &outline, &params);
  if (oversample) scale_points(outline, false);
  FT_Outline_Translate(&outline, -dx, -dy);
  outline.flags = saved_flags;
  if (error) throw Error("FreeType's rasterizer failed with error " + std::to_string(error));
}

GrayImage freetype_sdf(Font& font, int spread_px, const Placement& place) {
  FT_UInt spread = static_cast<FT_UInt>(spread_px);
  if (FT_Property_Set(font.library(), "sdf", "spread", &spread) != 0)
    throw Error("FreeType's sdf renderer refuses a spread of " + std::to_string(spread_px) + " px (it takes 2 to 32)");
  FT_GlyphSlot slot = font.face()->glyph;
  if (slot->format != FT_GLYPH_FORMAT_OUTLINE) throw Error("freetype_sdf: no outline is loaded");
  GrayImage out(place.width, place.height, 0);  // an empty glyph: all outside, past the spread
  if (slot->outline.n_points == 0) return out;
  if (const FT_Error e = FT_Render_Glyph(slot, FT_RENDER_MODE_SDF))
    throw Error("FreeType's sdf renderer failed on glyph " + std::to_string(slot->glyph_index) + " (error " + std::to_string(e) + ")");
  const FT_Bitmap& b = slot->bitmap;
  const Vec2 pen = place.origin.pixels();
  if (static_cast<int>(b.width) != place.width || static_cast<int>(b.rows) != place.height || slot->bitmap_left != -pen.x ||
      slot->bitmap_top != pen.y || b.pixel_mode != FT_PIXEL_MODE_GRAY)
    throw Error("FreeType's sdf bitmap (" + std::to_string(b.width) + "x" + std::to_string(b.rows) + " at " +
                std::to_string(slot->bitmap_left) + ", " + std::to_string(slot->bitmap_top) + ") is not on the glyph's grid");
  for (int y = 0; y < place.height; ++y) std::memcpy(out.row(y), b.buffer + static_cast<std::ptrdiff_t>(y) * b.pitch, place.width);
  return out;
}

GrayImage freetype_lcd(Font& font, LcdFilter filter, bool vertical, const Placement& place) {
  const FT_LcdFilter ft_filter = filter == LcdFilter::Default ? FT_LCD_FILTER_DEFAULT : filter == LcdFilter::Light ? FT_LCD_FILTER_LIGHT : FT_LCD_FILTER_NONE;
  if (FT_Library_SetLcdFilter(font.library(), ft_filter) != 0) throw Error("this FreeType has no LCD filtering (FT_CONFIG_OPTION_SUBPIXEL_RENDERING)");
  FT_GlyphSlot slot = font.face()->glyph;
  if (slot->format != FT_GLYPH_FORMAT_OUTLINE) throw Error("freetype_lcd: no outline is loaded");
  const int w = vertical ? place.width : 3 * place.width, h = vertical ? 3 * place.height : place.height;
  GrayImage out(w, h, 0);
  if (slot->outline.n_points == 0) return out;
  if (const FT_Error e = FT_Render_Glyph(slot, vertical ? FT_RENDER_MODE_LCD_V : FT_RENDER_MODE_LCD))
    throw Error("FreeType's LCD rendering failed on glyph " + std::to_string(slot->glyph_index) + " (error " + std::to_string(e) + ")");
  const FT_Bitmap& b = slot->bitmap;
  const Vec2 pen = place.origin.pixels();
  if (static_cast<int>(b.width) != w || static_cast<int>(b.rows) != h || slot->bitmap_left != -pen.x || slot->bitmap_top != pen.y)
    throw Error("FreeType's LCD bitmap (" + std::to_string(b.width) + "x" + std::to_string(b.rows) + " at " + std::to_string(slot->bitmap_left) +
                ", " + std::to_string(slot->bitmap_top) + ") is not on the glyph's grid");
  for (int y = 0; y < h; ++y) std::memcpy(out.row(y), b.buffer + static_cast<std::ptrdiff_t>(y) * b.pitch, w);
  return out;
}

}  // namespace glyphscan
