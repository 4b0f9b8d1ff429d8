#!/usr/bin/python3
"""Writes tests/data/colr-v0.ttf, colr-v1.ttf, colr-v1-skew.ttf, colr-v0-layers.ttf, sbix-giant.ttf and colr-v1-stops.ttf, the colour test fonts of tests/test_paint.cpp,
with Debian's fontTools (python3-fonttools; run with /usr/bin/python3). The output is committed; run again
only to change it.

Glyph "A" (U+0041) has three layers on a 1000-unit em: a red square (0..600), a blue square over its
upper right (300..900), and a small square in the foreground colour (0xFFFF) at 700..800. Palette 0 is
red and blue, palette 1 green and yellow. Glyph "B" has no colour layers.

colr-v1.ttf has one glyph per paint kind, mapped from "a" on in the order of V1_GLYPHS, each on a 1000-unit
em with the palette red (0), blue (1), grey (2) and yellow (3): solid; linear, radial and sweep gradients
from red to blue; linear gradients that pad, repeat and reflect; translate, scale, rotate, skew and
transform of a small square (the rotation of a bar about the em's centre); composites in the modes multiply and source-in; layers; and a PaintColrGlyph.
"""
import os

from fontTools.colorLib.builder import buildCOLR, buildCPAL
from fontTools.fontBuilder import FontBuilder
from fontTools.pens.ttGlyphPen import TTGlyphPen
from fontTools.ttLib.tables import otTables as ot

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "colr-v0.ttf")

F = ot.PaintFormat
RED, BLUE, GREY, YELLOW = ({"PaletteIndex": i, "Alpha": 1.0} for i in range(4))


def solid(color):
    return {"Format": F.PaintSolid, **color}


def on(glyph, paint):
    return {"Format": F.PaintGlyph, "Glyph": glyph, "Paint": paint}


def line(extend="pad"):
    return {"Extend": extend, "ColorStop": [{"StopOffset": 0.0, **RED}, {"StopOffset": 1.0, **BLUE}]}


def linear(x1, extend="pad"):
    return on("em", {"Format": F.PaintLinearGradient, "ColorLine": line(extend), "x0": 0, "y0": 0, "x1": x1, "y1": 0, "x2": 0, "y2": 1000})


V1_GLYPHS = {
    "solid": on("em", solid(RED)),
    "linear": linear(1000),
    "radial": on("em", {"Format": F.PaintRadialGradient, "ColorLine": line(), "x0": 500, "y0": 500, "r0": 0, "x1": 500, "y1": 500, "r1": 500}),
    "sweep": on("em", {"Format": F.PaintSweepGradient, "ColorLine": line(), "centerX": 500, "centerY": 500, "startAngle": 0, "endAngle": 180}),
    "pad": linear(250, "pad"),
    "repeat": linear(250, "repeat"),
    "reflect": linear(250, "reflect"),
    "translate": {"Format": F.PaintTranslate, "dx": 300, "dy": 100, "Paint": on("small", solid(RED))},
    "scale": {"Format": F.PaintScale, "scaleX": 1.5, "scaleY": 0.5, "Paint": on("small", solid(RED))},
    "rotate": {"Format": F.PaintRotateAroundCenter, "angle": 90, "centerX": 500, "centerY": 500, "Paint": on("bar", solid(RED))},
    "skew": {"Format": F.PaintSkew, "xSkewAngle": -45, "ySkewAngle": 0, "Paint": on("small", solid(RED))},
    "transform": {"Format": F.PaintTransform, "Transform": {"xx": 1, "xy": 0, "yx": 0, "yy": 1, "dx": 500, "dy": 0}, "Paint": on("small", solid(RED))},
    "multiply": {"Format": F.PaintComposite, "CompositeMode": "multiply", "SourcePaint": on("left", solid(GREY)), "BackdropPaint": on("em", solid(YELLOW))},
    "srcin": {"Format": F.PaintComposite, "CompositeMode": "src_in", "SourcePaint": on("em", solid(BLUE)), "BackdropPaint": on("left", solid(RED))},
    "layers": {"Format": F.PaintColrLayers, "Layers": [on("left", solid(RED)), on("small", solid(BLUE))]},
    "colrglyph": {"Format": F.PaintColrGlyph, "Glyph": "solid"},
}


