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

A compiled kernel (strokefmt/kernels/csrc/partition.c) visits each stroke's
neighbourhood, row band by row band on every core; a pixel no neighbourhood reached goes to the least
distant of the strokes whose centres are nearest it (at least eight, found
ring by ring in a grid of cells), so coverage is total.
"""

from __future__ import annotations

import numpy as np

from strokefmt.kernels import PARTITION_COLUMNS, canvas_buffer, rows, threads
from strokefmt.kernels import _native as _kernels
from strokefmt.render.geometry import CONE, CURVED

#: The z-buffer's depth: a stroke is considered for the pixels where its distance
#: is at most this (1 is its outline).  All strokes share it, so where any stroke
#: is within it the kernel's choice is exact; beyond it the nearest centres decide.
MAX_DISTANCE = 1.5
DEEP_DISTANCE = 2.5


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
    zbuf = np.full((h, w), 1e30, np.float64)
    kind = ps.kind.astype(np.int64)
    fixed = np.zeros((h, w), np.bool_)
    live = contenders(kind, ox, oy, ps.ux, ps.uy, a, b, curv)
    # locality: visit strokes tile by tile
    tiles = live[np.lexsort([np.clip(ox[live] // 32, -1, w // 32 + 1), np.clip(oy[live] // 32, -1, h // 32 + 1)])]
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
            todo = tiles[_reaches_open(~fixed, x0, x1, y0, y1)[tiles]]
        params = rows(PARTITION_COLUMNS, ox=ox[todo], oy=oy[todo], ux=ps.ux[todo], uy=ps.uy[todo], a=a[todo],
                      b=b[todo], curv=curv[todo], kind=kind[todo], order=todo, x0=x0[todo], x1=x1[todo],
                      y0=y0[todo], y1=y1[todo])
        _kernels.partition(h, w, params, len(todo), zbuf, owner, fixed, depth * depth, threads())
        fixed = owner >= 0
        if fixed.all():
            break  # (a rule that depends on each pixel alone, so bands match a single pass)
    missing = np.flatnonzero(owner.ravel() < 0)
    if len(missing):
        # Pixels no neighbourhood reached: the least distant of the eight strokes whose centres
        # are nearest (a compiled search in a grid of cells; few such pixels).
        sites = _first_at_each_centre(live, ox, oy, NEAREST)
        cell = max(8.0, float(np.sqrt(h * w / len(sites))) * 2)
        # clipped before the cast: a stroke far off the canvas (1e30 px) has no int64 cell
        gx = np.clip(np.nan_to_num(ox[sites] // cell), 0, int(w // cell) + 1).astype(np.int64)
        gy = np.clip(np.nan_to_num(oy[sites] // cell), 0, int(h // cell) + 1).astype(np.int64)
        ncx, ncy = int(gx.max()) + 1, int(gy.max()) + 1
        key = gy * ncx + gx
        order = np.zeros(n, np.int64)  # the kernel takes n entries; those past the last cell's are not read
        order[:len(sites)] = sites[np.argsort(key, kind="stable")]
        starts = np.searchsorted(np.sort(key, kind="stable"), np.arange(ncx * ncy + 1))
        py, px = np.divmod(missing, w)
        params = rows(PARTITION_COLUMNS, ox=ox, oy=oy, ux=ps.ux, uy=ps.uy, a=a, b=b, curv=curv, kind=kind,
                      order=0, x0=0, x1=0, y0=0, y1=0)
        found = np.empty(len(missing), np.int32)
        _kernels.nearest(px.astype(np.float64) + 0.5, py.astype(np.float64) + 0.5, found, len(missing),
                         order.astype(np.int64), starts.astype(np.int64), ncx, ncy, cell, params, n, threads())
        owner.ravel()[missing] = found
    return owner


#: How many strokes' centres the search for a pixel no neighbourhood reached weighs (csrc/partition.c's k).
NEAREST = 8


def contenders(kind, ox, oy, ux, uy, a, b, curv) -> np.ndarray:
    """Indices (ascending) of the strokes that can own a pixel: the others are outdone everywhere by one that
    is kept, so a partition of the kept strokes is the partition of all (issue 37: 200,000 cones on one point
    cost what one does).

    Ties go to the lower index.  A stroke whose geometry repeats an earlier one's exactly never owns a pixel;
    of the cones on one centre (distance r / a), only the widest can (the first of the widest), but the first
    cone there too, for the pixel whose centre is the cone's own (r = 0 ties them all).  Strokes with a
    coordinate that is not finite are all kept.
    """
    n = len(kind)
    keep = np.zeros(n, np.bool_)
    finite = np.isfinite(ox) & np.isfinite(oy) & np.isfinite(a) & np.isfinite(b) & np.isfinite(curv)
    keep[~finite] = True
    cone = np.flatnonzero(finite & (kind == CONE))
    if len(cone):
        order = cone[np.lexsort((cone, -a[cone], oy[cone], ox[cone]))]
        first = np.ones(len(order), np.bool_)
        first[1:] = (ox[order][1:] != ox[order][:-1]) | (oy[order][1:] != oy[order][:-1])
        keep[order[first]] = True
        group = np.cumsum(first) - 1
        lowest = np.full(group[-1] + 1, n, np.int64)
        np.minimum.at(lowest, group, order)
        keep[lowest] = True
    other = np.flatnonzero(finite & (kind != CONE))
    if len(other):
        geometry = np.stack([kind[other], ox[other], oy[other], ux[other], uy[other], a[other], b[other],
                             curv[other]], axis=1).astype(np.float64)
        _, first = np.unique(geometry, axis=0, return_index=True)
        keep[other[first]] = True
    return np.flatnonzero(keep)


def _first_at_each_centre(strokes: np.ndarray, ox, oy, most: int) -> np.ndarray:
    """The ``most`` lowest indices among ``strokes`` on each centre: the nearest-centre search ranks centres
    by (distance, index), so the others on a centre are never among its ``most`` nearest."""
    order = strokes[np.lexsort((strokes, oy[strokes], ox[strokes]))]
    new = np.ones(len(order), np.bool_)
    new[1:] = (ox[order][1:] != ox[order][:-1]) | (oy[order][1:] != oy[order][:-1])
    start = np.maximum.accumulate(np.where(new, np.arange(len(order)), 0))
    return np.sort(order[np.arange(len(order)) - start < most])


#: Side of the blocks in which the deeper pass looks for pixels without an owner.
OPEN_BLOCK = 16


def _reaches_open(open_pixels: np.ndarray, x0, x1, y0, y1) -> np.ndarray:
    """Which pixel boxes [x0, x1) x [y0, y1) meet a block of OPEN_BLOCK pixels holding an open pixel: a superset
    of the boxes holding one, which the kernel narrows pixel by pixel (it skips owned pixels)."""
    h, w = open_pixels.shape
    k = OPEN_BLOCK
    padded = np.zeros((-(-h // k) * k, -(-w // k) * k), np.bool_)
    padded[:h, :w] = open_pixels
    blocks = padded.reshape(padded.shape[0] // k, k, padded.shape[1] // k, k).any(axis=(1, 3))
    table = np.zeros((blocks.shape[0] + 1, blocks.shape[1] + 1), np.int64)
    table[1:, 1:] = np.cumsum(np.cumsum(blocks, axis=0), axis=1)
    bx0, by0 = x0 // k, y0 // k
    bx1, by1 = -(-x1 // k), -(-y1 // k)
    return table[by1, bx1] - table[by0, bx1] - table[by1, bx0] + table[by0, bx0] > 0


def draw_partition(canvas: np.ndarray, ps) -> np.ndarray:
    """Composite a partition of ``ps`` over ``canvas`` (every pixel painted); returns the owner of each pixel."""
    h, w = canvas.shape[:2]
    owner = partition(ps, h, w)
    if ps.shade.any():
        _composite_shaded(canvas, owner, ps)
    else:
        _composite(canvas, owner, ps.colour.astype(np.float32))
    return owner


def _composite(canvas, owner, colour):
    """Paint each pixel's owner over it: premultiplied "over" (csrc/partition.c)."""
    h, w = owner.shape
    _kernels.composite(canvas_buffer(canvas), h, w, np.ascontiguousarray(owner, np.int32), colour, len(colour),
                       threads())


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
