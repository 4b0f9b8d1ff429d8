#!/usr/bin/python3
"""The ink table of the README: how dark text comes out of glyphscan render (each blending, with and without
--darken) against hb-view and pango-view, for the bundled DejaVu Sans at 6-48 px, dark on light and light on
dark. Ink is the sum over pixels of the text colour's share (darkness on white, brightness on black), in
pixels. Needs Debian's python3-pil, libharfbuzz-bin (hb-view) and pango1.0-tools (pango-view).

    /usr/bin/python3 docs/ink-table.py build/glyphscan
"""
import os
import subprocess
import sys
import tempfile
import warnings

from PIL import Image

TEXT = "Hello, world"
SIZES = [6, 8, 12, 16, 24, 32, 48]
FONT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "fonts", "DejaVuSans.ttf")


def ink(path, dark_on_light):
    with warnings.catch_warnings():  # Pillow warns on palette PNGs with a tRNS chunk
        warnings.simplefilter("ignore")
        img = Image.open(path).convert("RGB").convert("L")
    values = img.getdata()
    return sum((255 - v) if dark_on_light else v for v in values) / 255.0


def engines(glyphscan, size, dark_on_light, out):
    fg, bg = ("#000000", "#ffffff") if dark_on_light else ("#ffffff", "#000000")
    ours = [glyphscan, "render", "--font", FONT, "--size", str(size), "--fg", fg, "--bg", bg, TEXT, "-o", out]
    return {
        "glyphscan (srgb, the default)": ours + ["--blend", "srgb"],
        "glyphscan --blend linear": ours + ["--blend", "linear"],
        "glyphscan --blend linear --darken": ours + ["--blend", "linear", "--darken"],
        "hb-view": ["hb-view", f"--font-size={size}", f"--foreground={fg}", f"--background={bg}", "-o", out, FONT, TEXT],
        "pango-view": ["pango-view", "-q", f"--font=DejaVu Sans {size}px", f"--foreground={fg}", f"--background={bg}",
                       "--hinting=none", "-o", out, f"--text={TEXT}"],
    }


def main():
    glyphscan = sys.argv[1] if len(sys.argv) > 1 else "glyphscan"
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "ink.png")
        for dark_on_light in (True, False):
            rows = {}
            for size in SIZES:
                for name, cmd in engines(glyphscan, size, dark_on_light, out).items():
                    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
                    rows.setdefault(name, []).append(ink(out, dark_on_light))
            print(f"\n{'dark on light' if dark_on_light else 'light on dark'}, ink of \"{TEXT}\" (pixels; in brackets: against hb-view)\n")
            print("| engine | " + " | ".join(f"{s} px" for s in SIZES) + " |")
            print("|---|" + "---|" * len(SIZES))
            reference = rows["hb-view"]
            for name, values in rows.items():
                cells = [f"{v:.1f}" + ("" if name == "hb-view" else f" ({v / r:.2f})") for v, r in zip(values, reference)]
                print(f"| {name} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
