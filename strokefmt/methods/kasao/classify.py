"""Classification of segments by merging (Kasao and Miyata, section 3.4).

* type 1, edges: segments with F_j > 0.95 are not merged.
* type 2, large homogeneous areas: at the n-th merging, segments whose colour
  differs by at most n Tc from a neighbour are merged, recursively (the
  connected components of the neighbour graph with edges of colour
  difference <= n Tc); a merged area is fixed as type 2 when
  (c1) it grew by less than 10 % since the (n-1)-th merging (the adaptive
  condition; it can be switched off) and (c2) it holds more than 1/(60 n)
  of all segments.  Tc = (C_max - C_min) / Ta (Equation 3), C_max and C_min
  the colours of the brightest and darkest pixels, their difference the
  L*a*b* distance; Ta = 80 by default.
* type 3, highly contrastive areas: a merged area of fewer than 5 segments
  that did not change since the previous merging and differs from every
  neighbour by more than 10 Tc.

Readings: "the number of segments ... in the previous iteration" of a merged
area is that of the largest area of the previous merging inside it; colour
differences are the L*a*b* distances of the segments' mean colours (for
type 3, of the merged area's pixel-weighted mean against its neighbours').
Segments still unfixed after ``max_level`` mergings stay class 0.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from strokefmt.imaging.regions import adjacency

EDGE, HOMOGENEOUS, CONTRAST = 1, 2, 3


@dataclass
class ClassifyOptions:
    """Parameters of section 3.4 (defaults: the paper's).

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, section 3.4 (segment
    classification by merging), Equation 3.
    """

    ta: float = 80.0
    adaptive: bool = True
    edge_thinness: float = 0.95
    max_level: int = 30


def colour_threshold(lab: np.ndarray, ta: float) -> float:
    """Tc of Equation 3 from the brightest and darkest pixels of the image.

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, section 3.4 (segment
    classification by merging), Equation 3.
    """
    flat = lab.reshape(-1, 3)
    brightest, darkest = flat[np.argmax(flat[:, 0])], flat[np.argmin(flat[:, 0])]
    return float(np.linalg.norm(brightest - darkest)) / ta


def classify(labels: np.ndarray, lab: np.ndarray, strokes: np.ndarray, options: ClassifyOptions | None = None):
    """``(class, level, group)`` arrays, one value per segment (stroke).

    Parameters
    ----------
    labels : (h, w) segment labels 0 .. n-1
    lab : (h, w, 3) the image in L*a*b*
    strokes : the vectorized segments (vectorize.vectorize), for colour, thinness, area

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, section 3.4 (segment
    classification by merging), Equation 3.
    """
    options = ClassifyOptions() if options is None else options
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    n = len(strokes)
    colour = np.stack([strokes["r"], strokes["g"], strokes["b"]], axis=1).astype(np.float64)
    area = strokes["area"].astype(np.float64)
    pairs = adjacency(labels, n)
    diff = np.linalg.norm(colour[pairs[:, 0]] - colour[pairs[:, 1]], axis=1) if len(pairs) else np.zeros(0)
    tc = colour_threshold(lab, options.ta)
    klass = np.zeros(n, np.uint8)
    level = np.zeros(n, np.uint16)
    group = np.full(n, -1, np.int32)
    klass[strokes["thinness"] > options.edge_thinness] = EDGE
    fixed = klass != 0
    previous_size = np.ones(n)  # size of the merged area each segment was in, one merging ago
    next_group = 0
    for lvl in range(1, options.max_level + 1):
        free = ~fixed
        if not free.any():
            break
        keep = free[pairs[:, 0]] & free[pairs[:, 1]] & (diff <= lvl * tc) if len(pairs) else np.zeros(0, bool)
        e = pairs[keep]
        graph = coo_matrix((np.ones(len(e)), (e[:, 0], e[:, 1])), shape=(n, n))
        _, comp = connected_components(graph, directed=False)
        sizes = np.bincount(comp, minlength=n).astype(np.float64)
        size = sizes[comp]
        # the largest area of the previous merging inside each area of this one
        prev_in = np.zeros(n)
        np.maximum.at(prev_in, comp, np.where(free, previous_size, 0))
        grew = (size - prev_in[comp]) / np.maximum(prev_in[comp], 1)
        c1 = grew < 0.1 if options.adaptive else np.ones(n, bool)
        c2 = size / n > 1.0 / (60 * lvl)
        homogeneous = free & c1 & c2
        # type 3: small, unchanged, and far in colour from every neighbour
        small = free & (size < 5) & (size == prev_in[comp]) & ~homogeneous
        contrast = np.zeros(n, bool)
        if small.any() and len(pairs):
            comp_colour = np.zeros((n, 3))
            comp_area = np.zeros(n)
            np.add.at(comp_colour, comp, colour * area[:, None])
            np.add.at(comp_area, comp, area)
            comp_colour /= np.maximum(comp_area, 1)[:, None]
            outside = comp[pairs[:, 0]] != comp[pairs[:, 1]]
            nearest = np.full(n, np.inf)
            for s, t in ((0, 1), (1, 0)):
                a, b = pairs[outside, s], pairs[outside, t]
                d = np.linalg.norm(comp_colour[comp[a]] - colour[b], axis=1)
                np.minimum.at(nearest, comp[a], d)
            contrast = small & (nearest[comp] > 10 * tc) & np.isfinite(nearest[comp])
        for mask, kind in ((homogeneous, HOMOGENEOUS), (contrast, CONTRAST)):
            if mask.any():
                ids, inverse = np.unique(comp[mask], return_inverse=True)
                klass[mask] = kind
                level[mask] = lvl
                group[mask] = next_group + inverse
                next_group += len(ids)
                fixed |= mask
        previous_size = size
    return klass, level, group
