"""Stroke directions from an image: along its edges (the structure tensor of the blurred luminance), by the hue
of another image, or across the slope of a normal map (Haeberli 1990, Figures 6, 7 and 9).

Shared by Haeberli's sampler, strokes-recolor, the painted video and the example-based painter.
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage

from strokefmt.format.colorspace import hue
from strokefmt.format.errors import StrokeError
from strokefmt.imaging.sampling import sample_bilinear


def structure_tensor(image: np.ndarray, sigma: float):
    """(A_rr, A_rc, A_cc): the structure tensor of a grey image, Sobel derivatives smoothed by a Gaussian of
    ``sigma``, zero outside, rows then columns: scikit-image's ``feature.structure_tensor(order="rc")``, the same
    values, without the import of skimage.feature (it loads scipy.stats: half a second a process)."""
    rows, cols = (ndimage.sobel(image, axis=axis, mode="constant", cval=0) for axis in (0, 1))
    return [ndimage.gaussian_filter(a * b, sigma, mode="constant", cval=0, truncate=4.0)
            for a, b in ((rows, rows), (rows, cols), (cols, cols))]


def working_scale(lum, blur: float):
    """The luminance at a reduced scale for analysis, and the reduction factor.

    Detail finer than the blur is removed anyway, so edge strength and
    direction are measured where the blur is about two pixels: on a
    12-megapixel photo this makes the filters a few hundred times cheaper.
    """
    factor = max(1, int(blur // 2))
    if factor == 1:
        return lum, 1
    h, w = lum.shape
    ph, pw = -h % factor, -w % factor
    padded = np.pad(lum, ((0, ph), (0, pw)), mode="edge")
    small = padded.reshape(padded.shape[0] // factor, factor, padded.shape[1] // factor, factor).mean(axis=(1, 3))
    return small, factor


def detail_map(lum, blur):
    """Edge strength in [0, 1]: gradient magnitude of the luminance blurred by
    half the direction blur (so features of a face count), normalised by its
    90th percentile (so the strongest edges do not dwarf them)."""
    smooth = ndimage.gaussian_filter(lum, blur / 2)
    mag = np.hypot(ndimage.sobel(smooth, axis=1), ndimage.sobel(smooth, axis=0))
    top = np.percentile(mag, 90)
    return np.clip(mag / top, 0, 1) if top > 0 else np.zeros_like(mag)


def gradient_field(lum, blur: float) -> tuple:
    """The field that directions along the edges are read from: the structure tensor (jxx, jxy, jyy) of the
    luminance blurred by ``blur``, measured at :func:`working_scale`, and that scale's reduction factor.

    Its dominant orientation is the gradient's (as Haeberli's Figure 7, after Kass and Witkin), stable where
    a plain gradient flips sign.
    """
    lum, factor = working_scale(lum, blur)
    blur = blur / factor
    smooth = ndimage.gaussian_filter(lum, blur)
    gx = ndimage.sobel(smooth, axis=1)
    gy = ndimage.sobel(smooth, axis=0)
    window = 2.0 * blur
    return tuple(ndimage.gaussian_filter(g, window) for g in (gx * gx, gx * gy, gy * gy)) + (factor,)


def field_directions(field: tuple, xs, ys, angle: float = 45.0) -> np.ndarray:
    """Directions along the edges at pixel positions, degrees counter-clockwise as displayed, from a
    :func:`gradient_field`; ``angle`` where the edges are weak (below a twentieth of the 90th percentile)."""
    jxx, jxy, jyy, factor = field
    xs, ys = xs / factor, ys / factor
    sxx, sxy, syy = (sample_bilinear(j, xs, ys) for j in (jxx, jxy, jyy))
    grad_angle = 0.5 * np.arctan2(2 * sxy, sxx - syy)  # pixel coordinates, y down
    # strokes run across the gradient, along the edges: tangent = gradient turned a quarter, and the
    # displayed counter-clockwise angle is minus the pixel angle
    theta = -np.degrees(grad_angle + np.pi / 2)
    strength = np.sqrt((sxx - syy) ** 2 + 4 * sxy ** 2)
    top = np.percentile(strength, 90) if len(strength) else 0
    weak = strength < 0.05 * top if top > 0 else np.ones(len(xs), bool)
    theta = np.where(weak, angle, theta)
    return np.mod(theta, 180.0)


def directions_at(lum, xs, ys, mode: str, *, angle: float = 45.0, blur: float = 2.0, direction_image=None):
    """Stroke directions at pixel positions, degrees counter-clockwise as displayed.

    Parameters
    ----------
    lum : (h, w) array
        Luminance of the image.
    xs, ys : arrays
        Positions in pixels.
    mode : {'gradient', 'constant', 'hue', 'normal'}
        Along the edges of the blurred luminance; ``angle``; from the hue of
        ``direction_image`` (0..360 degrees); or across the slope of the
        normal map ``direction_image`` (x, y of the normal in red, green).
    """
    if mode == "constant":
        return np.full(len(xs), angle)
    if mode == "gradient":
        return field_directions(gradient_field(lum, blur), xs, ys, angle)
    if direction_image is None:
        raise StrokeError("usage", f"directions by {mode} need a direction image", option="direction-image")
    d = np.asarray(direction_image, np.float32)
    if d.ndim == 2:
        d = np.repeat(d[..., None], 3, axis=2)
    if d.shape[:2] != lum.shape:
        d = resize_to(d[..., :3], lum.shape)
    if mode == "hue":
        r, g, b = (sample_bilinear(d[..., c], xs, ys) for c in range(3))
        return hue(r, g, b)
    # a normal map: x and y of the normal in the red and green channels, 0.5 = zero;
    # strokes run across the surface's slope, wrapping around the shape (Figure 9)
    nx = sample_bilinear(d[..., 0], xs, ys) * 2 - 1
    ny = sample_bilinear(d[..., 1], xs, ys) * 2 - 1
    return np.mod(np.degrees(np.arctan2(ny, nx)) + 90.0, 360.0)


def resize_to(img, shape):
    zoom = (shape[0] / img.shape[0], shape[1] / img.shape[1], 1)
    return ndimage.zoom(img, zoom, order=1)
