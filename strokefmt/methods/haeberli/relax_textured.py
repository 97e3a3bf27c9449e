"""Relaxing a painting made with a brush image (Haeberli 1990, Figure 10), its colours solved under and over.

Image Painter's strokes carry a brush texture; strokes-relax's compiled search
scores flat shapes over their spans.  With ``--brush texture:NAME`` the shapes
it grew and relaxed become stamps of that brush image over the same boxes, and
this module relaxes them as they will be drawn: a stroke's coverage is the
brush image sampled as strokefmt.render.textures samples it (bilinear, zero
outside), blended on sRGB values as the painting says (meta ``blend srgb``).

For a perturbed stroke i the pixels it may change are composited again from the
strokes that reach them, keeping the result affine in its colour c:
``P = A + B c``, A the pixels with c = 0 and B its coverage times its paint's
tint times what the later strokes let through.  The least-squares colour is
then exact, ``c = sum(B (T - A)) / sum(B^2)`` per channel, clipped to 0..1,
so each stroke takes the colour best for what lies under and over it, as the
compiled relaxation does for flat shapes.
"""

from __future__ import annotations

import time

import numpy as np

from strokefmt.methods.haeberli.relax_brush import BOX_FILL, Marks, marks_of, painting_of_marks, refuse_unboxed


class Canvas:
    """The working image of a textured painting, with each stroke's coverage over its box kept.

    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990,
    "Operations on Paintings", Figure 10 (relaxation scores the painting as drawn).
    """

    def __init__(self, marks: Marks, target: np.ndarray, background: np.ndarray, alpha_free: bool = False):
        self.marks, self.target, self.alpha_free = marks, np.asarray(target, np.float64), alpha_free
        self.h, self.w = self.target.shape[:2]
        self.background = np.asarray(background, np.float64)
        n = len(marks.cx)
        self.boxes = [marks.box(i, self.h, self.w) for i in range(n)]
        self.box_array = np.array(self.boxes, np.int64).reshape(n, 4)
        self.cover = [marks.coverage(i, self.boxes[i]) for i in range(n)]
        self.layers = [self.layer(i) for i in range(n)]
        self.image = self.composite((0, 0, self.w, self.h))[0]

    def layer(self, i: int) -> np.ndarray:
        """Stroke ``i`` over its box as (what it lets through, its premultiplied paint): (rows, cols, 4) float32."""
        cov, tint = self.cover[i]
        a = (self.marks.alpha[i] * cov)[..., None].astype(np.float32)
        paint = a * self.marks.colour[i].astype(np.float32)
        return np.ascontiguousarray(np.concatenate([1.0 - a, paint if tint is None else paint * tint.astype(np.float32)],
                                                   axis=-1))

    def composite(self, region, i: int | None = None, box=None, cover=None):
        """The pixels of ``region`` without stroke ``i`` (given its ``box`` and ``cover``), and what its paint
        would do there: (base, G0, G1) with the pixels ``base - a G0 + a c G1`` for an alpha a and colour c
        (G0: its coverage times what lies under it, G1: its coverage times its tint, both times what the
        later strokes let through); with ``i`` None, the image and two Nones.  Compiled
        (csrc/texture_relax.c): the bits of :meth:`composite_numpy`."""
        from strokefmt.kernels import _native

        out, g0, g1, reach = self._start(region, i)
        cov, tint = (None, None) if i is None else cover
        _native.texture_composite(out, g0, g1, *region, self.background, self.layers, self.box_array, len(self.layers),
                                  reach, len(reach), -1 if i is None else i, np.asarray(box or (0, 0, 0, 0), np.int64),
                                  cov, tint)
        return out, g0, g1

    def _start(self, region, i):
        """(the region's background, zero G0 and G1 (None without ``i``), the strokes reaching it in order)."""
        x0, y0, x1, y1 = region
        out = np.broadcast_to(self.background.astype(np.float32), (y1 - y0, x1 - x0, 3)).copy()
        b = self.box_array
        reach = np.flatnonzero((b[:, 0] < x1) & (b[:, 2] > x0) & (b[:, 1] < y1) & (b[:, 3] > y0))
        if i is None:
            return out, None, None, reach
        return out, np.zeros_like(out), np.zeros_like(out), np.union1d(reach, [i]).astype(np.int64)

    def composite_numpy(self, region, i: int | None = None, box=None, cover=None):
        """:meth:`composite` in numpy, the reference of the compiled one."""
        x0, y0, x1, y1 = region
        out, g0, g1, reach = self._start(region, i)
        for j in reach:
            bj = box if j == i else self.boxes[j]
            ox0, oy0, ox1, oy1 = max(bj[0], x0), max(bj[1], y0), min(bj[2], x1), min(bj[3], y1)
            if ox0 >= ox1 or oy0 >= oy1:
                continue
            inner = np.s_[oy0 - bj[1]:oy1 - bj[1], ox0 - bj[0]:ox1 - bj[0]]
            here = np.s_[oy0 - y0:oy1 - y0, ox0 - x0:ox1 - x0]
            view = out[here]
            if j == i:
                cov, tint = cover
                g0[here] = cov[inner][..., None] * view
                g1[here] = cov[inner][..., None] * (1.0 if tint is None else tint[inner])
                continue
            through, paint = self.layers[j][..., :1], self.layers[j][..., 1:]
            if g0 is not None:
                g0[here] *= through[inner]
                g1[here] *= through[inner]
            view *= through[inner]
            view += paint[inner]
        return out, g0, g1

    def trial(self, i: int, box):
        """(the best alpha and colour of stroke ``i`` laid over ``box`` with its current geometry, its coverage,
        the region it may change, the region's new pixels, the change in squared error); the marks' geometry
        of ``i`` must be the trial's already."""
        old = self.boxes[i]
        region = old if _empty(box) else box if _empty(old) else (min(old[0], box[0]), min(old[1], box[1]),
                                                                   max(old[2], box[2]), max(old[3], box[3]))
        cover = self.marks.coverage(i, box)
        base, g0, g1 = self.composite(region, i, box, cover)
        x0, y0, x1, y1 = region
        target = self.target[y0:y1, x0:x1]
        alpha, colour = best_paint(target - base, g0, g1, self.marks.alpha[i] if not self.alpha_free else None,
                                   self.marks.colour[i])
        pixels = base + alpha * (g1 * colour - g0)
        change = float(((pixels - target) ** 2).sum() - ((self.image[y0:y1, x0:x1] - target) ** 2).sum())
        return (alpha, colour), cover, region, pixels, change

    def keep(self, i: int, box, paint, cover, region, pixels) -> None:
        self.boxes[i], self.cover[i] = box, cover
        self.box_array[i] = box
        self.marks.alpha[i], self.marks.colour[i] = paint
        self.layers[i] = self.layer(i)
        x0, y0, x1, y1 = region
        self.image[y0:y1, x0:x1] = pixels

    def squared_error(self) -> float:
        return float(((self.image - self.target) ** 2).sum())


