"""glyphscan: exact-area glyph rendering, checked against FreeType, for Python.

    import glyphscan
    font = glyphscan.Font("/usr/share/fonts/truetype/inter-vf/Inter.var.ttf", variations={"wght": 700})
    img = font.render("g", size=48)            # numpy uint8 (H, W): 0 = no ink, 255 = covered
    img.origin, img.box                         # the pen on the image, the ink's box (pixels, y down)
    outline = font.outline("g")                 # what `glyphscan inspect --json -` gives
    report = glyphscan.compare(font, sizes=[8, 16, 32], truth=True)   # what `compare --json` writes
    issues = glyphscan.lint(font)               # the issues `lint --json` lists
    page = glyphscan.render_text("Hello, world", fonts=[font], size=32, width=600)  # uint8 (H, W, 4)
    glyphs = glyphscan.shape("office", font=font, size=32)   # HarfBuzz's glyph ids, clusters, advances, offsets
    font.metrics("g", size=32), font.info()                 # a glyph's advance and bearings; what `info --json` gives
    records = glyphscan.corpus.lint(glyphscan.corpus.fonts("/srv/fonts"), client=None)  # many fonts; a Dask client spreads them

Errors are glyphscan.Error (a ValueError) with glyphscan's messages, naming the Python arguments; a
wrong type is TypeError; a missing file is FileNotFoundError. The work runs without the GIL, so threads
over glyphs use every core.
"""
import json as _json
import numbers as _numbers
import os as _os
import warnings as _warnings
from typing import NamedTuple as _NamedTuple

from . import _glyphscan, corpus, curves
from ._glyphscan import Error

__all__ = ["Font", "GlyphImage", "DistanceField", "Error", "atlas", "compare", "lint", "render_text", "shape", "corpus", "curves"]


def _number(name, value):
    if isinstance(value, bool) or not isinstance(value, _numbers.Real):
        raise TypeError(f"{name}: {value!r} is not a number")
    return float(value)


def _text(name, value):
    if not isinstance(value, str):
        raise TypeError(f"{name}: {value!r} is not a str")
    return value


def _optional_text(name, value):
    return None if value is None else _text(name, value)


def _pair(name, value, kind):
    if value is None:
        return None
    try:
        a, b = value
        return (kind(_number(name, a)), kind(_number(name, b)))
    except (TypeError, ValueError):
        raise TypeError(f"{name}: {value!r} is not a pair of numbers") from None


def _python_errors(call, *args):
    """Runs a call into the core; its errors name the Python arguments, not the command line's options, and
    a type the core cannot take is a TypeError in words, not pybind11's signature listing."""
    try:
        return call(*args)
    except Error as e:
        message = str(e)
        if message.startswith("--"):
            option, sep, rest = message[2:].partition(":")
            message = option.replace("-", "_") + sep + rest
        raise Error(message) from None
    except TypeError as e:
        if "incompatible function arguments" not in str(e):
            raise
        name = getattr(call, "__name__", "the call").lstrip("_")
        raise TypeError(f"{name}: an argument of the wrong type (see help(glyphscan.{name.split('_')[0]}))") from None


def _features_text(features):
    """HarfBuzz's feature syntax from a str ("-liga,kern") or a dict ({"liga": False, "ss01": 1}), as uharfbuzz takes."""
    if isinstance(features, str):
        return features
    return ",".join(f"{tag}={int(value)}" for tag, value in (features or {}).items())


GlyphImage = _glyphscan.GlyphImage  # defined in C++ (no Python call per image); see its docstring


def _axes_text(variations):
    if variations is None or isinstance(variations, str):
        return variations
    return ",".join(f"{tag}={value}" for tag, value in variations.items())


class DistanceField(_NamedTuple):
    """A glyph's signed distance field (Font.sdf): distances in pixels (float32, positive inside), the same
    in FreeType's bytes (uint8, 128 at the edge), and the pen's position on both (x, y; pixels, y down)."""
    distances: object
    bytes: object
    origin: tuple


