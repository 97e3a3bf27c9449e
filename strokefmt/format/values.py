"""The value rules of the data model, each in one place: what a stroke's values may be (spec 1.3-1.5),
the fill value of a missing column (1.3), a stroke's width from its thinness (1.3), and the canonical form of
numbers (2.1, 3).
"""

from __future__ import annotations

import numpy as np

from strokefmt.format.errors import StrokeError
from strokefmt.format.jsontext import (  # noqa: F401 - the value rules' JSON half, importable from here
    INTEGRAL_LIMIT,
    MAX_JSON_DEPTH,
    canonical_json,
    finite_number,
    read_json,
    shown,
    tidy_number,
)
from strokefmt.format.paths import VERTEX, broken_vertex
from strokefmt.format.schema import COLOUR_BOUNDS, FLOAT_TYPES, STANDARD_COLUMNS, Header

#: Value a column takes in strokes that come from a painting without it (spec 1.3); 0 for the others.
FILL = {"group": -1, "pair": -1, "bend": 1, "a": 1}

#: Thinness of the elongated brushes when a painting has no thinness column: a stroke a third as wide as
#: long, sqrt((1 - 0.8) / 1.8) = 1/3.
DEFAULT_THINNESS = 0.8


def fill_value(name: str):
    """The value column ``name`` takes in strokes of a painting that lacks it."""
    return FILL.get(name, 0)


#: The greatest thinness a stroke is drawn with (1:44.7): a thinner one is drawn that thin.
DRAWN_THINNESS = 0.999


def stroke_width(size, thinness, most: float = DRAWN_THINNESS):
    """A stroke's width from its length ``size`` and thinness F (spec 1.3): ``size * sqrt((1 - F) / (1 + F))``,
    F at most ``most`` (the renderer's :data:`DRAWN_THINNESS`; 1 for the width the file itself says).

    F is Kasao and Miyata's Equation 1, (l1 - l2) / (l1 + l2), so the width
    of a segment drawn this way is 4 sqrt(l2) when its length is 4 sqrt(l1).
    """
    f = np.clip(np.asarray(thinness, np.float64), 0.0, most)
    return np.asarray(size, np.float64) * np.sqrt((1 - f) / (1 + f))


def thinness_for(width_over_size):
    """The thinness F whose stroke is ``width_over_size`` times as wide as long: the inverse of stroke_width."""
    q = np.asarray(width_over_size, np.float64) ** 2
    return np.clip((1 - q) / (1 + q), 0.0, DRAWN_THINNESS)


def check_values(records: np.ndarray, header: Header, offset: int = 0, *, starts_stream: bool | None = None) -> None:
    """Raise ``StrokeError('value')`` if any stroke breaks a value rule.

    Values must be finite; ``size`` and the other columns with a lower bound
    must respect it; ``a`` and ``thinness`` must lie in [0, 1]; ``shape`` must
    index the brush table.  ``offset`` is the index of ``records[0]`` in the
    stream, so messages name the stroke as the user counts it; ``starts_stream``
    (default: ``offset == 0``) says whether ``records[0]`` is the stream's
    first, which must begin a stroke (spec 1.7).
    """
    if len(records) == 0:
        return
    colour_bounds = COLOUR_BOUNDS[header.colorspace]
    for name, typ in header.columns:
        col = records[name]
        if name == "shape":
            if int(col.max()) >= len(header.brushes):
                i = int(np.argmax(col >= len(header.brushes)))
                raise StrokeError("shape", f"stroke {offset + i}: shape index {int(col[i])} is outside the brush "
                                           f"table ({len(header.brushes)} brushes)", stroke=offset + i)
            continue
        spec = STANDARD_COLUMNS.get(name)
        low, high = (spec.low, spec.high) if spec is not None else (None, None)
        if name in colour_bounds:
            low, high = colour_bounds[name]
        is_float = typ in FLOAT_TYPES
        if not is_float and low is None and high is None:
            continue
        # min and max propagate NaN, so two reductions check finiteness and range at once
        lo, hi = col.min(), col.max()
        if is_float and not (np.isfinite(lo) and np.isfinite(hi)):
            i = int(np.argmin(np.isfinite(col)))
            raise StrokeError("value", f"stroke {offset + i}: {name} is {col[i].item()!r}; values must be finite",
                              stroke=offset + i)
        if (low is not None and lo < low) or (high is not None and hi > high):
            bad = np.zeros(len(col), bool)
            if low is not None:
                bad |= col < low
            if high is not None:
                bad |= col > high
            i = int(np.argmax(bad))
            rng = (f"[{low:g}, {high:g}]" if high is not None and low is not None
                   else f">= {low:g}" if low is not None else f"<= {high:g}")
            raise StrokeError("value", f"stroke {offset + i}: {name} is {col[i].item()!r}; it must be {rng}",
                              stroke=offset + i)
    if VERTEX in records.dtype.names:
        _check_vertices(records[VERTEX], offset, offset == 0 if starts_stream is None else starts_stream)


def _check_vertices(vertex: np.ndarray, offset: int, first: bool) -> None:
    """A path stroke's records follow each other: vertex k after k - 1, the stream's first a 0 (spec 1.7)."""
    i = broken_vertex(vertex, first_of_stream=first)
    if i is not None:
        before = f"vertex {int(vertex[i - 1])}" if i else "the start of the stream"
        raise StrokeError("value", f"stroke {offset + i}: vertex {int(vertex[i])} does not continue the path "
                                   f"before it ({before}); 0 starts a stroke", stroke=offset + i)

