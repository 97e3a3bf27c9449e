"""Im2Oil's anchors: a probability map of detail, sampled and relaxed into a weighted centroidal Voronoi
tessellation, so anchors crowd where the photo has detail and the count is linear in 1/P.

References
----------
Tong et al., "Im2Oil", ACM MM 2022, section 3.1 (adaptive anchor sampling) and Im2Oil's voronoi_sampler.py.
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage

#: OpenCV's 5-tap Sobel: smoothing and derivative (cv2.Sobel with ksize=5).
SOBEL5_SMOOTH = np.array([1.0, 4.0, 6.0, 4.0, 1.0])
SOBEL5_DERIVATIVE = np.array([-1.0, -2.0, 0.0, 2.0, 1.0])
#: Lloyd iterations (Im2Oil's n_iter) and the widest working grid they run on (pixels).
LLOYD_ITERATIONS = 15
LLOYD_MAX_PIXELS = 1_000_000


def grey(photo: np.ndarray) -> np.ndarray:
    """Luma 0..255 (OpenCV's BGR2GRAY weights) of an sRGB photo in 0..1.

    References
    ----------
    Tong et al., "Im2Oil: Stroke-Based Oil Painting Rendering with Linearly Controllable Fineness Via Adaptive
    Sampling", ACM MM 2022, section 3.1.
    """
    return (photo[..., :3] @ np.array([0.299, 0.587, 0.114])) * 255.0


def gradient_magnitude(lum: np.ndarray) -> np.ndarray:
    """|grad| of the 0..255 luma by the 5x5 Sobel, the border replicated.

    References
    ----------
    Tong et al., "Im2Oil: Stroke-Based Oil Painting Rendering with Linearly Controllable Fineness Via Adaptive
    Sampling", ACM MM 2022, section 3.1.
    """
    gx = ndimage.correlate1d(ndimage.correlate1d(lum, SOBEL5_DERIVATIVE, axis=1, mode="nearest"),
                             SOBEL5_SMOOTH, axis=0, mode="nearest")
    gy = ndimage.correlate1d(ndimage.correlate1d(lum, SOBEL5_DERIVATIVE, axis=0, mode="nearest"),
                             SOBEL5_SMOOTH, axis=1, mode="nearest")
    return np.hypot(gx, gy)


def density_map(lum: np.ndarray, fineness: float) -> np.ndarray:
    """The sampling rate of each pixel: the gradient magnitude box-blurred over 5 x 5 pixels, stretched
    linearly onto [p_max / 100, p_max] with p_max = 1 / P (section 3.1; Im2Oil's K_Means_Sampler).

    The expected number of anchors is the map's sum, so it is linear in 1 / P by construction.

    References
    ----------
    Tong et al., "Im2Oil: Stroke-Based Oil Painting Rendering with Linearly Controllable Fineness Via Adaptive
    Sampling", ACM MM 2022, section 3.1.
    """
    p_max = 1.0 / fineness
    p_min = p_max / 100.0
    blurred = ndimage.uniform_filter(gradient_magnitude(lum), 5, mode="reflect")
    lo, hi = blurred.min(), blurred.max()
    if hi - lo <= 1e-12:
        return np.full(lum.shape, p_min)
    return p_min + (blurred - lo) * ((p_max - p_min) / (hi - lo))


def anchors(density: np.ndarray, rng: np.random.Generator, iterations: int = LLOYD_ITERATIONS) -> np.ndarray:
    """``round(sum(density))`` anchors (n, 2) as (x, y) pixel positions: drawn with probability proportional
    to the density, then moved ``iterations`` times to the density-weighted centroid of their Voronoi cell
    (Lloyd's algorithm, i.e. weighted K-means over the pixels).

    References
    ----------
    Tong et al., "Im2Oil: Stroke-Based Oil Painting Rendering with Linearly Controllable Fineness Via Adaptive
    Sampling", ACM MM 2022, section 3.1.
    """
    from scipy.spatial import cKDTree

    h, w = density.shape
    count = max(1, int(round(float(density.sum()))))
    flat = density.ravel() / density.sum()
    picked = rng.choice(h * w, size=count, p=flat)
    points = np.column_stack([picked % w, picked // w]).astype(np.float64) + rng.random((count, 2))
    step = max(1, int(np.ceil(np.sqrt(h * w / LLOYD_MAX_PIXELS))))
    ys, xs = np.mgrid[0:h:step, 0:w:step]
    weights = density[ys, xs].ravel()
    centres = np.column_stack([xs.ravel() + 0.5 * step, ys.ravel() + 0.5 * step])
    for _ in range(iterations):
        _, owner = cKDTree(points).query(centres, workers=-1)
        mass = np.bincount(owner, weights=weights, minlength=count)
        moved = mass > 0
        for axis in (0, 1):
            total = np.bincount(owner, weights=weights * centres[:, axis], minlength=count)
            points[moved, axis] = total[moved] / mass[moved]
    return points
