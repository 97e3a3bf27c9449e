"""Im2Oil's painter: anchors from a probability map of detail, a stroke searched from each, the strokes
drawn large to small over the holes' strokes, in the oil medium.

References
----------
Tong et al., "Im2Oil: Stroke-Based Oil Painting Rendering with Linearly Controllable Fineness Via Adaptive
Sampling", ACM MM 2022, sections 3.1-3.3; Im2Oil's Oil-Painting.py.
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage

from strokefmt.format.errors import StrokeError
from strokefmt.format.painting import Painting
from strokefmt.format.schema import Header, default_columns
from strokefmt.format.values import thinness_for
from strokefmt.imaging.directions import directions_at
from strokefmt.imaging.sampling import sample_rgb
from strokefmt.methods.tong.adaptive_sampling import anchors, density_map, grey
from strokefmt.methods.tong.options import TongOptions
from strokefmt.methods.tong.search import Limits, search
from strokefmt.render.medium import footprint_scale

#: Points along a stroke's axis (at three places across) whose mean colour it takes.
COLOUR_SAMPLES = 5
#: Rounds of hole filling (Im2Oil's padding loop, which stops when no hole is left).
HOLE_ROUNDS = 2
#: The blur (pixels) of the luminance whose structure tensor gives the strokes' directions.  Im2Oil's edge
#: tangent flow follows edges at a fine scale; at 2 px the strokes crossed fine detail, and at 1 px the 8x oil
#: render averaged to 1x gained 0.003-0.023 SSIM and 0.06-0.31 dB on six photos (bench/tong.py's and
#: immunohistochemistry), where 0.5 px gained no more.
DIRECTION_BLUR = 1.0


def paint(photo: np.ndarray, options: TongOptions | None = None) -> Painting:
    """Paint ``photo`` (h, w, 3 sRGB in 0..1) as Im2Oil does.

    Anchors: ``sum(density)`` points drawn from the density map and relaxed by Lloyd's algorithm.  Each
    anchor's stroke runs straight along the edge tangent flow (here the structure tensor's orientation of the
    luma, the same smoothed tangent field Kang's ETF iterates towards), as long and as wide as the colour
    stays within the thresholds and the sampling rate allows.  Its colour is the photo's mean over its core.
    Strokes are drawn largest first; the pixels no stroke covers get strokes of their own, searched from
    each hole's centre (and, in a hole wider than the strokes, from a lattice of points over it) and drawn
    first, under the rest (Im2Oil's padding, which composites them only where the painting is bare).

    References
    ----------
    Tong et al., "Im2Oil: Stroke-Based Oil Painting Rendering with Linearly Controllable Fineness Via Adaptive
    Sampling", ACM MM 2022, sections 3.1-3.3.
    """
    options = TongOptions() if options is None else options
    img = np.asarray(photo, np.float64)[..., :3]
    if img.ndim != 3 or min(img.shape[:2]) < 2:
        raise StrokeError("usage", f"image of shape {img.shape} cannot be painted (need at least 2x2 pixels)")
    if not options.fineness >= 1:
        raise StrokeError("usage", f"fineness {options.fineness!r}: use a number of at least 1 (4 is fine, 36 coarse)",
                          option="fineness")
    from skimage.color import rgb2hsv

    rng = np.random.default_rng(options.seed)
    lum = grey(img)
    density = density_map(lum, options.fineness)
    hsv = rgb2hsv(np.clip(img, 0, 1))
    limits = Limits.for_fineness(options.fineness)
    strokes = _strokes(img, hsv, lum, density, anchors(density, rng), limits, rng)
    order = np.argsort(-strokes["importance"], kind="stable")
    strokes = {k: v[order] for k, v in strokes.items()}
    for _ in range(HOLE_ROUNDS):
        holes = _holes(strokes, img.shape[:2])
        if not len(holes):
            break
        extra = _strokes(img, hsv, lum, density, holes, limits, rng)
        extra_order = np.argsort(-extra["importance"], kind="stable")
        strokes = {k: np.concatenate([extra[k][extra_order], strokes[k]]) for k in strokes}
    return _painting(img, strokes, options)


def _strokes(img, hsv, lum, density, points, limits, rng) -> dict:
    theta = directions_at(lum / 255.0, points[:, 0], points[:, 1], "gradient", blur=DIRECTION_BLUR)
    found = search(hsv, density, points, theta, limits, rng)
    found["colour"] = _axis_colour(img, found)
    return found


def _axis_colour(img, s) -> np.ndarray:
    """The photo's mean colour over each stroke's core: COLOUR_SAMPLES points along its middle 60 % at three
    places across its middle 40 % (about the least-squares colour of what it covers, where nothing covers it;
    Im2Oil takes the anchor's colour alone)."""
    rad = np.radians(s["direction"])
    tx, ty = np.cos(rad), -np.sin(rad)
    total = np.zeros((len(s["x"]), 3))
    spots = [(t, c) for t in np.linspace(-0.3, 0.3, COLOUR_SAMPLES) for c in (-0.2, 0.0, 0.2)]
    for t, c in spots:
        along, across = t * s["length"], c * s["width"]
        total += sample_rgb(img, s["x"] + along * tx - across * ty, s["y"] + along * ty + across * tx)
    return total / len(spots)


def _holes(s: dict, shape) -> np.ndarray:
    """Seeds (x, y) of strokes for the pixels whose centre no stroke's rectangle covers: each connected area's
    centre, and in an area larger than a square of the strokes' median width, a lattice of points that far
    apart on its pixels (one stroke a wide area, as a dark sky's, left most of it bare)."""
    bare = ~_covered(s, shape)
    labels, count = ndimage.label(bare, structure=np.ones((3, 3)))
    if count == 0:
        return np.zeros((0, 2))
    spacing = max(2.0, float(np.median(s["width"]))) if len(s["width"]) else 2.0
    areas = ndimage.sum_labels(bare, labels, np.arange(1, count + 1))
    centres = ndimage.center_of_mass(bare, labels, np.arange(1, count + 1))
    seeds = [(cx + 0.5, cy + 0.5) for (cy, cx), area in zip(centres, areas) if area <= spacing * spacing]
    step = int(np.ceil(spacing))
    ys, xs = np.mgrid[step // 2:shape[0]:step, step // 2:shape[1]:step]
    on = bare[ys, xs] & (areas[np.maximum(labels[ys, xs] - 1, 0)] > spacing * spacing)
    seeds += [(x + 0.5, y + 0.5) for y, x in zip(ys[on], xs[on])]
    return np.array(seeds) if seeds else np.zeros((0, 2))


def _covered(s: dict, shape) -> np.ndarray:
    """The pixels whose centre a stroke's rectangle covers."""
    h, w = shape
    covered = np.zeros(shape, bool)
    rad = np.radians(s["direction"])
    ux, uy = np.cos(rad), -np.sin(rad)
    for i in range(len(s["x"])):
        half_l, half_w = s["length"][i] / 2, s["width"][i] / 2
        r = np.hypot(half_l, half_w)
        x0, x1 = max(int(s["x"][i] - r), 0), min(int(s["x"][i] + r) + 2, w)
        y0, y1 = max(int(s["y"][i] - r), 0), min(int(s["y"][i] + r) + 2, h)
        if x1 <= x0 or y1 <= y0:
            continue
        dx = np.arange(x0, x1) + 0.5 - s["x"][i]
        dy = (np.arange(y0, y1) + 0.5 - s["y"][i])[:, None]
        inside = (np.abs(dx * ux[i] + dy * uy[i]) <= half_l) & (np.abs(dx * uy[i] - dy * ux[i]) <= half_w)
        covered[y0:y1, x0:x1] |= inside
    return covered


def _painting(img, s: dict, options: TongOptions) -> Painting:
    h, w = img.shape[:2]
    header = Header(columns=default_columns(("thinness",)), width=w, height=h)
    length, width, direction = s["length"], s["width"], s["direction"]
    wide = width > length  # the format's size is along the direction: turn a wide stroke a quarter
    length, width = np.where(wide, width, length), np.where(wide, length, width)
    direction = np.mod(np.where(wide, direction + 90.0, direction), 360.0)
    strokes = np.zeros(len(length), header.dtype)
    strokes["x"], strokes["y"] = s["x"], s["y"]
    strokes["r"], strokes["g"], strokes["b"] = np.clip(s["colour"], 0, 1).T
    strokes["a"] = 1.0
    # the oil footprint has no corners: drawn a little larger, it covers the rectangle's area
    strokes["size"] = length * (footprint_scale() if options.medium == "oil" else 1.0)
    strokes["thinness"] = thinness_for(width / length)
    strokes["direction"] = direction
    strokes["shape"] = header.brush_index("rect")
    mean = img.reshape(-1, 3).mean(axis=0)
    header.background = tuple(float(v) for v in np.round(0.5 + 0.5 * mean, 4)) + (1.0,)
    header.meta["method"] = {"name": "tong", "fineness": options.fineness}
    if options.medium:
        header.meta["medium"] = options.medium
    header.validate()
    return Painting(header, strokes)
