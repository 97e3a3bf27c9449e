"""SLIC superpixels (Achanta et al. 2012) on the compiled kernels (strokefmt/kernels/csrc/slic.c).

The algorithm is scikit-image's ``slic`` with ``convert2lab=True, enforce_connectivity=True, start_label=0``
and no mask, given the image's L*a*b* instead of converting it: the same grid of centres, windows of two grid
steps, distance, ten iterations and connectivity pass, so the same labels for the same colour planes
(tests/test_segmentation_kernels.py holds them equal).  It runs on every core and keeps no per-pixel arrays beyond the planes,
the labels and one distance.
"""

from __future__ import annotations

import numpy as np

#: scikit-image's bounds on a connected piece: under MIN_SIZE_FACTOR of a segment's share of the pixels it
#: joins a neighbour, and the search stops at MAX_SIZE_FACTOR of it.
MIN_SIZE_FACTOR = 0.5
MAX_SIZE_FACTOR = 3.0


def slic_lab(lab: np.ndarray, n_segments: int, *, compactness: float = 10.0, sigma: float = 0.0) -> np.ndarray:
    """Labels (h, w) int64, 0 .. k-1, of the superpixels of an L*a*b* image (h, w, 3).

    ``lab`` is the L*a*b* of the image scikit-image would segment: its sRGB scaled to fill [0, 1].

    References
    ----------
    Achanta et al., "SLIC Superpixels Compared to State-of-the-art Superpixel Methods", IEEE TPAMI 34(11),
    2012, Algorithm 1.
    """
    from strokefmt.kernels import _native, threads

    h, w = lab.shape[:2]
    planes = _smoothed_planes(lab, sigma, 1.0 / compactness)
    centres, step = _grid_centres(h, w, n_segments)
    n = len(centres)
    step_y, step_x = _grid_steps(h, w, n)
    seg = np.zeros((n, 5), np.float64)
    seg[:, :2] = centres
    labels = np.empty((h, w), np.int64)
    spatial_weight = 1.0 / float(np.float32(step) * np.float32(step))
    _native.slic(planes, seg, labels, np.empty((h, w)), h, w, n, step_y, step_x, spatial_weight, threads())
    segment_size = h * w / n
    connected = np.empty_like(labels)
    _native.slic_connect(labels, connected, h, w, int(MIN_SIZE_FACTOR * segment_size),
                         int(MAX_SIZE_FACTOR * segment_size))
    return connected


def _smoothed_planes(lab, sigma, scale):
    """The three colour planes (3, h, w) float64, blurred as scikit-image blurs its (1, h, w, 3) image (scipy's
    gaussian_filter over the first three axes, truncated at 4 sigma), times ``scale``."""
    from strokefmt.imaging.gaussian import gaussian_weights
    from strokefmt.kernels import _native, threads

    lab = np.ascontiguousarray(lab, np.float64)
    h, w = lab.shape[:2]
    if not sigma > 0:
        return np.ascontiguousarray(np.moveaxis(lab, -1, 0)) * scale
    weights = gaussian_weights(float(sigma))
    planes = np.empty((3, h, w))
    _native.blur_planes(lab, planes, h, w, weights, len(weights) - 1, float(scale), threads())
    return planes


def _grid_centres(h, w, n_segments):
    """The first centres, (y, x) on scikit-image's regular grid, in raster order, and its largest step."""
    from skimage.util import regular_grid

    slices = regular_grid((1, h, w), n_segments)
    ys = np.arange(h)[slices[1]]
    xs = np.arange(w)[slices[2]]
    centres = np.stack(np.meshgrid(ys, xs, indexing="ij"), axis=-1).reshape(-1, 2).astype(np.float64)
    step = max(float(s.step) if s.step is not None else 1.0 for s in slices)
    return centres, step


def _grid_steps(h, w, n):
    """The window steps (y, x) scikit-image takes from a grid of the centres' own count."""
    from skimage.util import regular_grid

    slices = regular_grid((1, h, w), n)
    return tuple(int(s.step if s.step is not None else 1) for s in slices[1:])

