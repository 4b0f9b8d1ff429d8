from os import PathLike
from typing import Any, Iterable, Literal, NamedTuple, Sequence, TypedDict, overload

import numpy as np
import numpy.typing as npt

from . import corpus as corpus
from . import curves as curves

Engine = Literal["ours", "freetype", "truth"]
FlattenMode = Literal["exact", "chords", "freetype"]
FillRule = Literal["nonzero", "evenodd"]
HintingMode = Literal["none", "light", "normal"]
OverlapMode = Literal["auto", "off", "force"]
Glyph = str | int

class Error(ValueError): ...

class GlyphImage(np.ndarray[Any, np.dtype[np.uint8]]):
    @property
    def origin(self) -> tuple[float, float] | None: ...  # None only in a plain array viewed as a GlyphImage
    @property
    def box(self) -> tuple[float, float, float, float] | None: ...
    @property
    def advance(self) -> float | None: ...  # the pen's horizontal advance, pixels
    @property
    def bearings(self) -> tuple[float, float] | None: ...  # (box left - pen x, baseline - box top), pixels

class DistanceField(NamedTuple):
    distances: np.ndarray[Any, np.dtype[np.float32]]
    bytes: np.ndarray[Any, np.dtype[np.uint8]]
    origin: tuple[float, float]

class Font:
    hinting: HintingMode
    def __init__(self, source: str | PathLike[str] | bytes, face_index: int = 0,
                 variations: dict[str, float] | str | None = None, named_instance: int | None = None,
                 hinting: HintingMode = "none") -> None: ...
    @classmethod
    def default(cls) -> Font: ...
    @property
    def name(self) -> str: ...
    @property
    def family(self) -> str: ...
    @property
    def style(self) -> str: ...
    @property
    def format(self) -> str: ...
    @property
    def num_glyphs(self) -> int: ...
    @property
    def face_index(self) -> int: ...
    @property
    def face_count(self) -> int: ...
    @property
    def units_per_em(self) -> int: ...
    @property
    def axes(self) -> list[dict[str, Any]]: ...
    @property
    def named_instances(self) -> list[str]: ...
    @property
    def instance(self) -> str: ...
    def set_instance(self, variations: dict[str, float] | str | None = None, named_instance: int | None = None) -> None: ...
    def glyph_index(self, char: str | int) -> int: ...
    def glyph_name(self, glyph: int) -> str: ...
    def render(self, glyph: Glyph, size: float, *, origin: tuple[float, float] | None = None,
               canvas: tuple[int, int] | None = None, engine: Engine = "ours", flatten: FlattenMode = "exact",
               tolerance: float = 0.1, fill: FillRule | None = None, hinting: HintingMode | None = None,
               freetype_overlap: OverlapMode = "auto") -> GlyphImage: ...
    def render_many(self, glyphs: Iterable[Glyph], size: float, *, engine: Engine = "ours", flatten: FlattenMode = "exact",
                    tolerance: float = 0.1, fill: FillRule | None = None, hinting: HintingMode | None = None,
                    freetype_overlap: OverlapMode = "auto") -> list[GlyphImage]: ...
    def sdf(self, glyph: Glyph, size: float, *, spread: float = 8, engine: Literal["ours", "freetype"] = "ours",
            hinting: HintingMode | None = None) -> DistanceField: ...
    def outline(self, glyph: Glyph, size: float = 64, *, hinting: HintingMode | None = None,
                tolerance: float = 0.1) -> dict[str, Any]: ...
    def metrics(self, glyph: Glyph, size: float, *, hinting: HintingMode | None = None) -> GlyphMetrics: ...
    def info(self, chars: bool = False) -> dict[str, Any]: ...

class GlyphMetrics(TypedDict):
    advance: float
    bearing_x: float
    bearing_y: float
    width: float
    height: float
    box: tuple[float, float, float, float] | None

class GlyphPosition(TypedDict):
    glyph_id: int
    cluster: int
    x_advance: float
    y_advance: float
    x_offset: float
    y_offset: float

Features = str | dict[str, int | bool]

def compare(font: Font, sizes: Sequence[float] | None = None, *, truth: bool = False, phases: int = 1,
            glyphs: str | Iterable[Glyph] | None = None, flatten: FlattenMode = "exact", tolerance: float = 0.1,
            fill: FillRule | None = None, hinting: HintingMode | None = None, freetype_overlap: OverlapMode = "auto",
            jobs: int = 0) -> dict[str, Any]: ...
def lint(font: Font, glyphs: str | Iterable[Glyph] | None = None, *, checks: Sequence[str] | None = None,
         kink_angle: float = 10.0, kink_min: float = 2.0, jobs: int = 0, report: bool = False) -> Any: ...
@overload
def render_text(text: str, fonts: Sequence[Font] | None = None, *, size: float = 32, width: float | None = None,
                height: float | None = None, align: Literal["start", "end", "left", "center", "right"] = "start",
                line_height: float = 1.0, fg: str = "#000000", bg: str = "#ffffff", features: Features = "",
                direction: Literal["", "ltr", "rtl", "ttb"] = "", script: str = "", language: str = "",
                hinting: HintingMode = "none", margin: float | Sequence[float] = 16, canvas: tuple[int, int] | None = None,
                tab_width: float = 8, blend: Literal["srgb", "linear"] = "srgb", darken: bool = False, palette: int = 0,
                fallback: bool = True, layout: Literal[False] = False, jobs: int = 1) -> npt.NDArray[np.uint8]: ...
@overload
def render_text(text: str, fonts: Sequence[Font] | None = None, *, size: float = 32, width: float | None = None,
                height: float | None = None, align: Literal["start", "end", "left", "center", "right"] = "start",
                line_height: float = 1.0, fg: str = "#000000", bg: str = "#ffffff", features: Features = "",
                direction: Literal["", "ltr", "rtl", "ttb"] = "", script: str = "", language: str = "",
                hinting: HintingMode = "none", margin: float | Sequence[float] = 16, canvas: tuple[int, int] | None = None,
                tab_width: float = 8, blend: Literal["srgb", "linear"] = "srgb", darken: bool = False, palette: int = 0,
                fallback: bool = True, layout: Literal[True], jobs: int = 1) -> tuple[npt.NDArray[np.uint8], dict[str, Any]]: ...
def atlas(font: Font | None = None, chars: str | None = None, *, glyphs: Iterable[int] = (), size: float = 32,
          mode: Literal["gray", "sdf"] = "gray", spread: float = 8, padding: int = 1, pot: bool = False, max_width: int = 4096,
          hinting: HintingMode = "none") -> tuple[np.ndarray[Any, np.dtype[np.uint8]], dict[str, Any]]: ...
def shape(text: str, font: Font | None = None, *, size: float = 32, features: Features = "",
          direction: Literal["", "ltr", "rtl", "ttb"] = "", script: str = "", language: str = "",
          hinting: HintingMode = "none") -> list[GlyphPosition]: ...
