"""The Python module against the command-line tool: every array, outline and report equals what the CLI
writes for the same arguments. Run by ctest (test `python`) with Debian's interpreter, the module from the
build tree (PYTHONPATH) and GLYPHSCAN_EXE, GLYPHSCAN_SOURCE_DIR set."""
import concurrent.futures
import json
import os
import re
import subprocess
import threading
import time
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

import glyphscan

EXE = os.environ["GLYPHSCAN_EXE"]
SOURCE = Path(os.environ["GLYPHSCAN_SOURCE_DIR"])
CANTARELL = str(SOURCE / "fonts" / "Cantarell-Regular.otf")
INTER = "/usr/share/fonts/truetype/inter-vf/Inter.var.ttf"


def cli(*args, cwd=None):
    result = subprocess.run([EXE, *args], capture_output=True, text=True, cwd=cwd)
    assert result.returncode in (0, 1), result.stderr
    return result


def png(path):
    return np.asarray(Image.open(path))


@pytest.mark.parametrize(
    "font_args, glyph, size, cli_args, kwargs",
    [
        ([], "g", 24, [], {}),
        ([], "g", 8, ["--engine", "freetype"], {"engine": "freetype"}),
        ([], "A", 16, ["--engine", "truth"], {"engine": "truth"}),
        (["--font", CANTARELL], "a", 12, ["--flatten", "chords", "--tolerance", "0.05"], {"flatten": "chords", "tolerance": 0.05}),
        ([], "A", 24, ["--canvas", "40x30", "--origin", "3.5,25.25"], {"canvas": (40, 30), "origin": (3.5, 25.25)}),
        ([], "o", 13, ["--fill", "evenodd", "--hinting", "light"], {"fill": "evenodd", "hinting": "light"}),
    ],
)
def test_render_equals_the_png_glyph_writes(tmp_path, font_args, glyph, size, cli_args, kwargs):
    out = tmp_path / "g.png"
    cli("glyph", glyph, "--size", str(size), *font_args, *cli_args, "-o", str(out))
    font = glyphscan.Font(font_args[1]) if font_args else glyphscan.Font.default()
    image = font.render(glyph, size, **kwargs)
    assert image.dtype == np.uint8 and image.ndim == 2
    assert np.array_equal(np.asarray(image), png(out))


@pytest.mark.parametrize("font_path, glyph, engine", [(None, "g", "ours"), (None, "g", "freetype"), (INTER, "A", "ours")])
def test_sdf_equals_the_files_glyph_mode_sdf_writes(tmp_path, font_path, glyph, engine):
    font_args = ["--font", font_path] if font_path else []
    cli("glyph", glyph, "--size", "32", "--mode", "sdf", "--spread", "6", "--engine", engine, *font_args, "-o", str(tmp_path / "f.png"))
    font = glyphscan.Font(font_path) if font_path else glyphscan.Font.default()
    field = font.sdf(glyph, 32, spread=6, engine=engine)
    assert field.distances.dtype == np.float32 and field.bytes.dtype == np.uint8
    assert np.array_equal(field.bytes, png(tmp_path / "f.png"))
    if engine == "ours":
        cli("glyph", glyph, "--size", "32", "--mode", "sdf", "--spread", "6", *font_args, "-o", str(tmp_path / "f.npy"))
        assert np.array_equal(field.distances, np.load(tmp_path / "f.npy"))
        assert field.distances.max() <= 6 and field.distances.min() == -6
    with pytest.raises(glyphscan.Error, match="spread"):
        font.sdf(glyph, 32, spread=40)


def test_atlas_equals_the_png_and_json_atlas_writes(tmp_path):
    cli("atlas", "--chars", "AVTo.", "--size", "30", "--mode", "sdf", "--spread", "4", "-o", str(tmp_path / "a.png"),
        "--json", str(tmp_path / "a.json"))
    image, layout = glyphscan.atlas(glyphscan.Font.default(), "AVTo.", size=30, mode="sdf", spread=4)
    assert np.array_equal(image, png(tmp_path / "a.png"))
    written = json.loads((tmp_path / "a.json").read_text())
    assert written["image"] == "a.png" and layout["image"] == ""
    written["image"] = ""
    assert layout == written
    assert [g["codepoints"] for g in layout["glyphs"]] == [[ord(c)] for c in "AVTo."]
    with pytest.raises(glyphscan.Error, match="mode"):
        glyphscan.atlas(mode="msdf")


