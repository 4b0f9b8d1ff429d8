#!/usr/bin/python3
"""Writes malformed and extreme fonts into tests/fuzz/corpus/font/: seeds for fuzz_font and the cases of
tests/test_hostile.cpp ("every hostile seed font"). Needs Debian's fontTools (python3-fonttools), so run it
with /usr/bin/python3. The output is committed; run this again only to change or add a case.

Each font is valid enough that FreeType opens it (or nearly so), and hostile in one way: composite loops and
deep nesting, contour ends that decrease or run past the points, coordinates at +-32767, extreme 2.14 scales,
CFF coordinates that accumulate far past 16 bits, CFF subroutine recursion and a huge operand stack,
truncated tables, giant cmap format 12 and 14 ranges, 65535 glyphs, a contour of 30,000 points, a composite that doubles at each of 20 levels, and terminal escape sequences in names.
"""
import io
import math
import os
import struct
import sys

from fontTools.cffLib import SubrsIndex
from fontTools.fontBuilder import FontBuilder
from fontTools.misc.psCharStrings import T2CharString
from fontTools.pens.ttGlyphPen import TTGlyphPen
from fontTools.ttLib import TTFont
from fontTools.ttLib.tables._g_l_y_f import Glyph, GlyphComponent

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus", "font")


def square(size=600, x=50, y=0):
    pen = TTGlyphPen(None)
    pen.moveTo((x, y))
    pen.lineTo((x, y + size))
    pen.lineTo((x + size, y + size))
    pen.lineTo((x + size, y))
    pen.closePath()
    return pen.glyph()


def truetype(glyphs, cmap=None, upem=1000):
    """A TrueType font of the given {name: Glyph}, .notdef first."""
    order = list(glyphs)
    fb = FontBuilder(upem, isTTF=True)
    fb.setupGlyphOrder(order)
    fb.setupCharacterMap(cmap if cmap is not None else {ord(n): n for n in order if len(n) == 1})
    fb.setupGlyf(glyphs)
    return finish(fb, order, upem)


def cff(charstrings, subrs=None, upem=1000):
    """A CFF font of the given {name: T2 program as a list}, .notdef first."""
    order = list(charstrings)
    fb = FontBuilder(upem, isTTF=False)
    fb.setupGlyphOrder(order)
    fb.setupCharacterMap({ord(n): n for n in order if len(n) == 1})
    fb.setupCFF("Hostile", {"FullName": "Hostile"}, {n: T2CharString(program=p) for n, p in charstrings.items()}, {})
    if subrs is not None:
        cff_table = fb.font["CFF "].cff
        private = cff_table.topDictIndex[0].Private
        private.Subrs = SubrsIndex(private=private)
        for program in subrs:
            private.Subrs.append(T2CharString(program=program, private=private, globalSubrs=cff_table.GlobalSubrs))
    return finish(fb, order, upem)


