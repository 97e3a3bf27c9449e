"""Partition brushes: every pixel goes to the stroke of least distance.

* ``cone``: Haeberli's z-buffered cones.  A cone of radius size/2 and unit
  height over each stroke; the nearest surface wins, L = r / (size / 2).
  Equal sizes give the Dirichlet domains (Voronoi cells) of the stroke
  positions (Haeberli, Figure 4 centre); bigger strokes claim more.
* ``legacy``: Kasao and Miyata, Equation 4.  The extracted equation is
  garbled; we take the reading its prose gives: the distance is normalised
  by the stroke's extent and weighted by the angle between the pixel and
  the stroke's axis, folded to D in [0, 1/2] half-turns, so strokes stretch
  along their long axis.  Here L = r * w(D) / b with w = b/a + (1 - b/a) 2D,
  a and b the half length and half width: L = r/a along the axis, r/b
  across it.
* ``curved``: Equations 5-9.  Coordinates centred on the centroid of part
  B (the stroke's centre without part columns), rotated by the direction
  (Eq. 5-6); the across coordinate bent by a quadratic of the along one,
  y'' = y' - A x'^2 (Eq. 7-8: the prose says the y coordinate is deformed;
  the extracted Eq. 7 bends x, which with the paper's angle convention is
  the same axis); L = sqrt((x'/a)^2 + (y''/b)^2) (Eq. 9, scaled per axis so
  the stroke keeps its length and width).  A = bend * k, k the curvature of
  the parabola through the centroids of parts A and C in that frame
  (A_user = ``bend``; with no part columns k = 1 / length, an arc whose
  ends lift bend * length / 4).

A compiled kernel (numba) visits each stroke's neighbourhood, row band by
row band on every core; pixels no neighbourhood reached go to the nearest
stroke centre (a Euclidean distance transform), so coverage is total.
"""

from __future__ import annotations

import numba
import numpy as np
from scipy import ndimage

from .geometry import CONE, CURVED, LEGACY

#: Neighbourhood of a stroke, in multiples of its half length.
REACH = 2.0
BAND = 64


@numba.njit(cache=True, fastmath=False, parallel=True)
def _kernel(h, w, ox, oy, ux, uy, a, b, curv, kind, x0, x1, y0, y1, zbuf, owner):
    nbands = (h + 63) // 64
    n = ox.shape[0]
    for band in numba.prange(nbands):
        by0 = band * 64
        by1 = min(h, by0 + 64)
        for j in range(n):
            if y1[j] <= by0 or y0[j] >= by1:
                continue
            ya = max(y0[j], by0)
            yb = min(y1[j], by1)
            for py in range(ya, yb):
                dy = py + 0.5 - oy[j]
                for px in range(x0[j], x1[j]):
                    dx = px + 0.5 - ox[j]
                    along = dx * ux[j] + dy * uy[j]
                    across = dx * uy[j] - dy * ux[j]
                    k = kind[j]
                    if k == 7:  # cone
                        dist = np.sqrt(dx * dx + dy * dy) / a[j]
                    elif k == 8:  # legacy
                        r = np.sqrt(dx * dx + dy * dy)
                        d = abs(np.arctan2(across, along)) / np.pi
                        if d > 0.5:
                            d = 1.0 - d
                        ratio = b[j] / a[j]
                        dist = r * (ratio + (1.0 - ratio) * 2.0 * d) / b[j]
                    else:  # curved
                        bent = across - curv[j] * along * along
                        dist = np.sqrt((along / a[j]) ** 2 + (bent / b[j]) ** 2)
                    if dist < zbuf[py, px]:
                        zbuf[py, px] = dist
                        owner[py, px] = j


def curvature(ps) -> np.ndarray:
    """A_j / bend: curvature of each stroke's parabola, per pixel units."""
    k = 1.0 / np.maximum(ps.length, 1e-9)
    if ps.parts is None:
        return k
    out = k.copy()
    bx, by = ps.parts[:, 2], ps.parts[:, 3]
    ks = []
    for px, py in ((ps.parts[:, 0], ps.parts[:, 1]), (ps.parts[:, 4], ps.parts[:, 5])):
        dx, dy = px - bx, py - by
        along = dx * ps.ux + dy * ps.uy
        across = dx * ps.uy - dy * ps.ux
        ks.append(np.where(np.abs(along) > 0.5, across / np.maximum(along * along, 1e-9), np.nan))
    fitted = np.nanmean(np.stack(ks), axis=0) if len(ks) else np.full(len(k), np.nan)
    ok = np.isfinite(fitted)
    out[ok] = fitted[ok]
    return out


def partition(ps, h: int, w: int):
    """Owner (h, w) int32 of every pixel among the strokes of ``ps`` (all partition kinds)."""
    n = len(ps)
    owner = np.full((h, w), -1, np.int32)
    if n == 0:
        return owner
    a = np.maximum(ps.length / 2, 0.5)
    b = np.maximum(ps.width / 2, 0.5)
    b = np.where(ps.kind == CONE, a, b)
    ox, oy = ps.cx.copy(), ps.cy.copy()
    curved = ps.kind == CURVED
    if ps.parts is not None:
        ox[curved] = ps.parts[curved, 2]
        oy[curved] = ps.parts[curved, 3]
    curv = np.where(curved, ps.bend * curvature(ps), 0.0)
    reach = REACH * np.maximum(a, b) + 1
    x0 = np.clip(np.floor(ox - reach), 0, w).astype(np.int64)
    x1 = np.clip(np.ceil(ox + reach), 0, w).astype(np.int64)
    y0 = np.clip(np.floor(oy - reach), 0, h).astype(np.int64)
    y1 = np.clip(np.ceil(oy + reach), 0, h).astype(np.int64)
    zbuf = np.full((h, w), np.inf, np.float64)
    kind = ps.kind.astype(np.int64)
    _kernel(h, w, ox, oy, ps.ux, ps.uy, a, b, curv, kind, x0, x1, y0, y1, zbuf, owner)
    missing = owner < 0
    if missing.any():
        seeds = np.full((h, w), -1, np.int32)
        sx = np.clip(ox.astype(np.int64), 0, w - 1)
        sy = np.clip(oy.astype(np.int64), 0, h - 1)
        seeds[sy, sx] = np.arange(n, dtype=np.int32)
        _, (iy, ix) = ndimage.distance_transform_edt(seeds < 0, return_indices=True)
        owner[missing] = seeds[iy[missing], ix[missing]]
    return owner


def draw_partition(canvas: np.ndarray, ps) -> None:
    """Composite a partition of ``ps`` over ``canvas`` (every pixel painted)."""
    h, w = canvas.shape[:2]
    owner = partition(ps, h, w)
    colour = ps.colour[owner]
    alpha = colour[..., 3:4]
    canvas[..., :3] = colour[..., :3] * alpha + canvas[..., :3] * (1 - alpha)
    canvas[..., 3:4] = alpha + canvas[..., 3:4] * (1 - alpha)
