"""Operators the painters' styles of Kasao and Miyata (section 4.4) need beyond
strokes-map: the Van Gogh flow and the Renoir duplication."""

from __future__ import annotations

import numpy as np

from strokefmt.format.errors import StrokeError
from strokefmt.format.limits import MAX_RESULT_STROKES
from strokefmt.format.painting import Painting
from strokefmt.format.parts import follow


def flow(painting: Painting, mask: np.ndarray, *, iterations: int = 100, neighbours: int = 8,
         max_thinness: float = 0.9, carry_thinness: bool = False) -> Painting:
    """Van Gogh (4.4.1): directions and thinness carried from the most conspicuous strokes.

    "The strokes are transformed by adjusting their directions and thinness to
    the values of the conspicuous brushstroke, the one that has maximum
    thinness ... the process is iterated 100 times, by dropping any segment
    with an F_j greater than 0.9 from the list of those to be processed."
    Reading: at every iteration each processed stroke moves half way towards
    the direction (along the shorter arc, as lines) and thinness of the
    thinnest of itself and its ``neighbours`` nearest selected strokes; a
    stroke whose thinness exceeds ``max_thinness`` leaves the list (it keeps
    its values and passes them on).  Replacing the values outright, the
    other reading, floods one stroke's direction over the whole painting in
    100 iterations; moving half way lets conspicuous strokes bend the flow
    of their surroundings, as the paper's swirls do.  The thinness carried
    along is used only to drive the iteration unless ``carry_thinness``: kept
    in the strokes, it turned most strokes into slivers on the astronaut,
    while the directions alone give the flow.  A stroke turns by the half
    step times (1 - F) of its own shape: a round segment has no direction of
    its own and follows its neighbours, while a long one, turned, would paint
    a sliver across the areas beside it (streaks, seen on the astronaut).

    Parameters
    ----------
    painting : Painting
        Needs a ``thinness`` column.
    mask : bool array
        The strokes taking part (the paper: the homogeneous, connected ones).

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, section 4.4 (4.4.1 Van Gogh,
    4.4.2 Renoir).
    """
    from scipy.spatial import cKDTree

    if "thinness" not in painting.header.names:
        raise StrokeError("usage", "the flow needs a thinness column (paint with the Algorithmic Painter)")
    s = painting.strokes.copy()
    idx = np.flatnonzero(mask)
    if len(idx) < 2:
        return Painting(painting.header, s)
    pts = np.column_stack([s["x"][idx], s["y"][idx]]).astype(np.float64)
    k = min(neighbours + 1, len(idx))
    _, near = cKDTree(pts).query(pts, k=k)
    thin = s["thinness"][idx].astype(np.float64)
    own = 1.0 - np.clip(thin, 0.0, 1.0)  # how freely each stroke turns: by its own shape
    direction = s["direction"][idx].astype(np.float64)
    rows = np.arange(len(idx))
    for _ in range(iterations):
        processed = thin <= max_thinness
        if not processed.any():
            break
        best = near[rows, np.argmax(thin[near], axis=1)]
        turn = (direction[best] - direction + 90.0) % 180.0 - 90.0
        thin = np.where(processed, thin + 0.5 * (thin[best] - thin), thin)
        direction = np.where(processed, direction + 0.5 * own * turn, direction)
    if carry_thinness:
        s["thinness"][idx] = thin
    before = s["direction"].copy()
    s["direction"][idx] = direction
    follow(s, before, s["size"])  # the parts turn with the stroke: no needles (issue of the styles)
    return Painting(painting.header, s)


def duplicate(painting: Painting, mask: np.ndarray, *, copies: int = 2, spacing: float = 1.0,
              shrink: float = 0.85) -> Painting:
    """Renoir (4.4.2): duplicated strokes placed along each region's secondary component.

    Each selected stroke gets ``copies`` more, on both sides of it in turn,
    ``spacing`` widths apart across its direction, each ``shrink`` times the
    size of the one before; they are painted right after it.

    References
    ----------
    Kasao and Miyata, "Algorithmic Painter", The Visual Computer 22(1), 2006, section 4.4 (4.4.1 Van Gogh,
    4.4.2 Renoir).
    """
    if copies < 0:
        raise StrokeError("usage", f"copies must be >= 0, not {copies}")
    made = len(painting.strokes) + copies * int(np.count_nonzero(mask))
    if made > MAX_RESULT_STROKES:
        raise StrokeError("usage", f"{copies} copies would make {made} strokes, more than the limit of "
                                   f"{MAX_RESULT_STROKES}")
    from strokefmt.format.values import DEFAULT_THINNESS, stroke_width
    s = painting.strokes
    n = len(s)
    thin = s["thinness"].astype(np.float64) if "thinness" in s.dtype.names else np.full(n, DEFAULT_THINNESS)
    width = stroke_width(s["size"], thin)
    theta = np.radians(s["direction"].astype(np.float64))
    # the secondary axis as a canvas vector (y down): the direction turned a quarter
    vx, vy = -np.sin(theta), -np.cos(theta)
    parts = []
    for i in range(n):
        parts.append(s[i:i + 1])
        if not mask[i]:
            continue
        extra = np.repeat(s[i:i + 1], copies)
        for c in range(copies):
            step = (c // 2 + 1) * spacing * width[i] * (1 if c % 2 == 0 else -1)
            extra[c]["x"] = s["x"][i] + step * vx[i]
            extra[c]["y"] = s["y"][i] + step * vy[i]
            extra[c]["size"] = s["size"][i] * shrink ** (c // 2 + 1)
        parts.append(extra)
    return Painting(painting.header, np.concatenate(parts) if parts else s[:0])
