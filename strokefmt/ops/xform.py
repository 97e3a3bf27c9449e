"""Geometric transforms of paintings: scale, rotate, translate, flip, crop, resize.

Positions are in canvas units with the origin at the top-left corner and y
pointing down; directions are degrees counter-clockwise as displayed
(spec/FORMAT.md, "Coordinates").  The position-like columns (``x``, ``y``
and the part centroids ``xa`` .. ``yc``) move together.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from strokefmt.format.errors import StrokeError
from strokefmt.format.parts import follow
from strokefmt.format.values import tidy_number
from strokefmt.ops.rows import compress

_XS = ("x", "xa", "xb", "xc")
_YS = ("y", "ya", "yb", "yc")


@dataclass
class Transform:
    """A transform, applied in the order of the attributes below.

    Attributes
    ----------
    stroke_scale : float
        Multiply every stroke's size (positions stay).
    direction : float
        Degrees added to every direction (each stroke turns in place).
    flip : str or None
        ``'h'`` mirrors left-right, ``'v'`` top-bottom, ``'hv'`` both.
    rotate : float
        Degrees to turn the whole painting about the canvas centre,
        counter-clockwise as displayed; directions turn with it.
    scale : (float, float)
        Scale positions and the canvas (``x`` and ``y`` factors); sizes by
        their geometric mean.
    translate : (float, float)
        Canvas units added to positions.
    crop : (x, y, w, h) or None
        Keep this rectangle as the new canvas; strokes whose extent misses
        it are dropped (unless ``keep_all``: a partition brush's stroke
        outside a region can still own pixels inside it).
    resize : (w, h) or None
        New canvas size; positions and sizes scale to fit it.
    """

    stroke_scale: float = 1.0
    direction: float = 0.0
    flip: str | None = None
    rotate: float = 0.0
    scale: tuple = (1.0, 1.0)
    translate: tuple = (0.0, 0.0)
    crop: tuple | None = None
    resize: tuple | None = None
    keep_all: bool = False

    def validate(self):
        values = [self.stroke_scale, self.direction, self.rotate, *self.scale, *self.translate,
                  *(self.crop or ()), *(self.resize or ())]
        if not all(math.isfinite(v) for v in values):
            raise StrokeError("usage", "transform values must be finite")
        if self.stroke_scale < 0:
            raise StrokeError("usage", f"stroke scale must be >= 0, not {self.stroke_scale}")
        if min(self.scale) <= 0:
            raise StrokeError("usage", f"scale factors must be > 0, not {self.scale}")
        if self.flip not in (None, "", "h", "v", "hv", "vh"):
            raise StrokeError("usage", f"flip {self.flip!r}: use h, v or hv")
        if self.crop is not None and (self.crop[2] <= 0 or self.crop[3] <= 0):
            raise StrokeError("usage", f"crop width and height must be > 0, not {self.crop[2:]}")
        if self.resize is not None and min(self.resize) <= 0:
            raise StrokeError("usage", f"resize width and height must be > 0, not {self.resize}")


def _scale_xy(s, names, fx, fy):
    for name in _XS:
        if name in names:
            s[name] = s[name] * fx
    for name in _YS:
        if name in names:
            s[name] = s[name] * fy


def transform(painting, t: Transform):
    """Apply ``t`` to ``painting`` and return the new painting."""
    from strokefmt.format.painting import Painting

    t.validate()
    header = painting.header.copy()
    names = set(header.names)
    s = painting.strokes.copy()
    xs = [n for n in _XS if n in names]
    ys = [n for n in _YS if n in names]
    direction_before, size_before = s["direction"].copy(), s["size"].copy()
    if t.stroke_scale != 1.0:
        s["size"] = s["size"] * t.stroke_scale
    if t.direction:
        s["direction"] = s["direction"] + t.direction
    follow(s, direction_before, size_before)  # each stroke's curvature parts turn and scale with it
    if t.flip:
        _flip(s, header, t.flip, xs, ys)
    if t.rotate:
        _rotate(s, header, names, t.rotate)
    if t.scale != (1.0, 1.0):
        fx, fy = t.scale
        _scale_xy(s, names, fx, fy)
        _scale_sizes(s, names, math.sqrt(fx * fy))
        header.width *= fx
        header.height *= fy
    if t.translate != (0.0, 0.0):
        for n in xs:
            s[n] = s[n] + t.translate[0]
        for n in ys:
            s[n] = s[n] + t.translate[1]
    if t.crop is not None:
        x0, y0, w, h = t.crop
        half = s["size"].astype(np.float64) / 2.0
        if not t.keep_all:
            keep = ((s["x"] + half >= x0) & (s["x"] - half <= x0 + w)
                    & (s["y"] + half >= y0) & (s["y"] - half <= y0 + h))
            s = compress(s, _whole_paths(s, keep))
        for n in xs:
            s[n] = s[n] - x0
        for n in ys:
            s[n] = s[n] - y0
        header.width, header.height = w, h
    if t.resize is not None:
        fx, fy = t.resize[0] / header.width, t.resize[1] / header.height
        _scale_xy(s, names, fx, fy)
        _scale_sizes(s, names, math.sqrt(fx * fy))
        header.width, header.height = t.resize
    header.width, header.height = tidy_number(float(header.width)), tidy_number(float(header.height))
    header.validate()
    return Painting(header, s)


def _whole_paths(s, keep: np.ndarray) -> np.ndarray:
    """``keep`` for whole path strokes (spec 1.7): a path any point of which is kept is kept whole."""
    from strokefmt.format.paths import VERTEX, runs
    if VERTEX not in s.dtype.names or not len(s):
        return keep
    starts, lengths = runs(s)
    return np.repeat(np.maximum.reduceat(keep.astype(np.int8), starts) > 0, lengths)


def _flip(s, header, flip: str, xs, ys) -> None:
    """Mirror left-right (``h``) and/or top-bottom (``v``); directions mirror with the strokes."""
    if "h" in flip:
        for n in xs:
            s[n] = header.width - s[n]
        s["direction"] = 180.0 - s["direction"]
    if "v" in flip:
        for n in ys:
            s[n] = header.height - s[n]
        s["direction"] = -s["direction"]


def _rotate(s, header, names, degrees: float) -> None:
    """Turn every position about the canvas centre, counter-clockwise as displayed (y points down)."""
    cx, cy = header.width / 2.0, header.height / 2.0
    th = math.radians(degrees)
    c, si = math.cos(th), math.sin(th)
    for nx, ny in zip(_XS, _YS):
        if nx in names and ny in names:
            dx = s[nx].astype(np.float64) - cx
            dy = s[ny].astype(np.float64) - cy
            s[nx] = cx + c * dx + si * dy
            s[ny] = cy - si * dx + c * dy
    s["direction"] = s["direction"] + degrees


def _scale_sizes(s, names, f):
    s["size"] = s["size"] * f
    for n in ("lambda1", "lambda2"):
        if n in names:
            s[n] = s[n] * f * f

