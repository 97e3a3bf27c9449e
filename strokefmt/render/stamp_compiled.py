"""The compiled stamp rasterizer: the numpy rasterizer's signed distances in a
numba kernel, row band by row band on every core.

Each band paints every stroke that reaches it, in painter's order, so the
bands are independent and the result is the same as one pass; coverage is
``clip(0.5 - d, 0, 1)`` from the same signed distances as stamp_numpy.py, so
the two agree to float rounding.
"""

from __future__ import annotations

import numba
import numpy as np

from strokefmt.render.geometry import (
    CIRCLE,
    CURVE,
    ELLIPSE,
    LINE,
    POINTS,
    POINTS_PER_STROKE,
    POLYGON,
    RECT,
    pixel_boxes,
    points_offsets,
)

CURVE_SEGMENTS = 16


@numba.njit(cache=True, fastmath=True, inline="always")
def _sdf(kind, along, across, dx, dy, a, b, sides, bend, dots, curve_pts, j):
    if kind == 0:  # circle
        return np.sqrt(along * along + across * across) - a
    if kind == 1:  # ellipse
        k = np.sqrt((along / a) ** 2 + (across / b) ** 2)
        if k <= 0.0:
            return -min(a, b)
        grad = np.sqrt((along / (a * a)) ** 2 + (across / (b * b)) ** 2)
        return (k - 1.0) * k / max(grad, 1e-12)
    if kind == 2 or kind == 3:  # rect, line
        qx = abs(along) - a
        qy = abs(across) - b
        ox = max(qx, 0.0)
        oy = max(qy, 0.0)
        return np.sqrt(ox * ox + oy * oy) + min(max(qx, qy), 0.0)
    if kind == 5:  # polygon
        n = max(3, sides)
        ang = np.arctan2(across, along)
        sector = 2.0 * np.pi / n
        local = (ang + np.pi / n) % sector - np.pi / n
        r = np.sqrt(along * along + across * across)
        return r * np.cos(local) - a * np.cos(np.pi / n)
    if kind == 4:  # points
        dot = max(a / 5.0, 0.6)
        best = 1e30
        for m in range(dots.shape[1]):
            ex = dx - dots[j, m, 0]
            ey = dy - dots[j, m, 1]
            d = np.sqrt(ex * ex + ey * ey) - dot
            if d < best:
                best = d
        return best
    # curve: distance to the polyline through the Bezier, minus half the width
    best = 1e30
    for m in range(curve_pts.shape[1] - 1):
        ax, ay = curve_pts[j, m, 0], curve_pts[j, m, 1]
        vx, vy = curve_pts[j, m + 1, 0] - ax, curve_pts[j, m + 1, 1] - ay
        h = ((along - ax) * vx + (across - ay) * vy) / max(vx * vx + vy * vy, 1e-12)
        h = min(max(h, 0.0), 1.0)
        ex = along - ax - h * vx
        ey = across - ay - h * vy
        d = np.sqrt(ex * ex + ey * ey)
        if d < best:
            best = d
    return best - b


@numba.njit(cache=True, fastmath=True, parallel=True)
def _kernel(canvas, cx, cy, ux, uy, a, b, kind, sides, bend, colour, x0, x1, y0, y1, dots, curve_pts):
    h = canvas.shape[0]
    nbands = (h + 15) // 16
    n = cx.shape[0]
    for band in numba.prange(nbands):
        by0 = band * 16
        by1 = min(h, by0 + 16)
        for j in range(n):
            if y1[j] <= by0 or y0[j] >= by1:
                continue
            cr, cg, cb, ca = colour[j, 0], colour[j, 1], colour[j, 2], colour[j, 3]
            for py in range(max(y0[j], by0), min(y1[j], by1)):
                dy = py + 0.5 - cy[j]
                for px in range(x0[j], x1[j]):
                    dx = px + 0.5 - cx[j]
                    along = dx * ux[j] + dy * uy[j]
                    across = dx * uy[j] - dy * ux[j]
                    d = _sdf(kind[j], along, across, dx, dy, a[j], b[j], sides[j], bend[j], dots, curve_pts, j)
                    cov = 0.5 - d
                    if cov <= 0.0:
                        continue
                    if cov > 1.0:
                        cov = 1.0
                    alpha = cov * ca
                    keep = 1.0 - alpha
                    canvas[py, px, 0] = cr * alpha + canvas[py, px, 0] * keep
                    canvas[py, px, 1] = cg * alpha + canvas[py, px, 1] * keep
                    canvas[py, px, 2] = cb * alpha + canvas[py, px, 2] * keep
                    canvas[py, px, 3] = alpha + canvas[py, px, 3] * keep


def draw(canvas: np.ndarray, ps) -> None:
    """Composite the stamps of ``ps`` (no textures, no shading) over ``canvas`` in order."""
    n = len(ps)
    if n == 0:
        return
    x0, x1, y0, y1 = pixel_boxes(ps, *canvas.shape[:2])
    a = np.maximum(ps.length / 2, 1e-6)
    b = np.maximum(ps.width / 2, 1e-6)
    kind = ps.kind.astype(np.int64)
    is_points = kind == POINTS
    dots = np.zeros((n, POINTS_PER_STROKE if is_points.any() else 1, 2))
    if is_points.any():
        dots[is_points] = points_offsets(ps.index[is_points], a[is_points])
    is_curve = kind == CURVE
    curve_pts = np.zeros((n, CURVE_SEGMENTS + 1 if is_curve.any() else 1, 2))
    if is_curve.any():
        # the Bezier of curve_control(): x = L/2 (2t - 1), y = 2 t (1 - t) bend L/2
        t = np.linspace(0, 1, CURVE_SEGMENTS + 1)[None, :]
        length = ps.length[is_curve][:, None]
        curve_pts[is_curve, :, 0] = length / 2 * (2 * t - 1)
        curve_pts[is_curve, :, 1] = 2 * t * (1 - t) * ps.bend[is_curve][:, None] * length / 2
    _kernel(canvas, ps.cx, ps.cy, ps.ux, ps.uy, a, b, kind, ps.param.astype(np.int64), ps.bend,
            ps.colour.astype(np.float32), x0, x1, y0, y1, dots, curve_pts)


assert (CIRCLE, ELLIPSE, RECT, LINE, POINTS, POLYGON, CURVE) == (0, 1, 2, 3, 4, 5, 6)  # the kernel's numbers
