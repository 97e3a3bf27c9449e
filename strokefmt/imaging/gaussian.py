"""Gaussian blurs and box means in scipy.ndimage's arithmetic on the compiled kernels (csrc/gauss32.c, box.c):
the same floats as ``scipy.ndimage.gaussian_filter`` (tests/test_segmentation_kernels.py holds them equal),
both passes in one sweep on every core; and scikit-image's anti-aliased ``resize`` on top of it."""

from __future__ import annotations

import numpy as np

#: scipy's default: the kernel reaches 4 standard deviations.
TRUNCATE = 4.0


def gaussian_weights(sigma: float) -> np.ndarray:
    """scipy.ndimage's Gaussian kernel for ``sigma``, centre first, then outwards: its response to an impulse,
    which is the weights themselves to the bit (each tap is 1.0 times its weight)."""
    from scipy.ndimage import gaussian_filter1d

    radius = int(TRUNCATE * float(sigma) + 0.5)
    impulse = np.zeros(2 * radius + 1)
    impulse[radius] = 1.0
    kernel = gaussian_filter1d(impulse, float(sigma), mode="constant", truncate=TRUNCATE)
    return np.ascontiguousarray(kernel[radius:])


def gaussian_plane(plane: np.ndarray, sigma, mode: str = "reflect", rows: np.ndarray | None = None) -> np.ndarray:
    """``scipy.ndimage.gaussian_filter(plane, sigma, mode=mode)`` of a float32 (h, w) plane; ``sigma`` one number
    or (rows, columns); ``mode`` ``reflect`` or ``mirror``; only the ``rows`` (h booleans) given, the others 0."""
    from strokefmt.kernels import _native, threads

    if mode not in ("reflect", "mirror"):
        raise ValueError(f"mode {mode!r}: reflect or mirror")
    src = np.ascontiguousarray(plane, np.float32)
    sy, sx = (float(sigma), float(sigma)) if np.isscalar(sigma) else (float(sigma[0]), float(sigma[1]))
    wy = gaussian_weights(sy) if sy > 1e-15 else np.ones(1)
    wx = gaussian_weights(sx) if sx > 1e-15 else np.ones(1)
    out = np.empty_like(src)
    wanted = None if rows is None else np.ascontiguousarray(rows, np.uint8)
    _native.gaussian_plane(src, out, *src.shape, wy, len(wy) - 1, wx, len(wx) - 1, mode == "mirror", threads(),
                           wanted)
    return out


def box_plane(plane: np.ndarray, size: int, mode: str = "mirror") -> np.ndarray:
    """``scipy.ndimage.uniform_filter(plane, size, mode=mode)`` of a float32 (mode ``mirror``) or float64 (mode
    ``mirror`` or ``reflect``) (h, w) plane (scipy 1.17's running sums), compiled (csrc/box.c)."""
    from strokefmt.kernels import _native, threads

    is_double = np.asarray(plane).dtype == np.float64
    if mode not in ("mirror", "reflect") or (mode == "reflect" and not is_double):
        raise ValueError(f"mode {mode!r}: mirror, or reflect of a float64 plane")
    src = np.ascontiguousarray(plane, np.float64 if is_double else np.float32)
    if int(size) == 1:
        return src.copy()  # scipy leaves an axis of size 1 as it is (a running sum of one would round)
    out = np.empty_like(src)
    _native.box_plane(src, out, *src.shape, int(size), threads(), is_double, mode == "mirror")
    return out


def resize_down(image: np.ndarray, shape) -> np.ndarray:
    """scikit-image's ``resize(image, shape, anti_aliasing=True)`` (order 1, mode ``reflect``) of a float32
    plane (h, w) or image (h, w, channels), its blur on the compiled kernels: the Gaussian of sigma
    (factor - 1) / 2 where it shrinks, scipy's zoom, and the output clipped to the input's range.  A channel
    at a time: scikit-image's zoom leaves the channels as they are (their coordinates fall on them exactly)."""
    src = np.ascontiguousarray(image, np.float32)
    if src.ndim == 3:
        out = np.stack([_resized(src[..., c], shape[:2]) for c in range(src.shape[2])], axis=-1)
    else:
        out = _resized(src, shape)
    return np.clip(out, src.min(), src.max(), out=out)


def _resized(plane, shape):
    """The blur and zoom of :func:`resize_down`, unclipped: the blur made only on the rows the zoom reads."""
    from scipy import ndimage

    factors = np.divide(plane.shape, shape)
    read = _rows_read(plane.shape[0], shape[0])
    filtered = gaussian_plane(plane, np.maximum(0, (factors - 1) / 2), "mirror", rows=read)
    return ndimage.zoom(filtered, [1 / f for f in factors], order=1, mode="mirror", cval=0.0, grid_mode=True)


def _rows_read(rows: int, out_rows: int) -> np.ndarray:
    """The rows of a ``rows``-row plane an order-1 zoom to ``out_rows`` rows (grid mode) reads, with a row of
    margin on either side: output row i samples at (i + 1/2) rows / out_rows - 1/2, from the two rows about it."""
    at = (np.arange(out_rows) + 0.5) * (rows / out_rows) - 0.5
    base = np.floor(at).astype(np.int64)
    wanted = np.zeros(rows, bool)
    for step in (-1, 0, 1, 2):
        index = base + step
        index = np.where(index < 0, -index, index)  # the mirror a zoom in mode mirror reads past the edges
        index = np.where(index > rows - 1, 2 * (rows - 1) - index, index)
        wanted[np.clip(index, 0, rows - 1)] = True
    return wanted
