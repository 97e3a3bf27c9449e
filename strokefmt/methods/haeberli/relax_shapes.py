"""strokes-relax's shapes (primitive's and Geometrize's) and the strokes that draw them (importing this
module loads no numpy: strokes-relax --help reads its names).

The compiled search (strokefmt/kernels/csrc/relax_*.c) holds a painting as rows of
:data:`ROW` doubles: the shape's kind, eight geometry parameters in working pixels,
alpha, and an sRGB colour.  Each becomes the stroke strokes-render draws as the
same shape at any resolution, through the makers of strokefmt.interop.shapes
(the mapping the importer uses for primitive's and Geometrize's files):

======================  ==========================================  ==========================
shape                   parameters                                  stroke
======================  ==========================================  ==========================
``triangle``            x1 y1 x2 y2 x3 y3                           ``fill`` path, 3 corners
``rectangle``           x1 y1 x2 y2 (opposite corners)              ``rect``
``rotated-rectangle``   cx cy half-length half-width angle          ``rect``
``ellipse``             cx cy rx ry                                 ``ellipse``
``rotated-ellipse``     cx cy rx ry angle                           ``ellipse``
``circle``              cx cy r                                     ``circle``
``line``                x1 y1 x2 y2 width                           round path of 2 points
``bezier``              x1 y1 cx cy x2 y2 width (quadratic)         round path of 5 points
``polygon``             x1 y1 .. x4 y4 (even-odd)                   ``fill`` path, 4 corners
======================  ==========================================  ==========================
"""

from __future__ import annotations

import math

from strokefmt.format.errors import StrokeError
from strokefmt.interop import shapes as makers

#: The shapes, in the order of the kernels' kinds (relax.h, SH_*).
SHAPES = ("triangle", "rectangle", "rotated-rectangle", "ellipse", "rotated-ellipse", "circle", "line", "bezier",
          "polygon")
#: Doubles in a row: kind, 8 geometry parameters, alpha, r, g, b.
ROW = 13
#: The points of a Bezier's path stroke (interop.shapes.BEZIER_POINTS).
BEZIER_POINTS_OF_PATH = makers.BEZIER_POINTS
#: What ``--shape all`` means: every shape (primitive's "combo" is triangles, rectangles, ellipses, circles,
#: rotated rectangles, Beziers, rotated ellipses and polygons; Geometrize adds lines).
ALL = SHAPES


def kinds(names):
    """The kernels' kind numbers (an int32 array) of shape ``names`` (``all`` for every shape), refusing
    unknown ones.

    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990, Figure 10; M. Fogleman,
    primitive; Geometrize (github.com/Tw1ddle/geometrize-lib), shapemutator.cpp.
    """
    import numpy as np

    chosen = []
    for name in names:
        if name == "all":
            chosen.extend(ALL)
        elif name in SHAPES:
            chosen.append(name)
        else:
            raise StrokeError("usage", f"unknown shape {name!r}: use {', '.join(SHAPES)} or all", option="shape")
    return np.array(sorted({SHAPES.index(n) for n in chosen}), np.int32)


def _axes(degrees: float):
    t = math.radians(degrees)
    return (math.cos(t), -math.sin(t)), (math.sin(t), math.cos(t))


def records_of(row, k: float) -> list:
    """The stroke records (interop.shapes dicts, canvas units) of one row; ``k`` canvas units a working pixel.

    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990, Figure 10; M. Fogleman,
    primitive; Geometrize (github.com/Tw1ddle/geometrize-lib), shapemutator.cpp.
    """
    kind, p, alpha = SHAPES[int(row[0])], [float(v) * k for v in row[1:9]], float(row[9])
    colour = dict(r=float(row[10]), g=float(row[11]), b=float(row[12]), a=alpha)
    corners = [(p[i], p[i + 1]) for i in range(0, 8, 2)]
    if kind in ("triangle", "polygon"):
        return makers.polygon(corners[:3 if kind == "triangle" else 4], colour)
    if kind == "rectangle":
        centre = ((p[0] + p[2]) / 2, (p[1] + p[3]) / 2)
        return makers.oriented("rect", centre, (abs(p[2] - p[0]) / 2, 0.0), (0.0, abs(p[3] - p[1]) / 2), colour)
    if kind in ("rotated-rectangle", "ellipse", "rotated-ellipse"):
        a, b = _axes(row[5] if kind != "ellipse" else 0.0)
        brush = "rect" if kind == "rotated-rectangle" else "ellipse"
        return makers.oriented(brush, (p[0], p[1]), (a[0] * p[2], a[1] * p[2]), (b[0] * p[3], b[1] * p[3]), colour)
    if kind == "circle":
        return makers.circle((p[0], p[1]), p[2], colour)
    if kind == "line":
        return makers.polyline(corners[:2], p[4], colour)
    return makers.quadratic(corners[0], corners[1], corners[2], p[6], colour)