class Font:
    """A font face: Font(path or bytes, face_index=0, variations=None, named_instance=None, hinting="none").

    variations: {"wght": 700} or "wght=700,wdth=80"; named_instance: 1-based, applied before variations.
    hinting ("none", "light", "normal") is the default of render, render_many and outline."""

    def __init__(self, source, face_index=0, variations=None, named_instance=None, hinting="none"):
        if isinstance(source, (bytes, bytearray, memoryview)):
            self._font = _glyphscan.Font.from_bytes(bytes(source), face_index)
        else:
            path = _os.fspath(source)
            if not _os.path.exists(path):
                raise FileNotFoundError(2, "No such font file", path)
            self._font = _glyphscan.Font(path, face_index)
        self.hinting = hinting
        if variations is not None or named_instance is not None:
            self._font.set_instance(_axes_text(variations), named_instance)

    @classmethod
    def default(cls):
        """The bundled DejaVu Sans."""
        font = cls.__new__(cls)
        font._font = _glyphscan.Font.default()
        font.hinting = "none"
        return font

    def __repr__(self):
        return f"glyphscan.Font({self.name!r}, {self.family!r} {self.style!r}, {self.num_glyphs} glyphs, {self.instance})"

    name = property(lambda self: self._font.name, doc="the file it was opened from")
    family = property(lambda self: self._font.family)
    style = property(lambda self: self._font.style)
    format = property(lambda self: self._font.format, doc="TrueType, CFF, Type 1, ...")
    num_glyphs = property(lambda self: self._font.num_glyphs)
    face_index = property(lambda self: self._font.face_index)
    face_count = property(lambda self: self._font.face_count)
    units_per_em = property(lambda self: self._font.units_per_em)
    axes = property(lambda self: self._font.axes, doc="[{'tag', 'min', 'default', 'max'}] of a variable font")
    named_instances = property(lambda self: self._font.named_instances)
    instance = property(lambda self: self._font.instance, doc="'wght=700', 'instance 3 (Bold)' or 'default'")

    def set_instance(self, variations=None, named_instance=None):
        """Moves a variable font to another instance (axes as in the constructor)."""
        self._font.set_instance(_axes_text(variations), named_instance)

    def glyph_index(self, char):
        """The glyph the font maps a character (a one-character str, or a code point) to; 0 when none."""
        return self._font.glyph_index(ord(char) if isinstance(char, str) else char)

    def glyph_name(self, glyph):
        return self._font.glyph_name(glyph)

    def render(self, glyph, size, *, origin=None, canvas=None, engine="ours", flatten="exact", tolerance=0.1, fill=None,
               hinting=None, freetype_overlap="auto"):
        """The glyph (a character or a glyph index) at `size` px as a GlyphImage, as `glyphscan glyph` renders it.

        engine: "ours" (exact area), "freetype" (FT_Outline_Render on the same outline; freetype_overlap
        "auto" oversamples flagged glyphs 4x4 as FT_Render_Glyph does, "off" never, "force" always) or "truth".
        canvas=(width, height) with origin=(x, y), the pen in pixels (y down), instead of the glyph's box
        and a 2 px margin. flatten: "exact", "chords" or "freetype"; fill: None (the outline's rule),
        "nonzero" or "evenodd". A character the font does not have is an Error (give glyph index 0 for
        .notdef). The image's origin, box and advance place it: see GlyphImage."""
        return _python_errors(self._font._render, glyph, _number("size", size), _text("engine", engine), _text("flatten", flatten),
                              _number("tolerance", tolerance), _optional_text("fill", fill), _text("hinting", hinting or self.hinting),
                              _text("freetype_overlap", freetype_overlap), _pair("canvas", canvas, int), _pair("origin", origin, float))

    def render_many(self, glyphs, size, *, engine="ours", flatten="exact", tolerance=0.1, fill=None, hinting=None,
                    freetype_overlap="auto"):
        """render() for many glyphs in one call (the Python overhead paid once): a list of GlyphImage."""
        return _python_errors(self._font._render_many, glyphs, _number("size", size), _text("engine", engine), _text("flatten", flatten),
                              _number("tolerance", tolerance), _optional_text("fill", fill), _text("hinting", hinting or self.hinting),
                              _text("freetype_overlap", freetype_overlap))

    def sdf(self, glyph, size, *, spread=8, engine="ours", hinting=None):
        """The glyph's signed distance field at `size` px, as `glyphscan glyph --mode sdf` makes it: a
        DistanceField of `distances` (float32, pixels, positive inside, within +-spread), `bytes` (uint8,
        FreeType's FT_RENDER_MODE_SDF form: 128 at the edge) and `origin` (the pen on them, y down). The grid is
        FreeType's: the glyph's pixel box grown by the spread. engine: "ours" (exact, overlaps included) or
        "freetype" (FreeType's sdf renderer, a whole-pixel spread)."""
        distances, data, origin = _python_errors(self._font._sdf, glyph, _number("size", size), _number("spread", spread),
                                                 _text("engine", engine), _text("hinting", hinting or self.hinting))
        return DistanceField(distances, data, origin)

    def outline(self, glyph, size=64, *, hinting=None, tolerance=0.1):
        """The glyph's outline data as `glyphscan inspect --json -` gives it: contours with their points
        (font units, y up; on-curve, conic or cubic), implied points, segments, metrics and pixel data at `size`."""
        return _json.loads(_python_errors(self._font._outline_json, glyph, _number("size", size), hinting or self.hinting,
                                          _number("tolerance", tolerance)))

    def metrics(self, glyph, size, *, hinting=None):
        """The glyph's metrics at `size` px, as freetype-py's glyph.metrics gives them but in pixels: advance,
        bearing_x (pen to the left of the box), bearing_y (baseline to the top), width, height, and box
        (x0, y0, x1, y1) relative to the pen, y down (None for an empty glyph). The box is the outline's
        control box, as FreeType's metrics are."""
        return _python_errors(self._font._metrics, glyph, _number("size", size), hinting or self.hinting)

    def info(self, chars=False):
        """What `glyphscan info --json` reports of the font, as a dict (docs/info.md has the schema)."""
        return _json.loads(_python_errors(self._font._info_json, bool(chars)))


