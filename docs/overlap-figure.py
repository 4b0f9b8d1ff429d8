#!/usr/bin/python3
"""Makes tests/readme-images/overlap-*.png: one glyph of a variable font, enlarged, as our filler, FreeType
(FT_Outline_Render, what applications get for fonts without overlap flags), FreeType's forced 4x4 path and
the exact coverage, each with its error map against the exact coverage (red: too dark, blue: too light).

Usage: docs/overlap-figure.py GLYPHSCAN FONT CHAR SIZE VARIATIONS OUT.png
It runs `GLYPHSCAN glyph` four times and composes the panels with Pillow (Debian's python3-pil)."""
import subprocess
import sys
import tempfile
from pathlib import Path

from PIL import Image, ImageDraw

exe, font, char, size, variations, out = sys.argv[1:7]
SCALE = 10
ENGINES = [
    ("glyphscan", ["--engine", "ours"]),
    ("FreeType", ["--engine", "freetype", "--freetype-overlap", "off"]),
    ("FreeType 4x4", ["--engine", "freetype", "--freetype-overlap", "force"]),
    ("exact", ["--engine", "truth"]),
]

with tempfile.TemporaryDirectory() as tmp:
    images = []
    for i, (_, extra) in enumerate(ENGINES):
        path = Path(tmp) / f"{i}.png"
        subprocess.run([exe, "glyph", char, "--font", font, "--size", size, "--variations", variations, *extra,
                        "-o", str(path)], check=True, stdout=subprocess.DEVNULL)
        images.append(Image.open(path).convert("L"))

truth = images[-1]
w, h = truth.size
pw, ph, gap, label = w * SCALE, h * SCALE, 12, 30
sheet = Image.new("RGB", (len(ENGINES) * (pw + gap) + gap, 2 * (ph + label) + 3 * gap), (238, 238, 238))
draw = ImageDraw.Draw(sheet)


def panel(x0, y0, pixel):
    for y in range(h):
        for x in range(w):
            draw.rectangle([x0 + x * SCALE, y0 + y * SCALE, x0 + (x + 1) * SCALE - 1, y0 + (y + 1) * SCALE - 1], fill=pixel(x, y))
    for x in range(0, pw + 1, SCALE):  # the pixel grid
        draw.line([x0 + x, y0, x0 + x, y0 + ph - 1], fill=(205, 205, 215))
    for y in range(0, ph + 1, SCALE):
        draw.line([x0, y0 + y, x0 + pw - 1, y0 + y], fill=(205, 205, 215))


def error_colour(d):
    if d == 0:
        return (255, 255, 255)
    k = min(255, 40 + 2 * abs(d))
    return (255, 255 - k, 255 - k) if d > 0 else (255 - k, 255 - k, 255)


for i, (name, _) in enumerate(ENGINES):
    x0 = gap + i * (pw + gap)
    img = images[i]
    worst = max(abs(img.getpixel((x, y)) - truth.getpixel((x, y))) for y in range(h) for x in range(w))
    draw.text((x0, gap), name, fill=(0, 0, 0))
    if i < len(ENGINES) - 1:
        draw.text((x0, gap + 12), f"up to {worst} levels off", fill=(0, 0, 0))
    panel(x0, gap + label, lambda x, y: (255 - img.getpixel((x, y)),) * 3)
    if i < len(ENGINES) - 1:
        draw.text((x0, 2 * gap + label + ph + 12), "error vs exact", fill=(0, 0, 0))
        panel(x0, 2 * gap + 2 * label + ph, lambda x, y: error_colour(img.getpixel((x, y)) - truth.getpixel((x, y))))
sheet.save(out)
