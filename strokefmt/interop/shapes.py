"""Other programs' shapes as strokes: each maker gives the records of one stroke (a dict a record), in canvas
units, from the shape's centre and its two half axes as canvas vectors (so any affine transform of the shape's
own frame comes through as it is), or from its points.

The mappings (docs/INTEROP.md): rectangles and ellipses, rotated or not, keep their centre, long axis
(``size``, ``direction``) and short axis (``thinness``, spec 1.3); circles their diameter; triangles and
polygons are ``fill`` path strokes through their corners; lines, polylines and quadratic Beziers are path
strokes (spec 1.7) of their stroke width, a Bezier through five of its points.
"""

from __future__ import annotations

import math

#: Points a quadratic Bezier is given by in its path stroke (the Catmull-Rom spline through them stays within
#: a few thousandths of its length of the Bezier).
BEZIER_POINTS = 5
#: Most shapes one imported file may give (primitive and Geometrize write thousands; this bounds a hostile file).
MAX_SHAPES = 1_000_000


def _direction(vx: float, vy: float) -> float:
    """Degrees, counter-clockwise as displayed (y down), of the canvas vector (vx, vy) (spec 1.1)."""
    return math.degrees(math.atan2(-vy, vx))


def oriented(brush: str, centre, half_a, half_b, colour) -> list:
    """A rect or ellipse (``brush``) with half axes ``half_a`` and ``half_b`` (canvas vectors) about ``centre``:
    one record, its long axis as size and direction, the short one as thinness; a circle when round."""
    la, lb = math.hypot(*half_a), math.hypot(*half_b)
    if lb > la:
        half_a, half_b, la, lb = half_b, half_a, lb, la
    q = lb / la if la > 0 else 1.0
    record = dict(x=centre[0], y=centre[1], size=2 * la, direction=_direction(*half_a), shape=brush,
                  thinness=(1 - q * q) / (1 + q * q), **colour)
    if brush == "ellipse" and q > 0.9999:
        record.update(shape="circle", thinness=0.0)
    return [record]


def circle(centre, radius: float, colour) -> list:
    return [dict(x=centre[0], y=centre[1], size=2 * radius, direction=0.0, shape="circle", thinness=0.0, **colour)]


def polygon(points, colour) -> list:
    """A filled polygon through ``points``: a ``fill`` path stroke, one record a corner."""
    return _path(points, [0.0] * len(points), "fill", colour)


def polyline(points, width: float, colour) -> list:
    """A stroked line through ``points`` (two for a line), ``width`` wide: a path stroke of round brush."""
    return _path(points, [width] * len(points), "circle", colour)


def quadratic(p0, p1, p2, width: float, colour) -> list:
    """A stroked quadratic Bezier p0 -> p2 pulled towards p1: the path stroke through BEZIER_POINTS of it."""
    pts = []
    for k in range(BEZIER_POINTS):
        t = k / (BEZIER_POINTS - 1)
        pts.append(tuple((1 - t) ** 2 * a + 2 * t * (1 - t) * b + t * t * c for a, b, c in zip(p0, p1, p2)))
    return polyline(pts, width, colour)


def _path(points, widths, brush: str, colour) -> list:
    records = []
    for k, ((x, y), width) in enumerate(zip(points, widths)):
        nx, ny = points[min(k + 1, len(points) - 1)]
        px, py = points[max(k - 1, 0)] if k + 1 >= len(points) else (x, y)
        records.append(dict(x=x, y=y, size=width, direction=_direction(nx - px, ny - py), shape=brush,
                            thinness=0.0, vertex=k, **colour))
    return records


def to_painting(records: list, width: float, height: float, background=(1.0, 1.0, 1.0, 1.0)):
    """A painting of ``records`` (the makers' dicts, in painter's order) on a ``width`` x ``height`` px canvas;
    the ``vertex`` column only when a path is among them.  Every program read here mixes colours on their sRGB
    values, so the painting says so (meta ``blend``, spec 1.6) and renders as its maker showed it."""
    import numpy as np

    from strokefmt.format.painting import Painting
    from strokefmt.format.schema import Header, default_columns

    extra = ["thinness"] + (["vertex"] if any(r.get("vertex", 0) for r in records) else [])
    header = Header(columns=default_columns(extra), width=float(width), height=float(height))
    header.background = tuple(float(v) for v in background)
    strokes = np.zeros(len(records), header.dtype)
    for name in ("x", "y", "r", "g", "b", "a", "size", "direction", *extra):
        strokes[name] = [r.get(name, 0) for r in records]
    strokes["shape"] = [header.brush_index(r["shape"], add=True) for r in records]
    header.meta["blend"] = "srgb"
    return Painting(header, strokes)


def split_background(records: list, width: float, height: float):
    """The first record when it is an opaque rect over the whole canvas (primitive's and Geometrize's first
    shape is the background they start from), as a background colour, and the other records."""
    first = records[0] if records else None
    if (first and first["shape"] == "rect" and first["a"] == 1 and abs(first["x"] - width / 2) < 1
            and abs(first["y"] - height / 2) < 1 and first["size"] >= max(width, height) - 1):
        return (first["r"], first["g"], first["b"], 1.0), records[1:]
    return (1.0, 1.0, 1.0, 1.0), records
