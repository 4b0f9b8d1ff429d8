#pragma once
// Font: one FreeType face (and its own FT_Library, so that Fonts on different threads never share state),
// opened from a file or from memory, with a face index for collections. It maps characters to glyph
// indices, sets the pixel size, loads glyph outlines (unhinted by default) and reports metrics.
//
// convert_outline() is the one place in glyphscan that knows FreeType's 26.6 fixed point and its y-up
// axis: it turns FreeType's outline into our Outline in pixel space (y down), placed at a GlyphOrigin.
// flatten_outline() walks the points the same way (src/font/outline_walk.hpp, shared) and flattens each
// segment as it is found, for the render paths that need no Outline.
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H

#include "glyphscan/raster/flatten.hpp"
#include "glyphscan/raster/geometry.hpp"
#include "glyphscan/raster/outline.hpp"
#include "glyphscan/raster/raster.hpp"

namespace glyphscan {

enum class Hinting { None, Light, Normal };
const char* name_of(Hinting hinting);  // "none", "light" or "normal", as --hinting takes them

inline constexpr double kMinPixelSize = 0.25;
inline constexpr double kMaxPixelSize = 20000;

// The bytes of the bundled DejaVu Sans, embedded in the library.
std::span<const std::uint8_t> default_font_bytes();
inline constexpr const char* kDefaultFontName = "DejaVu Sans (built in)";

// Where the pen sits on a canvas: pixels, y down, quantised to 1/64 px, FreeType's precision, so that
// our filler and FreeType's rasterizer receive exactly the same outline.
struct GlyphOrigin {
  std::int64_t x64 = 0;
  std::int64_t y64 = 0;
  static GlyphOrigin from_pixels(Vec2 p);
  Vec2 pixels() const { return {x64 / 64.0, y64 / 64.0}; }
};

struct FaceMetrics {
  int units_per_em = 0;
  int ascender = 0;   // font units, y up
  int descender = 0;  // font units, y up (negative below the baseline)
  int line_gap = 0;   // font units: height - ascender + descender
  int num_glyphs = 0;
  bool scalable = false;
};

struct GlyphMetrics {
  double advance_px = 0;  // horizontal advance at the current size (unrounded unless hinted)
  Rect bbox_px;           // control box of the outline relative to the pen, pixels, y down
};

// What a command needs of a font: outlines (every command but render), or colour glyphs as well, so that
// a colour-bitmap font (CBDT, sbix: Noto Color Emoji) opens too.
enum class FontNeeds { Outlines, OutlinesOrColor };

class Font {
 public:
  static Font open(const std::string& path, int face_index = 0, FontNeeds needs = FontNeeds::Outlines);
  // `name` is used in messages. The bytes are shared, not copied, between clones.
  static Font from_memory(std::shared_ptr<const std::vector<std::uint8_t>> bytes, const std::string& name,
                          int face_index = 0, FontNeeds needs = FontNeeds::Outlines);
  static Font open_default();
  // The same face on its own FT_Library, for another thread, with the same pixel size and variation
  // coordinates.
  Font clone() const;

  Font(Font&&) noexcept;
  Font& operator=(Font&&) noexcept;
  ~Font();

  const std::string& name() const;
  // The font file's bytes as loaded (shared between clones), for readers of its tables.
  std::span<const std::uint8_t> bytes() const;
  int face_index() const;
  int face_count() const;
  int num_glyphs() const;
  FaceMetrics metrics() const;
  // 0 (.notdef) when the font has no glyph for the character.
  unsigned glyph_index(char32_t codepoint) const;
  // Throws Error naming the valid range when `glyph` is not a glyph of this font.
  void check_glyph_index(long glyph) const;
  std::string glyph_name(unsigned glyph) const;  // empty when the font has no names

  // Variable fonts: the axes with their ranges and the named instances (empty for a static font), and
  // the instance glyphs are loaded at. set_variations takes "wght=700,wdth=80" (axes not named stay at
  // their defaults); set_named_instance counts from 1, as FreeType does. Both throw Error naming the font
  // and the value, listing the axes and their ranges or the instances; clone() keeps the instance.
  struct Axis {
    std::string tag;
    double minimum = 0, default_value = 0, maximum = 0;
  };
  std::vector<Axis> axes() const;
  std::vector<std::string> named_instances() const;
  void set_variations(const std::string& variations);
  void set_named_instance(int instance);
  // "wght=700", "instance 3 (Bold)", or "default" for a static font or one at its default instance.
  std::string instance_label() const;

