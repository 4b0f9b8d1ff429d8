#include "glyphscan/freetype_raster.hpp"

#include <cstring>
#include <string>

#include "glyphscan/error.hpp"

namespace glyphscan {

void freetype_render(FT_Library library, FT_Outline& outline, GlyphOrigin origin, std::optional<FillRule> fill,
                     GrayImage& canvas) {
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
  FT_Outline_Translate(&outline, dx, dy);
  FT_Raster_Params params;
  std::memset(&params, 0, sizeof params);
  params.target = &target;
  params.source = &outline;
  params.flags = FT_RASTER_FLAG_AA;
  const FT_Error error = FT_Outline_Render(library, &outline, &params);
  FT_Outline_Translate(&outline, -dx, -dy);
  outline.flags = saved_flags;
  if (error) throw Error("FreeType's rasterizer failed with error " + std::to_string(error));
}

}  // namespace glyphscan
