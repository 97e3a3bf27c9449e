"""The compiled stamp rasterizer: the numpy rasterizer's signed distances in C
(strokefmt/kernels/csrc/stamps.c), row band by row band on every core.

Each band paints every stroke that reaches it, in painter's order, so the
bands are independent and the result is the same as one pass; coverage is
``clip(0.5 - d, 0, 1)`` from the same signed distances as stamp_numpy.py, so
the two agree to float rounding.
"""

from __future__ import annotations

import numpy as np

from strokefmt.kernels import STAMP_COLUMNS, canvas_buffer, rows, threads
from strokefmt.kernels import _native as _kernels
from strokefmt.render.geometry import CURVE, POINTS, POINTS_PER_STROKE, pixel_boxes, points_offsets

CURVE_SEGMENTS = 16


def _curve_polylines(ps, is_curve) -> np.ndarray:
    """The curve brush's Bezier as a polyline in local coordinates, (n, CURVE_SEGMENTS + 1, 2), for
    stamp_numpy.curve_control(): x = L/2 (2t - 1), y = 2 t (1 - t) bend L/2."""
    pts = np.zeros((len(ps), CURVE_SEGMENTS + 1, 2))
    t = np.linspace(0, 1, CURVE_SEGMENTS + 1)[None, :]
    length = ps.length[is_curve][:, None]
    pts[is_curve, :, 0] = length / 2 * (2 * t - 1)
    pts[is_curve, :, 1] = 2 * t * (1 - t) * ps.bend[is_curve][:, None] * length / 2
    return pts


def medium_args(ps, medium) -> tuple:
    """The kernels' trailing medium arguments (height, marks, parameters) for the stamps of ``ps``; none
    without a medium."""
    if medium is None:
        return ()
    marks = np.ascontiguousarray(np.column_stack([ps.seed, ps.length, ps.width]), np.float64)
    return medium.height, marks, medium.params


def draw(canvas: np.ndarray, ps, medium=None) -> None:
    """Composite the stamps of ``ps`` (no textures, no shading) over ``canvas`` in order, in ``medium``'s
    paint when given (strokefmt.render.impasto.PaintLayer)."""
    n = len(ps)
    if n == 0:
        return
    h, w = canvas.shape[:2]
    x0, x1, y0, y1 = pixel_boxes(ps, h, w)
    a = np.maximum(ps.length / 2, 1e-6)
    colour = ps.colour.astype(np.float32)  # the kernel composites float32 colours, as the canvas holds them
    params = rows(STAMP_COLUMNS, cx=ps.cx, cy=ps.cy, ux=ps.ux, uy=ps.uy, a=a, b=np.maximum(ps.width / 2, 1e-6),
                  kind=ps.kind, sides=ps.param, x0=x0, x1=x1, y0=y0, y1=y1, r=colour[:, 0], g=colour[:, 1],
                  b_=colour[:, 2], alpha=colour[:, 3])
    is_points, is_curve = ps.kind == POINTS, ps.kind == CURVE
    dots = np.zeros((n, POINTS_PER_STROKE if is_points.any() else 0, 2))
    if is_points.any():
        dots[is_points] = points_offsets(ps.index[is_points], a[is_points])
    curve = _curve_polylines(ps, is_curve) if is_curve.any() else np.zeros((n, 0, 2))
    _kernels.stamps(canvas_buffer(canvas), h, w, params, n, dots, dots.shape[1], curve, curve.shape[1], threads(),
                    *medium_args(ps, medium))