def square(x0, y0, x1, y1):
    pen = TTGlyphPen(None)
    pen.moveTo((x0, y0))
    pen.lineTo((x0, y1))
    pen.lineTo((x1, y1))
    pen.lineTo((x1, y0))
    pen.closePath()
    return pen.glyph()


def outline_font(glyphs, cmap, family, ascent, descent):
    """A TrueType font of {name: glyph}, left side bearings at each glyph's xMin, 1000 units a side."""
    fb = FontBuilder(1000, isTTF=True)
    fb.setupGlyphOrder(list(glyphs))
    fb.setupCharacterMap(cmap)
    fb.setupGlyf(glyphs)
    fb.setupHorizontalMetrics({n: (1000, min((p[0] for p in g.coordinates), default=0)) for n, g in glyphs.items()})
    fb.setupHorizontalHeader(ascent=ascent, descent=descent)
    fb.setupNameTable({"familyName": family, "styleName": "Regular"})
    fb.setupOS2()
    fb.setupPost()
    return fb.font


def main():
    os.environ.setdefault("SOURCE_DATE_EPOCH", "0")  # the same bytes on every run
    glyphs = {".notdef": square(50, 0, 450, 700), "A": square(0, 0, 900, 900), "B": square(100, 100, 500, 500),
              "red": square(0, 0, 600, 600), "blue": square(300, 300, 900, 900), "fg": square(700, 700, 800, 800)}
    font = outline_font(glyphs, {0x41: "A", 0x42: "B"}, "ColrTest", 900, -100)
    font["COLR"] = buildCOLR({"A": [("red", 0), ("blue", 1), ("fg", 0xFFFF)]}, glyphMap=font.getReverseGlyphMap())
    font["CPAL"] = buildCPAL([[(1.0, 0.0, 0.0, 1.0), (0.0, 0.0, 1.0, 1.0)], [(0.0, 1.0, 0.0, 1.0), (1.0, 1.0, 0.0, 1.0)]])
    font.save(OUT)
    make_v1()


def make_v1():
    glyphs = {".notdef": square(50, 0, 450, 700), "em": square(0, 0, 1000, 1000), "small": square(0, 0, 200, 200),
              "left": square(0, 0, 500, 1000), "bar": square(0, 400, 1000, 600)}
    for name in V1_GLYPHS:
        glyphs[name] = square(0, 0, 10, 10)  # the base glyph's own outline, unused by the paints
    font = outline_font(glyphs, {ord("a") + i: name for i, name in enumerate(V1_GLYPHS)}, "ColrV1Test", 1000, 0)
    font["COLR"] = buildCOLR(V1_GLYPHS, version=1, glyphMap=font.getReverseGlyphMap())  # records sorted by glyph id
    font["CPAL"] = buildCPAL([[(1.0, 0.0, 0.0, 1.0), (0.0, 0.0, 1.0, 1.0), (0.5, 0.5, 0.5, 1.0), (1.0, 1.0, 0.0, 1.0)]])
    font.save(os.path.join(HERE, "colr-v1.ttf"))


def make_skew_tower():
    """colr-v1-skew.ttf: "a" is 20 PaintSkew of 90 degrees (tan = 1.6e16) nested around a solid square, whose
    composed map overflows to infinity and then NaN (#33): it must draw nothing, never undefined behaviour."""
    glyphs = {".notdef": square(50, 0, 450, 700), "small": square(0, 0, 200, 200), "tower": square(0, 0, 10, 10)}
    paint = on("small", solid(RED))
    for _ in range(20):
        paint = {"Format": F.PaintSkew, "xSkewAngle": 90, "ySkewAngle": 90, "Paint": paint}
    font = outline_font(glyphs, {ord("a"): "tower"}, "ColrSkewTower", 1000, 0)
    font["COLR"] = buildCOLR({"tower": paint}, version=1, glyphMap=font.getReverseGlyphMap())
    font["CPAL"] = buildCPAL([[(1.0, 0.0, 0.0, 1.0), (0.0, 0.0, 1.0, 1.0), (0.5, 0.5, 0.5, 1.0), (1.0, 1.0, 0.0, 1.0)]])
    font.save(os.path.join(HERE, "colr-v1-skew.ttf"))