def test_a_variable_instance_and_a_glyph_index(tmp_path):
    font = glyphscan.Font(INTER, variations={"wght": 700})
    assert font.instance == "wght=700"
    assert font.axes[0] == {"tag": "wght", "min": 100.0, "default": 400.0, "max": 900.0}
    assert len(font.named_instances) == 18
    out = tmp_path / "a.png"
    cli("glyph", "--index", "36", "--font", INTER, "--variations", "wght=700", "--size", "32", "-o", str(out))
    assert np.array_equal(font.render(36, 32), png(out))
    assert np.array_equal(glyphscan.Font(INTER, named_instance=13).render("A", 20), glyphscan.Font(INTER, variations="wght=700").render("A", 20))


def test_the_array_owns_glyphscans_buffer_and_knows_its_origin_and_box():
    image = glyphscan.Font.default().render("g", 24)
    assert isinstance(image, glyphscan.GlyphImage) and isinstance(image, np.ndarray)
    assert not image.flags.owndata  # glyphscan's buffer, not a copy
    x, y = image.origin
    x0, y0, x1, y1 = image.box
    assert x0 >= 0 and y0 >= 0 and x1 <= image.shape[1] and y1 <= image.shape[0]
    assert y0 < y < y1  # a g has a descender
    assert glyphscan.Font.default().render(" ", 24).box is None  # the space: no outline
    # Views, copies and arithmetic keep them (a slice has them moved by its corner: see below); a plain
    # array viewed as a GlyphImage has neither.
    for derived in (image.copy(), image + 1, image.view(glyphscan.GlyphImage)):
        assert isinstance(derived, glyphscan.GlyphImage) and derived.origin == image.origin and derived.box == image.box
    plain = np.zeros((2, 3), np.uint8).view(glyphscan.GlyphImage)
    assert plain.origin is None and plain.box is None
    del image, derived  # the buffer is freed with the last array over it (ASan would see otherwise)


def test_render_many_equals_render():
    font = glyphscan.Font(CANTARELL)
    glyphs = list(range(0, font.num_glyphs, 7))
    many = font.render_many(glyphs, 16)
    assert len(many) == len(glyphs)
    for g, image in zip(glyphs, many):
        single = font.render(g, 16)
        assert np.array_equal(image, single) and image.origin == single.origin
    # Glyphs as characters, glyph indices or numpy integers, in any iterable.
    by_name = font.render_many("ag", 16)
    by_index = font.render_many(np.array([font.glyph_index("a"), font.glyph_index("g")]), 16)
    assert all(np.array_equal(a, b) for a, b in zip(by_name, by_index))


def test_outline_equals_inspect_json():
    for font_args, glyph in (([], "g"), (["--font", CANTARELL], "a")):
        listed = json.loads(cli("inspect", glyph, "--size", "40", "--json", "-", *font_args).stdout)
        font = glyphscan.Font(font_args[1]) if font_args else glyphscan.Font.default()
        assert font.outline(glyph, 40) == listed


def test_compare_equals_compare_json(tmp_path):
    out = tmp_path / "r.json"
    cli("compare", "--sizes", "8,16", "--glyphs", "Hello", "--truth", "--phases", "2", "--json", str(out))
    report = glyphscan.compare(glyphscan.Font.default(), sizes=[8, 16], glyphs="Hello", truth=True, phases=2)
    assert report == json.loads(out.read_text())
    assert report["sizes"][0]["truth"]["ours_max_diff"] <= 1


def test_lint_equals_lint_json(tmp_path):
    out = tmp_path / "l.json"
    cli("lint", "--font", CANTARELL, "--json", str(out))
    font = glyphscan.Font(CANTARELL)
    written = json.loads(out.read_text())
    assert glyphscan.lint(font) == written["issues"]
    assert glyphscan.lint(font, report=True) == written
    assert {i["check"] for i in glyphscan.lint(font, checks=["kink"])} <= {"kink"}


def test_render_text_equals_the_png_render_writes(tmp_path):
    out = tmp_path / "t.png"
    cli("render", "--size", "24", "--width", "300", "Hello, world! Sphinx of black quartz", "-o", str(out))
    page = glyphscan.render_text("Hello, world! Sphinx of black quartz", size=24, width=300)
    assert page.shape[2] == 4 and page.dtype == np.uint8
    assert np.array_equal(page, np.asarray(Image.open(out).convert("RGBA")))
    two = glyphscan.render_text("Hello", fonts=[glyphscan.Font(CANTARELL)], size=24)
    assert two.shape[0] > 0 and (two[..., :3] < 128).any()


