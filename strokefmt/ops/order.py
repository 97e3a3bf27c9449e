"""Orders of strokes: sort keys and the space-filling position order."""

from __future__ import annotations

import numpy as np

from strokefmt.format.colorspace import hue, luminance
from strokefmt.format.errors import StrokeError
from strokefmt.ops.rows import take

#: Named keys beyond plain column names (README, strokes-sort).
KEYS = ("position", "color", "colour", "luminance", "hue")


def hilbert_index(x, y, width: float, height: float, bits: int = 16) -> np.ndarray:
    """Index of each point along a Hilbert curve over the canvas.

    The canvas is divided into ``2**bits`` cells a side; points outside it
    are clamped to its border.  Neighbours along the curve are neighbours on
    the canvas, so strokes sorted this way are painted in spatially coherent
    runs.
    """
    side = 1 << bits
    xi = np.clip((np.asarray(x, np.float64) / width * side).astype(np.int64), 0, side - 1)
    yi = np.clip((np.asarray(y, np.float64) / height * side).astype(np.int64), 0, side - 1)
    d = np.zeros(xi.shape, np.int64)
    s = side >> 1
    while s > 0:
        rx = (xi & s) > 0
        ry = (yi & s) > 0
        d += s * s * ((3 * rx) ^ ry)
        # rotate the quadrant so the curve stays continuous
        flip = ~ry
        swap_x = np.where(flip & rx, s - 1 - xi, xi)
        swap_y = np.where(flip & rx, s - 1 - yi, yi)
        xi, yi = np.where(flip, swap_y, xi), np.where(flip, swap_x, yi)
        xi &= s - 1
        yi &= s - 1
        s >>= 1
    return d


def sort_key(painting, key: str):
    """The array (or tuple of arrays, most significant last) to sort ``painting`` by."""
    h, s = painting.header, painting.strokes
    if key == "position":
        return hilbert_index(s["x"], s["y"], h.width, h.height)
    if key in ("color", "colour"):
        return (s["b"], s["g"], s["r"])
    if key == "luminance":
        return luminance(s["r"], s["g"], s["b"], h.colorspace)
    if key == "hue":
        return hue(s["r"], s["g"], s["b"], h.colorspace)
    if key in h.names:
        return s[key]
    raise StrokeError("usage", f"cannot sort by {key!r}: use a column ({', '.join(h.names)}) or one of "
                               f"{', '.join(KEYS)}")


def sort_strokes(painting, keys, *, reverse: bool = False):
    """Stable sort of a painting's strokes by ``keys`` (first key most significant).

    Parameters
    ----------
    painting : Painting
    keys : sequence of str
        Column names or the named keys of :data:`KEYS`.
    reverse : bool
        Largest first; strokes with equal keys keep their order.

    Returns
    -------
    Painting
    """
    from strokefmt.format.painting import Painting
    from strokefmt.format.paths import runs

    starts, lengths = runs(painting.strokes)
    whole = len(starts) == len(painting.strokes)
    # a path stroke (spec 1.7) sorts by its first record and moves whole
    firsts = painting if whole else Painting(painting.header, take(painting.strokes, starts))
    arrays = []
    for key in reversed(list(keys)):
        k = sort_key(firsts, key)
        arrays.extend(k if isinstance(k, tuple) else (k,))
    if len(painting.strokes) == 0:
        return painting
    if len(arrays) == 1:
        order = stable_argsort(np.asarray(arrays[0]), reverse=reverse)
    else:
        if reverse:
            arrays = [-np.asarray(a, np.float64) for a in arrays]
        order = np.lexsort(arrays)
    if not whole:
        order = np.repeat(starts[order], lengths[order]) + _within(lengths[order])
    return Painting(painting.header, take(painting.strokes, order))


def _within(lengths: np.ndarray) -> np.ndarray:
    """0, 1, .. k - 1 for each run of length k, laid end to end."""
    return np.arange(lengths.sum()) - np.repeat(np.cumsum(lengths) - lengths, lengths)


def _sortable_u32(key: np.ndarray) -> np.ndarray | None:
    """Map a 32-bit key to uint32 preserving order, or None for wider keys."""
    if key.dtype == np.float32:
        u = (key + np.float32(0.0)).view(np.uint32)  # -0.0 + 0.0 is +0.0: the two zeros sort as equal
        # negative floats: flip all bits; positive: flip the sign bit
        return np.where(u >> 31, ~u, u | np.uint32(0x80000000))
    if key.dtype.kind == "u" and key.dtype.itemsize <= 4:
        return key.astype(np.uint32)
    if key.dtype.kind == "i" and key.dtype.itemsize <= 4:
        return (key.astype(np.int64) + 2 ** 31).astype(np.uint32)
    return None


def stable_argsort(key: np.ndarray, *, reverse: bool = False) -> np.ndarray:
    """Indices that sort ``key`` stably (equal keys keep their order).

    32-bit keys are packed with their index into one uint64 and sorted with
    numpy's unstable (and faster) sort: all packed keys differ, so the result
    is the stable order.  Wider keys use numpy's stable sort.
    """
    u = _sortable_u32(key)
    n = len(key)
    if u is None or n >= 2 ** 32:
        k = -key.astype(np.float64) if reverse else key
        return np.argsort(k, kind="stable")
    if reverse:
        u = ~u
    packed = (u.astype(np.uint64) << np.uint64(32)) | np.arange(n, dtype=np.uint64)
    packed.sort()
    return (packed & np.uint64(0xFFFFFFFF)).astype(np.intp)
