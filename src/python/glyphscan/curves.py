"""The lecture's curve toolkit on numpy arrays of points, shape (n, 2): bezier, de_casteljau, split,
hermite, catmull_rom, chaikin and intersect (see curves.pyi for their signatures)."""
from ._glyphscan import curves as _curves

bezier = _curves.bezier
de_casteljau = _curves.de_casteljau
split = _curves.split
hermite = _curves.hermite
catmull_rom = _curves.catmull_rom
chaikin = _curves.chaikin
intersect = _curves.intersect

__all__ = ["bezier", "de_casteljau", "split", "hermite", "catmull_rom", "chaikin", "intersect"]