def test_errors_are_exceptions_with_glyphscans_messages():
    font = glyphscan.Font.default()
    with pytest.raises(FileNotFoundError):
        glyphscan.Font("/no/such/font.ttf")
    with pytest.raises(glyphscan.Error, match="is not a font"):
        glyphscan.Font(b"not a font at all")
    with pytest.raises(ValueError, match="out of range"):
        font.render(100000, 12)
    with pytest.raises(glyphscan.Error, match="size"):
        font.render("g", 0)
    with pytest.raises(glyphscan.Error, match="out of range"):
        font.render_many([1, -1], 12)
    with pytest.raises(glyphscan.Error, match="out of range"):
        font.render(10**30, 12)
    with pytest.raises(glyphscan.Error, match="not one character"):
        font.render_many(["a", "ab"], 12)
    with pytest.raises(TypeError, match="neither one character nor a glyph index"):
        font.render_many([1.5], 12)
    with pytest.raises(glyphscan.Error, match="engine"):
        font.render("g", 12, engine="cairo")
    with pytest.raises(glyphscan.Error, match="origin goes with canvas"):
        font.render("g", 12, origin=(1, 1))
    with pytest.raises(glyphscan.Error, match="canvas"):
        font.render("g", 12, canvas=(1 << 20, 1 << 20))
    with pytest.raises(glyphscan.Error):
        glyphscan.Font(INTER, variations={"nope": 1})
    with pytest.raises(glyphscan.Error, match="not a check"):
        glyphscan.lint(font, "g", checks=["spelling"])


def test_hostile_fonts_raise_or_render_and_never_crash():
    corpus = sorted((SOURCE / "tests" / "fuzz" / "corpus" / "font").iterdir())
    assert len(corpus) >= 10
    for path in corpus:
        data = path.read_bytes()
        try:
            font = glyphscan.Font(data)
        except glyphscan.Error:
            continue
        for g in range(min(font.num_glyphs, 64)):
            for call in (lambda: font.render(g, 16), lambda: font.outline(g, 16)):
                try:
                    call()
                except glyphscan.Error:
                    pass
        try:
            glyphscan.lint(font, list(range(min(font.num_glyphs, 64))))
        except glyphscan.Error:
            pass


def test_curves_are_the_lectures():
    arch = np.array([[0, 0], [30, 100], [70, 100], [100, 0]], dtype=float)
    ends = glyphscan.curves.bezier(arch, [0, 1])
    assert np.allclose(ends, arch[[0, 3]])
    left, right = glyphscan.curves.split(arch, 0.3)
    assert np.allclose(left[-1], right[0]) and np.allclose(left[-1], glyphscan.curves.bezier(arch, [0.3])[0])
    pyramid = glyphscan.curves.de_casteljau(arch, 0.5)
    assert [len(level) for level in pyramid] == [4, 3, 2, 1]
    assert np.allclose(glyphscan.curves.hermite((0, 0), (1, 0), (0, 0), (0, 0), [0, 1]), [[0, 0], [1, 0]])
    points = np.array([[0, 0], [20, 60], [50, 40], [80, 90], [100, 0]], dtype=float)
    spline = glyphscan.curves.catmull_rom(points, 0.0, False, 9)
    for p in points:  # passes through its points
        assert np.min(np.hypot(*(spline - p).T)) < 1e-9
    assert len(glyphscan.curves.chaikin(points, 2, False)) > len(points)
    hits = glyphscan.curves.intersect(arch, np.array([[0, 40], [100, 40]], dtype=float))
    assert hits.shape == (2, 4) and np.allclose(hits[:, 3], 40)


def test_the_gil_is_released_while_glyphscan_works():
    # While one thread is inside render_many, another runs Python: it could not if the GIL were held. (The
    # speed-up of two threads over one, 1.75x on 2 cores, is in the README; docs/python-speed.py and the
    # print below measure it. A timed assertion would fail on a busy machine.)
    font = glyphscan.Font(CANTARELL)
    glyphs = list(range(font.num_glyphs)) * 3
    window = {}
    ticks = []

    def work():
        window["start"] = time.perf_counter()
        font.render_many(glyphs, 96)
        window["end"] = time.perf_counter()

    worker = concurrent.futures.ThreadPoolExecutor(1)
    future = worker.submit(work)
    while not future.done():
        ticks.append(time.perf_counter())
    future.result()
    worker.shutdown()
    inside = [t for t in ticks if window["start"] < t < window["end"]]
    assert len(inside) > 100, f"{len(inside)} Python steps ran while glyphscan worked"

    chunks = [glyphs[i::2] for i in range(2)]

    def run(workers):
        start = time.perf_counter()
        with concurrent.futures.ThreadPoolExecutor(workers) as pool:
            list(pool.map(lambda c: font.render_many(c, 64), chunks))
        return time.perf_counter() - start

    print(f"two threads: {min(run(1) for _ in range(3)) / min(run(2) for _ in range(3)):.2f}x one")


