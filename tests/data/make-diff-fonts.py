#!/usr/bin/python3
"""Writes tests/data/diff-old.ttf and diff-new.ttf with Debian's fontTools (python3-fonttools; run with
/usr/bin/python3): a font and its "next release" with exactly four changes, for glyphscan diff's tests.
The outputs are committed; run again only to change them.

Both fonts have .notdef, space, A, V, H, O and n on a 1000-unit em, and kern A V in GPOS. The new one:
  1. H: one point moved (the top right corner of its left stem, 120 units to the right);
  2. O: its advance 700 -> 760 (the outline and its bearing as they were);
  3. n: no longer mapped (U+006E leaves the cmap; the glyph stays);
  4. the kerning of A V: -80 -> -140.
Also diff-old-unnamed.ttf, the old font with post format 3 (no glyph names), so that glyphs pair by code point.
"""
import os

from fontTools.feaLib.builder import addOpenTypeFeaturesFromString
from fontTools.fontBuilder import FontBuilder
from fontTools.pens.ttGlyphPen import TTGlyphPen

HERE = os.path.dirname(os.path.abspath(__file__))


def polygon(*contours):
    pen = TTGlyphPen(None)
    for points in contours:
        pen.moveTo(points[0])
        for p in points[1:]:
            pen.lineTo(p)
        pen.closePath()
    return pen.glyph()


def build(new, names=True):
    stem_right = 220 if new else 100  # change 1: H's point
    glyphs = {
        ".notdef": polygon([(50, 0), (50, 700), (450, 700), (450, 0)], [(100, 50), (400, 50), (400, 650), (100, 650)]),
        "space": TTGlyphPen(None).glyph(),
        "A": polygon([(0, 0), (300, 700), (600, 0), (480, 0), (300, 420), (120, 0)]),
        "V": polygon([(0, 700), (120, 700), (300, 280), (480, 700), (600, 700), (300, 0)]),
        "H": polygon([(0, 0), (0, 700), (stem_right, 700), (100, 400), (500, 400), (500, 700), (600, 700), (600, 0),
                      (500, 0), (500, 300), (100, 300), (100, 0)]),
        "O": polygon([(50, 0), (50, 700), (650, 700), (650, 0)], [(150, 100), (550, 100), (550, 600), (150, 600)]),
        "n": polygon([(0, 0), (0, 500), (500, 500), (500, 0), (400, 0), (400, 400), (100, 400), (100, 0)]),
    }
    order = list(glyphs)
    cmap = {0x20: "space", 0x41: "A", 0x56: "V", 0x48: "H", 0x4F: "O", 0x6E: "n"}
    if new:
        del cmap[0x6E]  # change 3
    advances = {name: 700 for name in order}
    advances["space"] = 300
    if new:
        advances["O"] = 760  # change 2
    fb = FontBuilder(1000, isTTF=True)
    fb.setupGlyphOrder(order)
    fb.setupCharacterMap(cmap)
    fb.setupGlyf(glyphs)
    lsb = {name: (glyphs[name].xMin if hasattr(glyphs[name], "xMin") else 0) for name in order}
    fb.setupHorizontalMetrics({name: (advances[name], lsb[name]) for name in order})
    fb.setupHorizontalHeader(ascent=800, descent=-200)
    fb.setupNameTable({"familyName": "DiffTest", "styleName": "Regular", "version": "Version 2.000" if new else "Version 1.000"})
    fb.setupOS2(sTypoAscender=800, sTypoDescender=-200, usWinAscent=800, usWinDescent=200)
    fb.setupPost(keepGlyphNames=names)  # format 2 with names, else 3
    addOpenTypeFeaturesFromString(fb.font, "feature kern { pos A V %d; } kern;" % (-140 if new else -80))  # change 4
    return fb.font


build(False).save(os.path.join(HERE, "diff-old.ttf"))
build(True).save(os.path.join(HERE, "diff-new.ttf"))
build(False, names=False).save(os.path.join(HERE, "diff-old-unnamed.ttf"))
