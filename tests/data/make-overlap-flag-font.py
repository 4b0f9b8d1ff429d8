#!/usr/bin/python3
"""Writes tests/data/overlap-flag.ttf with Debian's fontTools (python3-fonttools; run with /usr/bin/python3).
The output is committed; run again only to change it.

Two glyphs on a 1000-unit em, each two squares that overlap (0..600 and 300..900, both clockwise in font
units): "A" (U+0041) has TrueType's OVERLAP_SIMPLE flag on its first point, as variable-font tools set it,
and "B" (U+0042) is the same outline without the flag. FreeType renders a flagged glyph with 4x4
oversampling under FT_Render_Glyph; glyphscan info counts the flagged glyphs.
"""
import os

from fontTools.fontBuilder import FontBuilder
from fontTools.pens.ttGlyphPen import TTGlyphPen

OVERLAP_SIMPLE = 0x40


def two_squares():
    pen = TTGlyphPen(None)
    for x0, y0, x1, y1 in ((0, 0, 600, 600), (300, 300, 900, 900)):
        pen.moveTo((x0, y0))
        pen.lineTo((x0, y1))
        pen.lineTo((x1, y1))
        pen.lineTo((x1, y0))
        pen.closePath()
    return pen.glyph()


fb = FontBuilder(1000, isTTF=True)
fb.setupGlyphOrder([".notdef", "A", "B"])
fb.setupCharacterMap({0x41: "A", 0x42: "B"})
glyphs = {".notdef": TTGlyphPen(None).glyph(), "A": two_squares(), "B": two_squares()}
glyphs["A"].flags[0] |= OVERLAP_SIMPLE
fb.setupGlyf(glyphs)
fb.setupHorizontalMetrics({name: (1000, 0) for name in glyphs})
fb.setupHorizontalHeader(ascent=1000, descent=0)
fb.setupNameTable({"familyName": "OverlapFlagTest", "styleName": "Regular"})
fb.setupOS2(sTypoAscender=1000, sTypoDescender=0, usWinAscent=1000, usWinDescent=0)
fb.setupPost()
fb.font.save(os.path.join(os.path.dirname(os.path.abspath(__file__)), "overlap-flag.ttf"))
