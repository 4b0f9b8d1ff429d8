"""diff finds exactly the changes made, over many generated releases: fontTools takes a subset of DejaVu Sans
and changes random glyphs (a point moved up or down, an advance, a code point unmapped) and one kerning
class pair, and `glyphscan diff --json` must list those glyphs and code points and no others, and the
kerning change in the word of that pair. Run by ctest (test `python`)."""
import json
import os
import random
import subprocess
from pathlib import Path

import pytest

fontTools = pytest.importorskip("fontTools")
from fontTools import subset  # noqa: E402
from fontTools.ttLib import TTFont  # noqa: E402

EXE = os.environ["GLYPHSCAN_EXE"]
SOURCE = Path(os.environ["GLYPHSCAN_SOURCE_DIR"])


@pytest.fixture(scope="module")
def base(tmp_path_factory):
    """DejaVu Sans cut to Latin letters and digits, unhinted outlines as they are."""
    path = tmp_path_factory.mktemp("base") / "base.ttf"
    options = subset.Options()
    options.layout_features = ["kern"]
    options.glyph_names = True  # post format 2: glyphs pair by name
    font = TTFont(SOURCE / "fonts" / "DejaVuSans.ttf")
    sub = subset.Subsetter(options)
    sub.populate(text="ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789")
    sub.subset(font)
    font.save(path)
    return path


def change_kerning(font, rng):
    """Changes one class pair of the GPOS kern lookup (PairPos format 2, as DejaVu's); returns the two glyphs
    of a pair it kerns."""
    cmap = font.getBestCmap()
    mapped = set(cmap.values())
    (st,) = [st for lookup in font["GPOS"].table.LookupList.Lookup for st in lookup.SubTable]
    assert st.Format == 2
    first_of = {}
    for g in st.Coverage.glyphs:
        first_of.setdefault(st.ClassDef1.classDefs.get(g, 0), []).append(g)
    second_of = {}
    for g, c in st.ClassDef2.classDefs.items():
        second_of.setdefault(c, []).append(g)
    pairs = [(c1, c2) for c1, record in enumerate(st.Class1Record) for c2, value in enumerate(record.Class2Record)
             if c2 and value.Value1 and value.Value1.XAdvance and c1 in first_of and c2 in second_of
             and set(first_of[c1]) & mapped and set(second_of[c2]) & mapped]
    c1, c2 = rng.choice(sorted(pairs))
    st.Class1Record[c1].Class2Record[c2].Value1.XAdvance += rng.choice([-1, 1]) * rng.randint(30, 120)
    return rng.choice(sorted(set(first_of[c1]) & mapped)), rng.choice(sorted(set(second_of[c2]) & mapped))


def release(base, out, rng):
    """A changed copy of `base`: returns the glyph names with a point moved, with another advance, the code
    points unmapped, and the characters of a kerned pair whose kerning changed."""
    font = TTFont(base)
    kerned = change_kerning(font, rng)
    glyf, hmtx = font["glyf"], font["hmtx"]
    used_as_component = {c.glyphName for g in glyf.glyphs.values() if g.isComposite() for c in g.components}
    simple = sorted(n for n in font.getGlyphOrder()
                    if n != ".notdef" and glyf[n].numberOfContours > 0 and n not in used_as_component)
    moved = set(rng.sample(simple, rng.randint(1, 6)))
    for name in moved:
        g = glyf[name]
        i = rng.randrange(len(g.coordinates))
        x, y = g.coordinates[i]
        g.coordinates[i] = (x, y + rng.choice([-1, 1]) * rng.randint(40, 200))  # up or down: the left bearing stays
    advanced = set(rng.sample(sorted(n for n in font.getGlyphOrder() if n != ".notdef"), rng.randint(0, 4)))
    for name in advanced:
        advance, lsb = hmtx[name]
        hmtx[name] = (advance + rng.choice([-1, 1]) * rng.randint(10, 100), lsb)
    cmap = font.getBestCmap()
    pair = "".join(chr(next(u for u, g in sorted(cmap.items()) if g == name)) for name in kerned)
    unmapped = set(rng.sample(sorted(u for u in cmap if chr(u) not in pair), rng.randint(0, 3)))
    for table in font["cmap"].tables:
        for u in unmapped:
            table.cmap.pop(u, None)
    font.save(out)
    return moved, advanced, unmapped, pair


@pytest.mark.parametrize("seed", range(40))
def test_diff_lists_exactly_the_changes_made(base, tmp_path, seed):
    rng = random.Random(seed)
    new = tmp_path / "new.ttf"
    moved, advanced, unmapped, pair = release(base, new, rng)
    report_path = tmp_path / "diff.json"
    r = subprocess.run([EXE, "diff", str(base), str(new), "--sizes", "16", "--text", pair, "--json", str(report_path)],
                       capture_output=True, text=True)
    assert r.returncode == 1, r.stderr
    report = json.loads(report_path.read_text())
    by_change = {kind: {g["name"] for g in report["glyphs"] if kind in g["changes"]} for kind in ("outline", "metrics", "render")}
    assert by_change["outline"] == moved
    assert by_change["metrics"] == advanced
    assert by_change["render"] == moved  # a point moved 40 units or more shows at 16 px; an advance alone draws nothing
    assert {g["name"] for g in report["glyphs"]} == moved | advanced
    assert {int(u[2:], 16) for u in report["removed_codepoints"]} == unmapped
    assert report["added_codepoints"] == [] and report["remapped_codepoints"] == []
    assert report["added_glyphs"] == [] and report["removed_glyphs"] == []
    for g in report["glyphs"]:
        if g["name"] in moved:
            assert g["moved_points"] == 1
    (word,) = report["words"]
    assert word["text"] == pair and word["kerning_changes"] == 1 and word["mark_changes"] == 0 and "substitution" not in word["changes"]


def test_a_release_against_itself_reports_nothing(base):
    r = subprocess.run([EXE, "diff", str(base), str(base), "--sizes", "8,16,32", "--json", "-"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    report = json.loads(r.stdout)
    assert report["changed"] is False and report["glyphs"] == [] and report["worst_levels"] == 0
    assert all(not w["changes"] for w in report["words"]) and report["words"]