def _empty(box) -> bool:
    return box[0] >= box[2] or box[1] >= box[3]


#: The least alpha a stroke's own may fall to (--alpha auto): a fainter mark is a wasted stroke.
MIN_ALPHA = 0.05


def best_paint(residual, g0, g1, alpha, colour):
    """The alpha and sRGB colour that best lay a stroke on pixels ``residual`` away from the target (least
    squares over ``residual = -a G0 + a c G1``, Canvas.composite): the colour alone for a given ``alpha``, or,
    with ``alpha`` None, both (four unknowns, a and q = a c, from the normal equations), clipped to their
    ranges.  ``colour`` stands where the stroke reaches no pixel.

    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990,
    "Operations on Paintings" (a stroke's colour from the pixels it covers).
    """
    s11 = (g1 * g1).sum(axis=(0, 1))
    if alpha is not None:
        found = (g1 * (residual + alpha * g0)).sum(axis=(0, 1)) / np.maximum(alpha * s11, 1e-12)
        return alpha, np.clip(np.where(s11 > 1e-12, found, colour), 0.0, 1.0)
    s01 = (g0 * g1).sum(axis=(0, 1))
    normal = np.zeros((4, 4))
    normal[0, 0] = (g0 * g0).sum()
    normal[0, 1:] = normal[1:, 0] = -s01
    normal[1:, 1:] = np.diag(s11)
    rhs = np.concatenate([[-(g0 * residual).sum()], (g1 * residual).sum(axis=(0, 1))])
    if normal[0, 0] <= 1e-12:
        return 1.0, colour
    solution = np.linalg.lstsq(normal, rhs, rcond=None)[0]
    a = float(np.clip(solution[0], MIN_ALPHA, 1.0))
    return a, np.clip(np.where(s11 > 1e-12, solution[1:] / a, colour), 0.0, 1.0)


#: A perturbation's spread: position in a tenth of the stroke's length (at least a hundredth of the canvas),
#: length and width by about 10 %, direction by about 15 degrees (relax_given's, for strokes of any brush).
MOVE, SCALE, TURN = 0.1, 0.1, np.radians(15.0)


