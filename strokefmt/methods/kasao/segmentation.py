"""Segmentation in CIE L*a*b* by a divided (local) K-means.

Kasao and Miyata segment with a "divided K-means" over colour and position
with texture directionality [their ref. 9].  SLIC (Achanta et al. 2012) is
a divided K-means: the image is divided into a grid of cells, and each
cluster centre competes only for the pixels of its neighbourhood, in a
joint space of L*a*b* colour and position weighted by ``compactness``.  The
texture directionality term of ref. 9 is not in SLIC (strokefmt/imaging/slic.py); edges enter through
the colour distance (and an optional pre-blur, ``sigma``).  The default
compactness, 5, is lower than scikit-image's 10: segments then follow edges
closely enough that the merging keeps a face apart from the background around
it (with 10, at Ta = 150, the two merged into one area).
"""

from __future__ import annotations

import numpy as np

from strokefmt.format.errors import StrokeError

#: Default pixels per segment, and the most segments by default: a bigger photo
#: gets bigger segments, so it paints the same picture (the paper's 449 x 581
#: portrait has about 4000 segments of 60 pixels).
PIXELS_PER_SEGMENT = 60
MAX_SEGMENTS = 4000


def segment(rgb: np.ndarray, *, n_segments: int | None = None, compactness: float = 5.0, sigma: float = 0.5):
    """Labels (h, w) 0..n-1 and the L*a*b* image of an sRGB image (h, w, 3 in [0, 1]).

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, section 3.2 (image
    segmentation).
    """
    from strokefmt.imaging.lab import image_lab
    from strokefmt.imaging.slic import slic_lab

    img = np.asarray(rgb, np.float64)[..., :3]
    h, w = img.shape[:2]
    if h < 2 or w < 2:
        raise StrokeError("usage", f"image of {w} x {h} pixels is too small to segment (need 2 x 2)")
    n = n_segments or max(1, min(h * w // PIXELS_PER_SEGMENT, MAX_SEGMENTS))
    lab = image_lab(img)
    # SLIC segments the image stretched to fill [0, 1] (as scikit-image's slic does), in L*a*b*: colour
    # weighs the same in a dark photo as in a bright one
    low, high = float(img.min()), float(img.max())
    stretched = lab if (low, high) == (0.0, 1.0) else image_lab((img - low) / (high - low if high > low else 1.0))
    return slic_lab(stretched, n, compactness=compactness, sigma=sigma), lab
