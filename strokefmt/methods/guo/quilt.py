"""Image quilting (Efros and Freeman 2001), compiled: the grounding layer's texture synthesis (ground.py).

Blocks are laid in raster order, each the best of some random candidates over its overlap with what is laid,
joined along the minimum-error boundary cut.  The candidates are drawn in Python (numpy's generator, in the
order the blocks are laid); everything per block runs in numba, in the arithmetic numpy and scipy did it in
before (numpy's pairwise sum for the overlap error, scipy's running mean for the softened seam), so the
ground keeps its bytes.
"""

from __future__ import annotations

import numba
import numpy as np


def quilt(sample, h: int, w: int, *, block: int | None = None, candidates: int = 24, seed: int = 0,
          needed=None):
    """An (h, w, 3) texture grown from ``sample`` by image quilting with minimum-error boundary cuts.

    The sample's mean colour is laid flat and only its detail (the sample less its blur at a quarter of a
    block) is quilted: a nearly flat ground still has slow shading across a patch, and blocks of it side by
    side showed their rectangles in flat skies, whatever the seams.  Each block is the best of ``candidates``
    over its overlap with what is laid, and meets it along the cut of least squared difference (Efros and
    Freeman's dynamic programme), softened by a pixel.  With ``needed`` (h, w bool), blocks that cover none
    of it are not laid (a region's bounding box is mostly other regions).

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Grounding layer
    synthesis"; Efros and Freeman, "Image Quilting", SIGGRAPH 2001, section 2.1.
    """
    from scipy import ndimage

    rng = np.random.default_rng(seed)
    sample = np.asarray(sample, np.float64)
    sh, sw = sample.shape[:2]
    block = min(int(block or max(4, min(sh, sw) // 2)), sh, sw)
    overlap = max(2, block // 4)
    mean = sample.reshape(-1, 3).mean(axis=0)
    detail = sample - ndimage.gaussian_filter(sample, (block / 4, block / 4, 0), mode="reflect")
    step = block - overlap
    origins = [(y, x) for y in range(0, h, step) for x in range(0, w, step)
               if needed is None or needed[y:y + block, x:x + block].any()]
    draws = np.zeros((len(origins), 2, candidates), np.int64)
    for b in range(len(origins)):
        draws[b, 0] = rng.integers(0, sh - block + 1, candidates)
        draws[b, 1] = rng.integers(0, sw - block + 1, candidates)
    out = np.zeros((h + block, w + block, 3))
    _lay_blocks(np.ascontiguousarray(detail), np.array(origins, np.int64).reshape(-1, 2), draws, out, block,
                overlap)
    return mean + out[:h, :w]


@numba.njit(cache=True)
def _leaf_sum(a, lo, n):
    """numpy's pairwise sum of at most 128 items: a plain loop below 8, else eight partial sums."""
    if n < 8:
        res = 0.0
        for i in range(lo, lo + n):
            res += a[i]
        return res
    r = a[lo:lo + 8].copy()
    i = 8
    while i < n - (n % 8):
        for j in range(8):
            r[j] += a[lo + i + j]
        i += 8
    res = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]))
    while i < n:
        res += a[lo + i]
        i += 1
    return res


@numba.njit(cache=True)
def _pairwise_sum(a, lo, n):
    """numpy's pairwise summation of a[lo:lo + n] (numpy/_core/src/umath/loops_utils.h: leaves of at most
    128 items, halves split at a multiple of 8), so that a sum numpy took comes out the same.  The recursion
    is kept on a stack of its own: numba's cache does not keep recursive functions."""
    starts, sizes, stage, left = np.empty(64, np.int64), np.empty(64, np.int64), np.empty(64, np.int64), np.empty(64)
    top, value = 0, 0.0
    starts[0], sizes[0], stage[0] = lo, n, 0
    while top >= 0:
        m = sizes[top]
        if m <= 128:
            value = _leaf_sum(a, starts[top], m)
            top -= 1
            continue
        half = m // 2
        half -= half % 8
        if stage[top] == 0:  # first the left half
            stage[top] = 1
            starts[top + 1], sizes[top + 1], stage[top + 1] = starts[top], half, 0
            top += 1
        elif stage[top] == 1:  # the left half's sum is in value: now the right half
            left[top], stage[top] = value, 2
            starts[top + 1], sizes[top + 1], stage[top + 1] = starts[top] + half, m - half, 0
            top += 1
        else:
            value = left[top] + value
            top -= 1
    return value


@numba.njit(cache=True)
def _running_mean_3(line, out):
    """scipy.ndimage.uniform_filter1d(line, 3, mode="nearest") as scipy 1.17 computes it: a running sum
    that adds the entering item less the leaving one, each output that sum over 3."""
    n = line.shape[0]
    ext = np.empty(n + 2)
    ext[0], ext[n + 1] = line[0], line[n - 1]
    ext[1:n + 1] = line
    total = ext[0] + ext[1] + ext[2]
    out[0] = total / 3.0
    for i in range(1, n):
        total += ext[i + 2] - ext[i - 1]
        out[i] = total / 3.0


@numba.njit(cache=True)
def _softened(keep):
    """uniform_filter(where(keep, 0, 1), 3, mode="nearest"): the seam softened by a pixel, rows then columns as
    scipy filters axis 0 then axis 1."""
    rows, cols = keep.shape
    plain = np.where(keep, 0.0, 1.0)
    down = np.empty((rows, cols))
    column, filtered = np.empty(rows), np.empty(rows)
    for c in range(cols):
        column[:] = plain[:, c]
        _running_mean_3(column, filtered)
        down[:, c] = filtered
    out = np.empty((rows, cols))
    for r in range(rows):
        _running_mean_3(down[r], out[r])
    return out


@numba.njit(cache=True)
def _overlap_costs(detail, region, known, ys, xs, block):
    """Every candidate's squared difference from what is laid, over what is laid: per pixel the channels
    summed in order, times ``known``, then numpy's pairwise sum over the block in raster order."""
    costs = np.empty(len(ys))
    terms = np.empty(block * block)
    for k in range(len(ys)):
        for i in range(block):
            for j in range(block):
                e = 0.0
                for c in range(3):
                    d = detail[ys[k] + i, xs[k] + j, c] - region[i, j, c]
                    e += d * d
                terms[i * block + j] = e * (1.0 if known[i, j] else 0.0)
        costs[k] = _pairwise_sum(terms, 0, block * block)
    return costs


@numba.njit(cache=True)
def _lay_blocks(detail, origins, draws, out, block, overlap):
    """Lay a block at each origin (y, x) of ``out`` (h + block, w + block, 3), from the candidates ``draws``
    (blocks, 2, candidates: their rows and columns in ``detail``)."""
    laid = np.zeros(out.shape[:2], np.bool_)
    for b in range(origins.shape[0]):
        y, x = origins[b, 0], origins[b, 1]
        region = out[y:y + block, x:x + block].copy()
        known = laid[y:y + block, x:x + block].copy()
        k = 0
        if known.any():
            k = int(np.argmin(_overlap_costs(detail, region, known, draws[b, 0], draws[b, 1], block)))
        piece = detail[draws[b, 0, k]:draws[b, 0, k] + block, draws[b, 1, k]:draws[b, 1, k] + block]
        error = np.empty((block, block))
        for i in range(block):
            for j in range(block):
                e = 0.0
                for c in range(3):
                    d = piece[i, j, c] - region[i, j, c]
                    e += d * d
                error[i, j] = e
        keep = _cut_mask(error, overlap, x > 0, y > 0) & known
        weight = _softened(keep)
        for i in range(block):
            for j in range(block):
                wt = weight[i, j] if known[i, j] else 1.0
                for c in range(3):
                    out[y + i, x + j, c] = wt * piece[i, j, c] + (1 - wt) * region[i, j, c]
        laid[y:y + block, x:x + block] = True


@numba.njit(cache=True)
def _min_cut(error):
    """For an (rows, cols) error, the column of the least-error path from top to bottom, one a row, each
    step moving at most one column (the minimum-error boundary cut; Efros and Freeman's dynamic programme)."""
    rows, cols = error.shape
    cost = error.copy()
    for r in range(1, rows):
        for c in range(cols):
            best = cost[r - 1, c]
            if c > 0 and cost[r - 1, c - 1] < best:
                best = cost[r - 1, c - 1]
            if c + 1 < cols and cost[r - 1, c + 1] < best:
                best = cost[r - 1, c + 1]
            cost[r, c] += best
    path = np.empty(rows, np.int64)
    path[-1] = np.argmin(cost[-1])
    for r in range(rows - 2, -1, -1):
        c = path[r + 1]
        lo, hi = max(0, c - 1), min(cols, c + 2)
        path[r] = lo + np.argmin(cost[r, lo:hi])
    return path


@numba.njit(cache=True)
def _cut_mask(error, overlap, left, top):
    """Where a new block keeps what was laid before: left of the cut through its left overlap, above the cut
    through its top overlap."""
    n, m = error.shape
    keep = np.zeros((n, m), np.bool_)
    if left:
        path = _min_cut(error[:, :overlap].copy())
        for i in range(n):
            for j in range(min(path[i], m)):
                keep[i, j] = True
    if top:
        path = _min_cut(np.ascontiguousarray(error[:overlap, :].T))
        for j in range(m):
            for i in range(min(path[j], n)):
                keep[i, j] = True
    return keep