def make_many_layers():
    """colr-v0-layers.ttf: "A" has 65535 COLR v0 layers of a 900-unit square (#33), which painted each over
    the whole canvas would hang a text; it must be refused quickly, with the reason."""
    glyphs = {".notdef": square(50, 0, 450, 700), "A": square(0, 0, 900, 900), "big": square(0, 0, 900, 900)}
    font = outline_font(glyphs, {0x41: "A"}, "ColrManyLayers", 900, -100)
    font["COLR"] = buildCOLR({"A": [("big", 0)] * 65535}, glyphMap=font.getReverseGlyphMap())
    font["CPAL"] = buildCPAL([[(1.0, 0.0, 0.0, 1.0)]])
    font.save(os.path.join(HERE, "colr-v0-layers.ttf"))


def make_giant_sbix():
    """sbix-giant.ttf: "A" is a 4096x4096 PNG in a 64 ppem sbix strike (#33), which scaled to 300 px took 68 s
    and 3 GB; a picture past four ems of its strike is refused with the reason. "B" is an ordinary 64x64 one."""
    import io as _io
    from fontTools.ttLib import newTable
    from fontTools.ttLib.tables import sbixGlyph, sbixStrike
    from PIL import Image
    glyphs = {".notdef": square(50, 0, 450, 700), "A": square(0, 0, 900, 900), "B": square(0, 0, 900, 900)}
    font = outline_font(glyphs, {0x41: "A", 0x42: "B"}, "SbixGiant", 900, -100)
    png = _io.BytesIO()
    Image.new("RGBA", (4096, 4096), (200, 30, 30, 255)).save(png, "PNG", optimize=True)
    strike = sbixStrike.Strike(ppem=64, resolution=72)
    strike.glyphs["A"] = sbixGlyph.Glyph(glyphName="A", graphicType="png ", imageData=png.getvalue())
    small = _io.BytesIO()  # "B": an ordinary picture of the strike's size, drawn
    Image.new("RGBA", (64, 64), (30, 30, 200, 255)).save(small, "PNG")
    strike.glyphs["B"] = sbixGlyph.Glyph(glyphName="B", graphicType="png ", imageData=small.getvalue())
    sbix = newTable("sbix")
    sbix.strikes = {64: strike}
    font["sbix"] = sbix
    font.save(os.path.join(HERE, "sbix-giant.ttf"))


def make_many_stops():
    """colr-v1-stops.ttf: "a" is 255 layers, each a 256-stop sweep gradient clipped to the em (#33), which cost
    about 40 s a glyph when the budget counted nodes; charged by pixels times stop searches, it is bounded."""
    glyphs = {".notdef": square(50, 0, 450, 700), "em": square(0, 0, 1000, 1000), "stops": square(0, 0, 10, 10)}
    stops = [{"StopOffset": i / 255, "PaletteIndex": i % 2, "Alpha": 1.0} for i in range(256)]
    layer = on("em", {"Format": F.PaintSweepGradient, "ColorLine": {"Extend": "pad", "ColorStop": stops},
                      "centerX": 500, "centerY": 500, "startAngle": 0, "endAngle": 360})
    font = outline_font(glyphs, {ord("a"): "stops"}, "ColrManyStops", 1000, 0)
    font["COLR"] = buildCOLR({"stops": {"Format": F.PaintColrLayers, "Layers": [layer] * 255}}, version=1,
                             glyphMap=font.getReverseGlyphMap())
    font["CPAL"] = buildCPAL([[(1.0, 0.0, 0.0, 1.0), (0.0, 0.0, 1.0, 1.0)]])
    font.save(os.path.join(HERE, "colr-v1-stops.ttf"))


if __name__ == "__main__":
    main()
    make_skew_tower()
    make_many_layers()
    make_giant_sbix()
    make_many_stops()
