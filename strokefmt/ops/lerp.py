"""Interpolation and extrapolation between two paintings (Haeberli's binary
operator: "It is easy to interpolate between or extrapolate beyond two
paintings that have the same number of brush strokes")."""

from __future__ import annotations

import numpy as np

from strokefmt.format.errors import StrokeError
from strokefmt.format.schema import FLOAT_TYPES, STANDARD_COLUMNS, colour_range
from strokefmt.ops.combine import Converter, merge_headers
from strokefmt.ops.lerp_paths import has_multi_point_paths


def _check_paths(a, b) -> None:
    """Path strokes (spec 1.7) interpolate point by point: both paintings must have the same points a path."""
    from strokefmt.format.paths import VERTEX

    va = a.strokes[VERTEX] if VERTEX in a.strokes.dtype.names else np.zeros(len(a.strokes), np.int64)
    vb = b.strokes[VERTEX] if VERTEX in b.strokes.dtype.names else np.zeros(len(b.strokes), np.int64)
    if len(va) == len(vb) and not np.array_equal(va, vb):
        raise StrokeError("mismatch", "the paintings' path strokes have different numbers of points; "
                                      "strokes-lerp interpolates paths point by point and does not resample them yet")


def lerp(a, b, t: float):
    """The painting ``(1 - t) A + t B``; ``t`` outside [0, 1] extrapolates.

    Parameters
    ----------
    a, b : Painting
        Paintings with the same number of strokes, on the same canvas; the
        i-th stroke of ``a`` moves to the i-th stroke of ``b``.
    t : float

    Returns
    -------
    Painting
        Float columns are interpolated linearly, ``direction`` along the
        shortest turn modulo the brush's symmetry (:func:`turn`); colours and the columns with a range stay
        inside it when extrapolating; integer columns (``shape``,
        ``class``...) take A's value for ``t < 0.5`` and B's from 0.5 on.
        At ``t = 0`` the result is A and at ``t = 1`` it is B exactly.

    Raises
    ------
    StrokeError
        'mismatch' if the counts or canvases differ.
    """
    from strokefmt.format.painting import Painting

    _check_paths(a, b)
    if not np.isfinite(t):
        raise StrokeError("usage", f"t must be finite, not {t}")
    if len(a) != len(b):
        raise StrokeError("mismatch", f"the paintings have {len(a)} and {len(b)} strokes; interpolation needs "
                                      "the same number (matching of different counts is not implemented yet)")
    ha, hb = a.header, b.header
    if (ha.width, ha.height, ha.units) != (hb.width, hb.height, hb.units):
        raise StrokeError("mismatch", f"canvases differ ({ha.width}x{ha.height} {ha.units} and "
                                      f"{hb.width}x{hb.height} {hb.units}); bring them together with strokes-xform")
    header = merge_headers([ha, hb])
    sa = Converter(ha, header)(a.strokes)
    sb = Converter(hb, header)(b.strokes)
    if t == 0:
        return Painting(header, sa.copy())
    if t == 1:
        return Painting(header, sb.copy())
    out = np.empty(len(sa), header.dtype)
    ranges = dict(zip("rgb", colour_range(header.colorspace)))
    both = set(ha.names) & set(hb.names)
    for name, typ in header.columns:
        va, vb = sa[name], sb[name]
        if name not in both:
            out[name] = va if name in ha.names else vb
        elif typ not in FLOAT_TYPES:
            out[name] = va if t < 0.5 else vb
        elif name == "direction":
            out[name] = turn(va, vb, t, direction_periods(header, sa, sb))
        else:
            v = (1.0 - t) * va.astype(np.float64) + t * vb.astype(np.float64)
            lo, hi = ranges.get(name, (None, None))
            spec = STANDARD_COLUMNS.get(name)
            if spec is not None and name not in ranges:
                lo, hi = spec.low, spec.high
            if lo is not None or hi is not None:
                v = np.clip(v, lo, hi)
            out[name] = v
    return Painting(header, out)


def direction_periods(header, sa: np.ndarray, sb: np.ndarray) -> np.ndarray:
    """Each stroke pair's rotational period (spec 1.5, "Symmetry"): the brush's own when both strokes share it,
    the other's when one is round, 360 otherwise."""
    if "shape" not in sa.dtype.names:
        return np.full(len(sa), 360.0)
    table = np.array([b.symmetry() for b in header.brushes] or [360.0])
    pa = table[np.minimum(sa["shape"], len(table) - 1)]
    pb = table[np.minimum(sb["shape"], len(table) - 1)]
    return np.where(pa == pb, pa, np.where(pa == 0, pb, np.where(pb == 0, pa, 360.0)))


def turn(va: np.ndarray, vb: np.ndarray, t: float, period: np.ndarray) -> np.ndarray:
    """Directions from ``va`` to ``vb`` at ``t``, along the shortest turn modulo each stroke's ``period``.

    A rect at 170 degrees goes to 0 through 175 (its period is 180), not
    through 85.  A period of 0 (a round brush) never turns: the direction
    steps from A's to B's at ``t = 0.5``, like an integer column.
    """
    va64, vb64 = va.astype(np.float64), vb.astype(np.float64)
    safe = np.where(period > 0, period, 360.0)
    delta = (vb64 - va64 + safe / 2) % safe - safe / 2
    return np.where(period > 0, va64 + t * delta, va64 if t < 0.5 else vb64)


