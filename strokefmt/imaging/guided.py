"""The guided filter (He, Sun and Tang, "Guided Image Filtering", ECCV 2010 / TPAMI 2013): an edge-aware
smoothing that follows the edges of a guide image, in time linear in the pixels (box filters only).

Where the guide is flat the output is the box-filtered source; across the guide's edges it does not blur,
and unlike a bilateral filter it makes no halos or gradient reversals at them.
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage


def _box(a: np.ndarray, radius: int) -> np.ndarray:
    size = 2 * radius + 1
    return ndimage.uniform_filter(a, (size, size) + (1,) * (a.ndim - 2), mode="reflect")


def guided_filter(guide: np.ndarray, source: np.ndarray, radius: int, eps: float) -> np.ndarray:
    """``source`` (h, w) or (h, w, c) smoothed over windows of ``radius`` pixels, following the edges of the
    grey ``guide`` (h, w); ``eps`` (in the guide's units squared) is the variance below which the guide
    counts as flat."""
    g = np.asarray(guide, np.float64)
    p = np.asarray(source, np.float64)
    expand = (lambda a: a[..., None]) if p.ndim == 3 else (lambda a: a)
    mean_g = _box(g, radius)
    var_g = _box(g * g, radius) - mean_g ** 2
    mean_p = _box(p, radius)
    cov = _box(expand(g) * p, radius) - expand(mean_g) * mean_p
    a = cov / (expand(var_g) + eps)
    b = mean_p - a * expand(mean_g)
    return _box(a, radius) * expand(g) + _box(b, radius)
