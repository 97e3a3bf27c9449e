"""Spice for images (Haeberli's "Video-Sodium Glutamate"), applied before painting.

All functions take and return float RGB images in [0, 1] (h, w, 3).
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage

from strokefmt.format.colorspace import LUMA_WEIGHTS

LUMA = np.array(LUMA_WEIGHTS, np.float32)


def luminance(img: np.ndarray) -> np.ndarray:
    return img @ LUMA


def push_edges(img: np.ndarray, radius: float, amount: float) -> np.ndarray:
    """Unsharp extrapolation: ``img + amount * (img - blur(img))``.

    Haeberli's parameter is ``-amount``: 0 gives the original, 1 the blurred
    image, negative values push edges.  A flat field is unchanged; a 3x3
    kernel (radius 1) with amount 0.5 touches only the finest detail, and a
    kernel wider than 20 pixels shades within 10 pixels of edges.
    """
    if amount == 0 or radius <= 0:
        return img
    blurred = ndimage.gaussian_filter(img, sigma=(radius / 2, radius / 2, 0), mode="nearest")
    return np.clip(img + amount * (img - blurred), 0, 1)


def saturate(img: np.ndarray, factor: float) -> np.ndarray:
    """Extrapolate away from luminance: ``lum + factor * (img - lum)``.

    Achromatic pixels stay as they are; colours grow more colourful at the
    same luminance (before clipping).  1 leaves the image unchanged.
    """
    if factor == 1:
        return img
    lum = luminance(img)[..., None]
    return np.clip(lum + factor * (img - lum), 0, 1)


def add_noise(img: np.ndarray, amount: float, rng) -> np.ndarray:
    """Gaussian noise of standard deviation ``amount`` on every channel."""
    if amount <= 0:
        return img
    return np.clip(img + rng.normal(0, amount, img.shape).astype(np.float32), 0, 1)


def quantize(img: np.ndarray, colours: int, rng) -> np.ndarray:
    """Restrict the image to ``colours`` colours (k-means on a sample of pixels).

    Impressionists' palettes held fewer than twelve colours; noise added
    before quantizing hides the contours between them.
    """
    palette = find_palette(img, colours, rng)
    return to_palette(img.reshape(-1, 3), palette).reshape(img.shape)


def find_palette(img: np.ndarray, colours: int, rng) -> np.ndarray:
    """The ``colours`` (at most) colours of the image's palette, float32 (k, 3): k-means on a sample of pixels."""
    from scipy.cluster.vq import kmeans2

    pixels = img.reshape(-1, 3).astype(np.float64)
    sample = pixels[rng.choice(len(pixels), size=min(len(pixels), 20000), replace=False)]
    k = min(colours, len(np.unique(sample, axis=0)))
    centroids, _ = kmeans2(sample, k, minit="++", seed=rng)
    return centroids.astype(np.float32)


def to_palette(colours: np.ndarray, palette: np.ndarray) -> np.ndarray:
    """Each colour (n, 3) replaced by the nearest colour of ``palette`` (k, 3), as float32.

    A palette painting uses the palette: strokes sampled between two palette
    areas, or averaged over a disc, would otherwise mix new colours.
    """
    from scipy.cluster.vq import vq

    codes, _ = vq(np.asarray(colours, np.float64), palette.astype(np.float64))
    return palette[codes]


def spice_image(pixels: np.ndarray, *, push=(9.0, 0.0), saturation: float = 1.0, noise: float = 0.0,
                palette: int = 0, seed: int = 0) -> np.ndarray:
    """The whole spice of img-spice on an RGB or RGBA image, in Haeberli's order: edges pushed (``push`` is
    (radius, amount)), saturation, noise, palette; alpha is kept.  Returns premultiplied RGBA in sRGB values.

    References
    ----------
    Haeberli, "Paint By Numbers", SIGGRAPH 1990, "Video-Sodium Glutamate".
    """
    rgb = pixels[..., :3]
    alpha = pixels[..., 3:4] if pixels.shape[2] == 4 else np.ones(pixels.shape[:2] + (1,), np.float32)
    rng = np.random.default_rng(seed)
    rgb = push_edges(rgb, push[0], push[1])
    rgb = saturate(rgb, saturation)
    rgb = add_noise(rgb, noise, rng)
    if palette:
        rgb = quantize(rgb, palette, rng)
    return np.concatenate([rgb * alpha, alpha], axis=2).astype(np.float32)