def _glyph_list(font, glyphs):
    if glyphs is None:
        return None
    if isinstance(glyphs, str):
        return list(dict.fromkeys(font.glyph_index(c) for c in glyphs))
    return font._font._glyphs(glyphs)


def compare(font, sizes=None, *, truth=False, phases=1, glyphs=None, flatten="exact", tolerance=0.1, fill=None, hinting=None,
            freetype_overlap="auto", jobs=0):
    """Our rasterization against FreeType's over the font (or `glyphs`: indices, characters or a str) at
    `sizes` (default 8, 12, 16, 24, 32, 48, 64, 128), as the dict `glyphscan compare --json` writes for one
    instance. truth=True also measures both engines against the exact coverage. jobs=0: every core."""
    if isinstance(sizes, (str, bytes)):
        raise TypeError(f"sizes: {sizes!r} is not a list of numbers")
    return _json.loads(_python_errors(font._font._compare_json, [_number("sizes", s) for s in (sizes or [])], int(phases), bool(truth),
                                      _glyph_list(font, glyphs), _text("flatten", flatten), _number("tolerance", tolerance),
                                      _optional_text("fill", fill), _text("hinting", hinting or font.hinting),
                                      _text("freetype_overlap", freetype_overlap), int(jobs) or (_os.cpu_count() or 1)))


def lint(font, glyphs=None, *, checks=None, kink_angle=10.0, kink_min=2.0, jobs=0, report=False):
    """Outline checks over the font (or `glyphs`): the list of issues `glyphscan lint --json` writes, each a
    dict {glyph, name, check, severity, contour, point, x, y, message}; report=True gives the whole report."""
    if isinstance(checks, str):
        checks = [checks]
    result = _json.loads(_python_errors(font._font._lint_json, _glyph_list(font, glyphs), checks, _number("kink_angle", kink_angle),
                                        _number("kink_min", kink_min), int(jobs) or (_os.cpu_count() or 1)))
    return result if report else result["issues"]


