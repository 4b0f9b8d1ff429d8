#!/usr/bin/python3
"""The Python module's speed per glyph, side by side in one run: glyphscan's render_many over every glyph of
a font that has an outline, the C++ bench's figures for the same glyphs (glyphscan bench --engine ours: its
hoisted column, which times already-loaded and already-classified outlines, and its full path,
render_glyphs, the same work as render_many in C++), and freetype-py (Debian's python3-freetype) loading
and rendering each glyph into a numpy array, as its users do. Interleaved, median of REPS.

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
face = freetype.Face(path)
# The glyphs bench times: those with an outline.
glyphs = []
for g in range(font.num_glyphs):
    face.load_glyph(g, freetype.FT_LOAD_NO_SCALE)
    if face.glyph.outline.n_points > 0:
        glyphs.append(g)


def freetype_py(size):
    face.set_pixel_sizes(0, size)
    for g in glyphs:
        face.load_glyph(g, freetype.FT_LOAD_RENDER | freetype.FT_LOAD_NO_HINTING)
        bitmap = face.glyph.bitmap
        np.array(bitmap.buffer, dtype=np.uint8).reshape(bitmap.rows, bitmap.width)


def ours(size):
    font.render_many(glyphs, size)




def bench(size):
    """One repetition of the C++ bench at one size: (hoisted ns, full-path ns)."""
    with tempfile.NamedTemporaryFile(suffix=".json") as out:
        subprocess.run([exe, "bench", "--font", path, "--sizes", str(size), "--reps", "1", "--engine", "ours", "--json", out.name],
                       check=True, capture_output=True)
        figures = json.load(open(out.name))[0]
    return figures["hoisted_ours_ns_per_glyph"], figures["ours_ns_per_glyph"]


print(f"{path}, {len(glyphs)} glyphs, median of {reps} interleaved runs, ns per glyph")
print("| px | glyphscan render_many | C++ full path (render_glyphs) | ratio | C++ per glyph (loaded outlines) | ratio | "
      "freetype-py load+render+numpy | ours / freetype-py |")
print("|---|---|---|---|---|---|---|---|")
for size in sizes:
    times = {"ours": [], "ft": [], "bench": [], "batch": []}
    for _ in range(reps):
        per_glyph, batch = bench(size)
        times["bench"].append(per_glyph)
        times["batch"].append(batch)
        for name, run in (("ours", ours), ("ft", freetype_py)):
            start = time.perf_counter()
            run(size)
            times[name].append((time.perf_counter() - start) / len(glyphs) * 1e9)
    o, f, b, p = (statistics.median(times[k]) for k in ("ours", "ft", "batch", "bench"))
    print(f"| {size} | {o:.0f} | {b:.0f} | {o / b:.2f} | {p:.0f} | {o / p:.2f} | {f:.0f} | {o / f:.2f} |")
