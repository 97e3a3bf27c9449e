"""Approximating an image by relaxation (Haeberli 1990, Figure 10).

"These two paintings were created by stochastically perturbing the
attributes of the brush strokes, while minimizing the root mean squared
difference between the original image and the painted representation."

Two phases, at a reduced working resolution (strokes stay in canvas units):

1. Growth, as primitive (fogleman/primitive) does it: strokes are added one
   at a time, each the best of random candidates refined by hill climbing,
   its colour solved in closed form from the pixels it covers.
2. Relaxation, Haeberli's: a random stroke of the whole painting is
   perturbed (position, size, direction, width, colour) and the change kept
   if the RMS difference of the recomposited region falls.  Unlike growth,
   this revisits early strokes once later ones have changed what they need
   to do.

The working rasterizer is a hard-edged rotated rectangle (as primitive's),
drawn with one alpha, blended in linear light as strokes-render blends by
default; the painting renders with strokes-render's anti-aliased ``rect``.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from strokefmt.format.colorspace import linear_to_srgb, srgb_to_linear
from strokefmt.format.errors import StrokeError
from strokefmt.format.painting import Painting
from strokefmt.format.schema import Header, default_columns
from strokefmt.format.values import thinness_for


@dataclass
class RelaxOptions:
    """Options of strokes-relax.

    Attributes
    ----------
    count : int
        Strokes to grow (when not starting from a painting).
    iterations : int or None
        Relaxation steps after growth.
    seconds : float or None
        Time budget for everything; growth takes ``growth_share`` of it.
    candidates, climbs, age : int
        Growth search: random candidates per climb, climbs per stroke,
        failed mutations before a climb stops (primitive's n, m, age).
    alpha : float
        Opacity of every stroke (primitive's default is 128/255).
    work_size : int
        Longest side of the working resolution.
    growth_share : float
        Part of ``seconds`` spent growing.
    seed : int

    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990, "Operations on Paintings",
    Figure 10 (relaxation); M. Fogleman, primitive (growth).
    """

    count: int = 100
    iterations: int | None = None
    seconds: float | None = None
    candidates: int = 100
    climbs: int = 4
    age: int = 30
    alpha: float = 0.5
    work_size: int = 96
    growth_share: float = 0.5
    seed: int = 0


class Canvas:
    """The working image, the target, and hard-edged rect strokes on them.

    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990, "Operations on Paintings",
    Figure 10 (relaxation); M. Fogleman, primitive (growth).
    """

    def __init__(self, target: np.ndarray, alpha: float):
        self.target = target.astype(np.float64)
        self.h, self.w = target.shape[:2]
        self.alpha = alpha
        self.background = self.target.reshape(-1, 3).mean(axis=0)
        self.current = np.empty_like(self.target)
        self.current[:] = self.background

    def mask(self, s):
        """(y0, x0, boolean mask) of stroke ``s`` = (cx, cy, length, width, angle_deg)."""
        cx, cy, length, width, angle = s
        t = np.radians(angle)
        ux, uy = np.cos(t), -np.sin(t)
        hl, hw = length / 2, width / 2
        ex = abs(hl * ux) + abs(hw * uy)
        ey = abs(hl * uy) + abs(hw * ux)
        x0, x1 = max(int(cx - ex), 0), min(int(cx + ex) + 2, self.w)
        y0, y1 = max(int(cy - ey), 0), min(int(cy + ey) + 2, self.h)
        if x1 <= x0 or y1 <= y0:
            return y0, x0, np.zeros((0, 0), bool)
        xs = np.arange(x0, x1) + 0.5 - cx
        ys = np.arange(y0, y1) + 0.5 - cy
        along = xs[None, :] * ux + ys[:, None] * uy
        across = xs[None, :] * uy - ys[:, None] * ux
        return y0, x0, (np.abs(along) <= hl) & (np.abs(across) <= hw)

    def best_colour_and_gain(self, s, base=None):
        """Closed-form colour of stroke ``s`` over ``base`` and the fall in squared error it gives."""
        base = self.current if base is None else base
        y0, x0, m = self.mask(s)
        if not m.any():
            return None, 0.0
        sl = (slice(y0, y0 + m.shape[0]), slice(x0, x0 + m.shape[1]))
        t, c = self.target[sl][m], base[sl][m]
        a = self.alpha
        colour = np.clip(((t - c * (1 - a)) / a).mean(axis=0), 0, 1)
        new = c * (1 - a) + colour * a
        gain = float(((t - c) ** 2).sum() - ((t - new) ** 2).sum())
        return colour, gain

    def draw(self, s, colour, image=None):
        image = self.current if image is None else image
        y0, x0, m = self.mask(s)
        if m.any():
            region = image[y0:y0 + m.shape[0], x0:x0 + m.shape[1]]
            region[m] = region[m] * (1 - self.alpha) + colour * self.alpha

    def rmse(self, image=None):
        image = self.current if image is None else image
        return float(np.sqrt(((image - self.target) ** 2).mean()))


def _random_stroke(rng, w, h):
    size = rng.uniform(2, max(w, h) / 2)
    return np.array([rng.uniform(0, w), rng.uniform(0, h), size, size * rng.uniform(0.1, 1.0),
                     rng.uniform(0, 180)])


def _mutate(s, rng, w, h, scale=1.0):
    """One random change of position, length, width or direction (primitive's
    steps: 16 pixels and 32 degrees at 256 pixels, here times ``scale``)."""
    s = s.copy()
    k = rng.integers(0, 4)
    step = 16 * max(w, h) / 256 * scale
    if k == 0:
        s[0] = np.clip(s[0] + rng.normal(0, step), 0, w)
        s[1] = np.clip(s[1] + rng.normal(0, step), 0, h)
    elif k == 1:
        s[2] = np.clip(s[2] + rng.normal(0, step), 1, 2 * max(w, h))
        s[3] = min(s[3], s[2])
    elif k == 2:
        s[3] = np.clip(s[3] + rng.normal(0, step), 1, s[2])
    else:
        s[4] = (s[4] + rng.normal(0, 32 * scale)) % 180
    return s


def grow(canvas: Canvas, options: RelaxOptions, rng, deadline: float | None, strokes=None, colours=None):
    """Add strokes one at a time, primitive's way, until there are ``options.count``; returns (strokes, colours).

    The count is always reached: a deadline shapes the effort per stroke
    (fewer candidates and shorter climbs when the strokes so far took more
    than their share of the time), it never cuts the painting short.

    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990, "Operations on Paintings",
    Figure 10 (relaxation); M. Fogleman, primitive (growth).
    """
    strokes = [] if strokes is None else strokes
    colours = [] if colours is None else colours
    effort = 1.0
    while len(strokes) < options.count:
        started = time.perf_counter()
        best, colour = _grow_one(canvas, options, rng, effort)
        if best is None:
            break
        canvas.draw(best, colour)
        strokes.append(best)
        colours.append(colour)
        if deadline is not None:
            share = (deadline - time.perf_counter()) / max(1, options.count - len(strokes))
            took = time.perf_counter() - started
            effort = float(np.clip(effort * np.sqrt(max(share, 0.0) / max(took, 1e-6)), 0.02, 1.0))
    return strokes, colours


def _grow_one(canvas: Canvas, options: RelaxOptions, rng, effort: float):
    """The best stroke of ``climbs`` hill climbs from random candidates, with its colour; ``effort`` in
    (0, 1] scales the candidates, climbs and age down."""
    w, h = canvas.w, canvas.h
    candidates = max(4, int(options.candidates * effort))
    climbs = max(1, int(round(options.climbs * effort)))
    age = max(4, int(options.age * effort))
    best, best_gain, best_colour = None, -np.inf, None
    for _ in range(climbs):
        cands = [_random_stroke(rng, w, h) for _ in range(candidates)]
        gains = [canvas.best_colour_and_gain(c)[1] for c in cands]
        s = cands[int(np.argmax(gains))]
        colour, gain = canvas.best_colour_and_gain(s)
        failures = 0
        while failures < age:
            t = _mutate(s, rng, w, h)
            c2, g2 = canvas.best_colour_and_gain(t)
            if g2 > gain:
                s, colour, gain, failures = t, c2, g2, 0
            else:
                failures += 1
        if gain > best_gain:
            best, best_gain, best_colour = s, gain, colour
    return best, best_colour


def relax(canvas: Canvas, strokes, colours, options: RelaxOptions, rng, deadline: float | None,
          iterations: int | None, history=None):
    """Haeberli's relaxation: perturb one stroke at a time, keep what lowers the RMS error.

    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990, "Operations on Paintings",
    Figure 10 (relaxation); M. Fogleman, primitive (growth).
    """
    n = len(strokes)
    if n == 0:
        return
    w, h = canvas.w, canvas.h
    boxes = [_box(canvas, s) for s in strokes]
    step = 0
    while True:
        if iterations is not None and step >= iterations:
            break
        if deadline is not None and time.perf_counter() > deadline:
            break
        step += 1
        i = int(rng.integers(0, n))
        s = _mutate(strokes[i], rng, w, h, scale=0.5)
        old_box, new_box = boxes[i], _box(canvas, s)
        box = _union(old_box, new_box)
        if box is None:
            continue
        y0, y1, x0, x1 = box
        t = canvas.target[y0:y1, x0:x1]
        before = canvas.current[y0:y1, x0:x1]
        # what lies under stroke i, then its best colour there (as if nothing covered it)
        below = _recomposite(canvas, strokes[:i], colours[:i], boxes[:i], box)
        colour = _closed_form_colour(canvas, s, below, box)
        if colour is None:
            continue
        saved = strokes[i], colours[i], boxes[i]
        strokes[i], colours[i], boxes[i] = s, colour, new_box
        after = _recomposite(canvas, strokes[i:], colours[i:], boxes[i:], box, start=below)
        if ((after - t) ** 2).sum() < ((before - t) ** 2).sum():
            canvas.current[y0:y1, x0:x1] = after
            if history is not None:
                history.append(canvas.rmse())
        else:
            strokes[i], colours[i], boxes[i] = saved


def _closed_form_colour(canvas, s, below, box):
    y0, _, x0, _ = box
    sy, sx, m = canvas.mask(s)
    if not m.any():
        return None
    ry, rx = sy - y0, sx - x0
    t = canvas.target[sy:sy + m.shape[0], sx:sx + m.shape[1]][m]
    c = below[ry:ry + m.shape[0], rx:rx + m.shape[1]][m]
    a = canvas.alpha
    return np.clip(((t - c * (1 - a)) / a).mean(axis=0), 0, 1)


def _box(canvas, s):
    y0, x0, m = canvas.mask(s)
    if m.size == 0:
        return None
    return (y0, y0 + m.shape[0], x0, x0 + m.shape[1])


def _union(a, b):
    boxes = [x for x in (a, b) if x is not None]
    if not boxes:
        return None
    return (min(x[0] for x in boxes), max(x[1] for x in boxes), min(x[2] for x in boxes), max(x[3] for x in boxes))


def _recomposite(canvas, strokes, colours, boxes, box, start=None):
    """The region ``box`` painted with every stroke that touches it, over the
    background (or over ``start``, a region already painted)."""
    y0, y1, x0, x1 = box
    if start is None:
        region = np.empty((y1 - y0, x1 - x0, 3))
        region[:] = canvas.background
    else:
        region = start.copy()
    for s, c, b in zip(strokes, colours, boxes):
        if b is None or b[0] >= y1 or b[1] <= y0 or b[2] >= x1 or b[3] <= x0:
            continue
        sy, sx, m = canvas.mask(s)
        # the part of the stroke's mask inside the region
        ys0, xs0 = max(sy, y0), max(sx, x0)
        ys1, xs1 = min(sy + m.shape[0], y1), min(sx + m.shape[1], x1)
        sub = m[ys0 - sy:ys1 - sy, xs0 - sx:xs1 - sx]
        r = region[ys0 - y0:ys1 - y0, xs0 - x0:xs1 - x0]
        r[sub] = r[sub] * (1 - canvas.alpha) + c * canvas.alpha
    return region


def approximate(target: np.ndarray, options: RelaxOptions = RelaxOptions(), start: Painting | None = None,
                history=None) -> Painting:
    """Paint ``target`` (h, w, 3 floats in [0, 1], sRGB) with ``options.count`` strokes.

    Parameters
    ----------
    target : array
    options : RelaxOptions
    start : Painting, optional
        Relax this painting instead of growing one: its brushes, count and
        columns are kept (strokefmt.methods.haeberli.relax_given).
    history : list, optional
        Gets the working RMSE after every accepted relaxation step.

    Returns
    -------
    Painting
        Canvas = the target's size in px; ``rect`` strokes with ``thinness``.

    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990, "Operations on Paintings",
    Figure 10 (relaxation); M. Fogleman, primitive (growth).
    """
    o = options
    if o.iterations is None and o.seconds is None:
        raise StrokeError("usage", "give a number of iterations or a time budget", option="iterations")
    img = np.asarray(target, np.float64)[..., :3]
    H, W = img.shape[:2]
    scale = min(1.0, o.work_size / max(H, W))
    target_small = np.clip(_downsample(img, scale), 0, 1)
    rng = np.random.default_rng(o.seed)
    t0 = time.perf_counter()
    deadline = t0 + o.seconds if o.seconds is not None else None
    if start is not None:
        from strokefmt.methods.haeberli.relax_given import relax_given
        return relax_given(target_small, start, iterations=o.iterations, deadline=deadline, rng=rng,
                           history=history)
    small = srgb_to_linear(target_small).astype(np.float64)
    canvas = Canvas(small, o.alpha)
    grow_deadline = t0 + o.seconds * o.growth_share if o.seconds is not None else None
    strokes, colours = grow(canvas, o, rng, grow_deadline)
    relax(canvas, strokes, colours, o, rng, deadline, o.iterations, history)
    return _to_painting(strokes, colours, W, H, small.shape[1] / W, o.alpha, canvas.background)


def _downsample(img, scale):
    if scale >= 1:
        return img.copy()
    from skimage.transform import resize
    h, w = img.shape[:2]
    return resize(img, (max(1, round(h * scale)), max(1, round(w * scale))), anti_aliasing=True)


def _to_painting(strokes, colours, W, H, scale, alpha, background) -> Painting:
    header = Header(columns=default_columns(["thinness"]), width=W, height=H,
                    background=tuple(float(v) for v in np.round(linear_to_srgb(background), 6)) + (1.0,))
    header.validate()
    rec = np.zeros(len(strokes), header.dtype)
    if strokes:
        s = np.array(strokes)
        c = np.array(colours)
        rec["x"], rec["y"] = s[:, 0] / scale, s[:, 1] / scale
        rec["size"] = s[:, 2] / scale
        ratio = np.clip(s[:, 3] / np.maximum(s[:, 2], 1e-9), 1e-3, 1.0)
        rec["thinness"] = thinness_for(ratio)
        rec["direction"] = s[:, 4]
        rec["r"], rec["g"], rec["b"] = linear_to_srgb(c).T
        rec["a"] = alpha
        rec["shape"] = header.brush_index("rect")
    return Painting(header, rec)
