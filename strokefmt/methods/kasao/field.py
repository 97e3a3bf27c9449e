"""The Van Gogh flow (Kasao and Miyata 4.4.1) as a direction at every pixel, for strokes longer than a segment.

The flow (strokefmt.methods.kasao.style_operators.flow) turns each segment's direction towards its most conspicuous
neighbours; one curved segment can bend only so far, while the paper's Figure 12 (e) shows strokes that run
over many segments, along the contour of the head and swirling in the background.  So the flowed directions
are spread into a field: each stroke casts its direction as a doubled-angle vector (a line has no sign),
weighted by how conspicuous it is (thinness) and how large, and a Gaussian as wide as the segments' spacing
blends them.  Near the photo's edges the field follows the edge itself (the tangent of the structure tensor),
so strokes run along contours as in the paper's portraits.
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage

#: How strongly the edges' tangents hold the field where the photo's edges are strongest.
EDGE_HOLD = 2.0


def _doubled(direction_degrees: np.ndarray) -> np.ndarray:
    """(cos 2θ, sin 2θ) of directions θ (degrees counter-clockwise as displayed)."""
    t = np.radians(np.asarray(direction_degrees, np.float64))
    return np.stack([np.cos(2 * t), np.sin(2 * t)], axis=-1)


def splatted(strokes, width: int, height: int) -> np.ndarray:
    """The strokes' doubled-angle directions, weighted by (0.2 + F) sqrt(area), blended by a Gaussian of the
    segments' mean spacing: (h, w, 2), of length up to 1 where the strokes agree.

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, section 4.4.1.
    """
    weight = (0.2 + strokes["thinness"].astype(np.float64)) * np.sqrt(np.maximum(strokes["area"], 1.0))
    acc = np.zeros((height, width, 3))
    xi = np.clip(strokes["x"].astype(np.int64), 0, width - 1)
    yi = np.clip(strokes["y"].astype(np.int64), 0, height - 1)
    vec = _doubled(strokes["direction"]) * weight[:, None]
    for k in range(2):
        np.add.at(acc[..., k], (yi, xi), vec[:, k])
    np.add.at(acc[..., 2], (yi, xi), weight)
    sigma = np.sqrt(width * height / max(len(strokes), 1))
    acc = ndimage.gaussian_filter(acc, (sigma, sigma, 0))
    return acc[..., :2] / np.maximum(acc[..., 2:], 1e-12)


def edge_tangents(luminance: np.ndarray, sigma: float = 2.0):
    """The doubled-angle tangent of the photo's edges (h, w, 2, unit) and how strong each edge is in [0, 1]
    (the structure tensor's anisotropy over its 90th percentile).

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, section 4.4.1 ("curved
    brushstrokes along the contour").
    """
    smooth = ndimage.gaussian_filter(luminance, 1.0)
    gx, gy = ndimage.sobel(smooth, axis=1), ndimage.sobel(smooth, axis=0)
    jxx, jyy, jxy = (ndimage.gaussian_filter(a, sigma) for a in (gx * gx, gy * gy, gx * gy))
    # the gradient's doubled angle as displayed (y up) is (jxx - jyy, -2 jxy); the tangent is its opposite
    tangent = np.stack([jyy - jxx, 2 * jxy], axis=-1)
    energy = np.hypot(tangent[..., 0], tangent[..., 1])
    scale = max(float(np.percentile(energy, 90)), 1e-12)
    return tangent / np.maximum(energy, 1e-12)[..., None], np.clip(energy / scale, 0, 1)


def flow_field(strokes, luminance: np.ndarray) -> np.ndarray:
    """The direction to paint along at every pixel: (h, w, 2) unit canvas vectors (x right, y down), from the
    flowed ``strokes`` and the photo's ``luminance`` (h, w).

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, section 4.4.1.
    """
    h, w = luminance.shape
    tangent, strength = edge_tangents(luminance)
    blended = splatted(strokes, w, h) + EDGE_HOLD * strength[..., None] * tangent
    phi = 0.5 * np.arctan2(blended[..., 1], blended[..., 0])
    return np.stack([np.cos(phi), -np.sin(phi)], axis=-1)
