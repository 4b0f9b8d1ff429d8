#pragma once
// Text to images, in stages through which the data flows one way (each a header in glyphscan/text/ and a
// source in src/text/):
//   fonts      families as users name them (fontconfig)
//   breaking   line ends, break opportunities, the Stream-Safe Text Format
//   bidi       embedding levels and visual order of runs (FriBiDi)
//   shaping    runs of one level and one font shaped by HarfBuzz on our FreeType faces (src/text only)
//   layout     lines wrapped, aligned and placed on a canvas sized before anything is drawn
//   paint      colour glyphs: colour bitmaps scaled, COLR layers through our filler
//   composite  every glyph rasterized once per sub-pixel phase through our pipeline, united, coloured
//   svg        or every glyph as a vector path of our own outline segments
//   color      colours as users write them, and linear-light blending
//   font_info  what a font file holds: names, metrics, coverage, OpenType layout, axes, colour, licence
//
// Coordinates: pixels, y down. The canvas is the logical box of the text (the pen advances and the
// line spacing, not the ink) plus the margins, unless a canvas size is given.
#include "glyphscan/font/color.hpp"
#include "glyphscan/font/paint.hpp"
#include "glyphscan/text/bidi.hpp"
#include "glyphscan/text/breaking.hpp"
#include "glyphscan/text/composite.hpp"
#include "glyphscan/text/font_info.hpp"
#include "glyphscan/text/fonts.hpp"
#include "glyphscan/text/layout.hpp"
#include "glyphscan/text/options.hpp"
#include "glyphscan/text/svg.hpp"
