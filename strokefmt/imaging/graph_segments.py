"""Felzenszwalb and Huttenlocher's graph-based segmentation, as scikit-image's ``felzenszwalb`` computes it:
the same labels, on the compiled kernels (csrc/felzenszwalb.c), without loading scikit-image's segmentation
(tests/test_segmentation_kernels.py holds the two equal)."""

from __future__ import annotations

import numpy as np


def felzenszwalb(image: np.ndarray, scale: float = 1.0, sigma: float = 0.8, min_size: int = 20) -> np.ndarray:
    """Segment labels (h, w), 0 .. n-1 in the order of each segment's first pixel, of an (h, w, channels) image.

    The image is smoothed by a Gaussian of ``sigma`` (float64, mode reflect), its 8-connected edges are
    weighted by the colour distance and taken lightest first (numpy's argsort, whose order of ties the
    result follows, as scikit-image's does), and components merge while an edge is lighter than both
    components' inner cost plus ``scale`` / 255 over their size; components under ``min_size`` pixels then
    join their neighbours.

    References
    ----------
    Felzenszwalb and Huttenlocher, "Efficient graph-based image segmentation", IJCV 59(2), 2004; Guo et al.,
    "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Brush library construction".
    """
    from scipy import ndimage

    from strokefmt.kernels import _native

    img = np.atleast_3d(np.asarray(image, np.float64))
    h, w, channels = img.shape
    smooth = np.ascontiguousarray(ndimage.gaussian_filter(img, (sigma, sigma, 0), mode="reflect", truncate=4.0))
    costs = np.empty(_edge_count(h, w))
    _native.felzenszwalb_costs(smooth, h, w, channels, costs)
    order = np.ascontiguousarray(np.argsort(costs), np.int64)
    labels = np.empty((h, w), np.int64)
    _native.felzenszwalb_labels(costs, order, h, w, float(scale) / 255.0, int(min_size), labels)
    return labels


def _edge_count(h: int, w: int) -> int:
    return h * (w - 1) + (h - 1) * w + 2 * (h - 1) * (w - 1)
