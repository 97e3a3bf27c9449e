"""How true a painting is to its photo: the measures the painters' styles are held to.

- the mean colour error ΔE (CIE76: Euclidean distance in CIE L*a*b*, D65) between painting and photo;
- the mean L* of the photo's dark areas (L* < 25) in the photo and in the painting: shading must not turn a
  dark area light;
- the fraction of hairline pixels: a line one or two pixels wide of a colour far from both sides, which
  themselves are alike (the cracks that needle-like strokes leave).
"""

from __future__ import annotations

import numpy as np

#: L* below which an area of the photo is dark.
DARK = 25.0
#: ΔE that makes a pixel stand out from a side, and ΔE within which the two sides are alike.
HAIRLINE_CONTRAST, HAIRLINE_SIDES = 25.0, 10.0


def lab(rgb: np.ndarray) -> np.ndarray:
    """CIE L*a*b* (D65) of sRGB values in [0, 1]."""
    from strokefmt.imaging.lab import image_lab
    return image_lab(np.clip(np.asarray(rgb, np.float64)[..., :3], 0, 1))


def _same_size(painting: np.ndarray, photo: np.ndarray) -> np.ndarray:
    if painting.shape[:2] == photo.shape[:2]:
        return painting
    from skimage.transform import resize
    return resize(painting, photo.shape[:2] + painting.shape[2:], anti_aliasing=True)


def delta_e(photo: np.ndarray, painting: np.ndarray) -> float:
    """Mean ΔE (CIE76) between ``painting`` and ``photo`` (sRGB in [0, 1]; the painting resized to the photo)."""
    return float(np.linalg.norm(lab(_same_size(painting, photo)) - lab(photo), axis=-1).mean())


def dark_lightness(photo: np.ndarray, painting: np.ndarray) -> tuple:
    """(mean L* of the photo's dark areas, mean L* of the painting there, the fraction of the photo that is
    dark); the first two are NaN when nothing is dark."""
    photo_l, painting_l = lab(photo)[..., 0], lab(_same_size(painting, photo))[..., 0]
    dark = photo_l < DARK
    if not dark.any():
        return float("nan"), float("nan"), 0.0
    return float(photo_l[dark].mean()), float(painting_l[dark].mean()), float(dark.mean())


def hairline_fraction(painting: np.ndarray) -> float:
    """The fraction of pixels on a hairline: unlike both pixels two steps away across it (horizontally or
    vertically) by more than HAIRLINE_CONTRAST, while those two are alike within HAIRLINE_SIDES."""
    L = lab(painting)
    found = np.zeros(L.shape[:2], bool)
    for axis in (0, 1):
        before, after = np.roll(L, 2, axis=axis), np.roll(L, -2, axis=axis)
        far = (np.linalg.norm(L - before, axis=-1) > HAIRLINE_CONTRAST) & (
            np.linalg.norm(L - after, axis=-1) > HAIRLINE_CONTRAST)
        alike = np.linalg.norm(before - after, axis=-1) < HAIRLINE_SIDES
        hit = far & alike
        edge = [slice(None)] * 2
        edge[axis] = slice(2, -2)  # the rolled rows or columns wrap around: not measured
        inner = np.zeros_like(hit)
        inner[tuple(edge)] = hit[tuple(edge)]
        found |= inner
    return float(found.mean())