  // Throws Error for a size outside [kMinPixelSize, kMaxPixelSize] or one the font refuses.
  // A font without outlines (colour bitmaps) is set to its strike nearest above px (else its largest):
  // bitmap_scale() is then px over the strike's size, by which its bitmaps and metrics are to be scaled.
  void set_pixel_size(double px);
  double pixel_size() const;
  double bitmap_scale() const;
  bool has_outlines() const;
  bool has_color() const;  // colour glyphs: CBDT/sbix bitmaps or COLR layers

  // Loads `glyph` at the current size into FreeType's glyph slot and returns its outline (26.6, y up,
  // relative to the pen). Valid until the next load. Throws Error naming the glyph when it cannot be
  // loaded or has no outline.
  FT_Outline& load_outline(unsigned glyph, Hinting hinting = Hinting::None);
  GlyphMetrics loaded_metrics() const;
  // The glyph in font units (FT_LOAD_NO_SCALE), valid until the next load; for inspection.
  FT_Outline& load_unscaled(unsigned glyph);
  // Font-unit metrics of the glyph last loaded with load_unscaled: advance and left side bearing.
  std::pair<double, double> unscaled_advance_lsb() const;
  // The glyph indices a composite glyph is built from (empty for a simple glyph).
  std::vector<unsigned> components(unsigned glyph);
  // The first character that maps to the glyph, if any (a reverse cmap lookup).
  std::optional<char32_t> unicode_of(unsigned glyph) const;
  // FreeType's name of the font format ("TrueType", "CFF", "Type 1", ...).
  std::string format() const;

  FT_Library library() const;
  FT_Face face() const;

 private:
  struct Impl;
  explicit Font(std::unique_ptr<Impl> impl);
  static std::unique_ptr<Impl> open_face(std::shared_ptr<const std::vector<std::uint8_t>> owned,
                                         std::span<const std::uint8_t> bytes, const std::string& name, int face_index,
                                         FontNeeds needs);
  std::unique_ptr<Impl> impl_;
};

// A canvas that holds a glyph: its size and where the pen goes on it.
struct Placement {
  int width = 0;
  int height = 0;
  GlyphOrigin origin;
};

// The canvas frame both engines work in: 26.6, y up from the canvas's bottom edge, so a FreeType outline
// is translated by this offset before it is decomposed or rasterized. Decomposing in one frame matters:
// FreeType computes implied on-curve points as integer halves truncated toward zero, which depends on
// the sign of the coordinates, and a 1/64 px difference there can change FreeType's flattening.
FT_Vector canvas_frame_offset(GlyphOrigin origin, int canvas_height);

// FreeType outline (26.6, y up, relative to the pen) -> our Outline in pixels, y down, on the canvas
// `place` (pen at place.origin); the fill rule follows FT_OUTLINE_EVEN_ODD_FILL. `out` is cleared first
// and its storage reused. The segments are exactly those FT_Outline_Decompose gives for the outline
// translated into the canvas frame (tests/test_font.cpp checks it on every glyph), without the callbacks
// or the translation. Throws Error for tags or contour ends FreeType would refuse, or past the points.
void convert_outline(const FT_Outline& ft, const Placement& place, Outline& out);
// The fill rule convert_outline gives: FT_OUTLINE_EVEN_ODD_FILL's.
FillRule fill_rule_of(const FT_Outline& ft);
// convert_outline and flatten (flatten.hpp) in one pass, FreeType's points straight to polygons with no
// Outline between them: the same polygons, bit for bit (tests/test_flatten.cpp), for the pipeline's hot
// path (src/raster/flatten.cpp). Throws as both do.
void flatten_outline(const FT_Outline& ft, const Placement& place, const Flattening& how, Polygons& out);
// Our pipeline on a FreeType outline: flatten_outline into the renderer's scratch, then Renderer::render with
// the outline's fill rule (or `rule`) and what is `known` of its overlaps.
void render_outline(Renderer& renderer, const FT_Outline& ft, const Placement& place, const Flattening& how, GrayImage& canvas,
                    Overlap known = Overlap::Unknown, std::optional<FillRule> rule = std::nullopt);

// Control box of a FreeType outline in pixels relative to the pen, y down.
Rect outline_box_px(const FT_Outline& ft);
// The glyph's pixel box (its control box rounded out to whole pixels, the pen at a whole pixel) with
// `margin_px` blank pixels around it; an empty outline gives a margin-only canvas with the pen in it.
Placement fit_canvas(const FT_Outline& ft, int margin_px);
// The same from the control box outline_box_px gave (empty for an empty outline).
Placement fit_canvas(const Rect& box_px, int margin_px);

}  // namespace glyphscan
