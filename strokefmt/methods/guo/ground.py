"""The grounding layer (Guo et al., "Grounding layer synthesis").

For each region, a nearly textureless patch of the example painting (the
window of least gradient energy inside the example region of the same
class; low-passed when even that one has texture) is grown over the region
by patch-based texture synthesis: image quilting (Efros and Freeman 2001,
quilt.py).
"""

from __future__ import annotations

import numpy as np

from strokefmt.methods.guo.quilt import quilt


def flattest_patch(img, mask, size: int, *, flat: float = 0.02):
    """The ``size``-pixel square of ``img`` inside ``mask`` with the least texture (low-passed if textured).

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Grounding layer
    synthesis"; Efros and Freeman, "Image Quilting", SIGGRAPH 2001.
    """
    from scipy import ndimage

    h, w = img.shape[:2]
    size = int(max(4, min(size, h, w)))
    lum = img[..., :3].mean(axis=2)
    energy = ndimage.gaussian_gradient_magnitude(lum, 1.0)
    local = ndimage.uniform_filter(energy, size)
    inside = ndimage.uniform_filter(mask.astype(np.float64), size)
    half = size // 2
    valid = np.zeros((h, w), bool)
    valid[half:h - size + half + 1, half:w - size + half + 1] = True
    score = np.where(valid & (inside >= 0.95), local, np.inf)
    if not np.isfinite(score).any():
        score = np.where(valid, local + 10 * (1 - inside), np.inf)
    cy, cx = np.unravel_index(np.argmin(score), score.shape)
    y0, x0 = cy - half, cx - half
    patch = img[y0:y0 + size, x0:x0 + size, :3].astype(np.float64)
    if local[cy, cx] > flat:
        patch = ndimage.gaussian_filter(patch, (2, 2, 0), mode="reflect")
    return patch


def grounding(shape, regions, region_class, example, example_classes, *, patch: int = 48, block: int = 24,
              seed: int = 0):
    """The grounding layer (h, w, 3) of a photo of ``shape`` with ``regions`` mapped to example classes.

    Parameters
    ----------
    regions : (h, w) the photo's regions R_i
    region_class : (n,) the example class of each region
    example : (eh, ew, 3) the example painting, sRGB
    example_classes : (eh, ew) the example's class labels

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Grounding layer
    synthesis"; Efros and Freeman, "Image Quilting", SIGGRAPH 2001.
    """
    h, w = shape
    out = np.zeros((h, w, 3))
    samples = {}
    for r in range(int(regions.max()) + 1):
        ys, xs = np.nonzero(regions == r)
        if not len(ys):
            continue
        c = int(region_class[r])
        if c not in samples:
            samples[c] = flattest_patch(example, example_classes == c, patch)
        y0, y1, x0, x1 = ys.min(), ys.max() + 1, xs.min(), xs.max() + 1
        inside = regions[y0:y1, x0:x1] == r
        texture = quilt(samples[c], y1 - y0, x1 - x0, block=block, seed=seed + r, needed=inside)
        out[y0:y1, x0:x1][inside] = texture[inside]
    return np.clip(out, 0, 1)
