"""The guided filter (He, Sun and Tang, "Guided Image Filtering", ECCV 2010 / TPAMI 2013): an edge-aware
smoothing that follows the edges of a guide image, in time linear in the pixels (box filters only).

Where the guide is flat the output is the box-filtered source; across the guide's edges it does not blur,
and unlike a bilateral filter it makes no halos or gradient reversals at them.
"""

from __future__ import annotations

import numpy as np


def _box(a: np.ndarray, radius: int) -> np.ndarray:
    """``scipy.ndimage.uniform_filter`` over (2 radius + 1)^2 windows of each plane, mode reflect (compiled)."""
    from strokefmt.imaging.gaussian import box_plane

    size = 2 * radius + 1
    if a.ndim == 2:
        return box_plane(a, size, "reflect")
    return np.stack([box_plane(a[..., c], size, "reflect") for c in range(a.shape[2])], axis=-1)


class GuidedFilter:
    """The guided filter of one grey ``guide`` (h, w), over windows of ``radius`` pixels; ``eps`` (in the
    guide's units squared) is the variance below which the guide counts as flat.  Made once, it smooths
    any number of sources along the same guide (the guide's own means are its first step).

    References
    ----------
    He, Sun and Tang, "Guided Image Filtering", ECCV 2010 / TPAMI 2013, Algorithm 1.
    """

    def __init__(self, guide: np.ndarray, radius: int, eps: float):
        self.g, self.radius, self.eps = np.asarray(guide, np.float64), radius, eps
        self.mean_g = _box(self.g, radius)
        self.var_g = _box(self.g * self.g, radius) - self.mean_g ** 2

    def __call__(self, source: np.ndarray) -> np.ndarray:
        """``source`` (h, w) or (h, w, c) smoothed along the guide's edges."""
        g, radius = self.g, self.radius
        p = np.asarray(source, np.float64)
        expand = (lambda a: a[..., None]) if p.ndim == 3 else (lambda a: a)
        mean_p = _box(p, radius)
        cov = _box(expand(g) * p, radius) - expand(self.mean_g) * mean_p
        a = cov / (expand(self.var_g) + self.eps)
        b = mean_p - a * expand(self.mean_g)
        return _box(a, radius) * expand(g) + _box(b, radius)