def render_text(text, fonts=None, *, size=32, width=None, height=None, align="start", line_height=1.0, fg="#000000", bg="#ffffff",
                features="", direction="", script="", language="", hinting="none", margin=16, canvas=None, tab_width=8,
                blend="srgb", darken=False, palette=0, fallback=True, layout=False, jobs=1):
    """Text shaped (HarfBuzz), laid out and rendered through glyphscan's filler, as `glyphscan render` does,
    with its options and defaults: a numpy uint8 array (H, W, 4), RGBA with straight alpha.

    fonts: a list of Font, each character from the first that has it (default: the bundled font); with
    fallback (the default), the system's fonts join for characters none has, as render's do, and what no
    font has is drawn as .notdef with a warning (warnings.warn). width wraps lines (pixels); height wraps
    the columns of vertical text (direction="ttb"). margin: 1 to 4 numbers (CSS order). features: HarfBuzz
    syntax or a dict. layout=True returns (image, layout): the layout a dict with each glyph's font (its
    index in the chain), glyph_id, pen x and y (pixels, y down) and cluster, and each line's width, start and
    box (x0, y0, x1, y1: its advance along the line, the first font's ascender to descender across it)."""
    if isinstance(margin, _numbers.Real):
        margin = [margin]
    options = {"size": _number("size", size), "width": None if width is None else _number("width", width),
               "height": None if height is None else _number("height", height), "align": _text("align", align),
               "line_height": _number("line_height", line_height), "fg": _text("fg", fg), "bg": _text("bg", bg),
               "features": _features_text(features), "direction": _text("direction", direction), "script": _text("script", script),
               "language": _text("language", language), "hinting": _text("hinting", hinting),
               "margin": [_number("margin", m) for m in margin], "canvas": canvas, "tab_width": _number("tab_width", tab_width),
               "blend": _text("blend", blend), "darken": bool(darken), "palette": int(palette), "fallback": bool(fallback),
               "jobs": int(jobs)}
    image, info = _python_errors(_glyphscan._render_text, _text("text", text), [f._font for f in (fonts or [])], options)
    if info["missing"]:
        _warnings.warn(f"{info['missing']} character{'s' if info['missing'] != 1 else ''} in no font, drawn as .notdef: "
                       f"{info['missing_characters']}", stacklevel=2)
    if info["controls"]:
        _warnings.warn(f"{info['controls']} control character{'s' if info['controls'] != 1 else ''} not drawn", stacklevel=2)
    return (image, info) if layout else image


def atlas(font=None, chars=None, *, glyphs=(), size=32, mode="gray", spread=8, padding=1, pot=False, max_width=4096, hinting="none"):
    """The glyphs of `chars` (default printable ASCII) and `glyphs` (indices) at `size` px packed into one
    atlas, as `glyphscan atlas` makes it: (image, layout), the image a numpy uint8 array (H, W) of coverage
    (mode="gray") or distance fields in FreeType's bytes (mode="sdf", with spread), the layout the dict of
    `glyphscan atlas --json` (each glyph's rectangle x, y, w, h, its left, top and advance, the line
    metrics, the kerning pairs); its "image" is empty."""
    font = font or Font.default()
    chars = "".join(chr(c) for c in range(0x20, 0x7F)) if chars is None else chars
    image, layout = _python_errors(font._font._atlas, _text("chars", chars), [int(g) for g in glyphs], _number("size", size),
                                   _text("mode", mode), _number("spread", spread), int(padding), bool(pot), int(max_width),
                                   _text("hinting", hinting))
    return image, _json.loads(layout)


def shape(text, font=None, *, size=32, features="", direction="", script="", language="", hinting="none"):
    """HarfBuzz's shaping of `text` in one font at `size` px, as uharfbuzz and hb-shape give it: a list of
    {glyph_id, cluster, x_advance, y_advance, x_offset, y_offset}, positions in pixels (y up), cluster the
    index in `text` of the glyph's first character. No fallback, bidi or line breaking (render_text does
    those); direction ("ltr", "rtl", "ttb"), script (ISO 15924) and language (BCP 47) are guessed from the
    text when not given. features: HarfBuzz syntax ("-liga,kern") or a dict ({"liga": False})."""
    font = font or Font.default()
    return _python_errors(font._font._shape, _text("text", text), _number("size", size), _features_text(features),
                          _text("direction", direction), _text("script", script), _text("language", language), _text("hinting", hinting))