def painting_of(rows, width: float, height: float, k: float, background):
    """The painting of ``rows`` on a ``width`` x ``height`` canvas over ``background`` (sRGB), made to be
    blended on sRGB values as it was fitted (meta ``blend``, spec 1.6).

    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990, Figure 10; M. Fogleman,
    primitive; Geometrize (github.com/Tw1ddle/geometrize-lib), shapemutator.cpp.
    """
    records = [r for row in rows for r in records_of(row, k)]
    return makers.to_painting(records, width, height, background=(*map(float, background), 1.0))


def rows_of(painting, k: float):
    """The rows of a painting made of these shapes' strokes (as :func:`records_of` makes them), in working
    pixels (``k`` canvas units a pixel); None when a stroke is of another kind or a column would be lost, so
    the painting is relaxed by the renderer instead (strokefmt.methods.haeberli.relax_given).

    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990, Figure 10; M. Fogleman,
    primitive; Geometrize (github.com/Tw1ddle/geometrize-lib), shapemutator.cpp.
    """
    import numpy as np

    from strokefmt.format.paths import runs
    from strokefmt.format.values import stroke_width

    h, s = painting.header, painting.strokes
    known = {"x", "y", "r", "g", "b", "a", "size", "direction", "shape", "thinness", "vertex"}
    if h.colorspace != "srgb" or not set(h.names) <= known or len(s) == 0:
        return None
    names = h.brush_names
    thin = s["thinness"].astype(np.float64) if "thinness" in h.names else np.zeros(len(s))
    starts, lengths = runs(s) if "vertex" in h.names else (np.arange(len(s)), np.ones(len(s), np.int64))
    rows = np.zeros((len(starts), ROW))
    for i, (at, n) in enumerate(zip(starts, lengths)):
        row = _row_of(s[at:at + n], names[int(s["shape"][at])], float(thin[at]), stroke_width)
        if row is None:
            return None
        rows[i] = row
    rows[:, 1:9] /= k
    for kind in ("rotated-rectangle", "rotated-ellipse"):  # angles are not lengths
        rows[rows[:, 0] == SHAPES.index(kind), 5] *= k
    return rows


def _row_of(records, brush: str, thinness: float, stroke_width):
    """One stroke's row (geometry in canvas units), or None when it is none of the shapes."""
    import numpy as np

    r0 = records[0]
    row = np.zeros(ROW)
    row[9:13] = r0["a"], r0["r"], r0["g"], r0["b"]
    xy = np.column_stack([records["x"], records["y"]]).astype(np.float64)
    n = len(records)
    if brush == "fill" and n in (3, 4):
        row[0] = SHAPES.index("triangle" if n == 3 else "polygon")
        row[1:1 + 2 * n] = xy.ravel()
    elif brush in ("rect", "ellipse") and n == 1:
        row[0] = SHAPES.index("rotated-rectangle" if brush == "rect" else "rotated-ellipse")
        row[1:6] = xy[0, 0], xy[0, 1], r0["size"] / 2, stroke_width(r0["size"], thinness) / 2, r0["direction"]
    elif brush == "circle" and n == 1:
        row[0] = SHAPES.index("circle")
        row[1:4] = xy[0, 0], xy[0, 1], r0["size"] / 2
    elif brush == "circle" and n == 2:
        row[0] = SHAPES.index("line")
        row[1:6] = *xy.ravel(), r0["size"]
    elif brush == "circle" and n == BEZIER_POINTS_OF_PATH:
        row[0] = SHAPES.index("bezier")
        control = 2 * xy[n // 2] - (xy[0] + xy[-1]) / 2  # B(1/2) = (p0 + 2c + p2) / 4
        row[1:8] = *xy[0], *control, *xy[-1], r0["size"]
    else:
        return None
    return row
