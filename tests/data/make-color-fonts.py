#!/usr/bin/python3
"""Writes tests/data/colr-v0.ttf, the COLR v0 test font of tests/test_paint.cpp, with Debian's fontTools
(python3-fonttools; run with /usr/bin/python3). The output is committed; run again only to change it.

Glyph "A" (U+0041) has three layers on a 1000-unit em: a red square (0..600), a blue square over its
upper right (300..900), and a small square in the foreground colour (0xFFFF) at 700..800. Palette 0 is
red and blue, palette 1 green and yellow. Glyph "B" has no colour layers.
"""
import os

from fontTools.colorLib.builder import buildCOLR, buildCPAL
from fontTools.fontBuilder import FontBuilder
from fontTools.pens.ttGlyphPen import TTGlyphPen

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "colr-v0.ttf")


def square(x0, y0, x1, y1):
    pen = TTGlyphPen(None)
    pen.moveTo((x0, y0))
    pen.lineTo((x0, y1))
    pen.lineTo((x1, y1))
    pen.lineTo((x1, y0))
    pen.closePath()
    return pen.glyph()


def main():
    os.environ.setdefault("SOURCE_DATE_EPOCH", "0")  # the same bytes on every run
    glyphs = {".notdef": square(50, 0, 450, 700), "A": square(0, 0, 900, 900), "B": square(100, 100, 500, 500),
              "red": square(0, 0, 600, 600), "blue": square(300, 300, 900, 900), "fg": square(700, 700, 800, 800)}
    order = list(glyphs)
    fb = FontBuilder(1000, isTTF=True)
    fb.setupGlyphOrder(order)
    fb.setupCharacterMap({0x41: "A", 0x42: "B"})
    fb.setupGlyf(glyphs)
    fb.setupHorizontalMetrics({n: (1000, min((p[0] for p in g.coordinates), default=0)) for n, g in glyphs.items()})  # lsb = xMin
    fb.setupHorizontalHeader(ascent=900, descent=-100)
    fb.setupNameTable({"familyName": "ColrTest", "styleName": "Regular"})
    fb.setupOS2()
    fb.setupPost()
    font = fb.font
    font["COLR"] = buildCOLR({"A": [("red", 0), ("blue", 1), ("fg", 0xFFFF)]})
    font["CPAL"] = buildCPAL([[(1.0, 0.0, 0.0, 1.0), (0.0, 0.0, 1.0, 1.0)], [(0.0, 1.0, 0.0, 1.0), (1.0, 1.0, 0.0, 1.0)]])
    font.save(OUT)


if __name__ == "__main__":
    main()
