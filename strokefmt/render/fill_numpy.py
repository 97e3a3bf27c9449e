"""The compiled kernel's filled polygons (the ``fill`` brush, spec 1.7; csrc/paths.c, polygon_band) in numpy:
the numpy backend's, and the twin the compiled kernel is tested against."""

from __future__ import annotations

import numpy as np

from strokefmt.render.path_strokes import ALPHA, BLUE, RED, X, Y


def draw_polygon_numpy(canvas: np.ndarray, points: np.ndarray, box) -> None:
    """The compiled kernel's filled polygon in numpy: the signed distance to its edges, inside by even-odd.

    An edge is weighed on the rows it spans and a row either side only: it crosses no other row, and is more
    than a pixel from their pixels, where the coverage is 0 or 1 whatever the distance."""
    x0, x1, y0, y1 = (int(v) for v in box)
    if x1 <= x0 or y1 <= y0 or len(points) < 3:
        return
    rows = np.arange(y0, y1)[:, None] + 0.5
    xx = np.arange(x0, x1)[None, :] + 0.5
    inside = np.zeros((y1 - y0, x1 - x0), bool)
    best = np.full(inside.shape, np.inf)
    for i in range(len(points)):
        xi, yi = points[i, X], points[i, Y]
        xj, yj = points[i - 1, X], points[i - 1, Y]
        low, high = np.nan_to_num([min(yi, yj) - 1.5 - y0, max(yi, yj) + 1.5 - y0], nan=0.0)
        r0, r1 = int(np.clip(np.floor(low), 0, y1 - y0)), int(np.clip(np.ceil(high), 0, y1 - y0))
        if r0 >= r1:
            continue
        yy = rows[r0:r1]
        crosses = (yi > yy) != (yj > yy)
        with np.errstate(divide="ignore", invalid="ignore"):
            inside[r0:r1] ^= crosses & (xx < (xj - xi) * (yy - yi) / (yj - yi) + xi)
        vx, vy = xj - xi, yj - yi
        length2 = vx * vx + vy * vy
        t = np.clip(((xx - xi) * vx + (yy - yi) * vy) / length2, 0, 1) if length2 > 1e-12 else np.zeros((1, 1))
        np.minimum(best[r0:r1], np.hypot(xx - xi - t * vx, yy - yi - t * vy), out=best[r0:r1])
    cov = np.clip(0.5 - np.where(inside, -best, best), 0, 1)
    alpha = (cov * points[0, ALPHA])[..., None]
    target = canvas[y0:y1, x0:x1]
    target[..., :3] = points[0, RED:BLUE + 1] * alpha + target[..., :3] * (1 - alpha)
    target[..., 3:] = alpha + target[..., 3:] * (1 - alpha)
