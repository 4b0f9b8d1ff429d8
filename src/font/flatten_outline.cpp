// flatten_outline (glyphscan/font/freetype.hpp): FreeType's points flattened as they are walked. A file of
// its own, so that the compiler inlines the flattening's steps into the walk as it does in flatten.cpp (in
// font.cpp's larger unit GCC leaves some out of line: docs/performance.md, "Choices measured").
#include "font/outline_walk.hpp"
#include "glyphscan/font/freetype.hpp"
#include "raster/polygon_builder.hpp"

namespace glyphscan {

void flatten_outline(const FT_Outline& ft, const Placement& place, const Flattening& how, Polygons& out) {
  flattening::flatten_by_mode(how, out, [&](auto& builder) { outline_walk::walk(ft, place, builder); });
}

}  // namespace glyphscan