class Tween:
    """Interpolation between any two paintings on one canvas.

    Strokes are matched (strokefmt.ops.match: by ``id``, or by an assignment on
    position, colour, size and direction); a stroke of one painting with no
    partner in the other fades: its alpha and size go to zero on the way.
    The painting order moves from A's to B's: each stroke's rank is
    interpolated too.

    Parameters
    ----------
    a, b : Painting
    method : str
        The matching (see strokefmt.ops.match.match).
    """

    def __init__(self, a, b, method: str = "auto"):
        from strokefmt.format.painting import Painting
        from strokefmt.ops.match import match

        ha, hb = a.header, b.header
        if (ha.width, ha.height, ha.units) != (hb.width, hb.height, hb.units):
            raise StrokeError("mismatch", f"canvases differ ({ha.width}x{ha.height} {ha.units} and "
                                          f"{hb.width}x{hb.height} {hb.units}); bring them together with "
                                          "strokes-xform")
        self.a, self.b = a, b
        header = merge_headers([ha, hb])
        sa, sb = Converter(ha, header)(a.strokes), Converter(hb, header)(b.strokes)
        self.header = header
        if has_multi_point_paths(sa) or has_multi_point_paths(sb):
            self._pair_paths(a, b, sa, sb, method)
            return
        self.matching = m = match(a, b, method)
        self.runs = None
        fade_in, fade_out = sb[m.only_b].copy(), sa[m.only_a].copy()
        for faded in (fade_in, fade_out):
            faded["a"] = 0
            faded["size"] = 0
        self.start = Painting(header, np.concatenate([sa[m.ia], sa[m.only_a], fade_in]))
        self.end = Painting(header, np.concatenate([sb[m.ib], fade_out, sb[m.only_b]]))
        na, nb = max(len(a), 1), max(len(b), 1)
        self.rank_a = np.concatenate([m.ia / na, m.only_a / na, m.only_b / nb])
        self.rank_b = np.concatenate([m.ib / nb, m.only_a / na, m.only_b / nb])

    def _pair_paths(self, a, b, sa, sb, method):
        """Tween set-up for paintings with path strokes: match their strokes by first record, resample each
        pair of paths to one count (strokefmt.ops.lerp_paths)."""
        from strokefmt.format.painting import Painting
        from strokefmt.ops.lerp_paths import heads, paired_runs, whole_runs
        from strokefmt.ops.match import match

        head_a, starts_a, lengths_a = heads(sa)
        head_b, starts_b, lengths_b = heads(sb)
        self.matching = m = match(Painting(self.header, head_a), Painting(self.header, head_b),
                                  "order" if method == "order" else method if method != "auto" else "auto")
        pa, pb, counts = paired_runs(sa, sb, m.ia, m.ib, starts_a, lengths_a, starts_b, lengths_b)
        out_a, len_out_a = whole_runs(sa, m.only_a, starts_a, lengths_a)
        in_b, len_in_b = whole_runs(sb, m.only_b, starts_b, lengths_b)
        fade_in, fade_out = in_b.copy(), out_a.copy()
        for faded in (fade_in, fade_out):
            faded["a"] = 0
            faded["size"] = 0
        self.start = Painting(self.header, np.concatenate([pa, out_a, fade_in]))
        self.end = Painting(self.header, np.concatenate([pb, fade_out, in_b]))
        self.runs = np.concatenate([counts, len_out_a, len_in_b]).astype(np.int64)
        na, nb = max(len(head_a), 1), max(len(head_b), 1)
        self.rank_a = np.concatenate([m.ia / na, m.only_a / na, m.only_b / nb])
        self.rank_b = np.concatenate([m.ib / nb, m.only_a / na, m.only_b / nb])

    def at(self, t: float):
        """The painting at ``t``: A at 0 and B at 1 exactly, as paintings."""
        from strokefmt.format.painting import Painting

        if t == 0:
            return Painting(self.header, Converter(self.a.header, self.header)(self.a.strokes).copy())
        if t == 1:
            return Painting(self.header, Converter(self.b.header, self.header)(self.b.strokes).copy())
        p = lerp(self.start, self.end, t)
        order = np.argsort((1 - t) * self.rank_a + t * self.rank_b, kind="stable")
        if self.runs is not None:  # path strokes: whole runs move
            first = np.concatenate([[0], np.cumsum(self.runs)[:-1]])
            order = np.repeat(first[order], self.runs[order]) + _within(self.runs[order])
        return Painting(p.header, p.strokes[order])


def _within(lengths: np.ndarray) -> np.ndarray:
    return np.arange(lengths.sum()) - np.repeat(np.cumsum(lengths) - lengths, lengths)


#: Easing curves of an animation: u in [0, 1] to the fraction of the way.
EASINGS = {
    "linear": lambda u: u,
    "smooth": lambda u: u * u * (3 - 2 * u),
    "in": lambda u: u ** 3,
    "out": lambda u: 1 - (1 - u) ** 3,
    "in-out": lambda u: np.where(u < 0.5, 4 * u ** 3, 1 - (-2 * u + 2) ** 3 / 2),
}


def frame_times(frames: int, t0: float = 0.0, t1: float = 1.0, ease: str = "linear") -> np.ndarray:
    """``frames`` values from ``t0`` to ``t1`` inclusive, spaced by the easing curve ``ease``."""
    if frames < 1:
        raise StrokeError("usage", f"the number of frames must be at least 1, not {frames}")
    if ease not in EASINGS:
        raise StrokeError("usage", f"easing {ease!r}: use one of {', '.join(EASINGS)}")
    if frames == 1:
        return np.array([t0])
    u = np.linspace(0.0, 1.0, frames)
    eased = np.asarray(EASINGS[ease](u), np.float64)
    eased[0], eased[-1] = 0.0, 1.0
    return t0 + (t1 - t0) * eased
