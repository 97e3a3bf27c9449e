"""Compiled per-pixel conversions for video frames (numba)."""

import numba
import numpy as np


@numba.njit(cache=True, parallel=True)
def to_rgb8(premultiplied, linear, out):
    """Premultiplied RGBA floats to 8-bit sRGB over black, row by row on every core."""
    h, w = premultiplied.shape[:2]
    for y in numba.prange(h):
        for x in range(w):
            a = premultiplied[y, x, 3]
            alpha = min(max(a, np.float32(0.0)), np.float32(1.0))
            for c in range(3):
                v = premultiplied[y, x, c] / max(a, np.float32(1e-12)) if a > 0 else np.float32(0.0)
                if linear:
                    v = min(max(v, np.float32(0.0)), np.float32(1.0))
                    if v <= 0.0031308:
                        v = v * np.float32(12.92)
                    else:
                        v = np.float32(1.055) * v ** np.float32(1 / 2.4) - np.float32(0.055)
                v = min(max(v, np.float32(0.0)), np.float32(1.0))
                out[y, x, c] = np.uint8(np.round(v * alpha * np.float32(255)))