def test_set_instance_during_a_render_on_another_thread_leaves_no_clone_of_the_old_instance():
    # #33: a render in flight returned its clone of the old instance to the pool after set_instance had
    # cleared it, and later renders drew the old instance while font.instance named the new one. The worker
    # renders without a pause, so set_instance falls inside one of its calls.
    font = glyphscan.Font(INTER, variations={"wght": 100})
    glyphs = list(range(300))
    stop = threading.Event()

    def work():
        calls = 0
        while not stop.is_set():
            font.render_many(glyphs, 64)
            calls += 1
        return calls

    with concurrent.futures.ThreadPoolExecutor(1) as pool:
        busy = pool.submit(work)
        time.sleep(0.05)
        font.set_instance(variations={"wght": 900})
        time.sleep(0.05)
        stop.set()
        assert busy.result() >= 2
    assert np.array_equal(font.render("A", 40), glyphscan.Font(INTER, variations={"wght": 900}).render("A", 40))


def test_the_readme_python_examples_run(tmp_path):
    readme = (SOURCE / "README.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", readme, re.S)
    assert blocks, "the README has a Python section"
    cwd = os.getcwd()
    os.chdir(tmp_path)
    try:
        for block in blocks:
            exec(compile(block, "README.md", "exec"), {})
    finally:
        os.chdir(cwd)


WQY = "/usr/share/fonts/truetype/wqy/wqy-microhei.ttc"


@pytest.mark.parametrize(
    "font_path, text, options, hb_args",
    [
        (None, "office AVATAR To", {}, []),
        (INTER, "office AVATAR To", {}, []),
        (INTER, "office", {"features": {"liga": False}}, ["--features=liga=0"]),
        (None, "office", {"features": "-liga,+smcp"}, ["--features=-liga,+smcp"]),
        (None, "e\u0301 a\u0308 \u1ea5", {}, []),  # marks positioned by GPOS: offsets
        (None, "\u0633\u0644\u0627\u0645 123", {}, []),  # Arabic: right to left, guessed
        (None, "abc", {"direction": "rtl"}, ["--direction=rtl"]),
        (None, "\u0633\u0644\u0627\u0645", {"language": "fa", "script": "Arab"}, ["--language=fa", "--script=Arab"]),
        (WQY, "\u6f22\u5b57\u3002", {"direction": "ttb"}, ["--direction=ttb"]),
    ],
)
def test_shape_equals_harfbuzzs_own_hb_shape(font_path, text, options, hb_args):
    # hb-shape with FreeType's font functions at the same size: a scale of size * 64 (26.6), our load flags
    # (no hinting, no bitmaps); its positions are then ours times 64.
    path = font_path or str(SOURCE / "fonts" / "DejaVuSans.ttf")
    font = glyphscan.Font(path)
    size = 32
    ours = glyphscan.shape(text, font=font, size=size, **options)
    out = subprocess.run(["hb-shape", "--font-funcs=ft", f"--font-size={size * 64}", "--ft-load-flags=10", "--no-glyph-names",
                          "-O", "json", *hb_args, path, text], capture_output=True, text=True, check=True).stdout
    theirs = json.loads(out)
    assert [(g["glyph_id"], g["cluster"]) for g in ours] == [(g["g"], g["cl"]) for g in theirs]
    assert [(g["x_advance"] * 64, g["y_advance"] * 64, g["x_offset"] * 64, g["y_offset"] * 64) for g in ours] == \
        [(g["ax"], g["ay"], g["dx"], g["dy"]) for g in theirs]


