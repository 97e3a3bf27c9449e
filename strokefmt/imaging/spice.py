"""Spice for images (Haeberli's "Video-Sodium Glutamate"), applied before painting.

All functions take and return float RGB images in [0, 1] (h, w, 3).
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage

from strokefmt.format.colorspace import LUMA_WEIGHTS, lab_to_linear, linear_to_lab, linear_to_srgb, srgb_to_linear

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


#: Haeberli's depth cue: the CIE L*a*b* hue angles near colours lean to (orange, between red and yellow) and
#: far ones (between cyan and blue), and the shift at a depth of 0 or 1 with amount 1 (ΔE units).
WARM_HUE, COOL_HUE, DEPTH_SHIFT = 60.0, 240.0, 14.0


def depth_cue(rgb: np.ndarray, depth: np.ndarray, amount: float = 1.0) -> np.ndarray:
    """Colours shifted warmer where ``depth`` is near (1, white) and cooler where it is far (0, black), their
    lightness L* kept: "Colors in the range green, cyan, and blue recede, while yellow, orange, red and magenta
    move to the foreground."  Each pixel's a*, b* move by amount x DEPTH_SHIFT x |2 depth - 1| towards
    WARM_HUE (near) or COOL_HUE (far); mid-grey depth leaves a pixel as it was.

    Parameters
    ----------
    rgb : (h, w, 3) sRGB in 0..1
    depth : (h, w) in 0..1 (the depth image, stretched to the photo before)
    amount : float

    References
    ----------
    Haeberli, "Paint By Numbers", SIGGRAPH 1990, "Depth cues" (the quotation above).
    """
    shape = rgb.shape
    lab = linear_to_lab(srgb_to_linear(np.clip(rgb, 0, 1), np.float64).reshape(-1, 3))
    t = (2.0 * np.clip(np.asarray(depth, np.float64), 0, 1) - 1.0).reshape(-1)
    hue = np.radians(np.where(t >= 0, WARM_HUE, COOL_HUE))
    shift = amount * DEPTH_SHIFT * np.abs(t)
    lab[:, 1] += shift * np.cos(hue)
    lab[:, 2] += shift * np.sin(hue)
    out = linear_to_srgb(np.clip(lab_to_linear(lab), 0, 1), np.float64)
    return out.reshape(shape).astype(np.float32)


def depth_for(image: np.ndarray, shape) -> np.ndarray:
    """A depth image (grey, or the mean of its colour channels; white near) as an (h, w) map in 0..1 over
    ``shape``, stretched bilinearly.

    References
    ----------
    Haeberli, "Paint By Numbers", SIGGRAPH 1990, "Depth cues".
    """
    img = np.asarray(image, np.float64)
    grey = img if img.ndim == 2 else img[..., :3].mean(axis=2)
    if grey.shape != tuple(shape[:2]):
        grey = ndimage.zoom(grey, (shape[0] / grey.shape[0], shape[1] / grey.shape[1]), order=1, mode="nearest")
        grey = grey[:shape[0], :shape[1]]
        if grey.shape != tuple(shape[:2]):
            grey = np.pad(grey, ((0, shape[0] - grey.shape[0]), (0, shape[1] - grey.shape[1])), mode="edge")
    return np.clip(grey, 0, 1)


def spice_image(pixels: np.ndarray, *, push=(9.0, 0.0), saturation: float = 1.0, noise: float = 0.0,
                palette: int = 0, seed: int = 0, depth=None, depth_amount: float = 1.0) -> np.ndarray:
    """The whole spice of img-spice on an RGB or RGBA image, in Haeberli's order: edges pushed (``push`` is
    (radius, amount)), saturation, the depth cue (``depth``: an (h, w) map in 0..1, near 1), noise, palette;
    alpha is kept.  Returns premultiplied RGBA in sRGB values.

    References
    ----------
    Haeberli, "Paint By Numbers", SIGGRAPH 1990, "Video-Sodium Glutamate".
    """
    rgb = pixels[..., :3]
    alpha = pixels[..., 3:4] if pixels.shape[2] == 4 else np.ones(pixels.shape[:2] + (1,), np.float32)
    rng = np.random.default_rng(seed)
    rgb = push_edges(rgb, push[0], push[1])
    rgb = saturate(rgb, saturation)
    if depth is not None:
        rgb = depth_cue(rgb, depth, depth_amount)
    rgb = add_noise(rgb, noise, rng)
    if palette:
        rgb = quantize(rgb, palette, rng)
    return np.concatenate([rgb * alpha, alpha], axis=2).astype(np.float32)
