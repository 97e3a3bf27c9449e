"""Mean shift with a flat kernel from given seeds (Comaniciu and Meer 2002), compiled (kernels/csrc/meanshift.c):
scikit-learn's MeanShift procedure (its ``_mean_shift_single_seed`` and the suppression of near modes,
bandwidth and stopping rule included) without its import (a second a process) or its neighbour queries (one
ball-tree query a seed an iteration).  The painter and the renderer's fusion both segment the photo, so the pipeline paid
both twice.
"""

from __future__ import annotations

import numpy as np

MAX_ITERATIONS = 300  # scikit-learn's max_iter


def mean_shift_modes(points: np.ndarray, seeds: np.ndarray, bandwidth: float) -> np.ndarray:
    """The modes of ``points`` (n, d) found from ``seeds``: strongest first, none within ``bandwidth`` of a
    stronger one (scikit-learn's ``MeanShift(bandwidth, seeds=...).fit(points).cluster_centers_``).

    References
    ----------
    Comaniciu and Meer, "Mean Shift: A Robust Approach Toward Feature Space Analysis", IEEE PAMI 24(5), 2002;
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Region
    segmentation".
    """
    from strokefmt.kernels import _native, threads

    points = np.ascontiguousarray(points, np.float64)
    seeds = np.ascontiguousarray(seeds, np.float64)
    modes, counts = np.empty_like(seeds), np.zeros(len(seeds), np.int64)
    if len(points) and len(seeds):
        _native.mean_shift(points, len(points), points.shape[1], seeds, len(seeds), float(bandwidth),
                           MAX_ITERATIONS, modes, counts, threads())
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


def nearest_modes(lab, centres, c2, colour, scale, hs):
    """Each pixel of an L*a*b* image (h, w, 3 float32) to its nearest mode in the features (L*a*b* / colour,
    (x, y) + 0.5 times scale / hs), by ``c2`` (|c|^2, as numpy sums it) - 2 f.c in float32 as the matrix product
    gave it, without the (pixels x modes) matrix it wrote (half a gigabyte at a megapixel and 140 modes).

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Region
    segmentation" (every pixel to its cluster); Comaniciu and Meer, IEEE PAMI 24(5), 2002.
    """
    from strokefmt.kernels import _native, threads

    lab = np.ascontiguousarray(lab, np.float32)
    h, w = lab.shape[:2]
    centres = np.ascontiguousarray(centres, np.float32)
    out = np.empty((h, w), np.int32)
    _native.nearest_modes(lab, h, w, centres, np.ascontiguousarray(c2, np.float32), len(centres),
                          float(np.float32(colour)), float(scale), float(hs), out, threads())
    return out
