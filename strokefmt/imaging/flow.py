"""Optical flow by iterative Lucas-Kanade, coarse to fine (Le Besnerais and Champagnat 2005; Plyer et al.
2016): scikit-image's ``optical_flow_ilk`` (uniform window, no prefilter), its pyramid, warps and window sums,
with each pixel's 2 x 2 system solved in closed form, all pixels at once, where scikit-image calls LAPACK's
``solve`` and ``det`` on a million tiny matrices (a third of a painted video's time).  The flows agree with
scikit-image's within 1e-3 pixel (the two solve a nearly singular window with other roundings;
tests/test_video2strokes.py).
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage


def _pyramid(image, downscale: float = 2.0, levels: int = 10, min_size: int = 16) -> list:
    from skimage.transform import pyramid_reduce

    pyramid = [image]
    while len(pyramid) < levels and min(pyramid[-1].shape) > downscale * min_size:
        pyramid.append(pyramid_reduce(pyramid[-1], downscale, channel_axis=None))
    return pyramid[::-1]


def _resized(flow, shape):
    """The flow at ``shape``, its values scaled to the new resolution (nearest neighbour, as scikit-image)."""
    scale = [n / o for n, o in zip(shape, flow.shape[1:])]
    factor = np.array(scale, dtype=flow.dtype)[:, None, None]
    return factor * ndimage.zoom(flow, [1] + scale, order=0, mode="nearest", prefilter=False)


def _warped(moving, points):
    """scikit-image's ``warp(moving, points, mode="edge")``: scipy's order-1 map_coordinates in "nearest" mode
    (the compiled bilinear samples, the same floats) clipped to the image's range."""
    from strokefmt.kernels import _native, threads

    if moving.dtype != np.float32:
        from skimage.transform import warp
        return warp(moving, points, mode="edge")
    h, w = moving.shape
    rows, cols = (np.ascontiguousarray(p.ravel(), np.float64) for p in points)
    out = np.empty((h * w, 1), np.float32)
    _native.bilinear(np.ascontiguousarray(moving), h, w, 1, False, cols, rows, h * w, out, threads())
    return np.clip(out.reshape(h, w), moving.min(), moving.max())


def _window(a, size):
    """scipy's uniform_filter(a, size, mode="mirror"), compiled for float32 planes."""
    if a.dtype == np.float32 and a.ndim == 2:
        from strokefmt.imaging.gaussian import box_plane
        return box_plane(a, size)
    return ndimage.uniform_filter(a, size=(size, size), mode="mirror")


def _ilk(reference, moving, flow, radius: int, warps: int):
    """``warps`` warps of iterative Lucas-Kanade at one level: the compiled warp (csrc/ilk.c, the same floats)
    for float32 planes of at least 2 x 2, else numpy's."""
    h, w = reference.shape
    if reference.dtype != np.float32 or flow.dtype != np.float32 or min(h, w) < 2:
        return _ilk_numpy(reference, moving, flow, radius, warps)
    from strokefmt.kernels import _native, threads

    flow = np.array(flow, np.float32, order="C")  # (a copy: the warps update it in place)
    reference, moving = (np.ascontiguousarray(a, np.float32) for a in (reference, moving))
    cores = threads() if h * w >= 1 << 18 else 1  # (below a quarter megapixel, starting threads costs more)
    for _ in range(warps):
        _native.ilk_warp(reference, moving, flow, h, w, radius, cores)
    return flow


def _ilk_numpy(reference, moving, flow, radius: int, warps: int):
    size = 2 * radius + 1
    window = lambda a: _window(a, size)  # noqa: E731
    rows, cols = np.meshgrid(*[np.arange(n, dtype=reference.dtype) for n in reference.shape], indexing="ij",
                             sparse=True)
    for _ in range(warps):
        points = flow.copy()
        points[0] += rows
        points[1] += cols
        warped = _warped(moving, points)
        gr, gc = np.gradient(warped)
        error = gr * flow[0] + gc * flow[1] + reference - warped
        a00, a01, a11 = window(gr * gr), window(gr * gc), window(gc * gc)
        b0, b1 = window(gr * error), window(gc * error)
        det = a00 * a11 - a01 * a01
        solvable = np.abs(det) >= 1e-14  # badly conditioned windows get no flow, as scikit-image's
        safe = np.where(solvable, det, 1)
        flow = np.stack([np.where(solvable, (a11 * b0 - a01 * b1) / safe, 0),
                         np.where(solvable, (a00 * b1 - a01 * b0) / safe, 0)]).astype(reference.dtype)
    return flow


def optical_flow_ilk(reference: np.ndarray, moving: np.ndarray, *, radius: int = 7, warps: int = 10) -> np.ndarray:
    """(2, h, w) float32: the (row, column) displacement of each pixel of ``reference`` in ``moving``.

    References
    ----------
    Le Besnerais and Champagnat, "Dense optical flow by iterative local window registration", ICIP 2005;
    Plyer, Le Besnerais and Champagnat, "Massively parallel Lucas Kanade optical flow for real-time video
    processing applications", J. Real-Time Image Processing 11(4), 2016; Litwinowicz, "Processing Images and
    Video for an Impressionist Effect", SIGGRAPH 1997 (the strokes it moves).
    """
    levels = list(zip(_pyramid(np.asarray(reference, np.float32)), _pyramid(np.asarray(moving, np.float32))))
    flow = np.zeros((2,) + levels[0][0].shape, np.float32)
    flow = _ilk(*levels[0], flow, radius, warps)
    for first, second in levels[1:]:
        flow = _ilk(first, second, _resized(flow, first.shape), radius, warps)
    return flow