def relax_marks(canvas: Canvas, *, rounds: int | None, deadline: float | None, rng, history=None,
                first: int = 0) -> int:
    """Haeberli's relaxation of ``canvas``'s marks (changed in place): a random stroke is moved, scaled or turned,
    its colour solved for what lies under and over it, and the change kept if the squared error falls; the
    first sweep solves each stroke's colour in painter's order (``first``: the rounds run before this call).
    The rounds run are returned.

    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990,
    "Operations on Paintings",
    Figure 10.
    """
    m = canvas.marks
    n, done = len(m.cx), 0
    while n and (rounds is None or done < rounds) and (deadline is None or time.perf_counter() < deadline):
        sweep = first + done < n
        i = first + done if sweep else int(rng.integers(0, n))
        done += 1
        saved = (m.cx[i], m.cy[i], m.length[i], m.width[i], m.theta[i])
        if not sweep:
            _perturb(m, i, 0.01 * max(canvas.w, canvas.h), rng)
        box = m.box(i, canvas.h, canvas.w)
        paint, cover, region, pixels, change = canvas.trial(i, box)
        if change < 0 or sweep and change <= 0:
            canvas.keep(i, box, paint, cover, region, pixels)
            if history is not None:
                history.append(float(np.sqrt(canvas.squared_error() / canvas.target.size)))
        else:
            m.cx[i], m.cy[i], m.length[i], m.width[i], m.theta[i] = saved
    return done


def _perturb(m: Marks, i: int, reach: float, rng) -> None:
    """Move stroke ``i`` (by a tenth of its length, at least ``reach``), or scale its length, or its width and
    turn it."""
    how = int(rng.integers(0, 3))
    if how == 0:
        step = max(MOVE * m.length[i], reach)
        m.cx[i] += rng.normal(0, step)
        m.cy[i] += rng.normal(0, step)
    elif how == 1:
        m.length[i] = max(m.length[i] * np.exp(rng.normal(0, SCALE)), 1.0)
        m.width[i] = min(m.width[i], m.length[i])
    else:
        m.width[i] = min(max(m.width[i] * np.exp(rng.normal(0, SCALE)), 0.5), m.length[i])
        m.theta[i] += rng.normal(0, TURN)


#: Textured relaxation rounds a stroke when neither --iterations nor --seconds bounds them.
TEXTURED_ROUNDS_PER_STROKE = 20


def texture_painting(target_small: np.ndarray, flat, entry, image, *, alpha_free: bool, rounds: int | None,
                     deadline: float | None, seed: int, on_step=None, history=None):
    """The flat painting ``flat`` (strokes-relax's rects and ellipses) painted with the brush ``entry`` (its
    ``image``, :func:`brush_image`):
    each shape a stamp of it over a box of the same centre, direction and aspect, grown so the brush covers
    what the shape covered, then relaxed as drawn (:func:`relax_marks`, its alphas too when ``alpha_free``),
    ``rounds`` rounds or until ``deadline``.

    Returns
    -------
    Painting
        ``flat``'s canvas, background and meta, its strokes stamps of ``entry`` (meta ``rmse`` the working
        RMSE reached).

    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990,
    Figure 10 (relaxation, and
    the scanned brush stroke of Figure 8).
    """
    names = [flat.header.brush_names[k] for k in flat.strokes["shape"]]
    refuse_unboxed(set(names) - set(BOX_FILL))
    brush, tint = image
    h, w = target_small.shape[:2]
    marks = marks_of(flat, w, h, brush, tint, np.array([BOX_FILL[n] for n in names]))
    canvas = Canvas(marks, target_small, np.asarray(flat.header.background[:3], np.float64), alpha_free)
    rng = np.random.default_rng(seed)
    done, began = 0, time.perf_counter()
    while (rounds is None or done < rounds) and (deadline is None or time.perf_counter() < deadline):
        chunk = 256 if rounds is None else min(256, rounds - done)
        done += relax_marks(canvas, rounds=chunk, deadline=deadline, rng=rng, history=history, first=done)
        if on_step is not None:
            fraction = done / rounds if rounds else (time.perf_counter() - began) / max(deadline - began, 1e-9)
            on_step(fraction, float(np.sqrt(canvas.squared_error() / canvas.target.size)))
    painting = painting_of_marks(flat, marks, entry, w, h)
    painting.header.meta["rmse"] = round(float(np.sqrt(canvas.squared_error() / canvas.target.size)), 6)
    return painting
