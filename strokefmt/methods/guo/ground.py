"""The grounding layer (Guo et al., "Grounding layer synthesis").

For each region, a nearly textureless patch of the example painting (the
window of least gradient energy inside the example region of the same
class; low-passed when even that one has texture) is grown over the region
by patch-based texture synthesis: image quilting (Efros and Freeman 2001)
with blocks chosen, among random candidates, for the least squared
difference over their overlap with what is already laid, joined along the
minimum-error boundary cut, the sample's mean laid flat and only its detail
quilted (the slow shading inside a patch is what showed the blocks'
rectangles in flat skies).
"""

from __future__ import annotations

import numba
import numpy as np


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


def quilt(sample, h: int, w: int, *, block: int | None = None, candidates: int = 24, seed: int = 0,
          needed=None):
    """An (h, w, 3) texture grown from ``sample`` by image quilting with minimum-error boundary cuts.

    The sample's mean colour is laid flat and only its detail (the sample less its blur at a quarter of a
    block) is quilted: a nearly flat ground still has slow shading across a patch, and blocks of it side by
    side showed their rectangles in flat skies, whatever the seams.  Each block is the best of ``candidates``
    over its overlap with what is laid, and meets it along the cut of least squared difference (Efros and
    Freeman's dynamic programme), softened by a pixel.  With ``needed`` (h, w bool), blocks that cover none
    of it are not laid (a region's bounding box is mostly other regions).

    References
    ----------
    Guo et al., "Example based painting generation", J. Zhejiang Univ. SCIENCE A 7(7), 2006, "Grounding layer
    synthesis"; Efros and Freeman, "Image Quilting", SIGGRAPH 2001, section 2.1.
    """
    from scipy import ndimage

    rng = np.random.default_rng(seed)
    sample = np.asarray(sample, np.float64)
    sh, sw = sample.shape[:2]
    block = min(int(block or max(4, min(sh, sw) // 2)), sh, sw)
    overlap = max(2, block // 4)
    mean = sample.reshape(-1, 3).mean(axis=0)
    detail = sample - ndimage.gaussian_filter(sample, (block / 4, block / 4, 0), mode="reflect")
    out = np.zeros((h + block, w + block, 3))
    laid = np.zeros((h + block, w + block), bool)
    step = block - overlap
    iy, ix = np.mgrid[0:block, 0:block]
    for y in range(0, h, step):
        for x in range(0, w, step):
            if needed is not None and not needed[y:y + block, x:x + block].any():
                continue
            region, known = out[y:y + block, x:x + block], laid[y:y + block, x:x + block]
            ys, xs = rng.integers(0, sh - block + 1, candidates), rng.integers(0, sw - block + 1, candidates)
            # every candidate's overlap error at once: the same sums, in the same order, as one at a time
            windows = detail[ys[:, None, None] + iy, xs[:, None, None] + ix]
            costs = (((windows - region) ** 2).sum(axis=3) * known).sum(axis=(1, 2))
            k = int(np.argmin(costs)) if known.any() else 0
            piece = detail[ys[k]:ys[k] + block, xs[k]:xs[k] + block]
            keep = _cut_mask(((piece - region) ** 2).sum(axis=2), overlap, x > 0, y > 0) & known
            weight = ndimage.uniform_filter(np.where(keep, 0.0, 1.0), 3, mode="nearest")[..., None]
            weight = np.where(known[..., None], weight, 1.0)
            out[y:y + block, x:x + block] = weight * piece + (1 - weight) * region
            laid[y:y + block, x:x + block] = True
    return mean + out[:h, :w]


@numba.njit(cache=True)
def _min_cut(error: np.ndarray) -> np.ndarray:
    """For an (rows, cols) error, the column of the least-error path from top to bottom, one a row, each
    step moving at most one column (the minimum-error boundary cut; Efros and Freeman's dynamic programme,
    compiled: it ran 13,000 times a megapixel in Python loops)."""
    rows, cols = error.shape
    cost = error.copy()
    for r in range(1, rows):
        for c in range(cols):
            best = cost[r - 1, c]
            if c > 0 and cost[r - 1, c - 1] < best:
                best = cost[r - 1, c - 1]
            if c + 1 < cols and cost[r - 1, c + 1] < best:
                best = cost[r - 1, c + 1]
            cost[r, c] += best
    path = np.empty(rows, np.int64)
    path[-1] = np.argmin(cost[-1])
    for r in range(rows - 2, -1, -1):
        c = path[r + 1]
        lo, hi = max(0, c - 1), min(cols, c + 2)
        path[r] = lo + np.argmin(cost[r, lo:hi])
    return path


def _cut_mask(error: np.ndarray, overlap: int, left: bool, top: bool) -> np.ndarray:
    """Where a new block keeps what was laid before: left of the cut through its left overlap, above the cut
    through its top overlap."""
    n = error.shape[0]
    keep = np.zeros(error.shape, bool)
    cols = np.arange(error.shape[1])
    if left:
        path = _min_cut(error[:, :overlap])
        keep |= cols[None, :] < path[:, None]
    if top:
        path = _min_cut(np.ascontiguousarray(error[:overlap, :].T))
        keep |= np.arange(n)[:, None] < path[None, :]
    return keep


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
