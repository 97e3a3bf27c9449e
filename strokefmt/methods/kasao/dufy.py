"""Dufy (Kasao and Miyata 4.4.3): "contours of objects are expressed with curved lines, and are freely painted
with light colors".

The paper's strokes come from merged segments (Ta = 160, without the adaptive condition); its rendering draws
the centre lines of segments in deep colours and their neighbours light.  Drawn so, on photos the painting
reads as embossed tin (the dark uniform turned to light-grey wedges).  What "Le Paddock" shows, and what this
builds, is two things apart:

1. **washes**: the merged areas' strokes in lighter colours (dark ones barely lightened), as a partition laid
   a little off the drawing (Dufy's colour that does not stop at the contours), again half transparent and off
   the other way (the two prints blend their edges), and the smaller areas once more as loose ellipses;
2. **contours**: the outlines of the merged areas, smoothed into curves and drawn over the washes as path
   strokes (spec 1.7) in deep colours, each boundary once.
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage

from strokefmt.format.painting import Painting
from strokefmt.methods.kasao.layers import as_layer, deeper, layered_header, lighter, painting

#: The colour's offset from the drawing, as a fraction of the canvas diagonal, and its direction (degrees).
OFFSET, OFFSET_ANGLE = 0.005, -35.0
#: The loose washes are laid over merged areas shorter than this fraction of the diagonal.
LOOSE_MOST = 0.25
#: Smallest area outlined, as a fraction of the canvas; the lines' width as a fraction of the diagonal.
MIN_AREA, LINE_WIDTH = 0.001, 0.007
#: How much of its L* a line's colour loses against its area's ("deep colors").
LINE_DEPTH = 0.45
#: The lines are never thinner than this (pixels): a brush line, not a crack.
LEAST_WIDTH = 4.5
#: A contour is drawn where the photo changes by at least this ΔE across it (over 4 pixels), and in runs of
#: at least MIN_RUN of the diagonal: Dufy draws the objects' outlines, not every change of tone.
MIN_CONTRAST, MIN_RUN = 11.0, 0.05
#: The photo's outlines are Canny's edges at this sigma (pixels); a contour is drawn where it runs within SNAP
#: pixels of one, and moved onto it.
OUTLINE_SIGMA, SNAP = 3.0, 3.0


def areas(analysis) -> tuple:
    """The merged areas the paper's Dufy strokes come from, from the painter's ``analysis``: a label image
    (h, w) and their mean L*a*b* colours (n, 3), each homogeneous area one label, every other segment its own.

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, sections 3.4 and 4.4.3.
    """
    from strokefmt.methods.kasao.classify import HOMOGENEOUS

    klass, group, n = analysis.klass, analysis.group, len(analysis.klass)
    region = np.where(klass == HOMOGENEOUS, group, int(group.max(initial=0)) + 1 + np.arange(n))
    _, region = np.unique(region, return_inverse=True)
    merged = region[analysis.labels]
    count = int(merged.max()) + 1
    colour = np.stack([ndimage.mean(analysis.lab[..., k], merged, np.arange(count)) for k in range(3)], axis=1)
    return merged, colour


def contrast(lab: np.ndarray, sigma: float) -> np.ndarray:
    """About the ΔE across 4 pixels at each pixel: the L*a*b* gradient's magnitude (Gaussian of ``sigma``),
    which decides where an outline is drawn.

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, section 4.4.3.
    """
    return 4.0 * np.sqrt(sum(ndimage.gaussian_gradient_magnitude(lab[..., k], sigma) ** 2 for k in range(3)))


def outlines(grey: np.ndarray):
    """The photo's outlines (Canny's edges of its grey, 0..1, at sigma OUTLINE_SIGMA): each pixel's distance to
    the nearest (pixels) and that edge pixel's row and column.

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, section 4.4.3 ("contours of
    objects are expressed with curved lines").
    """
    from skimage.feature import canny

    edges = canny(grey, sigma=OUTLINE_SIGMA)
    if not edges.any():
        h, w = edges.shape
        return np.full((h, w), np.inf), np.zeros((2, h, w), np.int64)
    distance, nearest = ndimage.distance_transform_edt(~edges, return_indices=True)
    return distance, nearest


def contours(merged: np.ndarray, colour: np.ndarray, lab: np.ndarray, grey: np.ndarray, seed: int = 0) -> list:
    """The outlines of the areas where the photo has its outlines, largest area first, each boundary traced
    once: a list of ((m, 2) points x, y, L*a*b* colour, width) for path strokes.

    An area's smoothed boundary is kept where it runs within SNAP pixels of one of the photo's outlines (and
    the photo changes across it), and each point kept moves onto that outline, so the line lies on the object's
    contour, not on a wrinkle or a shading step the segmentation happened to cut along.

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, section 4.4.3.
    """
    from skimage.measure import approximate_polygon, find_contours

    h, w = merged.shape
    diagonal = float(np.hypot(w, h))
    sizes = np.bincount(merged.ravel())
    smoothing = max(1.5, 0.004 * diagonal)
    near = 2 * int(np.ceil(smoothing)) + 1
    distance, nearest = outlines(grey)
    # dull: far from the photo's outlines, or no change of the photo near
    dull = (distance > SNAP) | (ndimage.maximum_filter(contrast(lab, smoothing), near) < MIN_CONTRAST)
    drawn = np.zeros((h, w), bool)
    least = max(3, int(MIN_RUN * diagonal / 2))  # dense points are about two pixels apart
    rng = np.random.default_rng(seed)
    width = max(LEAST_WIDTH, LINE_WIDTH * diagonal)
    lines = []
    boxes = ndimage.find_objects(merged + 1)
    for area in np.argsort(-sizes, kind="stable"):
        if sizes[area] < MIN_AREA * h * w:
            break
        y0, x0, smooth = _smoothed_mask(merged, area, boxes[area], smoothing)
        deep = deeper(colour[area][None], LINE_DEPTH)[0]
        for contour in find_contours(smooth, 0.5):
            dense = contour[::2, ::-1] + (x0 + 0.5, y0 + 0.5)  # a point every two pixels or so, x then y
            for run in _undrawn_runs(dense, dull, drawn, least, gap=2, keep_off=int(np.ceil(width)) + 2):
                for piece in _unfolded(approximate_polygon(_smoothed(_snapped(run, nearest), 5), 1.0)):
                    lines.append((piece, deep, width * rng.uniform(1.0, 1.3)))
    return lines


def _snapped(points: np.ndarray, nearest: np.ndarray) -> np.ndarray:
    """Each point (x, y) moved to the centre of the outline pixel nearest it."""
    h, w = nearest.shape[1:]
    xi = np.clip(points[:, 0].astype(np.int64), 0, w - 1)
    yi = np.clip(points[:, 1].astype(np.int64), 0, h - 1)
    return np.column_stack([nearest[1, yi, xi] + 0.5, nearest[0, yi, xi] + 0.5]).astype(np.float64)


def _undrawn_runs(points: np.ndarray, dull: np.ndarray, drawn: np.ndarray, least: int = 3, gap: int = 16,
                  keep_off: int = 6) -> list:
    """The runs of ``points`` (x, y) where the photo has contrast (not ``dull``) and no line was drawn yet, of
    at least ``least`` points; lulls of contrast of up to ``gap`` points are bridged (a line flows on over
    them).  The points taken are marked in ``drawn`` (a disc of ``keep_off`` pixels) as the walk goes on, a
    few points behind it: no later line, and no later part of this one (the other side of a thin area), runs
    within ``keep_off`` of a line, where the sliver between two lines would be a hairline."""
    h, w = drawn.shape
    xi = np.clip(points[:, 0].astype(np.int64), 0, w - 1)
    yi = np.clip(points[:, 1].astype(np.int64), 0, h - 1)
    sharp = ~dull[yi, xi]
    if gap and len(sharp) > 2 * gap:
        sharp = ndimage.binary_closing(sharp, np.ones(2 * gap + 1, bool), border_value=1) | sharp
    yy, xx = np.mgrid[-keep_off:keep_off + 1, -keep_off:keep_off + 1]
    disc = yy ** 2 + xx ** 2 <= keep_off ** 2
    # a point marks the mask once the walk is 2 keep_off further along: the points just behind never block
    arc = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(points, axis=0).T))])
    free = np.zeros(len(points), bool)
    marked = 0
    for i in range(len(points)):
        while marked < i and arc[i] - arc[marked] > 2 * keep_off:
            if free[marked]:
                _stamp(drawn, xi[marked], yi[marked], disc, keep_off)
            marked += 1
        free[i] = sharp[i] and not drawn[yi[i], xi[i]]
    for j in range(marked, len(points)):
        if free[j]:
            _stamp(drawn, xi[j], yi[j], disc, keep_off)
    edges = np.flatnonzero(np.diff(np.concatenate([[0], free.astype(np.int8), [0]])))
    return [points[a:b] for a, b in zip(edges[::2], edges[1::2]) if b - a >= least]


def _stamp(mask: np.ndarray, x: int, y: int, disc: np.ndarray, r: int) -> None:
    """Set ``disc`` (of radius ``r``) into ``mask`` about (x, y), clipped to the mask."""
    h, w = mask.shape
    y0, y1, x0, x1 = max(0, y - r), min(h, y + r + 1), max(0, x - r), min(w, x + r + 1)
    mask[y0:y1, x0:x1] |= disc[y0 - y + r:y1 - y + r, x0 - x + r:x1 - x + r]


def _smoothed_mask(merged: np.ndarray, area: int, box, sigma: float):
    """The area's mask blurred by ``sigma``, within its bounding box and a margin of 3 sigma (and a pixel
    beyond the canvas, so an outline closes at its edge): (top row, left column, the blurred crop)."""
    h, w = merged.shape
    margin = int(np.ceil(3 * sigma)) + 1
    y0, y1 = max(0, box[0].start - margin), min(h, box[0].stop + margin)
    x0, x1 = max(0, box[1].start - margin), min(w, box[1].stop + margin)
    crop = (merged[y0:y1, x0:x1] == area).astype(np.float64)
    return y0, x0, ndimage.gaussian_filter(crop, sigma, mode="nearest")


def _smoothed(points: np.ndarray, window: int = 7) -> np.ndarray:
    """``points`` averaged over ``window`` neighbours along the line (its ends kept): the pixel staircase of a
    traced boundary becomes a flowing curve, as a drawn line is."""
    if len(points) <= window:
        return points
    out = ndimage.uniform_filter1d(points, window, axis=0, mode="nearest")
    out[0], out[-1] = points[0], points[-1]
    return out


def _unfolded(points: np.ndarray, sharpest: float = -0.5) -> list:
    """``points`` cut where the line turns by more than 120 degrees (cosine below ``sharpest``): a hairpin
    drawn as one stroke folds onto itself; as two strokes it is a corner."""
    d = np.diff(points, axis=0)
    u = d / np.maximum(np.hypot(d[:, 0], d[:, 1]), 1e-12)[:, None]
    cuts = np.flatnonzero((u[1:] * u[:-1]).sum(axis=1) < sharpest) + 1
    bounds = [0, *cuts, len(points) - 1]
    return [points[a:b + 1] for a, b in zip(bounds[:-1], bounds[1:]) if b > a]  # the corner in both pieces


def line_records(header, lines: list, layer: int) -> np.ndarray:
    """The contour lines as path strokes of the round brush: one record a point.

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
    merged, colour = areas(found)
    lines = contours(merged, colour, found.lab, rgb2gray(rgb), seed)
    layers = [as_layer(header, shifted, 0, "legacy"), as_layer(header, again, 1, "legacy"),
              as_layer(header, loose, 2, "ellipse"), line_records(header, lines, 3)]
    result = painting(header, layers)
    result.header.meta["painter"] = "dufy"
    return result
