"""Sampling an image at stroke positions: jittered grids of points and bilinear samples.

Shared by every painter that point-samples a photo (Haeberli 1990, "A Simple
Painting Technique": "the program point-samples the source image"), by the
painted video and by the example-based painter's seeds.
"""

from __future__ import annotations

import math

import numpy as np
from scipy import ndimage

from strokefmt.format.errors import StrokeError
from strokefmt.format.limits import MAX_GRID_STROKES


def jittered_grid(w, h, spacing, jitter, rng):
    """Centres of the ``spacing`` cells of a ``w`` x ``h`` image, each moved by up to ``jitter`` / 2 spacings
    (points pushed off the image are dropped)."""
    nx, ny = max(1, math.ceil(w / spacing)), max(1, math.ceil(h / spacing))
    if nx * ny > MAX_GRID_STROKES:
        raise StrokeError("usage", f"spacing {spacing:g} gives {nx} x {ny} strokes, more than the limit of "
                                   f"{MAX_GRID_STROKES}")
    gy, gx = np.divmod(np.arange(nx * ny), nx)
    x = (gx + 0.5) * spacing + rng.uniform(-0.5, 0.5, nx * ny) * jitter * spacing
    y = (gy + 0.5) * spacing + rng.uniform(-0.5, 0.5, nx * ny) * jitter * spacing
    keep = (x >= 0) & (x < w) & (y >= 0) & (y < h)
    return x[keep], y[keep]


def sample_bilinear(channel, xs, ys):
    """Bilinear samples of a 2-D array at pixel coordinates (centres at +0.5): scipy's
    ``map_coordinates(channel, [ys - 0.5, xs - 0.5], order=1, mode="nearest")``, the same values, by the compiled
    kernels for float images."""
    channel = np.asarray(channel)
    if channel.dtype not in (np.float32, np.float64) or channel.ndim != 2 or channel.size == 0:
        return ndimage.map_coordinates(channel, [ys - 0.5, xs - 0.5], order=1, mode="nearest")
    return _samples(np.ascontiguousarray(channel)[..., np.newaxis], xs, ys)[:, 0]


def sample_rgb(img, xs, ys):
    """Bilinear samples (n, 3) of the first three channels of an (h, w, c) image, clipped to [0, 1]."""
    img = np.asarray(img)
    if img.dtype in (np.float32, np.float64) and img.shape[2] == 3 and img.size and img.flags.c_contiguous:
        return _samples(img, xs, ys).clip(0, 1)
    return np.stack([sample_bilinear(img[..., c], xs, ys) for c in range(3)], axis=1).clip(0, 1)


def _samples(image, xs, ys):
    """(n, channels) samples of a C-contiguous float (h, w, channels) image; the coordinates made as scipy's
    caller made them (``ys - 0.5`` in their own type, then one array)."""
    from strokefmt.kernels import _native, threads

    rows, cols = np.asarray([ys - 0.5, xs - 0.5]).astype(np.float64)
    rows, cols = np.ascontiguousarray(rows.ravel()), np.ascontiguousarray(cols.ravel())
    h, w, channels = image.shape
    out = np.empty((len(rows), channels), image.dtype)
    _native.bilinear(image, h, w, channels, image.dtype == np.float64, cols, rows, len(rows), out, threads())
    return out


def sample_grid(image, rows, cols):
    """Bilinear samples (len(rows), len(cols), channels) of a float (h, w, channels) image at every pair of
    array coordinates ``rows`` x ``cols`` (pixel centres at integers), each inside the image (0 .. h - 1,
    0 .. w - 1): scipy's ``map_coordinates(channel, [rows, cols], order=1)`` of each channel, where every
    boundary mode gives the same values, by the compiled kernel for the whole grid at once."""
    from strokefmt.kernels import _native, threads

    image = np.ascontiguousarray(image)
    h, w, channels = image.shape
    ys = np.ascontiguousarray(np.repeat(np.asarray(rows, np.float64), len(cols)))
    xs = np.ascontiguousarray(np.tile(np.asarray(cols, np.float64), len(rows)))
    out = np.empty((len(ys), channels), image.dtype)
    _native.bilinear(image, h, w, channels, image.dtype == np.float64, xs, ys, len(ys), out, threads())
    return out.reshape(len(rows), len(cols), channels)