def finish(fb, order, upem):
    """The tables every test font has: metrics, names, OS/2 and post."""
    fb.setupHorizontalMetrics({n: (upem // 2, 0) for n in order})
    fb.setupHorizontalHeader(ascent=upem * 4 // 5, descent=-upem // 5)
    fb.setupNameTable({"familyName": "Hostile", "styleName": "Regular"})
    fb.setupOS2()
    fb.setupPost(keepGlyphNames=len(order) < 32768)  # format 2 cannot name more
    return fb.font


def save(font, name):
    font.recalcBBoxes = False  # a composite loop would recurse forever
    buf = io.BytesIO()
    font.save(buf)
    write(buf.getvalue(), name)


def write(data, name):
    with open(os.path.join(OUT, name), "wb") as f:
        f.write(data)


def composite(*refs, scale=None):
    g = Glyph()
    g.numberOfContours = -1
    g.components = []
    for ref in refs:
        c = GlyphComponent()
        c.glyphName = ref
        c.x = c.y = 0
        c.flags = 0
        if scale is not None:
            c.transform = scale
        g.components.append(c)
    return g


def table_bytes(font, tag):
    """The compiled font and the offset and length of one of its tables."""
    buf = io.BytesIO()
    font.recalcBBoxes = False
    font.save(buf)
    data = bytearray(buf.getvalue())
    offset, length = struct.unpack(">II", data[directory_record(data, tag) + 8:directory_record(data, tag) + 16])
    return data, offset, length


def directory_record(data, tag):
    count = struct.unpack(">H", data[4:6])[0]
    for i in range(count):
        if data[12 + 16 * i:16 + 16 * i] == tag.encode():
            return 12 + 16 * i
    raise KeyError(tag)


def main():
    os.environ.setdefault("SOURCE_DATE_EPOCH", "0")  # the same bytes on every run (head.created, head.modified)
    os.makedirs(OUT, exist_ok=True)
    notdef = square(500)

    # Composite loops: A -> B -> A, and a glyph that refers to itself.
    # (made from harmless references first: fontTools computes bounds through them)
    font = truetype({".notdef": notdef, "base": square(), "A": composite("base"), "B": composite("base"), "C": composite("base")})
    for name, ref in (("A", "B"), ("B", "A"), ("C", "C")):
        font["glyf"][name].components[0].glyphName = ref
    save(font, "composite-loop.ttf")

    # 100-deep nesting: g0 is a square, g_k refers to g_{k-1}.
    glyphs = {".notdef": notdef, "g0": square()}
    for k in range(1, 101):
        glyphs[f"g{k}"] = composite(f"g{k - 1}")
    save(truetype(glyphs, cmap={0x41: "g100", 0x42: "g50"}), "composite-100-deep.ttf")

    # Extreme 2.14 scales: the largest and smallest representable, and a shear.
    big = 1.99993896484375
    save(truetype({".notdef": notdef, "base": square(), "A": composite("base", scale=[[big, big], [big, big]]),
                   "B": composite("base", scale=[[-2.0, 0], [0, -2.0]]), "C": composite("base", scale=[[1 / 16384, 0], [0, 1 / 16384]]),
                   "D": composite(*["A"] * 8)}), "composite-extreme-scale.ttf")

    # Coordinates at +-32767 (the range of glyf; each step is at most 32767, as deltas are 16-bit): a full-range
    # shape with a curve, and a long sliver.
    M = 32767
    pen = TTGlyphPen(None)
    pen.moveTo((-M, -M))
    for p in ((0, -M), (M, -M), (M, 0)):
        pen.lineTo(p)
    pen.qCurveTo((M, M), (0, M))
    for p in ((-M, M), (-M, 0)):
        pen.lineTo(p)
    pen.closePath()
    pen.moveTo((-M, 0))
    for p in ((0, 0), (M, 1), (M, 0), (0, 0)):
        pen.lineTo(p)
    pen.closePath()
    save(truetype({".notdef": notdef, "A": pen.glyph()}), "coordinates-32767.ttf")

    # Contour ends that decrease, and ones past the last point (written into the compiled glyf by hand).
    font = truetype({".notdef": notdef, "A": square(), "B": square(300)})
    data, offset, length = table_bytes(font, "glyf")
    loca_font = TTFont(io.BytesIO(bytes(data)))
    loca = loca_font["loca"]
    for name, ends in (("A", (3, 1)), ("B", (9000,))):
        start = offset + loca[loca_font.getGlyphID(name)]
        contours = struct.unpack(">h", data[start:start + 2])[0]
        for i in range(min(contours, len(ends))):
            struct.pack_into(">H", data, start + 10 + 2 * i, ends[i])
    write(bytes(data), "contour-ends-bad.ttf")

    # CFF: coordinates that accumulate far past 16 bits (1000 lines of +32767, +32767 from one moveto).
    program = [0, 0, "rmoveto"]
    for _ in range(1000):
        program += [32767, 32767, "rlineto"]
    program += ["endchar"]
    square_cs = [100, 0, "rmoveto", 500, 0, 0, 500, -500, 0, "rlineto", "endchar"]
    save(cff({".notdef": square_cs, "A": program}), "cff-coordinates-accumulate.otf")

    # CFF: a contour folding back and forth along one line, 300 times (lint's crossing tests spent the whole
    # per-pair subdivision budget on every pair of these collinear lines: 14 s, found by fuzz_font).
    program = [0, 0, "rmoveto"]
    for _ in range(150):
        program += [30000, 30000, "rlineto", -30002, -30002, "rlineto"]
    program += ["endchar"]
    save(cff({".notdef": square_cs, "A": program}), "cff-folded-along-one-line.otf")

    # TrueType: 200 nested lenses 1 unit apart, which never cross but whose curves' boxes all meet: the
    # crossing tests subdivide every pair of them without finding anything, and stop at the glyph's budget.
    pen = TTGlyphPen(None)
    for k in range(200):
        pen.moveTo((-k, 0))
        pen.qCurveTo((250, 2 * (250 + k)), (500 + k, 0))
        pen.qCurveTo((250, -2 * (250 + k)), (-k, 0))
        pen.closePath()
    save(truetype({".notdef": notdef, "A": pen.glyph()}), "nested-lenses.ttf")

    # CFF: a subroutine that calls itself, and a huge operand stack (past the 48 or 513 that the specs allow).
    bias = 107  # the subroutine number bias for fewer than 1240 subroutines
    save(cff({".notdef": square_cs, "A": [0 - bias, "callsubr", "endchar"], "B": [1 - bias, "callsubr", "endchar"],
              "C": list(range(1000)) + ["rlineto", "endchar"]},
             subrs=[[0 - bias, "callsubr", "return"], [1 - bias, "callsubr", 0 - bias, "callsubr", "return"]]),
         "cff-subroutine-recursion.otf")

    # Truncated tables: glyf, loca, cmap, hmtx and CFF each with half its length in the table directory.
    for tag, base in (("glyf", None), ("loca", None), ("cmap", None), ("hmtx", None), ("CFF ", "cff")):
        font = cff({".notdef": square_cs, "A": square_cs}) if base else truetype({".notdef": notdef, "A": square(), "B": square(200)})
        data, offset, length = table_bytes(font, tag)
        struct.pack_into(">I", data, directory_record(data, tag) + 12, length // 2)
        write(bytes(data), f"truncated-{tag.strip().lower()}.{'otf' if base else 'ttf'}")

    # Giant cmap ranges: format 12 groups over all of Unicode, and a format 14 table with a huge default range.
    font = truetype({".notdef": notdef, "A": square()})
    data, _, _ = table_bytes(font, "cmap")
    write(bytes(giant_cmap(data)), "cmap-giant-ranges.ttf")

    # 65535 glyphs, all empty but the first two.
    glyphs = {".notdef": notdef, "A": square()}
    empty = Glyph()
    for k in range(2, 65535):
        glyphs[f"e{k}"] = empty
    save(truetype(glyphs, cmap={0x41: "A", 0x42: "e65534"}), "glyphs-65535.ttf")

    # One contour of 30,000 points (#33): lint's 60,000 reports each looked for their point by a scan (182 s).
    pen = TTGlyphPen(None)
    n = 30000
    ring = [(500 + round(400 * math.cos(2 * math.pi * i / n) * (1 + 0.05 * (i % 2))), 500 + round(400 * math.sin(2 * math.pi * i / n)))
            for i in range(n)]
    pen.moveTo(ring[0])
    for p in ring[1:]:
        pen.lineTo(p)
    pen.closePath()
    save(truetype({".notdef": notdef, "A": pen.glyph()}), "contour-30000-points.ttf")

    # A composite that grows with its depth (#33): each of 20 levels references the one below twice, 5 units
    # apart, so "A" is 2^20 triangles (lint took 16 s and 2.2 GB for its millions of warnings). FreeType
    # loads the levels up to 13 (8192 triangles, 24576 points).
    tri = TTGlyphPen(None)
    tri.moveTo((0, 0))
    tri.lineTo((5, 10))
    tri.lineTo((10, 0))
    tri.closePath()
    glyphs = {".notdef": notdef, "g0": tri.glyph()}
    for k in range(1, 21):
        g = composite(f"g{k - 1}", f"g{k - 1}")
        g.components[1].x = 5
        glyphs[f"g{k}"] = g
    glyphs["A"] = composite("g20")
    save(truetype(glyphs, cmap={0x41: "A"}), "composite-growth.ttf")

    # unitsPerEm 16 (#33): a 600-unit square is 37 ems, 900 px at "24 px"; compare --sizes 8,24 --truth of
    # a whole font so made took minutes. Glyphs past 16 ems are left out with the reason.
    save(truetype({".notdef": notdef, "A": square()}, upem=16), "units-per-em-16.ttf")

    # Terminal escape sequences (#33) in the names and in a glyph name: clear the screen, set the window
    # title, recolour, and a right-to-left override.
    escape = "\x1b[2J\x1b]0;pwned\x07\x1b[31m\u202e"
    glyph = "A\x1b[2J\x1b]0;pwned\x07\x9b31m"  # post names are bytes: the 8-bit CSI (0x9b) instead of U+202E
    font = truetype({".notdef": notdef, glyph: square()}, cmap={0x41: glyph})
    font["name"].setName("Hostile" + escape, 1, 3, 1, 0x409)
    font["name"].setName("Hostile" + escape + " Regular", 4, 3, 1, 0x409)
    font["name"].setName("Version 1.0" + escape, 5, 3, 1, 0x409)
    save(font, "names-terminal-escapes.ttf")


def giant_cmap(data):
    """Replaces the cmap table's bytes with a format 12 table of groups covering 0..0x10FFFF many times over,
    each mapping to glyph ids past the font's, and a format 14 table whose default ranges cover everything."""
    groups = [(0, 0x10FFFF, 1), (0x41, 0xFFFFFFFF, 0x7FFFFFFF), (0x10FFFF, 0x10FFFF, 65535)] * 200
    f12 = struct.pack(">HHIII", 12, 0, 16 + 12 * len(groups), 0, len(groups))
    f12 += b"".join(struct.pack(">III", *g) for g in groups)
    ranges = [(0, 255)] * 4000  # 4000 ranges of 256 code points: over a million default mappings
    default_uvs = struct.pack(">I", len(ranges)) + b"".join(struct.pack(">I", s)[1:] + bytes([n]) for s, n in ranges)
    f14_header = struct.pack(">HII", 14, 10 + 11 + len(default_uvs), 1)
    f14 = f14_header + struct.pack(">I", 0xFE00)[1:] + struct.pack(">II", 10 + 11, 0) + default_uvs
    cmap = struct.pack(">HH", 0, 2) + struct.pack(">HHI", 0, 5, 4 + 16) + struct.pack(">HHI", 3, 10, 4 + 16 + len(f14)) + f14 + f12
    count = struct.unpack(">H", data[4:6])[0]
    rec = directory_record(data, "cmap")
    offset, length = struct.unpack(">II", data[rec + 8:rec + 16])
    out = data[:offset] + cmap + data[offset + length:]
    struct.pack_into(">I", out, rec + 12, len(cmap))
    for j in range(count):  # tables after cmap move by the change in its length
        r = 12 + 16 * j
        o = struct.unpack(">I", out[r + 8:r + 12])[0]
        if o > offset:
            struct.pack_into(">I", out, r + 8, o + len(cmap) - length)
    return out


if __name__ == "__main__":
    sys.exit(main())
