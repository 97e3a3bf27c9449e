"""CIE L*a*b* (D65) of images: the one home of the conversion the methods analyse photos and paintings in.

It is scikit-image's ``rgb2lab`` (sRGB in [0, 1], D65, the 2° observer), float32 in and out where the image
is float32.  Stroke colours of a ``lab`` stream are converted by the format's own rule
(strokefmt.format.colorspace), which tests/test_format.py holds to within 0.005 of this one.
"""

from __future__ import annotations

import numpy as np


def image_lab(rgb: np.ndarray) -> np.ndarray:
    """L*a*b* of an sRGB image (..., 3), in its float type."""
    from skimage.color import rgb2lab
    return rgb2lab(rgb)
