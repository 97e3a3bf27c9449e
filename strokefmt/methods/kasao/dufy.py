"""Dufy (Kasao and Miyata 4.4.3): "contours of objects are expressed with curved lines, and are freely painted
with light colors".

The paper's strokes come from merged segments (Ta = 160, without the adaptive condition); its rendering draws
the centre lines of segments in deep colours and their neighbours light.  Drawn so, on photos the painting
reads as embossed tin (the dark uniform turned to light-grey wedges).  What "Le Paddock" shows, and what this
builds, is two things apart:

1. **washes**: the merged areas' strokes in lighter colours (dark ones barely lightened), as a partition laid
   a little off the drawing (Dufy's colour that does not stop at the contours), again half transparent and off
   the other way (the two prints blend their edges), and the smaller areas once more as loose ellipses;
2. **contours**: the photo's outlines traced into long, smooth lines of a varying width
   (methods/kasao/contour_lines.py), drawn over the washes as path strokes (spec 1.7) in the deep colour of
   the darker side of each.
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage

from strokefmt.format.painting import Painting
from strokefmt.methods.kasao.contour_lines import contour_lines, line_widths
from strokefmt.methods.kasao.layers import as_layer, deeper, layered_header, lighter, painting

#: The colour's offset from the drawing, as a fraction of the canvas diagonal, and its direction (degrees).
OFFSET, OFFSET_ANGLE = 0.005, -35.0
#: The loose washes are laid over merged areas shorter than this fraction of the diagonal.
LOOSE_MOST = 0.25
#: The lines' width as a fraction of the diagonal (methods/kasao/contour_lines.py traces them).
LINE_WIDTH = 0.007
#: How much of its L* a line's colour loses against its area's ("deep colors").
LINE_DEPTH = 0.45
#: The lines are never thinner than this (pixels): a brush line, not a crack.
LEAST_WIDTH = 4.5


def contrast(lab: np.ndarray, sigma: float) -> np.ndarray:
    """About the ΔE across 4 pixels at each pixel: the L*a*b* gradient's magnitude (Gaussian of ``sigma``),
    which decides where an outline is drawn.

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, section 4.4.3.
    """
    return 4.0 * np.sqrt(sum(ndimage.gaussian_gradient_magnitude(lab[..., k], sigma) ** 2 for k in range(3)))


def line_colours(lines: list, lab: np.ndarray) -> list:
    """Each line's deep colour: the mean L*a*b* of the photo on the darker side of it (4 pixels off its points,
    square to it, the photo blurred by a sigma of 2), its L* lowered by LINE_DEPTH ("deep colors").

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, section 4.4.3.
    """
    h, w = lab.shape[:2]
    soft = np.stack([ndimage.gaussian_filter(lab[..., k], 2.0) for k in range(3)], axis=-1)
    out = []
    for line in lines:
        d = np.gradient(line, axis=0)
        normal = np.column_stack([-d[:, 1], d[:, 0]]) / np.maximum(np.hypot(d[:, 0], d[:, 1]), 1e-9)[:, None]
        sides = []
        for sign in (1.0, -1.0):
            at = line + sign * 4.0 * normal
            xi = np.clip(at[:, 0].astype(np.int64), 0, w - 1)
            yi = np.clip(at[:, 1].astype(np.int64), 0, h - 1)
            sides.append(soft[yi, xi])
        darker = np.where((sides[0][:, 0] <= sides[1][:, 0])[:, None], sides[0], sides[1])
        out.append(deeper(darker.mean(axis=0)[None], LINE_DEPTH)[0])
    return out


def line_records(header, lines: list, layer: int) -> np.ndarray:
    """The contour lines, each (points, L*a*b* colour, widths at the points), as path strokes of the round
    brush: one record a point.

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, section 4.4.3.
    """
    total = sum(len(p) for p, _, _ in lines)
    out = np.zeros(total, header.dtype)
    at = 0
    for points, colour, width in lines:
        k = len(points)
        block = out[at:at + k]
        block["x"], block["y"] = points[:, 0], points[:, 1]
        block["r"], block["g"], block["b"], block["a"] = colour[0], colour[1], colour[2], 1.0
        block["size"] = width
        block["vertex"] = np.arange(k)
        at += k
    out["shape"] = header.brush_index("circle")
    out["layer"] = layer
    return out


def _laid_off(washes: np.ndarray, sign: float, distance: float, rng) -> np.ndarray:
    """The washes moved ``distance`` towards OFFSET_ANGLE (``sign`` -1: away from it), each jittered by 0.3 of
    that: a copy."""
    t = np.radians(OFFSET_ANGLE)
    out = washes.copy()
    out["x"] += sign * distance * (np.cos(t) + 0.3 * rng.standard_normal(len(washes)))
    out["y"] -= sign * distance * (np.sin(t) + 0.3 * rng.standard_normal(len(washes)))
    return out


def dufy(photo: np.ndarray, *, seed: int = 0) -> Painting:
    """Dufy (4.4.3): light washes laid off the drawing, and the contours over them in deep curved lines.

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, section 4.4.3.
    """
    from skimage.color import rgb2gray

    from strokefmt.methods.kasao.painter import AlgorithmicOptions, analyse

    rgb = np.asarray(photo, np.float64)[..., :3]
    found = analyse(rgb, AlgorithmicOptions(ta=160, adaptive=False, units="figure10"))
    analysis = found.painting
    header = layered_header(analysis)
    rng = np.random.default_rng(seed)
    washes = lighter(analysis.strokes, 0.15)
    diagonal = float(np.hypot(header.width, header.height))
    shifted = _laid_off(washes, 1.0, OFFSET * diagonal, rng)
    # the merged areas again as loose washes, but not the largest (a sky): their ellipses would show
    large = washes[(washes["unit"] == 1) & (washes["size"] < LOOSE_MOST * diagonal)]
    loose = large.copy()
    loose["size"] *= 1.15
    loose["a"] = 0.3
    # the washes once more, laid the other way off and half transparent: two prints of the colour, whose
    # edges blend, so the areas of a smooth sky do not show as blocks
    again = _laid_off(washes, -1.0, OFFSET * diagonal, rng)
    again["a"] = 0.5
    change = contrast(found.lab, max(1.5, 0.004 * diagonal))
    traced = contour_lines(rgb2gray(rgb), change)
    width = max(LEAST_WIDTH, LINE_WIDTH * diagonal)
    lines = [(line, colour, line_widths(line, change, width))
             for line, colour in zip(traced, line_colours(traced, found.lab))]
    layers = [as_layer(header, shifted, 0, "legacy"), as_layer(header, again, 1, "legacy"),
              as_layer(header, loose, 2, "ellipse"), line_records(header, lines, 3)]
    result = painting(header, layers)
    result.header.meta["painter"] = "dufy"
    return result
