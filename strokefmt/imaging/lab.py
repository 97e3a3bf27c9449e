"""CIE L*a*b* (D65) of images: the one home of the conversion the methods analyse photos and paintings in.

It is scikit-image's ``rgb2lab`` formula (sRGB in [0, 1], D65, the 2° observer), computed by the compiled
kernels (strokefmt/kernels/csrc/lab.c) in double on every core, float32 out where the image is float32;
tests/test_segmentation_kernels.py holds it to scikit-image's within 1e-9 (float64).  Stroke colours of a ``lab`` stream are
converted by the format's own rule (strokefmt.format.colorspace), which tests/test_format.py holds to within
0.005 of this one.
"""

from __future__ import annotations

import numpy as np


def image_lab(rgb: np.ndarray) -> np.ndarray:
    """L*a*b* of an sRGB image (..., 3), float32 for a float32 image, else float64."""
    from strokefmt.kernels import _native, threads

    rgb = np.asarray(rgb)
    if rgb.shape[-1:] != (3,):
        raise ValueError(f"an sRGB image has 3 channels in its last axis, not shape {rgb.shape}")
    dtype = np.float32 if rgb.dtype == np.float32 else np.float64
    src = np.ascontiguousarray(rgb, dtype)
    out = np.empty(src.shape, dtype)
    _native.lab(src, out, src.size // 3, dtype == np.float64, threads())
    return out
