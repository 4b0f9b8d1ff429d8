#pragma once
// Layout: paragraphs broken into lines, shaped, wrapped to a width and aligned, on a canvas whose size is
// known (and refused when too large) before anything is rasterized.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "glyphscan/font/font.hpp"
#include "glyphscan/text/options.hpp"

namespace glyphscan {

struct PlacedGlyph {
  int font = 0;        // index in the fallback chain
  unsigned glyph = 0;
  double x = 0, y = 0;  // pen position of the glyph on the canvas, pixels, y down
  std::uint32_t cluster = 0;  // index of its first character in the text
  bool rotated = false;       // vertical text: turned a quarter clockwise (a Latin run in a column)
};

struct TextLayout {
  std::vector<PlacedGlyph> glyphs;  // in visual order, line by line
  std::vector<double> line_widths;  // advance sum of each line (of each column, in vertical text)
  std::vector<double> line_x;       // where each line starts (after alignment; its top, in vertical text)
  // Each line's box on the canvas (pixels, y down): its advance along the line, across it the first
  // font's ascender to descender (a column's width, in vertical text).
  std::vector<Rect> line_boxes;
  int width = 0, height = 0;        // canvas
  int missing = 0;                  // characters no font has (drawn as .notdef)
  int controls = 0;                 // control characters (other than tabs and line ends), not drawn
  double line_spacing = 0;
};

// From this many characters on, layout_text shapes paragraphs on options.jobs threads (each with its own
// clones of the fonts); below it a thread's own font faces cost more than they save.
inline constexpr std::size_t kParallelTextChars = 4096;

// Bounds on a text, refused with an Error before any shaping: the characters in all and in one paragraph
// (the text between two line ends, which HarfBuzz shapes as one buffer). Memory for a text is at most
// about 150 bytes per character (README: limits). The canvas is refused as soon as the lines laid out so
// far cannot fit kMaxCanvasSide per side and kMaxCanvasPixels in all, so a text far too large for a PNG
// costs only the part that fits; the line ends alone are counted before any shaping.
inline constexpr std::size_t kMaxTextChars = std::size_t{1} << 23;       // 8,388,608
inline constexpr std::size_t kMaxParagraphChars = std::size_t{1} << 20;  // 1,048,576
inline constexpr std::size_t kMaxTextBytes = 4 * kMaxTextChars;          // UTF-8 input: 4 bytes a character at most

// Shapes and lays out `text` with the fonts (the first one that has a character draws it).
// Lays the text out in the Stream-Safe Text Format of UAX #15 (stream_safe, in breaking.hpp), so that a run of
// combining marks cannot make HarfBuzz's shaping of one cluster take quadratic time.
TextLayout layout_text(std::vector<Font>& fonts, const std::u32string& text, const TextOptions& options);

// One glyph as HarfBuzz positions it: pixels at the options' size, y up, as hb-shape and uharfbuzz give them
// (their 26.6 numbers over 64).
struct GlyphPosition {
  unsigned glyph = 0;
  std::uint32_t cluster = 0;  // the index of the glyph's first character in the text (code points)
  double x_advance = 0, y_advance = 0, x_offset = 0, y_offset = 0;
};
// HarfBuzz's shaping of the whole text in this one font, as hb-shape does it: no fallback, no bidi, no line
// breaking; direction, script and language from the options or guessed from the text (HarfBuzz's
// hb_buffer_guess_segment_properties), the options' features, size and hinting. Throws Error for bad
// options, as layout_text does.
std::vector<GlyphPosition> shape_text(Font& font, const std::u32string& text, const TextOptions& options);

}  // namespace glyphscan
