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

from .connect import vectorize_units

MIN_FILL = 0.8


def fill(rec) -> np.ndarray:
    """How well each vectorized area fills the ellipse of its moments."""
    spread = np.sqrt(np.maximum(rec["lambda1"].astype(np.float64) * rec["lambda2"], 1e-12))
    return rec["area"] / (4 * np.pi * spread)


def split_areas(labels, lab, mapping, segments, min_fill: float = MIN_FILL, rounds: int = 12) -> np.ndarray:
    """A new ``mapping`` (segment -> piece id, -1 left out) whose pieces fill their ellipses.

    Parameters
    ----------
    labels, lab : the segmentation and the image in L*a*b*
    mapping : segment -> merged-area id, -1 for segments in no area
    segments : the vectorized segments (for centroids and areas)
    """
    mapping = mapping.copy()
    x, y = segments["x"].astype(np.float64), segments["y"].astype(np.float64)
    area = segments["area"].astype(np.float64)
    for _ in range(rounds):
        if not (mapping >= 0).any():
            break
        _, rec, ids = vectorize_units(labels, lab, mapping)
        counts = np.bincount(mapping[mapping >= 0])
        bad = np.flatnonzero((fill(rec) < min_fill) & (counts[ids] > 1))
        if not len(bad):
            break
        next_id = int(mapping.max()) + 1
        for i in bad.tolist():  # a few areas a round
            members = np.flatnonzero(mapping == ids[i])
            theta = np.radians(float(rec["direction"][i]))
            along = (x[members] - rec["x"][i]) * np.cos(theta) - (y[members] - rec["y"][i]) * np.sin(theta)
            order = np.argsort(along, kind="stable")
            weight = np.cumsum(area[members][order])
            upper = order[weight > weight[-1] / 2]
            if len(upper) == len(members):
                upper = upper[1:]
            mapping[members[upper]] = next_id
            next_id += 1
    return mapping
