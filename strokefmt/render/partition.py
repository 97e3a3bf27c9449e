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
  across it.  The angle is measured by the pseudo-angle
  2D = |y'| / (|x'| + |y'|) (equal to the angle's at 0, 45 and 90 degrees,
  monotone between): the kernel's cost is a third of arctan's.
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
row band on every core; a pixel no neighbourhood reached goes to the least
distant of the strokes whose centres are nearest it (at least eight, found
ring by ring in a grid of cells), so coverage is total.
"""

from __future__ import annotations

import numba
import numpy as np

from strokefmt.render.geometry import CONE, CURVED

#: The z-buffer's depth: a stroke is considered for the pixels where its distance
#: is at most this (1 is its outline).  All strokes share it, so where any stroke
#: is within it the kernel's choice is exact; beyond it the nearest centres decide.
MAX_DISTANCE = 1.5
DEEP_DISTANCE = 2.5


@numba.njit(cache=True, fastmath=True, parallel=True)
def _kernel(h, ox, oy, ux, uy, a, b, curv, kind, order, x0, x1, y0, y1, zbuf, owner, max_distance2, fixed):
    """Give each pixel to the stroke of least distance (ties: the earlier stroke); ``zbuf`` holds squared
    distances and ``max_distance2`` is the squared depth.

    Strokes come sorted by tile for memory locality; ``order`` is each one's
    index in painting order.  Row bands of 64 pixels run in parallel.
    """
    nbands = (h + 63) // 64
    n = ox.shape[0]
    for band in numba.prange(nbands):
        by0 = band * 64
        by1 = min(h, by0 + 64)
        for j in range(n):
            if y1[j] <= by0 or y0[j] >= by1:
                continue
            oxj, oyj, uxj, uyj = ox[j], oy[j], ux[j], uy[j]
            inv_a, inv_b = 1.0 / a[j], 1.0 / b[j]
            ratio = b[j] * inv_a
            cj, kj, idx = curv[j], kind[j], order[j]
            for py in range(max(y0[j], by0), min(y1[j], by1)):
                dy = py + 0.5 - oyj
                for px in range(x0[j], x1[j]):
                    if fixed[py, px]:
                        continue
                    dx = px + 0.5 - oxj
                    along = dx * uxj + dy * uyj
                    across = dx * uyj - dy * uxj
                    # squared distances: the same order as the distances, without a square root a pixel
                    if kj == 7:  # cone
                        dist = (dx * dx + dy * dy) * inv_a * inv_a
                    elif kj == 8:  # legacy: the angle to the axis as the pseudo-angle |y|/(|x|+|y|)
                        aa, cc = abs(along), abs(across)
                        wgt = (ratio + (1.0 - ratio) * cc / (aa + cc + 1e-12)) * inv_b
                        dist = (dx * dx + dy * dy) * wgt * wgt
                    else:  # curved
                        bent = across - cj * along * along
                        dist = (along * inv_a) ** 2 + (bent * inv_b) ** 2
                    if dist <= max_distance2:
                        z = zbuf[py, px]
                        if dist < z or (dist == z and idx < owner[py, px]):
                            zbuf[py, px] = dist
                            owner[py, px] = idx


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
    stacked = np.stack(ks)
    counted = np.isfinite(stacked).sum(axis=0)
    fitted = np.where(counted > 0, np.nansum(stacked, axis=0) / np.maximum(counted, 1), np.nan)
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
    zbuf = np.full((h, w), 1e30, np.float64)  # finite: the kernel is compiled with fastmath
    kind = ps.kind.astype(np.int64)
    fixed = np.zeros((h, w), np.bool_)
    # locality: visit strokes tile by tile
    tiles = np.lexsort([np.clip(ox // 32, -1, w // 32 + 1), np.clip(oy // 32, -1, h // 32 + 1)])
    # Pass 1 at the shared depth; pass 2, deeper, only for the pixels pass 1 left.
    for depth in (MAX_DISTANCE, DEEP_DISTANCE):
        # bounding box of the region within ``depth``: the rotated ellipse's, plus the bend
        ex = depth * np.hypot(a * ps.ux, b * ps.uy) + np.abs(curv) * (depth * a) ** 2 * np.abs(ps.uy) + 1
        ey = depth * np.hypot(a * ps.uy, b * ps.ux) + np.abs(curv) * (depth * a) ** 2 * np.abs(ps.ux) + 1
        x0 = np.clip(np.floor(ox - ex), 0, w).astype(np.int64)
        x1 = np.clip(np.ceil(ox + ex), 0, w).astype(np.int64)
        y0 = np.clip(np.floor(oy - ey), 0, h).astype(np.int64)
        y1 = np.clip(np.ceil(oy + ey), 0, h).astype(np.int64)
        todo = tiles
        if depth != MAX_DISTANCE:
            # only the strokes whose neighbourhood holds a pixel still without owner
            table = np.zeros((h + 1, w + 1), np.int64)
            table[1:, 1:] = np.cumsum(np.cumsum(~fixed, axis=0), axis=1)
            open_pixels = table[y1, x1] - table[y0, x1] - table[y1, x0] + table[y0, x0]
            todo = tiles[open_pixels[tiles] > 0]
        _kernel(h, ox[todo], oy[todo], ps.ux[todo], ps.uy[todo], a[todo], b[todo], curv[todo], kind[todo],
                todo.astype(np.int64), x0[todo], x1[todo], y0[todo], y1[todo], zbuf, owner, depth * depth, fixed)
        fixed = owner >= 0
        if fixed.all():
            break  # (a rule that depends on each pixel alone, so bands match a single pass)
    missing = np.flatnonzero(owner.ravel() < 0)
    if len(missing):
        # Pixels no neighbourhood reached: the least distant of the eight strokes whose centres
        # are nearest (a compiled search in a grid of cells; few such pixels).
        cell = max(8.0, float(np.sqrt(h * w / max(n, 1))) * 2)
        gx = np.clip((ox // cell).astype(np.int64), 0, int(w // cell) + 1)
        gy = np.clip((oy // cell).astype(np.int64), 0, int(h // cell) + 1)
        ncx, ncy = int(gx.max()) + 1, int(gy.max()) + 1
        key = gy * ncx + gx
        order = np.argsort(key, kind="stable")
        starts = np.searchsorted(key[order], np.arange(ncx * ncy + 1))
        py, px = np.divmod(missing, w)
        owner.ravel()[missing] = _nearest(px.astype(np.float64) + 0.5, py.astype(np.float64) + 0.5, order, starts,
                                          ncx, ncy, cell, ox, oy, ps.ux, ps.uy, a, b, curv, kind)
    return owner


@numba.njit(cache=True)
def _nearest(px, py, order, starts, ncx, ncy, cell, ox, oy, ux, uy, a, b, curv, kind):
    """For each pixel, the least distant (by the brush's distance; ties: the earlier
    stroke) of the eight strokes whose centres are nearest it.  The eight are found
    ring by ring in a grid of cells until no farther ring can hold a nearer centre,
    so the answer depends on the geometry alone (bands and tiles agree)."""
    k = 8
    out = np.empty(px.shape[0], np.int32)
    near_d = np.empty(k)
    near_j = np.empty(k, np.int64)
    for i in range(px.shape[0]):
        cx = min(max(int(px[i] // cell), 0), ncx - 1)
        cy = min(max(int(py[i] // cell), 0), ncy - 1)
        count = 0
        ring = 0
        while True:
            for yy in range(cy - ring, cy + ring + 1):
                for xx in range(cx - ring, cx + ring + 1):
                    if max(abs(yy - cy), abs(xx - cx)) != ring or yy < 0 or xx < 0 or yy >= ncy or xx >= ncx:
                        continue
                    c = yy * ncx + xx
                    for m in range(starts[c], starts[c + 1]):
                        j = order[m]
                        d = (px[i] - ox[j]) ** 2 + (py[i] - oy[j]) ** 2
                        # keep the k nearest, ordered by (distance, index)
                        if count < k:
                            pos = count
                            count += 1
                        elif d < near_d[k - 1] or (d == near_d[k - 1] and j < near_j[k - 1]):
                            pos = k - 1
                        else:
                            continue
                        while pos > 0 and (near_d[pos - 1] > d or (near_d[pos - 1] == d and near_j[pos - 1] > j)):
                            near_d[pos] = near_d[pos - 1]
                            near_j[pos] = near_j[pos - 1]
                            pos -= 1
                        near_d[pos] = d
                        near_j[pos] = j
            reach = max(ring - 1, 0) * cell  # no centre beyond this ring is nearer than this
            if (count == k and reach * reach > near_d[k - 1]) or ring > ncx + ncy:
                break
            ring += 1
        best, best_j = 1e300, -1
        for m in range(count):
            j = near_j[m]
            dx = px[i] - ox[j]
            dy = py[i] - oy[j]
            along = dx * ux[j] + dy * uy[j]
            across = dx * uy[j] - dy * ux[j]
            r = np.sqrt(dx * dx + dy * dy)
            if kind[j] == 7:
                d = r / a[j]
            elif kind[j] == 8:
                ratio = b[j] / a[j]
                aa, cc = abs(along), abs(across)
                d = r * (ratio + (1.0 - ratio) * cc / (aa + cc + 1e-12)) / b[j]
            else:
                bent = across - curv[j] * along * along
                d = np.sqrt((along / a[j]) ** 2 + (bent / b[j]) ** 2)
            if d < best or (d == best and j < best_j):
                best, best_j = d, j
        out[i] = best_j
    return out


def draw_partition(canvas: np.ndarray, ps) -> None:
    """Composite a partition of ``ps`` over ``canvas`` (every pixel painted)."""
    h, w = canvas.shape[:2]
    owner = partition(ps, h, w)
    if ps.shade.any():
        _composite_shaded(canvas, owner, ps)
        return
    if (ps.colour[:, 3] == 1).all():
        canvas[..., :3] = ps.colour[:, :3][owner]
        canvas[..., 3] = 1
        return
    _composite(canvas, owner, ps.colour.astype(np.float32))


@numba.njit(cache=True, parallel=True)
def _composite(canvas, owner, colour):
    """Paint each pixel's owner over it: premultiplied "over"."""
    h, w = owner.shape
    for y in numba.prange(h):
        for x in range(w):
            c = colour[owner[y, x]]
            a = c[3]
            for k in range(3):
                canvas[y, x, k] = c[k] * a + canvas[y, x, k] * (1 - a)
            canvas[y, x, 3] = a + canvas[y, x, 3] * (1 - a)


def _composite_shaded(canvas, owner, ps):
    """Composite a partition whose strokes have shading modes, pixel by pixel in numpy."""
    from strokefmt.render.shading import shade
    h, w = owner.shape
    yy, xx = np.mgrid[0:h, 0:w]
    dx = xx + 0.5 - ps.cx[owner]
    dy = yy + 0.5 - ps.cy[owner]
    ux, uy = ps.ux[owner], ps.uy[owner]
    along, across = dx * ux + dy * uy, dx * uy - dy * ux
    a = np.maximum(ps.length[owner] / 2, 0.5)
    b = np.maximum(ps.width[owner] / 2, 0.5)
    rgb = shade(ps.colour[owner, :3], ps.shade[owner], along / a, across / b, -dy / np.maximum(a, b))
    alpha = ps.colour[owner, 3][..., None]
    canvas[..., :3] = rgb * alpha + canvas[..., :3] * (1 - alpha)
    canvas[..., 3:4] = alpha + canvas[..., 3:4] * (1 - alpha)
