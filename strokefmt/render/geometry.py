"""Strokes in pixel space: where each one is, how big, which way, which brush.

Conventions (spec/FORMAT.md, 1.1): ``size`` is the length along the
direction; a stroke's width is ``size * sqrt((1 - F) / (1 + F))`` with
``F`` the ``thinness`` column (Kasao Equation 1 gives F from the variances
l1, l2 of a segment, whose axis ratio is sqrt(l2 / l1)); without that
column the elongated brushes take ``F = DEFAULT_THINNESS`` (a 1:3 stroke).
Direction theta runs along the pixel vector (cos theta, -sin theta).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from strokefmt.format.errors import StrokeError
from strokefmt.format.schema import Brush
from strokefmt.format.values import DEFAULT_THINNESS, DRAWN_THINNESS, stroke_width
from strokefmt.render.textures import INKS, SAMPLES, TURNS

CIRCLE, ELLIPSE, RECT, LINE, POINTS, POLYGON, CURVE, CONE, LEGACY, CURVED, TEXTURE, PATH, FILL = range(13)
KINDS = {"circle": CIRCLE, "ellipse": ELLIPSE, "rect": RECT, "line": LINE, "points": POINTS,
         "polygon": POLYGON, "curve": CURVE, "cone": CONE, "legacy": LEGACY, "curved": CURVED, "fill": FILL}
PARTITION_KINDS = (CONE, LEGACY, CURVED)
#: Width of the ``line`` brush, as a fraction of its length (at least one pixel).
LINE_WIDTH = 1 / 12
POINTS_PER_STROKE = 9


def brush_kinds(header, override: str | None = None):
    """Per brush-table entry: (kind, parameter, texture path, (texture ink, turn, sample)); parameter is sides or
    texture name (strokefmt.render.textures reads a texture's ``path``, ``ink``, ``turn`` and ``sample``).

    Raises
    ------
    StrokeError
        'shape' for a brush name the renderer does not know.
    """
    names = [override] * len(header.brushes) if override else header.brush_names
    params = [{} if override else b.params for b in header.brushes]
    out = []
    for name, p in zip(names, params):
        if name.startswith("texture:"):
            path, ink, turn, sample = p.get("path"), p.get("ink"), p.get("turn", 0), p.get("sample", SAMPLES[0])
            if path is not None and not isinstance(path, str):
                raise StrokeError("value", f"brush {name!r}: path {path!r} is not a string")
            if ink is not None and ink not in INKS:
                raise StrokeError("value", f"brush {name!r}: ink {ink!r} is not one of {', '.join(INKS)}")
            if isinstance(turn, bool) or turn not in TURNS:
                raise StrokeError("value", f"brush {name!r}: turn {turn!r} is not one of "
                                           f"{', '.join(map(str, TURNS))} (degrees clockwise)")
            if sample not in SAMPLES:
                raise StrokeError("value", f"brush {name!r}: sample {sample!r} is not one of {', '.join(SAMPLES)}")
            out.append((TEXTURE, name[len("texture:"):], path, (ink, int(turn), sample)))
        elif name in KINDS:
            out.append((KINDS[name], Brush(name, p).sides(), None, None))
        else:
            raise StrokeError("shape", f"unknown brush {name!r}: strokes-render draws "
                                       f"{', '.join(KINDS)} and texture:NAME")
    return out


@dataclass
class PixelStrokes:
    """Stroke parameters in output pixels (arrays of one value per stroke)."""

    cx: np.ndarray
    cy: np.ndarray
    length: np.ndarray
    width: np.ndarray
    ux: np.ndarray
    uy: np.ndarray
    colour: np.ndarray   # (n, 4) straight alpha, blending space
    kind: np.ndarray
    param: np.ndarray    # polygon sides, texture index
    thinness: np.ndarray
    bend: np.ndarray
    parts: np.ndarray | None   # (n, 6) centroids of parts A, B, C in pixels, or None
    index: np.ndarray    # stroke index in the painting (seeds the points brush)
    shade: np.ndarray    # shading mode (render/shading.py)
    reach: np.ndarray | None = None   # a path stroke's reach from its first point (render/path_strokes.py)
    paths: object = None              # the path strokes' polylines (render.paths.PathGeometry)
    texture: np.ndarray | None = None  # a path stroke's texture brush (brush-table index), -1 none
    seed: np.ndarray | None = None     # each stroke's grain in a paint medium (render/medium.py)

    def __len__(self):
        return len(self.cx)

    def select(self, mask):
        sel = {k: (v[mask] if isinstance(v, np.ndarray) else v) for k, v in self.__dict__.items()}
        return PixelStrokes(**sel)


def to_pixels(strokes, sx: float, sy: float, colour, kinds) -> PixelStrokes:
    """Map canvas strokes to pixel strokes: ``sx``, ``sy`` pixels per canvas unit."""
    s = np.sqrt(sx * sy)
    names = set(strokes.dtype.names)
    theta = np.radians(strokes["direction"].astype(np.float64))
    kind_table = np.array([k[0] for k in kinds], np.int32)
    # polygons carry their number of sides, textures their brush-table index
    param_table = np.array([k[1] if k[0] != TEXTURE else i for i, k in enumerate(kinds)], np.int32)
    kind = kind_table[strokes["shape"]]
    param = param_table[strokes["shape"]]
    thin = (strokes["thinness"].astype(np.float64) if "thinness" in names
            else np.full(len(strokes), DEFAULT_THINNESS))
    thin = np.clip(thin, 0.0, DRAWN_THINNESS)
    length = strokes["size"].astype(np.float64) * s
    width = stroke_width(length, thin)
    width = np.where(kind == CIRCLE, length, width)
    width = np.where(kind == LINE, np.maximum(length * LINE_WIDTH, 1.0), width)
    parts = None
    if {"xa", "ya", "xb", "yb", "xc", "yc"} <= names:
        parts = np.stack([strokes["xa"] * sx, strokes["ya"] * sy, strokes["xb"] * sx, strokes["yb"] * sy,
                          strokes["xc"] * sx, strokes["yc"] * sy], axis=1).astype(np.float64)
    return PixelStrokes(
        cx=strokes["x"].astype(np.float64) * sx,
        cy=strokes["y"].astype(np.float64) * sy,
        length=length, width=width, ux=np.cos(theta), uy=-np.sin(theta), colour=colour,
        kind=kind, param=param, thinness=thin,
        bend=strokes["bend"].astype(np.float64) if "bend" in names else np.ones(len(strokes)),
        parts=parts, index=np.arange(len(strokes)),
        shade=(strokes["shade"].astype(np.int64) if "shade" in names else np.zeros(len(strokes), np.int64)),
    )


def extent(ps: PixelStrokes) -> np.ndarray:
    """Radius around the centre that holds each stamp's footprint (pixels)."""
    r = 0.5 * np.hypot(ps.length, ps.width)
    r = np.where(ps.kind == CURVE, 0.5 * ps.length + 0.5 * ps.width + 0.25 * ps.length * np.abs(ps.bend), r)
    if ps.reach is not None:
        r = np.where((ps.kind == PATH) | (ps.kind == FILL), ps.reach, r)
    return r + 1.0


def pixel_boxes(ps: PixelStrokes, h: int, w: int):
    """Each stamp's pixel box x0, x1, y0, y1 (int64, clipped to a ``w`` x ``h`` canvas)."""
    r = extent(ps)
    x0 = np.clip(np.floor(ps.cx - r), 0, w).astype(np.int64)
    x1 = np.clip(np.ceil(ps.cx + r), 0, w).astype(np.int64)
    y0 = np.clip(np.floor(ps.cy - r), 0, h).astype(np.int64)
    y1 = np.clip(np.ceil(ps.cy + r), 0, h).astype(np.int64)
    return x0, x1, y0, y1


def points_offsets(index: np.ndarray, radius: np.ndarray):
    """Offsets (n, k, 2) of the dots of the ``points`` brush: a fixed scatter
    in the stroke's disc, the same for a stroke at every resolution."""
    k = POINTS_PER_STROKE
    golden = np.pi * (3 - np.sqrt(5))
    i = np.arange(k)
    rho = np.sqrt((i + 0.5) / k)
    phase = (index.astype(np.float64) * 2.399963)[:, None]
    ang = i * golden + phase
    off = np.stack([np.cos(ang) * rho, np.sin(ang) * rho], axis=-1) * radius[:, None, None] * 0.85
    return off
