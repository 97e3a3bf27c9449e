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
    """Bilinear samples of a 2-D array at pixel coordinates (centres at +0.5)."""
    return ndimage.map_coordinates(channel, [ys - 0.5, xs - 0.5], order=1, mode="nearest")


def sample_rgb(img, xs, ys):
    return np.stack([sample_bilinear(img[..., c], xs, ys) for c in range(3)], axis=1).clip(0, 1)
