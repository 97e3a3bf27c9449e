"""Interpolation and extrapolation between two paintings (Haeberli's binary
operator: "It is easy to interpolate between or extrapolate beyond two
paintings that have the same number of brush strokes")."""

from __future__ import annotations

import numpy as np

from .colour import colour_range
from .combine import Converter, merge_headers
from .errors import StrokeError
from .schema import FLOAT_TYPES, STANDARD_COLUMNS

#: Columns interpolated as angles, along the shorter arc.
ANGLE_COLUMNS = ("direction",)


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
        shorter arc (in degrees); colours and the columns with a range stay
        inside it when extrapolating; integer columns (``shape``,
        ``class``...) take A's value for ``t < 0.5`` and B's from 0.5 on.
        At ``t = 0`` the result is A and at ``t = 1`` it is B exactly.

    Raises
    ------
    StrokeError
        'mismatch' if the counts or canvases differ.
    """
    from .painting import Painting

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
        elif name in ANGLE_COLUMNS:
            va64 = va.astype(np.float64)
            delta = (vb.astype(np.float64) - va64 + 180.0) % 360.0 - 180.0
            out[name] = va64 + t * delta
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


def frame_times(frames: int, t0: float = 0.0, t1: float = 1.0) -> np.ndarray:
    """``frames`` evenly spaced values from ``t0`` to ``t1`` inclusive."""
    if frames < 1:
        raise StrokeError("usage", f"--frames must be at least 1, not {frames}")
    if frames == 1:
        return np.array([t0])
    return np.linspace(t0, t1, frames)
