#pragma once
// Font: one FreeType face (and its own FT_Library, so that Fonts on different threads never share state),
// opened from a file or from memory, with a face index for collections. It maps characters to glyph
// indices, sets the pixel size, loads glyph outlines (unhinted by default) and reports metrics.
//
// This header needs none of FreeType's: FreeType's types appear here only declared (FT_Outline_,
// FT_FaceRec_, FT_LibraryRec_), for the members that hand them out. glyphscan/font/freetype.hpp, the
// FreeType bridge, includes FreeType's headers and holds everything that works on FreeType's outline.
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "glyphscan/raster/flatten.hpp"
#include "glyphscan/raster/geometry.hpp"
#include "glyphscan/raster/names.hpp"
#include "glyphscan/raster/outline.hpp"

// FreeType's handles, as FreeType's headers define them (FT_Outline, FT_Face, FT_Library).
struct FT_Outline_;
struct FT_FaceRec_;
struct FT_LibraryRec_;

namespace glyphscan {

enum class Hinting { None, Light, Normal };
inline constexpr Named<Hinting> kHintingNames[] = {{Hinting::None, "none"}, {Hinting::Light, "light"}, {Hinting::Normal, "normal"}};
inline const char* name_of(Hinting hinting) { return name_of(kHintingNames, hinting); }  // as --hinting takes them

// How FreeType treats overlapping contours. Auto is what applications get from FT_Render_Glyph: glyphs
// whose outline carries FT_OUTLINE_OVERLAP (TrueType's OVERLAP_SIMPLE / OVERLAP_COMPOUND flags) are
// rendered 4x4 oversampled, each sub-pixel row still accumulated and clamped, and averaged; others
// plainly. Off is always plain FT_Outline_Render (overlaps counted twice and clamped); Force always 4x4.
enum class FreeTypeOverlap { Auto, Off, Force };
inline constexpr Named<FreeTypeOverlap> kFreeTypeOverlapNames[] = {
    {FreeTypeOverlap::Auto, "auto"}, {FreeTypeOverlap::Off, "off"}, {FreeTypeOverlap::Force, "force"}};
inline const char* name_of(FreeTypeOverlap mode) { return name_of(kFreeTypeOverlapNames, mode); }

// Who rasterizes a glyph or a text, as every command's --engine and Python's engine= name them.
enum class Engine {
  Ours,      // our flattening and exact filler
  FreeType,  // FreeType's rasterizer on the same outline (FT_Outline_Render, or its 4x4 path: FreeTypeOverlap)
  Truth,     // the exact coverage (raster.hpp's render_truth): chords of kTruthTolerancePx filled exactly
};
inline constexpr Named<Engine> kEngineNames[] = {{Engine::Ours, "ours"}, {Engine::FreeType, "freetype"}, {Engine::Truth, "truth"}};
inline const char* name_of(Engine engine) { return name_of(kEngineNames, engine); }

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
  FT_Outline_& load_outline(unsigned glyph, Hinting hinting = Hinting::None);
  GlyphMetrics loaded_metrics() const;
  // The glyph in font units (FT_LOAD_NO_SCALE), valid until the next load; for inspection.
  FT_Outline_& load_unscaled(unsigned glyph);
  // Font-unit metrics of the glyph last loaded with load_unscaled: advance and left side bearing.
  std::pair<double, double> unscaled_advance_lsb() const;
  // The glyph indices a composite glyph is built from (empty for a simple glyph).
  std::vector<unsigned> components(unsigned glyph);
  // The first character that maps to the glyph, if any (a reverse cmap lookup).
  std::optional<char32_t> unicode_of(unsigned glyph) const;
  // FreeType's name of the font format ("TrueType", "CFF", "Type 1", ...).
  std::string format() const;

  // The FreeType library and face, for the bridge (glyphscan/font/freetype.hpp) and FreeType's own calls.
  FT_LibraryRec_* library() const;
  FT_FaceRec_* face() const;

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

// The glyph's pixel box (its control box, pixels relative to the pen, y down: GlyphMetrics::bbox_px) rounded
// out to whole pixels, the pen at a whole pixel, with `margin_px` blank pixels around it; an empty box gives a
// margin-only canvas with the pen in it.
Placement fit_canvas(const Rect& box_px, int margin_px);

}  // namespace glyphscan