def test_metrics_are_freetypes_and_glyph_images_carry_their_advance():
    import freetype  # Debian's python3-freetype

    font = glyphscan.Font(INTER)
    face = freetype.Face(INTER)
    face.set_pixel_sizes(0, 40)
    for char in "gAé.":
        face.load_char(char, freetype.FT_LOAD_NO_HINTING | freetype.FT_LOAD_NO_BITMAP)
        m = font.metrics(char, 40)
        cbox = face.glyph.outline.get_cbox()
        assert m["advance"] == face.glyph.linearHoriAdvance / 65536
        assert m["bearing_x"] == cbox.xMin / 64 and m["bearing_y"] == cbox.yMax / 64
        assert m["width"] == (cbox.xMax - cbox.xMin) / 64 and m["height"] == (cbox.yMax - cbox.yMin) / 64
        image = font.render(char, 40)
        assert image.advance == m["advance"]
        assert image.bearings == (m["bearing_x"], m["bearing_y"])
        # The box on the image is the metrics' box moved to the pen.
        assert image.box == (image.origin[0] + m["box"][0], image.origin[1] + m["box"][1],
                             image.origin[0] + m["box"][2], image.origin[1] + m["box"][3])
    assert font.metrics(" ", 40)["box"] is None


def test_a_slice_of_a_glyph_image_keeps_the_pen_and_the_box_where_they_are_on_it():
    image = glyphscan.Font.default().render("g", 32)
    part = image[3:, 2:]
    assert part.origin == (image.origin[0] - 2, image.origin[1] - 3)
    assert part.box == (image.box[0] - 2, image.box[1] - 3, image.box[2] - 2, image.box[3] - 3)
    assert part.copy().origin == part.origin and (image * 1).origin == image.origin
    assert image.T.origin is None and image[::2].origin is None and image.reshape(-1).origin is None


def test_info_is_the_cli_reports_json():
    font = glyphscan.Font(INTER)
    assert font.info() == json.loads(cli("info", "--font", INTER, "--json", "-").stdout)
    assert font.info(chars=True)["characters"][0]["code"] == 0x20


def test_a_character_the_font_lacks_is_refused_and_errors_name_python_arguments():
    font = glyphscan.Font.default()
    with pytest.raises(glyphscan.Error, match=r"'漢' \(U\+6F22\) is not in"):
        font.render("漢", 12)
    with pytest.raises(glyphscan.Error, match=r"is not in"):
        font.outline("漢")
    assert font.render(0, 12).shape[0] > 0  # .notdef by its index
    with pytest.raises(TypeError, match="size: '12' is not a number"):
        font.render("g", "12")
    with pytest.raises(TypeError, match="engine: 5 is not a str"):
        font.render("g", 12, engine=5)
    with pytest.raises(TypeError, match="canvas: 'x' is not a pair of numbers"):
        font.render("g", 12, canvas="x")
    with pytest.raises(TypeError, match="sizes: '8' is not a list of numbers"):
        glyphscan.compare(font, sizes="8")
    with pytest.raises(TypeError, match="an argument of the wrong type"):  # never pybind11's listing
        glyphscan.lint(font, checks=[3])
    with pytest.raises(glyphscan.Error, match=r"^features: 'x@' is not a HarfBuzz feature"):
        glyphscan.shape("a", features="x@")
    with pytest.raises(glyphscan.Error, match=r"^direction: 'up'"):
        glyphscan.render_text("a", direction="up")


def test_render_text_has_renders_options_fallback_warnings_and_layout(tmp_path):
    out = tmp_path / "r.png"
    cli("render", "--size", "20", "--margin", "4 8", "--fg", "#204080", "--bg", "none", "Hello \u6f22\u5b57", "-o", str(out))
    page, layout = glyphscan.render_text("Hello \u6f22\u5b57", size=20, margin=[4, 8], fg="#204080", bg="none", layout=True)
    assert np.array_equal(page, np.asarray(Image.open(out).convert("RGBA")))  # the system's CJK font, as render finds it
    assert len(layout["glyphs"]) == 8 and {g["font"] for g in layout["glyphs"]} == {0, 1}
    assert layout["width"] == page.shape[1] and layout["line_widths"][0] > 0
    x0, y0, x1, y1 = layout["line_boxes"][0]
    assert (x0, x1 - x0) == (layout["line_x"][0], layout["line_widths"][0]) and x0 == 8 and y0 == 4
    assert all(y0 < g["y"] < y1 for g in layout["glyphs"])  # the pens on the baseline, inside the box
    with pytest.warns(UserWarning, match="1 character in no font"):
        glyphscan.render_text("a\U0010FFFD", fallback=False)
    with pytest.warns(UserWarning, match="in no font"):
        glyphscan.render_text("\u6f22", fallback=False)


def test_import_glyphscan_curves():
    import glyphscan.curves as curves

    assert curves.bezier(np.array([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]]), [0.5]).tolist() == [[1.0, 1.0]]
