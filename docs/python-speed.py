#!/usr/bin/python3
"""The Python module's speed per glyph, side by side in one run: glyphscan's render_many over every glyph of
a font, the C++ bench's figure for our pipeline on the same font (glyphscan bench --engine ours, which
times already-loaded outlines), and freetype-py (Debian's python3-freetype) loading and rendering each
glyph into a numpy array, as its users do. Interleaved, median of REPS.

Usage: PYTHONPATH=build/python /usr/bin/python3 docs/python-speed.py build/glyphscan [FONT] [REPS]"""
import json
import statistics
import subprocess
import sys
import tempfile
import time

import freetype
import numpy as np

import glyphscan

exe = sys.argv[1]
path = sys.argv[2] if len(sys.argv) > 2 else "fonts/DejaVuSans.ttf"
reps = int(sys.argv[3]) if len(sys.argv) > 3 else 5
sizes = [8, 16, 64]
font = glyphscan.Font(path)
glyphs = list(range(font.num_glyphs))
face = freetype.Face(path)


def freetype_py(size):
    face.set_pixel_sizes(0, size)
    for g in glyphs:
        face.load_glyph(g, freetype.FT_LOAD_RENDER | freetype.FT_LOAD_NO_HINTING)
        bitmap = face.glyph.bitmap
        np.array(bitmap.buffer, dtype=np.uint8).reshape(bitmap.rows, bitmap.width)


def ours(size):
    font.render_many(glyphs, size)


with tempfile.NamedTemporaryFile(suffix=".json") as out:
    subprocess.run([exe, "bench", "--font", path, "--sizes", ",".join(map(str, sizes)), "--reps", str(reps), "--engine", "ours",
                    "--json", out.name], check=True, capture_output=True)
    bench = {s["px"]: s["ours_ns_per_glyph"] for s in json.load(open(out.name))}

print(f"{path}, {len(glyphs)} glyphs, median of {reps} interleaved runs, ns per glyph")
print("| px | glyphscan render_many | C++ bench (loaded outlines) | ratio | freetype-py load+render+numpy | ours / freetype-py |")
print("|---|---|---|---|---|---|")
for size in sizes:
    times = {"ours": [], "ft": []}
    for _ in range(reps):
        for name, run in (("ours", ours), ("ft", freetype_py)):
            start = time.perf_counter()
            run(size)
            times[name].append((time.perf_counter() - start) / len(glyphs) * 1e9)
    o, f = statistics.median(times["ours"]), statistics.median(times["ft"])
    print(f"| {size} | {o:.0f} | {bench[size]:.0f} | {o / bench[size]:.2f} | {f:.0f} | {o / f:.2f} |")
