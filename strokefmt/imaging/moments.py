"""Segment vectorization: the fields of Kasao and Miyata's Table 1.

For every segment j of a label image: its mean L*a*b* colour, pixel count N_j,
centroid (X_j, Y_j), the variances l1 >= l2 of its pixels along its principal
axes (a principal component analysis of their positions), the direction D_j
(Equation 2), the thinness F_j (Equation 1), and the curvature parts A, B, C:
the segment cut by the two lines perpendicular to its primary axis at
0.8 * sqrt(l1) from the centroid, with each part's centroid and pixel count.

Readings of the paper where its text is ambiguous (written down as the
guide asks):

* Equation 2, D_j = atan(-w2 / w1) / pi + 1/2, with (w1, w2) the x and y
  components of the primary axis in image coordinates (y down): atan(-w2/w1)
  is the axis's angle counter-clockwise as displayed, in (-90, 90) degrees,
  and D_j in (0, 1).  The stroke file's ``direction`` is that angle in
  degrees, 180 D_j - 90.
* "Part A so as to satisfy l_a > l_b": l_X is read as the length of part X
  along the primary axis; of the two end parts, A is the longer (ties: the
  one on the axis's positive side), C the other, B the middle.
* ``size`` (the stroke's length) is 4 sqrt(l1), the length of a uniform
  ellipse whose variance along its axis is l1; with the format's width rule
  (size sqrt((1 - F) / (1 + F))) the width is then 4 sqrt(l2).
"""

from __future__ import annotations

import numpy as np

from strokefmt.format.errors import StrokeError
from strokefmt.format.schema import Header, default_columns
from strokefmt.kernels import _native

#: Where the parts are cut: this many standard deviations from the centroid.
PART_CUT = 0.8
COLUMNS = ("thinness", "lambda1", "lambda2", "xa", "ya", "xb", "yb", "xc", "yc", "na", "nb", "nc", "area")


def vectorize(labels: np.ndarray, lab: np.ndarray):
    """Table 1 of every segment, as stroke records.

    Parameters
    ----------
    labels : (h, w) int array
        Segment of every pixel, 0 .. n-1 (every value used).
    lab : (h, w, 3) float array
        The image in CIE L*a*b*.

    Returns
    -------
    (Header, numpy structured array)
        One stroke per segment, in label order, canvas = the image in px,
        colour space ``lab``; columns: the core ones plus thinness (F_j,
        Eq. 1), lambda1, lambda2, the part centroids xa..yc, their pixel
        counts na..nc, and area (N_j).  ``direction`` is Eq. 2 in degrees;
        ``shape`` is ``legacy``.
    """
    labels = np.asarray(labels)
    h, w = labels.shape
    if lab.shape[:2] != (h, w):
        raise StrokeError("usage", f"labels {labels.shape} and image {lab.shape[:2]} differ in size")
    flat = np.ascontiguousarray(labels.ravel(), np.int64)
    if flat.min() < 0:
        raise StrokeError("usage", "labels must be >= 0")
    n = int(flat.max()) + 1
    sums = np.empty((n, 3))
    _native.label_sums(flat, h, w, sums, n)
    count = sums[:, 0]
    if (count == 0).any():
        raise StrokeError("usage", "labels must use every value from 0 to their maximum")
    cx, cy = sums[:, 1] / count, sums[:, 2] / count
    spread = np.empty((n, 6))
    _native.label_spread(flat, h, w, cx, cy, np.ascontiguousarray(lab[..., :3], np.float64), spread, n)
    sxx, syy, sxy = (spread[:, k] / count for k in range(3))
    # eigenvalues of the 2x2 covariance, l1 >= l2 (a one-pixel segment has the variance of a pixel, 1/12)
    sxx, syy = sxx + 1 / 12, syy + 1 / 12
    half_trace = (sxx + syy) / 2
    root = np.sqrt(((sxx - syy) / 2) ** 2 + sxy ** 2)
    l1, l2 = half_trace + root, np.maximum(half_trace - root, 0.0)
    # primary axis: angle of the eigenvector of l1, in image coordinates (y down)
    phi = 0.5 * np.arctan2(2 * sxy, sxx - syy)
    w1, w2 = np.cos(phi), np.sin(phi)
    thinness = (l1 - l2) / np.maximum(l1 + l2, 1e-12)  # Equation 1
    d = np.arctan(-w2 / np.where(np.abs(w1) < 1e-12, 1e-12, w1)) / np.pi + 0.5  # Equation 2
    direction = 180.0 * d - 90.0
    colour = spread[:, 3:] / count[:, None]

    px, py, pc, ia, ic = _curvature_parts(flat, (h, w), w1, w2, l1, cx, cy)
    rows = np.arange(n)

    header = Header(columns=default_columns(COLUMNS), width=w, height=h, colorspace="lab",
                    background=(100, 0, 0, 1))
    header.validate()
    rec = np.zeros(n, header.dtype)
    rec["x"], rec["y"] = cx, cy
    rec["r"], rec["g"], rec["b"] = np.clip(colour[:, 0], 0, 100), colour[:, 1], colour[:, 2]
    rec["a"] = 1
    rec["size"] = 4 * np.sqrt(l1)
    rec["direction"] = direction
    rec["shape"] = header.brush_index("legacy")
    rec["thinness"] = np.clip(thinness, 0, 1)
    rec["lambda1"], rec["lambda2"] = l1, l2
    rec["xa"], rec["ya"] = px[rows, ia], py[rows, ia]
    rec["xb"], rec["yb"] = px[:, 1], py[:, 1]
    rec["xc"], rec["yc"] = px[rows, ic], py[rows, ic]
    rec["na"], rec["nb"], rec["nc"] = pc[rows, ia], pc[:, 1], pc[rows, ic]
    rec["area"] = count
    return header, rec


def _curvature_parts(flat, shape, w1, w2, l1, cx, cy):
    """Parts A, B, C of every segment: cut by the lines across its primary axis (w1, w2) at PART_CUT sqrt(l1)
    from the centroid.  Returns the parts' centroids ``px``, ``py`` and counts ``pc`` (n, 3: positive end,
    middle, negative end) and which end is A (``ia``) and C (``ic``): A is the longer end along the axis."""
    n = len(cx)
    parts = np.empty((n, 3, 5))
    _native.label_parts(flat, *shape, cx, cy, w1, w2, PART_CUT * np.sqrt(l1), parts, n)
    pc = parts[..., 0]
    px, py = parts[..., 1] / np.maximum(pc, 1), parts[..., 2] / np.maximum(pc, 1)
    length = np.where(pc > 0, parts[..., 3] - parts[..., 4], 0.0)
    for k in range(3):  # an empty part sits at the centroid of the whole segment
        empty = pc[:, k] == 0
        px[empty, k], py[empty, k] = cx[empty], cy[empty]
    ia = np.where(length[:, 0] >= length[:, 2], 0, 2)
    return px, py, pc, ia, 2 - ia
