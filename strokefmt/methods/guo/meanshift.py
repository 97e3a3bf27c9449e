"""Mean shift with a flat kernel from given seeds (Comaniciu and Meer 2002), compiled: scikit-learn's
MeanShift procedure (its ``_mean_shift_single_seed`` and the suppression of near modes, bandwidth and
stopping rule included) without its import (a second a process) or its neighbour queries (one ball-tree query
a seed an iteration).  The painter and the renderer's fusion both segment the photo, so the pipeline paid
both twice.
"""

from __future__ import annotations

import numba
import numpy as np

MAX_ITERATIONS = 300  # scikit-learn's max_iter


@numba.njit(cache=True)
def _shift_one(points, seed, bandwidth, max_iterations, mode):
    """One seed moved to the mean of the points within ``bandwidth`` until it moves less than 1e-3 of it
    (scikit-learn's ``_mean_shift_single_seed``); the mode into ``mode``, the count of points around it out."""
    n, d = points.shape
    mean = seed.copy()
    count, done = 0, 0
    total = np.empty(d)
    while True:
        total[:] = 0.0
        k = 0
        for j in range(n):
            dist = 0.0
            for c in range(d):
                dist += (points[j, c] - mean[c]) ** 2
            if np.sqrt(dist) <= bandwidth:
                k += 1
                for c in range(d):
                    total[c] += points[j, c]
        if k == 0:
            break
        moved = 0.0
        for c in range(d):
            value = total[c] / k
            moved += (value - mean[c]) ** 2
            mean[c] = value
        count = k
        if np.sqrt(moved) <= 1e-3 * bandwidth or done == max_iterations:
            break
        done += 1
    mode[:] = mean
    return count


@numba.njit(cache=True, parallel=True)
def _shift_seeds(points, seeds, bandwidth, max_iterations):
    modes = np.empty_like(seeds)
    counts = np.zeros(len(seeds), np.int64)
    for s in numba.prange(len(seeds)):
        counts[s] = _shift_one(points, seeds[s], bandwidth, max_iterations, modes[s])
    return modes, counts


def mean_shift_modes(points: np.ndarray, seeds: np.ndarray, bandwidth: float) -> np.ndarray:
    """The modes of ``points`` (n, d) found from ``seeds``: strongest first, none within ``bandwidth`` of a
    stronger one (scikit-learn's ``MeanShift(bandwidth, seeds=...).fit(points).cluster_centers_``).

    References
    ----------
    Comaniciu and Meer, "Mean Shift: A Robust Approach Toward Feature Space Analysis", IEEE PAMI 24(5), 2002;
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Region
    segmentation".
    """
    points = np.ascontiguousarray(points, np.float64)
    modes, counts = _shift_seeds(points, np.ascontiguousarray(seeds, np.float64), float(bandwidth),
                                 MAX_ITERATIONS)
    intensity = {tuple(m): int(c) for m, c in zip(modes.tolist(), counts.tolist()) if c > 0}
    if not intensity:
        raise ValueError("no mode: every seed is farther than the bandwidth from every point")
    ranked = sorted(intensity.items(), key=lambda item: (item[1], item[0]), reverse=True)
    centres = np.array([centre for centre, _ in ranked])
    unique = np.ones(len(centres), bool)
    for i in range(len(centres)):
        if unique[i]:
            near = np.sqrt(((centres - centres[i]) ** 2).sum(axis=1)) <= bandwidth
            unique[near] = False
            unique[i] = True
    return centres[unique]


@numba.njit(cache=True, parallel=True)
def nearest_modes(lab, centres, c2, colour, scale, hs):
    """Each pixel of an L*a*b* image (h, w, 3 float32) to its nearest mode in the features (L*a*b* / colour,
    (x, y) + 0.5 times scale / hs), by ``c2`` (|c|^2, as numpy sums it) - 2 f.c in float32 as the matrix product
    gave it, without the (pixels x modes) matrix it wrote (half a gigabyte at a megapixel and 140 modes).

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Region
    segmentation" (every pixel to its cluster); Comaniciu and Meer, IEEE PAMI 24(5), 2002.
    """
    h, w = lab.shape[0], lab.shape[1]
    out = np.empty((h, w), np.int32)
    m = len(centres)
    for y in numba.prange(h):
        fy = np.float32((y + 0.5) * scale / hs)
        for x in range(w):
            f0, f1, f2 = lab[y, x, 0] / colour, lab[y, x, 1] / colour, lab[y, x, 2] / colour
            fx = np.float32((x + 0.5) * scale / hs)
            best, nearest = np.inf, 0
            for k in range(m):
                dot = f0 * centres[k, 0] + f1 * centres[k, 1] + f2 * centres[k, 2] + fx * centres[k, 3] \
                    + fy * centres[k, 4]
                d = c2[k] - np.float32(2) * dot
                if d < best:
                    best, nearest = d, k
            out[y, x] = nearest
    return out
