"""Hertzmann's painter: layers of curved strokes from the largest brush to the smallest.

For each radius R (largest first) the reference is the photo blurred by a
Gaussian of f_sigma R; a grid of spacing f_g R is laid over it, and in each
cell whose mean colour distance between canvas and reference exceeds T a
stroke starts at the cell's largest error.  The stroke grows a control point
at a time, a step of R along the normal of the reference's luminance
gradient (the curvature filter f_c blending in its last step), and ends after
``max_length`` points, or once it has ``min_length`` and the reference
differs more from the stroke's colour than from the canvas.  The layer's
strokes are painted in random order, and the canvas is re-rendered before
the next layer.  Strokes are path strokes (format 1.2): one record a control
point.

References
----------
Hertzmann, "Painterly Rendering with Curved Brush Strokes of Multiple Sizes", SIGGRAPH 1998, sections 2.1
(``paint``, ``paintLayer``) and 2.2 (``makeSplineStroke``).
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage

from strokefmt.format.colorspace import LUMA_WEIGHTS
from strokefmt.format.painting import Painting
from strokefmt.format.schema import Header, default_columns
from strokefmt.methods.hertzmann.strokes import jittered_colours, layer_records
from strokefmt.methods.hertzmann.styles import Style


def reference(photo: np.ndarray, radius: float, style: Style) -> np.ndarray:
    """The photo (h, w, 3, 0..255) blurred by a Gaussian of f_sigma R.

    References
    ----------
    Hertzmann, "Painterly Rendering with Curved Brush Strokes of Multiple Sizes", SIGGRAPH 1998, section 2.1 (``referenceImage``).
    """
    sigma = style.blur * radius
    return ndimage.gaussian_filter(photo, (sigma, sigma, 0)) if sigma > 0 else photo.copy()


def stroke_starts(difference: np.ndarray, radius: float, style: Style):
    """Where the layer's strokes start: per grid cell of f_g R pixels whose mean difference exceeds T, the
    cell's pixel of largest difference (x, y), in cell order.

    References
    ----------
    Hertzmann, "Painterly Rendering with Curved Brush Strokes of Multiple Sizes", SIGGRAPH 1998, section 2.1 (``paintLayer``).
    """
    h, w = difference.shape
    g = max(1, int(round(style.grid * radius)))
    ny, nx = -(-h // g), -(-w // g)
    padded = np.full((ny * g, nx * g), -1.0)
    padded[:h, :w] = difference
    cells = padded.reshape(ny, g, nx, g).transpose(0, 2, 1, 3).reshape(ny, nx, g * g)
    valid = cells >= 0
    mean = np.where(valid, cells, 0).sum(axis=2) / valid.sum(axis=2)
    best = cells.argmax(axis=2)
    cy, cx = np.nonzero(mean > style.threshold)
    k = best[cy, cx]
    return cx * g + k % g, cy * g + k // g


def grow(ref: np.ndarray, canvas: np.ndarray, x0, y0, radius: float, style: Style, field=None):
    """Every stroke of a layer at once: the control points (n, max_length + 1, 2) and how many each has
    (section 2.2, ``makeSplineStroke``; the gradient is normalized before the curvature filter, and a stroke
    also ends where its next point would leave the canvas).  ``field`` (h, w, 2), when given, is the
    direction to follow at each pixel (a line: its sign does not matter) in place of the gradient's normal,
    as another painter's direction field (Kasao's flow for the Van Gogh style).

    References
    ----------
    Hertzmann, "Painterly Rendering with Curved Brush Strokes of Multiple Sizes", SIGGRAPH 1998,
    section 2.2 (``makeSplineStroke``).
    """
    h, w = ref.shape[:2]
    if field is None:
        luminance = ref @ np.asarray(LUMA_WEIGHTS)
        gx, gy = ndimage.sobel(luminance, axis=1), ndimage.sobel(luminance, axis=0)
    else:  # the gradient whose normal is the field's direction
        gx, gy = field[..., 1], -field[..., 0]
    n = len(x0)
    points = np.zeros((n, style.max_length + 1, 2))
    points[:, 0] = np.column_stack([x0, y0]) + 0.5
    count = np.ones(n, np.int64)
    colour = ref[y0, x0]
    last = np.zeros((n, 2))
    alive = np.ones(n, bool)
    pos = points[:, 0].copy()
    for i in range(1, style.max_length + 1):
        xi = np.clip(pos[:, 0].astype(np.int64), 0, w - 1)
        yi = np.clip(pos[:, 1].astype(np.int64), 0, h - 1)
        here = ref[yi, xi]
        if i > style.min_length:
            alive &= ~(np.linalg.norm(here - canvas[yi, xi], axis=1) < np.linalg.norm(here - colour, axis=1))
        g = np.column_stack([gx[yi, xi], gy[yi, xi]])
        magnitude = np.hypot(g[:, 0], g[:, 1])
        alive &= magnitude > 1e-9
        if not alive.any():
            break
        d = np.column_stack([-g[:, 1], g[:, 0]]) / np.maximum(magnitude, 1e-12)[:, None]
        d = np.where(((d * last).sum(axis=1) < 0)[:, None], -d, d)
        d = style.curvature * d + (1 - style.curvature) * last
        d /= np.maximum(np.hypot(d[:, 0], d[:, 1]), 1e-12)[:, None]
        step = pos + radius * d
        alive &= (step[:, 0] >= 0) & (step[:, 0] < w) & (step[:, 1] >= 0) & (step[:, 1] < h)  # off the canvas
        pos = np.where(alive[:, None], step, pos)
        last = np.where(alive[:, None], d, last)
        points[alive, i] = pos[alive]
        count += alive
    return points, count, colour


def paint(photo: np.ndarray, style: Style, *, seed: int = 0, render=None, field=None) -> Painting:
    """Hertzmann's painting of ``photo`` (h, w, 3 or 4, floats in 0..1).

    Parameters
    ----------
    photo : numpy.ndarray
    style : Style
    seed : int
        Seeds the order strokes are painted in within a layer, and the colour jitter.
    render : callable, optional
        ``render(painting, w, h)`` giving the canvas as sRGB (h, w, 3) in 0..1; the default is strokes-render's
        (the canvas each layer is compared with is the render of the strokes so far).
    field : numpy.ndarray, optional
        (h, w, 2) directions the strokes follow instead of the gradient's normal (:func:`grow`).

    Returns
    -------
    Painting
        Path strokes in layers (column ``layer``: 0 for the largest brush), a canvas of the photo's pixels;
        ``meta["rmse"]`` the canvas's RMSE to the photo after each layer (0..1 RGB).

    References
    ----------
    Hertzmann, "Painterly Rendering with Curved Brush Strokes of Multiple Sizes", SIGGRAPH 1998, section 2.
    """
    rng = np.random.default_rng(seed)
    source = np.asarray(photo, np.float64)[..., :3] * 255
    h, w = source.shape[:2]
    header = Header(columns=default_columns(("layer", "vertex")), width=w, height=h)
    header.background = (*np.clip(source.reshape(-1, 3).mean(axis=0) / 255, 0, 1), 1.0)
    header.brush_index("circle", add=True)
    painting = Painting(header, np.zeros(0, header.dtype))
    render = render or _render_srgb
    canvas = None  # the paper's canvas before the first layer: infinitely far from every colour
    layers, errors = [], []
    for layer, radius in enumerate(sorted(style.radii, reverse=True)):
        ref = reference(source, radius, style)
        difference = np.full((h, w), np.inf) if canvas is None else np.linalg.norm(ref - canvas, axis=2)
        x0, y0 = stroke_starts(difference, radius, style)
        points, count, colour = grow(ref, np.full_like(ref, np.inf) if canvas is None else canvas, x0, y0, radius,
                                     style, field)
        order = rng.permutation(len(x0))
        colour = jittered_colours(colour[order] / 255, style, rng)
        layers.append(layer_records(header, points[order], count[order], colour, radius, style.opacity, layer))
        painting = Painting(header, np.concatenate(layers))
        canvas = render(painting, w, h) * 255
        errors.append(float(np.sqrt(np.mean((canvas - source) ** 2)) / 255))
    painting.header.meta["rmse"] = [round(e, 5) for e in errors]
    return painting


def _render_srgb(painting: Painting, w: int, h: int) -> np.ndarray:
    from strokefmt.format.colorspace import linear_to_srgb
    from strokefmt.render import render

    pixels = render(painting, w, h)
    alpha = np.maximum(pixels[..., 3:], 1e-12)
    return linear_to_srgb(pixels[..., :3] / alpha).astype(np.float64)
