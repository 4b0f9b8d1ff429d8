#pragma once
// Text to images: UTF-8 in, glyphs shaped by HarfBuzz on our FreeType faces (kerning, ligatures, marks,
// features), bidirectional lines ordered by FriBiDi, lines wrapped at Unicode line-break opportunities
// (libunibreak), every glyph rasterized once per (font, glyph, sub-pixel phase) through our pipeline
// (or FreeType's, for side-by-side checks) and composited in linear light.
//
// Coordinates: pixels, y down. The canvas is the logical box of the text (the pen advances and the
// line spacing, not the ink) plus the margins, unless a canvas size is given.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "glyphscan/flatten.hpp"
#include "glyphscan/font.hpp"
#include "glyphscan/freetype_raster.hpp"
#include "glyphscan/image.hpp"

namespace glyphscan {

// Start and End: the side a line's base direction starts or ends on (left and right for left-to-right).
enum class Align { Start, End, Left, Center, Right };
enum class Blend { Linear, Srgb };
enum class Engine { Ours, FreeType };

// "#rgb", "#rrggbb", "#rrggbbaa" or "none" (transparent); throws Error naming the value.
Rgba parse_color(const std::string& text);

// The font file fontconfig picks for a family name, with its face index.
std::pair<std::string, int> find_font_family(const std::string& family);

struct TextOptions {
  double size_px = 32;
  std::string features;   // HarfBuzz syntax: "-liga,kern,+smcp"
  std::string script;     // ISO 15924, e.g. "Arab"; empty: guessed per run
  std::string direction;  // "ltr", "rtl", "ttb", "btt"; empty: from the text (bidi)
  std::string language;   // BCP 47; empty: HarfBuzz's default
  std::optional<double> width;  // wrap lines to this many pixels
  Align align = Align::Start;
  double line_height = 1.0;     // factor of the font's line spacing
  double tab_width = 8;         // tab stops every this many widths of the first font's space
  double margin[4] = {16, 16, 16, 16};  // top, right, bottom, left
  std::optional<std::pair<int, int>> canvas;
  int subpixel = 4;             // phases per pixel for glyph origins (1: whole pixels)
  Hinting hinting = Hinting::None;
  Engine engine = Engine::Ours;
  FreeTypeOverlap freetype_overlap = FreeTypeOverlap::Auto;  // with Engine::FreeType
  Flattening flattening;
  Rgba fg{0, 0, 0, 255}, bg{255, 255, 255, 255};
  Blend blend = Blend::Linear;
  int jobs = 1;                 // threads for shaping long texts and for compositing
};

struct PlacedGlyph {
  int font = 0;        // index in the fallback chain
  unsigned glyph = 0;
  double x = 0, y = 0;  // pen position of the glyph on the canvas, pixels, y down
  std::uint32_t cluster = 0;  // index of its first character in the text
};

struct TextLayout {
  std::vector<PlacedGlyph> glyphs;  // in visual order, line by line
  std::vector<double> line_widths;  // advance sum of each line
  std::vector<double> line_x;       // where each line starts (after alignment)
  int width = 0, height = 0;        // canvas
  int missing = 0;                  // characters no font has (drawn as .notdef)
  int controls = 0;                 // control characters (other than tabs and line ends), not drawn
  double line_spacing = 0;
};

// From this many characters on, layout_text shapes paragraphs on options.jobs threads (each with its own
// clones of the fonts); below it a thread's own font faces cost more than they save.
inline constexpr std::size_t kParallelTextChars = 4096;

// Bounds on a text, refused with an Error before any shaping: the characters in all and in one paragraph
// (the text between two line ends, which HarfBuzz shapes as one buffer). Memory for a layout is about
// 100 bytes per character at most (README: limits). The canvas is refused as soon as the lines laid out so
// far cannot fit kMaxCanvasSide per side and kMaxCanvasPixels in all, so a text far too large for a PNG
// costs only the part that fits; the line ends alone are counted before any shaping.
inline constexpr std::size_t kMaxTextChars = std::size_t{1} << 23;       // 8,388,608
inline constexpr std::size_t kMaxParagraphChars = std::size_t{1} << 20;  // 1,048,576
inline constexpr std::size_t kMaxTextBytes = 4 * kMaxTextChars;          // UTF-8 input: 4 bytes a character at most

// Shapes and lays out `text` with the fonts (the first one that has a character draws it).
// Lays the text out in the Stream-Safe Text Format of UAX #15 (stream_safe below), so that a run of
// combining marks cannot make HarfBuzz's shaping of one cluster take quadratic time.
TextLayout layout_text(std::vector<Font>& fonts, const std::u32string& text, const TextOptions& options);

// Lines end, as Unicode says (UAX #14's mandatory breaks), at LF, CR LF, CR, VT, FF, NEL, U+2028 and
// U+2029: the length of the line end at text[i], 0 for none. Tabs advance to tab stops; other control
// characters are not drawn (TextLayout::controls counts them).
std::size_t line_end_length(const std::u32string& text, std::size_t i);

// UAX #15's Stream-Safe Text Format: a U+034F COMBINING GRAPHEME JOINER after every kMaxNonStarters
// characters of non-zero combining class in a row (it is default-ignorable: nothing is drawn for it).
// HarfBuzz still shapes a base and all its marks as one cluster, in time quadratic in the marks (100,000
// took over a minute; a megabyte of text in runs of 256 takes about a second), so more than
// kMaxMarksInRow combining marks in a row are refused with an Error
// that names the place.
inline constexpr int kMaxNonStarters = 30;
inline constexpr int kMaxMarksInRow = 256;
std::u32string stream_safe(const std::u32string& text);

// The rendered text as coverage plus the colour of every coverage level: fg over bg, blended once per
// level. That is exactly a 256-colour palette image, which is how the CLI writes it (1 byte per pixel).
struct TextImage {
  GrayImage coverage;             // the ink, 0 = none
  std::array<Rgba, 256> palette;  // colour of each coverage level
  std::size_t rasterized = 0;     // distinct (font, glyph, phase) rendered: the cache's misses
  double rasterize_ms = 0;        // time the engine (ours or FreeType) took for them, glyph loading excluded
  std::size_t failed_glyphs = 0;  // glyphs that could not be loaded or drawn, drawn as .notdef instead
  std::string first_failure;      // the first one's error
  RgbaImage to_rgba() const;
};
TextImage render_text(std::vector<Font>& fonts, const TextLayout& layout, const TextOptions& options);

// sRGB <-> linear light (the sRGB transfer function), for compositing.
double srgb_to_linear(double v);
double linear_to_srgb(double v);

}  // namespace glyphscan
