"""Approximating an image by relaxation (Haeberli 1990, Figure 10), grown as primitive and Geometrize grow.

"These two paintings were created by stochastically perturbing the
attributes of the brush strokes, while minimizing the root mean squared
difference between the original image and the painted representation."

Two phases, at a working resolution (strokes stay in canvas units), in
compiled code on every core (strokefmt/kernels/csrc/relax_*.c):

1. Growth, primitive's search: each new shape is the best of ``climbs`` hill
   climbs, each from the best of ``candidates`` random shapes, mutated until
   ``age`` mutations in a row fail; a shape is scored over its own spans with
   its best colour in closed form.
2. Relaxation, Haeberli's, which neither peer has: a random stroke of the
   whole painting is perturbed (``proposals`` ways at once; in half the
   rounds one of them moves it in the painting's order instead) and the best
   change kept if the RMS difference falls, or, annealed (Kirkpatrick et al.
   1983), sometimes when it rises a little, less and less often as the
   rounds run out.  The moved stroke takes the colour that is best for what
   lies under and over it, so early strokes are revisited once later ones
   have changed what they need to do.

The error is measured on sRGB values blended as paint programs blend, as every
peer measures it; the painting records ``meta blend srgb`` so that
strokes-render draws it so.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field, replace

import numpy as np

from strokefmt.format.painting import Painting
from strokefmt.kernels import _native, threads
from strokefmt.methods.haeberli.relax_shapes import ROW, kinds, painting_of

#: Relaxation rounds a shape when neither --iterations nor --seconds bounds them.
ROUNDS_PER_STROKE = 50
#: About the time of growing one shape with the defaults, in relaxation rounds (for the progress bar).
SHAPE_ROUNDS = 30
#: Rounds between two looks at the clock, the progress bar and the frames.
CHUNK = 256
#: Relaxation's starting temperature (RelaxOptions.anneal): a change that raises the squared error by d is kept
#: with probability exp(-d / T), T starting at this share of the squared error a stroke stands for and falling
#: to 0 as (1 - progress)^2.  Measured on four of scikit-image's photos at 3x Geometrize's time: 2-3 % lower RMSE
#: than the plain hill climb (which stalls in a minimum of single-stroke moves), and an error that keeps
#: falling as the budget grows.
ANNEAL = 0.15
#: Most effort a shape's search may take under a time budget, as a multiple of the options' candidates and
#: age: a budget that leaves time spends it on better shapes, not only on relaxation, which flattens out.
MAX_EFFORT = 16.0


@dataclass
class RelaxOptions:
    """Options of strokes-relax.

    Attributes
    ----------
    count : int
        Shapes to grow (always reached).
    shapes : tuple of str
        Shapes to grow from (relax_shapes.SHAPES, or ``all``); a mix picks one at random for each candidate.
    alpha : float or None
        Opacity of every shape; None searches each shape's own (``--alpha auto``).
    iterations : int or None
        Relaxation rounds after growth [default: ROUNDS_PER_STROKE a shape, unless ``seconds`` is given].
    seconds : float or None
        Time budget for everything: growth takes at most ``growth_share`` of it (fewer candidates and shorter
        climbs when it must), relaxation the rest.
    reorder : bool
        Whether relaxation may move strokes in the painting's order (a given painting's order is kept).
    anneal : float
        Relaxation's starting temperature, as a share of the squared error a stroke stands for on average
        (0: a plain hill climb); it falls as the square of what is left of the rounds or the time, to 0.
    candidates, climbs, age : int
        Growth: random shapes a climb starts from, climbs a shape (run in parallel), failed mutations before
        a climb stops (primitive's n, m and age).
    proposals : int
        Relaxation: mutations of the picked stroke tried at once (in parallel); the best is kept.
    work_size : int
        Longest side of the working resolution (primitive's default, 256).
    brush : Brush or None
        A ``texture:NAME`` brush-table entry: the shapes grown and relaxed become stamps of its image, relaxed
        again as drawn (strokefmt.methods.haeberli.relax_textured), in ``texture_share`` of the time budget or
        ``TEXTURED_ROUNDS_PER_STROKE`` rounds a stroke; found in ``brush_folders`` (or built in).
    seed : int

    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990, "Operations on Paintings",
    Figure 10 (relaxation); M. Fogleman, primitive (growth).
    """

    count: int = 100
    shapes: tuple = ("rotated-rectangle",)
    alpha: float | None = None
    iterations: int | None = None
    seconds: float | None = None
    candidates: int = 200
    climbs: int = 4
    age: int = 100
    proposals: int = 4
    work_size: int = 256
    growth_share: float = 0.3
    anneal: float = ANNEAL
    reorder: bool = True
    brush: object = None
    brush_folders: tuple = ()
    texture_share: float = 0.5
    seed: int = 0
    frames_every: int = 1
    on_step: object = field(default=None, repr=False)
    on_frame: object = field(default=None, repr=False)


class Search:
    """The working model of the compiled search: the target, the current image, their per-row prefix sums.

    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990, Figure 10; M. Fogleman,
    primitive.
    """

    def __init__(self, target: np.ndarray, background: np.ndarray):
        self.target = np.ascontiguousarray(target, np.float32)
        self.h, self.w = self.target.shape[:2]
        self.scale = max(self.w, self.h) / 256.0
        self.background = np.ascontiguousarray(background, np.float64)
        self.current = np.empty_like(self.target)
        self.prefix = np.zeros((self.h, self.w + 1, 12), np.float64)
        self.threads = threads()
        self.paint(np.zeros((0, ROW)))

    def _model(self):
        return self.target, self.current, self.prefix, self.h, self.w, self.scale

    def paint(self, rows: np.ndarray) -> None:
        """The current image anew: the background, then ``rows``."""
        _native.relax_paint(*self._model(), self.background, np.ascontiguousarray(rows, np.float64), len(rows))

    def grow(self, shape_kinds, alpha, candidates, climbs, age, seed, index) -> np.ndarray:
        """Grow, draw and return one shape's row."""
        row = np.zeros(ROW)
        _native.relax_grow(*self._model(), shape_kinds, len(shape_kinds), -1.0 if alpha is None else alpha,
                           candidates, climbs, age, seed, index, self.threads, row)
        return row

    def relax(self, rows: np.ndarray, rounds, proposals, step, alpha_free, seed, round0, temperature=0.0,
              reorder=True) -> int:
        """``rounds`` rounds of relaxation of ``rows`` (changed in place); the rounds that kept a change.  At a
        ``temperature`` above 0 a change that raises the squared error by d is kept with probability
        exp(-d / temperature); with ``reorder``, strokes may also move in the painting's order."""
        return _native.relax_rounds(*self._model(), self.background, rows, len(rows), rounds, proposals, step,
                                    int(alpha_free), seed, round0, self.threads, float(temperature), bool(reorder))

    def rmse(self) -> float:
        return float(np.sqrt(np.mean((self.current - self.target) ** 2, dtype=np.float64)))


class _Reporter:
    """Progress (``on_step(fraction, rmse)``) and frames (``on_frame(painting)``) as the painting is made."""

    def __init__(self, o: RelaxOptions, search: Search, size, rounds, deadline, started):
        self.o, self.search, self.size, self.rounds = o, search, size, rounds
        self.deadline, self.started, self.frames = deadline, started, 0

    def fraction(self, grown: int, relaxed: int) -> float:
        if self.deadline is not None:
            by_time = (time.perf_counter() - self.started) / max(self.deadline - self.started, 1e-9)
            if self.rounds is None:
                return min(1.0, by_time)
        steps = SHAPE_ROUNDS * self.o.count + (self.rounds or 0)
        return min(1.0, (SHAPE_ROUNDS * grown + relaxed) / max(steps, 1))

    def __call__(self, rows, grown: int, relaxed: int, step: int, last: bool = False) -> None:
        o = self.o
        if o.on_step is not None:
            o.on_step(self.fraction(grown, relaxed), self.search.rmse())
        if o.on_frame is not None and (last or step % o.frames_every == 0):
            o.on_frame(self.painting(rows))
            self.frames += 1

    def painting(self, rows) -> Painting:
        W, H = self.size
        painting = painting_of(rows, W, H, W / self.search.w, self.search.background)
        painting.header.meta["rmse"] = round(self.search.rmse(), 6)
        return painting


def grow(search: Search, o: RelaxOptions, deadline: float | None, report) -> np.ndarray:
    """Grow ``o.count`` shapes, primitive's way; a deadline shapes the effort per shape (fewer candidates and
    shorter climbs when the shapes so far took more than their share of the time), never the count.

    References
    ----------
    M. Fogleman, primitive (github.com/fogleman/primitive), model.go and worker.go; Haeberli 1990, Figure 10.
    """
    shape_kinds = kinds(o.shapes)
    rows = np.zeros((o.count, ROW))
    effort = 1.0
    for i in range(o.count):
        started = time.perf_counter()
        rows[i] = search.grow(shape_kinds, o.alpha, max(1, round(o.candidates * effort)), o.climbs,
                              max(1, round(o.age * effort)), o.seed, i)
        report(rows[:i + 1], i + 1, 0, i + 1)
        if deadline is not None:
            now = time.perf_counter()
            share = (deadline - now) / max(1, o.count - i - 1)
            effort = float(np.clip(effort * np.sqrt(max(share, 0.0) / max(now - started, 1e-6)), 0.02, MAX_EFFORT))
    return rows


def relax(search: Search, rows: np.ndarray, o: RelaxOptions, rounds: int | None, deadline: float | None, report,
          history=None) -> int:
    """Haeberli's relaxation of ``rows`` (in place) for ``rounds`` rounds or until ``deadline``; the rounds run.

    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990, "Operations on Paintings",
    Figure 10.
    """
    done, chunk = 0, 0
    begun = time.perf_counter()
    best, best_rows = search.rmse(), rows.copy()
    per_stroke = best ** 2 * search.target.size / max(len(rows), 1)  # the squared error a stroke stands for
    while (rounds is None or done < rounds) and (deadline is None or time.perf_counter() < deadline):
        n = CHUNK if rounds is None else min(CHUNK, rounds - done)
        progress = done / rounds if rounds is not None else (time.perf_counter() - begun) / max(deadline - begun, 1e-9)
        temperature = o.anneal * per_stroke * max(0.0, 1.0 - progress) ** 2
        search.relax(rows, n, o.proposals, 0.5, o.alpha is None, o.seed, done, temperature, o.reorder)
        done, chunk = done + n, chunk + 1
        now = search.rmse()
        if now < best:
            best, best_rows = now, rows.copy()
        if history is not None:
            history.append(now)
        report(rows, o.count, done, chunk)
    if search.rmse() > best:  # annealing ended above the best it passed (a short run): that one is kept
        rows[:] = best_rows
        search.paint(rows)
    return done


def approximate(target: np.ndarray, options: RelaxOptions | None = None, start: Painting | None = None,
                history=None) -> Painting:
    """Paint ``target`` (h, w, 3 floats in [0, 1], sRGB) with ``options.count`` shapes.

    Parameters
    ----------
    target : array
    options : RelaxOptions
    start : Painting, optional
        Relax this painting instead of growing one: its brushes, count and columns are kept
        (strokefmt.methods.haeberli.relax_given).
    history : list, optional
        Gets the working RMSE after every chunk of relaxation rounds.

    Returns
    -------
    Painting
        Canvas = the target's size in px, meta ``blend srgb`` and ``rmse`` (at the working size).

    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990, "Operations on Paintings",
    Figure 10 (relaxation); M. Fogleman, primitive (growth).
    """
    options = RelaxOptions() if options is None else options
    o = options
    img = np.clip(np.asarray(target, np.float64)[..., :3], 0, 1)
    H, W = img.shape[:2]
    small = working_target(img, o.work_size)
    started = time.perf_counter()
    deadline = None if o.seconds is None else started + o.seconds
    rounds = o.iterations
    if start is not None:
        return _relax_start(small, start, o, rounds, deadline, started, history)
    if rounds is None and deadline is None:
        rounds = ROUNDS_PER_STROKE * o.count
    flat_deadline, textured, image = deadline, o, None
    if o.brush is not None:  # the brush checked and read before any search: a refusal costs no time
        from strokefmt.methods.haeberli.relax_brush import brush_image, refuse_unboxed
        refuse_unboxed(o.shapes)
        image = brush_image(o.brush, o.brush_folders)
        share = o.texture_share
        flat_deadline = None if deadline is None else started + o.seconds * (1.0 - share)
        o = replace(o, on_step=None if o.on_step is None else lambda f, rmse: textured.on_step(f * (1 - share), rmse),
                    on_frame=None)
    search = Search(small, small.reshape(-1, 3).mean(axis=0))
    report = _Reporter(o, search, (W, H), rounds, flat_deadline, started)
    growth_deadline = None if deadline is None else started + (flat_deadline - started) * o.growth_share
    rows = grow(search, o, growth_deadline, report)
    relax(search, rows, o, rounds, flat_deadline, report, history)
    if o.brush is None:
        report(rows, o.count, rounds or 0, 0, last=True)
        return report.painting(rows)
    return _textured(small, report.painting(rows), textured, image, deadline, history)


def _textured(small, flat: Painting, o: RelaxOptions, image, deadline, history) -> Painting:
    """``flat`` painted with ``o.brush`` and relaxed as drawn (relax_textured), its last frame reported."""
    from strokefmt.methods.haeberli.relax_textured import TEXTURED_ROUNDS_PER_STROKE, texture_painting

    rounds = o.iterations if o.iterations is not None or deadline is not None else TEXTURED_ROUNDS_PER_STROKE * o.count
    share = o.texture_share
    on_step = None if o.on_step is None else lambda f, rmse: o.on_step(1 - share + share * min(f, 1.0), rmse)
    painting = texture_painting(small, flat, o.brush, image, alpha_free=o.alpha is None,
                                rounds=rounds, deadline=deadline, seed=o.seed, on_step=on_step, history=history)
    if o.on_frame is not None:
        o.on_frame(painting)
    return painting


def _relax_start(small, start: Painting, o: RelaxOptions, rounds, deadline, started, history) -> Painting:
    """Relax the painting ``start``: by the compiled relaxation when it is made of strokes-relax's shapes on an
    opaque background (its strokes, count and meta kept), else by the renderer (relax_given: any brush)."""
    from strokefmt.methods.haeberli.relax_shapes import rows_of

    h = start.header
    k = h.width / small.shape[1]
    rows = rows_of(start, k) if h.background[3] >= 1 else None
    if rounds is None and deadline is None:
        rounds = ROUNDS_PER_STROKE * (len(rows) if rows is not None else len(start))
    if rows is None:
        from strokefmt.methods.haeberli.relax_given import relax_given
        return relax_given(small, start, iterations=rounds, deadline=deadline, rng=np.random.default_rng(o.seed),
                           history=history)
    search = Search(small, np.asarray(h.background[:3], np.float64))
    search.paint(rows)
    alpha_free = o.alpha is None or len(set(np.round(rows[:, 9], 6))) > 1  # each shape's own alpha kept
    relax(search, rows, replace(o, alpha=None if alpha_free else o.alpha, reorder=False), rounds, deadline,
          lambda *a, **kw: None, history)
    painting = painting_of(rows, h.width, h.height, k, search.background)
    painting.header.meta = {**h.meta, "blend": "srgb", "rmse": round(search.rmse(), 6)}
    return painting


def working_target(img: np.ndarray, work_size: int) -> np.ndarray:
    """``img`` with its long side brought down to ``work_size`` (anti-aliased), or as it is when smaller
    (primitive's -r 256: the search works at a size where a shape costs little).

    References
    ----------
    Haeberli, "Paint By Numbers: Abstract Image Representations", SIGGRAPH 1990, Figure 10; M. Fogleman,
    primitive.
    """
    h, w = img.shape[:2]
    scale = work_size / max(h, w)
    if scale >= 1:
        return np.ascontiguousarray(img, np.float32)
    from skimage.transform import resize
    small = resize(img, (max(1, round(h * scale)), max(1, round(w * scale))), anti_aliasing=True)
    return np.ascontiguousarray(np.clip(small, 0, 1), np.float32)

