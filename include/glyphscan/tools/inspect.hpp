#pragma once
// Inspecting a glyph: its raw FreeType points (font units, with tags and indices), the implied on-curve
// points between quadratic off-curve points, the segments our converter makes, contour directions and
// areas, metrics, composite components; as text, JSON and drawings (ftgrid-like). lint checks outlines.
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "glyphscan/font/draw.hpp"
#include "glyphscan/font/font.hpp"
#include "glyphscan/font/paint.hpp"
#include "glyphscan/raster/outline.hpp"

namespace glyphscan {

struct RawPoint {
  int index = 0;        // FreeType's point index in the glyph
  long x = 0, y = 0;    // font units, y up
  Vec2 px;              // pixels at the inspected size, y down, pen at (0, 0)
  std::string tag;      // "on", "conic" or "cubic"
};

struct ContourInfo {
  std::vector<RawPoint> points;
  std::vector<Vec2> implied;     // implied on-curve points (font units), between consecutive conic points
  std::vector<Segment> segments;  // our segments, in font units (y up)
  double signed_area = 0;         // font units^2, positive counter-clockwise (y up)
  int polyline_vertices = 0;      // after flattening at the inspected size and tolerance
};

struct GlyphInfo {
  std::string font;
  std::string format;  // FreeType's font format: TrueType, CFF, Type 1, ...
  unsigned glyph = 0;
  std::string name;
  std::optional<char32_t> unicode;
  double px = 0;
  bool hinted = false;
  int units_per_em = 0;
  // Metrics: font units (y up) and pixels at px.
  double advance = 0, lsb = 0, ascender = 0, descender = 0;
  Rect bbox;  // font units, y up
  double advance_px = 0;
  Rect bbox_px;  // pixels, y down, pen at (0, 0)
  std::vector<ContourInfo> contours;
  std::vector<unsigned> components;  // glyph indices a composite glyph is made of
  std::vector<ColorLayer> color_layers;  // COLR v0 layers with their colours in palette 0
  bool color = false;                    // a colour form of any kind (COLR v0 or v1, a colour bitmap)
  double tolerance_px = 0;
};

// The contours of a font-unit FreeType outline (FT_LOAD_NO_SCALE): raw points (their px left zero),
// implied points, our segments (font units, y up) and signed areas; polyline_vertices left zero.
std::vector<ContourInfo> contours_of(FT_Outline_& units);

// Throws Error for a bad glyph index or size.
GlyphInfo inspect_glyph(Font& font, unsigned glyph, double px, Hinting hinting, double tolerance_px);
std::string inspect_text(const GlyphInfo& info);
std::string inspect_json(const GlyphInfo& info);

// Signed area enclosed by closed Bezier contours (Green's theorem, 3-point Gauss-Legendre: exact for
// the cubic-and-lower segments here), positive counter-clockwise in y-up coordinates.
double signed_area(std::span<const Segment> contour);

// Drawing layers for --show.
inline const std::set<std::string> kInspectLayers = {"fill", "outline", "points", "handles", "numbers", "start",
                                                     "grid", "metrics", "polyline", "hull", "legend"};
inline const std::set<std::string> kDefaultInspectLayers = {"fill", "outline", "points", "handles", "start", "metrics", "legend"};
// `zoom` canvas pixels per glyph pixel.
Scene draw_glyph(const Font& font, const GlyphInfo& info, const std::set<std::string>& layers, double zoom);

}  // namespace glyphscan
