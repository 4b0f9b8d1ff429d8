#!/usr/bin/python3
"""Makes tests/readme-images/sdf-*.png: why a distance field must be exact. One glyph's 32 px field, ours and
FreeType's (FT_RENDER_MODE_SDF), each sampled 10 times larger by bilinear interpolation of its bytes and cut
at the edge (128), as a GPU draws text from a field; where contours overlap, FreeType's wrong distances and
signs show as dents and blobs.

Usage: docs/sdf-figure.py GLYPHSCAN FONT CHAR VARIATIONS OUT.png
It runs `GLYPHSCAN glyph --mode sdf` twice and composes the panels with Pillow (Debian's python3-pil)."""
import subprocess
import sys
import tempfile
from pathlib import Path

from PIL import Image, ImageDraw

exe, font, char, variations, out = sys.argv[1:6]
SCALE = 10
ENGINES = [("glyphscan (exact)", "ours"), ("FreeType sdf", "freetype")]

with tempfile.TemporaryDirectory() as tmp:
    panels = []
    for i, (_, engine) in enumerate(ENGINES):
        path = Path(tmp) / f"{i}.png"
        subprocess.run([exe, "glyph", char, "--font", font, "--variations", variations, "--size", "32", "--mode", "sdf",
                        "--spread", "8", "--engine", engine, "-o", str(path)], check=True, stdout=subprocess.DEVNULL)
        field = Image.open(path).convert("L")
        big = field.resize((field.width * SCALE, field.height * SCALE), Image.BILINEAR)
        panels.append(big.point(lambda v: 0 if v >= 128 else 255))  # ink (inside) dark on white

label_height = 28
width = sum(p.width for p in panels) + 10 * (len(panels) + 1)
height = max(p.height for p in panels) + label_height + 10
sheet = Image.new("L", (width, height), 255)
draw = ImageDraw.Draw(sheet)
x = 10
for (label, _), panel in zip(ENGINES, panels):
    sheet.paste(panel, (x, label_height))
    draw.text((x, 8), label, fill=0)
    x += panel.width + 10
sheet.save(out, optimize=False)
