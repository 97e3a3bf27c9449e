"""Connecting segments (Kasao and Miyata, section 3.5) and the three units.

Only type-2 segments are connected.  For a segment M and a neighbouring
segment T, with phi the angle from M's primary axis to T's, counter-clockwise
(as lines, in [-90, 90) degrees), T is a candidate if (i) phi > 0 and T's
centroid lies left of M's axis, or (ii) phi < 0 and it lies right of it.
Candidates are connected nearest first (centroid distance), and a segment is
never connected to more than one other, so every connected segment has two
parts.  Reading: "left" is as displayed, looking along M's direction; M's
direction is its ``direction`` (Eq. 2); pairs are taken nearest first over
the whole image.

The units (the ``unit`` column): 0 the unconnected segments, 1 the merged
segments (one stroke per type-2 area of the merging), 2 the connected
segments (one stroke per pair; type-2 segments left without a partner stay
single).  Every combination of Figures 10 and 11 is then a strokes-select.
"""

from __future__ import annotations

import numpy as np

from strokefmt.imaging.moments import vectorize
from strokefmt.imaging.regions import adjacency
from strokefmt.methods.kasao.classify import HOMOGENEOUS

UNCONNECTED, MERGED, CONNECTED = 0, 1, 2


def connect(labels: np.ndarray, strokes: np.ndarray, klass: np.ndarray) -> np.ndarray:
    """``pair`` id of every segment (-1: not connected), pairs nearest first.

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, section 3.5 (connecting
    segments).
    """
    n = len(strokes)
    pairs = adjacency(labels, n)
    pair = np.full(n, -1, np.int32)
    if not len(pairs):
        return pair
    both = (klass[pairs[:, 0]] == HOMOGENEOUS) & (klass[pairs[:, 1]] == HOMOGENEOUS)
    pairs = pairs[both]
    theta = np.radians(strokes["direction"].astype(np.float64))
    x, y = strokes["x"].astype(np.float64), strokes["y"].astype(np.float64)
    candidates = []
    for m, t in ((pairs[:, 0], pairs[:, 1]), (pairs[:, 1], pairs[:, 0])):
        ux, uy = np.cos(theta[m]), np.sin(theta[m])  # M's axis as displayed (y up)
        dx, dy = x[t] - x[m], -(y[t] - y[m])
        left = ux * dy - uy * dx > 0
        phi = (np.degrees(theta[t] - theta[m]) + 90.0) % 180.0 - 90.0
        ok = (left & (phi > 0)) | (~left & (phi < 0))
        candidates.append(np.stack([m[ok], t[ok]], axis=1))
    cand = np.concatenate(candidates)
    if not len(cand):
        return pair
    dist = np.hypot(x[cand[:, 0]] - x[cand[:, 1]], y[cand[:, 0]] - y[cand[:, 1]])
    order = np.lexsort([cand[:, 1], cand[:, 0], dist])  # nearest first; ties by index
    next_id = 0
    for k in order.tolist():
        m, t = cand[k]
        if pair[m] < 0 and pair[t] < 0:
            pair[m] = pair[t] = next_id
            next_id += 1
    return pair


def vectorize_units(labels, lab, mapping):
    """Vectorize unions of segments: ``mapping[segment]`` = unit id 0..k-1, or -1 to leave out.

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, section 3.5 (connecting
    segments).
    """
    k = int(mapping.max()) + 1 if len(mapping) and mapping.max() >= 0 else 0
    unit_of = np.where(mapping >= 0, mapping, k)
    # vectorize() needs every label used: compact the units' ids (every segment is in labels), then put the
    # units back in order
    used = np.unique(unit_of)
    compact = np.searchsorted(used, unit_of)[labels]
    header, rec = vectorize(compact, lab)
    keep = used < k
    return header, rec[keep], used[keep]
