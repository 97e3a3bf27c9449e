"""Splitting merged areas that fill their stroke poorly.

A merged area is drawn as one stroke: the ellipse of its second moments
(lambda1, lambda2), stretched by the legacy or curved distance.  An area
that wraps around others (the wall around a head, a ring, a C) fills that
ellipse poorly, and its stroke paints over what it surrounds.  Such an area
is cut in two across its primary axis, at the area-weighted median of its
segments' centroids, until every piece fills its ellipse well or is a single
segment.  The fill is N / (4 pi sqrt(lambda1 lambda2)): 1 for a filled
ellipse, 0.95 for a rectangle, less the more the area's pixels spread away
from its outline.  This is our addition to the paper (section 3.4 merges by
colour only); ``min_fill=0`` turns it off.
"""

from __future__ import annotations

import numpy as np

from strokefmt.methods.kasao.options import MIN_FILL


def split_areas(labels, lab, mapping, segments, min_fill: float = MIN_FILL, rounds: int = 12) -> np.ndarray:
    """A new ``mapping`` (segment -> piece id, -1 left out) whose pieces fill their ellipses.

    Parameters
    ----------
    labels, lab : the segmentation and the image in L*a*b*
    mapping : segment -> merged-area id, -1 for segments in no area
    segments : the vectorized segments (for centroids and areas)

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, section 3.4 (merged areas; the
    cut is this project's, spec 1.3).
    """
    mapping = mapping.copy()
    x, y = segments["x"].astype(np.float64), segments["y"].astype(np.float64)
    area = segments["area"].astype(np.float64)
    moments = _segment_moments(labels, len(segments))
    for _ in range(rounds):
        if not (mapping >= 0).any():
            break
        ids, n, cx, cy, l1, l2, theta = _unit_shapes(moments, mapping)
        counts = np.bincount(mapping[mapping >= 0])
        filled = n / (4 * np.pi * np.sqrt(np.maximum(l1 * l2, 1e-12)))
        bad = np.flatnonzero((filled < min_fill) & (counts[ids] > 1))
        if not len(bad):
            break
        next_id = int(mapping.max()) + 1
        for i in bad.tolist():  # a few areas a round
            members = np.flatnonzero(mapping == ids[i])
            along = (x[members] - cx[i]) * np.cos(theta[i]) - (y[members] - cy[i]) * np.sin(theta[i])
            order = np.argsort(along, kind="stable")
            weight = np.cumsum(area[members][order])
            upper = order[weight > weight[-1] / 2]
            if len(upper) == len(members):
                upper = upper[1:]
            mapping[members[upper]] = next_id
            next_id += 1
    return mapping


def _segment_moments(labels, n):
    """Per segment: pixel count and the sums of x, y, x^2, xy, y^2 (pixel centres), one pass over the image."""
    flat = labels.ravel()
    h, w = labels.shape
    ys, xs = np.divmod(np.arange(labels.size, dtype=np.int64), w)
    xs = xs + 0.5
    ys = ys + 0.5
    return np.stack([np.bincount(flat, minlength=n).astype(np.float64)]
                    + [np.bincount(flat, v, minlength=n) for v in (xs, ys, xs * xs, xs * ys, ys * ys)], axis=1)


def _unit_shapes(moments, mapping):
    """For each unit of ``mapping``: id, pixel count, centroid, lambda1, lambda2 and the primary axis as displayed
    (radians, y up), from the sums of its segments' moments (the same PCA as vectorize, without the pixels)."""
    ids = np.unique(mapping[mapping >= 0])
    k = int(mapping.max()) + 1
    m = np.zeros((k, 6))
    np.add.at(m, mapping[mapping >= 0], moments[mapping >= 0])
    m = m[ids]
    n = np.maximum(m[:, 0], 1)
    cx, cy = m[:, 1] / n, m[:, 2] / n
    sxx, sxy, syy = m[:, 3] / n - cx ** 2, m[:, 4] / n - cx * cy, m[:, 5] / n - cy ** 2
    half = (sxx + syy) / 2
    root = np.sqrt(np.maximum(((sxx - syy) / 2) ** 2 + sxy ** 2, 0))
    theta = 0.5 * np.arctan2(-2 * sxy, sxx - syy)  # y down in the image: the axis as displayed
    return ids, m[:, 0], cx, cy, half + root, np.maximum(half - root, 0), theta
